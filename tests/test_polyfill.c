#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/polyfill.h"
#include "testutil.h"

/* A square [1,5) x [1,4): left and top edges in, right and bottom out. */
START_TEST(square_half_open)
{
	Canvas c;
	canvas_new(&c, 7, 5);
	Point sq[] = {{1, 1}, {5, 1}, {5, 4}, {1, 4}};
	poly_fill(&c, sq, 4, POLY_EVEN_ODD, 1);
	static const char *const want[] = {".......", ".####..", ".####..", ".####..", "......."};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* A right triangle: the hypotenuse's exact crossings, ceil(xl)..ceil(xr)-1. */
START_TEST(triangle_exact_crossings)
{
	Canvas c;
	canvas_new(&c, 6, 6);
	Point t[] = {{0, 0}, {4, 0}, {0, 4}};
	poly_fill(&c, t, 3, POLY_EVEN_ODD, 1);
	/* Row y: x from 0 to 4 - y exclusive. */
	static const char *const want[] = {"####..", "###...", "##....", "#.....", "......", "......"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* A pentagram: even-odd leaves the centre empty, non-zero fills it. */
START_TEST(star_fill_rules)
{
	Canvas eo, nz;
	canvas_new(&eo, 40, 40);
	canvas_new(&nz, 40, 40);
	Point star[] = {{20, 2}, {31, 36}, {2, 14}, {38, 14}, {9, 36}};
	poly_fill(&eo, star, 5, POLY_EVEN_ODD, 1);
	poly_fill(&nz, star, 5, POLY_NONZERO, 1);
	ck_assert_uint_eq(eo.pixels[22 * 40 + 20], 0);
	ck_assert_uint_eq(nz.pixels[22 * 40 + 20], 1);
	/* Outside the pentagon both agree, and a point tip is filled in both. */
	ck_assert_uint_eq(eo.pixels[6 * 40 + 20], 1);
	ck_assert_uint_eq(nz.pixels[6 * 40 + 20], 1);
	for (int i = 0; i < 1600; i++)
		ck_assert(eo.pixels[i] <= nz.pixels[i]);
	canvas_free(&eo);
	canvas_free(&nz);
}
END_TEST

/* Degenerate input lights nothing: < 3 vertices, zero area, collinear. */
START_TEST(degenerate_polygons_empty)
{
	Canvas c;
	canvas_new(&c, 10, 10);
	Point two[] = {{1, 1}, {8, 8}};
	Point flat[] = {{1, 4}, {8, 4}, {5, 4}};
	Point line[] = {{1, 1}, {5, 5}, {9, 9}};
	Point same[] = {{3, 3}, {3, 3}, {3, 3}, {3, 3}};
	poly_fill(&c, two, 2, POLY_EVEN_ODD, 1);
	poly_fill(&c, flat, 3, POLY_EVEN_ODD, 1);
	poly_fill(&c, line, 3, POLY_NONZERO, 1);
	poly_fill(&c, same, 4, POLY_NONZERO, 1);
	poly_fill(&c, NULL, 0, POLY_NONZERO, 1);
	for (int i = 0; i < 100; i++)
		ck_assert_uint_eq(c.pixels[i], 0);
	canvas_free(&c);
}
END_TEST

/* Adds one to every pixel a polygon lights (via a scratch canvas). */
static void count_fill(Canvas *scratch, int *counts, const Point *p, size_t n)
{
	canvas_clear(scratch, 0);
	poly_fill(scratch, p, n, POLY_EVEN_ODD, 1);
	for (int i = 0; i < scratch->width * scratch->height; i++)
		counts[i] += (int)scratch->pixels[i];
}

/*
 * A convex polygon cut into a fan of triangles: every pixel of the polygon
 * is lit by exactly one triangle (the shared-edge rule), none outside.
 */
START_TEST(shared_edges_light_once)
{
	enum { W = 64, H = 64 };
	Canvas scratch, whole;
	canvas_new(&scratch, W, H);
	canvas_new(&whole, W, H);
	int *counts = calloc(W * H, sizeof *counts);
	unsigned long long seed = 7;
	for (int iter = 0; iter < 200; iter++) {
		/* A random convex polygon: points on an ellipse, in angle order. */
		Point p[8];
		int n = test_range(&seed, 3, 8);
		int cx = test_range(&seed, 20, 44), cy = test_range(&seed, 20, 44);
		int rx = test_range(&seed, 3, 19), ry = test_range(&seed, 3, 19);
		int start = test_range(&seed, 0, 359);
		for (int i = 0; i < n; i++) {
			double a = (start + i * 360.0 / n) * 3.14159265358979 / 180;
			p[i] = (Point){cx + (int)(rx * cos(a)), cy + (int)(ry * sin(a))};
		}
		memset(counts, 0, W * H * sizeof *counts);
		for (int i = 1; i + 1 < n; i++) {
			Point tri[3] = {p[0], p[i], p[i + 1]};
			count_fill(&scratch, counts, tri, 3);
		}
		canvas_clear(&whole, 0);
		poly_fill(&whole, p, (size_t)n, POLY_EVEN_ODD, 1);
		int i = 0;
		while (i < W * H && counts[i] == (int)whole.pixels[i])
			i++;
		ck_assert_msg(i == W * H, "iter %d: first difference at pixel (%d,%d): lit %d times, polygon %u",
		              iter, i % W, i / W, i < W * H ? counts[i] : 0, i < W * H ? whole.pixels[i] : 0);
	}
	free(counts);
	canvas_free(&scratch);
	canvas_free(&whole);
}
END_TEST

/* A clip rectangle limits the fill to exactly the clipped part. */
START_TEST(clipped_fill_is_subset)
{
	Canvas a, b;
	canvas_new(&a, 50, 50);
	canvas_new(&b, 50, 50);
	Point p[] = {{-20, 5}, {45, -30}, {70, 40}, {10, 60}};
	poly_fill(&a, p, 4, POLY_NONZERO, 1);
	canvas_set_clip(&b, (Rect){10, 12, 33, 41});
	poly_fill(&b, p, 4, POLY_NONZERO, 1);
	for (int y = 0; y < 50; y++)
		for (int x = 0; x < 50; x++) {
			bool in = x >= 10 && x < 33 && y >= 12 && y < 41;
			ck_assert_uint_eq(b.pixels[y * 50 + x], in ? a.pixels[y * 50 + x] : 0);
		}
	canvas_free(&a);
	canvas_free(&b);
}
END_TEST

/* Vertices at INT_MIN / INT_MAX: no overflow, the canvas is covered. */
START_TEST(huge_vertices_safe)
{
	Canvas c;
	canvas_new(&c, 16, 16);
	Point p[] = {{INT_MIN, INT_MIN}, {INT_MAX, INT_MIN}, {INT_MAX, INT_MAX}, {INT_MIN, INT_MAX}};
	poly_fill(&c, p, 4, POLY_EVEN_ODD, 5);
	for (int i = 0; i < 256; i++)
		ck_assert_uint_eq(c.pixels[i], 5);
	/* A sliver crossing the canvas from far away. */
	canvas_clear(&c, 0);
	Point s[] = {{-1000000000, 0}, {1000000000, 8}, {1000000000, 9}};
	poly_fill(&c, s, 3, POLY_EVEN_ODD, 1);
	canvas_free(&c);
}
END_TEST

/* Two contours, the inner reversed: a hole under non-zero and even-odd. */
START_TEST(contours_make_holes)
{
	Canvas c;
	canvas_new(&c, 8, 8);
	Point p[] = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {2, 2}, {2, 6}, {6, 6}, {6, 2}};
	size_t counts[] = {4, 4};
	poly_fill_contours(&c, p, counts, 2, POLY_NONZERO, 1);
	static const char *const want[] = {"########", "########", "##....##", "##....##",
	                                   "##....##", "##....##", "########", "########"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* A polygon of 20,000 vertices (a fine star) fills in bounded time, inside its circle. */
START_TEST(thousands_of_vertices)
{
	enum { N = 20000, S = 400 };
	Point *p = malloc(N * sizeof *p);
	for (int i = 0; i < N; i++) {
		double a = 2 * M_PI * i / N, r = i % 2 ? 120 : 190;
		p[i] = (Point){S / 2 + (int)lround(r * cos(a)), S / 2 + (int)lround(r * sin(a))};
	}
	Canvas c;
	canvas_new(&c, S, S);
	ck_assert(poly_fill(&c, p, N, POLY_NONZERO, 1));
	ck_assert_uint_eq(c.pixels[(S / 2) * S + S / 2], 1);
	ck_assert_uint_eq(c.pixels[5 * S + 5], 0);
	long outside = 0; /* lit pixels beyond radius 192 */
	for (int y = 0; y < S; y++)
		for (int x = 0; x < S; x++)
			outside += (x - S / 2) * (x - S / 2) + (y - S / 2) * (y - S / 2) > 192 * 192 &&
			           c.pixels[y * S + x] != 0;
	ck_assert_int_eq(outside, 0);
	free(p);
	canvas_free(&c);
}
END_TEST

/*
 * A polygon of 600 random vertices over a 256x1200 canvas has so many
 * crossings that polyfill.c counts them, in bands of 256 lines: the whole
 * fill equals the fills clipped to strips of 97 lines, each of which fits
 * one band (test_xoracle proves that one band's pixels are the X server's).
 * Edges that go on from one band to the next must resume at the band's
 * first line, in both rules.
 */
START_TEST(counted_bands_join)
{
	enum { CW = 256, CH = 1200, N = 600, STRIP = 97 };
	Point p[N];
	unsigned long long seed = 99;
	for (int i = 0; i < N; i++)
		p[i] = (Point){test_range(&seed, -30, CW + 30), test_range(&seed, -30, CH + 30)};
	for (int r = 0; r < 2; r++) {
		FillRule rule = r ? POLY_NONZERO : POLY_EVEN_ODD;
		Canvas whole, strips;
		canvas_new(&whole, CW, CH);
		canvas_new(&strips, CW, CH);
		ck_assert(poly_fill(&whole, p, N, rule, 1));
		for (int y = 0; y < CH; y += STRIP) {
			canvas_set_clip(&strips, (Rect){0, y, CW, y + STRIP});
			ck_assert(poly_fill(&strips, p, N, rule, 1));
		}
		long lit = 0, differ = 0;
		for (int i = 0; i < CW * CH; i++) {
			lit += whole.pixels[i] != 0;
			differ += whole.pixels[i] != strips.pixels[i];
		}
		ck_assert_msg(differ == 0, "rule %d: %ld pixels differ", r, differ);
		ck_assert(lit > CW * CH / 10 && lit < CW * CH);
		canvas_free(&whole);
		canvas_free(&strips);
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("polyfill");
	TCase *t = tcase_create("rule");
	tcase_add_test(t, square_half_open);
	tcase_add_test(t, triangle_exact_crossings);
	tcase_add_test(t, star_fill_rules);
	tcase_add_test(t, degenerate_polygons_empty);
	tcase_add_test(t, shared_edges_light_once);
	tcase_add_test(t, clipped_fill_is_subset);
	tcase_add_test(t, huge_vertices_safe);
	tcase_add_test(t, contours_make_holes);
	tcase_add_test(t, thousands_of_vertices);
	tcase_add_test(t, counted_bands_join);
	suite_add_tcase(s, t);
	return s;
}
