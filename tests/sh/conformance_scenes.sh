#!/bin/sh
# conformance_scenes.sh - the feature scenes and their header lines.
#   sh tests/sh/conformance_scenes.sh        (from the repository root; make check)
# Checks tools/conformance/options.awk on made-up headers, then that every
# tests/scenes/*.scene has a "// strahl:" first line and a "// features:"
# second line, stays cheap (at most 320x240), avoids what POV-Ray does not
# reproduce (jittered area lights, crand, photons; radiosity, photons,
# media's random sampling and jitter only with their reason and 35 dB), holds
# jittered anti-aliasing to a real pixel limit, and that there are at least
# 40 of them.
set -u
ROOT=${ROOT:-$(pwd)}
cd "$ROOT" || exit 2
AWK="$ROOT/tools/conformance/options.awk"
nok=0
nbad=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/strahl-scenes.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

expect() { # DESCRIPTION WANT GOT
	if [ "$2" = "$3" ]; then nok=$((nok + 1)); else nbad=$((nbad + 1)); echo "NOT OK: $1: want '$2', got '$3'"; fi
}
opt() { awk -v want="$1" -f "$AWK" "$tmp/h.scene"; }

printf '// strahl: +W100 +A0.3 -J min-psnr=35 max-bad=2\n// features: sphere, checker\n' > "$tmp/h.scene"
expect "switches keep their order, harness keys leave, +H defaults to 240" "+W100 +A0.3 -J +H240" "$(opt switches)"
expect "min-psnr is read" "35" "$(opt min-psnr)"
expect "max-bad is read" "2" "$(opt max-bad)"
expect "features are line 2" "sphere, checker" "$(opt features)"
printf '//strahl:\n// features:\n' > "$tmp/h.scene"
expect "an empty options line gives the default size" "+W320 +H240" "$(opt switches)"
expect "an absent key is empty" "" "$(opt min-psnr)"
printf '// strahl: +H100 +W64 +UA\nsphere{0,1}\n' > "$tmp/h.scene"
expect "given sizes stay as written" "+H100 +W64 +UA" "$(opt switches)"
expect "no features line, no features" "" "$(opt features)"

n=0
for s in tests/scenes/*.scene; do
	[ -f "$s" ] || continue
	n=$((n + 1))
	name=$(basename "$s")
	if ! sed -n 1p "$s" | grep -q '^// strahl: '; then
		nbad=$((nbad + 1)); echo "NOT OK: $name: line 1 is not '// strahl: ...'"; continue
	fi
	if ! sed -n 2p "$s" | grep -q '^// features: [a-z#+]'; then
		nbad=$((nbad + 1)); echo "NOT OK: $name: line 2 is not '// features: ...'"; continue
	fi
	sw=$(awk -v want=switches -f "$AWK" "$s")
	px=$(printf '%s\n' "$sw" | awk '{ for (i = 1; i <= NF; i++) {
		if ($i ~ /^[+-]W[0-9]+$/) w = substr($i, 3); if ($i ~ /^[+-]H[0-9]+$/) h = substr($i, 3) }
		print w * h }')
	if [ "$px" -gt 76800 ]; then
		nbad=$((nbad + 1)); echo "NOT OK: $name: $sw is larger than 320x240"; continue
	fi
	# POV-Ray's AA jitter is a data table strahl carries
	# (src/render/jitter_table.c): a jittered AA scene is held to the
	# default limits like any other, never to a pixel limit of 100%.
	mb=$(sed -n '1s/.*max-bad=\([0-9.]*\).*/\1/p' "$s")
	if printf '%s\n' "$sw" | grep -q -e '+A' && ! printf '%s\n' "$sw" | grep -q -e '-J' &&
		awk -v m="${mb:-0.5}" 'BEGIN { exit !(m >= 100) }'; then
		nbad=$((nbad + 1)); echo "NOT OK: $name: jittered anti-aliasing with no pixel limit"; continue
	fi
	# radiosity and photons: POV-Ray's own picture follows its thread
	# timing or its random numbers, so such a scene says "stochastic" on
	# its features line, and why, and is held to 35 dB or more (issue #20);
	# so is a media scene whose sampling draws random numbers (methods 1
	# and 2, jitter)
	unrep='jitter|crand|photons|radiosity'
	mp=$(sed -n '1s/.*min-psnr=\([0-9.]*\).*/\1/p' "$s")
	if sed -n 2p "$s" | grep -q 'stochastic: ' && awk -v m="${mp:-40}" 'BEGIN { exit !(m >= 35) }'; then
		unrep='crand'
	fi
	if sed '1,2d; s|//.*||' "$s" | grep -q -w -E "$unrep"; then
		nbad=$((nbad + 1)); echo "NOT OK: $name: uses a feature POV-Ray does not reproduce"; continue
	fi
	nok=$((nok + 1))
done
if [ "$n" -ge 40 ]; then nok=$((nok + 1)); else nbad=$((nbad + 1)); echo "NOT OK: only $n feature scenes (want 40 or more)"; fi

echo "$nok passed, $nbad failed"
[ "$nbad" -eq 0 ]
