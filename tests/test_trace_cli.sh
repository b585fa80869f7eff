#!/bin/sh
# cglab --trace as a user meets it: the tables in each format, -o, and one
# line and exit status 2 for bad arguments.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"

# fails STATUS PATTERN DESCRIPTION -- COMMAND...: the status, one line on stderr matching, no stdout.
fails() {
	want=$1 pattern=$2 what=$3
	shift 4
	exits "$want" "$what" "$@" || return
	if [ "$(wc -l <"$tmp/err")" -ne 1 ] || ! grep -q -- "$pattern" "$tmp/err"; then
		bad "$what: expected one line with '$pattern', got: $(cat "$tmp/err")"
	elif [ -s "$tmp/out" ]; then
		bad "$what: wrote to stdout: $(cat "$tmp/out")"
	else
		ok "$what"
	fi
}

# same FILE DESCRIPTION -- COMMAND...: the command succeeds and prints exactly FILE.
same() {
	file=$1 what=$2
	shift 3
	if ! "$@" >"$tmp/out" 2>"$tmp/err"; then
		bad "$what: failed: $(cat "$tmp/err")"
	elif ! cmp -s "$file" "$tmp/out"; then
		bad "$what: differs: $(diff "$file" "$tmp/out" | head -5)"
	else
		ok "$what"
	fi
}

# Hearn & Baker's worked example, as the book tabulates it.
cat >"$tmp/hb.csv" <<'TABLE'
k,p,x,y
0,6,21,11
1,2,22,12
2,-2,23,12
3,14,24,13
4,10,25,14
5,6,26,15
6,2,27,16
7,-2,28,16
8,14,29,17
9,10,30,18
TABLE
same "$tmp/hb.csv" "bresenham (20,10)->(30,18) as CSV" -- "$CGLAB" --trace bresenham 20 10 30 18 --format csv
same "$tmp/hb.csv" "--format before the arguments" -- "$CGLAB" --trace bresenham --format csv 20 10 30 18

cat >"$tmp/circle.csv" <<'TABLE'
k,p,x,y,2x,2y
0,-9,1,10,2,20
1,-6,2,10,4,20
2,-1,3,10,6,20
3,6,4,9,8,18
4,-3,5,9,10,18
5,8,6,8,12,16
6,5,7,7,14,14
TABLE
same "$tmp/circle.csv" "midpoint circle r = 10 as CSV" -- "$CGLAB" --trace circle 10 --format csv

# -o writes the same bytes as stdout, through a temporary file.
"$CGLAB" --trace bresenham 20 10 30 18 >"$tmp/stdout.txt"
if "$CGLAB" --trace bresenham 20 10 30 18 -o "$tmp/table.txt" && cmp -s "$tmp/stdout.txt" "$tmp/table.txt" &&
	[ -z "$(ls -A "$tmp" | grep '^\.cglab-')" ]; then
	ok "-o writes the table"
else
	bad "-o did not write the same table"
fi
grep -q "^  dx = 10, dy = 8, p0 = 2dy - dx = 6$" "$tmp/stdout.txt" && ok "text: the notes" || bad "text notes"
grep -q "^9  10  30  18$" "$tmp/stdout.txt" && ok "text: aligned rows" || bad "text rows"
"$CGLAB" --trace circle 3 --format md >"$tmp/md"
grep -q "^| k | p | x | y | 2x | 2y |$" "$tmp/md" && grep -q "^| 0 | -2 | 1 | 3 | 2 | 6 |$" "$tmp/md" &&
	ok "md: a pipe table" || bad "md table: $(cat "$tmp/md")"

# Every algorithm of the help runs on an example.
printf 'P6\n4 3\n255\n' >"$tmp/box.ppm"
printf '\377\377\377\000\000\000\000\000\000\377\377\377' >>"$tmp/box.ppm"
printf '\377\377\377\000\000\000\377\377\377\377\377\377' >>"$tmp/box.ppm"
printf '\377\377\377\377\377\377\377\377\377\377\377\377' >>"$tmp/box.ppm"
while read -r name args; do
	# shellcheck disable=SC2086
	if "$CGLAB" --trace "$name" $args --format csv >"$tmp/out" 2>"$tmp/err" && [ -s "$tmp/out" ]; then
		ok "$name runs"
	else
		bad "$name $args: $(cat "$tmp/err")"
	fi
done <<EOF2
dda 0 0 10 3
dda-textbook 0 0 10 3
dda-double 0 0 10 3
bresenham-circle 10
cohen-sutherland 0 0 100 50 -20 10 130 70
liang-barsky 0 0 100 50 -20 10 130 70
sutherland-hodgman 0 0 10 10 -5 5 5 -5 15 5 5 15
cyrus-beck -20 50 120 50 0 0 100 0 0 100
scanline nonzero 2 1 10 4 6 9 1 6
flood-fill $tmp/box.ppm 1 0 4
boundary-fill $tmp/box.ppm 1 0 ffffff 8 00ff00
span-flood-fill $tmp/box.ppm 1 0 8
span-boundary-fill $tmp/box.ppm 1 0 ffffff
transform rotate-about 90 10,10 translate 5 0 0 0 10 0 10 10
bezier 0.5 0 0 1 2 3 2 4 0
koch 3
pipeline GL_POLYGON smooth line-smooth polygon-mode line -- 0 0 ff0000 0.5 0 00ff00 0 0.5 0000ff
EOF2
"$CGLAB" --trace help >"$tmp/help" && [ "$(grep -c '^  [a-z]' "$tmp/help")" -eq 19 ] &&
	ok "help lists 19 algorithms" || bad "help: $(cat "$tmp/help")"
"$CGLAB" --trace flood-fill "$tmp/box.ppm" 1 0 --format csv >"$tmp/fill"
[ "$(sed -n 2p "$tmp/fill")" = "0,1,0,1,\"(1, 0)\"" ] && [ "$(wc -l <"$tmp/fill")" -eq 4 ] &&
	ok "flood fill of the box: 3 pixels" || bad "flood fill: $(cat "$tmp/fill")"
# The order word: named in the title and a note (the orders themselves: test_fill, test_trace_more).
"$CGLAB" --trace boundary-fill manual-boundary "$tmp/box.ppm" 1 0 ffffff 8 >"$tmp/order"
head -n 1 "$tmp/order" | grep -q "^Boundary fill, 8-connected, manual-boundary order, seed (1, 0)" &&
	grep -q "^  neighbour order manual-boundary: the manual's boundaryFill8" "$tmp/order" &&
	ok "boundary fill in the manual-boundary order" || bad "order: $(cat "$tmp/order")"
fails 2 "expected .manual-flood|manual-boundary. PPM X Y " "an order word alone" -- \
	"$CGLAB" --trace flood-fill manual-boundary

fails 2 "unknown algorithm 'zigzag'" "an unknown algorithm" -- "$CGLAB" --trace zigzag 1 2
fails 2 "needs an algorithm" "no algorithm" -- "$CGLAB" --trace
fails 2 "expected X0 Y0 X1 Y1 (4 arguments), got 3" "too few numbers" -- "$CGLAB" --trace bresenham 1 2 3
fails 2 "Y1 'x' is not a whole number" "not a number" -- "$CGLAB" --trace dda 1 2 3 x
fails 2 "R '-4' is not a whole number" "a negative radius" -- "$CGLAB" --trace circle -4
fails 2 "bad --format 'html'" "a bad format" -- "$CGLAB" --trace circle 4 --format html
fails 2 "'-o' needs a value" "-o without a file" -- "$CGLAB" --trace circle 4 -o
fails 2 "XMIN < XMAX" "an empty window" -- "$CGLAB" --trace liang-barsky 5 0 5 10 0 0 1 1
fails 2 "X0: 1e99 is out of range" "a huge coordinate" -- "$CGLAB" --trace cohen-sutherland 0 0 1 1 1e99 0 1 1
fails 2 "not convex at vertex 3" "a concave clipper" -- "$CGLAB" --trace cyrus-beck 0 0 9 9 0 0 10 0 2 2 0 10
"$CGLAB" --trace cyrus-beck -20 50 120 50 0 0 100 0 0 100 --format csv >"$tmp/cb"
grep -q '^3,"(0, 100) -> (0, 0)",-14000,-2000,.*,0.5,"entering: t0 = max(t0, r)"$' "$tmp/cb" &&
	ok "Cyrus-Beck on a triangle: the entering edge last" || bad "cyrus-beck: $(cat "$tmp/cb")"
fails 2 "3 to 1024 vertices, got 4 numbers" "a two-vertex polygon" -- "$CGLAB" --trace scanline 0 0 5 5
fails 2 "unknown step 'spin'" "an unknown step" -- "$CGLAB" --trace transform spin 3 0 0 1 0 1 1
fails 2 "needs 2 numbers, got 1" "a step short of numbers" -- "$CGLAB" --trace transform translate 3
fails 2 "T '1.5' is not in" "t outside [0, 1]" -- "$CGLAB" --trace bezier 1.5 0 0 1 1
fails 2 "DEPTH '9' is not a whole number from 0 to 8" "too deep a Koch curve" -- "$CGLAB" --trace koch 9
fails 2 "outside the 4x3 picture" "a seed outside the picture" -- "$CGLAB" --trace flood-fill "$tmp/box.ppm" 9 0
fails 2 "connectivity '6'" "connectivity 6" -- "$CGLAB" --trace flood-fill "$tmp/box.ppm" 1 0 6
fails 1 "nothing.ppm" "a missing picture" -- "$CGLAB" --trace flood-fill "$tmp/nothing.ppm" 1 0
fails 2 "--trace comes first" "--trace after another option" -- "$CGLAB" --fps 30 --trace koch 2
fails 1 "$tmp/no/such/dir/t.txt" "-o into a missing directory" -- "$CGLAB" --trace koch 2 -o "$tmp/no/such/dir/t.txt"

# The row limit: the first N rows, a last row saying the table was cut, the
# same on stderr, exit status 1 (and -o keeps the cut table).
"$CGLAB" --trace bresenham 0 0 2147483647 0 --max-rows 3 --format csv >"$tmp/cut" 2>"$tmp/err"
st=$?
if [ "$st" -eq 1 ] && [ "$(wc -l <"$tmp/cut")" -eq 5 ] && [ "$(sed -n 4p "$tmp/cut")" = "2,-2147483647,3,0" ] &&
	[ "$(sed -n 5p "$tmp/cut")" = "cut at 3 of 2147483647 rows (--max-rows N changes the limit),,," ] &&
	grep -q "^cglab: --trace bresenham: the table was cut at 3 of 2147483647 rows" "$tmp/err"; then
	ok "--max-rows 3 cuts a long CSV table, says so in its last row and on stderr, exits 1"
else
	bad "--max-rows 3: status $st, table $(cat "$tmp/cut"), stderr $(cat "$tmp/err")"
fi
"$CGLAB" --trace bresenham 0 0 2147483647 0 --max-rows 2 --format md -o "$tmp/cut.md" 2>"$tmp/err"
st=$?
[ "$st" -eq 1 ] && [ "$(tail -n 1 "$tmp/cut.md")" = "| cut at 2 of 2147483647 rows (--max-rows N changes the limit) | | | |" ] &&
	ok "-o keeps a table cut at --max-rows, its last Markdown row says so" ||
	bad "-o with --max-rows 2: status $st, $(cat "$tmp/cut.md" "$tmp/err")"
# The default limit is 10^6 rows: a line of 2^31 - 1 pixels gives the first
# million and the cut row (the text table streams them, measuring its
# columns on the first rows: no pass over the rows before the first is
# written, so 2^31 rows cannot take a minute of CPU first).
( ulimit -t 60; "$CGLAB" --trace bresenham 0 0 2147483647 0 >"$tmp/long" 2>"$tmp/err" )
st=$?
[ "$st" -eq 1 ] && [ "$(grep -c '^ *[0-9]' "$tmp/long")" -eq 1000000 ] &&
	[ "$(tail -n 1 "$tmp/long")" = "(cut at 1000000 of 2147483647 rows (--max-rows N changes the limit))" ] &&
	ok "the default limit: 10^6 rows of a line 2^31 - 1 long, then the cut" ||
	bad "the default limit: status $st, $(tail -n 2 "$tmp/long") $(cat "$tmp/err")"
( ulimit -t 20; "$CGLAB" --trace dda 0 0 2147483647 1 --max-rows 1000000000000 | head -n 12 >"$tmp/head" )
[ "$(wc -l <"$tmp/head")" -eq 12 ] && ok "a text table of 2^31 rows streams: its first rows come at once" ||
	bad "a long text table did not stream: $(cat "$tmp/head")"
# A seed fill records at most --max-rows pixels (its memory is bounded by
# the limit, not by the region), and says the fill went on.
printf 'P6\n300 300\n255\n' >"$tmp/empty.ppm"
head -c 270000 /dev/zero >>"$tmp/empty.ppm"
"$CGLAB" --trace flood-fill "$tmp/empty.ppm" 5 5 --max-rows 1000 --format csv >"$tmp/ff" 2>"$tmp/err"
st=$?
[ "$st" -eq 1 ] && [ "$(wc -l <"$tmp/ff")" -eq 1002 ] &&
	[ "$(tail -n 1 "$tmp/ff")" = '"cut at 1000 rows, the run goes on (--max-rows N changes the limit)",,,,' ] &&
	ok "a flood fill of 90000 pixels stops at --max-rows 1000, saying the fill goes on" ||
	bad "flood fill --max-rows 1000: status $st, $(tail -n 1 "$tmp/ff") $(cat "$tmp/err")"
fails 2 "bad --max-rows '0'" "--max-rows 0" -- "$CGLAB" --trace koch 2 --max-rows 0
fails 2 "bad --max-rows '1e6'" "--max-rows 1e6" -- "$CGLAB" --trace koch 2 --max-rows 1e6

# The pipeline: a triangle cut by x >= -0.25 and x <= 0.25 is the pentagon
# worked by hand in tests/test_pipeline.c; viewport 0 0 8 8 maps x = 0.25 to 5
# and y = -0.5 to 2 (GL's window frame, y up); the clipped vertices' colours
# stay real until the fragments (no rounding to 8 bits).
if "$CGLAB" --trace pipeline GL_TRIANGLES smooth viewport 0 0 8 8 plane 1 0 0 0.25 \
	plane -1 0 0 0.25 --format csv -- -0.5 -0.5 c80000 0.5 -0.5 00c800 0 0.5 0000c8 \
	>"$tmp/pipe.csv" 2>"$tmp/err"; then
	rows=$(grep -c '^1,[1-5],"*\(new\|input\)' "$tmp/pipe.csv")
	if [ "$rows" -eq 5 ] &&
		grep -q '^1,1,"new: plane user 1, t = 0.5",.*"(100, 0, 100)"$' "$tmp/pipe.csv" &&
		grep -q '^1,3,"new: plane user 2, .*"(5, 2)","(5, 2)","(50, 150, 0)"$' "$tmp/pipe.csv" &&
		grep -q '^1,5,input 3,.*"(4, 6)","(4, 6)","(0, 0, 200)"$' "$tmp/pipe.csv"; then
		ok "pipeline: a triangle and two planes make the pentagon"
	else
		bad "pipeline: not the pentagon: $(cat "$tmp/pipe.csv")"
	fi
else
	bad "pipeline: failed: $(cat "$tmp/err")"
fi
# Points at the floor of their window coordinates: (7.96, 7.96) and (0.04, 0.04)
# are fragments (7, 7) and (0, 0) of an 8x8 viewport (the old rounding lost both).
"$CGLAB" --trace pipeline GL_POINTS viewport 0 0 8 8 --format csv -- 0.99 0.99 ffffff -0.99 -0.99 ff0000 \
	>"$tmp/points.csv" 2>"$tmp/err"
grep -q '^1,1,7,7,FFFFFF,255$' "$tmp/points.csv" && grep -q '^2,2,0,0,FF0000,255$' "$tmp/points.csv" &&
	ok "pipeline: points at floor(x_w), floor(y_w)" || bad "pipeline points: $(cat "$tmp/points.csv" "$tmp/err")"
# A flat GL_LINE_LOOP's closing segment (v2 -> v0) takes v0's colour, as GL's provoking vertex.
"$CGLAB" --trace pipeline GL_LINE_LOOP flat --format csv -- -0.5 -0.5 ff0000 0.5 -0.5 00ff00 0 0.5 0000ff \
	>"$tmp/loop.csv" 2>"$tmp/err"
closing=$(grep -c '^[0-9]*,3,[0-9]*,[0-9]*,FF0000,255$' "$tmp/loop.csv")
others=$(grep -c '^[0-9]*,3,[0-9]*,[0-9]*,[0-9A-F]*,255$' "$tmp/loop.csv")
[ "$closing" -gt 20 ] && [ "$closing" -eq "$others" ] &&
	ok "pipeline: the loop's closing segment in the first vertex's colour" ||
	bad "pipeline loop: $closing of $others closing fragments red: $(cat "$tmp/err")"
fails 2 "unknown primitive 'GL_CUBES'" "pipeline: an unknown primitive" -- "$CGLAB" --trace pipeline GL_CUBES -- 0 0 ffffff
fails 2 "unknown state 'wide'" "pipeline: an unknown state" -- "$CGLAB" --trace pipeline points wide -- 0 0 ffffff
fails 2 "expected '--'" "pipeline: no vertices" -- "$CGLAB" --trace pipeline points smooth
fails 2 "line-width '17' is not a whole number from 1 to 16" "pipeline: too wide a line" -- "$CGLAB" --trace pipeline lines line-width 17 -- 0 0 ffffff 1 1 ffffff
fails 2 "at most 6 clip planes" "pipeline: a seventh plane" -- "$CGLAB" --trace pipeline points plane 1 0 0 0 plane 1 0 0 0 plane 1 0 0 0 plane 1 0 0 0 plane 1 0 0 0 plane 1 0 0 0 plane 1 0 0 0 -- 0 0 ffffff
fails 2 "colour 'red' is not a colour RRGGBB" "pipeline: a named colour" -- "$CGLAB" --trace pipeline points -- 0 0 red

# The README's worked example is what cglab prints: the block after the
# command line "$ cglab --trace bresenham 20 10 30 18", up to the fence.
readme=${top_srcdir:-.}/README.md
sed -n '/^\$ cglab --trace bresenham 20 10 30 18$/,/^```$/p' "$readme" | sed '1d;$d' >"$tmp/readme"
if [ -s "$tmp/readme" ]; then
	same "$tmp/readme" "the README's table of (20,10)-(30,18)" -- "$CGLAB" --trace bresenham 20 10 30 18
else
	bad "the README has no table of cglab --trace bresenham 20 10 30 18"
fi

summary
