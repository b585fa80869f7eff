/*
 * The core against the X server's own rasterizer, under a private Xvfb.
 * Skips (exit 77) where no Xvfb is installed.
 */

#include <math.h>
#include <stdlib.h>
#include <X11/Xlib.h>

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

static void check_polygons(Shape shape, FillRule rule, int count, const char *tag)
{
	Oracle o;
	oracle_open(&o, server.display, W, H);
	XSetFillRule(o.dpy, o.gc, rule == FILL_EVEN_ODD ? EvenOddRule : WindingRule);
	Canvas ours, theirs;
	canvas_new(&ours, W, H);
	canvas_new(&theirs, W, H);
	unsigned long long seed = 1234 + (unsigned)shape * 17 + (unsigned)rule;
	long total = 0;
	for (int i = 0; i < count; i++) {
		Point p[40];
		XPoint xp[40];
		int n = make_polygon(&seed, shape, p, 40);
		for (int k = 0; k < n; k++)
			xp[k] = (XPoint){(short)p[k].x, (short)p[k].y};
		canvas_clear(&ours, 0);
		poly_fill(&ours, p, (size_t)n, rule, 0xffffff);
		oracle_clear(&o);
		XFillPolygon(o.dpy, o.pix, o.gc, xp, n, Complex, CoordModeOrigin);
		oracle_read(&o, &theirs);
		long d = oracle_diff(&ours, &theirs, tag);
		ck_assert_msg(d == 0, "%s polygon %d (%d vertices): %ld pixels differ", tag, i, n, d);
		total += d;
	}
	ck_assert_int_eq(total, 0);
	canvas_free(&ours);
	canvas_free(&theirs);
	oracle_close(&o);
}

/* Convex polygons fill exactly as XFillPolygon fills them. */
START_TEST(convex_equals_xfillpolygon)
{
	check_polygons(CONVEX, FILL_EVEN_ODD, 150, "convex");
}
END_TEST

/* Concave stars equal XFillPolygon in both fill rules. */
START_TEST(star_equals_xfillpolygon)
{
	check_polygons(STAR, FILL_EVEN_ODD, 150, "star-evenodd");
	check_polygons(STAR, FILL_NONZERO, 150, "star-winding");
}
END_TEST

/* Random self-intersecting polygons equal XFillPolygon in both fill rules. */
START_TEST(self_intersecting_equals_xfillpolygon)
{
	check_polygons(RANDOM, FILL_EVEN_ODD, 200, "random-evenodd");
	check_polygons(RANDOM, FILL_NONZERO, 200, "random-winding");
}
END_TEST

Suite *make_suite(void)
{
	if (!xvfb_available()) {
		printf("SKIP: no Xvfb installed\n");
		exit(77);
	}
	Suite *s = suite_create("xoracle");
	TCase *t = tcase_create("polyfill");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_set_timeout(t, 120);
	tcase_add_test(t, convex_equals_xfillpolygon);
	tcase_add_test(t, star_equals_xfillpolygon);
	tcase_add_test(t, self_intersecting_equals_xfillpolygon);
	suite_add_tcase(s, t);
	return s;
}
