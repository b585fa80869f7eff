#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/circle.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Radius 3: the textbook octant (0,3) (1,3) (2,2) and its mirror images. */
START_TEST(radius_three)
{
	Point o[8];
	ck_assert_uint_eq(circle_octant(3, o, 8), 3);
	ck_assert(o[0].x == 0 && o[0].y == 3);
	ck_assert(o[1].x == 1 && o[1].y == 3);
	ck_assert(o[2].x == 2 && o[2].y == 2);
	Canvas c;
	canvas_new(&c, 7, 7);
	circle_draw(&c, 3, 3, 3, 1);
	static const char *const want[] = {"..###..", ".#...#.", "#.....#", "#.....#",
	                                   "#.....#", ".#...#.", "..###.."};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* Every circle is symmetric under the eight reflections of the square. */
START_TEST(eight_way_symmetry)
{
	enum { S = 101 };
	Canvas c;
	canvas_new(&c, S, S);
	for (int r = 0; r <= 50; r++) {
		canvas_clear(&c, 0);
		circle_draw(&c, 50, 50, r, 1);
		int bad = -1; /* the first pixel whose mirror images differ from it */
		for (int y = 0; y < S && bad < 0; y++)
			for (int x = 0; x < S && bad < 0; x++) {
				uint32_t v = c.pixels[y * S + x];
				int dx = x - 50, dy = y - 50;
				if (v != c.pixels[(50 + dy) * S + (50 - dx)] || v != c.pixels[(50 - dy) * S + (50 + dx)] ||
				    v != c.pixels[(50 + dx) * S + (50 + dy)])
					bad = y * S + x;
			}
		ck_assert_msg(bad < 0, "radius %d: pixel (%d,%d) differs from a mirror image", r, bad % S,
		              bad / S);
	}
	canvas_free(&c);
}
END_TEST

/* Each octant point is the nearest the midpoint rule allows: x^2+y^2 within r of r^2. */
START_TEST(octant_points_near_circle)
{
	Point o[2000];
	for (int r = 1; r < 1000; r += 7) {
		size_t n = circle_octant(r, o, 2000);
		for (size_t i = 0; i < n; i++) {
			long e = (long)o[i].x * o[i].x + (long)o[i].y * o[i].y - (long)r * r;
			ck_assert_int_le(labs(e), r);
			ck_assert_int_eq(o[i].x, (int)i);
			if (i)
				ck_assert(o[i].y == o[i - 1].y || o[i].y == o[i - 1].y - 1);
		}
	}
}
END_TEST

/*
 * The count past cap is the walk's count: for every radius up to 3000,
 * circle_octant with room for 5 points returns what it returns with room
 * for all of them; and for the largest radius, which is counted, not
 * walked (about 1.5e9 steps), the count ends where x = y, near r / sqrt 2.
 */
START_TEST(octant_count_past_cap)
{
	static Point o[3000];
	Point few[5];
	for (int r = 0; r <= 3000; r++) {
		size_t n = circle_octant(r, o, 3000);
		ck_assert_msg(circle_octant(r, few, 5) == n, "radius %d: %zu points with cap 5, %zu with room",
		              r, circle_octant(r, few, 5), n);
		ck_assert_int_eq(few[n < 5 ? n - 1 : 4].x, o[n < 5 ? n - 1 : 4].x);
	}
	size_t n = circle_octant(INT_MAX, few, 5);
	double end = INT_MAX / sqrt(2.0);
	ck_assert_msg(fabs((double)n - (end + 1)) < 2, "INT_MAX: %zu points, about %.0f expected", n, end + 1);
}
END_TEST

/*
 * A clipped circle lights exactly the visible part of the whole circle.  The
 * whole circle is drawn on a canvas with a margin large enough to hold it
 * (so by the unclipped walk, every image at every step) and cut out: the
 * clipped walk, image by image over its own steps, must light the same
 * pixels.
 */
static void assert_clipped_is_cut_out(Canvas *whole, Canvas *part, int cx, int cy, int r,
                                      Rect clip)
{
	int margin = (whole->width - part->width) / 2;
	canvas_clear(whole, 0);
	canvas_clear(part, 0);
	circle_draw(whole, cx + margin, cy + margin, r, 1);
	canvas_set_clip(part, clip);
	circle_draw(part, cx, cy, r, 1);
	/* One assertion for the whole picture (check records every assertion). */
	int bad = -1;
	for (int y = 0; y < part->height && bad < 0; y++)
		for (int x = 0; x < part->width; x++) {
			uint32_t want = rect_contains(clip, x, y)
			                        ? whole->pixels[(y + margin) * whole->stride + x + margin]
			                        : 0;
			if (part->pixels[y * part->stride + x] != want) {
				bad = y * part->width + x;
				break;
			}
		}
	ck_assert_msg(bad < 0, "circle (%d, %d) r %d, clip [%d, %d) x [%d, %d): pixel (%d, %d)", cx,
	              cy, r, clip.x0, clip.x1, clip.y0, clip.y1, bad % part->width,
	              bad / part->width);
}

/*
 * Radii to 400: circle.c walks a clipped circle of radius up to 256 whole,
 * testing every image, and a larger one piece by piece; both are here.
 */
START_TEST(clip_is_subset)
{
	enum { S = 200, MARGIN = 460 };
	Canvas whole, part;
	canvas_new(&whole, S + 2 * MARGIN, S + 2 * MARGIN);
	canvas_new(&part, S, S);
	unsigned long long seed = 3;
	for (int k = 0; k < 1000; k++) {
		int cx = test_range(&seed, -50, 250), cy = test_range(&seed, -50, 250);
		int r = test_range(&seed, 0, 400);
		Rect clip = {test_range(&seed, 0, 100), test_range(&seed, 0, 100),
		             test_range(&seed, 100, 200), test_range(&seed, 100, 200)};
		assert_clipped_is_cut_out(&whole, &part, cx, cy, r, clip);
	}
	canvas_free(&whole);
	canvas_free(&part);
}
END_TEST

/* Every radius to 40 with each clip edge crossing the circle at every height. */
START_TEST(clip_edges_at_every_height)
{
	enum { S = 120, MARGIN = 50 };
	Canvas whole, part;
	canvas_new(&whole, S + 2 * MARGIN, S + 2 * MARGIN);
	canvas_new(&part, S, S);
	const Rect clip = {20, 20, 100, 100};
	for (int r = 0; r <= 40; r++)
		for (int d = -r - 1; d <= r + 1; d++) {
			assert_clipped_is_cut_out(&whole, &part, 60, clip.y0 + d, r, clip);
			assert_clipped_is_cut_out(&whole, &part, 60, clip.y1 - 1 + d, r, clip);
			assert_clipped_is_cut_out(&whole, &part, clip.x0 + d, 60, r, clip);
			assert_clipped_is_cut_out(&whole, &part, clip.x1 - 1 + d, 60, r, clip);
			assert_clipped_is_cut_out(&whole, &part, clip.x0 + d, clip.y0 + d, r, clip);
		}
	canvas_free(&whole);
	canvas_free(&part);
}
END_TEST

/* Huge circles that graze the canvas draw their visible arc, quickly. */
START_TEST(huge_circles_safe)
{
	Canvas c;
	canvas_new(&c, 64, 64);
	/* Centre far left: the arc passes through (32, y) near the canvas. */
	circle_draw(&c, 32 - 2000000000, 32, 2000000000, 1);
	long lit = 0;
	for (int i = 0; i < 64 * 64; i++)
		lit += c.pixels[i];
	ck_assert_int_gt(lit, 60); /* a near-vertical arc down the middle */
	ck_assert_int_le(lit, 66);
	circle_draw(&c, INT_MAX, INT_MIN, INT_MAX, 1);
	circle_fill(&c, INT_MIN, 0, INT_MAX, 2);
	circle_fill(&c, 32, 32, INT_MAX, 3);
	ck_assert_uint_eq(c.pixels[0], 3);
	circle_draw(&c, 0, 0, -5, 1);
	canvas_free(&c);
}
END_TEST

/* The disc contains the circle's interior and lies inside radius r. */
START_TEST(disc_inside_radius)
{
	enum { S = 81 };
	Canvas c;
	canvas_new(&c, S, S);
	for (int r = 1; r <= 40; r++) {
		canvas_clear(&c, 0);
		circle_fill(&c, 40, 40, r, 1);
		int bad = -1; /* the first pixel strictly inside and unlit, or strictly outside and lit */
		for (int y = 0; y < S && bad < 0; y++)
			for (int x = 0; x < S && bad < 0; x++) {
				long d = (long)(x - 40) * (x - 40) + (long)(y - 40) * (y - 40);
				if ((d < (long)r * r && c.pixels[y * S + x] != 1) ||
				    (d > (long)r * r && c.pixels[y * S + x] != 0))
					bad = y * S + x;
			}
		ck_assert_msg(bad < 0, "radius %d: pixel (%d,%d) is %u", r, bad % S, bad / S,
		              bad < 0 ? 0 : c.pixels[bad]);
	}
	canvas_free(&c);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("circle");
	TCase *t = tcase_create("midpoint");
	tcase_add_test(t, radius_three);
	tcase_add_test(t, eight_way_symmetry);
	tcase_add_test(t, octant_points_near_circle);
	tcase_add_test(t, octant_count_past_cap);
	tcase_add_test(t, clip_is_subset);
	tcase_add_test(t, clip_edges_at_every_height);
	tcase_add_test(t, huge_circles_safe);
	tcase_add_test(t, disc_inside_radius);
	suite_add_tcase(s, t);
	return s;
}
