/*
 * Still pictures of a course's first labs, each built unchanged and run
 * headless, its picture against what it must draw from Borland's
 * definitions on the core's rasterizers: a bar chart of bar3d, a
 * recursive 4-connected boundary fill and 8-connected flood fill (the
 * core's fills), Hearn and Baker's float midpoint ellipse (the ellipse's
 * decision function evaluated whole), the Indian flag, a hut of
 * floodfills, a chessboard, sine and cosine waves, the Sierpinski
 * triangle, concentric circles, the Olympic rings, a student's scan-line
 * polygon fill (exact crossings, each pixel decided by their parity) and a
 * pie chart fanned of patterned pieslices.
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/line.h"
#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

/* bar: the rectangle's pixels, both corners included, in the fill colour. */
static void solid_bar(Canvas *c, int left, int top, int right, int bottom, uint32_t colour)
{
	for (int y = top; y <= bottom; y++)
		for (int x = left; x <= right; x++)
			canvas_put(c, x, y, colour);
}

/* The picture of tests/bgi/NAME run with input, compared with want, which is freed. */
static void expect_picture(const char *name, const char *input, Canvas *want)
{
	Run r;
	run(name, &(RunOpts){.input = input}, &r);
	ck_assert(r.have_pic);
	ck_assert(same(&r.pic, want, true));
	canvas_free(want);
	run_done(&r);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * bar3d as Borland defines it: the bar filled, its front outlined, the
 * top (topflag) from the front's top corners back by depth up and right,
 * and the side from the top right corner down to depth above the bottom.
 */
START_TEST(test_bar_chart_bar3d)
{
	static const int marks[5] = {65, 80, 45, 90, 70}, colours[5] = {4, 2, 1, 5, 3};
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	uint32_t white = ega[15];
	line_draw(&want, 50, 420, 600, 420, white);
	line_draw(&want, 50, 420, 50, 50, white);
	for (int i = 0; i < 5; i++) {
		int l = 80 + i * 100, t = 420 - marks[i] * 4, r = 130 + i * 100, b = 420, d = 15;
		solid_bar(&want, l, t, r, b, ega[colours[i]]);
		oracle_rectangle(&want, l, t, r, b, white);
		line_draw(&want, l, t, l + d, t - d, white);
		line_draw(&want, l + d, t - d, r + d, t - d, white);
		line_draw(&want, r + d, t - d, r, t, white);
		line_draw(&want, r + d, t - d, r + d, b - d, white);
		line_draw(&want, r + d, b - d, r, b, white);
	}
	expect_picture("barchart", NULL, &want);
}
END_TEST

/* The student's recursive fills are the core's: 4-connected up to a boundary colour, 8-connected over the old colour. */
START_TEST(test_recursive_fills)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	oracle_rectangle(&want, 100, 100, 160, 150, ega[15]);
	ck_assert_int_eq(fill_boundary(&want, 130, 125, ega[14], ega[15], FILL_4, NULL), FILL_OK);
	circle_draw(&want, 400, 200, 30, ega[12]);
	ck_assert_int_eq(fill_boundary(&want, 400, 200, ega[10], ega[12], FILL_4, NULL), FILL_OK);
	expect_picture("boundary", NULL, &want);

	/* The diagonal splits the rectangle for a 4-connected fill; an 8-connected one crosses it. */
	ck_assert(canvas_new(&want, 640, 480));
	oracle_rectangle(&want, 200, 200, 270, 250, ega[15]);
	line_draw(&want, 200, 200, 270, 250, ega[15]);
	ck_assert_int_eq(fill_flood(&want, 260, 210, ega[1], FILL_8, NULL), FILL_OK);
	ck_assert_uint_eq(canvas_get(&want, 210, 240, 0), ega[1]);
	expect_picture("flood8", NULL, &want);
}
END_TEST

/* Hearn and Baker's incremental float decisions are the midpoint ellipse's, radii from 10 to 50. */
START_TEST(test_student_midpoint_ellipse)
{
	static const int e[][4] = {{150, 150, 50, 30}, {400, 120, 40, 40}, {300, 350, 20, 35},
	                           {520, 380, 45, 10}, {100, 400, 12, 40}};
	char in[256];
	int n = 0;
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < 5; i++) {
		n += snprintf(in + n, sizeof in - (size_t)n, "%d %d %d %d\n", e[i][0], e[i][1], e[i][2], e[i][3]);
		oracle_ellipse(&want, e[i][0], e[i][1], e[i][2], e[i][3], ega[1 + i]);
	}
	expect_picture("midellipse", in, &want);
}
END_TEST

/* The flag: the staff and three bands by bar, the chakra a circle and 24 spokes at 15-degree steps, truncated. */
START_TEST(test_indian_flag)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	solid_bar(&want, 90, 80, 100, 460, ega[6]);
	solid_bar(&want, 100, 80, 400, 140, ega[12]);
	solid_bar(&want, 100, 140, 400, 200, ega[15]);
	solid_bar(&want, 100, 200, 400, 260, ega[2]);
	circle_draw(&want, 250, 170, 28, ega[1]);
	for (int i = 0; i < 24; i++) {
		float a = (float)(i * 15 * 3.14159 / 180);
		line_draw(&want, 250, 170, (int)(250 + 28 * cos(a)), (int)(170 - 28 * sin(a)), ega[1]);
	}
	expect_picture("flag", NULL, &want);
}
END_TEST

/* The hut: its outline the core's lines, each part the core's 4-connected boundary fill, in the program's order. */
START_TEST(test_hut_of_floodfills)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	uint32_t w = ega[15];
	oracle_rectangle(&want, 150, 180, 250, 300, w);
	oracle_rectangle(&want, 250, 180, 420, 300, w);
	oracle_rectangle(&want, 180, 250, 220, 300, w);
	oracle_rectangle(&want, 290, 210, 380, 250, w);
	line_draw(&want, 200, 100, 150, 180, w);
	line_draw(&want, 200, 100, 250, 180, w);
	line_draw(&want, 200, 100, 370, 100, w);
	line_draw(&want, 370, 100, 420, 180, w);
	static const int fills[][3] = {{152, 182, 6}, {252, 182, 6}, {182, 252, 9},
	                               {292, 212, 9}, {200, 150, 12}, {300, 150, 4}};
	for (int i = 0; i < 6; i++)
		ck_assert_int_eq(fill_boundary(&want, fills[i][0], fills[i][1], ega[fills[i][2]], w, FILL_4, NULL),
		                 FILL_OK);
	expect_picture("hut", NULL, &want);
}
END_TEST

/* The chessboard: each square's bar over its neighbours' shared edges, in order, then the border. */
START_TEST(test_chessboard)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < 8; i++)
		for (int j = 0; j < 8; j++)
			solid_bar(&want, 160 + j * 40, 80 + i * 40, 200 + j * 40, 120 + i * 40,
			          ega[(i + j) % 2 == 0 ? 15 : 6]);
	oracle_rectangle(&want, 159, 79, 481, 401, ega[14]);
	expect_picture("chess", NULL, &want);
}
END_TEST

/* The waves: y = 100 sin and cos of x degrees held in a float, 240 - y truncated, over the axes. */
START_TEST(test_sine_and_cosine)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	line_draw(&want, 0, 240, 639, 240, ega[15]);
	line_draw(&want, 140, 0, 140, 479, ega[15]);
	for (int x = 0; x <= 360; x++) {
		float y = (float)(100 * sin(x * 3.14159 / 180));
		canvas_put(&want, 140 + x, (int)(240 - y), ega[14]);
		y = (float)(100 * cos(x * 3.14159 / 180));
		canvas_put(&want, 140 + x, (int)(240 - y), ega[11]);
	}
	expect_picture("sine", NULL, &want);
}
END_TEST

/* Depth d's triangles: the 3^d corner triangles of the halving, by index (base-3 digits), each edge the core's line. */
START_TEST(test_sierpinski_triangle)
{
	enum { DEPTH = 5 };
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	int count = 1;
	for (int i = 0; i < DEPTH; i++)
		count *= 3;
	for (int k = 0; k < count; k++) {
		int x[3] = {320, 40, 600}, y[3] = {20, 460, 460};
		for (int div = count / 3; div > 0; div /= 3) {
			int corner = k / div % 3, nx[3], ny[3];
			for (int v = 0; v < 3; v++) { /* the corner kept, the others the midpoints toward it */
				nx[v] = (x[corner] + x[v]) / 2;
				ny[v] = (y[corner] + y[v]) / 2;
			}
			for (int v = 0; v < 3; v++) {
				x[v] = nx[v];
				y[v] = ny[v];
			}
		}
		for (int v = 0; v < 3; v++)
			line_draw(&want, x[v], y[v], x[(v + 1) % 3], y[(v + 1) % 3], ega[13]);
	}
	expect_picture("sierpinski", "5\n", &want);
}
END_TEST

/* Twelve circles about the screen's centre (getmaxx() / 2, getmaxy() / 2) in the colours 1 to 12. */
START_TEST(test_concentric_circles)
{
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int r = 10, c = 1; r <= 230; r += 20, c++)
		circle_draw(&want, 319, 239, r, ega[c]);
	expect_picture("concentric", NULL, &want);
}
END_TEST

START_TEST(test_olympic_rings)
{
	static const int rings[5][3] = {{200, 200, 1}, {310, 200, 15}, {420, 200, 4}, {255, 250, 14}, {365, 250, 2}};
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < 5; i++)
		circle_draw(&want, rings[i][0], rings[i][1], 50, ega[rings[i][2]]);
	expect_picture("olympic", NULL, &want);
}
END_TEST

/*
 * A student's scan-line fill of a concave polygon (two peaks, a valley
 * vertex, a horizontal bottom edge), typed in.  Row y's crossings are
 * those of the edges with lower y <= y < upper y, at
 * x1 + (y - y1)(x2 - x1)/(y2 - y1), which the program truncates (all are
 * positive: floor).  Here that floor is exact, by integer division (the
 * program's float is within 1/(y2 - y1) of it, never across an integer),
 * and each pixel is decided on its own: lit when an odd number of floors
 * lie left of it or one falls on it, which is the spans between sorted
 * pairs, ends included.
 */
START_TEST(test_student_scanline_fill)
{
	static const int v[6][2] = {{100, 400}, {200, 100}, {330, 250}, {450, 100}, {560, 400}, {330, 400}};
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int y = 0; y < 480; y++) {
		int floors[6], k = 0;
		for (int i = 0; i < 6; i++) {
			const int *p = v[i], *q = v[(i + 1) % 6];
			if (p[1] > q[1]) {
				const int *t = p;
				p = q;
				q = t;
			}
			if (y < p[1] || y >= q[1])
				continue;
			int64_t num = (int64_t)p[0] * (q[1] - p[1]) + (int64_t)(y - p[1]) * (q[0] - p[0]);
			ck_assert(num >= 0);
			floors[k++] = (int)(num / (q[1] - p[1]));
		}
		for (int x = 0; x < 640; x++) {
			int left = 0;
			bool on = false;
			for (int i = 0; i < k; i++) {
				left += floors[i] < x;
				on |= floors[i] == x;
			}
			if (left % 2 || on)
				canvas_put(&want, x, y, ega[14]);
		}
	}
	expect_picture("scanfill", "6\n100 400\n200 100\n330 250\n450 100\n560 400\n330 400\n", &want);
}
END_TEST

/*
 * A pie chart of five marks fanned from 0 degrees, each pieslice with
 * fill style i + 1 (SOLID_FILL to BKSLASH_FILL) in colour i + 9: each
 * slice drawn over the last as Borland's masks and the circle's pixels
 * give it (oracle_pieslice), the angles the program's integer shares of
 * 360 (30, 20, 25, 15 and 10 of 100).
 */
START_TEST(test_pie_chart_fan)
{
	static const int marks[5] = {30, 20, 25, 15, 10};
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	char out[128] = "";
	for (int i = 0, st = 0; i < 5; i++) {
		int end = st + marks[i] * 360 / 100;
		oracle_pieslice(&want, 320, 240, st, end, 150, bgi_masks[i + 1], ega[i + 9], ega[15]);
		snprintf(out + strlen(out), sizeof out - strlen(out), "%d %d\n", st, end);
		st = end;
	}
	Run r;
	run("piefan", &(RunOpts){0}, &r);
	ck_assert_str_eq(r.out, out);
	ck_assert(r.have_pic);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi drawings");
	TCase *tc = tcase_create("drawings");
	tcase_add_test(tc, test_bar_chart_bar3d);
	tcase_add_test(tc, test_recursive_fills);
	tcase_add_test(tc, test_student_midpoint_ellipse);
	tcase_add_test(tc, test_indian_flag);
	tcase_add_test(tc, test_hut_of_floodfills);
	tcase_add_test(tc, test_chessboard);
	tcase_add_test(tc, test_sine_and_cosine);
	tcase_add_test(tc, test_sierpinski_triangle);
	tcase_add_test(tc, test_concentric_circles);
	tcase_add_test(tc, test_olympic_rings);
	tcase_add_test(tc, test_student_scanline_fill);
	tcase_add_test(tc, test_pie_chart_fan);
	suite_add_tcase(s, tc);
	return s;
}
