/*
 * --check cohen-sutherland, transform and bezier: the kinds that compute
 * numbers, compared with the core within 1e-6 (absolute, or relative to
 * the coordinates' size when they are large).
 *
 *   cohen-sutherland  the student's clip_line against clip_cs: the same
 *                     accept/reject and, when accepted, the same clipped
 *                     endpoints in the same order;
 *   transform         transform_point with a 3x3 homogeneous matrix
 *                     against xf_apply;
 *   bezier            bezier_point(t, n, points) against the Bernstein sum.
 */

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cglab/clip.h"
#include "cglab/curve.h"
#include "cglab/xform.h"
#include "check/kinds.h"

static bool near(double got, double want)
{
	double scale = fabs(want) > 1 ? fabs(want) : 1;
	return fabs(got - want) <= 1e-6 * scale;
}

/* Appends a double argument, exactly (%.17g round-trips). */
static void case_double(CheckCase *c, double v)
{
	char buf[CASE_ARG_LEN];
	snprintf(buf, sizeof buf, "%.17g", v);
	case_arg_str(c, buf);
}

static bool returned_values(const RunResult *r, int n, char *msg, size_t len)
{
	if (r->nvalues >= n)
		return true;
	snprintf(msg, len, "your function returned without a result");
	return false;
}

/* Cohen-Sutherland: window [xmin, xmax] x [ymin, ymax], y up, closed. */
typedef struct {
	const char *what;
	ClipRect w;
	PointF a, b;
} ClipCase;

static const ClipCase clip_cases[] = {
	{"wholly inside", {0, 0, 10, 10}, {2, 3}, {8, 7}},
	{"wholly left (trivial reject)", {0, 0, 10, 10}, {-5, 2}, {-1, 8}},
	{"wholly above (trivial reject)", {0, 0, 10, 10}, {2, 12}, {9, 15}},
	{"wholly right and below", {0, 0, 10, 10}, {11, -1}, {15, -4}},
	{"crossing the left edge", {0, 0, 10, 10}, {-5, 5}, {5, 5}},
	{"crossing the top edge", {0, 0, 10, 10}, {3, 5}, {6, 20}},
	{"crossing two edges", {0, 0, 10, 10}, {-5, 5}, {5, 15}},
	{"crossing the whole window", {0, 0, 10, 10}, {-2, -1}, {12, 13}},
	{"through a corner region, missing (not trivial)", {0, 0, 10, 10}, {-3, 8}, {3, 14}},
	{"vertical through the window", {0, 0, 10, 10}, {4, -5}, {4, 15}},
	{"horizontal through the window", {0, 0, 10, 10}, {-5, 10}, {15, 10}},
	{"touching a corner", {0, 0, 10, 10}, {-5, 15}, {5, 5}},
	{"a point inside", {0, 0, 10, 10}, {5, 5}, {5, 5}},
	{"a point outside", {0, 0, 10, 10}, {15, 5}, {15, 5}},
	{"reversed, crossing the right edge", {0, 0, 10, 10}, {14, 6}, {6, 2}},
	{"a wide window", {-100, -50, 300, 40}, {-250, -80}, {350, 90}},
};

enum { NCLIP = sizeof clip_cases / sizeof clip_cases[0] };

/*
 * Case k of this run: the class's window and line scaled by 1..5 and moved
 * by up to 50 in x and y (which keeps every outcode and crossing).
 */
static ClipCase clip_instance(int k, const CheckState *st)
{
	ClipCase c = clip_cases[k];
	CheckRng g = check_rng(st, k);
	double s = (double)check_vary(&g, 1, 1, 5);
	double tx = (double)check_vary(&g, 0, -50, 50), ty = (double)check_vary(&g, 0, -50, 50);
	c.w = (ClipRect){c.w.xmin * s + tx, c.w.ymin * s + ty, c.w.xmax * s + tx, c.w.ymax * s + ty};
	c.a = (PointF){c.a.x * s + tx, c.a.y * s + ty};
	c.b = (PointF){c.b.x * s + tx, c.b.y * s + ty};
	return c;
}

static bool prepare_clip(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	ClipCase inst = clip_instance(k, st);
	const ClipCase *cc = &inst;
	snprintf(c->desc, sizeof c->desc, "clip (%g,%g)-(%g,%g) to [%g,%g]x[%g,%g], %s", cc->a.x,
	         cc->a.y, cc->b.x, cc->b.y, cc->w.xmin, cc->w.xmax, cc->w.ymin, cc->w.ymax, cc->what);
	case_arg_str(c, "cohen-sutherland");
	double v[8] = {cc->w.xmin, cc->w.ymin, cc->w.xmax, cc->w.ymax, cc->a.x, cc->a.y, cc->b.x,
	               cc->b.y};
	for (int i = 0; i < 8; i++)
		case_double(c, v[i]);
	return true;
}

static bool judge_clip(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	ClipCase inst = clip_instance(k, st);
	const ClipCase *cc = &inst;
	if (!returned_values(r, 5, msg, len))
		return false;
	PointF a = cc->a, b = cc->b;
	bool accept = clip_cs(cc->w, &a, &b, NULL);
	bool yours = r->value[0] != 0;
	const double *v = r->value;
	bool uncut = near(v[1], cc->a.x) && near(v[2], cc->a.y) && near(v[3], cc->b.x) &&
	             near(v[4], cc->b.y);
	if (!accept || !(near(v[1], a.x) && near(v[2], a.y) && near(v[3], b.x) && near(v[4], b.y)))
		st->fault = yours && uncut ? "accepts every line it cannot trivially reject, uncut: "
		                             "a line that crosses an edge is cut there and its new "
		                             "outcode tested again"
		                           : NULL;
	if (yours != accept) {
		snprintf(msg, len, "you %s the line, Cohen-Sutherland %s it",
		         yours ? "accepted" : "rejected", accept ? "accepts" : "rejects");
		return false;
	}
	if (accept && !(near(v[1], a.x) && near(v[2], a.y) && near(v[3], b.x) && near(v[4], b.y))) {
		snprintf(msg, len, "you clipped it to (%.6g,%.6g)-(%.6g,%.6g), Cohen-Sutherland to "
		         "(%.6g,%.6g)-(%.6g,%.6g)", v[1], v[2], v[3], v[4], a.x, a.y, b.x, b.y);
		return false;
	}
	return true;
}

enum { CL_INSIDE, CL_REJECT, CL_ONE, CL_TWO, CL_CORNER, CL_AXIS, CL_POINT, CL_REVERSED,
       CL_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass clip_classes[CL_COUNT] = {
	[CL_INSIDE] = {"inside", "fails only lines wholly inside: accept when both outcodes are 0, "
	               "endpoints unchanged"},
	[CL_REJECT] = {"reject", "fails only trivial rejects: reject when the outcodes "
	               "share a bit (code0 & code1)"},
	[CL_ONE] = {"one edge", "fails the lines that cross one edge: cut the outside "
	            "endpoint at the edge its outcode names, then test again"},
	[CL_TWO] = {"two edges", "fails the lines that cross two edges: repeat until both "
	            "outcodes are 0 or share a bit (one cut is not enough)"},
	[CL_CORNER] = {"corner", "fails only the line through a corner region that misses "
	               "the window: not a trivial reject at first, it is one after a cut"},
	[CL_AXIS] = {"axis-aligned", "fails only vertical and horizontal lines: guard the "
	             "slope's division (x1 == x0 or y1 == y0)"},
	[CL_POINT] = {"points", "fails only one-point lines (both endpoints equal)"},
	[CL_REVERSED] = {"reversed", "fails only the line from right to left: keep each "
	                 "clipped endpoint in its own argument"},
};

/* The classes of clip_cases, in its order. */
static const unsigned clip_class_of[] = {
	1u << CL_INSIDE, 1u << CL_REJECT, 1u << CL_REJECT, 1u << CL_REJECT, 1u << CL_ONE,
	1u << CL_ONE, 1u << CL_TWO, 1u << CL_TWO, 1u << CL_CORNER, 1u << CL_AXIS | 1u << CL_TWO,
	1u << CL_AXIS | 1u << CL_TWO, 1u << CL_ONE, 1u << CL_POINT | 1u << CL_INSIDE,
	1u << CL_POINT | 1u << CL_REJECT, 1u << CL_REVERSED | 1u << CL_ONE, 1u << CL_TWO,
};

static unsigned clip_classes_of(int k, const CheckState *st)
{
	(void)st;
	return clip_class_of[k];
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_clip_kind = {
	"cohen-sutherland", "CHECK_CLIP",
	"int clip_line(double xmin, double ymin, double xmax, double ymax, double *x0, double *y0, "
	"double *x1, double *y1)",
	"returns 1 (accept, endpoints clipped in place) or 0 (reject), compared with the core "
	"within 1e-6",
	NCLIP, prepare_clip, judge_clip, 1000, false, NULL,
	clip_classes, CL_COUNT, clip_classes_of, NULL, NULL,
};

/* Transformations: a matrix (row by row, acting on columns (x, y, 1)) and a point. */
typedef struct {
	const char *what;
	int op;
	double a, b, c, d;
	PointF p;
} XfCase;

enum { XF_ID, XF_TRANSLATE, XF_SCALE, XF_ROTATE, XF_ROTATE_ABOUT, XF_SCALE_ABOUT, XF_REFLECT_X,
       XF_REFLECT_Y, XF_REFLECT_ORIGIN, XF_REFLECT_DIAG, XF_SHEAR_X, XF_COMPOSITE };

static const XfCase xf_cases[] = {
	{"the identity", XF_ID, 0, 0, 0, 0, {3, 4}},
	{"a translation by (5,-2)", XF_TRANSLATE, 5, -2, 0, 0, {3, 4}},
	{"a scaling by (2,0.5)", XF_SCALE, 2, 0.5, 0, 0, {3, 4}},
	{"a rotation by 90 degrees", XF_ROTATE, 90, 0, 0, 0, {3, 4}},
	{"a rotation by 30 degrees", XF_ROTATE, 30, 0, 0, 0, {10, 0}},
	{"a rotation by -45 degrees", XF_ROTATE, -45, 0, 0, 0, {2, 2}},
	{"a rotation by 60 degrees about (5,5)", XF_ROTATE_ABOUT, 60, 5, 5, 0, {8, 5}},
	{"a scaling by 3 about (2,1)", XF_SCALE_ABOUT, 3, 3, 2, 1, {4, 4}},
	{"a reflection in the x axis", XF_REFLECT_X, 0, 0, 0, 0, {3, 4}},
	{"a reflection in the y axis", XF_REFLECT_Y, 0, 0, 0, 0, {3, 4}},
	{"a reflection through the origin", XF_REFLECT_ORIGIN, 0, 0, 0, 0, {3, -4}},
	{"a reflection in y = x", XF_REFLECT_DIAG, 0, 0, 0, 0, {3, 4}},
	{"a shear in x by 2", XF_SHEAR_X, 2, 0, 0, 0, {1, 3}},
	{"rotate 45, then translate (10,0), then scale 2", XF_COMPOSITE, 0, 0, 0, 0, {1, 1}},
};

enum { NXF = sizeof xf_cases / sizeof xf_cases[0] };

static Mat3 xf_matrix(const XfCase *x)
{
	switch (x->op) {
	case XF_TRANSLATE: return xf_translate(x->a, x->b);
	case XF_SCALE: return xf_scale(x->a, x->b);
	case XF_ROTATE: return xf_rotate(x->a);
	case XF_ROTATE_ABOUT: return xf_rotate_about(x->a, x->b, x->c);
	case XF_SCALE_ABOUT: return xf_scale_about(x->a, x->b, x->c, x->d);
	case XF_REFLECT_X: return xf_reflect_x_axis();
	case XF_REFLECT_Y: return xf_reflect_y_axis();
	case XF_REFLECT_ORIGIN: return xf_reflect_origin();
	case XF_REFLECT_DIAG: return xf_reflect_diagonal();
	case XF_SHEAR_X: return xf_shear_x(x->a, 0);
	case XF_COMPOSITE:
		return xf_mul(xf_scale(2, 2), xf_mul(xf_translate(10, 0), xf_rotate(45)));
	default: return xf_identity();
	}
}

/* Case k of this run: the class's matrix applied to a point drawn from -20 .. 20 squared. */
static XfCase xf_instance(int k, const CheckState *st)
{
	XfCase x = xf_cases[k];
	CheckRng g = check_rng(st, k);
	x.p.x = (double)check_vary(&g, (long)x.p.x, -20, 20);
	x.p.y = (double)check_vary(&g, (long)x.p.y, -20, 20);
	return x;
}

static bool prepare_xf(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	XfCase inst = xf_instance(k, st);
	const XfCase *x = &inst;
	snprintf(c->desc, sizeof c->desc, "transform (%g,%g) by %s", x->p.x, x->p.y, x->what);
	case_arg_str(c, "transform");
	Mat3 m = xf_matrix(x);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			case_double(c, m.m[i][j]);
	case_double(c, x->p.x);
	case_double(c, x->p.y);
	return true;
}

static bool judge_xf(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	XfCase inst = xf_instance(k, st);
	const XfCase *x = &inst;
	if (!returned_values(r, 2, msg, len))
		return false;
	Mat3 m = xf_matrix(x);
	PointF want = xf_apply(m, x->p);
	if (near(r->value[0], want.x) && near(r->value[1], want.y))
		return true;
	/* m[col][row], as a student who multiplies (x, y, 1) as a row vector has it. */
	double tx = m.m[0][0] * x->p.x + m.m[1][0] * x->p.y + m.m[2][0];
	double ty = m.m[0][1] * x->p.x + m.m[1][1] * x->p.y + m.m[2][1];
	if (near(r->value[0], tx) && near(r->value[1], ty))
		st->fault = "reads the matrix transposed, m[col][row]: x' = m[0][0] x + m[0][1] y + "
		            "m[0][2]";
	snprintf(msg, len, "you computed (%.6g,%.6g), the matrix gives (%.6g,%.6g)", r->value[0],
	         r->value[1], want.x, want.y);
	return false;
}

enum { XC_MOVE, XC_SCALE, XC_ROTATE, XC_ABOUT, XC_REFLECT, XC_SHEAR, XC_COMPOSITE, XC_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass xf_classes[XC_COUNT] = {
	[XC_MOVE] = {"translation", "fails only the identity and translations"},
	[XC_SCALE] = {"scaling", "fails only scalings: x' = sx x, y' = sy y"},
	[XC_ROTATE] = {"rotation", "fails only rotations: x' = x cos t - y sin t, y' = x sin t + "
	               "y cos t, t in radians (degrees * pi / 180)"},
	[XC_ABOUT] = {"about point", "fails only transformations about a point: translate it to "
	              "the origin, transform, translate back"},
	[XC_REFLECT] = {"reflection", "fails only reflections"},
	[XC_SHEAR] = {"shear", "fails only the shear: x' = x + shx y"},
	[XC_COMPOSITE] = {"composite", "fails only the composite: the matrix is the product, "
	                  "the first transformation rightmost"},
};

static unsigned xf_classes_of(int k, const CheckState *st)
{
	(void)st;
	switch (xf_cases[k].op) {
	case XF_ID: case XF_TRANSLATE: return 1u << XC_MOVE;
	case XF_SCALE: return 1u << XC_SCALE;
	case XF_ROTATE: return 1u << XC_ROTATE;
	case XF_ROTATE_ABOUT: case XF_SCALE_ABOUT: return 1u << XC_ABOUT;
	case XF_SHEAR_X: return 1u << XC_SHEAR;
	case XF_COMPOSITE: return 1u << XC_COMPOSITE;
	default: return 1u << XC_REFLECT;
	}
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_transform_kind = {
	"transform", "CHECK_TRANSFORM",
	"void transform_point(double m[3][3], double x, double y, double *xp, double *yp)",
	"(x', y', w) = m (x, y, 1), m[row][col]: translation, scaling, rotations, reflections, "
	"shear and a composite, within 1e-6",
	NXF, prepare_xf, judge_xf, 1000, false, NULL,
	xf_classes, XC_COUNT, xf_classes_of, NULL, NULL,
};

/* Bezier curves: t and the control points. */
typedef struct {
	const char *what;
	double t;
	int n;
	double xy[12];
} BezierCase;

static const BezierCase bezier_cases[] = {
	{"a single point", 0.3, 1, {4, 5}},
	{"a line at t = 0.25", 0.25, 2, {0, 0, 8, 4}},
	{"a quadratic at t = 0", 0, 3, {0, 0, 5, 10, 10, 0}},
	{"a quadratic at t = 0.5", 0.5, 3, {0, 0, 5, 10, 10, 0}},
	{"a quadratic at t = 1", 1, 3, {0, 0, 5, 10, 10, 0}},
	{"a cubic at t = 0.5", 0.5, 4, {0, 0, 0, 10, 10, 10, 10, 0}},
	{"a cubic at t = 0.1", 0.1, 4, {100, 200, 150, 50, 300, 60, 400, 220}},
	{"a cubic at t = 0.9", 0.9, 4, {100, 200, 150, 50, 300, 60, 400, 220}},
	{"a quintic at t = 0.37", 0.37, 6, {0, 0, 20, 80, 60, -40, 100, 90, 140, 10, 200, 50}},
	{"a closed cubic at t = 0.5", 0.5, 4, {10, 10, 60, 90, -40, 90, 10, 10}},
};

enum { NBEZIER = sizeof bezier_cases / sizeof bezier_cases[0] };

/* Case k of this run: each control point of the class moved by up to 20 in x and y. */
static BezierCase bezier_instance(int k, const CheckState *st)
{
	BezierCase b = bezier_cases[k];
	CheckRng g = check_rng(st, k);
	for (int i = 0; i < 2 * b.n; i++)
		b.xy[i] += (double)check_vary(&g, 0, -20, 20);
	return b;
}

static bool prepare_bezier(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	BezierCase inst = bezier_instance(k, st);
	const BezierCase *b = &inst;
	snprintf(c->desc, sizeof c->desc, "Bezier point of %s, n = %d", b->what, b->n);
	case_arg_str(c, "bezier");
	case_double(c, b->t);
	case_arg(c, b->n);
	for (int i = 0; i < 2 * b->n; i++)
		case_double(c, b->xy[i]);
	return true;
}

static bool judge_bezier(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	BezierCase inst = bezier_instance(k, st);
	const BezierCase *b = &inst;
	if (!returned_values(r, 2, msg, len))
		return false;
	PointF ctrl[6];
	for (int i = 0; i < b->n; i++)
		ctrl[i] = (PointF){b->xy[2 * i], b->xy[2 * i + 1]};
	PointF want = bezier_bernstein(ctrl, (size_t)b->n, b->t);
	if (near(r->value[0], want.x) && near(r->value[1], want.y))
		return true;
	snprintf(msg, len, "you computed (%.6g,%.6g), the curve passes through (%.6g,%.6g)",
	         r->value[0], r->value[1], want.x, want.y);
	return false;
}

enum { BC_LOW, BC_QUADRATIC, BC_CUBIC, BC_HIGHER, BC_ENDS, BC_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass bezier_classes[BC_COUNT] = {
	[BC_LOW] = {"n = 1, 2", "fails only a single point and a line: n control points make a "
	            "curve of degree n - 1"},
	[BC_QUADRATIC] = {"quadratic", "fails only quadratics (n = 3)"},
	[BC_CUBIC] = {"cubic", "fails only cubics (n = 4)"},
	[BC_HIGHER] = {"degree 5", "fails only the quintic (n = 6): sum C(n-1, i) t^i "
	               "(1-t)^(n-1-i) P_i for every i"},
	[BC_ENDS] = {"t = 0, 1", "fails only the ends: the curve starts at P_0 and ends at "
	             "P_(n-1)"},
};

static unsigned bezier_classes_of(int k, const CheckState *st)
{
	(void)st;
	const BezierCase *b = &bezier_cases[k];
	unsigned m = b->n <= 2 ? 1u << BC_LOW : b->n == 3 ? 1u << BC_QUADRATIC
	           : b->n == 4 ? 1u << BC_CUBIC : 1u << BC_HIGHER;
	return m | (b->t == 0 || b->t == 1 ? 1u << BC_ENDS : 0);
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_bezier_kind = {
	"bezier", "CHECK_BEZIER",
	"void bezier_point(double t, int n, const double *points, double *x, double *y)",
	"the point at t of the curve with n control points (x0, y0, x1, y1, ...), within 1e-6",
	NBEZIER, prepare_bezier, judge_bezier, 1000, false, NULL,
	bezier_classes, BC_COUNT, bezier_classes_of, NULL, NULL,
};
