#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "cglab/trace_curve.h"
#include "core/trace_fmt.h"

typedef struct {
	double t;
	size_t n;
	PointF *ctrl;
	PointF *levels; /* n (n + 1) / 2 points, level by level */
	double *binom;  /* C(n-1, k) */
} BezierState;

/* Frees each array the state owns, then the state: every destructor's shape. */
static void bezier_destroy(void *state)
{
	BezierState *s = state;
	if (!s)
		return;
	free(s->ctrl);
	free(s->levels);
	free(s->binom);
	free(s);
}

static const char *const level_headers[] = {"level", "points"};

static bool level_row(Trace *tr, int64_t r, TraceCell *cells)
{
	const BezierState *s = tr->state;
	/* Level r starts after the levels of n, n - 1, ..., n - r + 1 points. */
	size_t first = (size_t)r * s->n - (size_t)r * ((size_t)r - 1) / 2;
	cell_int(&cells[0], r);
	cell_points(&cells[1], s->levels + first, s->n - (size_t)r);
	return true;
}

static const char *const basis_headers[] = {"k", "C(n,k)", "B(t)", "B*x", "B*y"};

static double basis(const BezierState *s, size_t k)
{
	size_t deg = s->n - 1;
	return s->binom[k] * pow(s->t, (double)k) * pow(1 - s->t, (double)(deg - k));
}

static bool basis_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const BezierState *s = tr->state;
	double b = basis(s, (size_t)k);
	cell_int(&cells[0], k);
	cell_real(&cells[1], s->binom[k]);
	cell_real(&cells[2], b);
	cell_real(&cells[3], b * s->ctrl[k].x);
	cell_real(&cells[4], b * s->ctrl[k].y);
	return true;
}

static const TraceOps level_ops = {2, level_headers, level_row, bezier_destroy};
static const TraceOps basis_ops = {5, basis_headers, basis_row, NULL};

Trace *trace_bezier(double t, const PointF *ctrl, size_t n)
{
	if (n < 1)
		n = 1;
	BezierState *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->t = t;
	s->n = n;
	s->ctrl = malloc(n * sizeof *s->ctrl);
	s->levels = malloc(n * (n + 1) / 2 * sizeof *s->levels);
	s->binom = malloc(n * sizeof *s->binom);
	if (!s->ctrl || !s->levels || !s->binom) {
		bezier_destroy(s);
		return NULL;
	}
	memcpy(s->ctrl, ctrl, n * sizeof *ctrl);
	bezier_levels(ctrl, n, t, s->levels);
	/* C(n-1, k) by the multiplicative formula, exact while it fits a double's 53 bits. */
	s->binom[0] = 1;
	for (size_t k = 1; k < n; k++)
		s->binom[k] = s->binom[k - 1] * (double)(n - k) / (double)k;
	Trace *tr = trace_new(&level_ops, s, (int64_t)n);
	if (!tr)
		return NULL;
	Trace *bt = trace_new(&basis_ops, s, (int64_t)n);
	if (!bt) {
		trace_free(tr);
		return NULL;
	}
	tr->next = bt;
	char ts[40], pt[96];
	real_text(ts, sizeof ts, t);
	snprintf(tr->title, sizeof tr->title, "Bezier curve of degree %zu at t = %s: de Casteljau",
	         n - 1, ts);
	trace_note(tr, "P_i^r = (1 - t) P_i^(r-1) + t P_(i+1)^(r-1); level 0 the control points");
	point_text(pt, sizeof pt, s->levels[n * (n + 1) / 2 - 1]);
	trace_note(tr, "the curve point: %s", pt);
	PointF sum = {0, 0};
	for (size_t k = 0; k < n; k++) {
		double b = basis(s, k);
		sum.x += b * ctrl[k].x;
		sum.y += b * ctrl[k].y;
	}
	snprintf(bt->title, sizeof bt->title, "Bernstein basis at t = %s, n = %zu", ts, n - 1);
	point_text(pt, sizeof pt, sum);
	trace_note(bt, "B_k(t) = C(n,k) t^k (1 - t)^(n-k); P(t) = sum of B_k(t) P_k = %s", pt);
	return tr;
}

typedef struct {
	int depth;
	double length;
} KochState;

static const char *const koch_headers[] = {"n", "segments", "segment length", "total length",
                                           "points", "dimension"};

static bool koch_row(Trace *tr, int64_t n, TraceCell *cells)
{
	const KochState *s = tr->state;
	cell_int(&cells[0], n);
	cell_int(&cells[1], (int64_t)1 << (2 * n));
	/* L/3^n with 3^n a whole number (exact in a double to depth 33), and the
	 * total 4^n of those, exact: a whole L/3^n gives a whole total, where
	 * L (4/3)^n rounded 384 to 383.9999999999999. */
	double three_n = 1;
	for (int64_t i = 0; i < n; i++)
		three_n *= 3;
	double seg = s->length / three_n;
	cell_real(&cells[2], seg);
	cell_real(&cells[3], ldexp(seg, (int)(2 * n)));
	cell_int(&cells[4], (int64_t)koch_points((int)n));
	/* The similarity dimension of this depth: N = 4^n copies at scale 3^-n. */
	if (n == 0)
		cell_text(&cells[5], "-");
	else
		cell_real(&cells[5], log((double)((int64_t)1 << (2 * n))) / log(pow(3, (double)n)));
	return true;
}

static const TraceOps koch_ops = {6, koch_headers, koch_row, free};

Trace *trace_koch(int depth, double length)
{
	KochState *s = malloc(sizeof *s);
	if (!s)
		return NULL;
	if (depth < 0)
		depth = 0;
	if (depth > KOCH_MAX_DEPTH)
		depth = KOCH_MAX_DEPTH;
	*s = (KochState){depth, length};
	Trace *t = trace_new(&koch_ops, s, depth + 1);
	if (!t)
		return NULL;
	char ls[40];
	real_text(ls, sizeof ls, length);
	snprintf(t->title, sizeof t->title,
	         "Koch curve, dimension log 4 / log 3 = %.4f, to depth %d on a segment of length %s",
	         log(4.0) / log(3.0), depth, ls);
	trace_note(t, "each segment becomes 4 of a third its length: 4^n segments of L/3^n, "
	           "total L (4/3)^n");
	trace_note(t, "fractal dimension log 4 / log 3 = %.4f", log(4.0) / log(3.0));
	return t;
}
