#!/bin/sh
# cglab --exercise-sheet read back with poppler: a class's sheet has one
# page a seed with that seed's task (the statement --exercise --task
# prints) and its table blank but for the rows' first cells; the answer key
# has every cell of --exercise --key for each seed, in order; bad uses fail
# with one line.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"

for tool in pdftotext pdfinfo; do
	if ! command -v "$tool" >/dev/null 2>&1; then
		echo "FAILED: $tool (poppler-utils, tools/debian-deps.sh) is needed to read the pages back"
		exit 1
	fi
done

# words FILE: the words and numbers of a text, one a line (a cell's
# "(10.77, 37)" gives 10.77 and 37; a line wrapped on the page or not, the same).
words() {
	tr -c 'A-Za-z0-9.\n-' '\n' <"$1" | sed '/^$/d'
}

# in_order WANT HAVE: every line of WANT is in HAVE, in WANT's order (others between).
in_order() {
	awk 'BEGIN { n = 0; i = 0 } NR == FNR { want[n++] = $0; next } i < n && $0 == want[i] { i++ } END { exit (i < n) }' "$1" "$2"
}

# in_text WANT TEXT: every line of WANT is in TEXT in WANT's order, TEXT's
# blanks and line breaks aside (a number too wide for its column is broken
# between characters on the page).
in_text() {
	awk 'BEGIN { n = 0 } NR == FNR { want[n++] = $0; next } { gsub(/[ \t]/, ""); s = s $0 }
		END { for (i = 0; i < n; i++) { at = index(s, want[i]); if (!at) exit 1; s = substr(s, at + length(want[i])) } }' "$1" "$2"
}

# rounded: standard input with each number of more than 4 decimals rounded
# to 4, trailing zeros dropped, as the answer key prints its reals (one
# after a letter, a digit or a point, as in x1 or 100..298, is left alone).
rounded() {
	awk '{ out = ""; s = $0
		while (match(s, /-?[0-9]+\.[0-9][0-9][0-9][0-9][0-9]+([eE][-+]?[0-9]+)?/)) {
			pre = substr(s, 1, RSTART - 1); num = substr(s, RSTART, RLENGTH); s = substr(s, RSTART + RLENGTH)
			if (pre != "" && substr(pre, length(pre), 1) ~ /[A-Za-z0-9.]/) { out = out pre num; continue }
			r = sprintf("%.4f", num + 0); sub(/0+$/, "", r); sub(/\.$/, "", r)
			if (r == "-0") r = "0"
			out = out pre r
		}
		print out s }'
}

# pages PDF: its number of pages.
pages() {
	pdfinfo "$1" | sed -n 's/^Pages: *//p'
}

# starts PDF HEADING: the seeds of the pages whose first line is "HEADING N",
# run together (a task's table continued on a page of its own is no task).
starts() {
	i=1 n=$(pages "$1")
	while [ "$i" -le "$n" ]; do
		pdftotext -raw -f "$i" -l "$i" "$1" - | head -1 | sed -n "s/^$2 \([0-9]*\)$/\1/p"
		i=$((i + 1))
	done | tr -d '\n'
}

for algo in bresenham dda circle bresenham-circle cohen-sutherland liang-barsky \
	sutherland-hodgman scanline koch bezier transform pipeline flood-fill boundary-fill span-flood-fill; do
	if ! exits 0 "$algo: the sheet of seeds 7-9" "$CGLAB" --exercise-sheet "$algo" --seeds 7-9 -o "$tmp/sheet.pdf" ||
		! exits 0 "$algo: the key of seeds 7-9" "$CGLAB" --exercise-sheet "$algo" --seeds 7-9 --answers -o "$tmp/key.pdf"; then
		continue
	fi
	check "$algo: each seed's task begins a page" \
		'[ "$(starts "$tmp/sheet.pdf" "Exercise: $algo, seed")" = 789 ] && [ "$(starts "$tmp/key.pdf" "Answer key: $algo, seed")" = 789 ]'
	pdftotext -raw "$tmp/sheet.pdf" "$tmp/sheet.txt"
	pdftotext -raw "$tmp/key.pdf" "$tmp/key.txt"
	words "$tmp/sheet.txt" >"$tmp/sheet.words"
	: >"$tmp/statements" && : >"$tmp/keys" && : >"$tmp/labels" && : >"$tmp/notes" && : >"$tmp/steps"
	for seed in 7 8 9; do
		"$CGLAB" --exercise "$algo" --seed "$seed" --task | head -1 >"$tmp/statement"
		echo "Seed $seed" >>"$tmp/statements"
		cat "$tmp/statement" >>"$tmp/statements"
		# The key's notes: --trace's of the task, the lines under its title
		# (indented two spaces) up to the first blank line.
		picture=""
		case $algo in *-fill) picture="--picture $tmp/p.ppm" ;; esac
		# shellcheck disable=SC2086 # no option, or --picture and its file
		args=$("$CGLAB" --exercise "$algo" --seed "$seed" --task $picture | sed -n 's/^(cglab --trace [a-z-]* \(.*\))$/\1/p')
		# shellcheck disable=SC2086 # the arguments are words
		"$CGLAB" --trace "$algo" $args | sed -n '2,/^$/s/^  \(..*\)/\1/p' >"$tmp/n.txt"
		if [ -s "$tmp/n.txt" ]; then
			cat "$tmp/statement" "$tmp/n.txt" >>"$tmp/notes"
		else
			echo "(no notes for seed $seed)" >>"$tmp/notes"
		fi
		"$CGLAB" --exercise "$algo" --seed "$seed" --key >"$tmp/k.csv"
		cat "$tmp/statement" "$tmp/k.csv" >>"$tmp/keys"
		# The sheet's tables (transform, pipeline: two, a blank line
		# between): each header, then each row's first cell and the cells
		# given, not asked (g0 of the first table, g1 of the second, counted
		# from 1): transform's step, and its vertices' x and y, given by the
		# statement; the pipeline's object point and colour, then its
		# vertex, where it came from and its colour; Liang-Barsky's note,
		# the rule its boundary applies.  Transform's step is given in the
		# statement's words, not the key's (checked for seed 2 below).
		# Bezier's level 0 and Koch's n = 0 are given whole (w0).
		g0=1 g1=1 w0=0
		[ "$algo" = transform ] && g0="1" g1="1 2 3"
		case $algo in bezier | koch) w0=1 ;; esac
		[ "$algo" = liang-barsky ] && g0="1 8"
		[ "$algo" = pipeline ] && g0="1 2 5" g1="1 2 3 8"
		{ cat "$tmp/statement"; awk -v g0="$g0" -v g1="$g1" -v w0="$w0" -v steps="$tmp/steps" '
			function csv(line, f,   n, i, c, q, cur) {
				n = 0; cur = ""; q = 0
				for (i = 1; i <= length(line); i++) {
					c = substr(line, i, 1)
					if (q) { if (c == "\"") q = 0; else cur = cur c }
					else if (c == "\"") q = 1
					else if (c == ",") { f[++n] = cur; cur = "" }
					else cur = cur c
				}
				f[++n] = cur
				return n
			}
			BEGIN { h = 1; t = 0 } $0 == "" { h = 1; t++; next }
			h { print; h = 0; r = 0; next }
			!t && w0 && !r++ { print; next }
			{ csv($0, f); n = split(t ? g1 : g0, g, " "); out = ""
			  if (!t) print f[2] >>steps
			  for (i = 1; i <= n; i++) out = out (i > 1 ? " " : "") f[g[i]]
			  print out }' "$tmp/k.csv"; } >>"$tmp/labels"
	done
	words "$tmp/statements" >"$tmp/want"
	check "$algo: each page the seed's task, in order" 'in_order "$tmp/want" "$tmp/sheet.words"'
	# A fill's page shows its picture, a grid of 10 x 8 pixels labelled with x and y.
	case $algo in *-fill)
		for f in sheet key; do
			check "$algo: each page of the $f the picture's grid" \
				'[ "$(grep -c "^0 1 2 3 4 5 6 7 8 9$" "$tmp/$f.txt")" = 3 ]'
		done ;;
	esac
	words "$tmp/labels" >"$tmp/want"
	check "$algo: the sheet's tables have the key's columns and rows" 'in_order "$tmp/want" "$tmp/sheet.words"'
	# Blank: the words of the sheet are the statements', the tables' labels and the page's own.
	words "$tmp/labels" | sort -u >"$tmp/allowed"
	printf '%s\n' Exercise "$algo" seed Name Seed Steps Fill in the trace table sheet seeds 7-9 \
		page of each vertex after steps continued >>"$tmp/allowed"
	# Transform's step cells, the statement's words and the key's factors
	# T(0, 2) S(0.5, -1) T(0, -2), given.
	[ "$algo" = transform ] && words "$tmp/steps" >>"$tmp/allowed"
	# The pipeline's second table's title, --trace's.
	[ "$algo" = pipeline ] && printf '%s\n' After assembly primitive primitives clipping NDC window pixel >>"$tmp/allowed"
	"$CGLAB" --version | head -1 | tr ' ' '\n' >>"$tmp/allowed"
	sort -u "$tmp/allowed" -o "$tmp/allowed"
	sort -u "$tmp/sheet.words" | comm -23 - "$tmp/allowed" | grep -v '^[0-9.]*$' >"$tmp/extra" || :
	check "$algo: the sheet gives no answer (extra words: $(tr '\n' ' ' <"$tmp/extra"))" '[ ! -s "$tmp/extra" ]'
	rounded <"$tmp/keys" >"$tmp/r" && words "$tmp/r" >"$tmp/want"
	check "$algo: the key has every cell of --key (reals to 4 decimals), in order" 'in_text "$tmp/want" "$tmp/key.txt"'
	# Each page of the key: the statement, then the notes of that seed's --trace.
	rounded <"$tmp/notes" | tr -d ' \t' >"$tmp/want"
	check "$algo: the key has each seed's --trace notes under its statement" \
		'in_text "$tmp/want" "$tmp/key.txt"'
done

# The scan-line key's thirds and sevenths (0.3333333333333333 in --key) are
# printed to 4 decimals, and each page says so.
"$CGLAB" --exercise-sheet scanline --seeds 1-4 --answers -o "$tmp/sk.pdf"
pdftotext -raw "$tmp/sk.pdf" "$tmp/sk.txt"
check "scanline seeds 1-4: no number in the key has more than 4 decimals" \
	'grep -q "(6, 0.3333, 35)" "$tmp/sk.txt" && ! grep -E -q "[0-9]\.[0-9]{5}" "$tmp/sk.txt"'
check "scanline seeds 1-4: each page of the key says its reals are rounded" \
	'[ "$(tr "\n" " " <"$tmp/sk.txt" | grep -o "Reals are rounded to 4 decimals here" | wc -l)" -eq 4 ]'

# Bresenham seed 2's sheet holds none of its p_k column; its key all of them.
"$CGLAB" --exercise-sheet bresenham --seeds 2 -o "$tmp/b.pdf"
"$CGLAB" --exercise-sheet bresenham --seeds 2 --answers -o "$tmp/bk.pdf"
pdftotext -raw "$tmp/b.pdf" "$tmp/b.txt"
pdftotext -raw "$tmp/bk.pdf" "$tmp/bk.txt"
check "bresenham seed 2: no p_k < 0 on the sheet" '! grep -q -- "-8" "$tmp/b.txt"'
check "bresenham seed 2: the key's p_k on its page" 'grep -q "^1 0 21 21$" "$tmp/bk.txt" && grep -q "^2 -8 22 21$" "$tmp/bk.txt"'

# Transform seed 2's sheet gives each step in the statement's words (a
# step about a point with its factors), none of --trace's words for the
# steps, and none of its matrices; its key keeps --key's step cells.
"$CGLAB" --exercise-sheet transform --seeds 2 -o "$tmp/t.pdf"
"$CGLAB" --exercise-sheet transform --seeds 2 --answers -o "$tmp/tk.pdf"
pdftotext -raw "$tmp/t.pdf" "$tmp/t.txt"
pdftotext -raw "$tmp/tk.pdf" "$tmp/tk.txt"
printf '%s\n' "1 a scaling with sx = 0.5, sy = -1 about (0, 2) = T(0, 2) S(0.5, -1) T(0, -2)" \
	"2 a scaling with sx = 0.5, sy = 3 about (6, 4) = T(6, 4) S(0.5, 3) T(-6, -4)" \
	"3 a rotation through 270 degrees anticlockwise about the origin" \
	"4 a reflection in the line x = 11" | tr -d ' ' >"$tmp/want"
check "transform seed 2: the sheet shows each step in words" 'in_text "$tmp/want" "$tmp/t.txt"'
check "transform seed 2: no --trace word for a step on the sheet" \
	'! grep -E -q "scale-about|rotate [0-9]|reflect-line" "$tmp/t.txt"'
check "transform seed 2: the key's step cells are --key's" \
	'grep -q "^4 reflect-line through (11, 0) and (11, 1)" "$tmp/tk.txt"'
check "transform seed 2: no product on the sheet" '! grep -q -- "-0.25" "$tmp/t.txt"'
# Its vertex table asks what the steps make of each vertex, its own given.
check "transform seed 2: the vertex table's title" 'grep -q "^Fill in: each vertex after the 4 steps$" "$tmp/t.txt"'
check "transform seed 2: each vertex's x and y on the sheet" \
	'grep -q "^1 6 12$" "$tmp/t.txt" && grep -q "^2 4 9$" "$tmp/t.txt" && grep -q "^3 13 6$" "$tmp/t.txt"'

# The pipeline sheet of seeds 1-60 prints its given cells whole: no colour
# "(255, 0, 0)" and no "input 1" wrapped to make room for the blanks; a
# primitive is one, not "1 primitives".
"$CGLAB" --exercise-sheet pipeline --seeds 1-60 -o "$tmp/p.pdf"
pdftotext -layout "$tmp/p.pdf" "$tmp/p.txt"
check "pipeline seeds 1-60: no given cell wrapped" \
	'! grep -E -q "\(([0-9]+, )?[0-9]+,\$|input\$| input +\$" "$tmp/p.txt" && grep -q "(255, 0, 0)" "$tmp/p.txt"'
check "pipeline seed 1: After assembly (1 primitive)" \
	'grep -q "After assembly (1 primitive) and clipping" "$tmp/p.txt" && ! grep -q "(1 primitives)" "$tmp/p.txt"'

# Scan-line seed 41 takes two pages: each says whose it is, the second
# with a name line too; a task of one page (seed 42) says nothing more.
"$CGLAB" --exercise-sheet scanline --seeds 41-42 -o "$tmp/s.pdf"
check "scanline seeds 41-42: three pages" '[ "$(pages "$tmp/s.pdf")" = 3 ]'
check "scanline seed 41: page 1 says whose it is" \
	'pdftotext -layout -f 1 -l 1 "$tmp/s.pdf" - | head -1 | grep -q "^ *scanline, seed 41, page 1 of 2$"'
check "scanline seed 41: page 2 has a name line and the seed" \
	'pdftotext -layout -f 2 -l 2 "$tmp/s.pdf" - | head -1 | grep -q "^Name ___* *scanline, seed 41, page 2 of 2$"'
check "scanline seed 42: one page, no page line" \
	'! pdftotext -layout -f 3 -l 3 "$tmp/s.pdf" - | grep -q "seed 42, page"'

# Bad uses: one line on stderr, status 2, no file.
usage() {
	what=$1 pattern=$2
	shift 2
	if exits 2 "$what" "$CGLAB" --exercise-sheet "$@"; then
		check "$what: one line with '$pattern'" \
			'[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$pattern" "$tmp/err" && [ ! -e "$tmp/bad.pdf" ]'
	fi
}
usage "no algorithm" "needs an algorithm"
usage "an unknown algorithm" "unknown algorithm 'koh'" koh --seeds 1 -o "$tmp/bad.pdf"
usage "no seeds" "needs --seeds A-B" koch -o "$tmp/bad.pdf"
usage "seeds backwards" "bad --seeds '9-7'" koch --seeds 9-7 -o "$tmp/bad.pdf"
usage "a seed not a number" "bad --seeds '1-x'" koch --seeds 1-x -o "$tmp/bad.pdf"
usage "too many seeds" "at most 1000 seeds" koch --seeds 0-1000 -o "$tmp/bad.pdf"
usage "no -o" "needs -o FILE.pdf" koch --seeds 1
usage "-o without a file" "option '-o' needs a value" koch --seeds 1 -o
if exits 1 "a folder that is not there" "$CGLAB" --exercise-sheet koch --seeds 1 -o "$tmp/none/s.pdf"; then
	check "the file named on stderr" 'grep -q "^cglab: --exercise-sheet: cannot write $tmp/none/s.pdf: " "$tmp/err"'
fi

summary
