/*
 * Stepping the Clipping lab (lab.h's LabSteps): the run is the last item
 * drawn, in lab coordinates.  For a line, under the line clipper in use, a
 * step is one Cohen-Sutherland iteration (an endpoint replaced by its
 * crossing with the boundary of its outcode's highest bit, or the verdict),
 * or one Liang-Barsky or Cyrus-Beck boundary (u1 or u2, t0 or t1, updated);
 * the part still held after k steps is drawn in the current-step colour, the
 * point just found ringed.  For a polygon a step is one Sutherland-Hodgman
 * clip edge: with k steps done the polygon shows stage k, its input clipped
 * by the window's first k edges, and edge k, the next, is marked.  The
 * tables are the core's (trace_clip.h), from the same clippers.
 */

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "cglab/circle.h"
#include "cglab/line.h"
#include "cglab/trace_clip.h"
#include "labs/clipping/clipping.h"
#include "ui/question.h"
#include "ui/theme.h"
#include "ui/zoom.h"

typedef enum { RUN_NONE, RUN_CS, RUN_PARAM, RUN_SH } RunKind;

typedef struct {
	RunKind kind;
	PointF a, b;          /* a line's */
	CsTable cst;          /* RUN_CS */
	const ClipParamStep *par; /* RUN_PARAM: Liang-Barsky's or Cyrus-Beck's rows */
	size_t npar;
	LbTable lbt;
	CbTable cbt;
	const Poly *poly;     /* RUN_SH */
} ClipRun;

static bool clip_run(const Clipping *s, ClipRun *r)
{
	r->kind = RUN_NONE;
	if (s->nitems == 0)
		return false;
	if (s->order[s->nitems - 1] == ITEM_POLY) {
		r->kind = RUN_SH;
		r->poly = &s->polys[s->npolys - 1];
		return true;
	}
	r->a = s->lines[s->nlines - 1].a;
	r->b = s->lines[s->nlines - 1].b;
	switch (clipping_line_clipper(s)) {
	case CLIP_COHEN_SUTHERLAND:
		r->kind = RUN_CS;
		cs_trace(&r->cst, s->win, r->a, r->b);
		break;
	case CLIP_LIANG_BARSKY:
		r->kind = RUN_PARAM;
		lb_trace(&r->lbt, s->win, r->a, r->b);
		r->par = r->lbt.step;
		r->npar = (size_t)r->lbt.nsteps;
		break;
	case CLIP_CYRUS_BECK:
		r->kind = RUN_PARAM;
		cb_trace(&r->cbt, s->win_poly, s->win_n, r->a, r->b);
		r->par = r->cbt.step;
		r->npar = r->cbt.nsteps;
		break;
	}
	return true;
}

static int64_t steps_count(const void *self)
{
	const Clipping *s = self;
	ClipRun r;
	if (!clip_run(s, &r))
		return 0;
	return r.kind == RUN_CS ? r.cst.nsteps : r.kind == RUN_PARAM ? (int64_t)r.npar
	                                                             : (int64_t)s->win_n;
}

/*
 * The segment still held with k steps done, and the point step k - 1 found
 * (false: none, k = 0 or a step that found no point).
 */
static bool held(const ClipRun *r, int64_t k, PointF *p0, PointF *p1, PointF *found)
{
	*p0 = r->a;
	*p1 = r->b;
	if (k <= 0)
		return false;
	if (r->kind == RUN_CS) {
		const CsStep *st = &r->cst.step[k - 1];
		*p0 = st->p0;
		*p1 = st->p1;
		if (st->verdict != CS_CONTINUE)
			return false;
		if (st->moved_first)
			*p0 = st->moved;
		else
			*p1 = st->moved;
		*found = st->moved;
		return true;
	}
	const ClipParamStep *st = &r->par[k - 1];
	double dx = r->b.x - r->a.x, dy = r->b.y - r->a.y;
	*p0 = (PointF){r->a.x + st->u1 * dx, r->a.y + st->u1 * dy};
	*p1 = (PointF){r->a.x + st->u2 * dx, r->a.y + st->u2 * dy};
	if (st->parallel)
		return false;
	*found = st->p < 0 ? *p0 : *p1;
	return true;
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Clipping *s = self;
	ClipRun r;
	bool run = clip_run(s, &r);
	int64_t n = steps_count(s);
	/* A line's picture at its end is the lab's own; a polygon's names its stage. */
	bool done = run && r.kind != RUN_SH && k >= n;
	clipping_draw_world(s, c, !run || done ? -1 : (long)k);
	clipping_draw_viewport(s, c, run && k < n);
	if (!run || r.kind == RUN_SH)
		return;
	PointF p0, p1, found;
	bool any = held(&r, k, &p0, &p1, &found);
	Canvas w;
	canvas_sub(c, (Rect){0, 0, s->world_w, s->height}, &w);
	Point d0 = clipping_dev(s, p0), d1 = clipping_dev(s, p1);
	line_draw(&w, d0.x, d0.y, d1.x, d1.y, THEME_CURRENT);
	if (any) {
		Point q = clipping_dev(s, found);
		circle_draw(&w, q.x, q.y, 4, THEME_CHOSEN);
	}
}

static Trace *steps_trace(const void *self)
{
	const Clipping *s = self;
	ClipRun r;
	if (!clip_run(s, &r))
		return NULL;
	if (r.kind == RUN_SH)
		return s->win_rect ? trace_sutherland_hodgman_order(s->win, (ClipShOrder)s->sh_order,
		                                                    r.poly->v, r.poly->n)
		                   : trace_sutherland_hodgman_convex(s->win_poly, s->win_n, r.poly->v,
		                                                     r.poly->n);
	switch (clipping_line_clipper(s)) {
	case CLIP_COHEN_SUTHERLAND: return trace_cohen_sutherland(s->win, r.a, r.b);
	case CLIP_LIANG_BARSKY: return trace_liang_barsky(s->win, r.a, r.b);
	default: return trace_cyrus_beck(s->win_poly, s->win_n, r.a, r.b);
	}
}

/* A point of lab coordinates exactly on the canvas (pixel centres at integers). */
static PointF exact(const Clipping *s, PointF q)
{
	return (PointF){s->plane.ox + q.x, s->plane.oy - q.y};
}

/* Whether q lies on the window's edge e (up to rounding). */
static bool on_edge(const Clipping *s, size_t e, PointF q)
{
	PointF a = s->win_poly[e], b = s->win_poly[(e + 1) % s->win_n];
	double len = hypot(b.x - a.x, b.y - a.y);
	return fabs((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) <= 1e-9 * (1 + len * len);
}

/* Whether q is one of the window's vertices. */
static bool is_corner(const Clipping *s, PointF q)
{
	for (size_t i = 0; i < s->win_n; i++)
		if (s->win_poly[i].x == q.x && s->win_poly[i].y == q.y)
			return true;
	return false;
}

/* Sutherland-Hodgman's stages of the run's polygon, for 0 <= k <= m; false if clip_sh fails. */
static bool sh_stage(const Clipping *s, const ClipRun *r, int64_t k, ClipShResult *out)
{
	return k >= 0 && (size_t)k <= s->win_n &&
	       clipping_sh(s, r->poly->v, r->poly->n, out);
}

static Point steps_focus(const void *self, int64_t k)
{
	const Clipping *s = self;
	ClipRun r;
	if (!clip_run(s, &r))
		return (Point){0, 0};
	if (r.kind == RUN_SH) {
		ClipShResult sh;
		Point p = clipping_dev(s, r.poly->v[0]);
		if (k > 0 && sh_stage(s, &r, k, &sh)) {
			size_t e = sh.edge[k - 1];
			PointF a = s->win_poly[e], b = s->win_poly[(e + 1) % s->win_n];
			p = clipping_dev(s, (PointF){(a.x + b.x) / 2, (a.y + b.y) / 2});
			/* The first crossing the step made on edge e, else the first of its vertices on e. */
			size_t best = SIZE_MAX;
			for (size_t i = 0; i < sh.count[k]; i++)
				if (on_edge(s, e, sh.stage[k][i]) &&
				    (best == SIZE_MAX || (is_corner(s, sh.stage[k][best]) && !is_corner(s, sh.stage[k][i]))))
					best = i;
			if (best != SIZE_MAX)
				p = clipping_dev(s, sh.stage[k][best]);
			clip_sh_free(&sh);
		}
		return p;
	}
	PointF p0, p1, found;
	return clipping_dev(s, held(&r, k, &p0, &p1, &found) ? found : p0);
}

static void ideal_polygon(const Clipping *s, const ZoomView *v, Canvas *c, const PointF *p,
                          size_t n, uint32_t color)
{
	for (size_t i = 0; i < n; i++)
		zoom_ideal_segment(v, c, exact(s, p[i]), exact(s, p[(i + 1) % n]), color);
}

/*
 * Over the zoom: the window's edges exactly, and the run's ideal geometry:
 * the line and the part held with the point step k - 1 found crossed, or
 * the polygon's stage k with the crossings step k - 1 made marked.
 */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	const Clipping *s = self;
	ClipRun r;
	if (!clip_run(s, &r))
		return;
	ideal_polygon(s, v, c, s->win_poly, s->win_n, THEME_DIM);
	if (r.kind == RUN_SH) {
		ClipShResult sh;
		if (!sh_stage(s, &r, k < 0 ? 0 : k, &sh))
			return;
		size_t st = k < 0 ? 0 : (size_t)k;
		ideal_polygon(s, v, c, sh.stage[st], sh.count[st], THEME_IDEAL);
		if (k > 0) {
			size_t e = sh.edge[k - 1];
			zoom_ideal_segment(v, c, exact(s, s->win_poly[e]),
			                   exact(s, s->win_poly[(e + 1) % s->win_n]), THEME_CURRENT);
			for (size_t i = 0; i < sh.count[st]; i++)
				if (on_edge(s, e, sh.stage[st][i])) {
					Point d = clipping_dev(s, sh.stage[st][i]);
					zoom_mark(v, c, d.x, d.y, ZOOM_CURRENT, THEME_CURRENT);
					zoom_midpoint(v, c, exact(s, sh.stage[st][i]), THEME_MIDPOINT);
				}
		}
		clip_sh_free(&sh);
		return;
	}
	zoom_ideal_segment(v, c, exact(s, r.a), exact(s, r.b), THEME_IDEAL);
	PointF p0, p1, found;
	if (k < 0 || !held(&r, k, &p0, &p1, &found))
		return;
	Point fp = clipping_dev(s, found);
	zoom_mark(v, c, fp.x, fp.y, ZOOM_CURRENT, THEME_CURRENT);
	zoom_ideal_segment(v, c, exact(s, p0), exact(s, p1), THEME_CHOSEN);
	zoom_midpoint(v, c, exact(s, found), THEME_MIDPOINT);
}

/*
 * The questions of step j (question.h), typed: a Cohen-Sutherland
 * iteration's outcodes (four bits, TBRL), its verdict (accept, reject or
 * clip) and, for a clip, the boundary and the new endpoint; a Liang-Barsky
 * (Cyrus-Beck) boundary's u1 and u2 (t0 and t1) after it; a
 * Sutherland-Hodgman clip edge's output list.  The columns are the
 * tables' (trace_clip.c).
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	ClipRun r;
	if (!clip_run(self, &r))
		return false;
	*q = (StepQuestion){0};
	if (r.kind == RUN_SH) {
		question_cell(q, 0, j, 4, 1, "edge s -> p", "the output list after this clip edge");
		return true;
	}
	if (r.kind == RUN_PARAM) {
		bool lb = clipping_line_clipper(self) == CLIP_LIANG_BARSKY;
		const char *rule = lb ? "p = -dx" : "p = -n";
		question_cell(q, 0, j, 5, 1, rule, "%s after this boundary", lb ? "u1" : "t0");
		question_cell(q, 0, j, 6, 1, rule, "%s after this boundary", lb ? "u2" : "t1");
		return true;
	}
	const CsStep *st = &r.cst.step[j];
	const char *codes = "outcodes TBRL", *moves = "an outside endpoint moves";
	question_cell(q, 0, j, 3, 1, codes, "code0, p0's outcode (four bits, TBRL)")->outcode = true;
	question_cell(q, 0, j, 4, 1, codes, "code1, p1's outcode (four bits, TBRL)")->outcode = true;
	QuestionCell *v = question_cell(q, 0, j, -1, 0, codes, "the verdict: accept, reject or clip");
	snprintf(v->text, sizeof v->text, "%s", st->verdict == CS_ACCEPT   ? "accept"
	                                        : st->verdict == CS_REJECT ? "reject" : "clip");
	if (st->verdict == CS_CONTINUE) {
		question_cell(q, 0, j, 6, 1, moves, "the boundary: left, right, bottom or top")->part =
			QUESTION_FIRST_WORD;
		question_cell(q, 0, j, 7, 1, moves, "the new endpoint (x, y)")->part =
			QUESTION_AFTER_EQUALS;
	}
	return true;
}

const LabSteps clipping_steps = {
	.question = steps_question,
	LAB_STEPS("the last item: a line, one Cohen-Sutherland endpoint replacement\n"
	          "or one Liang-Barsky or Cyrus-Beck boundary a step; a polygon, one\n"
	          "Sutherland-Hodgman clip edge a step (n no longer steps it: Right does)"),
};
