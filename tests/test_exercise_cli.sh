#!/bin/sh
# cglab --exercise as a teacher's script meets it: every task's key is the
# --trace table of that task, and answer tables are marked with exit status
# 0 (all right), 1 (some wrong) or 2 (a malformed or missing row, each named
# with the file and its line).  Prints "N passed, N failed".  The
# algorithms' marking checks below are written alike on purpose: each holds
# its own task, its own answer files and the marks expected of them.
. "$(dirname "$0")/harness.sh"

# task_args ALGO SEED [OPTION...]: the task's --trace arguments, from the
# line of --task that gives them (a fill's picture written with --picture).
task_args() {
	algo=$1 seed=$2
	shift 2
	"$CGLAB" --exercise "$algo" --seed "$seed" --task "$@" | sed -n 's/^(cglab --trace [a-z-]* \(.*\))$/\1/p'
}

# The key of each task of a class of 60 equals cglab --trace's CSV of that
# task (a fill's on the picture --picture writes).
for algo in bresenham dda circle bresenham-circle cohen-sutherland liang-barsky \
	sutherland-hodgman scanline koch bezier transform pipeline flood-fill boundary-fill span-flood-fill; do
	differ=""
	for seed in $(seq 1 60); do
		case $algo in
		*-fill) args=$(task_args "$algo" "$seed" --picture "$tmp/p.ppm") ;;
		*) args=$(task_args "$algo" "$seed") ;;
		esac
		# shellcheck disable=SC2086 # the arguments are words
		"$CGLAB" --trace "$algo" $args --format csv >"$tmp/trace.csv" 2>&1
		# Bezier's key is the first table, the levels (the Bernstein table is no question).
		if [ "$algo" = bezier ]; then
			sed '/^$/,$d' "$tmp/trace.csv" >"$tmp/levels.csv" && mv "$tmp/levels.csv" "$tmp/trace.csv"
		fi
		# The pipeline's is its first two tables, the vertices' (the fragments are no question).
		if [ "$algo" = pipeline ]; then
			awk '$0 == "" { blank++ } blank < 2' "$tmp/trace.csv" >"$tmp/vertices.csv" &&
				mv "$tmp/vertices.csv" "$tmp/trace.csv"
		fi
		"$CGLAB" --exercise "$algo" --seed "$seed" --key >"$tmp/key.csv" 2>&1
		if [ -z "$args" ] || ! cmp -s "$tmp/trace.csv" "$tmp/key.csv"; then
			differ="$differ $seed"
		fi
	done
	check "$algo: the key of seeds 1-60 is --trace's table${differ:+ (not for seeds$differ)}" \
		'[ -z "$differ" ]'
done

# marks WANT FILE ALGO SEED DESCRIPTION: marks FILE, expecting exit status WANT.
marks() {
	exits "$1" "$5" "$CGLAB" --exercise "$3" --seed "$4" --answers "$2"
}
# has PATTERN DESCRIPTION: the last marking's output holds a line matching PATTERN.
has() {
	if grep -q -- "$1" "$tmp/out"; then ok "$2"; else bad "$2: no '$1' in: $(cat "$tmp/out")"; fi
}
# hasnt PATTERN DESCRIPTION: it holds none.
hasnt() {
	if grep -q -- "$1" "$tmp/out"; then bad "$2: '$1' in: $(cat "$tmp/out")"; else ok "$2"; fi
}

# Bresenham, seed 2: (35, 11) to (19, 23), a tie (p = 0) at k = 1 and k = 5.
"$CGLAB" --exercise bresenham --seed 2 --key >"$tmp/b.csv"
if marks 0 "$tmp/b.csv" bresenham 2 "the key itself"; then
	has "^$tmp/b.csv: 16 of 16 rows right, 0 wrong, 0 missing, 0 malformed$" "the key: all right"
fi

# A student's slip at k = 2 (y 22 for 21), saved by a spreadsheet (CRLF, a
# byte order mark, a cell in quotes).
sed -e '1s/^/\xef\xbb\xbf/' -e '4s/,21$/,22/' -e '3s/,\([0-9]*\)$/,"\1"/' -e 's/$/\r/' \
	"$tmp/b.csv" >"$tmp/wrong.csv"
if marks 1 "$tmp/wrong.csv" bresenham 2 "a wrong row"; then
	has "^$tmp/wrong.csv:4: row k = 2: wrong: y is 22, the key has 21$" "the wrong row named"
	has "15 of 16 rows right, 1 wrong" "the wrong row counted"
fi

# The tie at k = 1 taken the other way, p > 0 stepping diagonally: (21, 22),
# and the rows after it on that walk (p = 24, 16, 8, 0, 24, ...).
awk -F, 'BEGIN { OFS = "," }
	NR == 1 { print; next }
	NR == 2 { x = 19; y = 23; dx = 16; dy = 12; p = 2 * dy - dx }
	{ x++; if (p > 0) y--; print NR - 2, p, x, y; p += p > 0 ? 2 * dy - 2 * dx : 2 * dy }' \
	"$tmp/b.csv" >"$tmp/tie.csv"
check "the other tie rule's table differs from the key" '! cmp -s "$tmp/tie.csv" "$tmp/b.csv"'
if marks 0 "$tmp/tie.csv" bresenham 2 "ties taken the other way"; then
	has "^$tmp/tie.csv:3: row k = 1: right, the tie taken the other way$" "the tie named"
	has "16 of 16 rows right (" "every row of the other tie rule right"
fi

# The DDA's .5 rounded down: seed 3's k = 6, x = 39.5, px 39 for 40; and two decimals.
"$CGLAB" --exercise dda --seed 3 --key >"$tmp/d.csv"
sed -e '8s/^6,39.5,28,40,28$/6,39.5,28,39,28/' -e '3s/37.416666666667/37.42/' "$tmp/d.csv" >"$tmp/dtie.csv"
if marks 0 "$tmp/dtie.csv" dda 3 "a DDA tie rounded down, two decimals"; then
	has "^$tmp/dtie.csv:8: row k = 6: right, the tie taken the other way$" "the DDA tie named"
fi
sed -e '8s/^6,39.5,28,40,28$/6,39.5,28,38,28/' -e '3s/37.416666666667/37.4/' "$tmp/d.csv" >"$tmp/dbad.csv"
if marks 1 "$tmp/dbad.csv" dda 3 "a DDA pixel two off, a real one decimal"; then
	has "^$tmp/dbad.csv:8: row k = 6: wrong: px is 38, the key has 40 (a tie: or 39)$" "the pixel named"
	has "^$tmp/dbad.csv:3: row k = 1: wrong: x is 37.4, the key has 37.416666666667$" "the real named"
fi

# The midpoint circle, seed 1: r = 14, p = 0 at k = 7.  A student's "p <= 0: E"
# takes (8, 12) there and goes on from it (p = 17, then SE to (9, 11) ...).
"$CGLAB" --exercise circle --seed 1 --key >"$tmp/c.csv"
awk -F, 'BEGIN { OFS = "," }
	NR == 1 { print; next }
	NR == 2 { x = 0; y = 14; p = 1 - y }
	{ pk = p; x++; if (p > 0) y--; p += 2 * x + 1 - (pk > 0 ? 2 * y : 0); print NR - 2, pk, x, y, 2 * x, 2 * y }' \
	"$tmp/c.csv" >"$tmp/ctie.csv"
check "the circle's other tie rule differs from the key" '! cmp -s "$tmp/ctie.csv" "$tmp/c.csv"'
if marks 0 "$tmp/ctie.csv" circle 1 "a circle's p = 0 taken E"; then
	has "^$tmp/ctie.csv:9: row k = 7: right, the tie taken the other way$" "the circle's tie named"
	has "10 of 10 rows right (1 with a tie" "every row of the circle's other rule right"
fi
sed -e '9s/^7,0,8,11,16,22$/7,0,8,10,16,20/' "$tmp/c.csv" >"$tmp/cbad.csv"
if marks 1 "$tmp/cbad.csv" circle 1 "a circle's p = 0 row with neither candidate"; then
	has "^$tmp/cbad.csv:9: row k = 7: wrong: y is 10, the key has 11 (a tie: or 12)$" "the circle's tie offered"
fi

# Malformed rows, each named with its line, and missing rows named; nothing scored silently.
{
	echo "k,p,x,y"
	echo "0,8,20,22"          # right
	echo "1,0,21"             # 3 cells
	echo "2,-8,22,x"          # not a number
	echo "3,16,23,"           # empty
	echo "4,8,24,19"          # right
	echo "4,8,24,19"          # again
	echo "99,0,0,0"           # no such row
	echo '6,"-8,26,18'        # a quote not closed
	echo "7,-16,27,18"        # wrong
} >"$tmp/bad.csv"
if marks 2 "$tmp/bad.csv" bresenham 2 "malformed and missing rows"; then
	has "^$tmp/bad.csv:3: malformed: row k = 1: expected 4 cells (k,p,x,y), got 3$" "too few cells"
	has "^$tmp/bad.csv:4: malformed: row k = 2: y 'x' is not a number$" "not a number"
	has "^$tmp/bad.csv:5: malformed: row k = 3: y is empty$" "an empty cell"
	has "^$tmp/bad.csv:7: malformed: row k = 4 again (first on line 6)$" "a row twice"
	has "^$tmp/bad.csv:8: malformed: k '99' is not a row of this task (0 to 15)$" "no such row"
	has "^$tmp/bad.csv:9: malformed: cell 2: a quote is not closed$" "an open quote"
	has "^$tmp/bad.csv:10: row k = 7: wrong: p is -16, the key has 16$" "a wrong row among them"
	hasnt "^$tmp/bad.csv: row k = 1 is missing$" "a row with too few cells is not missing too"
	has "^$tmp/bad.csv: row k = 15 is missing$" "the last row missing"
	has "^$tmp/bad.csv: 1 of 16 rows right, 1 wrong, 10 missing, 6 malformed$" "the summary"
fi

# Cohen-Sutherland, seed 1: (10, 40) to (19, 5) against x 18..47, y 19..37,
# both endpoints outside, clipped at the top and the left, then rejected.
# A student's table typed by hand: endpoints to two decimals, words in
# capitals, the rows out of order.
"$CGLAB" --exercise cohen-sutherland --seed 1 --task >"$tmp/cs.task"
check "cohen-sutherland seed 1 is the task above" \
	'grep -q "^Clip the line from (10, 40) to (19, 5) to the window x 18..47, y 19..37 by Cohen-Sutherland.$" "$tmp/cs.task" &&
	 grep -q "^3 rows (12 steps): iter,p0,p1,code0,code1,and,boundary,new endpoint,verdict$" "$tmp/cs.task"'
cat >"$tmp/cs.csv" <<'EOF'
iter,p0,p1,code0,code1,and,boundary,new endpoint,verdict
1,"(10, 40)","(19, 5)",1001,0100,0000,top y = 37,"p0 = (10.77, 37)",CONTINUE
3,"(18, 8.89)","(19, 5)",0100,0100,0100,-,-,REJECT
2,"(10.77, 37)","(19, 5)",0001,0100,0000,Left x = 18,"p0 = (18, 8.89)",continue
EOF
if marks 0 "$tmp/cs.csv" cohen-sutherland 1 "cohen-sutherland: a hand-typed right table"; then
	has "^$tmp/cs.csv: 3 of 3 rows right, 0 wrong, 0 missing, 0 malformed$" "cohen-sutherland: all right"
fi
# An outcode's bits the wrong way round, an endpoint 0.03 off, and a row 0 for the first iteration.
cat >"$tmp/cs-bad.csv" <<'EOF'
iter,p0,p1,code0,code1,and,boundary,new endpoint,verdict
0,"(10, 40)","(19, 5)",1001,0100,0000,top y = 37,"p0 = (10.77, 37)",continue
2,"(10.77, 37)","(19, 5)",1000,0100,0000,left x = 18,"p0 = (18, 8.89)",continue
3,"(18, 8.92)","(19, 5)",0100,0100,0100,-,-,reject
EOF
if marks 2 "$tmp/cs-bad.csv" cohen-sutherland 1 "cohen-sutherland: wrong, malformed and missing rows"; then
	has "^$tmp/cs-bad.csv:2: malformed: iter '0' is not a row of this task (1 to 3)$" "a row 0 named, the rows' range given"
	has "^$tmp/cs-bad.csv: row iter = 1 is missing$" "the first iteration missing"
	has "^$tmp/cs-bad.csv:3: row iter = 2: wrong: code0 is 1000, the key has 0001$" "the wrong outcode named"
	has "^$tmp/cs-bad.csv:4: row iter = 3: wrong: p0 is (18, 8.92), the key has (18, 8.88888888888889)$" "the endpoint past 0.01 named"
	has "^$tmp/cs-bad.csv: 0 of 3 rows right, 2 wrong, 1 missing, 1 malformed$" "cohen-sutherland: the summary"
fi

# An outcode is four bits: iteration 2's code0 0001 written 1 (a spreadsheet
# drops the 0s) is wrong, and the message says why.
sed -e '4s/,0001,0100,/,1,0100,/' "$tmp/cs.csv" >"$tmp/cs-bits.csv"
if marks 1 "$tmp/cs-bits.csv" cohen-sutherland 1 "cohen-sutherland: an outcode of one digit"; then
	has "^$tmp/cs-bits.csv:4: row iter = 2: wrong: code0 is 1, the key has 0001 (an outcode is four bits, TBRL)$" "the short outcode named"
fi

# Liang-Barsky, seed 3: the note column states the rule a boundary applies
# ("leaving: u2 = min(u2, r)"), given, not asked: its cells empty or
# anything are right; a wrong u1 beside an empty note still wrong.
"$CGLAB" --exercise liang-barsky --seed 3 --key >"$tmp/lb-key.csv"
sed -e 's/,"[^"]*"$/,/' -e '4s/,$/,u1 stays/' "$tmp/lb-key.csv" >"$tmp/lb.csv"
if marks 0 "$tmp/lb.csv" liang-barsky 3 "liang-barsky: the note cells empty or anything"; then
	check "liang-barsky: the test's file has the note cells empty" \
		'grep -q "^1,left,48,38,0.7916666666666666,0,0.7916666666666666,$" "$tmp/lb.csv" && grep -q ",u1 stays$" "$tmp/lb.csv"'
	has "^$tmp/lb.csv: 4 of 4 rows right, 0 wrong, 0 missing, 0 malformed$" "liang-barsky: the note not marked"
fi
sed -e '3s/^2,right,-48,-8,0.16666666666666666,0.16666666666666666,/2,right,-48,-8,0.16666666666666666,0.2,/' \
	"$tmp/lb.csv" >"$tmp/lb-wrong.csv"
if marks 1 "$tmp/lb-wrong.csv" liang-barsky 3 "liang-barsky: a wrong u1 beside an empty note"; then
	has "^$tmp/lb-wrong.csv:3: row k = 2: wrong: u1 is 0.2, the key has 0.16666666666666666$" "liang-barsky: the wrong u1 named, not the note"
fi

# The boundary named as a student may name it: the line (x = xmin, Hearn
# and Baker's x = xwmin) or with the window's value (x 19..49, y 12..30),
# or the word and the line, case and blanks aside; another boundary's line
# is wrong.
sed -e '2s/,left,/,X = XMIN,/' -e '3s/,right,/,x=49,/' -e '4s/,bottom,/,Bottom: y = y_wmin,/' \
	-e '5s/,top,/,top y = 30,/' "$tmp/lb-key.csv" >"$tmp/lb-names.csv"
if marks 0 "$tmp/lb-names.csv" liang-barsky 3 "liang-barsky: the boundaries by their lines"; then
	check "liang-barsky: the test's file names no boundary by its word alone" '! grep -q ",\(left\|right\|bottom\|top\)," "$tmp/lb-names.csv"'
	has "^$tmp/lb-names.csv: 4 of 4 rows right, 0 wrong, 0 missing, 0 malformed$" "liang-barsky: every name right"
fi
sed -e '3s/,x=49,/,x = xmin,/' "$tmp/lb-names.csv" >"$tmp/lb-names-wrong.csv"
if marks 1 "$tmp/lb-names-wrong.csv" liang-barsky 3 "liang-barsky: the right boundary named x = xmin"; then
	has "^$tmp/lb-names-wrong.csv:3: row k = 2: wrong: boundary is x = xmin, the key has right$" "liang-barsky: the wrong line named"
fi

# Koch, seed 2: depth 3 on 27; the total length at depth 3 is 64 (the key's
# 63.999999999999986 is the sum in doubles), a segment count wrong.
"$CGLAB" --exercise koch --seed 2 --key | sed -e 's/,63.999999999999986,/,64,/' -e '4s/^2,16,/2,12,/' >"$tmp/koch.csv"
if marks 1 "$tmp/koch.csv" koch 2 "koch: a whole total length, a wrong count"; then
	has "^$tmp/koch.csv:4: row n = 2: wrong: segments is 12, the key has 16$" "the segment count named"
	has "^$tmp/koch.csv: 3 of 4 rows right, 1 wrong" "the whole 64 right"
fi

# Bezier, seed 2: t = 0.5, six control points.  Worked by hand to two
# decimals (level 4's 15.5625 as 15.56, the point 19.28125 as 19.28), the
# rows in reverse order; then one point of level 2 halved the wrong way.
cat >"$tmp/bz.csv" <<'EOF'
level,points
5,"(19.28, 20.28)"
4,"(23, 20.63) (15.56, 19.94)"
3,"(27.88, 19.5) (18.13, 21.75) (13, 18.13)"
2,"(32.75, 16) (23, 23) (13.25, 20.5) (12.75, 15.75)"
1,"(34, 11.5) (31.5, 20.5) (14.5, 25.5) (12, 15.5) (13.5, 16)"
0,"(32, 4) (36, 19) (27, 22) (2, 29) (22, 2) (5, 30)"
EOF
if marks 0 "$tmp/bz.csv" bezier 2 "bezier: a hand-worked table to two decimals"; then
	has "^$tmp/bz.csv: 6 of 6 rows right, 0 wrong" "bezier: every level right"
fi
# Level 0, the control points, is given by the statement: a table without it is whole.
grep -v '^0,' "$tmp/bz.csv" >"$tmp/bz-given.csv"
if marks 0 "$tmp/bz-given.csv" bezier 2 "bezier: level 0 left out, as the sheet gives it"; then
	has "^$tmp/bz-given.csv: 5 of 5 rows right, 0 wrong, 0 missing" "bezier: the given row not missing"
fi
sed -e 's/(23, 23) (13.25/(23, 21.5) (13.25/' "$tmp/bz.csv" >"$tmp/bz-bad.csv"
if marks 1 "$tmp/bz-bad.csv" bezier 2 "bezier: a wrong point"; then
	has "^$tmp/bz-bad.csv:5: row level = 2: wrong: points is (32.75, 16) (23, 21.5) (13.25, 20.5) (12.75, 15.75), the key has (32.75, 16) (23, 23) (13.25, 20.5) (12.75, 15.75)$" "bezier: the wrong level named"
fi

# A points cell that is no points at all is malformed, named: "abc", and
# bare numbers without the key's brackets.
sed -e 's/^3,.*$/3,abc/' -e 's/^2,.*$/2,"32.75 16 23 23 13.25 20.5 12.75 15.75"/' "$tmp/bz.csv" >"$tmp/bz-abc.csv"
if marks 2 "$tmp/bz-abc.csv" bezier 2 "bezier: a points cell that is not points"; then
	has "^$tmp/bz-abc.csv:4: malformed: row level = 3: points 'abc' is not points, (x, y) (x, y) \.\.\.$" "bezier: abc named malformed"
	has "^$tmp/bz-abc.csv:5: malformed: row level = 2: points '32.75 16 23 23 13.25 20.5 12.75 15.75' is not points, " "bezier: bare numbers named malformed"
	has "^$tmp/bz-abc.csv: 4 of 6 rows right, 0 wrong, 0 missing, 2 malformed$" "bezier: the summary, nothing wrong"
fi

# The same slip carried on: levels 3 to 5 worked to two decimals from the
# wrong level 2 (23.01 is 23.005 rounded up) are right; level 2 alone is
# wrong.  Then level 3 wrong from both: the message gives the level worked
# from the student's level 2 beside the key's; level 4, not worked from
# that level 3 as written, is wrong too, and level 5, worked from level 4,
# right.
cat >"$tmp/bz-carried.csv" <<'EOF'
level,points
0,"(32, 4) (36, 19) (27, 22) (2, 29) (22, 2) (5, 30)"
1,"(34, 11.5) (31.5, 20.5) (14.5, 25.5) (12, 15.5) (13.5, 16)"
2,"(32.75, 16) (23, 21.5) (13.25, 20.5) (12.75, 15.75)"
3,"(27.88, 18.75) (18.13, 21) (13, 18.13)"
4,"(23.01, 19.88) (15.57, 19.57)"
5,"(19.29, 19.73)"
EOF
if marks 1 "$tmp/bz-carried.csv" bezier 2 "bezier: a slip carried on"; then
	has "^$tmp/bz-carried.csv:4: row level = 2: wrong: " "bezier: the slip's level wrong"
	has "^$tmp/bz-carried.csv: 5 of 6 rows right, 1 wrong" "bezier: the levels worked from the slip right"
fi
sed -e '5s/(27.88, 18.75)/(27, 18.75)/' "$tmp/bz-carried.csv" >"$tmp/bz-both.csv"
if marks 1 "$tmp/bz-both.csv" bezier 2 "bezier: a level wrong both ways"; then
	has "^$tmp/bz-both.csv:5: row level = 3: wrong: points is (27, 18.75) (18.13, 21) (13, 18.13), the key has (27.875, 19.5) (18.125, 21.75) (13, 18.125) (from your level 2: (27.875, 18.75) (18.125, 21) (13, 18.125))$" "bezier: the level from the student's named"
	has "^$tmp/bz-both.csv:6: row level = 4: wrong: " "bezier: level 4, not worked from level 3 as written, wrong"
	has "^$tmp/bz-both.csv: 3 of 6 rows right, 3 wrong" "bezier: level 5, worked from level 4, right"
fi

# Transform, seed 2: four steps on a triangle, two tables in one file (the
# steps' matrices, then the vertices), the columns as --task gives them.
"$CGLAB" --exercise transform --seed 2 --task >"$tmp/t.task"
check "transform seed 2 is the task above, its two tables' columns given" \
	'grep -q "^Transform the polygon (6, 12), (4, 9), (13, 6) by a scaling with sx = 0.5, sy = -1 about (0, 2), then a scaling with sx = 0.5, sy = 3 about (6, 4), then a rotation through 270 degrees anticlockwise about the origin, then a reflection in the line x = 11: " "$tmp/t.task" &&
	 grep -q "^4 rows (14 steps): k,step,matrix,product; then 3 rows: i,x,y,x'"'"',y'"'"'$" "$tmp/t.task"'
"$CGLAB" --exercise transform --seed 2 --key >"$tmp/t.csv"
if marks 0 "$tmp/t.csv" transform 2 "transform: the key itself"; then
	has "^$tmp/t.csv: 7 of 7 rows right, 0 wrong, 0 missing, 0 malformed$" "transform: every step and vertex right"
fi
# Typed by hand: no blank line between the tables, the matrices spaced
# otherwise, -4.5 as -4.50, the headers in capitals, the vertices in
# reverse order.
cat >"$tmp/t-hand.csv" <<'EOF'
k,step,matrix,product
1,"scale-about 0.5 -1 about (0, 2) = T(0, 2) S(0.5, -1) T(0, -2)","[ 0.5 0 0 ; 0 -1 4 ; 0 0 1 ]",[0.5 0 0; 0 -1 4; 0 0 1]
2,"scale-about 0.5 3 about (6, 4) = T(6, 4) S(0.5, 3) T(-6, -4)",[0.5 0 3; 0 3 -8; 0 0 1],[0.25 0 3; 0 -3 4; 0 0 1]
3,rotate 270,[0 1 0; -1 0 0; 0 0 1],[0 -3 4; -0.25 0 -3; 0 0 1]
4,"reflect-line through (11, 0) and (11, 1)",[-1 0 22; 0 1 0; 0 0 1],[0 3 18; -0.25 0 -3; 0 0 1]
I,X,Y,X',Y'
3,13,6,36,-6.25
2,4,9,45,-4
1,6,12,54,-4.50
EOF
if marks 0 "$tmp/t-hand.csv" transform 2 "transform: a hand-typed right file"; then
	has "^$tmp/t-hand.csv: 7 of 7 rows right, 0 wrong, 0 missing, 0 malformed$" "transform: the hand-typed file all right"
fi
# The step column is given, not asked: a step's cell empty, abbreviated
# or anything is right when its matrix and product are; a wrong matrix
# beside an abbreviated step still wrong.
sed -e 's/^1,"[^"]*",/1,,/' -e 's/^2,"[^"]*",/2,scale-about,/' -e 's/^3,rotate 270,/3,  ,/' \
	"$tmp/t.csv" >"$tmp/t-nosteps.csv"
if marks 0 "$tmp/t-nosteps.csv" transform 2 "transform: the step cells empty or abbreviated"; then
	has "^$tmp/t-nosteps.csv: 7 of 7 rows right, 0 wrong, 0 missing, 0 malformed$" "transform: the step column not marked"
fi
# The vertices' x and y are given too (the statement's polygon): empty or
# anything, the vertex rows are right when x' and y' are.
sed -e 's/^\([0-9]*\),[0-9.-]*,[0-9.-]*,\([0-9.-]*,[0-9.-]*\)$/\1,,,\2/' -e '/^i,/,$s/^3,,,/3,99,x,/' \
	"$tmp/t.csv" >"$tmp/t-noxy.csv"
if marks 0 "$tmp/t-noxy.csv" transform 2 "transform: the vertices' x and y empty or anything"; then
	check "transform: the test's file has the x and y cells empty" 'grep -q "^1,,,54,-4.5$" "$tmp/t-noxy.csv" && grep -q "^3,99,x," "$tmp/t-noxy.csv"'
	has "^$tmp/t-noxy.csv: 7 of 7 rows right, 0 wrong, 0 missing, 0 malformed$" "transform: x and y not marked"
fi
sed -e 's/^4,"[^"]*",\[-1 0 22;/4,reflect,[1 0 22;/' "$tmp/t.csv" >"$tmp/t-nostep-wrong.csv"
if marks 1 "$tmp/t-nostep-wrong.csv" transform 2 "transform: an abbreviated step with a wrong matrix"; then
	has "^$tmp/t-nostep-wrong.csv:5: row k = 4: wrong: matrix is \[1 0 22; 0 1 0; 0 0 1\], the key has \[-1 0 22; 0 1 0; 0 0 1\]$" "transform: the wrong matrix named, not the step"
	has "^$tmp/t-nostep-wrong.csv: 6 of 7 rows right, 1 wrong, 0 missing, 0 malformed$" "transform: the wrong matrix counted"
fi
# A product's entry wrong (step 3's -0.25 as 0.25) and a vertex's y' wrong.
sed -e '4s/,\[0 -3 4; -0.25 0 -3; 0 0 1\]$/,[0 -3 4; 0.25 0 -3; 0 0 1]/' -e 's/^2,4,9,45,-4$/2,4,9,45,4/' \
	"$tmp/t.csv" >"$tmp/t-wrong.csv"
if marks 1 "$tmp/t-wrong.csv" transform 2 "transform: a wrong product and a wrong vertex"; then
	has "^$tmp/t-wrong.csv:4: row k = 3: wrong: product is \[0 -3 4; 0.25 0 -3; 0 0 1\], the key has \[0 -3 4; -0.25 0 -3; 0 0 1\]$" "transform: the wrong product named"
	has "^$tmp/t-wrong.csv:9: row i = 2: wrong: y' is 4, the key has -4$" "transform: the wrong vertex named"
	has "^$tmp/t-wrong.csv: 5 of 7 rows right, 2 wrong, 0 missing, 0 malformed$" "transform: the wrong rows counted"
fi
# The vertices' header written wrong (the rows after it still read as
# vertices), a vertex row of four cells, a step row missing.
sed -e '3d' -e "s/^i,x,y,x',y'\$/i,x,y,x1,y1/" -e 's/^3,13,6,36,-6.25$/3,13,6,36/' \
	"$tmp/t.csv" >"$tmp/t-bad.csv"
if marks 2 "$tmp/t-bad.csv" transform 2 "transform: a header written wrong, a short row, a missing step"; then
	has "^$tmp/t-bad.csv:6: malformed: expected the header i,x,y,x',y', the key's next table's columns$" "transform: the vertices' header named"
	has "^$tmp/t-bad.csv:9: malformed: row i = 3: expected 5 cells (i,x,y,x',y'), got 4$" "transform: the short vertex row named"
	has "^$tmp/t-bad.csv: row k = 2 is missing$" "transform: the missing step named"
	has "^$tmp/t-bad.csv: 5 of 7 rows right, 0 wrong, 1 missing, 2 malformed$" "transform: the summary"
fi
# The vertices' header left out: the first vertex row (five cells, not a
# step's four) is named where the header was expected, and it and the rows
# after it are marked as vertices (vertex 2's y' wrong).
sed -e "/^i,x,y,x',y'\$/d" -e 's/^2,4,9,45,-4$/2,4,9,45,4/' "$tmp/t.csv" >"$tmp/t-nohead.csv"
if marks 2 "$tmp/t-nohead.csv" transform 2 "transform: the vertices' header left out"; then
	check "transform: the test's file has no vertices' header" '! grep -q "^i," "$tmp/t-nohead.csv" && sed -n 7p "$tmp/t-nohead.csv" | grep -q "^1,6,12,"'
	has "^$tmp/t-nohead.csv:7: malformed: expected the header i,x,y,x',y' here, the key's next table's columns: this row of 5 cells and those after it are read as its rows$" "transform: the line of the missing header named"
	has "^$tmp/t-nohead.csv:8: row i = 2: wrong: y' is 4, the key has -4$" "transform: the vertices after it marked as vertices"
	hasnt "is missing" "transform: no table or row said missing"
	has "^$tmp/t-nohead.csv: 6 of 7 rows right, 1 wrong, 0 missing, 1 malformed$" "transform: the summary, the header counted"
fi
# A step's text typed without its quotes (five cells, a vertex row's
# number) before that step was given stays a step row, malformed, not the
# vertices' table begun.
sed -e '3s/^2,"[^"]*",/2,scale about (6, 4),/' "$tmp/t.csv" >"$tmp/t-unquoted.csv"
if marks 2 "$tmp/t-unquoted.csv" transform 2 "transform: a step typed without quotes"; then
	has "^$tmp/t-unquoted.csv:3: malformed: row k = 2: expected 4 cells (k,step,matrix,product), got 5$" "transform: the unquoted step named a step row"
	has "^$tmp/t-unquoted.csv: 6 of 7 rows right, 0 wrong, 0 missing, 1 malformed$" "transform: the vertices still read under their header"
fi
# The steps' table alone: the vertices' table named missing, and each of its rows.
sed '/^$/,$d' "$tmp/t.csv" >"$tmp/t-steps.csv"
if marks 2 "$tmp/t-steps.csv" transform 2 "transform: no vertices"; then
	has "^$tmp/t-steps.csv: the table i,x,y,x',y' is missing (no header)$" "transform: the vertices' table named missing"
	has "^$tmp/t-steps.csv: row i = 3 is missing$" "transform: a vertex named missing"
	has "^$tmp/t-steps.csv: 4 of 7 rows right, 0 wrong, 3 missing, 0 malformed$" "transform: the vertices counted missing"
fi

# The pipeline, seed 0: GL_TRIANGLES (0, 5), (1, 0), (0, 6), translate 1 4,
# glOrtho(0, 4, -6, 14), glViewport(9, 3, 193, 270).  Its two tables: the
# inputs' (eye, clip), then the vertices' after assembly (clip, NDC, window,
# fragment), whose rows are named by their vertex (all three are piece 1).
"$CGLAB" --exercise pipeline --seed 0 --task >"$tmp/p.task"
check "pipeline seed 0 is the task above, its two tables' columns given" \
	'grep -q "^Take the GL_TRIANGLES (0, 5), (1, 0), (0, 6) through the pipeline: modelview glTranslate(1, 4), glOrtho(0, 4, -6, 14, -1, 1), glViewport(9, 3, 193, 270)\." "$tmp/p.task" &&
	 grep -q "^3 rows (18 steps): i,object,eye,clip,colour; then 3 rows: piece,vertex,from,clip,NDC,window,in fragment,colour$" "$tmp/p.task"'
"$CGLAB" --exercise pipeline --seed 0 --key >"$tmp/p.csv"
if marks 0 "$tmp/p.csv" pipeline 0 "pipeline: the key itself"; then
	has "^$tmp/p.csv: 6 of 6 rows right, 0 wrong, 0 missing, 0 malformed$" "pipeline: every vertex right"
fi
# Typed by hand: the given columns (object, colour, from) left empty, the
# vertices after assembly out of order, a window coordinate 0.01 short of
# the key's 57.25, blanks of its own.
cat >"$tmp/p-hand.csv" <<'EOF'
i,object,eye,clip,colour
1,,"(1,9,0,1)","(-0.5, 0.5, 0, 1)",
2,,"(2, 4, 0, 1)","(0, 0, 0, 1)",
3,,"(1, 10, 0, 1)","(-0.50, 0.60, 0, 1)",
piece,vertex,from,clip,NDC,window,in fragment,colour
1,3,,"(-0.5, 0.6, 0, 1)","(-0.5, 0.6, 0)","(57.24, 219)","(57, 219)",
1,1,,"(-0.5, 0.5, 0, 1)","(-0.5, 0.5, 0)","(57.25, 205.5)","(57, 205)",
1,2,,"(0, 0, 0, 1)","(0, 0, 0)","(105.5, 138)","(105, 138)",
EOF
if marks 0 "$tmp/p-hand.csv" pipeline 0 "pipeline: a hand-typed right file"; then
	has "^$tmp/p-hand.csv: 6 of 6 rows right, 0 wrong, 0 missing, 0 malformed$" "pipeline: the hand-typed file all right"
fi
# The piece column is given too (the statement's primitive): a piece
# empty or another number is right.
sed -e 's/^1,3,,/,3,,/' -e 's/^1,1,,/2,1,,/' "$tmp/p-hand.csv" >"$tmp/p-piece.csv"
if marks 0 "$tmp/p-piece.csv" pipeline 0 "pipeline: the piece cells empty or another number"; then
	check "pipeline: the test's file has a piece empty and one 2" 'grep -q "^,3,," "$tmp/p-piece.csv" && grep -q "^2,1,," "$tmp/p-piece.csv"'
	has "^$tmp/p-piece.csv: 6 of 6 rows right, 0 wrong, 0 missing, 0 malformed$" "pipeline: the piece not marked"
fi
# NDC not divided right (y 0.6 written 0.7), a fragment rounded up instead
# of cut, and the eye of vertex 2 without its w.
sed -e 's/"(-0.5, 0.6, 0)","(57.24/"(-0.5, 0.7, 0)","(57.24/' -e 's/"(57, 205)"/"(58, 206)"/' \
	-e 's/^2,,"(2, 4, 0, 1)"/2,,"(2, 4, 0)"/' "$tmp/p-hand.csv" >"$tmp/p-wrong.csv"
if marks 1 "$tmp/p-wrong.csv" pipeline 0 "pipeline: a wrong NDC, fragment and eye"; then
	has "^$tmp/p-wrong.csv:3: row i = 2: wrong: eye is (2, 4, 0), the key has (2, 4, 0, 1)$" "pipeline: the wrong eye named"
	has "^$tmp/p-wrong.csv:6: row vertex = 3: wrong: NDC is (-0.5, 0.7, 0), the key has (-0.5, 0.6, 0)$" "pipeline: the wrong NDC named by its vertex"
	has "^$tmp/p-wrong.csv:7: row vertex = 1: wrong: in fragment is (58, 206), the key has (57, 205)$" "pipeline: the wrong fragment named"
	has "^$tmp/p-wrong.csv: 3 of 6 rows right, 3 wrong, 0 missing, 0 malformed$" "pipeline: the wrong rows counted"
fi
# A clip cell empty, a vertex row short, a vertex no task has, and vertex 2 left out.
sed -e 's/^1,,"(1,9,0,1)","(-0.5, 0.5, 0, 1)",$/1,,"(1,9,0,1)",,/' \
	-e 's/^1,3,,.*$/1,3,,"(-0.5, 0.6, 0, 1)"/' -e '/^1,2,,/d' "$tmp/p-hand.csv" >"$tmp/p-bad.csv"
echo '1,4,,"(0, 0, 0, 1)","(0, 0, 0)","(105.5, 138)","(105, 138)",' >>"$tmp/p-bad.csv"
if marks 2 "$tmp/p-bad.csv" pipeline 0 "pipeline: an empty cell, a short row, a row too many, a missing vertex"; then
	has "^$tmp/p-bad.csv:2: malformed: row i = 1: clip is empty$" "pipeline: the empty clip named"
	has "^$tmp/p-bad.csv:6: malformed: row vertex = 3: expected 8 cells (piece,vertex,from,clip,NDC,window,in fragment,colour), got 4$" "pipeline: the short row named by its vertex"
	has "^$tmp/p-bad.csv:8: malformed: vertex '4' is not a row of this task (1 to 3)$" "pipeline: a vertex too many named"
	has "^$tmp/p-bad.csv: row vertex = 2 is missing$" "pipeline: the missing vertex named"
	has "^$tmp/p-bad.csv: 3 of 6 rows right, 0 wrong, 1 missing, 3 malformed$" "pipeline: the summary"
fi
# The inputs' table alone: the vertices' table named missing, and each of its rows.
sed '/^$/,$d' "$tmp/p.csv" >"$tmp/p-in.csv"
if marks 2 "$tmp/p-in.csv" pipeline 0 "pipeline: no vertices after assembly"; then
	has "^$tmp/p-in.csv: the table piece,vertex,from,clip,NDC,window,in fragment,colour is missing (no header)$" "pipeline: the second table named missing"
	has "^$tmp/p-in.csv: row vertex = 3 is missing$" "pipeline: its vertex named missing"
	has "^$tmp/p-in.csv: 3 of 6 rows right, 0 wrong, 3 missing, 0 malformed$" "pipeline: the summary without it"
fi

# The fills' pictures: --picture writes the task's P6 picture, which --task
# names in its --trace command; without it --task says how to write it.
if exits 0 "flood-fill: --picture alone" "$CGLAB" --exercise flood-fill --seed 1 --picture "$tmp/f.ppm"; then
	check "flood-fill: --picture writes a 10x8 P6 picture and nothing else" \
		'[ ! -s "$tmp/out" ] && [ "$(head -c 12 "$tmp/f.ppm" | tr "\n" " ")" = "P6 10 8 255 " ] &&
		 [ "$(wc -c <"$tmp/f.ppm")" -eq $((12 + 10 * 8 * 3)) ]'
fi
if exits 0 "flood-fill: --task --picture" "$CGLAB" --exercise flood-fill --seed 1 --task --picture "$tmp/g.ppm"; then
	check "flood-fill seed 1: the task names the picture written" \
		'grep -q "^(cglab --trace flood-fill $tmp/g.ppm 7 3 8)$" "$tmp/out" && cmp -s "$tmp/f.ppm" "$tmp/g.ppm"'
	check "flood-fill seed 1: the task shows the picture, the island and the seed" \
		'grep -q "^  3   \.  \.  \.  \.  #  \.  \.  @  b  #$" "$tmp/out"'
fi
if exits 0 "flood-fill: --task alone" "$CGLAB" --exercise flood-fill --seed 1 --task; then
	check "flood-fill: without --picture the task says how to write it" \
		'grep -q "^(cglab --trace flood-fill PICTURE.ppm 7 3 8)$" "$tmp/out" &&
		 grep -q "^(PICTURE.ppm: cglab --exercise flood-fill --seed 1 --picture PICTURE.ppm)$" "$tmp/out"'
fi
if exits 1 "flood-fill: a picture that cannot be written" "$CGLAB" --exercise flood-fill --seed 1 --picture "$tmp/none/p.ppm"; then
	check "the picture's file named on stderr" 'grep -q "^cglab: --exercise: cannot write $tmp/none/p.ppm: " "$tmp/err"'
fi
# A picture's name a shell would split or expand is quoted in --task's
# command, so that the command can be pasted: run as printed, it gives the key.
mkdir -p "$tmp/my pics"
odd="$tmp/my pics/it's \$HOME.ppm"
if exits 0 "flood-fill: --task, a name to quote" "$CGLAB" --exercise flood-fill --seed 1 --task --picture "$odd"; then
	cmd=$(sed -n 's/^(cglab \(--trace .*\))$/\1/p' "$tmp/out")
	"$CGLAB" --exercise flood-fill --seed 1 --key >"$tmp/odd-key.csv"
	check "the quoted command, run by the shell, reads the picture and gives the key" \
		'[ -f "$odd" ] && eval "\"\$CGLAB\" $cmd --format csv" >"$tmp/odd-trace.csv" && cmp -s "$tmp/odd-key.csv" "$tmp/odd-trace.csv"'
fi
long=$(printf '%01025d' 0)
if exits 2 "flood-fill: a picture's name over 1024 bytes" "$CGLAB" --exercise flood-fill --seed 1 --task --picture "$long"; then
	check "the name's limit said on stderr" 'grep -q "^cglab: --exercise: --picture: the file name is longer than 1024 bytes" "$tmp/err"'
fi

# Flood fill, seed 1: 8-connected, FloodFill4's order then the diagonals,
# from (7, 3), an island at (8, 3).  The key itself; then typed by hand, the
# stack's frames without blanks and "+N more" in capitals.
"$CGLAB" --exercise flood-fill --seed 1 --key >"$tmp/f.csv"
if marks 0 "$tmp/f.csv" flood-fill 1 "flood-fill: the key itself"; then
	has "^$tmp/f.csv: 11 of 11 rows right, 0 wrong, 0 missing, 0 malformed$" "flood-fill: all right"
fi
sed -e 's/, /,/g' -e 's/) (/)(/g' -e 's/more/MORE/' "$tmp/f.csv" >"$tmp/f-hand.csv"
check "flood-fill: the hand-typed table differs from the key" '! cmp -s "$tmp/f-hand.csv" "$tmp/f.csv"'
if marks 0 "$tmp/f-hand.csv" flood-fill 1 "flood-fill: typed by hand"; then
	has "^$tmp/f-hand.csv: 11 of 11 rows right, 0 wrong, 0 missing, 0 malformed$" "flood-fill: the hand-typed table right"
fi
# A wrong pixel (order 7 at (6, 2), not (5, 2)), a stack without its "+1
# more", a row of four cells, a depth not a number, a missing row.
sed -e 's/^7,5,2,4,/7,6,2,4,/' -e 's/^4,6,4,5,"\(.*\) +1 more"$/4,6,4,5,"\1"/' -e 's/^2,5,3,3,.*$/2,5,3,3/' \
	-e 's/^3,5,4,4,/3,5,4,four,/' -e '/^10,/d' "$tmp/f.csv" >"$tmp/f-bad.csv"
if marks 2 "$tmp/f-bad.csv" flood-fill 1 "flood-fill: wrong, malformed and missing rows"; then
	has "^$tmp/f-bad.csv:9: row order = 7: wrong: x is 6, the key has 5$" "flood-fill: the wrong pixel named"
	has "^$tmp/f-bad.csv:6: row order = 4: wrong: stack (top first) is (6, 4) (5, 4) (5, 3) (6, 3), the key has (6, 4) (5, 4) (5, 3) (6, 3) +1 more (the whole stack: (6, 4) (5, 4) (5, 3) (6, 3) (7, 3))$" "flood-fill: the short stack named, and the whole one"
	has "^$tmp/f-bad.csv:4: malformed: row order = 2: expected 5 cells (order,x,y,depth,stack (top first)), got 4$" "flood-fill: the short row named"
	has "^$tmp/f-bad.csv:5: malformed: row order = 3: depth 'four' is not a number$" "flood-fill: the depth not a number named"
	has "^$tmp/f-bad.csv: row order = 10 is missing$" "flood-fill: the missing row named"
	has "^$tmp/f-bad.csv: 6 of 11 rows right, 2 wrong, 1 missing, 2 malformed$" "flood-fill: the summary"
fi

# The stacks the key cuts written whole (order 4: its 5 frames; order 6, 7
# frames typed without blanks); order 5's whole stack with its bottom frame
# wrong, named with the whole stack.
sed -e 's/^4,6,4,5,.*$/4,6,4,5,"(6, 4) (5, 4) (5, 3) (6, 3) (7, 3)"/' \
	-e 's/^6,8,4,7,.*$/6,8,4,7,"(8,4)(7,4)(6,4)(5,4)(5,3)(6,3)(7,3)"/' \
	-e 's/^5,7,4,6,.*$/5,7,4,6,"(7, 4) (6, 4) (5, 4) (5, 3) (6, 3) (7, 4)"/' "$tmp/f.csv" >"$tmp/f-whole.csv"
if marks 1 "$tmp/f-whole.csv" flood-fill 1 "flood-fill: the cut stacks written whole"; then
	has "^$tmp/f-whole.csv:7: row order = 5: wrong: stack (top first) is (7, 4) (6, 4) (5, 4) (5, 3) (6, 3) (7, 4), the key has (7, 4) (6, 4) (5, 4) (5, 3) +2 more (the whole stack: (7, 4) (6, 4) (5, 4) (5, 3) (6, 3) (7, 3))$" "flood-fill: a wrong whole stack named with the whole one"
	has "^$tmp/f-whole.csv: 10 of 11 rows right, 1 wrong, 0 missing, 0 malformed$" "flood-fill: the whole stacks right"
fi

# Boundary fill, seed 3: boundaryFill4's order from (6, 4); a pixel's y wrong.
"$CGLAB" --exercise boundary-fill --seed 3 --key | sed -e 's/^1,7,4,2,/1,7,5,2,/' >"$tmp/bf.csv"
if marks 1 "$tmp/bf.csv" boundary-fill 3 "boundary-fill: a wrong pixel"; then
	has "^$tmp/bf.csv:3: row order = 1: wrong: y is 5, the key has 4$" "boundary-fill: the wrong y named"
fi

# The span fill, seed 2: after the fill of line 4 the next span pushed is
# line 3 over 5..8; a student pushing 5..7, and popping where the key
# pushes; typed in capitals.
"$CGLAB" --exercise span-flood-fill --seed 2 --key >"$tmp/s.csv"
if marks 0 "$tmp/s.csv" span-flood-fill 2 "span-flood-fill: the key itself"; then
	has "^$tmp/s.csv: 18 of 18 rows right, 0 wrong, 0 missing, 0 malformed$" "span-flood-fill: all right"
fi
sed -e 's/^8,push,3,5,8,up,3$/8,PUSH,3,5,7,UP,3/' -e 's/^11,push,/11,pop,/' "$tmp/s.csv" >"$tmp/s-bad.csv"
if marks 1 "$tmp/s-bad.csv" span-flood-fill 2 "span-flood-fill: a wrong span and a wrong operation"; then
	has "^$tmp/s-bad.csv:10: row step = 8: wrong: x1 is 7, the key has 8$" "span-flood-fill: the wrong span named"
	has "^$tmp/s-bad.csv:13: row step = 11: wrong: op is pop, the key has push$" "span-flood-fill: the wrong operation named"
	has "^$tmp/s-bad.csv: 16 of 18 rows right, 2 wrong" "span-flood-fill: the summary"
fi

# A fill's direction is "-" in the key: blank (or blanks) is right there.
# A push's direction left blank is still an empty cell, malformed.
sed -e 's/^2,fill,5,5,8,-,0$/2,fill,5,5,8,,0/' -e 's/^7,fill,4,5,8,-,2$/7,fill,4,5,8,  ,2/' \
	"$tmp/s.csv" >"$tmp/s-blank.csv"
if marks 0 "$tmp/s-blank.csv" span-flood-fill 2 "span-flood-fill: a fill's direction blank"; then
	check "span-flood-fill: the test's file has the directions blank" 'grep -q "^2,fill,5,5,8,,0" "$tmp/s-blank.csv" && grep -q "^7,fill,4,5,8,  ,2" "$tmp/s-blank.csv"'
	has "^$tmp/s-blank.csv: 18 of 18 rows right, 0 wrong, 0 missing, 0 malformed$" "span-flood-fill: the blank for - right"
fi
sed -e 's/^3,push,6,5,8,down,1$/3,push,6,5,8,,1/' "$tmp/s-blank.csv" >"$tmp/s-noway.csv"
if marks 2 "$tmp/s-noway.csv" span-flood-fill 2 "span-flood-fill: a push's direction blank"; then
	has "^$tmp/s-noway.csv:5: malformed: row step = 3: dir is empty$" "span-flood-fill: the push's empty direction named"
fi

# Only the header, or not even that.
head -1 "$tmp/b.csv" >"$tmp/header.csv"
if marks 2 "$tmp/header.csv" bresenham 2 "no rows"; then
	has "^$tmp/header.csv: row k = 0 is missing$" "an empty table's rows missing"
fi
echo "x,y" >"$tmp/nohead.csv"
if marks 2 "$tmp/nohead.csv" bresenham 2 "another table's header"; then
	has "^$tmp/nohead.csv:1: malformed: expected the header k,p,x,y, the key's columns$" "the header named"
fi
: >"$tmp/empty.csv"
if marks 2 "$tmp/empty.csv" bresenham 2 "an empty file"; then
	has "^$tmp/empty.csv: malformed: empty, expected the header k,p,x,y$" "an empty file named"
fi
if marks 2 "$tmp/none.csv" bresenham 2 "a file that is not there"; then
	check "the missing file named on stderr" \
		'grep -q "^cglab: --exercise: $tmp/none.csv: No such file or directory$" "$tmp/err"'
fi
if exits 0 "answers from standard input" sh -c '"$CGLAB" --exercise bresenham --seed 2 --answers - <"$1"' sh "$tmp/b.csv"; then
	has "^standard input: 16 of 16 rows right" "standard input named"
fi

# A standard output that cannot be written: status 1 and one line saying why.
if [ -w /dev/full ]; then
	for opt in --task --key; do
		if exits 1 "$opt to /dev/full" sh -c '"$CGLAB" --exercise bresenham --seed 2 "$1" >/dev/full' sh "$opt"; then
			check "$opt to /dev/full: one line saying why" \
				'[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^cglab: --exercise: standard output: No space left on device$" "$tmp/err"'
		fi
	done
fi

# Bad usage: one line on stderr and status 2.
usage() {
	what=$1 pattern=$2
	shift 2
	if exits 2 "$what" "$CGLAB" --exercise "$@"; then
		check "$what: one line with '$pattern'" \
			'[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$pattern" "$tmp/err" && [ ! -s "$tmp/out" ]'
	fi
}
usage "no algorithm" "needs an algorithm"
usage "an unknown algorithm" "unknown algorithm 'bresenhma'" bresenhma --seed 1 --key
usage "no seed" "needs --seed N" bresenham --key
usage "a negative seed" "bad --seed '-1'" bresenham --seed -1 --key
usage "a seed too large" "bad --seed '2147483648'" bresenham --seed 2147483648 --key
usage "a window option with --key" "unknown option '-geometry'" bresenham --seed 1 --key -geometry 640x480
usage "a bad option for the window" "unknown option '--bogus'" bresenham --seed 1 --bogus
usage "--lab for the window" "--lab and the headless options do not go with it" bresenham --seed 1 --lab lines
usage "--render for the window" "--lab and the headless options do not go with it" bresenham --seed 1 --render lines -o "$tmp/x.png"
usage "two actions" "one of --task, --key and --answers at a time" bresenham --seed 1 --key --task
usage "--answers without a file" "option '--answers' needs a value" bresenham --seed 1 --answers
usage "--picture for a task without one" "--picture: bresenham's tasks have no picture" bresenham --seed 1 --picture "$tmp/x.ppm"
usage "--picture without a file" "option '--picture' needs a value" flood-fill --seed 1 --picture
# No action: the window on the task, which needs a display.
if exits 1 "no action and no display" env -u DISPLAY "$CGLAB" --exercise flood-fill --seed 1; then
	check "no action and no display: says so" 'grep -q "^cglab: cannot open display" "$tmp/err"'
fi
check "cglab --exercise help lists the fills and --picture" \
	'"$CGLAB" --exercise help >"$tmp/help" && grep -q "^  span-flood-fill$" "$tmp/help" && grep -q -- "--picture" "$tmp/help"'
check "no picture written for a bad use" '[ ! -e "$tmp/x.ppm" ]'

check "cglab --exercise help lists the algorithms" \
	'"$CGLAB" --exercise help | grep -q "^  bresenham-circle$"'

summary
