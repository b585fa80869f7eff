#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/polyfill.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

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

/*
 * poly_fill_f as it was before it shared poly_fill's walk: crossings
 * evaluated in double precision and kept sorted by insertion, every line
 * (quadratic in the active edges, but the pixels of its rule).  The oracle
 * of real_fill_as_before.
 */
typedef struct {
	double x0, y0, slope;
	int64_t y_first, y_end;
	int winding;
	double xc;
} RefEdge;

static int64_t ref_ceil_sat(double v)
{
	if (!(v > -4e18))
		return INT64_MIN / 2;
	if (!(v < 4e18))
		return INT64_MAX / 2;
	return (int64_t)ceil(v);
}

static int64_t ref_max(int64_t a, int64_t b) { return a > b ? a : b; }
static int64_t ref_min(int64_t a, int64_t b) { return a < b ? a : b; }

static int ref_cmp_start(const void *a, const void *b)
{
	const RefEdge *ea = *(RefEdge *const *)a, *eb = *(RefEdge *const *)b;
	return (ea->y_first > eb->y_first) - (ea->y_first < eb->y_first);
}

static void ref_span(Canvas *c, int64_t y, int64_t xa, int64_t xb, uint32_t color)
{
	xa = ref_max(xa, c->clip.x0);
	xb = ref_min(xb, c->clip.x1);
	for (int64_t x = xa; x < xb; x++)
		c->pixels[y * c->stride + x] = color;
}

static void ref_fill_f(Canvas *c, const PointF *pts, size_t n, FillRule rule, uint32_t color)
{
	RefEdge *edges = malloc(n * sizeof *edges);
	RefEdge **active = malloc(n * sizeof *active), **table = malloc(n * sizeof *table);
	ck_assert(edges && active && table);
	size_t nedges = 0;
	for (size_t i = 0; i < n; i++) {
		PointF p = pts[i], q = pts[(i + 1) % n];
		if (!(p.y == p.y) || !(q.y == q.y) || p.y == q.y)
			continue;
		RefEdge *e = &edges[nedges];
		e->winding = q.y > p.y ? 1 : -1;
		if (q.y < p.y) {
			PointF t = p; p = q; q = t;
		}
		e->y_first = ref_max(ref_ceil_sat(p.y), c->clip.y0);
		e->y_end = ref_min(ref_ceil_sat(q.y), c->clip.y1);
		if (e->y_first >= e->y_end)
			continue;
		e->x0 = p.x;
		e->y0 = p.y;
		e->slope = (q.x - p.x) / (q.y - p.y);
		table[nedges++] = e;
	}
	qsort(table, nedges, sizeof *table, ref_cmp_start);
	size_t nactive = 0, next = 0;
	int64_t y = nedges ? table[0]->y_first : 0;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > y)
			y = table[next]->y_first;
		while (next < nedges && table[next]->y_first == y)
			active[nactive++] = table[next++];
		for (size_t i = 0; i < nactive; i++) {
			RefEdge *e = active[i];
			e->xc = ceil(e->x0 + ((double)y - e->y0) * e->slope);
			size_t j = i;
			while (j > 0 && active[j - 1]->xc > e->xc) {
				active[j] = active[j - 1];
				j--;
			}
			active[j] = e;
		}
		int wind = 0;
		double start = 0;
		for (size_t i = 0; i < nactive; i++) {
			if (rule == POLY_EVEN_ODD) {
				if (i % 2 == 1)
					ref_span(c, y, ref_ceil_sat(active[i - 1]->xc), ref_ceil_sat(active[i]->xc),
					         color);
				continue;
			}
			int before = wind;
			wind += active[i]->winding;
			if (before == 0 && wind != 0)
				start = active[i]->xc;
			else if (before != 0 && wind == 0)
				ref_span(c, y, ref_ceil_sat(start), ref_ceil_sat(active[i]->xc), color);
		}
		y++;
		size_t kept = 0;
		for (size_t i = 0; i < nactive; i++)
			if (active[i]->y_end > y)
				active[kept++] = active[i];
		nactive = kept;
	}
	free(edges);
	free(active);
	free(table);
}

/* A real coordinate in [lo, hi]: on the pixel grid, on a half, or anywhere, by turns. */
static double real_coordinate(unsigned long long *seed, int lo, int hi)
{
	double v = test_range(seed, lo, hi);
	switch (test_rand(seed) % 4) {
	case 0: return v;
	case 1: return v + 0.5;
	default: return v + (double)(test_rand(seed) % 1000000) / 1e6;
	}
}

/*
 * poly_fill_f lights the pixels it lit before it shared poly_fill's walk
 * (ref_fill_f): on random polygons of 3 to 3000 real vertices, on the grid,
 * on halves and anywhere, some far outside the canvas, in both rules, on a
 * canvas with a clip not at its origin.  The many-vertex ones have
 * crossings enough to be counted (the walk's other path), the few-vertex
 * ones are sorted.
 */
START_TEST(real_fill_as_before)
{
	enum { W = 160, H = 120 };
	static const size_t sizes[] = {3, 4, 5, 8, 17, 40, 300, 3000};
	unsigned long long seed = 2026;
	long lit = 0;
	for (int round = 0; round < 40; round++) {
		size_t n = sizes[round % 8];
		PointF *p = malloc(n * sizeof *p);
		ck_assert(p);
		int far = round % 5 == 4 ? 1000000 : 30;
		for (size_t i = 0; i < n; i++)
			p[i] = (PointF){real_coordinate(&seed, -far, W + far),
			                real_coordinate(&seed, -far, H + far)};
		for (int r = 0; r < 2; r++) {
			FillRule rule = r ? POLY_NONZERO : POLY_EVEN_ODD;
			Canvas got, want;
			ck_assert(canvas_new(&got, W, H) && canvas_new(&want, W, H));
			Rect clip = {7, 5, W - 3, H - 9};
			canvas_set_clip(&got, clip);
			canvas_set_clip(&want, clip);
			ck_assert(poly_fill_f(&got, p, n, rule, 1));
			ref_fill_f(&want, p, n, rule, 1);
			long differ = 0;
			for (int i = 0; i < W * H; i++) {
				differ += got.pixels[i] != want.pixels[i];
				lit += got.pixels[i] != 0;
			}
			ck_assert_msg(differ == 0, "round %d (%zu vertices), rule %d: %ld pixels differ",
			              round, n, r, differ);
			canvas_free(&got);
			canvas_free(&want);
		}
		free(p);
	}
	ck_assert(lit > 0);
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
	tcase_add_test(t, real_fill_as_before);
	suite_add_tcase(s, t);
	return s;
}
