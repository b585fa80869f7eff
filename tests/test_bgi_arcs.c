/*
 * THICK_WIDTH on curves (tests/bgi/thickarcs.c): a thick arc is the arcs of
 * radii r - 1, r and r + 1, each the core's midpoint circle's pixels whose
 * direction from the centre lies on the arc; a thick pie slice is its
 * fill, that thick arc, and its two radii as Borland's thick lines
 * (test_thick_line) to the arc's end points, (x + r cos t, y - r sin t)
 * rounded, which getarccoords reports.
 */

#include <math.h>
#include <stdio.h>

#include "cglab/circle.h"
#include "bgirun.h"
#include "testutil.h"

/* The pixels of the midpoint circles of radii r - 1..r + 1 about (cx, cy) on the arc st..end, in colour. */
static void thick_arc(Canvas *c, int cx, int cy, int st, int end, int r, uint32_t color)
{
	Canvas ring;
	ck_assert(canvas_new(&ring, c->width, c->height));
	for (int rad = r - 1; rad <= r + 1; rad++)
		circle_draw(&ring, cx, cy, rad, 1);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (ring.pixels[(size_t)y * (size_t)ring.stride + (size_t)x] &&
			    direction_on_arc(x - cx, y - cy, st, end))
				canvas_put(c, x, y, color);
	canvas_free(&ring);
}

/* The arc's end point at t degrees, rounded half away from zero. */
static void end_point(int cx, int cy, int t, int r, int *x, int *y)
{
	*x = cx + (int)lround(r * cos(t * M_PI / 180.0));
	*y = cy - (int)lround(r * sin(t * M_PI / 180.0));
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(test_thick_arc_and_pie_slice)
{
	Run r;
	run("thickarcs", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	int x0, y0, x1, y1;
	end_point(450, 200, 45, 90, &x0, &y0);
	end_point(450, 200, 160, 90, &x1, &y1);
	char want_out[64];
	snprintf(want_out, sizeof want_out, "%d %d %d %d\n", x0, y0, x1, y1);
	ck_assert_str_eq(r.out, want_out);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	thick_arc(&want, 150, 150, 30, 250, 60, ega[14]);
	/* The slice's fill: the pixel centres of the disc on its angles (and the centre). */
	for (int dy = -90; dy <= 90; dy++) {
		int w = (int)floor(90 * sqrt(1.0 - dy * dy / 8100.0) + 1e-9);
		for (int dx = -w; dx <= w; dx++)
			if ((dx == 0 && dy == 0) || direction_on_arc(dx, dy, 45, 160))
				canvas_put(&want, 450 + dx, 200 + dy, ega[4]);
	}
	thick_arc(&want, 450, 200, 45, 160, 90, ega[15]);
	test_thick_line(&want, 450, 200, x0, y0, 0xffffu, 0, ega[15]);
	test_thick_line(&want, 450, 200, x1, y1, 0xffffu, 0, ega[15]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi thick curves");
	TCase *t = tcase_create("THICK_WIDTH");
	tcase_add_test(t, test_thick_arc_and_pie_slice);
	suite_add_tcase(s, t);
	return s;
}
