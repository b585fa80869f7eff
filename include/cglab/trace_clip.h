#ifndef CGLAB_TRACE_CLIP_H
#define CGLAB_TRACE_CLIP_H

/*
 * Step recorders of the clippers (clip.h), rows in the textbook's terms.
 *
 * Cohen-Sutherland: one row per iteration of clip_cs's loop, built from
 * the ClipCsTrace that clip_cs itself records: the two endpoints, their
 * outcodes (TBRL), the AND of the codes, and the verdict: accept (both
 * 0000), reject (AND not 0000), or continue, with the boundary chosen (the
 * outside endpoint's highest set bit: top, bottom, right, left) and the new
 * endpoint on it.
 *
 * Liang-Barsky: with dx = x1 - x0, dy = y1 - y0, one row per boundary in
 * clip_lb's order, left, right, bottom, top:
 *     p = -dx, dx, -dy, dy;   q = x0 - xmin, xmax - x0, y0 - ymin, ymax - y0;
 *     p = 0: parallel, rejected if q < 0;   else r = q / p:
 *     p < 0 (entering): u1 = max(u1, r);    p > 0 (leaving): u2 = min(u2, r);
 *     rejected as soon as u1 > u2,
 * from u1 = 0, u2 = 1.  Visible: (x0 + u1 dx, y0 + u1 dy) .. (x0 + u2 dx, y0 + u2 dy).
 *
 * Sutherland-Hodgman: one row per clip boundary in the order clipped
 * (clip_sh_rect's bottom, right, top, left unless another of clip.h's
 * orders is chosen): the input vertex list (clip_sh_rect's stage
 * k), each polygon edge's case, s -> p from the last vertex round to the
 * first: in-in (emit p), in-out (emit the crossing), out-in (emit the
 * crossing and p), out-out (nothing), and the output list (stage k + 1).
 * Points on a boundary are inside.  Against a convex clipper (clip_sh) the
 * same, one row per clip edge in the clipper's order.
 *
 * Cyrus-Beck: Liang-Barsky's rows for any convex clipper, one per edge
 * (clip.h's clip_cb derives p and q).
 */

#include <stdbool.h>
#include <stddef.h>

#include "cglab/clip.h"
#include "cglab/trace.h"

typedef enum {
	CS_CONTINUE,
	CS_ACCEPT,
	CS_REJECT,
} CsVerdict;

typedef struct {
	PointF p0, p1;          /* the endpoints as this iteration starts */
	unsigned code0, code1;
	CsVerdict verdict;
	unsigned edge;          /* CS_CONTINUE: the boundary's outcode bit */
	bool moved_first;       /* CS_CONTINUE: p0 (else p1) moves ... */
	PointF moved;           /* ... to this point on the boundary */
} CsStep;

typedef struct {
	ClipRect w;
	bool visible;           /* clip_cs's answer */
	PointF a, b;            /* its visible segment */
	int nsteps;
	CsStep step[CLIP_CS_MAX_STEPS + 1];
} CsTable;

/* cs_trace runs clip_cs on a-b and lays out its iterations. */
void cs_trace(CsTable *t, ClipRect w, PointF a, PointF b);

/* One boundary's row: p, q, r = q / p (0 when p = 0), u1 and u2 after it (clip.h). */
typedef ClipParamStep LbStep;

typedef struct {
	bool visible;
	double u1, u2;
	int nsteps;             /* 1..4: rows up to the boundary that rejected */
	LbStep step[4];
} LbTable;

void lb_trace(LbTable *t, ClipRect w, PointF a, PointF b);

/* The case of a polygon edge s -> p against one boundary. */
typedef enum {
	SH_IN_IN,
	SH_IN_OUT,
	SH_OUT_IN,
	SH_OUT_OUT,
} ShCase;

/*
 * sh_trace_cases writes the case of each edge (in[i-1] -> in[i], i = 0..n-1)
 * of stage k of r = clip_sh_order(..., c, m, ...) (clipped by c's edge
 * r->edge[k]) into cases;
 * n = r->count[k].  For a window, c is its corners anticlockwise from the
 * bottom-left, as clip_sh_rect takes them.
 */
void sh_trace_cases(const ClipShResult *r, size_t k, const PointF *c, size_t m, ShCase *cases);

/* Cyrus-Beck (clip_cb): one row per clip edge, up to the one that rejected. */
typedef struct {
	bool visible;
	double u1, u2;          /* t0, t1 */
	size_t nsteps;
	ClipParamStep step[CLIP_SH_MAX_STAGES];
} CbTable;

void cb_trace(CbTable *t, const PointF *c, size_t m, PointF a, PointF b);

/*
 * The tables: one row per iteration, boundary, and boundary.
 * trace_sutherland_hodgman also returns NULL for a window of zero area.
 */
Trace *trace_cohen_sutherland(ClipRect w, PointF a, PointF b);
Trace *trace_liang_barsky(ClipRect w, PointF a, PointF b);
Trace *trace_sutherland_hodgman(ClipRect w, const PointF *poly, size_t n);
/* The same with the window's edges in order o (clip_sh_rect_order), named in the title and a note. */
Trace *trace_sutherland_hodgman_order(ClipRect w, ClipShOrder o, const PointF *poly, size_t n);

/*
 * The same two against a convex clipper c[0..m-1] (clip_convex_check):
 * Cyrus-Beck's rows are Liang-Barsky's columns with t0, t1 for u1, u2 and
 * the edge for the boundary; Sutherland-Hodgman's name each clip edge by its
 * end points.  NULL also for a degenerate clipper.
 */
Trace *trace_cyrus_beck(const PointF *c, size_t m, PointF a, PointF b);
Trace *trace_sutherland_hodgman_convex(const PointF *c, size_t m, const PointF *poly, size_t n);

#endif
