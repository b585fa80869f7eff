#ifndef CGLAB_CLIP_H
#define CGLAB_CLIP_H

/*
 * Line and polygon clipping, and the window-to-viewport mapping.
 *
 * Geometry is in a plane with y up: a window [xmin, xmax] x [ymin, ymax] is
 * closed (points on its edges are inside).  Outcodes follow the manual's
 * table, one bit per side the point lies beyond:
 *     TOP 1000 (y > ymax)   BOTTOM 0100 (y < ymin)
 *     RIGHT 0010 (x > xmax) LEFT 0001 (x < xmin)
 * A segment is trivially accepted when both codes are 0000 and trivially
 * rejected when they share a bit.
 *
 * Clipping a drawn line must not move its pixels: to draw the visible part
 * of a line, draw the whole line with the canvas clip set to the window
 * (line.h clips the walk exactly); these functions give the geometry:
 * outcodes, intersection points and the clipped segment.
 */

#include <stdbool.h>
#include <stddef.h>

#include "cglab/geom.h"
#include "cglab/xform.h"

typedef struct {
	double xmin, ymin, xmax, ymax;
} ClipRect;

enum {
	OUT_LEFT = 1,
	OUT_RIGHT = 2,
	OUT_BOTTOM = 4,
	OUT_TOP = 8,
};

/* clip_outcode is the 4-bit region code of p. */
unsigned clip_outcode(ClipRect w, PointF p);

/* clip_outcode_string writes the code as four digits, TBRL: "1001". */
void clip_outcode_string(unsigned code, char out[5]);

enum { CLIP_CS_MAX_STEPS = 8 };

/* What Cohen-Sutherland did, step by step, for display. */
typedef struct {
	unsigned code0, code1;            /* the endpoints' original outcodes */
	int steps;                        /* intersections computed */
	PointF point[CLIP_CS_MAX_STEPS];  /* each intersection with a window edge */
	unsigned edge[CLIP_CS_MAX_STEPS]; /* the edge's outcode bit */
	bool trivial_accept, trivial_reject;
} ClipCsTrace;

/*
 * clip_cs clips the segment *a-*b to w by Cohen-Sutherland: while the codes
 * are neither both zero nor share a bit, the endpoint outside moves to its
 * intersection with the edge of its highest set bit (top, bottom, right,
 * left).  Returns whether any part is visible, with *a, *b the visible part;
 * trace (may be NULL) records the steps.  At most four moves happen.
 */
bool clip_cs(ClipRect w, PointF *a, PointF *b, ClipCsTrace *trace);

/*
 * clip_lb clips by Liang-Barsky: p(t) = a + t (b - a), 0 <= t <= 1, is
 * narrowed by the four inequalities; returns visibility and the parameters
 * (*t0, *t1) of the visible part.
 */
bool clip_lb(ClipRect w, PointF a, PointF b, double *t0, double *t1);

/*
 * Sutherland-Hodgman (1974): clips a polygon against each edge of a convex
 * clip polygon in turn.  The output of a concave subject can have edges
 * that run along the clip boundary between its separate pieces ("coincident
 * edges"): the pieces stay joined in one vertex list, its area is still the
 * intersection's area.
 */
enum { CLIP_SH_MAX_STAGES = 64 };

typedef struct {
	size_t nstages;                        /* the clipper's edge count */
	PointF *stage[CLIP_SH_MAX_STAGES + 1]; /* stage[0] the input, stage[k] after k edges */
	size_t count[CLIP_SH_MAX_STAGES + 1];
	size_t edge[CLIP_SH_MAX_STAGES]; /* stage k + 1 is stage k clipped by the clipper's edge[k] */
} ClipShResult;

/*
 * clip_sh_edge keeps the part of in[0..n-1] on the inside of the line a->b
 * (its left side when inside_left, else its right; points on the line are
 * inside), writing at most 2n vertices to out; returns their number.
 */
size_t clip_sh_edge(const PointF *in, size_t n, PointF a, PointF b, bool inside_left, PointF *out);

/*
 * clip_sh clips poly by the convex polygon clipper (either orientation, at
 * most CLIP_SH_MAX_STAGES edges), filling r with every stage.  Returns false
 * if memory runs out or the clipper is degenerate (fewer than 3 vertices,
 * zero area).
 */
bool clip_sh(const PointF *poly, size_t n, const PointF *clipper, size_t m, ClipShResult *r);

/*
 * clip_sh_order is clip_sh with the clipper's edges taken in the order
 * order[0 .. m-1], a permutation of 0 .. m-1 (edge i runs from clipper[i]
 * to clipper[i + 1]); NULL: their own order.  The result's area is the same
 * in every order; its stages, and where its vertex list starts, are not.
 * False also when order is no permutation.
 */
bool clip_sh_order(const PointF *poly, size_t n, const PointF *clipper, size_t m,
                   const size_t *order, ClipShResult *r);

/*
 * The orders in which textbooks clip by a window's four edges, each as the
 * edges of the window's corners anticlockwise from the bottom-left (edge 0
 * the bottom, 1 the right, 2 the top, 3 the left), as clip_sh_rect takes
 * them: round the window anticlockwise from the bottom (cglab's first
 * order), Hearn & Baker's left, right, bottom, top, and round it clockwise
 * from the left (the clipper listed clockwise, as many lab manuals do).
 */
typedef enum { CLIP_SH_BRTL, CLIP_SH_LRBT, CLIP_SH_LTRB, CLIP_SH_ORDERS } ClipShOrder;

typedef struct {
	const char *word;  /* for cglab --trace: "lrbt" */
	const char *names; /* "left, right, bottom, top" */
	size_t edge[4];
} ClipShOrderInfo;

extern const ClipShOrderInfo clip_sh_orders[CLIP_SH_ORDERS];

/* clip_sh_rect clips against a window: four stages, the bottom, right, top and left edges. */
bool clip_sh_rect(const PointF *poly, size_t n, ClipRect w, ClipShResult *r);

/* clip_sh_rect_order clips against a window by its edges in order o. */
bool clip_sh_rect_order(const PointF *poly, size_t n, ClipRect w, ClipShOrder o, ClipShResult *r);

void clip_sh_free(ClipShResult *r);

/*
 * clip_signed_area is a polygon's signed area (positive anticlockwise, y up)
 * by the shoelace formula; clip_sh uses its sign for the clipper's orientation.
 */
double clip_signed_area(const PointF *p, size_t n);

/*
 * Convex clip windows of any shape (clip_convex.c).  A clipper is m >= 3
 * vertices in either orientation; "inside" is the closed region they bound.
 *
 * clip_convex_check tells whether c[0..m-1] can be a clipper: CLIP_CONVEX_OK,
 * or why not, with *where (may be NULL) the vertex at fault (for
 * CLIP_CONVEX_CONCAVE the first vertex whose turn goes the other way).
 * Collinear neighbours are allowed; a zero-area or self-crossing polygon is
 * not (its turns all agree yet it winds more than once).
 */
typedef enum {
	CLIP_CONVEX_OK,
	CLIP_CONVEX_FEW,      /* fewer than 3 vertices */
	CLIP_CONVEX_MANY,     /* more than CLIP_SH_MAX_STAGES */
	CLIP_CONVEX_FLAT,     /* zero area */
	CLIP_CONVEX_CONCAVE,  /* a turn the other way */
	CLIP_CONVEX_CROSSING, /* winds round more than once */
} ClipConvexCheck;

ClipConvexCheck clip_convex_check(const PointF *c, size_t m, size_t *where);

/* clip_convex_contains tells whether p lies in the closed convex clipper c. */
bool clip_convex_contains(const PointF *c, size_t m, PointF p);

/*
 * Cyrus-Beck (1978), the parametric clip of p(t) = a + t (b - a), 0 <= t <= 1,
 * against a convex clipper.  For clip edge k from c[k] to c[k+1] with inward
 * normal n_k, p(t) is inside the edge when n_k . (p(t) - c[k]) >= 0, that is
 *     p t <= q   with   p = -n_k . (b - a),   q = n_k . (a - c[k]),
 * Liang-Barsky's form: p = 0 is parallel (outside if q < 0), p < 0 enters
 * (t0 = max(t0, q/p)), p > 0 leaves (t1 = min(t1, q/p)); rejected as soon as
 * t0 > t1.  On the window's rectangle listed left, right, bottom, top with
 * normals of the edges' lengths, p and q are Liang-Barsky's times the edge
 * length (exactly so for integral coordinates).  n_k is the edge vector
 * turned a quarter towards the inside (its length, the edge's).
 *
 * ClipParamStep is one edge's row; clip_cb fills steps[0..*nsteps-1] (steps
 * may be NULL; room for m) up to the edge that rejected.  Returns visibility
 * and the visible part's parameters.  The clipper must pass clip_convex_check.
 */
typedef struct {
	double p, q, r;         /* r = q / p (0 when p = 0) */
	double u1, u2;          /* t0, t1 after this edge */
	bool parallel, rejected;
} ClipParamStep;

bool clip_cb(const PointF *c, size_t m, PointF a, PointF b, double *t0, double *t1,
             ClipParamStep *steps, size_t *nsteps);

/*
 * clip_sh_exterior is the part of poly outside the convex clipper c, the
 * polygon minus the window, as m pieces: piece k is poly clipped to the
 * outside of edge k and to the inside of edges 0..k-1 (Sutherland-Hodgman
 * stages each), so the pieces do not overlap and with the inside part they
 * make up poly: area(poly) = area(inside) + sum of area(piece k).  piece[k]
 * is a heap array of count[k] vertices (NULL when empty), freed with
 * clip_pieces_free.  Returns false if memory runs out (nothing is kept) or
 * the clipper is degenerate.
 */
bool clip_sh_exterior(const PointF *poly, size_t n, const PointF *c, size_t m, PointF **piece,
                      size_t *count);
void clip_pieces_free(PointF **piece, size_t m);

/*
 * clip_window_to_viewport maps window w onto viewport v (both y up): x and y
 * scale independently, sx = (v.xmax - v.xmin) / (w.xmax - w.xmin), likewise
 * sy, then translate.  Degenerate rectangles give the identity.
 */
Mat3 clip_window_to_viewport(ClipRect w, ClipRect v);

#endif
