#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/trace_clip.h"
#include "core/trace_fmt.h"

void cs_trace(CsTable *t, ClipRect w, PointF a, PointF b)
{
	memset(t, 0, sizeof *t);
	t->w = w;
	ClipCsTrace tr;
	t->a = a;
	t->b = b;
	t->visible = clip_cs(w, &t->a, &t->b, &tr);
	/* Replay the recorded moves: the endpoint that moves is p0 while its code is not 0000. */
	PointF p0 = a, p1 = b;
	for (int s = 0; s <= tr.steps; s++) {
		CsStep *st = &t->step[t->nsteps++];
		st->p0 = p0;
		st->p1 = p1;
		st->code0 = clip_outcode(w, p0);
		st->code1 = clip_outcode(w, p1);
		if (!(st->code0 | st->code1)) {
			st->verdict = CS_ACCEPT;
			break;
		}
		if (st->code0 & st->code1) {
			st->verdict = CS_REJECT;
			break;
		}
		if (s == tr.steps) {
			/* clip_cs ran out of steps: its answer is the verdict. */
			st->verdict = t->visible ? CS_ACCEPT : CS_REJECT;
			break;
		}
		st->verdict = CS_CONTINUE;
		st->edge = tr.edge[s];
		st->moved_first = st->code0 != 0;
		st->moved = tr.point[s];
		if (st->moved_first)
			p0 = st->moved;
		else
			p1 = st->moved;
	}
}

void lb_trace(LbTable *t, ClipRect w, PointF a, PointF b)
{
	memset(t, 0, sizeof *t);
	/* clip_lb's loop, row by row. */
	double dx = b.x - a.x, dy = b.y - a.y;
	double p[4] = {-dx, dx, -dy, dy};
	double q[4] = {a.x - w.xmin, w.xmax - a.x, a.y - w.ymin, w.ymax - a.y};
	double lo = 0, hi = 1;
	t->visible = true;
	for (int k = 0; k < 4; k++) {
		LbStep *s = &t->step[t->nsteps++];
		s->p = p[k];
		s->q = q[k];
		if (p[k] == 0) {
			s->parallel = true;
			s->rejected = q[k] < 0;
		} else {
			double r = q[k] / p[k];
			s->r = r;
			if (p[k] < 0) {
				if (r > hi)
					s->rejected = true;
				else if (r > lo)
					lo = r;
			} else {
				if (r < lo)
					s->rejected = true;
				else if (r < hi)
					hi = r;
			}
		}
		s->u1 = lo;
		s->u2 = hi;
		if (s->rejected) {
			t->visible = false;
			break;
		}
	}
	t->u1 = lo;
	t->u2 = hi;
}

/* The window's corners anticlockwise from the bottom-left, as clip_sh_rect takes them. */
static void corners(ClipRect w, PointF c[4])
{
	c[0] = (PointF){w.xmin, w.ymin};
	c[1] = (PointF){w.xmax, w.ymin};
	c[2] = (PointF){w.xmax, w.ymax};
	c[3] = (PointF){w.xmin, w.ymax};
}

void sh_trace_cases(const ClipShResult *r, size_t k, const PointF *c, size_t m, ShCase *cases)
{
	/* clip_sh's inside test: the left of each edge when c is anticlockwise, else the right. */
	double sign = clip_signed_area(c, m) > 0 ? 1 : -1;
	PointF a = c[r->edge[k]], b = c[(r->edge[k] + 1) % m];
	size_t n = r->count[k];
	const PointF *in = r->stage[k];
	for (size_t i = 0; i < n; i++) {
		PointF s = in[(i + n - 1) % n], p = in[i];
		bool s_in = sign * ((b.x - a.x) * (s.y - a.y) - (b.y - a.y) * (s.x - a.x)) >= 0;
		bool p_in = sign * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) >= 0;
		cases[i] = s_in ? (p_in ? SH_IN_IN : SH_IN_OUT) : (p_in ? SH_OUT_IN : SH_OUT_OUT);
	}
}

void cb_trace(CbTable *t, const PointF *c, size_t m, PointF a, PointF b)
{
	memset(t, 0, sizeof *t);
	t->visible = clip_cb(c, m, a, b, &t->u1, &t->u2, t->step, &t->nsteps);
}

/* The tables. */

static const char *edge_name(unsigned edge)
{
	return edge == OUT_TOP ? "top" : edge == OUT_BOTTOM ? "bottom" : edge == OUT_RIGHT ? "right"
	                                                                                     : "left";
}

static const char *const cs_headers[] = {"iter", "p0", "p1", "code0", "code1", "and",
                                         "boundary", "new endpoint", "verdict"};

static bool cs_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const CsTable *t = tr->state;
	const CsStep *s = &t->step[k];
	char code[5];
	cell_int(&cells[0], k + 1);
	cell_point(&cells[1], s->p0);
	cell_point(&cells[2], s->p1);
	clip_outcode_string(s->code0, code);
	cell_text(&cells[3], "%s", code);
	clip_outcode_string(s->code1, code);
	cell_text(&cells[4], "%s", code);
	clip_outcode_string(s->code0 & s->code1, code);
	cell_text(&cells[5], "%s", code);
	if (s->verdict == CS_CONTINUE) {
		char v[40];
		double at = s->edge == OUT_TOP ? t->w.ymax : s->edge == OUT_BOTTOM ? t->w.ymin
		          : s->edge == OUT_RIGHT ? t->w.xmax : t->w.xmin;
		real_text(v, sizeof v, at);
		cell_text(&cells[6], "%s %s = %s", edge_name(s->edge),
		          s->edge & (OUT_TOP | OUT_BOTTOM) ? "y" : "x", v);
		char pt[96];
		point_text(pt, sizeof pt, s->moved);
		cell_text(&cells[7], "%s = %s", s->moved_first ? "p0" : "p1", pt);
	} else {
		cell_text(&cells[6], "-");
		cell_text(&cells[7], "-");
	}
	cell_text(&cells[8], "%s", s->verdict == CS_ACCEPT ? "accept"
	                           : s->verdict == CS_REJECT ? "reject" : "continue");
	return true;
}

static const TraceOps cs_ops = {9, cs_headers, cs_row, free};

static void window_note(Trace *t, ClipRect w)
{
	char a[40], b[40], c[40], d[40];
	real_text(a, sizeof a, w.xmin);
	real_text(b, sizeof b, w.ymin);
	real_text(c, sizeof c, w.xmax);
	real_text(d, sizeof d, w.ymax);
	trace_note(t, "window x %s..%s, y %s..%s (y up, edges inside)", a, c, b, d);
}

/* The title "NAME, a -> b" of a line clipper's table, and its window. */
static void segment_title(Trace *t, const char *name, ClipRect w, PointF a, PointF b)
{
	char pa[96], pb[96];
	point_text(pa, sizeof pa, a);
	point_text(pb, sizeof pb, b);
	snprintf(t->title, sizeof t->title, "%s, %s -> %s", name, pa, pb);
	window_note(t, w);
}

/* The last note: the visible part a -> b, or that nothing is visible. */
static void visible_note(Trace *t, bool visible, PointF a, PointF b)
{
	if (!visible) {
		trace_note(t, "nothing visible");
		return;
	}
	char pa[96], pb[96];
	point_text(pa, sizeof pa, a);
	point_text(pb, sizeof pb, b);
	trace_note(t, "visible: %s -> %s", pa, pb);
}

Trace *trace_cohen_sutherland(ClipRect w, PointF a, PointF b)
{
	CsTable *cs = malloc(sizeof *cs);
	if (!cs)
		return NULL;
	cs_trace(cs, w, a, b);
	Trace *t = trace_new(&cs_ops, cs, cs->nsteps);
	if (!t)
		return NULL;
	segment_title(t, "Cohen-Sutherland", w, a, b);
	trace_note(t, "outcodes TBRL: top y > ymax, bottom y < ymin, right x > xmax, left x < xmin");
	trace_note(t, "an outside endpoint moves to the boundary of its highest set bit");
	visible_note(t, cs->visible, cs->a, cs->b);
	return t;
}

typedef struct {
	LbTable lb;
	PointF a, b;
} LbState;

static const char *const lb_headers[] = {"k", "boundary", "p", "q", "r", "u1", "u2", "note"};
static const char *const lb_names[4] = {"left", "right", "bottom", "top"};

/* A note of a parametric row: [parallel, entering, leaving][kept, rejected]. */
typedef const char *const ParamNotes[3][2];

static ParamNotes lb_notes = {
	{"parallel, inside", "parallel, outside: reject"},
	{"entering: u1 = max(u1, r)", "entering, r > u2: reject"},
	{"leaving: u2 = min(u2, r)", "leaving, r < u1: reject"},
};

/* Cells 2..7 of a Liang-Barsky or Cyrus-Beck row: p, q, r, the parameters after it, the note. */
static void param_cells(TraceCell *cells, const ClipParamStep *s, ParamNotes notes)
{
	cell_real(&cells[2], s->p);
	cell_real(&cells[3], s->q);
	if (s->parallel)
		cell_text(&cells[4], "-");
	else
		cell_real(&cells[4], s->r);
	cell_real(&cells[5], s->u1);
	cell_real(&cells[6], s->u2);
	cell_text(&cells[7], "%s", notes[s->parallel ? 0 : s->p < 0 ? 1 : 2][s->rejected]);
}

static bool lb_row(Trace *tr, int64_t k, TraceCell *cells)
{
	cell_int(&cells[0], k + 1);
	cell_text(&cells[1], "%s", lb_names[k]);
	param_cells(cells, &((const LbState *)tr->state)->lb.step[k], lb_notes);
	return true;
}

static const TraceOps lb_ops = {8, lb_headers, lb_row, free};

Trace *trace_liang_barsky(ClipRect w, PointF a, PointF b)
{
	LbState *st = malloc(sizeof *st);
	if (!st)
		return NULL;
	lb_trace(&st->lb, w, a, b);
	st->a = a;
	st->b = b;
	Trace *t = trace_new(&lb_ops, st, st->lb.nsteps);
	if (!t)
		return NULL;
	segment_title(t, "Liang-Barsky", w, a, b);
	trace_note(t, "p = -dx, dx, -dy, dy; q = x0 - xmin, xmax - x0, y0 - ymin, ymax - y0; r = q/p");
	double dx = b.x - a.x, dy = b.y - a.y;
	visible_note(t, st->lb.visible, (PointF){a.x + st->lb.u1 * dx, a.y + st->lb.u1 * dy},
	             (PointF){a.x + st->lb.u2 * dx, a.y + st->lb.u2 * dy});
	return t;
}

typedef struct {
	ClipShResult r;
	PointF clipper[CLIP_SH_MAX_STAGES];
	size_t m;
	bool rect;     /* the clipper is a window: boundaries named bottom, right, top, left */
	const size_t *order; /* the edges' order (clip_sh_order), or NULL: the clipper's own */
	ShCase *cases; /* room for the largest stage */
} ShState;

static void sh_destroy(void *state)
{
	ShState *s = state;
	clip_sh_free(&s->r);
	free(s->cases);
	free(s);
}

static const char *const sh_headers[] = {"edge", "boundary", "input", "cases", "output"};
static const char *const sh_names[4] = {"bottom y = ymin", "right x = xmax", "top y = ymax",
                                        "left x = xmin"};
static const char *const case_names[4] = {"in-in", "in-out", "out-in", "out-out"};

static bool sh_row(Trace *tr, int64_t k, TraceCell *cells)
{
	ShState *s = tr->state;
	size_t n = s->r.count[k], e = s->r.edge[k];
	cell_int(&cells[0], k + 1);
	if (s->rect) {
		cell_text(&cells[1], "%s", sh_names[e]);
	} else {
		char a[96], b[96];
		point_text(a, sizeof a, s->clipper[e]);
		point_text(b, sizeof b, s->clipper[(e + 1) % s->m]);
		cell_text(&cells[1], "%s -> %s", a, b);
	}
	cell_points(&cells[2], s->r.stage[k], n);
	sh_trace_cases(&s->r, (size_t)k, s->clipper, s->m, s->cases);
	size_t len = 0;
	TraceCell *c = &cells[3];
	c->text[0] = 0;
	for (size_t i = 0; i < n; i++) {
		int w = snprintf(c->text + len, sizeof c->text - len, "%s%s", i ? " " : "",
		                 case_names[s->cases[i]]);
		if (len + (size_t)w + 24 >= sizeof c->text) {
			snprintf(c->text + len, sizeof c->text - len, " ... (%zu in all)", n);
			break;
		}
		len += (size_t)w;
	}
	cell_points(&cells[4], s->r.stage[k + 1], s->r.count[k + 1]);
	return true;
}

static const TraceOps sh_ops = {5, sh_headers, sh_row, sh_destroy};

/*
 * The table of clip_sh_order(poly, clipper c, order); rect: c is a window's
 * corners from corners(), and order names the order of its edges (NULL: none is named).
 */
static Trace *sh_table(const PointF *c, size_t m, const ClipShOrderInfo *order, bool rect,
                       const PointF *poly, size_t n)
{
	ShState *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->rect = rect;
	s->m = m <= CLIP_SH_MAX_STAGES ? m : 0;
	if (s->m)
		memcpy(s->clipper, c, m * sizeof *c);
	/* A clipper of zero area is none (clip_sh refuses it). */
	if (!s->m || !clip_sh_order(poly, n, c, m, order ? order->edge : NULL, &s->r)) {
		clip_sh_free(&s->r);
		free(s);
		return NULL;
	}
	size_t most = 1;
	for (size_t k = 0; k <= s->r.nstages; k++)
		if (s->r.count[k] > most)
			most = s->r.count[k];
	s->cases = malloc(most * sizeof *s->cases);
	if (!s->cases) {
		sh_destroy(s);
		return NULL;
	}
	Trace *t = trace_new(&sh_ops, s, (int64_t)s->r.nstages);
	if (!t)
		return NULL;
	if (order)
		snprintf(t->title, sizeof t->title, "Sutherland-Hodgman (%s), a polygon of %zu vertices",
		         order->names, n);
	else
		snprintf(t->title, sizeof t->title, "Sutherland-Hodgman, a polygon of %zu vertices", n);
	trace_note(t, "edge s -> p: in-in emits p, in-out the crossing, out-in the crossing and p, "
	           "out-out nothing");
	trace_note(t, "result: %zu vertices", s->r.count[s->r.nstages]);
	return t;
}

Trace *trace_sutherland_hodgman_order(ClipRect w, ClipShOrder o, const PointF *poly, size_t n)
{
	PointF c[4];
	corners(w, c);
	Trace *t = sh_table(c, 4, &clip_sh_orders[o], true, poly, n);
	if (t) {
		window_note(t, w);
		trace_note(t, "clip edges in the order %s", clip_sh_orders[o].names);
	}
	return t;
}

Trace *trace_sutherland_hodgman(ClipRect w, const PointF *poly, size_t n)
{
	return trace_sutherland_hodgman_order(w, CLIP_SH_BRTL, poly, n);
}

Trace *trace_sutherland_hodgman_convex(const PointF *c, size_t m, const PointF *poly, size_t n)
{
	Trace *t = sh_table(c, m, NULL, false, poly, n);
	if (t)
		trace_note(t, "clipper: a convex polygon of %zu vertices, its inside on each edge's %s", m,
		           clip_signed_area(c, m) > 0 ? "left" : "right");
	return t;
}

/* Cyrus-Beck: one row per clip edge, Liang-Barsky's columns. */

static const char *const cb_headers[] = {"k", "edge", "p", "q", "r", "t0", "t1", "note"};

typedef struct {
	CbTable cb;
	PointF clipper[CLIP_SH_MAX_STAGES];
	size_t m;
} CbState;

static ParamNotes cb_notes = {
	{"parallel, inside", "parallel, outside: reject"},
	{"entering: t0 = max(t0, r)", "entering, r > t1: reject"},
	{"leaving: t1 = min(t1, r)", "leaving, r < t0: reject"},
};

static bool cb_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const CbState *st = tr->state;
	char a[96], b[96];
	point_text(a, sizeof a, st->clipper[k]);
	point_text(b, sizeof b, st->clipper[(k + 1) % st->m]);
	cell_int(&cells[0], k + 1);
	cell_text(&cells[1], "%s -> %s", a, b);
	param_cells(cells, &st->cb.step[k], cb_notes);
	return true;
}

static const TraceOps cb_ops = {8, cb_headers, cb_row, free};

Trace *trace_cyrus_beck(const PointF *c, size_t m, PointF a, PointF b)
{
	if (m > CLIP_SH_MAX_STAGES)
		return NULL;
	CbState *st = malloc(sizeof *st);
	if (!st)
		return NULL;
	memcpy(st->clipper, c, m * sizeof *c);
	st->m = m;
	cb_trace(&st->cb, c, m, a, b);
	Trace *t = trace_new(&cb_ops, st, (int64_t)st->cb.nsteps);
	if (!t)
		return NULL;
	char pa[96], pb[96];
	point_text(pa, sizeof pa, a);
	point_text(pb, sizeof pb, b);
	snprintf(t->title, sizeof t->title, "Cyrus-Beck, %s -> %s", pa, pb);
	trace_note(t, "clipper: a convex polygon of %zu vertices; n: each edge turned inwards", m);
	trace_note(t, "p = -n . (b - a), q = n . (a - edge start), r = q/p");
	double dx = b.x - a.x, dy = b.y - a.y;
	visible_note(t, st->cb.visible, (PointF){a.x + st->cb.u1 * dx, a.y + st->cb.u1 * dy},
	             (PointF){a.x + st->cb.u2 * dx, a.y + st->cb.u2 * dy});
	return t;
}
