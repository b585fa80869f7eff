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
	suite_add_tcase(s, t);
	return s;
}
