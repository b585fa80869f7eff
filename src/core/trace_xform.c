#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/trace_xform.h"
#include "core/trace_fmt.h"

static const struct {
	const char *name;
	int params;
} steps_info[XS_COUNT] = {
	[XS_TRANSLATE] = {"translate", 2},       [XS_SCALE] = {"scale", 2},
	[XS_SCALE_ABOUT] = {"scale-about", 4},   [XS_ROTATE] = {"rotate", 1},
	[XS_ROTATE_CW] = {"rotate-cw", 1},       [XS_ROTATE_ABOUT] = {"rotate-about", 3},
	[XS_REFLECT_X] = {"reflect-x", 0},       [XS_REFLECT_Y] = {"reflect-y", 0},
	[XS_REFLECT_ORIGIN] = {"reflect-origin", 0},
	[XS_REFLECT_DIAGONAL] = {"reflect-diagonal", 0},
	[XS_REFLECT_ANTIDIAGONAL] = {"reflect-antidiagonal", 0},
	[XS_REFLECT_LINE] = {"reflect-line", 4}, [XS_SHEAR_X] = {"shear-x", 2},
	[XS_SHEAR_Y] = {"shear-y", 2},
};

bool xform_step_lookup(const char *name, XformKind *kind, int *params)
{
	for (int k = 0; k < XS_COUNT; k++)
		if (!strcmp(name, steps_info[k].name)) {
			*kind = (XformKind)k;
			*params = steps_info[k].params;
			return true;
		}
	return false;
}

const char *xform_step_name(XformKind kind)
{
	return kind < XS_COUNT ? steps_info[kind].name : "?";
}

int xform_step_params(XformKind kind)
{
	return kind < XS_COUNT ? steps_info[kind].params : 0;
}

Mat3 xform_step_matrix(const XformStep *s)
{
	const double *p = s->p;
	Mat3 m = xf_identity();
	switch (s->kind) {
	case XS_TRANSLATE: return xf_translate(p[0], p[1]);
	case XS_SCALE: return xf_scale(p[0], p[1]);
	case XS_SCALE_ABOUT: return xf_scale_about(p[0], p[1], p[2], p[3]);
	case XS_ROTATE: return xf_rotate(p[0]);
	case XS_ROTATE_CW: return xf_rotate(-p[0]);
	case XS_ROTATE_ABOUT: return xf_rotate_about(p[0], p[1], p[2]);
	case XS_REFLECT_X: return xf_reflect_x_axis();
	case XS_REFLECT_Y: return xf_reflect_y_axis();
	case XS_REFLECT_ORIGIN: return xf_reflect_origin();
	case XS_REFLECT_DIAGONAL: return xf_reflect_diagonal();
	case XS_REFLECT_ANTIDIAGONAL: return xf_reflect_antidiagonal();
	case XS_REFLECT_LINE:
		if (!xf_reflect_through((PointF){p[0], p[1]}, (PointF){p[2], p[3]}, &m))
			m = xf_identity();
		return m;
	case XS_SHEAR_X: return xf_shear_x(p[0], p[1]);
	case XS_SHEAR_Y: return xf_shear_y(p[0], p[1]);
	default: return m;
	}
}

/* A matrix entry to 6 significant digits (-0 as 0): matrices are read, not replayed. */
static void entry(char *buf, size_t len, double v)
{
	snprintf(buf, len, "%.6g", fabs(v) < 5e-13 ? 0.0 : v);
}

static void matrix_cell(TraceCell *c, Mat3 m)
{
	char e[9][32];
	for (int i = 0; i < 9; i++)
		entry(e[i], sizeof e[i], m.m[i / 3][i % 3]);
	cell_text(c, "[%s %s %s; %s %s %s; %s %s %s]", e[0], e[1], e[2], e[3], e[4], e[5], e[6],
	          e[7], e[8]);
}

typedef struct {
	XformStep *steps;
	size_t nsteps;
	Mat3 *product;  /* product[k]: M_k ... M_0 */
	PointF *v, *out;
	size_t nv;
} XformState;

/* Frees each array the state owns, then the state: every destructor's shape. */
static void xform_destroy(void *state)
{
	XformState *s = state;
	if (!s)
		return;
	free(s->steps);
	free(s->product);
	free(s->v);
	free(s->out);
	free(s);
}

static const char *const step_headers[] = {"k", "step", "matrix", "product"};

static bool step_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const XformState *s = tr->state;
	const XformStep *st = &s->steps[k];
	char a[32], b[32], c[32], d[32], nx[32], ny[32];
	entry(a, sizeof a, st->p[0]);
	entry(b, sizeof b, st->p[1]);
	entry(c, sizeof c, st->p[2]);
	entry(d, sizeof d, st->p[3]);
	const char *name = xform_step_name(st->kind);
	cell_int(&cells[0], k + 1);
	if (st->kind == XS_ROTATE_ABOUT) {
		entry(nx, sizeof nx, -st->p[1]);
		entry(ny, sizeof ny, -st->p[2]);
		cell_text(&cells[1], "%s %s about (%s, %s) = T(%s, %s) R(%s) T(%s, %s)", name, a, b, c, b,
		          c, a, nx, ny);
	} else if (st->kind == XS_SCALE_ABOUT) {
		entry(nx, sizeof nx, -st->p[2]);
		entry(ny, sizeof ny, -st->p[3]);
		cell_text(&cells[1], "%s %s %s about (%s, %s) = T(%s, %s) S(%s, %s) T(%s, %s)", name, a, b,
		          c, d, c, d, a, b, nx, ny);
	} else if (st->kind == XS_REFLECT_LINE) {
		cell_text(&cells[1], "%s through (%s, %s) and (%s, %s)", name, a, b, c, d);
	} else {
		int n = xform_step_params(st->kind);
		cell_text(&cells[1], "%s%s%s%s%s", name, n > 0 ? " " : "", n > 0 ? a : "", n > 1 ? " " : "",
		          n > 1 ? b : "");
	}
	matrix_cell(&cells[2], xform_step_matrix(st));
	matrix_cell(&cells[3], s->product[k]);
	return true;
}

static const char *const vertex_headers[] = {"i", "x", "y", "x'", "y'"};

static bool vertex_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const XformState *s = tr->state;
	char e[32];
	cell_int(&cells[0], k + 1);
	double v[4] = {s->v[k].x, s->v[k].y, s->out[k].x, s->out[k].y};
	for (int i = 0; i < 4; i++) {
		entry(e, sizeof e, v[i]);
		cell_text(&cells[i + 1], "%s", e);
		cells[i + 1].numeric = true;
	}
	return true;
}

static const TraceOps step_ops = {4, step_headers, step_row, xform_destroy};
static const TraceOps vertex_ops = {5, vertex_headers, vertex_row, NULL};

Trace *trace_transform(const XformStep *steps, size_t nsteps, const PointF *v, size_t nv)
{
	XformState *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->steps = malloc((nsteps ? nsteps : 1) * sizeof *s->steps);
	s->product = malloc((nsteps ? nsteps : 1) * sizeof *s->product);
	s->v = malloc((nv ? nv : 1) * sizeof *s->v);
	s->out = malloc((nv ? nv : 1) * sizeof *s->out);
	if (!s->steps || !s->product || !s->v || !s->out) {
		xform_destroy(s);
		return NULL;
	}
	s->nsteps = nsteps;
	s->nv = nv;
	Mat3 m = xf_identity();
	for (size_t k = 0; k < nsteps; k++) {
		s->steps[k] = steps[k];
		m = xf_mul(xform_step_matrix(&steps[k]), m);
		s->product[k] = m;
	}
	if (nv)
		memcpy(s->v, v, nv * sizeof *v);
	xf_apply_points(m, s->v, nv, s->out);
	/* The vertex table shares the state; the step table owns it and is freed last. */
	Trace *t = trace_new(&step_ops, s, (int64_t)nsteps);
	if (!t)
		return NULL;
	Trace *vt = trace_new(&vertex_ops, s, (int64_t)nv);
	if (!vt) {
		trace_free(t);
		return NULL;
	}
	t->next = vt;
	snprintf(t->title, sizeof t->title, "Composite transformation, %zu step%s", nsteps,
	         nsteps == 1 ? "" : "s");
	trace_note(t, "p' = M p for column vectors (x, y, 1); product = M_k ... M_1, the last step "
	           "on the left");
	trace_note(t, "matrices by rows: [a b c; d e f; g h i]; angles in degrees, anticlockwise");
	snprintf(vt->title, sizeof vt->title, "Vertices, before and after all %zu step%s", nsteps,
	         nsteps == 1 ? "" : "s");
	return t;
}
