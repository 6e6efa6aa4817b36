# report.awk - the sample-scene report from the per-scene table.
#
# Input: tab-separated lines  rel name status psnr feature note pov strahl heat
# (the last three: 1 when that picture exists)
# (status skipped-by-povray carries POV-Ray's reason in note).
# Variables: md= html= (output files), cmd= (the command that made it),
# thr= (the PSNR threshold), povver=, strahlver= (version lines).
# Prints the summary line and the ranking on standard output.
BEGIN { FS = "\t"; n = 0 }

function mdesc(s) { gsub(/\|/, "\\|", s); gsub(/`/, "'", s); return s }
function hesc(s) { gsub(/&/, "\\&amp;", s); gsub(/</, "\\&lt;", s); gsub(/>/, "\\&gt;", s);
	gsub(/"/, "\\&quot;", s); return s }
# the message without its file position, so that equal errors group together
function generic(s) { sub(/^[^ :]*:[0-9]+:[0-9]+: /, "", s); sub(/ \(at [^()]*\)$/, "", s); return s }

{
	n++
	rel[n] = $1; nm[n] = $2; st[n] = $3; ps[n] = $4; ft[n] = $5; nt[n] = $6
	has_pov[$2] = $7 + 0; has_str[$2] = $8 + 0; has_heat[$2] = $9 + 0
	cnt[$3]++
	if ($3 != "skipped-by-povray") rendered++
	if ($3 == "match") matched++
	if ($3 == "rejected") {
		if ($5 != "-" && $5 != "") { blocks[$5]++; ex[$5] = ex[$5] (blocks[$5] <= 3 ? (blocks[$5] > 1 ? ", " : " ") $1 : "") }
		else { g = generic($6); other[g]++ }
	}
}

# rank[1..k] = keys of arr by count descending, then name
function ranked(arr, rank,    k, key, i, j, t) {
	k = 0
	for (key in arr) rank[++k] = key
	for (i = 2; i <= k; i++)
		for (j = i; j > 1 && (arr[rank[j]] > arr[rank[j-1]] ||
		     (arr[rank[j]] == arr[rank[j-1]] && rank[j] < rank[j-1])); j--) {
			t = rank[j]; rank[j] = rank[j-1]; rank[j-1] = t
		}
	return k
}

END {
	summary = (matched + 0) " of " (rendered + 0) " sample scenes match POV-Ray (PSNR >= " thr " dB)"
	split("match differs rejected crashed timeout not-run skipped-by-povray", order, " ")
	counts = ""
	for (i = 1; i <= 7; i++)
		if (cnt[order[i]]) counts = counts (counts == "" ? "" : ", ") cnt[order[i]] " " order[i]
	nf = ranked(blocks, frank)
	no = ranked(other, orank)

	# ---- Markdown ----
	print "Made by `" cmd "` (" povver "; " strahlver ")." > md
	print "" > md
	print summary > md
	print "" > md
	print "Scenes: " n " (" counts "). Each scene is rendered at " W "x" H \
	      " without anti-aliasing by both renderers, clock = 0, its .ini file not read; " \
	      "a scene matches when the PSNR of strahl's picture against POV-Ray's is at least " thr " dB. " \
	      "Pictures and heat maps: " html_rel "." > md
	print "" > md
	print "| Scene | strahl | PSNR (dB) | First feature that stopped it | Note |" > md
	print "|---|---|---:|---|---|" > md
	for (i = 1; i <= n; i++)
		print "| " mdesc(rel[i]) " | " st[i] " | " (ps[i] == "-" ? "" : ps[i]) " | " \
		      (ft[i] == "-" ? "" : "`" mdesc(ft[i]) "`") " | " (nt[i] == "-" ? "" : mdesc(nt[i])) " |" > md
	print "" > md
	if (no) {
		print "## Other errors that stopped scenes" > md
		print "" > md
		print "| Scenes | Error |" > md
		print "|---:|---|" > md
		for (i = 1; i <= no; i++) print "| " other[orank[i]] " | " mdesc(orank[i]) " |" > md
		print "" > md
	}
	print "## Unmodelled features, by the number of scenes each one blocks" > md
	print "" > md
	if (nf) {
		print "| Feature | Scenes blocked | For example |" > md
		print "|---|---:|---|" > md
		for (i = 1; i <= nf; i++) print "| `" mdesc(frank[i]) "` | " blocks[frank[i]] " |" ex[frank[i]] " |" > md
	} else
		print "None: no scene was stopped by an unsupported feature." > md

	# ---- HTML ----
	print "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">" > html
	print "<title>strahl: POV-Ray sample scenes</title>\n<style>" > html
	print "body{font-family:sans-serif;margin:1em;background:#fafafa}table{border-collapse:collapse}" > html
	print "td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top;font-size:13px}" > html
	print "img{display:block;image-rendering:pixelated}.match{background:#d9f2d9}.differs{background:#fff2cc}" > html
	print ".rejected{background:#f2f2f2}.crashed,.timeout{background:#f8d0d0}.skipped-by-povray,.not-run{color:#888}" > html
	print "</style></head><body>\n<h1>POV-Ray sample scenes: strahl against POV-Ray 3.7</h1>" > html
	print "<p>Made by <code>" hesc(cmd) "</code> (" hesc(povver) "; " hesc(strahlver) ").</p>" > html
	print "<p><b>" hesc(summary) "</b></p>\n<p>Scenes: " n " (" hesc(counts) ").</p>" > html
	print "<h2>Unmodelled features, by the number of scenes each one blocks</h2>" > html
	if (nf) {
		print "<table><tr><th>Feature</th><th>Scenes</th></tr>" > html
		for (i = 1; i <= nf; i++) print "<tr><td><code>" hesc(frank[i]) "</code></td><td>" blocks[frank[i]] "</td></tr>" > html
		print "</table>" > html
	} else print "<p>None.</p>" > html
	if (no) {
		print "<h2>Other errors that stopped scenes</h2><table><tr><th>Scenes</th><th>Error</th></tr>" > html
		for (i = 1; i <= no; i++) print "<tr><td>" other[orank[i]] "</td><td>" hesc(orank[i]) "</td></tr>" > html
		print "</table>" > html
	}
	print "<h2>Scenes</h2>\n<table><tr><th>Scene</th><th>POV-Ray 3.7</th><th>strahl</th><th>Difference</th><th>Result</th></tr>" > html
	for (i = 1; i <= n; i++) {
		p = "pov/" nm[i] ".png"; s = "strahl/" nm[i] ".png"; h = "strahl/" nm[i] ".heat.png"
		print "<tr class=\"" st[i] "\" id=\"" hesc(nm[i]) "\"><td>" hesc(rel[i]) "</td>" > html
		print "<td>" (has_pov[nm[i]] ? "<img src=\"" hesc(p) "\" alt=\"POV-Ray\">" : "") "</td>" > html
		print "<td>" (has_str[nm[i]] ? "<img src=\"" hesc(s) "\" alt=\"strahl\">" : "") "</td>" > html
		print "<td>" (has_heat[nm[i]] ? "<a href=\"" hesc(h) "\"><img src=\"" hesc(h) "\" alt=\"heat map\"></a>" : "") "</td>" > html
		print "<td><b>" st[i] "</b>" (ps[i] != "-" ? "<br>PSNR " ps[i] " dB" : "") \
		      (ft[i] != "-" ? "<br>stopped by <code>" hesc(ft[i]) "</code>" : "") \
		      (nt[i] != "-" ? "<br><small>" hesc(nt[i]) "</small>" : "") "</td></tr>" > html
	}
	print "</table>\n</body></html>" > html

	# ---- terminal ----
	print ""
	if (nf) {
		print "Unmodelled features, by the number of scenes each one blocks:"
		for (i = 1; i <= nf; i++) printf "  %4d  %s\n", blocks[frank[i]], frank[i]
	} else print "No scene was stopped by an unsupported feature."
	if (no) {
		print "Other errors that stopped scenes:"
		for (i = 1; i <= no && i <= 10; i++) printf "  %4d  %s\n", other[orank[i]], orank[i]
	}
	print summary
}
