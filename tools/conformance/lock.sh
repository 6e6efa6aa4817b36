# lock.sh - one run at a time per output folder (sourced by
# tests/references.sh and tests/conformance.sh, which may be started twice at
# once, e.g. by `make check` and `make conformance`).  mkdir is atomic; the
# holder's pid is kept inside, and a lock whose holder has gone is taken over.
#   lock_take LOCKDIR [SECONDS]   wait up to SECONDS (900) for it; 1 on time-out
#   lock_drop LOCKDIR
lock_take() {
	_l=$1; _wait=${2:-900}; _said=0
	while ! mkdir "$_l" 2>/dev/null; do
		_p=$(cat "$_l/pid" 2>/dev/null)
		if [ -n "$_p" ] && ! kill -0 "$_p" 2>/dev/null; then
			rm -rf "$_l"
			continue
		fi
		if [ "$_said" -eq 0 ]; then
			echo "waiting for the run that holds $_l (pid ${_p:-?})" >&2
			_said=1
		fi
		_wait=$((_wait - 1))
		if [ "$_wait" -le 0 ]; then
			echo "gave up waiting for $_l" >&2
			return 1
		fi
		sleep 1
	done
	echo $$ > "$_l/pid"
}
lock_drop() { rm -rf "$1"; }
