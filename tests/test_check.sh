#!/bin/sh
# cglab --check on correct, wrong, crashing and looping student files of
# every kind (tests/check/): each verdict line, with its case and step, and
# the exit status; compile errors, usage errors and the CSV batch.  Runs
# against the build tree's graphics.h and library.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
cglab=$CGLAB
srcdir=${top_srcdir:-.}
builddir=${top_builddir:-.}
dir="$srcdir/tests/check"

CGLAB_GRAPHICS_CFLAGS="-I$srcdir/src/graphics"
export CGLAB_GRAPHICS_CFLAGS
# Built with the sanitizers (make check-sanitizers), cglab -- the judges, the
# record parser, the report -- runs sanitized here, on every case below; the
# programs it checks are compiled with $CC alone (compile.c), never with the
# build's flags, so the sandbox's address-space limit holds for them as ever.

# expect STATUS "LINE" ARGS...: cglab --check ARGS exits with STATUS and prints LINE.
# Seed 0: the battery's cases as listed, so that the verdicts can be written out.
expect() {
	want_status=$1
	want_line=$2
	shift 2
	"$cglab" --check "$@" --seed 0 >"$tmp/out" 2>"$tmp/err"
	status=$?
	if [ "$status" -eq "$want_status" ] && grep -qxF -- "$want_line" "$tmp/out" "$tmp/err"; then
		ok "$* -> $want_line"
	else
		bad "$* exited $status (wanted $want_status) and printed: $(cat "$tmp/out" "$tmp/err")"
		echo "  wanted: $want_line"
	fi
}

# check ARGS: runs cglab --check ARGS --seed 0 once; has LINE then asserts a line of its output.
check() {
	checked="$*"
	"$cglab" --check "$@" --seed 0 >"$tmp/out" 2>"$tmp/err"
	checked_status=$?
}
has() { output_has -qxF "$1" "$1" "did not print: $1"; }
# has_re RE: a line of the output matches the extended regular expression RE whole.
has_re() { output_has -qEx "$1" "/$1/" "printed no line matching: $1"; }
# output_has GREP-FLAGS PATTERN SHOWN FAILED: what has and has_re share.
output_has() {
	if grep "$1" -- "$2" "$tmp/out" "$tmp/err"; then
		ok "$checked -> $3"
	else
		bad "$checked (status $checked_status) $4"
		echo "  it printed: $(cat "$tmp/out" "$tmp/err")"
	fi
}
status_is() {
	[ "$checked_status" -eq "$1" ] && ok "$checked exits $1" || bad "$checked exited $checked_status, not $1"
}

# Lines in students' styles, each checked as the algorithm it follows
# (--algo auto), ties taken either way accepted.
expect 0 "PASS 48/48 cases" line "$dir/line_ok.c"
check line "$dir/line_dda.c"
status_is 0
has "checked as: DDA (exact rounding)"
expect 0 "PASS 48/48 cases" line "$dir/line_dda.c" --algo dda
# The same DDA checked as Bresenham: their ties differ, and are accepted; --strict refuses them.
check line "$dir/line_dda.c" --algo bresenham
status_is 0
has "tie: either pixel is right: 18 steps took the other pixel of a tie, accepted (first: case 5, step 10: you plotted (27,20), Bresenham plots (26,20); --strict refuses them)"
expect 1 "FAIL case 5 of 48: line (30,10)-(23,30), step 10: you plotted (27,20), Bresenham plots (26,20) (p_9 = 0); a tie, where either pixel is right, but --strict asks for this one" \
	line "$dir/line_dda.c" --algo bresenham --strict
# Bresenham with p > 0 (swapping endpoints) and p >= 0 without a swap: right at every tie.
expect 0 "PASS 48/48 cases" line "$dir/line_tie.c" --algo bresenham
expect 1 "FAIL case 1 of 48: line (10,10)-(30,17), step 10: you plotted (20,13), Bresenham plots (20,14) (p_9 = 0); a tie, where either pixel is right, but --strict asks for this one" \
	line "$dir/line_tie.c" --algo bresenham --strict
check line "$dir/line_noswap.c"
has "PASS 48/48 cases"
has "checked as: Bresenham"
# The manual's float DDA, a double DDA with floor(+0.5), one with (int)(v + 0.5), and C++.
check line "$dir/line_manual.c"
has "PASS 48/48 cases"
has "checked as: accumulating DDA (float)"
check line "$dir/line_round.c"
has "PASS 48/48 cases"
has "checked as: DDA (exact rounding)"
check line "$dir/line_intround.c"
has "PASS 48/48 cases"
has "checked as: accumulating DDA (double)"
check line "$dir/line_cpp.cpp"
has "PASS 48/48 cases"
has "checked as: Bresenham"
# A Turbo C lab program (its headers, void main, initgraph) with a float DDA that
# draws a reversed line from its other end.
check line "$dir/line_turboc.c"
has "PASS 48/48 cases"
has "checked as: accumulating DDA (float)"
# Every failing case, grouped: the classes, their first wrong step, a diagnosis.
check line "$dir/line_twooct.c"
status_is 1
has "  pass one point     1/1 "
has "  FAIL steep         0/17  first: case 3, line (10,10)-(17,30), step 1: you plotted (11,11), Bresenham plots (10,11) (p_0 = -6)"
has "diagnosis: fails every steep line (|dy| > |dx|): y is never the driving axis; fails every line whose major coordinate decreases: swap the endpoints, or step by -1"
check line "$dir/line_lastpixel.c"
status_is 1
has "FAIL case 1 of 48: line (10,10)-(30,17), you did not plot the last pixel (30,17): both endpoints are pixels of the line"
has "diagnosis: never plots the last pixel: the loop stops one step early (for i < n where i <= n is meant)"
# Wrong pixels in every case that finishes, and a crash in three others: each
# crash named as one (under its class, or on a line of its own), the wrong
# pixels' diagnosis still found, the crashes after it.
check line "$dir/line_lastpixel_div.c"
status_is 1
has "0 of 48 cases passed"
has "  FAIL horizontal    0/3   first: case 17, line (5,20)-(40,20), you did not plot the last pixel (40,20): both endpoints are pixels of the line"
has "  FAIL vertical      0/2   first: case 19, line (20,5)-(20,40), your program crashed (SIGFPE) at step 0"
has "  FAIL one point     0/1   first: case 25, line (12,12)-(12,12), your program crashed (SIGFPE) at step 0"
has "  did not finish: case 20, line (20,40)-(20,5), your program crashed (SIGFPE) at step 0"
has "diagnosis: never plots the last pixel: the loop stops one step early (for i < n where i <= n is meant); besides, cases 19, 20 and 25 did not finish (each listed above)"
check line "$dir/line_xonly.c"
status_is 1
has "31 of 48 cases passed"
has "  pass shallow      25/25"
has "checked as: DDA (exact rounding)"
has "  FAIL steep         0/17  first: case 3, line (10,10)-(17,30), step 1: you plotted (11,13), the DDA plots (10,11)"
has "diagnosis: fails every steep line (|dy| > |dx|): y is never the driving axis"
expect 1 "FAIL case 1 of 48: line (10,10)-(30,17), your program crashed (SIGSEGV) at step 12" \
	line "$dir/line_crash.c"
expect 1 "FAIL case 19 of 48: line (20,5)-(20,40), no result after 5 s" line "$dir/line_loop.c"
# No new processes, whoever runs the checker (root too: CI runs as root).
expect 0 "PASS 48/48 cases" line "$dir/line_fork.c"
expect 1 "FAIL case 1 of 48: line (10,10)-(30,17), your program crashed (SIGXFSZ, a file over the size limit) at step 0" \
	line "$dir/line_bigfile.c"
expect 0 "PASS 48/48 cases" line "$dir/line_main.c"
# Turbo C's conio.h, dos.h and random link and run in the checker's child.
expect 0 "PASS 48/48 cases" line "$dir/line_conio.c"

# Circles.
expect 0 "PASS 24/24 cases" circle "$dir/circle_ok.c"
check circle "$dir/circle_p0.c"
has "FAIL case 5 of 24: circle centre (100,100) radius 4, step 2: you plotted (102,104), the midpoint circle plots (102,103) (p_1 = 0): p = f(midpoint) - 1/4, so p = 0 is outside the circle"
has "checked as: midpoint circle (p0 = 1 - r; 5/4 - r and Bresenham's d0 = 3 - 2r light the same pixels)"
expect 1 "FAIL case 3 of 24: circle centre (100,100) radius 2, step 1: you did not plot (98,99), one of the eight symmetric points of (101,102)" \
	circle "$dir/circle_seven.c"
# Radius 0 taken for nothing: that class fails, and every other is still checked.
check circle "$dir/circle_r0.c"
has "FAIL case 1 of 24: circle centre (100,100) radius 0, step 0: you plotted nothing, the midpoint circle plots (100,100)"
has "  pass large radii  15/15"
has "diagnosis: fails only radius 0: a circle of radius 0 is its centre pixel"
expect 0 "PASS 24/24 cases" circle "$dir/circle_cpp.cpp"
expect 1 "FAIL case 1 of 24: circle centre (100,100) radius 0, your program crashed (SIGFPE) at step 0" \
	circle "$dir/circle_crash.c"
expect 1 "FAIL case 2 of 24: circle centre (100,100) radius 1, no result after 5 s" circle "$dir/circle_loop.c"

# Ellipses: the midpoint variant the student's pixels follow, the regions, the radii.
check ellipse "$dir/ellipse_ok.c"
has "PASS 26/26 cases"
has "checked as: midpoint ellipse (p exact: float, double, or 4p in integers)"
check ellipse "$dir/ellipse_round.cpp"
has "PASS 26/26 cases"
has "checked as: midpoint ellipse, each region's p0 rounded as Hearn and Baker's ROUND, (int)(p0 + 0.5)"
check ellipse "$dir/ellipse_region1.c"
status_is 1
has "FAIL case 2 of 26: ellipse centre (100,100) rx 0 ry 5, step 1 (region 2): you did not plot (100,104), the midpoint ellipse plots it (p_0 = 6.25)"
has "  FAIL tall          0/6   first: case 5, ellipse centre (100,100) rx 1 ry 2, step 2 (region 2): you did not plot (101,100), the midpoint ellipse plots it (p_1 = 5)"
has "diagnosis: stops after region 1: region 2, from where the slope passes -1 down to y = 0, is never drawn"
check ellipse "$dir/ellipse_swapped.c"
has "  pass circles       4/4 "
has "diagnosis: swaps rx and ry: rx is the half-width (along x), ry the half-height"
# The manual's float d1 and d2 in a Turbo C program: where float rounds p (rx 210
# ry 116) it sees the other sign of an exact p of 4, accepted; --strict refuses it.
check ellipse "$dir/ellipse_float.c"
has "PASS 26/26 cases"
has "checked as: midpoint ellipse, p in float (either pixel where float's rounding leaves the sign of p in doubt)"
has "tie: either pixel is right: 1 step took the other pixel of a tie, accepted (first: case 22, step 232: you plotted (530,248), the midpoint ellipse plots (529,248); --strict refuses them)"
expect 1 "FAIL case 22 of 26: ellipse centre (320,240) rx 210 ry 116, step 232 (region 2): you did not plot (529,248), the midpoint ellipse plots it (p_231 = 4)" \
	ellipse "$dir/ellipse_float.c" --strict
# Ties both ways: Hearn and Baker's rounded p tested p <= 0 in region 1 and
# p >= 0 in region 2, in C++; the rounded p is 0 in both regions.
check ellipse "$dir/ellipse_round_ties.cpp"
has "PASS 26/26 cases"
has "tie: either pixel is right: 2 steps took the other pixel of a tie, accepted (first: case 3, step 1: you plotted (101,101), the midpoint ellipse plots (101,100); --strict refuses them)"
check ellipse "$dir/ellipse_round_ties.cpp" --strict
status_is 1
# Region 1 tested with <= (integer p, a Turbo C program): at (3,3) of the circle of
# radius 4 the slope is -1 and region 1 takes one more step, as right as region 2's;
# with rx = 0 the test holds at once and the vertical line is lost.
check ellipse "$dir/ellipse_int_le.c"
has "24 of 26 cases passed"
has "checked as: midpoint ellipse, p0 in integer arithmetic (rx * rx / 4 rounds down)"
has "  pass tall          6/6 "
has "  FAIL degenerate    0/2   first: case 1, ellipse centre (100,100) rx 0 ry 0, you plotted (101,101) (or an image of it), on no step of the midpoint ellipse"
has "diagnosis: fails only rx = 0 (a point or a vertical line): the walk still starts at (0, ry) and region 2 draws the line"
has "tie: either pixel is right: 1 step took the other pixel of a tie, accepted (first: case 12, step 4: you plotted (104,102), the midpoint ellipse plots (103,102); --strict refuses them)"
check ellipse "$dir/ellipse_int_le.c" --strict
has "  FAIL circles       3/4   first: case 12, ellipse centre (100,100) rx 4 ry 4, step 4: you plotted (104,102), the midpoint ellipse plots (103,102) (p_3 = 4); a tie, where either pixel is right, but --strict asks for this one"

# Flood fills, 4- and 8-connected, both neighbour orders; the last case a whole
# 640x480 screen with an 8 MiB stack, where the depth is measured.
stack_re="stack: on the 640x480 screen your fill went ([0-9.]+) MiB deep, ([0-9]+) calls of ([0-9]+) bytes, within the 8 MiB stack"
# stack_figures: the line's MiB agree with calls x bytes, and the calls are at
# most the screen's pixels and more than a few rows of them (a recursion).
stack_figures() {
	sed -nE "s/^$stack_re\$/\1 \2 \3/p" "$tmp/out" | awk '
		{ mib = $2 * $3 / 1048576; d = mib - $1; if (d < 0) d = -d
		  if (d < 0.06 && $2 > 5000 && $2 <= 638 * 478 && $3 >= 16) good = 1 }
		END { exit !good }'
}
for f in flood_ok.c flood_yfirst.c; do
	check flood-fill "$dir/$f"
	has "PASS 9/9 cases"
	has_re "$stack_re"
	stack_figures && ok "$f: the stack line's figures agree" || bad "$f: stack figures: $(cat "$tmp/out")"
done
# The 8-connected recursion's calls are larger: on the screen it overflows 8 MiB.
check flood-fill "$dir/flood8_ok.c" --conn 8
status_is 1
has_re "FAIL case 9 of 9: flood-fill, 8-connected, seed \(270,200\) on a whole empty 640x480 screen, your recursion overflowed the 8 MiB stack \(SIGSEGV\) at step [0-9]+, [78]\.[0-9] MiB deep, [0-9]+ calls of [0-9]+ bytes"
has "  pass diagonals     1/1 "
has "diagnosis: fails only the whole 640x480 screen: a recursion that deep needs more than an 8 MiB stack (keep a stack of pixels, or fill spans of a row at a time)"
expect 1 "FAIL case 4 of 9: flood-fill, 4-connected, seed (12,15) inside a diamond of diagonal lines, pixel (1,1) is colour 14 after your fill, the 4-connected flood fill makes it 0" \
	flood-fill "$dir/flood8_ok.c"
expect 1 "FAIL case 1 of 9: flood-fill, 4-connected, seed (8,8) inside a rectangle, your program crashed (SIGABRT) at step 5" \
	flood-fill "$dir/flood_crash.c"
expect 1 "FAIL case 1 of 9: flood-fill, 4-connected, seed (8,8) inside a rectangle, no result after 5 s" \
	flood-fill "$dir/flood_loop.c"
# An 8-connected fill checked as 4-connected is told so.
check flood-fill "$dir/flood8_stack.c"
has "diagnosis: fills 8-connected, through diagonal gaps: --conn 8 checks it so, or take the four neighbours only"
expect 0 "PASS 9/9 cases" flood-fill "$dir/flood8_stack.c" --conn 8
# A fill with its own stack of pixels: no recursion, no stack line.
"$cglab" --check flood-fill "$dir/flood_stack.c" --seed 0 >"$tmp/out" 2>/dev/null
[ "$(sed 1d "$tmp/out")" = "PASS 9/9 cases" ] && ok "a fill with its own stack passes without a stack line" \
	|| bad "flood_stack.c: $(cat "$tmp/out")"

# Boundary fills.
check boundary-fill "$dir/boundary_ok.c"
has "8 of 9 cases passed"
has_re "  FAIL screen        0/1   first: case 9, .*your recursion overflowed the 8 MiB stack \(SIGSEGV\) at step [0-9]+, .*"
expect 1 "FAIL case 5 of 9: boundary-fill, 4-connected, seed (36,16) inside a region with other colours and a fill-coloured bar, pixel (39,14) is colour 14 after your fill, the 4-connected boundary fill makes it 0" \
	boundary-fill "$dir/boundary_nofill.c"
expect 1 "FAIL case 1 of 9: boundary-fill, 4-connected, seed (8,8) inside a rectangle, your program crashed (SIGSEGV) at step 3" \
	boundary-fill "$dir/boundary_crash.c"
expect 1 "FAIL case 1 of 9: boundary-fill, 4-connected, seed (8,8) inside a rectangle, no result after 5 s" \
	boundary-fill "$dir/boundary_loop.c"

# Scan-line fills.
expect 0 "PASS 8/8 cases" scanline-fill "$dir/scanline_ok.c"
expect 1 "FAIL case 1 of 8: scan-line fill of a triangle, pixel (100,50): you filled it, the scan-line rule leaves it empty" \
	scanline-fill "$dir/scanline_right.c"
expect 1 "FAIL case 1 of 8: scan-line fill of a triangle, your program crashed (SIGSEGV) at step 0" \
	scanline-fill "$dir/scanline_crash.c"
expect 1 "FAIL case 1 of 8: scan-line fill of a triangle, no result after 5 s" \
	scanline-fill "$dir/scanline_loop.c"

# Clipping, transformations and Bezier points: numbers within 1e-6.
expect 0 "PASS 16/16 cases" cohen-sutherland "$dir/clip_ok.c"
check cohen-sutherland "$dir/clip_trivial.c"
has "FAIL case 5 of 16: clip (-5,5)-(5,5) to [0,10]x[0,10], crossing the left edge, you clipped it to (-5,5)-(5,5), Cohen-Sutherland to (0,5)-(5,5)"
has "  pass reject        4/4 "
has "  FAIL corner        0/1   first: case 9, clip (-3,8)-(3,14) to [0,10]x[0,10], through a corner region, missing (not trivial), you accepted the line, Cohen-Sutherland rejects it"
has "diagnosis: accepts every line it cannot trivially reject, uncut: a line that crosses an edge is cut there and its new outcode tested again"
expect 1 "FAIL case 10 of 16: clip (4,-5)-(4,15) to [0,10]x[0,10], vertical through the window, your program crashed (SIGSEGV)" \
	cohen-sutherland "$dir/clip_crash.c"
expect 1 "FAIL case 5 of 16: clip (-5,5)-(5,5) to [0,10]x[0,10], crossing the left edge, no result after 5 s" \
	cohen-sutherland "$dir/clip_loop.c"
expect 0 "PASS 14/14 cases" transform "$dir/transform_ok.c"
check transform "$dir/transform_transposed.c"
has "FAIL case 2 of 14: transform (3,4) by a translation by (5,-2), you computed (3,4), the matrix gives (8,2)"
has "  pass reflection    4/4 "
has "diagnosis: reads the matrix transposed, m[col][row]: x' = m[0][0] x + m[0][1] y + m[0][2]"
expect 1 "FAIL case 4 of 14: transform (3,4) by a rotation by 90 degrees, your program crashed (SIGABRT)" \
	transform "$dir/transform_crash.c"
expect 1 "FAIL case 1 of 14: transform (3,4) by the identity, no result after 5 s" transform "$dir/transform_loop.c"
expect 0 "PASS 10/10 cases" bezier "$dir/bezier_ok.c"
check bezier "$dir/bezier_cubic.c"
has "FAIL case 1 of 10: Bezier point of a single point, n = 1, you computed (1.372,1.715), the curve passes through (4,5)"
has "  pass cubic         4/4 "
has "  FAIL degree 5      0/1   first: case 9, Bezier point of a quintic at t = 0.37, n = 6, you computed (29.4009,29.4538), the curve passes through (56.1236,28.6526)"
expect 1 "FAIL case 1 of 10: Bezier point of a single point, n = 1, your program crashed (SIGSEGV)" \
	bezier "$dir/bezier_crash.c"
expect 1 "FAIL case 2 of 10: Bezier point of a line at t = 0.25, n = 2, no result after 5 s" bezier "$dir/bezier_loop.c"

# Compile errors show the compiler's message and exit 2; so do usage errors.
expect 2 "cglab: --check: $dir/line_syntax.c does not compile:" line "$dir/line_syntax.c"
grep -q "line_syntax.c:6" "$tmp/err" && ok "the compiler's message names the line" \
	|| bad "no compiler message: $(cat "$tmp/err")"
expect 2 "cglab: --check: $dir/line_missing.c does not compile:" line "$dir/line_missing.c"
grep -q "draw_line" "$tmp/err" && ok "the linker names the missing draw_line" \
	|| bad "no linker message: $(cat "$tmp/err")"
expect 2 "cglab: --check: unknown kind wobble (cglab --check help lists the kinds)" wobble x.c
# --show: without a display one line and status 2; all passing, nothing opens (no
# server is listening on the display named); only for line, circle and ellipse.
DISPLAY= expect 2 "cglab: --check --show: no display to show the case on (set DISPLAY, or leave out --show)" \
	line "$dir/line_tie.c" --show
DISPLAY=:32767 expect 0 "Every case passed: nothing to show." line "$dir/line_ok.c" --show
DISPLAY=:32767 "$cglab" --check line "$dir/line_xonly.c" --show --seed 0 >"$tmp/out" 2>"$tmp/err"
status=$?
if [ "$status" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "cannot open display" "$tmp/err"; then
	ok "--show with no server on the display: one line, status 2"
else
	bad "--show with no server: status $status, stderr: $(cat "$tmp/err")"
fi
DISPLAY=:32767 expect 0 "Every case passed: nothing to show." circle "$dir/circle_ok.c" --show
DISPLAY=:32767 expect 0 "Every case passed: nothing to show." ellipse "$dir/ellipse_ok.c" --show
DISPLAY=:32767 expect 2 "cglab: --check: --show applies to line, circle and ellipse only, not bezier (cglab --check help lists the kinds)" \
	bezier "$dir/bezier_ok.c" --show
expect 2 "cglab: --check: --algo takes auto, bresenham, dda, dda-float or dda-double, not midpoint (cglab --check help lists the kinds)" \
	line "$dir/line_ok.c" --algo midpoint
expect 2 "cglab: --check: --conn applies to flood-fill and boundary-fill only, not line (cglab --check help lists the kinds)" \
	line "$dir/line_ok.c" --conn 8
# Options end at --: after it, files named like options are checked; before it,
# such a file alone is not checked, its row saying how to name it, and the rest are.
mkdir "$tmp/dash"
cp "$dir/line_ok.c" "$tmp/dash/--show.c"
cp "$dir/line_xonly.c" "$tmp/dash/-j2.c"
checked="line --show.c -j2.c before --"
(cd "$tmp/dash" && "$cglab" --check line "$dir/line_ok.c" --show.c -j2.c --seed 0) >"$tmp/out" 2>"$tmp/err"
checked_status=$?
status_is 2
has "$dir/line_ok.c: PASS 48/48 cases"
has "cglab: --check: --show.c: not checked: its name begins with - and came before --, where it is read as an option; name it after -- (cglab --check line ... -- --show.c) or as ./--show.c"
has "cglab: --check: -j2.c: not checked: its name begins with - and came before --, where it is read as an option; name it after -- (cglab --check line ... -- -j2.c) or as ./-j2.c"
checked="line -- --show.c -j2.c"
(cd "$tmp/dash" && "$cglab" --check line --seed 0 -- --show.c -j2.c) >"$tmp/out" 2>"$tmp/err"
checked_status=$?
status_is 1
has "--show.c: PASS 48/48 cases"
has "-j2.c: 31 of 48 cases passed"
expect 2 "cglab: --check: unknown option --nosuch (cglab --check help lists the kinds)" \
	line "$dir/line_ok.c" --nosuch
"$cglab" --check help >"$tmp/out" 2>&1 && grep -q "draw_line(int x0, int y0, int x1, int y1)" "$tmp/out" &&
	grep -q "^  scanline-fill " "$tmp/out" && ok "--check help lists the kinds and functions" \
	|| bad "--check help: $(cat "$tmp/out")"

# Seeds: a run without --seed prints the one it drew, and --seed with it draws the
# same cases again; another seed draws others (so a table of answers is worthless).
"$cglab" --check line "$dir/line_xonly.c" >"$tmp/s1" 2>&1
seed=$(sed -n 's/^seed \([0-9]*\) .*/\1/p' "$tmp/s1")
"$cglab" --check line "$dir/line_xonly.c" --seed "$seed" >"$tmp/s2" 2>&1
"$cglab" --check line "$dir/line_xonly.c" --seed 1 >"$tmp/s3" 2>&1
sed 1d "$tmp/s1" >"$tmp/r1"
sed 1d "$tmp/s3" >"$tmp/r3"
if [ -n "$seed" ] && cmp -s "$tmp/s1" "$tmp/s2" && ! cmp -s "$tmp/r1" "$tmp/r3" &&
	grep -q "^FAIL case [0-9]* of 48: line " "$tmp/r1"; then
	ok "--seed $seed draws the run's cases again, another seed others"
else
	bad "seeds: $(cat "$tmp/s1" "$tmp/s2" "$tmp/s3")"
fi

# A teacher's batch: one CSV row per file, a column per class, a compile error
# among them; the same for -j 1 and -j 2, and a JSON form.
for j in 1 2; do
	"$cglab" --check line "$dir/line_ok.c" "$dir/line_xonly.c" "$dir/line_syntax.c" --format csv \
		--seed 0 -j $j >"$tmp/csv$j" 2>"$tmp/err"
	echo $? >"$tmp/status$j"
done
status=$(cat "$tmp/status1")
classes="shallow,steep,reversed,falling,horizontal,vertical,diagonal,one point,ties,long,off-canvas"
cat >"$tmp/want" <<CSV
file,passed,total,first_failure,checked_as,$classes,diagnosis,seed,sandbox,same_as
$dir/line_ok.c,48,48,,Bresenham,pass,pass,pass,pass,pass,pass,pass,pass,pass,pass,pass,,0,bwrap,
$dir/line_xonly.c,31,48,"case 3 of 48: line (10,10)-(17,30), step 1: you plotted (11,13), the DDA plots (10,11)",DDA (exact rounding),pass,fail,fail,fail,pass,fail,pass,pass,fail,fail,fail,fails every steep line (|dy| > |dx|): y is never the driving axis,0,bwrap,
CSV
if [ "$status" -eq 2 ] && head -n 3 "$tmp/csv1" | cmp -s - "$tmp/want" &&
	sed -n 4p "$tmp/csv1" | grep -Eq "^$dir/line_syntax.c,0,48,\"?does not compile: .*line_syntax.c:6"; then
	ok "--format csv: one row per file, a column per class, the compile error included, status 2"
else
	bad "--format csv (status $status): $(cat "$tmp/csv1" "$tmp/err")"
fi
cmp -s "$tmp/csv1" "$tmp/csv2" && [ "$(cat "$tmp/status2")" -eq 2 ] && ok "-j 2 prints the CSV of -j 1" \
	|| bad "-j 2 differs: $(diff "$tmp/csv1" "$tmp/csv2")"
# On a terminal (script(1) gives standard error one) a progress line counts the
# files done (with -j 1, after each file), and is erased before the next report
# and at the end.
script -qec "'$cglab' --check line '$dir/line_ok.c' '$dir/line_xonly.c' --seed 0 -j 1 >/dev/null" \
	/dev/null </dev/null >"$tmp/pty" 2>&1
esc=$(printf '\033')
if grep -q "cglab --check: 1 of 2 files checked" "$tmp/pty" && [ "$(tail -c 3 "$tmp/pty")" = "${esc}[K" ]; then
	ok "a progress line on a terminal, erased at the end"
else
	bad "no progress line on a terminal: $(od -c "$tmp/pty" | tail -5)"
fi
"$cglab" --check line "$dir/line_ok.c" "$dir/line_xonly.c" --seed 0 -j 2 >/dev/null 2>"$tmp/err"
grep -q "files checked" "$tmp/err" && bad "a progress line with standard error not a terminal" \
	|| ok "no progress line when standard error is no terminal"
"$cglab" --check line "$dir/line_xonly.c" --format json --seed 0 >"$tmp/json" 2>"$tmp/err"
if python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))[0]; assert d["passed"]==31 and d["checked_as"]=="DDA (exact rounding)"; assert [c for c in d["classes"] if c["name"]=="steep"][0]["first_failure"]==3; assert not d["cases"][2]["pass"]' "$tmp/json" 2>"$tmp/err"; then
	ok "--format json: the file's verdict, classes and cases"
elif ! command -v python3 >/dev/null; then
	bad "--format json: not parsed (no python3; tools/debian-deps.sh installs it)"
else
	bad "--format json: $(cat "$tmp/json" "$tmp/err")"
fi
# Nothing is left behind in the temporary directory.
leftover=$(find "${TMPDIR:-/tmp}" -maxdepth 1 -name 'cglab-check-*' -newer "$tmp/want" 2>/dev/null)
[ -z "$leftover" ] && ok "no temporary directory is left behind" || bad "left behind: $leftover"

summary
