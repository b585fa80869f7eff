#include <math.h>
#include <stdlib.h>

#include "cglab/polyfill.h"
#include "core/intmath.h"

/*
 * One non-horizontal edge, stepped down the scan lines.  Between its top
 * (xt, yt) and bottom y, the exact crossing with scan line y is
 *     x(y) = xt + (y - yt) * dx / dy,   dy > 0,
 * kept as xt + q + e/dy with 0 <= e < dy, so ceil(x) = xt + q + (e > 0).
 * One scan line adds dx/dy = dq + dr/dy (0 <= dr < dy): an exact DDA.
 */
typedef struct {
	int64_t y_first, y_end; /* visible scan lines [y_first, y_end) */
	int64_t x;              /* xt + q at the current scan line */
	int64_t e, dq, dr, dy;
	int winding;            /* +1 for an edge going down, -1 going up */
	int64_t xc;             /* ceil(x) at the current scan line */
} Edge;

enum { SMALL_EDGES = 16 };

static int cmp_edge_start(const void *a, const void *b)
{
	const Edge *ea = *(Edge *const *)a, *eb = *(Edge *const *)b;
	return (ea->y_first > eb->y_first) - (ea->y_first < eb->y_first);
}

/* Builds the edge of p -> q if it is visible in [ylo, yhi). */
static bool edge_make(Edge *e, Point p, Point q, int64_t ylo, int64_t yhi)
{
	if (p.y == q.y)
		return false;
	e->winding = q.y > p.y ? 1 : -1;
	if (q.y < p.y) {
		Point t = p; p = q; q = t;
	}
	int64_t dy = (int64_t)q.y - p.y, dx = (int64_t)q.x - p.x;
	e->y_first = imax64(p.y, ylo);
	e->y_end = imin64(q.y, yhi);
	if (e->y_first >= e->y_end)
		return false;
	Wide n = (Wide)(e->y_first - p.y) * dx;
	e->dy = dy;
	e->x = p.x + wide_floor_div(n, dy);
	e->e = wide_mod(n, dy);
	e->dq = floor_div(dx, dy);
	e->dr = dx - e->dq * dy;
	return true;
}

static void edge_step(Edge *e)
{
	e->x += e->dq;
	e->e += e->dr;
	if (e->e >= e->dy) {
		e->e -= e->dy;
		e->x++;
	}
}

static int cmp_crossing(const void *a, const void *b)
{
	const Edge *ea = *(Edge *const *)a, *eb = *(Edge *const *)b;
	return (ea->xc > eb->xc) - (ea->xc < eb->xc);
}

/*
 * Sets every active edge's crossing xc and sorts the edges by it.  From
 * one scan line to the next the order rarely changes, so an insertion sort
 * is about one pass; but where many edges cross each other (a polygon of
 * thousands of random vertices) it is quadratic in the active edges, so
 * after SORT_MOVES moves a crossing the line is sorted by qsort instead:
 * O(A log A) a scan line at worst.  Edges with equal crossings may end in
 * either order: the spans between them are empty, and the winding after
 * the tie is the same, so the pixels are too.
 */
enum { SORT_MOVES = 4 };
static void sort_crossings(Edge **active, size_t nactive)
{
	size_t budget = SORT_MOVES * nactive, moves = 0;
	for (size_t i = 0; i < nactive; i++) {
		Edge *e = active[i];
		e->xc = e->x + (e->e > 0);
		size_t j = i;
		while (j > 0 && active[j - 1]->xc > e->xc && moves < budget) {
			active[j] = active[j - 1];
			j--;
			moves++;
		}
		active[j] = e;
		if (moves >= budget) {
			for (size_t k = i + 1; k < nactive; k++)
				active[k]->xc = active[k]->x + (active[k]->e > 0);
			qsort(active, nactive, sizeof *active, cmp_crossing);
			return;
		}
	}
}

static void span(Canvas *c, int64_t y, int64_t xa, int64_t xb, uint32_t color)
{
	if (xa < c->clip.x0)
		xa = c->clip.x0;
	if (xb > c->clip.x1)
		xb = c->clip.x1;
	if (xa < xb)
		canvas_span(c, (int)y, (int)xa, (int)xb, color);
}

bool poly_fill_contours(Canvas *c, const Point *pts, const size_t *counts,
                        size_t ncontours, FillRule rule, uint32_t color)
{
	size_t total = 0;
	for (size_t k = 0; k < ncontours; k++)
		total += counts[k];
	if (total < 3 || rect_empty(c->clip))
		return true;

	Edge small[SMALL_EDGES];
	Edge *small_active[SMALL_EDGES], *small_table[SMALL_EDGES];
	Edge *edges = small, **active = small_active, **table = small_table;
	void *heap = NULL;
	if (total > SMALL_EDGES) {
		heap = malloc(total * (sizeof(Edge) + 2 * sizeof(Edge *)));
		if (!heap)
			return false;
		edges = heap;
		active = (Edge **)(edges + total);
		table = active + total;
	}

	/* The edge table: visible edges sorted by their first scan line. */
	size_t nedges = 0, first = 0;
	for (size_t k = 0; k < ncontours; first += counts[k], k++)
		for (size_t i = 0; i < counts[k]; i++) {
			Point p = pts[first + i], q = pts[first + (i + 1) % counts[k]];
			if (edge_make(&edges[nedges], p, q, c->clip.y0, c->clip.y1)) {
				table[nedges] = &edges[nedges];
				nedges++;
			}
		}
	qsort(table, nedges, sizeof *table, cmp_edge_start);

	size_t nactive = 0, next = 0;
	int64_t y = nedges ? table[0]->y_first : 0;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > y)
			y = table[next]->y_first;
		while (next < nedges && table[next]->y_first == y)
			active[nactive++] = table[next++];

		sort_crossings(active, nactive);

		if (rule == POLY_EVEN_ODD) {
			for (size_t i = 0; i + 1 < nactive; i += 2)
				span(c, y, active[i]->xc, active[i + 1]->xc, color);
		} else {
			int wind = 0;
			int64_t start = 0;
			for (size_t i = 0; i < nactive; i++) {
				int before = wind;
				wind += active[i]->winding;
				if (before == 0 && wind != 0)
					start = active[i]->xc;
				else if (before != 0 && wind == 0)
					span(c, y, start, active[i]->xc, color);
			}
		}

		/* Next scan line: drop finished edges, step the rest. */
		y++;
		size_t kept = 0;
		for (size_t i = 0; i < nactive; i++)
			if (active[i]->y_end > y) {
				edge_step(active[i]);
				active[kept++] = active[i];
			}
		nactive = kept;
	}
	free(heap);
	return true;
}

bool poly_fill(Canvas *c, const Point *pts, size_t n, FillRule rule, uint32_t color)
{
	return poly_fill_contours(c, pts, &n, 1, rule, color);
}

/*
 * An edge with real end points, for poly_fill_f.  Its active-edge walk
 * below has the same shape as poly_fill's on purpose: that one steps exact
 * rational crossings in integers, this one evaluates each crossing afresh
 * in double precision, and one generic walk over both edge kinds would put
 * an indirect call or a branch on the kind in the innermost loop.
 */
typedef struct {
	double x0, y0, slope; /* top point and dx/dy */
	int64_t y_first, y_end;
	int winding;
	double xc;
} EdgeF;

static int cmp_edgef_start(const void *a, const void *b)
{
	const EdgeF *ea = *(EdgeF *const *)a, *eb = *(EdgeF *const *)b;
	return (ea->y_first > eb->y_first) - (ea->y_first < eb->y_first);
}

/* ceil to int64, saturating far outside the canvas. */
static int64_t ceil_sat(double v)
{
	if (!(v > -4e18))
		return INT64_MIN / 2;
	if (!(v < 4e18))
		return INT64_MAX / 2;
	return (int64_t)ceil(v);
}

bool poly_fill_f(Canvas *c, const PointF *pts, size_t n, FillRule rule, uint32_t color)
{
	if (n < 3 || rect_empty(c->clip))
		return true;
	EdgeF *edges = malloc(n * (sizeof(EdgeF) + 2 * sizeof(EdgeF *)));
	if (!edges)
		return false;
	EdgeF **active = (EdgeF **)(edges + n), **table = active + n;
	size_t nedges = 0;
	for (size_t i = 0; i < n; i++) {
		PointF p = pts[i], q = pts[(i + 1) % n];
		if (!(p.y == p.y) || !(q.y == q.y) || p.y == q.y)
			continue;
		EdgeF *e = &edges[nedges];
		e->winding = q.y > p.y ? 1 : -1;
		if (q.y < p.y) {
			PointF t = p; p = q; q = t;
		}
		/* Scan lines y with p.y <= y < q.y: ceil(p.y) .. ceil(q.y) - 1. */
		e->y_first = imax64(ceil_sat(p.y), c->clip.y0);
		e->y_end = imin64(ceil_sat(q.y), c->clip.y1);
		if (e->y_first >= e->y_end)
			continue;
		e->x0 = p.x;
		e->y0 = p.y;
		e->slope = (q.x - p.x) / (q.y - p.y);
		table[nedges] = e;
		nedges++;
	}
	qsort(table, nedges, sizeof *table, cmp_edgef_start);
	size_t nactive = 0, next = 0;
	int64_t y = nedges ? table[0]->y_first : 0;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > y)
			y = table[next]->y_first;
		while (next < nedges && table[next]->y_first == y)
			active[nactive++] = table[next++];
		for (size_t i = 0; i < nactive; i++) {
			EdgeF *e = active[i];
			e->xc = ceil(e->x0 + ((double)y - e->y0) * e->slope);
			size_t j = i;
			while (j > 0 && active[j - 1]->xc > e->xc) {
				active[j] = active[j - 1];
				j--;
			}
			active[j] = e;
		}
		int wind = 0;
		double start = 0;
		for (size_t i = 0; i < nactive; i++) {
			if (rule == POLY_EVEN_ODD) {
				if (i % 2 == 1)
					span(c, y, ceil_sat(active[i - 1]->xc), ceil_sat(active[i]->xc), color);
				continue;
			}
			int before = wind;
			wind += active[i]->winding;
			if (before == 0 && wind != 0)
				start = active[i]->xc;
			else if (before != 0 && wind == 0)
				span(c, y, ceil_sat(start), ceil_sat(active[i]->xc), color);
		}
		y++;
		size_t kept = 0;
		for (size_t i = 0; i < nactive; i++)
			if (active[i]->y_end > y)
				active[kept++] = active[i];
		nactive = kept;
	}
	free(edges);
	return true;
}
