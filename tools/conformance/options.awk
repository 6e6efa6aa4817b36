# options.awk - read a feature scene's two header lines.
#   awk -v want=switches -f options.awk NAME.scene   renderer switches
#   awk -v want=features -f options.awk NAME.scene   line 2, after "features:"
#   awk -v want=KEY -f options.awk NAME.scene        value of harness key KEY
# Line 1: "// strahl: +W320 +H240 [+A0.3 +AM2 +R3 -J +Q9] [min-psnr=40 max-bad=0.5]"
# Words with '=' are harness keys; every other word is a POV-Ray switch,
# which both renderers read.  +W and +H default to 320 and 240, so that
# both renderers always get the same explicit size.
NR == 1 {
	line = $0
	if (line !~ /^\/\/[ \t]*strahl:/) { bad = 1; exit }
	sub(/^\/\/[ \t]*strahl:[ \t]*/, "", line)
	n = split(line, w, /[ \t]+/)
	sw = ""; hasw = 0; hash = 0
	for (i = 1; i <= n; i++) {
		if (w[i] == "") continue
		if (index(w[i], "=") > 0) {
			k = substr(w[i], 1, index(w[i], "=") - 1)
			key[k] = substr(w[i], index(w[i], "=") + 1)
			continue
		}
		if (w[i] ~ /^[+-][Ww][0-9]/) hasw = 1
		if (w[i] ~ /^[+-][Hh][0-9]/) hash = 1
		sw = sw (sw == "" ? "" : " ") w[i]
	}
	if (!hasw) sw = "+W320" (sw == "" ? "" : " ") sw
	if (!hash) sw = sw " +H240"
	next
}
NR == 2 {
	f = $0
	if (sub(/^\/\/[ \t]*features:[ \t]*/, "", f)) feat = f
	exit
}
END {
	if (bad) { if (want == "switches") print "+W320 +H240"; exit }
	if (want == "switches") print sw
	else if (want == "features") print feat
	else if (want in key) print key[want]
}
