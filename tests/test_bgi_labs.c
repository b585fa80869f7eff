/*
 * Lab programs of the kinds a course hands out, each built unchanged and
 * run headless, its picture against the core's rasterizers: Bresenham's
 * line and midpoint circle written by the student (scanf'd endpoints,
 * reversed, steep, ties; radii 0 and 1), a traffic light animated until the
 * headless key (floodfill frames), the Koch snowflake in C++ (recursion on
 * doubles, rounded to line()) and the Hilbert curve (moveto and lineto),
 * its cells' order computed here another way.
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/line.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The student's Bresenham is the core's line, whichever way round, ties stepping diagonally. */
START_TEST(test_student_bresenham)
{
	static const int lines[][4] = {
		{10, 10, 200, 50},   /* gentle */
		{300, 400, 20, 100}, /* steep, reversed */
		{0, 0, 100, 50},     /* a tie every other step */
		{600, 20, 400, 120}, /* reversed, slope -1/2: ties again */
		{50, 470, 50, 300},  /* vertical, reversed */
		{630, 200, 400, 200}, /* horizontal, reversed */
		{500, 300, 600, 400}, /* diagonal */
	};
	enum { N = sizeof lines / sizeof lines[0] };
	char in[512];
	int n = snprintf(in, sizeof in, "%d\n", N);
	for (int i = 0; i < N; i++)
		n += snprintf(in + n, sizeof in - (size_t)n, "%d %d %d %d\n", lines[i][0], lines[i][1],
		              lines[i][2], lines[i][3]);
	Run r;
	run("bresenham", &(RunOpts){.input = in}, &r);
	ck_assert(r.have_pic);
	ck_assert(strncmp(r.out, "How many lines? Enter x1 y1 x2 y2: ", 35) == 0);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < N; i++)
		line_draw(&want, lines[i][0], lines[i][1], lines[i][2], lines[i][3], ega[1 + i % 15]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The student's midpoint circle is the core's, radii 0 and 1 included, the colours going round. */
START_TEST(test_student_midpoint_circle)
{
	static const int circles[][3] = {{320, 240, 200}, {100, 100, 37}, {600, 50, 0},
	                                 {620, 460, 1},   {50, 420, 2},   {320, 240, 99}};
	enum { N = sizeof circles / sizeof circles[0] };
	char in[512];
	int n = 0;
	for (int i = 0; i < N; i++)
		n += snprintf(in + n, sizeof in - (size_t)n, "%d %d %d\n", circles[i][0], circles[i][1],
		              circles[i][2]);
	snprintf(in + n, sizeof in - (size_t)n, "0 0 -1\n");
	Run r;
	run("midcircle", &(RunOpts){.input = in}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < N; i++)
		circle_draw(&want, circles[i][0], circles[i][1], circles[i][2], ega[i % 15 + 1]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * The traffic light runs until kbhit turns true at S (each poll 1 ms of
 * the headless clock, each frame 1.5 s, yellow's 0.5 s): its count of
 * frames and last state as the clock gives them, and its picture the last
 * frame drawn, the light before the last state lit, the others dark grey.
 */
START_TEST(test_traffic_light_until_the_key)
{
	int t = 0, turns = 0, state = 0;
	for (;;) {
		t += 1;
		if (t >= 5000)
			break;
		t += state == 1 ? 500 : 1500;
		state = (state + 1) % 3;
		turns++;
	}
	Run r;
	run("traffic", &(RunOpts){.seconds = "5"}, &r);
	ck_assert(r.have_pic);
	int got_turns, got_state;
	ck_assert_int_eq(sscanf(r.out, "%d %d", &got_turns, &got_state), 2);
	ck_assert_int_eq(got_turns, turns);
	ck_assert_int_eq(got_state, state);
	static const int colours[3] = {4, 14, 2}; /* RED, YELLOW, GREEN */
	int lit = (state + 2) % 3;
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	uint32_t white = ega[15];
	line_draw(&want, 270, 80, 370, 80, white);
	line_draw(&want, 370, 80, 370, 400, white);
	line_draw(&want, 370, 400, 270, 400, white);
	line_draw(&want, 270, 400, 270, 80, white);
	for (int i = 0; i < 3; i++) {
		circle_draw(&want, 320, 140 + 100 * i, 40, white);
		ck_assert_int_eq(fill_boundary(&want, 320, 140 + 100 * i, ega[i == lit ? colours[i] : 8],
		                               white, FILL_4, NULL),
		                 FILL_OK);
	}
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The snowflake's sides as the program computes them, each segment the core's line. */
static void koch(Canvas *c, double x1, double y1, double x2, double y2, int depth)
{
	if (depth == 0) {
		line_draw(c, (int)round(x1), (int)round(y1), (int)round(x2), (int)round(y2), ega[11]);
		return;
	}
	double dx = (x2 - x1) / 3, dy = (y2 - y1) / 3;
	double xa = x1 + dx, ya = y1 + dy, xb = x1 + 2 * dx, yb = y1 + 2 * dy;
	double xc = xa + dx * cos(M_PI / 3) + dy * sin(M_PI / 3);
	double yc = ya - dx * sin(M_PI / 3) + dy * cos(M_PI / 3);
	koch(c, x1, y1, xa, ya, depth - 1);
	koch(c, xa, ya, xc, yc, depth - 1);
	koch(c, xc, yc, xb, yb, depth - 1);
	koch(c, xb, yb, x2, y2, depth - 1);
}

START_TEST(test_koch_snowflake_cxx)
{
	Run r;
	run("koch", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	koch(&want, 170, 330, 320, 70, 3);
	koch(&want, 320, 70, 470, 330, 3);
	koch(&want, 470, 330, 170, 330, 3);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * Cell d of the Hilbert curve of side n (a power of two), from its index
 * by the bits two at a time (Wikipedia's d2xy), axes swapped: the curve
 * from the top left cell down, across the bottom and up to the top right.
 */
static void hilbert_cell(int n, int d, int *col, int *row)
{
	int x = 0, y = 0;
	for (int s = 1, t = d; s < n; s *= 2, t /= 4) {
		int rx = 1 & (t / 2), ry = 1 & (t ^ rx);
		if (ry == 0) {
			if (rx == 1) {
				x = s - 1 - x;
				y = s - 1 - y;
			}
			int swap = x;
			x = y;
			y = swap;
		}
		x += s * rx;
		y += s * ry;
	}
	*col = y;
	*row = x;
}

/* Order 5: 32 x 32 cells of 12 pixels from (128, 48), the curve through their centres, the core's lines. */
START_TEST(test_hilbert_curve)
{
	Run r;
	run("hilbert", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	int px = 128 + 6, py = 48 + 6;
	for (int d = 0; d < 32 * 32; d++) {
		int col, row;
		hilbert_cell(32, d, &col, &row);
		int x = 128 + 12 * col + 6, y = 48 + 12 * row + 6;
		line_draw(&want, px, py, x, y, ega[10]);
		px = x;
		py = y;
	}
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi labs");
	TCase *tc = tcase_create("labs");
	tcase_add_test(tc, test_student_bresenham);
	tcase_add_test(tc, test_student_midpoint_circle);
	tcase_add_test(tc, test_traffic_light_until_the_key);
	tcase_add_test(tc, test_hilbert_curve);
	tcase_add_test(tc, test_koch_snowflake_cxx);
	suite_add_tcase(s, tc);
	return s;
}
