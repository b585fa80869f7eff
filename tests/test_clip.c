#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/clip.h"
#include "cglab/line.h"
#include "testutil.h"

static const ClipRect WIN = {-50, -30, 70, 40};

static double rnd(unsigned long long *s, double lo, double hi)
{
	return lo + (hi - lo) * (double)(test_rand(s) >> 11) / 9007199254740992.0;
}

/* The manual's outcode table: TBRL bits, for the nine regions. */
START_TEST(outcodes)
{
	char s[5];
	static const struct {
		PointF p;
		const char *code;
	} cases[] = {
		{{0, 0}, "0000"},    {{-60, 50}, "1001"}, {{0, 50}, "1000"},  {{80, 50}, "1010"},
		{{80, 0}, "0010"},   {{80, -40}, "0110"}, {{0, -40}, "0100"}, {{-60, -40}, "0101"},
		{{-60, 0}, "0001"},  {{70, 40}, "0000"},  {{-50, -30}, "0000"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		clip_outcode_string(clip_outcode(WIN, cases[i].p), s);
		ck_assert_str_eq(s, cases[i].code);
	}
}
END_TEST

/* Trivial accept and reject come from the outcodes alone. */
START_TEST(trivial_cases)
{
	ClipCsTrace t;
	PointF a = {-10, -10}, b = {20, 30};
	ck_assert(clip_cs(WIN, &a, &b, &t));
	ck_assert(t.trivial_accept && t.steps == 0);
	a = (PointF){-100, 50}, b = (PointF){100, 60}; /* both above */
	ck_assert(!clip_cs(WIN, &a, &b, &t));
	ck_assert(t.trivial_reject && t.steps == 0);
	/* Neither trivial: from left-above to right-above, missing the window's corner. */
	a = (PointF){-100, 0}, b = (PointF){0, 100};
	ck_assert(!clip_cs(WIN, &a, &b, &t));
	ck_assert(!t.trivial_accept && !t.trivial_reject && t.steps > 0);
}
END_TEST

/*
 * The exact reference: segments with coordinates that are multiples of
 * 1/64 (exact in a double), scaled by 64 to integers.  The visible part of
 * a + t (b - a), 0 <= t <= 1, is the intersection of the t-intervals where
 * each coordinate is within the window; each bound is a fraction n/d
 * (d > 0) of 64-bit integers, compared by cross-multiplying, so nothing is
 * rounded.  A rational is {n, d}.
 */
typedef struct {
	int64_t n, d;
} Ratio;

static bool ratio_less(Ratio a, Ratio b)
{
	return a.n * b.d < b.n * a.d;
}

/* Narrows [*lo, *hi] to lo0 <= p + t dp <= hi0; false if that is empty for every t. */
static bool exact_narrow(int64_t p, int64_t dp, int64_t lo0, int64_t hi0, Ratio *lo, Ratio *hi)
{
	if (dp == 0)
		return p >= lo0 && p <= hi0;
	Ratio enter = dp > 0 ? (Ratio){lo0 - p, dp} : (Ratio){p - hi0, -dp};
	Ratio leave = dp > 0 ? (Ratio){hi0 - p, dp} : (Ratio){p - lo0, -dp};
	if (ratio_less(*lo, enter))
		*lo = enter;
	if (ratio_less(leave, *hi))
		*hi = leave;
	return true;
}

/* exact_clip: whether a-b (in 1/64 units) meets window w (likewise), and the t-interval. */
static bool exact_clip(const int64_t w[4], const int64_t a[2], const int64_t b[2], Ratio *t0, Ratio *t1)
{
	*t0 = (Ratio){0, 1};
	*t1 = (Ratio){1, 1};
	if (!exact_narrow(a[0], b[0] - a[0], w[0], w[2], t0, t1) ||
	    !exact_narrow(a[1], b[1] - a[1], w[1], w[3], t0, t1))
		return false;
	return !ratio_less(*t1, *t0);
}

static double ratio_value(Ratio r)
{
	return (double)r.n / (double)r.d;
}

/* The point at t = r on a-b, in window units, rounded once. */
static PointF exact_point(const int64_t a[2], const int64_t b[2], Ratio r)
{
	return (PointF){(double)(a[0] * r.d + r.n * (b[0] - a[0])) / (double)(r.d * 64),
	                (double)(a[1] * r.d + r.n * (b[1] - a[1])) / (double)(r.d * 64)};
}

/*
 * Cohen-Sutherland and Liang-Barsky each equal the exact rational clip on
 * 100,000 random segments: the same visibility, and endpoints (parameters)
 * within 1e-9 of the exact ones.  A third of the segments have integer
 * endpoints near the window, so that many pass through its corners, run
 * along its edges or touch it at one point; only a touch at a single
 * point (t0 = t1) may be reported either way.
 */
START_TEST(cs_and_lb_equal_exact_clip)
{
	const int64_t win[4] = {(int64_t)WIN.xmin * 64, (int64_t)WIN.ymin * 64,
	                        (int64_t)WIN.xmax * 64, (int64_t)WIN.ymax * 64};
	unsigned long long seed = 17;
	long touches = 0, visible = 0;
	for (int i = 0; i < 100000; i++) {
		int64_t a[2], b[2];
		for (int k = 0; k < 2; k++) {
			if (i % 3 == 0) {
				a[k] = 64 * test_range(&seed, -80, 100);
				b[k] = 64 * test_range(&seed, -80, 100);
			} else {
				a[k] = test_range(&seed, -200 * 64, 200 * 64);
				b[k] = test_range(&seed, -200 * 64, 200 * 64);
			}
		}
		if (i % 10 == 1)
			b[0] = a[0]; /* vertical */
		if (i % 10 == 2)
			b[1] = a[1]; /* horizontal */
		Ratio e0, e1;
		bool exact = exact_clip(win, a, b, &e0, &e1);
		bool point = exact && !ratio_less(e0, e1);
		touches += point;
		visible += exact;
		PointF pa = {a[0] / 64.0, a[1] / 64.0}, pb = {b[0] / 64.0, b[1] / 64.0};
		PointF ca = pa, cb = pb;
		double t0, t1;
		bool cs = clip_cs(WIN, &ca, &cb, NULL), lb = clip_lb(WIN, pa, pb, &t0, &t1);
		ck_assert_msg(cs == exact || point, "segment %d (%g,%g)-(%g,%g): Cohen-Sutherland says %s",
		              i, pa.x, pa.y, pb.x, pb.y, cs ? "visible" : "invisible");
		ck_assert_msg(lb == exact || point, "segment %d (%g,%g)-(%g,%g): Liang-Barsky says %s", i,
		              pa.x, pa.y, pb.x, pb.y, lb ? "visible" : "invisible");
		if (!exact)
			continue;
		PointF xa = exact_point(a, b, e0), xb = exact_point(a, b, e1);
		if (cs)
			ck_assert_msg(fabs(ca.x - xa.x) < 1e-9 && fabs(ca.y - xa.y) < 1e-9 &&
			                  fabs(cb.x - xb.x) < 1e-9 && fabs(cb.y - xb.y) < 1e-9,
			              "segment %d: Cohen-Sutherland gives (%.12g,%.12g)-(%.12g,%.12g), "
			              "exact (%.12g,%.12g)-(%.12g,%.12g)",
			              i, ca.x, ca.y, cb.x, cb.y, xa.x, xa.y, xb.x, xb.y);
		if (lb)
			ck_assert_msg(fabs(t0 - ratio_value(e0)) < 1e-9 && fabs(t1 - ratio_value(e1)) < 1e-9,
			              "segment %d: Liang-Barsky gives t %.12g..%.12g, exact %.12g..%.12g", i,
			              t0, t1, ratio_value(e0), ratio_value(e1));
	}
	/* The random segments did reach the cases they are meant to. */
	ck_assert_int_gt(touches, 10);
	ck_assert_int_gt(visible, 20000);
}
END_TEST

/* Points, segments along the window's edges, and segments inside it. */
START_TEST(edge_cases)
{
	PointF a = {5, 5}, b = {5, 5};
	ck_assert(clip_cs(WIN, &a, &b, NULL)); /* a point inside */
	a = b = (PointF){100, 5};
	ck_assert(!clip_cs(WIN, &a, &b, NULL)); /* a point outside */
	a = (PointF){-100, 40}, b = (PointF){100, 40}; /* along the top edge */
	ck_assert(clip_cs(WIN, &a, &b, NULL));
	ck_assert(a.x == -50 && b.x == 70 && a.y == 40);
	a = (PointF){70, -100}, b = (PointF){70, 100}; /* along the right edge */
	ck_assert(clip_cs(WIN, &a, &b, NULL));
	ck_assert(a.y == -30 && b.y == 40);
	double t0, t1;
	ck_assert(clip_lb(WIN, (PointF){-50, -30}, (PointF){-50, -30}, &t0, &t1));
}
END_TEST

/*
 * Drawing with the canvas clip set to the window lights exactly the
 * unclipped line's pixels that lie in the window: clipping moves nothing.
 */
START_TEST(pixels_are_a_subset)
{
	enum { N = 200 };
	Canvas whole, clipped;
	canvas_new(&whole, N, N);
	canvas_new(&clipped, N, N);
	unsigned long long seed = 23;
	for (int i = 0; i < 3000; i++) {
		int x0 = test_range(&seed, -100, 300), y0 = test_range(&seed, -100, 300);
		int x1 = test_range(&seed, -100, 300), y1 = test_range(&seed, -100, 300);
		Rect w = {test_range(&seed, 10, 90), test_range(&seed, 10, 90), test_range(&seed, 110, 190),
		          test_range(&seed, 110, 190)};
		canvas_clear(&whole, 0);
		canvas_clear(&clipped, 0);
		line_draw(&whole, x0, y0, x1, y1, 1);
		canvas_set_clip(&clipped, w);
		line_draw(&clipped, x0, y0, x1, y1, 1);
		bool ok = true;
		for (int y = 0; y < N; y++)
			for (int x = 0; x < N; x++) {
				uint32_t c = clipped.pixels[y * N + x], u = whole.pixels[y * N + x];
				ok &= c <= u && (!rect_contains(w, x, y) || c == u);
			}
		ck_assert_msg(ok, "line (%d,%d)-(%d,%d)", x0, y0, x1, y1);
	}
	canvas_free(&whole);
	canvas_free(&clipped);
}
END_TEST

static bool in_rect(ClipRect w, PointF p)
{
	return p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax;
}

static bool in_triangle(const PointF *t, PointF p)
{
	double s[3];
	for (int i = 0; i < 3; i++) {
		PointF a = t[i], b = t[(i + 1) % 3];
		s[i] = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
	}
	return (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
}

/* |triangle intersect rectangle|: the hull of the corners inside each other and the edge crossings. */
static double triangle_rect_area(const PointF *t, ClipRect w)
{
	PointF pts[64], h[64];
	size_t n = 0;
	PointF r[4] = {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
	for (int i = 0; i < 3; i++)
		if (in_rect(w, t[i]))
			pts[n++] = t[i];
	for (int i = 0; i < 4; i++)
		if (in_triangle(t, r[i]))
			pts[n++] = r[i];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++) {
			PointF a = t[i], b = t[(i + 1) % 3], c = r[j], d = r[(j + 1) % 4];
			double den = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
			if (den == 0)
				continue;
			double u = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / den;
			double v = ((c.x - a.x) * (b.y - a.y) - (c.y - a.y) * (b.x - a.x)) / den;
			if (u >= 0 && u <= 1 && v >= 0 && v <= 1)
				pts[n++] = (PointF){a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
		}
	if (n < 3)
		return 0;
	size_t k = test_convex_hull(pts, n, h);
	return fabs(clip_signed_area(h, k));
}

/*
 * Sutherland-Hodgman's output lies in the window and has the area of the
 * intersection, computed independently: a fan of signed triangles from
 * vertex 0, each intersected with the window as a convex hull.
 */
START_TEST(sh_area_and_containment)
{
	unsigned long long seed = 31;
	for (int iter = 0; iter < 3000; iter++) {
		PointF p[12];
		size_t n = (size_t)test_range(&seed, 3, 12);
		int kind = iter % 3;
		double cx = rnd(&seed, -100, 120), cy = rnd(&seed, -90, 100);
		for (size_t i = 0; i < n; i++) {
			double a = 2 * M_PI * (double)i / (double)n;
			/* convex, star-shaped concave, or random (self-intersecting) */
			double r = kind == 0 ? 60 : kind == 1 ? (i % 2 ? 25 : 90) : rnd(&seed, 5, 120);
			if (kind == 2)
				a = rnd(&seed, 0, 2 * M_PI);
			p[i] = (PointF){cx + r * cos(a), cy + r * sin(a)};
		}
		ClipShResult r;
		ck_assert(clip_sh_rect(p, n, WIN, &r));
		ck_assert_uint_eq(r.nstages, 4);
		PointF *out = r.stage[4];
		size_t m = r.count[4];
		for (size_t i = 0; i < m; i++)
			ck_assert(out[i].x >= WIN.xmin - 1e-9 && out[i].x <= WIN.xmax + 1e-9 &&
			          out[i].y >= WIN.ymin - 1e-9 && out[i].y <= WIN.ymax + 1e-9);
		if (kind < 2) {
			double want = 0;
			for (size_t i = 1; i + 1 < n; i++) {
				PointF t[3] = {p[0], p[i], p[i + 1]};
				double sign = clip_signed_area(t, 3) >= 0 ? 1 : -1;
				want += sign * triangle_rect_area(t, WIN);
			}
			double got = clip_signed_area(out, m);
			ck_assert_msg(fabs(got - want) < 1e-6 * (1 + fabs(want)), "iter %d: %g vs %g", iter,
			              got, want);
		}
		clip_sh_free(&r);
	}
}
END_TEST

/* A polygon inside is unchanged; outside vanishes; one enclosing the window becomes it. */
START_TEST(sh_inside_outside_enclosing)
{
	ClipShResult r;
	PointF inside[] = {{0, 0}, {10, 0}, {10, 10}};
	ck_assert(clip_sh_rect(inside, 3, WIN, &r));
	ck_assert_uint_eq(r.count[4], 3);
	ck_assert(fabs(clip_signed_area(r.stage[4], 3) - 50) < 1e-12);
	clip_sh_free(&r);
	PointF outside[] = {{100, 100}, {110, 100}, {110, 110}};
	ck_assert(clip_sh_rect(outside, 3, WIN, &r));
	ck_assert_uint_eq(r.count[4], 0);
	clip_sh_free(&r);
	PointF around[] = {{-500, -500}, {500, -500}, {500, 500}, {-500, 500}};
	ck_assert(clip_sh_rect(around, 4, WIN, &r));
	ck_assert(fabs(clip_signed_area(r.stage[4], r.count[4]) - 120.0 * 70.0) < 1e-9);
	clip_sh_free(&r);
	/* A convex clipper given clockwise works as well; a degenerate one is refused. */
	PointF cw[] = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
	ck_assert(clip_sh(around, 4, cw, 4, &r));
	ck_assert(fabs(fabs(clip_signed_area(r.stage[4], r.count[4])) - 100) < 1e-9);
	clip_sh_free(&r);
	PointF line[] = {{0, 0}, {1, 1}, {2, 2}};
	ck_assert(!clip_sh(around, 4, line, 3, &r));
}
END_TEST

/* A concave U clipped across its arms: two pieces joined along the window edge. */
START_TEST(sh_concave_coincident_edges)
{
	PointF u[] = {{-40, -60}, {-20, -60}, {-20, 20}, {20, 20}, {20, -60}, {40, -60},
	              {40, 60}, {-40, 60}};
	ClipRect w = {-100, -100, 100, 0}; /* keeps the two legs below y = 0 */
	ClipShResult r;
	ck_assert(clip_sh_rect(u, 8, w, &r));
	/* Both legs, 20 x 60 each, in one vertex list. */
	ck_assert(fabs(clip_signed_area(r.stage[4], r.count[4]) - 2 * 20 * 60) < 1e-9);
	int on_edge = 0;
	for (size_t i = 0; i < r.count[4]; i++)
		on_edge += r.stage[4][i].y == 0;
	ck_assert_int_ge(on_edge, 4); /* the joining edge runs along y = 0 */
	clip_sh_free(&r);
}
END_TEST

/*
 * The order of a window's edges changes Sutherland-Hodgman's stages, as
 * worked by hand for the diamond (-5, 5) (5, -5) (15, 5) (5, 15) and the
 * window 0..10: Hearn & Baker's left edge first keeps (5, -5) and cuts the
 * edges (5, 15) -> (-5, 5) at (0, 10) (in-out) and (-5, 5) -> (5, -5) at
 * (0, 0) (out-in); the bottom edge first keeps (-5, 5) and cuts
 * (-5, 5) -> (5, -5) at (0, 0) and (5, -5) -> (15, 5) at (10, 0).  The
 * result covers the window (area 100) in every order.
 */
START_TEST(sh_edge_order)
{
	const PointF diamond[4] = {{-5, 5}, {5, -5}, {15, 5}, {5, 15}};
	const ClipRect w = {0, 0, 10, 10};
	static const PointF lrbt1[5] = {{0, 10}, {0, 0}, {5, -5}, {15, 5}, {5, 15}};
	static const PointF brtl1[5] = {{-5, 5}, {0, 0}, {10, 0}, {15, 5}, {5, 15}};
	static const size_t lrbt_edges[4] = {3, 1, 0, 2};
	ClipShResult r;
	for (int o = 0; o < CLIP_SH_ORDERS; o++) {
		ck_assert(clip_sh_rect_order(diamond, 4, w, (ClipShOrder)o, &r));
		ck_assert(fabs(clip_signed_area(r.stage[4], r.count[4]) - 100) < 1e-9);
		const PointF *want = o == CLIP_SH_LRBT ? lrbt1 : o == CLIP_SH_BRTL ? brtl1 : NULL;
		if (want) {
			ck_assert_uint_eq(r.count[1], 5);
			for (size_t i = 0; i < 5; i++)
				ck_assert_msg(r.stage[1][i].x == want[i].x && r.stage[1][i].y == want[i].y,
				              "%s: stage 1 vertex %zu is (%g, %g)", clip_sh_orders[o].names, i,
				              r.stage[1][i].x, r.stage[1][i].y);
		}
		if (o == CLIP_SH_LRBT)
			ck_assert_mem_eq(r.edge, lrbt_edges, sizeof lrbt_edges);
		clip_sh_free(&r);
	}
	/* An order that is no permutation of the edges is refused. */
	const PointF c[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
	ck_assert(!clip_sh_order(diamond, 4, c, 4, (const size_t[]){0, 1, 1, 3}, &r));
	ck_assert(!clip_sh_order(diamond, 4, c, 4, (const size_t[]){0, 1, 2, 4}, &r));
}
END_TEST

/* Window to viewport and its inverse compose to the identity; corners map to corners. */
START_TEST(window_viewport_identity)
{
	ClipRect w = {-50, -30, 70, 40}, v = {600, 20, 780, 140};
	Mat3 m = clip_window_to_viewport(w, v), back = clip_window_to_viewport(v, w);
	ck_assert(xf_near(xf_mul(m, back), xf_identity(), 1e-12));
	PointF a = xf_apply(m, (PointF){-50, -30}), b = xf_apply(m, (PointF){70, 40});
	ck_assert(fabs(a.x - 600) < 1e-12 && fabs(a.y - 20) < 1e-12);
	ck_assert(fabs(b.x - 780) < 1e-12 && fabs(b.y - 140) < 1e-12);
	ClipRect flat = {0, 0, 0, 10};
	ck_assert(xf_near(clip_window_to_viewport(flat, v), xf_identity(), 0));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("clip");
	TCase *t = tcase_create("lines");
	tcase_add_test(t, outcodes);
	tcase_add_test(t, trivial_cases);
	tcase_add_test(t, cs_and_lb_equal_exact_clip);
	tcase_add_test(t, edge_cases);
	tcase_add_test(t, pixels_are_a_subset);
	suite_add_tcase(s, t);
	t = tcase_create("polygons");
	tcase_add_test(t, sh_area_and_containment);
	tcase_add_test(t, sh_inside_outside_enclosing);
	tcase_add_test(t, sh_concave_coincident_edges);
	tcase_add_test(t, sh_edge_order);
	tcase_add_test(t, window_viewport_identity);
	suite_add_tcase(s, t);
	return s;
}
