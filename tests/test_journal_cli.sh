#!/bin/sh
# The journal page (cglab --render LAB --journal FILE) read back with
# poppler: pdfinfo for its pages and their size, pdftotext for its words.
# A lab's trace table on the page has every number `cglab --trace` prints
# for the same run, in order; each experiment's page names it; a cut table
# says so; bad uses fail with one line.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"

for tool in pdftotext pdfinfo pdfimages; do
	if ! command -v "$tool" >/dev/null 2>&1; then
		echo "FAILED: $tool (poppler-utils, tools/debian-deps.sh) is needed to read the pages back"
		exit 1
	fi
done

# journal LAB SCRIPT OUT [OPTIONS...]: renders the lab's journal page.
journal() {
	lab=$1 script=$2 out=$3
	shift 3
	"$CGLAB" --render "$lab" --script "$script" --journal "$out" "$@" >"$tmp/out" 2>"$tmp/err"
}

# The numbers of the page's first table: the lines after its header (HEADER,
# the columns as one line), to the inputs or the cut note, without the
# repeated captions and headers and the page footers; one a line.
page_numbers() {
	pdftotext -raw "$1" - | awk -v header="$2" '
		$0 == header && !seen { seen = 1; next }
		!seen { next }
		/^Inputs$/ || /^The table was/ { exit }
		$0 == header || /\(continued\)$/ || / lab journal, / { next }
		{ print }' | tr ' ' '\n' | sed '/^$/d'
}

# The numbers of cglab --trace ARGS as CSV, one a line.
trace_numbers() {
	"$CGLAB" --trace "$@" --format csv | sed 1d | tr ',' '\n'
}

# same_table WHAT PDF HEADER -- TRACE ARGS...: the page's table is the trace's.
same_table() {
	what=$1 pdf=$2 header=$3
	shift 4
	page_numbers "$pdf" "$header" >"$tmp/page.txt"
	trace_numbers "$@" >"$tmp/trace.txt"
	if [ ! -s "$tmp/trace.txt" ]; then
		bad "$what: cglab --trace $* printed no rows"
	elif cmp -s "$tmp/page.txt" "$tmp/trace.txt"; then
		ok "$what ($(wc -l <"$tmp/trace.txt") numbers)"
	else
		bad "$what: the page's table differs from --trace: $(diff "$tmp/trace.txt" "$tmp/page.txt" | head -4 | tr '\n' ' ')"
	fi
}

# The Lines lab at 800x600: the canvas is 800x584 above the status line, its
# origin at (400, 292), y up; a click at (100, 100) is the point (-300, 192).
printf 'click 1 100 100\nclick 1 500 300\n' >"$tmp/bresenham.script"
if journal lines "$tmp/bresenham.script" "$tmp/bresenham.pdf"; then
	ok "the Lines lab's journal page is written"
	pdfinfo "$tmp/bresenham.pdf" >"$tmp/info"
	pages=$(sed -n 's/^Pages: *//p' "$tmp/info")
	check "it is A4" "grep -q '595.276 x 841.89 pts (A4)' '$tmp/info'"
	check "a 400-row table takes several pages ($pages)" "[ '${pages:-0}' -gt 3 ]"
	pdftotext -raw "$tmp/bresenham.pdf" "$tmp/bresenham.txt"
	check "its title names the experiment" "head -1 '$tmp/bresenham.txt' | grep -qx 'Experiment 2: Lines'"
	check "the run's notes are --trace's" \
		"grep -qx 'dx = 400, dy = 200, p0 = 2dy - dx = 0' '$tmp/bresenham.txt'"
	check "the choices in force are listed" "grep -qx 'Choices Bresenham, Simple' '$tmp/bresenham.txt'"
	check "the inputs are the script's" "grep -qx 'click 1 500 300' '$tmp/bresenham.txt'"
	check "every page has its footer" \
		"[ \$(grep -c 'lab journal, Experiment 2: Lines page [0-9]* of $pages\$' '$tmp/bresenham.txt') -eq '$pages' ]"
	same_table "Bresenham's table" "$tmp/bresenham.pdf" "k p x y" -- bresenham -300 192 100 -8
else
	bad "the Lines lab's journal page: $(cat "$tmp/err")"
fi

# The exact DDA, chosen by its key, from right to left.
printf 'key d\nclick 1 700 100\nclick 1 150 420\n' >"$tmp/dda.script"
if journal lines "$tmp/dda.script" "$tmp/dda.pdf"; then
	same_table "the exact DDA's table" "$tmp/dda.pdf" "k x y px py" -- dda 300 192 -250 -128
else
	bad "the DDA journal: $(cat "$tmp/err")"
fi

# The midpoint circle of radius 50 about the origin.
printf 'click 1 400 292\nclick 1 450 292\n' >"$tmp/circle.script"
if journal circles "$tmp/circle.script" "$tmp/circle.pdf"; then
	same_table "the midpoint circle's table" "$tmp/circle.pdf" "k p x y 2x 2y" -- circle 50
else
	bad "the Circles journal: $(cat "$tmp/err")"
fi

# A table longer than --max-rows is cut, the page saying so.
if journal lines "$tmp/bresenham.script" "$tmp/cut.pdf" --max-rows 10; then
	pdftotext -raw "$tmp/cut.pdf" "$tmp/cut.txt"
	check "a cut table says it was cut" "grep -q '^The table was cut at 10 of 400 rows' '$tmp/cut.txt'"
	check "and ends at its tenth row" "[ \$(page_numbers '$tmp/cut.pdf' 'k p x y' | wc -l) -eq 40 ]"
else
	bad "the cut journal: $(cat "$tmp/err")"
fi

# Every experiment's page, from its demo scene: its title, A4, a figure.
"$CGLAB" --list >"$tmp/labs"
while read -r number name _; do
	: >"$tmp/empty.script"
	if ! journal "$name" "$tmp/empty.script" "$tmp/$name.pdf"; then
		bad "$name's journal page: $(cat "$tmp/err")"
		continue
	fi
	title=$(pdftotext -raw "$tmp/$name.pdf" - | head -1)
	case $title in
	"Experiment $number: "*) ok "$name's page is headed '$title'" ;;
	*) bad "$name's page is headed '$title'" ;;
	esac
	check "$name's page has the 800x584 picture" \
		"pdfimages -list '$tmp/$name.pdf' | awk '\$3 == \"image\" && \$4 == 800 && \$5 == 584 { found = 1 } END { exit !found }'"
done <"$tmp/labs"

# Hearn & Baker's clip-edge order (key 6) on the Clipping lab's page: the
# table's title and note name it and its rows run left, right, bottom, top.
printf 'key Delete\nkey 6\nkey g\nclick 1 100 100\nclick 1 400 150\nclick 1 250 500\nkey Return\n' >"$tmp/lrbt.script"
if journal clipping "$tmp/lrbt.script" "$tmp/lrbt.pdf"; then
	pdftotext -raw "$tmp/lrbt.pdf" "$tmp/lrbt.txt"
	check "the clipping page names Hearn & Baker's order" \
		"grep -q 'Sutherland-Hodgman (left, right, bottom, top)' '$tmp/lrbt.txt' && grep -q 'clip edges in the order left, right, bottom, top' '$tmp/lrbt.txt'"
	order=$(grep -o -E '^[1-4] (left|right|bottom|top) ' "$tmp/lrbt.txt" | tr -d '0-9 ' | tr '\n' ' ')
	check "its rows run left, right, bottom, top ($order)" "[ '$order' = 'left right bottom top ' ]"
else
	bad "the clipping page in Hearn & Baker's order: $(cat "$tmp/err")"
fi

# The page as PNG: every page at 150 dpi, one below the other.
if journal circles "$tmp/circle.script" "$tmp/circle.png"; then
	size=$(od -An -tu1 -j16 -N8 "$tmp/circle.png" | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')
	check "a .png journal is a PNG 1240 pixels wide ($size)" "[ \"\${size%% *}\" -eq 1240 ]"
else
	bad "the PNG journal: $(cat "$tmp/err")"
fi

# Bad uses: one line, exit status 2 (usage) or 1 (the file).
if exits 2 "--journal without --render" "$CGLAB" --journal "$tmp/x.pdf" &&
	grep -q -- "--journal goes with --render" "$tmp/err"; then
	ok "--journal without --render is refused"
fi
if exits 1 "--journal into a missing directory" "$CGLAB" --render lines --journal "$tmp/no/such/x.pdf" &&
	[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "cannot write $tmp/no/such/x.pdf" "$tmp/err"; then
	ok "a journal that cannot be written says so"
fi
check "and leaves no file" "[ ! -e '$tmp/no/such/x.pdf' ]"

summary
