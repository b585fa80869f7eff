#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "testutil.h"

static double rnd(unsigned long long *s, double lo, double hi)
{
	return lo + (hi - lo) * (double)(test_rand(s) >> 11) / 9007199254740992.0;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Bernstein and de Casteljau agree within 1e-9 for degrees 1..25 at random t. */
START_TEST(bernstein_equals_casteljau)
{
	unsigned long long seed = 3;
	PointF c[26], scratch[26];
	for (int iter = 0; iter < 2000; iter++) {
		size_t n = (size_t)test_range(&seed, 2, 26);
		for (size_t i = 0; i < n; i++)
			c[i] = (PointF){rnd(&seed, -500, 500), rnd(&seed, -500, 500)};
		double t = rnd(&seed, 0, 1);
		PointF a = bezier_bernstein(c, n, t), b = bezier_casteljau(c, n, t, scratch);
		ck_assert_msg(hypot(a.x - b.x, a.y - b.y) < 1e-9 * 1000, "n %zu t %g", n, t);
	}
}
END_TEST

/* The curve passes through its first and last control points. */
START_TEST(endpoints_interpolated)
{
	PointF c[5] = {{1, 2}, {30, -4}, {7, 70}, {-9, 3}, {40, 41}}, s[5];
	PointF a = bezier_bernstein(c, 5, 0), b = bezier_bernstein(c, 5, 1);
	ck_assert(a.x == 1 && a.y == 2 && b.x == 40 && b.y == 41);
	a = bezier_casteljau(c, 5, 0, s);
	b = bezier_casteljau(c, 5, 1, s);
	ck_assert(a.x == 1 && a.y == 2 && b.x == 40 && b.y == 41);
}
END_TEST

/* Every curve point lies in the convex hull of the control points. */
START_TEST(inside_convex_hull)
{
	unsigned long long seed = 4;
	for (int iter = 0; iter < 300; iter++) {
		size_t n = (size_t)test_range(&seed, 3, 12);
		PointF c[12], sorted[12], h[13], s[12];
		for (size_t i = 0; i < n; i++)
			c[i] = sorted[i] = (PointF){rnd(&seed, -100, 100), rnd(&seed, -100, 100)};
		size_t k = test_convex_hull(sorted, n, h);
		for (int j = 0; j <= 50; j++) {
			PointF p = bezier_casteljau(c, n, j / 50.0, s);
			for (size_t e = 0; e < k; e++) {
				PointF a = h[e], b = h[(e + 1) % k];
				double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
				ck_assert(cross >= -1e-9);
			}
		}
	}
}
END_TEST

/* A quadratic from three clicks equals its closed form (1-t)^2 P0 + 2t(1-t) P1 + t^2 P2. */
START_TEST(quadratic_closed_form)
{
	PointF c[3] = {{50, 50}, {150, 250}, {250, 50}}, out[11], s[3];
	bezier_flatten(c, 3, 10, out, s);
	for (int i = 0; i <= 10; i++) {
		double t = i / 10.0, u = 1 - t;
		double x = u * u * 50 + 2 * t * u * 150 + t * t * 250;
		double y = u * u * 50 + 2 * t * u * 250 + t * t * 50;
		ck_assert(fabs(out[i].x - x) < 1e-9 && fabs(out[i].y - y) < 1e-9);
	}
	ck_assert(fabs(out[5].y - 150) < 1e-9); /* the apex, half way to the middle point */
}
END_TEST

/* de Casteljau's levels shrink by one point each and end at the curve point. */
START_TEST(construction_levels)
{
	PointF c[4] = {{0, 0}, {0, 90}, {90, 90}, {90, 0}}, lv[10], s[4];
	bezier_levels(c, 4, 0.25, lv);
	PointF p = bezier_casteljau(c, 4, 0.25, s);
	ck_assert(lv[9].x == p.x && lv[9].y == p.y);
	ck_assert(lv[4].x == 0 && fabs(lv[4].y - 22.5) < 1e-12); /* first point of level 1 */
}
END_TEST

/* Tolerance flattening keeps every curve point near the polyline, with few points when flat. */
START_TEST(flatten_tolerance)
{
	PointF c[4] = {{0, 0}, {100, 300}, {200, -300}, {300, 0}}, out[4096], s[4];
	size_t n = bezier_flatten_tol(c, 4, 0.5, out, 4096);
	ck_assert(n > 10 && n < 4096);
	ck_assert(out[0].x == 0 && out[n - 1].x == 300);
	for (int j = 0; j <= 200; j++) {
		PointF p = bezier_casteljau(c, 4, j / 200.0, s);
		double best = 1e9;
		for (size_t i = 0; i + 1 < n; i++) {
			PointF a = out[i], b = out[i + 1];
			double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
			double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
			t = t < 0 ? 0 : t > 1 ? 1 : t;
			double d = hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
			best = d < best ? d : best;
		}
		ck_assert_msg(best < 1.0, "curve point %d is %g from the polyline", j, best);
	}
	PointF line[3] = {{0, 0}, {5, 5}, {10, 10}};
	ck_assert_uint_eq(bezier_flatten_tol(line, 3, 0.5, out, 4096), 2);
	/* Hundreds of control points: bounded work, both ends kept. */
	PointF *many = malloc(300 * sizeof *many);
	for (int i = 0; i < 300; i++)
		many[i] = (PointF){i, (i * 37) % 100};
	size_t m = bezier_flatten_tol(many, 300, 0.5, out, 4096);
	ck_assert_uint_eq(m, 1025);
	ck_assert(out[m - 1].x == 299);
	free(many);
}
END_TEST

/* The Koch curve has 4^d segments and length (4/3)^d of its base. */
START_TEST(koch_counts_and_length)
{
	static PointF out[(1 << 16) + 1];
	for (int d = 0; d <= KOCH_MAX_DEPTH; d++) {
		size_t n = koch_curve((PointF){0, 0}, (PointF){300, 0}, d, out, sizeof out / sizeof out[0]);
		ck_assert_uint_eq(n, ((size_t)1 << (2 * d)) + 1);
		double len = 0;
		for (size_t i = 0; i + 1 < n; i++)
			len += hypot(out[i + 1].x - out[i].x, out[i + 1].y - out[i].y);
		ck_assert_msg(fabs(len - 300 * pow(4.0 / 3.0, d)) < 1e-6 * len, "depth %d", d);
		/* Every segment has length 300 / 3^d. */
		ck_assert(fabs(hypot(out[1].x - out[0].x, out[1].y - out[0].y) - 300 / pow(3, d)) < 1e-9);
	}
	ck_assert_uint_eq(koch_curve((PointF){0, 0}, (PointF){1, 0}, KOCH_MAX_DEPTH + 1, out, 1 << 16),
	                  0);
	ck_assert_uint_eq(koch_curve((PointF){0, 0}, (PointF){1, 0}, -1, out, 10), 0);
	ck_assert_uint_eq(koch_curve((PointF){0, 0}, (PointF){1, 0}, 3, out, 10), 0); /* no room */
}
END_TEST

/* The snowflake has the triangle's symmetry: a third of a turn maps it onto itself. */
START_TEST(snowflake_symmetry)
{
	static PointF out[3 * (1 << 12)];
	for (int anti = 0; anti < 2; anti++)
		for (int d = 0; d <= 5; d++) {
			size_t n = koch_snowflake((PointF){0, 0}, 100, d, anti, out, sizeof out / sizeof out[0]);
			size_t per = (size_t)1 << (2 * d);
			ck_assert_uint_eq(n, 3 * per);
			double c = cos(2 * M_PI / 3), s = -sin(2 * M_PI / 3); /* clockwise, as traced */
			for (size_t i = 0; i < n; i++) {
				PointF p = out[i], q = out[(i + per) % n];
				PointF r = {p.x * c - p.y * s, p.x * s + p.y * c};
				ck_assert(hypot(r.x - q.x, r.y - q.y) < 1e-9);
			}
		}
	/* The snowflake's bumps point out (farther than the circumradius's side midpoints), the
	 * anti-snowflake's in. */
	koch_snowflake((PointF){0, 0}, 100, 1, 0, out, 12);
	double out_tip = hypot(out[2].x, out[2].y);
	koch_snowflake((PointF){0, 0}, 100, 1, 1, out, 12);
	double in_tip = hypot(out[2].x, out[2].y);
	ck_assert(out_tip > 50 && in_tip < 50);
}
END_TEST

/* Terrain and fern are the same for the same seed and differ for another. */
START_TEST(seeded_randomness)
{
	double a[257], b[257], c[257];
	ck_assert(terrain_midpoint(a, 257, 100, 1, 42));
	ck_assert(terrain_midpoint(b, 257, 100, 1, 42));
	ck_assert(terrain_midpoint(c, 257, 100, 1, 43));
	ck_assert_int_eq(memcmp(a, b, sizeof a), 0);
	ck_assert_int_ne(memcmp(a, c, sizeof a), 0);
	ck_assert(a[0] == 0 && a[256] == 0);
	ck_assert(!terrain_midpoint(a, 256, 100, 1, 1));
	/* The manual's s: every height is proportional to s for a given seed
	 * (so a bigger s is rougher at every scale), and s = 0 is flat. */
	double twice[257], flat[257];
	terrain_midpoint(twice, 257, 100, 2, 42);
	terrain_midpoint(flat, 257, 100, 0, 42);
	for (int i = 0; i < 257; i++) {
		ck_assert_msg(fabs(twice[i] - 2 * a[i]) < 1e-9 * (1 + fabs(a[i])), "h[%d]", i);
		ck_assert(flat[i] == 0);
	}
	PointF f1[1000], f2[1000], f3[1000];
	fern_points(7, 1000, f1);
	fern_points(7, 1000, f2);
	fern_points(8, 1000, f3);
	ck_assert_int_eq(memcmp(f1, f2, sizeof f1), 0);
	ck_assert_int_ne(memcmp(f1, f3, sizeof f1), 0);
	for (int i = 0; i < 1000; i++)
		ck_assert(f1[i].x > -3 && f1[i].x < 3 && f1[i].y >= 0 && f1[i].y <= 10.1);
}
END_TEST

/*
 * Bernstein agrees with exact polynomial identities for every degree the
 * Curves lab allows and beyond, at t near 0, 1/2 and 1: with
 * P_k = (k/d, (k/d)^2) the curve is exactly (t, t^2 + t(1 - t)/d)
 * (linear precision and the second moment of the binomial distribution).
 * Walking the basis from (1 - t)^d alone underflowed here past n = 105.
 */
START_TEST(bernstein_stable_any_degree)
{
	static PointF c[1000];
	const double ts[] = {0.001, 0.01, 0.3, 0.5, 0.7, 0.93, 0.99, 0.999};
	for (size_t n = 2; n <= 1000; n += (n < 300 ? 1 : 37)) {
		double d = (double)(n - 1);
		for (size_t k = 0; k < n; k++)
			c[k] = (PointF){1000 * (double)k / d, 1000 * ((double)k / d) * ((double)k / d)};
		for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) {
			double t = ts[i];
			PointF p = bezier_bernstein(c, n, t);
			double ex = 1000 * t, ey = 1000 * (t * t + t * (1 - t) / d);
			ck_assert_msg(fabs(p.x - ex) < 1e-9 && fabs(p.y - ey) < 1e-9,
			              "n %zu t %g: (%.12g, %.12g) expected (%.12g, %.12g)", n, t, p.x, p.y, ex, ey);
		}
	}
}
END_TEST

/*
 * The terrain's offsets are Gaussian, as the manual asks: the first
 * midpoint over many seeds, divided by s * length, has mean about 0,
 * variance about 1 and kurtosis about 3 (a uniform offset has 1.8).
 */
START_TEST(terrain_offsets_gaussian)
{
	double h[3], sum = 0, sum2 = 0, sum4 = 0;
	const int runs = 20000;
	for (int seed = 0; seed < runs; seed++) {
		terrain_midpoint(h, 3, 10, 0.5, (uint64_t)seed);
		double g = h[1] / (0.5 * 10);
		sum += g;
		sum2 += g * g;
		sum4 += g * g * g * g;
	}
	double mean = sum / runs, var = sum2 / runs - mean * mean, kurt = sum4 / runs / (var * var);
	ck_assert_msg(fabs(mean) < 0.05 && fabs(var - 1) < 0.05 && fabs(kurt - 3) < 0.25,
	              "mean %g variance %g kurtosis %g", mean, var, kurt);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("curve");
	TCase *t = tcase_create("bezier");
	tcase_add_test(t, bernstein_equals_casteljau);
	tcase_add_test(t, endpoints_interpolated);
	tcase_add_test(t, inside_convex_hull);
	tcase_add_test(t, quadratic_closed_form);
	tcase_add_test(t, construction_levels);
	tcase_add_test(t, flatten_tolerance);
	tcase_add_test(t, bernstein_stable_any_degree);
	suite_add_tcase(s, t);
	t = tcase_create("fractals");
	tcase_add_test(t, koch_counts_and_length);
	tcase_add_test(t, snowflake_symmetry);
	tcase_add_test(t, seeded_randomness);
	tcase_add_test(t, terrain_offsets_gaussian);
	suite_add_tcase(s, t);
	return s;
}
