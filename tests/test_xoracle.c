/*
 * The core against the X server's own rasterizer, under a private Xvfb.
 * Skips (exit 77) where no Xvfb is installed.
 */

#include <math.h>
#include <stdlib.h>
#include <X11/Xlib.h>

#include "cglab/circle.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "testutil.h"
#include "xoracle.h"

enum { W = 256, H = 192 };

static Xvfb server;

static void start_server(void)
{
	static const char *const args[] = {"-linebias", "216", NULL};
	if (!xvfb_start(&server, 640, 480, 24, args)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
}

static void stop_server(void)
{
	xvfb_stop(&server);
}

typedef enum { CONVEX, STAR, RANDOM } Shape;

/* A random polygon of the given kind with vertices around the pixmap. */
static int make_polygon(unsigned long long *seed, Shape shape, Point *p, int max)
{
	int n = shape == RANDOM ? test_range(seed, 3, max) : test_range(seed, 3, max < 12 ? max : 12);
	int cx = test_range(seed, 0, W), cy = test_range(seed, 0, H);
	for (int i = 0; i < n; i++) {
		if (shape == RANDOM) {
			p[i] = (Point){test_range(seed, -40, W + 40), test_range(seed, -40, H + 40)};
			continue;
		}
		double a = 2 * 3.141592653589793 * i / n;
		double r = shape == CONVEX ? test_range(seed, 40, 120)
		                           : (i % 2 ? test_range(seed, 10, 40) : test_range(seed, 60, 130));
		p[i] = (Point){cx + (int)(r * cos(a)), cy + (int)(r * sin(a))};
	}
	return n;
}

enum { MAX_VERTICES = 600 };

/*
 * count polygons of up to max vertices (<= MAX_VERTICES) against
 * XFillPolygon, ours drawn with the canvas clipped to clip and the server's
 * picture cut to it.
 */
static void check_polygons_clipped(Shape shape, FillRule rule, int count, int max, Rect clip,
                                   const char *tag)
{
	Oracle o;
	oracle_open(&o, server.display, W, H);
	XSetFillRule(o.dpy, o.gc, rule == POLY_EVEN_ODD ? EvenOddRule : WindingRule);
	Canvas ours, theirs;
	canvas_new(&ours, W, H);
	canvas_new(&theirs, W, H);
	unsigned long long seed = 1234 + (unsigned)shape * 17 + (unsigned)rule;
	long total = 0;
	for (int i = 0; i < count; i++) {
		Point p[MAX_VERTICES];
		XPoint xp[MAX_VERTICES];
		int n = make_polygon(&seed, shape, p, max);
		for (int k = 0; k < n; k++)
			xp[k] = (XPoint){(short)p[k].x, (short)p[k].y};
		canvas_reset_clip(&ours);
		canvas_clear(&ours, 0);
		canvas_set_clip(&ours, clip);
		poly_fill(&ours, p, (size_t)n, rule, 0xffffff);
		oracle_clear(&o);
		XFillPolygon(o.dpy, o.pix, o.gc, xp, n, Complex, CoordModeOrigin);
		oracle_read(&o, &theirs);
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
				if (!rect_contains(clip, x, y))
					theirs.pixels[(size_t)y * (size_t)theirs.stride + (size_t)x] = 0;
		long d = oracle_diff(&ours, &theirs, tag, 0);
		ck_assert_msg(d == 0, "%s polygon %d (%d vertices): %ld pixels differ", tag, i, n, d);
		total += d;
	}
	ck_assert_int_eq(total, 0);
	canvas_free(&ours);
	canvas_free(&theirs);
	oracle_close(&o);
}

static void check_polygons_of(Shape shape, FillRule rule, int count, int max, const char *tag)
{
	check_polygons_clipped(shape, rule, count, max, (Rect){0, 0, W, H}, tag);
}

static void check_polygons(Shape shape, FillRule rule, int count, const char *tag)
{
	check_polygons_of(shape, rule, count, 40, tag);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Convex polygons fill exactly as XFillPolygon fills them. */
START_TEST(convex_equals_xfillpolygon)
{
	check_polygons(CONVEX, POLY_EVEN_ODD, 150, "convex");
}
END_TEST

/* Concave stars equal XFillPolygon in both fill rules. */
START_TEST(star_equals_xfillpolygon)
{
	check_polygons(STAR, POLY_EVEN_ODD, 150, "star-evenodd");
	check_polygons(STAR, POLY_NONZERO, 150, "star-winding");
}
END_TEST

/* Random self-intersecting polygons equal XFillPolygon in both fill rules. */
START_TEST(self_intersecting_equals_xfillpolygon)
{
	check_polygons(RANDOM, POLY_EVEN_ODD, 200, "random-evenodd");
	check_polygons(RANDOM, POLY_NONZERO, 200, "random-winding");
}
END_TEST

/*
 * Random polygons of hundreds of vertices: from about a hundred on, their
 * crossings are so many (one in fewer than 8 pixels) that polyfill.c counts
 * them in cells rather than sorting them, and below, the edges cross each
 * other so much that it sorts them by qsort rather than by insertion; the
 * pixels are still the server's.  Clipped, the counted crossings left of
 * the clip's first pixel and right of its last are there too.
 */
START_TEST(many_crossings_equals_xfillpolygon)
{
	check_polygons_of(RANDOM, POLY_EVEN_ODD, 20, MAX_VERTICES, "many-evenodd");
	check_polygons_of(RANDOM, POLY_NONZERO, 20, MAX_VERTICES, "many-winding");
	Rect clip = {37, 23, 601, 452};
	check_polygons_clipped(RANDOM, POLY_EVEN_ODD, 10, MAX_VERTICES, clip, "many-evenodd-clip");
	check_polygons_clipped(RANDOM, POLY_NONZERO, 10, MAX_VERTICES, clip, "many-winding-clip");
}
END_TEST

typedef struct {
	Canvas *c;
	uint32_t bit;
} XorPlot;

static void plot_xor(void *ctx, int x, int y, int64_t i)
{
	XorPlot *p = ctx;
	(void)i;
	p->c->pixels[y * p->c->stride + x] ^= p->bit;
}

/*
 * Draws the line (x0,y0)-(x1,y1) into acc by toggling bit: through
 * line_walk's plot callback, or (fast) with line_draw into the empty
 * scratch canvas, whose lit pixels are then toggled in acc and cleared.
 * Only the endpoints' bounding box is visited; a pixel line_draw lit
 * outside it stays in scratch, which the caller checks is empty.
 */
static void draw_xor(bool fast, Canvas *acc, Canvas *scratch, int x0, int y0, int x1, int y1,
                     uint32_t bit)
{
	if (!fast) {
		XorPlot p = {acc, bit};
		line_walk(acc->clip, x0, y0, x1, y1, plot_xor, &p);
		return;
	}
	line_draw(scratch, x0, y0, x1, y1, 1);
	Rect box = rect_intersect((Rect){x0 < x1 ? x0 : x1, y0 < y1 ? y0 : y1,
	                                 (x0 > x1 ? x0 : x1) + 1, (y0 > y1 ? y0 : y1) + 1},
	                          (Rect){0, 0, W, H});
	for (int y = box.y0; y < box.y1; y++)
		for (int x = box.x0; x < box.x1; x++)
			if (scratch->pixels[y * W + x]) {
				acc->pixels[y * W + x] ^= bit;
				scratch->pixels[y * W + x] = 0;
			}
}

/*
 * 10,000 random lines, many leaving the pixmap, drawn by the core and by
 * XDrawLine on Xvfb -linebias 216.  Lines are drawn in batches with
 * GXxor, line k toggling bit k mod 24 on both sides, so any pixel either
 * side lit differently shows in the batch's final image; the two images
 * are compared whole and the first difference reported.
 */
static void check_lines(bool fast)
{
	enum { BATCH = 250, LINES = 10000 };
	Oracle o;
	oracle_open(&o, server.display, W, H);
	Canvas ours, theirs, scratch, empty;
	canvas_new(&ours, W, H);
	canvas_new(&theirs, W, H);
	canvas_new(&scratch, W, H);
	canvas_new(&empty, W, H);
	canvas_clear(&scratch, 0);
	canvas_clear(&empty, 0);
	unsigned long long seed = 2024;
	for (int b = 0; b < LINES / BATCH; b++) {
		canvas_clear(&ours, 0);
		XSetFunction(o.dpy, o.gc, GXcopy);
		oracle_clear(&o);
		XSetFunction(o.dpy, o.gc, GXxor);
		for (int k = 0; k < BATCH; k++) {
			int x0 = test_range(&seed, -120, W + 120), y0 = test_range(&seed, -120, H + 120);
			int x1 = test_range(&seed, -120, W + 120), y1 = test_range(&seed, -120, H + 120);
			if (k % 2) { /* half of them short: line_draw's short-line paths */
				x1 = x0 + test_range(&seed, -16, 16);
				y1 = y0 + test_range(&seed, -16, 16);
			}
			uint32_t bit = 1u << (k % 24);
			draw_xor(fast, &ours, &scratch, x0, y0, x1, y1, bit);
			XSetForeground(o.dpy, o.gc, bit);
			XDrawLine(o.dpy, o.pix, o.gc, x0, y0, x1, y1);
		}
		oracle_read(&o, &theirs);
		int x, y;
		ck_assert_msg(!oracle_first_difference(&scratch, &empty, &x, &y),
		              "batch %d: line_draw lit (%d,%d), outside its line's bounding box", b, x, y);
		if (oracle_first_difference(&ours, &theirs, &x, &y))
			ck_abort_msg("%s, batch %d: first difference at (%d,%d): %06x ours, %06x X "
			             "(bit k: line k mod 24 of the batch)",
			             fast ? "line_draw" : "line_walk", b, x, y, ours.pixels[y * W + x],
			             theirs.pixels[y * W + x]);
	}
	canvas_free(&ours);
	canvas_free(&theirs);
	canvas_free(&scratch);
	canvas_free(&empty);
	oracle_close(&o);
}

/* Bresenham's walk (line_walk, what the trace and clipping use) equals XDrawLine. */
START_TEST(bresenham_walk_equals_xdrawline)
{
	check_lines(false);
}
END_TEST

/* line_draw, the fast path every lab draws with, equals XDrawLine. */
START_TEST(line_draw_equals_xdrawline)
{
	check_lines(true);
}
END_TEST

/*
 * Draws the circle (or disc) of every radius from 0 to 340 with the core and
 * with XDrawArc (XFillArc) and compares them.  Only the square around each
 * circle is cleared and read back (a fraction of the 700x700 pixmap); a
 * pixel the core drew outside that square stays in `ours` after the
 * square is cleared, which the comparison with an empty canvas catches.
 */
static void check_arcs(bool filled)
{
	enum { S = 700 };
	Oracle o;
	oracle_open(&o, server.display, S, S);
	Canvas ours, theirs, empty;
	canvas_new(&ours, S, S);
	canvas_new(&theirs, S, S);
	canvas_new(&empty, S, S);
	canvas_clear(&ours, 0);
	canvas_clear(&empty, 0);
	const char *tag = filled ? "disc" : "circle";
	for (int r = 0; r <= 340; r++) {
		int cx = filled ? 350 + r % 3 : 350 - r % 7, cy = filled ? 350 - r % 4 : 350 + r % 5;
		Rect box = {cx - r - 2, cy - r - 2, cx + r + 3, cy + r + 3};
		if (filled) {
			circle_fill(&ours, cx, cy, r, 0xffffff);
			XFillArc(o.dpy, o.pix, o.gc, cx - r, cy - r, (unsigned)(2 * r), (unsigned)(2 * r), 0,
			         360 * 64);
		} else {
			circle_draw(&ours, cx, cy, r, 0xffffff);
			XDrawArc(o.dpy, o.pix, o.gc, cx - r, cy - r, (unsigned)(2 * r), (unsigned)(2 * r), 0,
			         360 * 64);
		}
		oracle_read_rect(&o, &theirs, box);
		Canvas a, b;
		canvas_sub(&ours, box, &a);
		canvas_sub(&theirs, box, &b);
		/* The documented exceptions of the outline (circle.h): r = 0 and r = 1. */
		long expected = filled ? 0 : r == 0 ? 1 : r == 1 ? 4 : 0;
		long d = oracle_diff(&a, &b, tag, expected);
		ck_assert_msg(d == expected, "%s of radius %d: %ld pixels differ, expected %ld", tag, r, d,
		              expected);
		canvas_fill_rect(&ours, box, 0);
		int x, y;
		ck_assert_msg(!oracle_first_difference(&ours, &empty, &x, &y),
		              "%s of radius %d: a pixel at (%d,%d), outside its square", tag, r, x, y);
		XSetForeground(o.dpy, o.gc, 0);
		XFillRectangle(o.dpy, o.pix, o.gc, box.x0, box.y0, (unsigned)(box.x1 - box.x0),
		               (unsigned)(box.y1 - box.y0));
		XSetForeground(o.dpy, o.gc, 0xffffff);
	}
	canvas_free(&ours);
	canvas_free(&theirs);
	canvas_free(&empty);
	oracle_close(&o);
}

/* The midpoint circle equals XDrawArc for every radius from 2 to 340 (r = 0, 1: documented). */
START_TEST(circle_equals_xdrawarc)
{
	check_arcs(false);
}
END_TEST

/* The filled disc equals XFillArc for every radius from 0 to 340. */
START_TEST(disc_equals_xfillarc)
{
	check_arcs(true);
}
END_TEST

/*
 * Wide lines against XDrawLine with a line width (CapButt).  Tolerance:
 * pixels whose centres lie exactly on a long edge of the ideal rectangle
 * (slopes like 3:4, where the corners land on pixel centres) may go either
 * way, since the X server computes the edges in fixed point: at most 12
 * pixels on any line and 1 in 10,000 of all lit pixels.
 */
START_TEST(wide_lines_near_xdrawline)
{
	Oracle o;
	oracle_open(&o, server.display, W, H);
	Canvas ours, theirs;
	canvas_new(&ours, W, H);
	canvas_new(&theirs, W, H);
	unsigned long long seed = 77;
	static const int widths[] = {2, 3, 4, 5, 8, 11, 15};
	for (size_t wi = 0; wi < sizeof widths / sizeof widths[0]; wi++) {
		int width = widths[wi];
		XSetLineAttributes(o.dpy, o.gc, (unsigned)width, LineSolid, CapButt, JoinMiter);
		long diff = 0, lit = 0;
		for (int k = 0; k < 300; k++) {
			int x0 = test_range(&seed, -50, W + 50), y0 = test_range(&seed, -50, H + 50);
			int x1 = test_range(&seed, -50, W + 50), y1 = test_range(&seed, -50, H + 50);
			if (x0 == x1 && y0 == y1)
				continue;
			canvas_clear(&ours, 0);
			oracle_clear(&o);
			LinePen pen = {{LINE_BRESENHAM, 1, 1, width}, 0};
			line_styled(&ours, &pen, x0, y0, x1, y1, 0xffffff);
			XDrawLine(o.dpy, o.pix, o.gc, x0, y0, x1, y1);
			oracle_read(&o, &theirs);
			long d = 0;
			for (int i = 0; i < W * H; i++) {
				d += (ours.pixels[i] != 0) != (theirs.pixels[i] != 0);
				lit += theirs.pixels[i] != 0;
			}
			ck_assert_msg(d <= 12, "width %d (%d,%d)-(%d,%d): %ld pixels differ", width, x0, y0,
			              x1, y1, d);
			diff += d;
		}
		ck_assert_msg(diff * 10000 <= lit, "width %d: %ld of %ld pixels differ", width, diff, lit);
	}
	canvas_free(&ours);
	canvas_free(&theirs);
	oracle_close(&o);
}
END_TEST

Suite *make_suite(void)
{
	xvfb_require();
	Suite *s = suite_create("xoracle");
	TCase *t = tcase_create("polyfill");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_add_test(t, convex_equals_xfillpolygon);
	tcase_add_test(t, star_equals_xfillpolygon);
	tcase_add_test(t, self_intersecting_equals_xfillpolygon);
	tcase_add_test(t, many_crossings_equals_xfillpolygon);
	suite_add_tcase(s, t);
	t = tcase_create("lines and circles");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_add_test(t, bresenham_walk_equals_xdrawline);
	tcase_add_test(t, line_draw_equals_xdrawline);
	tcase_add_test(t, circle_equals_xdrawarc);
	tcase_add_test(t, disc_equals_xfillarc);
	tcase_add_test(t, wide_lines_near_xdrawline);
	suite_add_tcase(s, t);
	return s;
}
