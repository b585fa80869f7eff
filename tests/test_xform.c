#include <math.h>

#include "cglab/xform.h"
#include "testutil.h"

static const double EPS = 1e-9;

/* Multiplying by the identity changes nothing, on either side. */
START_TEST(identity_is_neutral)
{
	Mat3 m = xf_mul(xf_translate(3, -2), xf_rotate(33));
	ck_assert(xf_near(xf_mul(m, xf_identity()), m, 0));
	ck_assert(xf_near(xf_mul(xf_identity(), m), m, 0));
}
END_TEST

/* R(t) R(-t) = I for many angles. */
START_TEST(rotation_inverse)
{
	for (double t = -720; t <= 720; t += 7.5)
		ck_assert(xf_near(xf_mul(xf_rotate(t), xf_rotate(-t)), xf_identity(), EPS));
}
END_TEST

/* Quarter turns are exact: four of them are exactly the identity. */
START_TEST(quarter_turns_exact)
{
	Mat3 m = xf_identity();
	for (int i = 0; i < 4; i++)
		m = xf_mul(m, xf_rotate(90));
	ck_assert(xf_near(m, xf_identity(), 0));
	PointF p = xf_apply(xf_rotate(90), (PointF){1, 0});
	ck_assert(p.x == 0 && p.y == 1);
}
END_TEST

/* M times its inverse is the identity within 1e-9 for random affine maps. */
START_TEST(inverse_identity)
{
	unsigned long long seed = 42;
	for (int i = 0; i < 1000; i++) {
		Mat3 m = xf_mul(xf_translate(test_range(&seed, -500, 500), test_range(&seed, -500, 500)),
		                xf_mul(xf_rotate(test_range(&seed, 0, 359)),
		                       xf_scale(test_range(&seed, 1, 50) / 10.0,
		                                test_range(&seed, -50, -1) / 10.0)));
		Mat3 inv;
		ck_assert(xf_inverse(m, &inv));
		ck_assert(xf_near(xf_mul(m, inv), xf_identity(), EPS));
		ck_assert(xf_near(xf_mul(inv, m), xf_identity(), EPS));
	}
}
END_TEST

/* A singular matrix (a projection onto a line) has no inverse. */
START_TEST(singular_refused)
{
	Mat3 inv = xf_identity();
	ck_assert(!xf_inverse(xf_scale(1, 0), &inv));
	ck_assert(!xf_inverse((Mat3){{{0}}}, &inv));
	ck_assert(xf_near(inv, xf_identity(), 0));
}
END_TEST

/* xf_mul(A, B) applies B first: translate-then-rotate differs from the reverse. */
START_TEST(composition_order)
{
	PointF p = {1, 0};
	PointF a = xf_apply(xf_mul(xf_rotate(90), xf_translate(1, 0)), p); /* translate, rotate */
	PointF b = xf_apply(xf_mul(xf_translate(1, 0), xf_rotate(90)), p); /* rotate, translate */
	ck_assert(fabs(a.x - 0) < EPS && fabs(a.y - 2) < EPS);
	ck_assert(fabs(b.x - 1) < EPS && fabs(b.y - 1) < EPS);
}
END_TEST

/* The determinant of a rotation is 1 and of a scale is sx*sy. */
START_TEST(determinants)
{
	ck_assert(fabs(xf_det(xf_rotate(37)) - 1) < EPS);
	ck_assert(fabs(xf_det(xf_scale(2, -3)) + 6) < EPS);
}
END_TEST

static bool near_point(PointF a, double x, double y)
{
	return fabs(a.x - x) < EPS && fabs(a.y - y) < EPS;
}

/* Every reflection applied twice is the identity; mirrors have determinant -1. */
START_TEST(reflections_are_involutions)
{
	Mat3 r[8] = {xf_reflect_x_axis(), xf_reflect_y_axis(), xf_reflect_origin(),
	             xf_reflect_diagonal(), xf_reflect_antidiagonal()};
	ck_assert(xf_reflect_line(3, -4, 12, &r[5]));
	ck_assert(xf_reflect_through((PointF){-3, 7}, (PointF){10, 1}, &r[6]));
	ck_assert(xf_reflect_line(0, 2, -5, &r[7]));
	for (int i = 0; i < 8; i++) {
		ck_assert(xf_near(xf_mul(r[i], r[i]), xf_identity(), EPS));
		/* A mirror reverses orientation; the point reflection is a half turn. */
		ck_assert(fabs(xf_det(r[i]) - (i == 2 ? 1 : -1)) < EPS);
	}
}
END_TEST

/* Each reflection sends a sample point where the textbook says. */
START_TEST(reflection_images)
{
	PointF p = {3, 5};
	ck_assert(near_point(xf_apply(xf_reflect_x_axis(), p), 3, -5));
	ck_assert(near_point(xf_apply(xf_reflect_y_axis(), p), -3, 5));
	ck_assert(near_point(xf_apply(xf_reflect_origin(), p), -3, -5));
	ck_assert(near_point(xf_apply(xf_reflect_diagonal(), p), 5, 3));
	ck_assert(near_point(xf_apply(xf_reflect_antidiagonal(), p), -5, -3));
	Mat3 m;
	ck_assert(xf_reflect_line(0, 1, -2, &m)); /* y = 2 */
	ck_assert(near_point(xf_apply(m, p), 3, -1));
	/* Points on the mirror line stay; the line through two points works. */
	ck_assert(xf_reflect_through((PointF){0, 1}, (PointF){2, 5}, &m)); /* y = 2x + 1 */
	ck_assert(near_point(xf_apply(m, (PointF){1, 3}), 1, 3));
	ck_assert(!xf_reflect_line(0, 0, 1, &m));
	ck_assert(!xf_reflect_through((PointF){1, 1}, (PointF){1, 1}, &m));
}
END_TEST

/* Rotation about p leaves p fixed; scaling about a point leaves it fixed. */
START_TEST(fixed_points)
{
	unsigned long long seed = 5;
	for (int i = 0; i < 500; i++) {
		double px = test_range(&seed, -300, 300), py = test_range(&seed, -300, 300);
		double a = test_range(&seed, -720, 720);
		ck_assert(near_point(xf_apply(xf_rotate_about(a, px, py), (PointF){px, py}), px, py));
		ck_assert(near_point(xf_apply(xf_scale_about(2.5, -0.5, px, py), (PointF){px, py}), px,
		                     py));
		ck_assert(xf_near(xf_mul(xf_rotate_about(a, px, py), xf_rotate_about(-a, px, py)),
		                  xf_identity(), 1e-9));
	}
	/* Clockwise 90 about (1, 1) takes (2, 1) to (1, 0). */
	ck_assert(near_point(xf_apply(xf_rotate_about(-90, 1, 1), (PointF){2, 1}), 1, 0));
}
END_TEST

/* Shears move points parallel to the axis, in proportion to the distance from the reference. */
START_TEST(shears)
{
	ck_assert(near_point(xf_apply(xf_shear_x(2, 1), (PointF){3, 4}), 3 + 2 * 3, 4));
	ck_assert(near_point(xf_apply(xf_shear_y(0.5, -2), (PointF){2, 1}), 2, 1 + 0.5 * 4));
	ck_assert(near_point(xf_apply(xf_shear_x(7, 1), (PointF){5, 1}), 5, 1)); /* on the reference */
	ck_assert(fabs(xf_det(xf_shear_x(3, 2)) - 1) < EPS);                   /* area kept */
}
END_TEST

/* The manual's example: (100,150)-(200,250) translated by (45,30) is (145,180)-(245,280). */
START_TEST(manual_translation)
{
	PointF seg[2] = {{100, 150}, {200, 250}};
	xf_apply_points(xf_translate(45, 30), seg, 2, seg);
	ck_assert(near_point(seg[0], 145, 180));
	ck_assert(near_point(seg[1], 245, 280));
	/* And scaling the segment by 2 about the origin doubles its coordinates. */
	PointF s = xf_apply(xf_scale(2, 2), (PointF){100, 150});
	ck_assert(near_point(s, 200, 300));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("xform");
	TCase *t = tcase_create("matrices");
	tcase_add_test(t, identity_is_neutral);
	tcase_add_test(t, rotation_inverse);
	tcase_add_test(t, quarter_turns_exact);
	tcase_add_test(t, inverse_identity);
	tcase_add_test(t, singular_refused);
	tcase_add_test(t, composition_order);
	tcase_add_test(t, determinants);
	tcase_add_test(t, reflections_are_involutions);
	tcase_add_test(t, reflection_images);
	tcase_add_test(t, fixed_points);
	tcase_add_test(t, shears);
	tcase_add_test(t, manual_translation);
	suite_add_tcase(s, t);
	return s;
}
