/*
 * The geometry labs of a course, each built unchanged and run headless,
 * its picture against what it must draw computed here another way: the
 * student's float DDA against exact rational arithmetic, Cohen-Sutherland
 * against the core's clipper, a C++ triangle's translation, rotation and
 * scaling against the core's transforms, and a cubic Bezier's pixels
 * against the curve itself.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/clip.h"
#include "cglab/line.h"
#include "cglab/xform.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The DDA's pixel k of a line: x1 + k dx / steps rounded half away from
 * zero, in integers.  The student's float sums reach the same pixel when
 * no value is a tie or the increment is exact in binary (a power-of-two
 * denominator); the fixtures are asserted to be so.
 */
static int dda_round(int v1, int d, int steps, int k)
{
	long num = (long)v1 * steps + (long)k * d; /* the value times steps, >= 0 on the screen */
	long g = labs((long)d), s = steps;
	while (g) { /* steps / gcd(d, steps): the increment's denominator */
		long t = s % g;
		s = g;
		g = t;
	}
	long den = steps / s;
	if (2 * (num % steps) == steps)
		ck_assert_msg((den & (den - 1)) == 0, "a tie under an inexact increment");
	return (int)((2 * num + steps) / (2 * steps));
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(test_student_dda)
{
	static const int lines[][4] = {
		{100, 100, 164, 132}, /* y's increment 1/2: a tie every other step */
		{500, 50, 372, 146},  /* reversed, x -1, y 3/4 */
		{20, 300, 80, 320},   /* 1/3 */
		{300, 450, 335, 380}, /* steep, x 1/2: ties */
		{600, 400, 530, 450}, /* reversed, 5/7 */
		{200, 200, 200, 100}, /* vertical, reversed */
		{50, 50, 300, 50},    /* horizontal */
		{400, 300, 500, 400}, /* diagonal */
		{10, 470, 100, 430},  /* -4/9 */
	};
	enum { N = sizeof lines / sizeof lines[0] };
	char in[512];
	int n = 0;
	for (int i = 0; i < N; i++)
		n += snprintf(in + n, sizeof in - (size_t)n, "%d %d %d %d\n", lines[i][0], lines[i][1],
		              lines[i][2], lines[i][3]);
	snprintf(in + n, sizeof in - (size_t)n, "-1\n");
	Run r;
	run("dda", &(RunOpts){.input = in}, &r);
	ck_assert(r.have_pic);
	ck_assert(strncmp(r.out, "Enter x1 y1 x2 y2 (-1 to end): ", 31) == 0);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 0; i < N; i++) {
		int dx = lines[i][2] - lines[i][0], dy = lines[i][3] - lines[i][1];
		int steps = abs(dx) > abs(dy) ? abs(dx) : abs(dy);
		for (int k = 0; k <= steps; k++)
			canvas_put(&want, dda_round(lines[i][0], dx, steps, k), dda_round(lines[i][1], dy, steps, k),
			           ega[1 + i % 15]);
	}
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * The clipped lines are the core's Cohen-Sutherland's (its own order of
 * edges, in doubles), in YELLOW inside the WHITE window; the fixtures cut
 * the window's edges at whole pixels, asserted, so the student's float
 * intersections and line()'s truncation meet them exactly.
 */
START_TEST(test_student_cohen_sutherland)
{
	static const int lines[][4] = {
		{200, 150, 400, 300}, /* inside: accepted at once */
		{10, 10, 100, 400},   /* left of the window: rejected at once */
		{50, 200, 550, 250},  /* through the left and right edges */
		{300, 20, 340, 180},  /* through the top */
		{100, 50, 500, 450},  /* through the top-left corner and the bottom */
		{100, 300, 200, 420}, /* outside after one cut: rejected */
		{420, 0, 420, 479},   /* vertical, through the top and the bottom */
		{600, 300, 0, 0},     /* reversed, through the right and the top */
	};
	enum { N = sizeof lines / sizeof lines[0] };
	ClipRect w = {150, 100, 450, 350};
	char in[512];
	int n = snprintf(in, sizeof in, "150 100 450 350\n%d\n", N);
	for (int i = 0; i < N; i++)
		n += snprintf(in + n, sizeof in - (size_t)n, "%d %d %d %d\n", lines[i][0], lines[i][1],
		              lines[i][2], lines[i][3]);
	Run r;
	run("cohen", &(RunOpts){.input = in}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	line_draw(&want, 150, 100, 450, 100, ega[15]);
	line_draw(&want, 450, 100, 450, 350, ega[15]);
	line_draw(&want, 450, 350, 150, 350, ega[15]);
	line_draw(&want, 150, 350, 150, 100, ega[15]);
	int accepted = 0;
	for (int i = 0; i < N; i++) {
		PointF a = {lines[i][0], lines[i][1]}, b = {lines[i][2], lines[i][3]};
		if (!clip_cs(w, &a, &b, NULL))
			continue;
		accepted++;
		ck_assert(a.x == round(a.x) && a.y == round(a.y) && b.x == round(b.x) && b.y == round(b.y));
		line_draw(&want, (int)a.x, (int)a.y, (int)b.x, (int)b.y, ega[14]);
	}
	ck_assert_int_eq(accepted, 6);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The triangle through m, each corner rounded: the fixtures keep every corner 0.02 from a tie (asserted). */
static void transformed_triangle(Canvas *c, Mat3 m, const PointF tri[3], uint32_t colour)
{
	PointF p[3];
	xf_apply_points(m, tri, 3, p);
	int x[3], y[3];
	for (int i = 0; i < 3; i++) {
		ck_assert(fabs(fabs(p[i].x - floor(p[i].x)) - 0.5) > 0.02);
		ck_assert(fabs(fabs(p[i].y - floor(p[i].y)) - 0.5) > 0.02);
		x[i] = (int)round(p[i].x);
		y[i] = (int)round(p[i].y);
	}
	for (int i = 0; i < 3; i++)
		line_draw(c, x[i], y[i], x[(i + 1) % 3], y[(i + 1) % 3], colour);
}

/* The menu's translation, rotations about a pivot (30 and -90 degrees) and scaling about a fixed point, in C++. */
START_TEST(test_transformations_cxx)
{
	Run r;
	run("transform",
	    &(RunOpts){.input = "100 100 200 100 150 30\n"
	                        "1 250 200\n2 30 150 100\n5\n2 -90 320 240\n3 2 1.5 100 100\n4\n"},
	    &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert(r.have_pic);
	ck_assert_ptr_nonnull(strstr(r.out, "Wrong choice"));
	const PointF tri[3] = {{100, 100}, {200, 100}, {150, 30}};
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	transformed_triangle(&want, xf_identity(), tri, ega[15]);
	transformed_triangle(&want, xf_translate(250, 200), tri, ega[10]);
	transformed_triangle(&want, xf_rotate_about(30, 150, 100), tri, ega[11]);
	transformed_triangle(&want, xf_rotate_about(-90, 320, 240), tri, ega[12]);
	transformed_triangle(&want, xf_scale_about(2, 1.5, 100, 100), tri, ega[13]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The cubic's point at t, from de Casteljau's construction (not the program's Bernstein sums). */
static PointF casteljau(const PointF p[4], double t)
{
	PointF q[4];
	memcpy(q, p, sizeof q);
	for (int n = 3; n > 0; n--)
		for (int i = 0; i < n; i++)
			q[i] = (PointF){q[i].x + t * (q[i + 1].x - q[i].x), q[i].y + t * (q[i + 1].y - q[i].y)};
	return q[0];
}

static bool near_centre(double v, double margin)
{
	return fabs(v - round(v)) < 0.5 - margin;
}

/*
 * The curve's pixels: each YELLOW pixel holds a point of the curve within
 * half a pixel (and a little) of its centre, sampled at 10^5 values of t;
 * each t = k / 1000 whose point is 0.25 from a pixel's edge lights its
 * pixel; the yellow pixels are 8-connected (each leg of the polygon is
 * under 300 pixels, so a step of t moves the point under a pixel); the
 * control polygon is the core's lines in DARKGRAY under the curve.
 */
START_TEST(test_bezier_curve)
{
	const PointF ctrl[4] = {{100, 400}, {200, 150}, {450, 130}, {560, 380}};
	Run r;
	run("bezier", &(RunOpts){.input = "100 400 200 150 450 130 560 380\n"}, &r);
	ck_assert(r.have_pic);
	Canvas poly, may;
	ck_assert(canvas_new(&poly, 640, 480));
	ck_assert(canvas_new(&may, 640, 480));
	for (int i = 0; i < 3; i++)
		line_draw(&poly, (int)ctrl[i].x, (int)ctrl[i].y, (int)ctrl[i + 1].x, (int)ctrl[i + 1].y, 1);
	for (int k = 0; k <= 100000; k++) {
		PointF p = casteljau(ctrl, k / 100000.0);
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++) {
				int x = (int)round(p.x) + dx, y = (int)round(p.y) + dy;
				if (fabs(p.x - x) <= 0.52 && fabs(p.y - y) <= 0.52)
					canvas_put(&may, x, y, 1);
			}
	}
	int yellow = 0, first_x = -1, first_y = -1;
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++) {
			uint32_t v = canvas_get(&r.pic, x, y, 0);
			if (v == ega[14]) {
				ck_assert_msg(canvas_get(&may, x, y, 0), "(%d, %d) is off the curve", x, y);
				yellow++;
				first_x = x;
				first_y = y;
			} else if (canvas_get(&poly, x, y, 0)) {
				ck_assert_msg(v == ega[8], "(%d, %d) of the polygon is %06x", x, y, v);
			} else {
				ck_assert_msg(v == 0, "(%d, %d) is %06x", x, y, v);
			}
		}
	int must = 0;
	for (int k = 0; k < 1000; k++) {
		PointF p = casteljau(ctrl, k / 1000.0);
		if (near_centre(p.x, 0.25) && near_centre(p.y, 0.25)) {
			ck_assert_msg(canvas_get(&r.pic, (int)round(p.x), (int)round(p.y), 0) == ega[14],
			              "t = %d/1000's pixel unlit", k);
			must++;
		}
	}
	ck_assert_int_gt(must, 100);
	ck_assert_uint_eq(canvas_get(&r.pic, 100, 400, 0), ega[14]);
	/* 8-connected: a flood over the yellow pixels from one of them reaches all. */
	int reached = 0, cap = yellow, top = 0;
	Point *stack = malloc(sizeof *stack * (size_t)cap * 9);
	ck_assert_ptr_nonnull(stack);
	canvas_put(&r.pic, first_x, first_y, 1);
	stack[top++] = (Point){first_x, first_y};
	while (top > 0) {
		Point p = stack[--top];
		reached++;
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++)
				if (canvas_get(&r.pic, p.x + dx, p.y + dy, 0) == ega[14]) {
					canvas_put(&r.pic, p.x + dx, p.y + dy, 1);
					stack[top++] = (Point){p.x + dx, p.y + dy};
				}
	}
	ck_assert_int_eq(reached, yellow);
	free(stack);
	canvas_free(&may);
	canvas_free(&poly);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi geometry labs");
	TCase *tc = tcase_create("geometry");
	tcase_add_test(tc, test_student_dda);
	tcase_add_test(tc, test_student_cohen_sutherland);
	tcase_add_test(tc, test_transformations_cxx);
	tcase_add_test(tc, test_bezier_curve);
	suite_add_tcase(s, tc);
	return s;
}
