#include <math.h>
#include <stdlib.h>

#include "cglab/polyfill.h"
#include "core/intmath.h"

/*
 * One non-horizontal edge, stepped down the scan lines.  A polygon's edges
 * are all of one kind, which the fill's walk below is told once (Walk):
 *
 *   exact (poly_fill, integer vertices): between its top (xt, yt) and
 *   bottom y, the exact crossing with scan line y is
 *       x(y) = xt + (y - yt) * dx / dy,   dy > 0,
 *   kept as xt + q + e/dy with 0 <= e < dy, so ceil(x) = xt + q + (e > 0).
 *   One scan line adds dx/dy = dq + dr/dy (0 <= dr < dy): an exact DDA.
 *
 *   real (poly_fill_f, real vertices): the crossing is evaluated afresh on
 *   every line in double precision, x0 + (y - y0) * slope, and its ceil
 *   saturated far outside the canvas (ceil_sat).
 *
 * Either way a line's crossing becomes the integer xc, and from there the
 * walk (sorting or counting) is one for both.  Its test of the kind is the
 * same on every edge of a polygon, a branch predicted right every time.
 */
typedef struct {
	int64_t y_first, y_end; /* visible scan lines [y_first, y_end) */
	int64_t xc;             /* ceil of the crossing with the current scan line */
	int winding;            /* +1 for an edge going down, -1 going up */
	union {
		struct {
			int64_t x; /* xt + q at the current scan line */
			int64_t e, dq, dr, dy;
		} exact;
		struct {
			double x0, y0, slope; /* the top point and dx/dy */
		} real;
	} u;
} Edge;

/* How a fill walks its edges: where, by which rule, in which colour, and their kind. */
typedef struct {
	Canvas *c;
	FillRule rule;
	uint32_t color;
	bool real;
} Walk;

enum { SMALL_EDGES = 16 };

static int cmp_edge_start(const void *a, const void *b)
{
	const Edge *ea = *(Edge *const *)a, *eb = *(Edge *const *)b;
	return (ea->y_first > eb->y_first) - (ea->y_first < eb->y_first);
}

/* Builds the exact edge of p -> q if it is visible in [ylo, yhi). */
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
	e->u.exact.dy = dy;
	e->u.exact.x = p.x + wide_floor_div(n, dy);
	e->u.exact.e = wide_mod(n, dy);
	e->u.exact.dq = floor_div(dx, dy);
	e->u.exact.dr = dx - e->u.exact.dq * dy;
	return true;
}

/* ceil to int64, saturating far outside the canvas (NaN: far left). */
static int64_t ceil_sat(double v)
{
	if (!(v > -4e18))
		return INT64_MIN / 2;
	if (!(v < 4e18))
		return INT64_MAX / 2;
	return (int64_t)ceil(v);
}

/* Builds the real edge of p -> q if it is visible in [ylo, yhi) (NaN ends never are). */
static bool edge_make_f(Edge *e, PointF p, PointF q, int64_t ylo, int64_t yhi)
{
	if (!(p.y == p.y) || !(q.y == q.y) || p.y == q.y)
		return false;
	e->winding = q.y > p.y ? 1 : -1;
	if (q.y < p.y) {
		PointF t = p; p = q; q = t;
	}
	/* Scan lines y with p.y <= y < q.y: ceil(p.y) .. ceil(q.y) - 1. */
	e->y_first = imax64(ceil_sat(p.y), ylo);
	e->y_end = imin64(ceil_sat(q.y), yhi);
	if (e->y_first >= e->y_end)
		return false;
	e->u.real.x0 = p.x;
	e->u.real.y0 = p.y;
	e->u.real.slope = (q.x - p.x) / (q.y - p.y);
	return true;
}

/* The ceil of e's crossing with scan line y, where e has been stepped to (edge_next). */
static inline int64_t edge_crossing(const Walk *w, const Edge *e, int64_t y)
{
	if (w->real)
		return ceil_sat(e->u.real.x0 + ((double)y - e->u.real.y0) * e->u.real.slope);
	return e->u.exact.x + (e->u.exact.e > 0);
}

/* Steps e to the next scan line (a real edge needs nothing: its crossing is evaluated). */
static inline void edge_next(const Walk *w, Edge *e)
{
	if (w->real)
		return;
	e->u.exact.x += e->u.exact.dq;
	e->u.exact.e += e->u.exact.dr;
	if (e->u.exact.e >= e->u.exact.dy) {
		e->u.exact.e -= e->u.exact.dy;
		e->u.exact.x++;
	}
}

static int cmp_crossing(const void *a, const void *b)
{
	const Edge *ea = *(Edge *const *)a, *eb = *(Edge *const *)b;
	return (ea->xc > eb->xc) - (ea->xc < eb->xc);
}

/*
 * Sets every active edge's crossing xc with line y and sorts the edges by
 * it.  From one scan line to the next the order rarely changes, so an
 * insertion sort is about one pass; but where many edges cross each other
 * (a polygon of thousands of random vertices) it is quadratic in the
 * active edges, so after SORT_MOVES moves a crossing the line is sorted by
 * qsort instead: O(A log A) a scan line at worst.  Edges with equal
 * crossings may end in either order: the spans between them are empty,
 * and the winding after the tie is the same, so the pixels are too.
 */
enum { SORT_MOVES = 4 };
static void sort_crossings(const Walk *w, int64_t y, Edge **active, size_t nactive)
{
	size_t budget = SORT_MOVES * nactive, moves = 0;
	for (size_t i = 0; i < nactive; i++) {
		Edge *e = active[i];
		e->xc = edge_crossing(w, e, y);
		size_t j = i;
		while (j > 0 && active[j - 1]->xc > e->xc && moves < budget) {
			active[j] = active[j - 1];
			j--;
			moves++;
		}
		active[j] = e;
		if (moves >= budget) {
			for (size_t k = i + 1; k < nactive; k++)
				active[k]->xc = edge_crossing(w, active[k], y);
			qsort(active, nactive, sizeof *active, cmp_crossing);
			return;
		}
	}
}

/*
 * A polygon whose crossings are many for its area is filled by counting
 * instead of sorting them.  Each crossing adds its winding (even-odd: 1) to
 * the cell of its pixel, cell ceil(x) - clip.x0 of its scan line, where a
 * crossing left of the clip counts at its first pixel and one at or right
 * of its end nowhere.  Pixel x is inside where the sum of its line's cells
 * up to x is odd (even-odd) or not zero (non-zero): the sorted walk's
 * pixels exactly, since its span [a, b) holds x where a <= x < b, ties
 * included.  So the work is O(C + H W) for C crossings on H lines W pixels
 * wide, with no sort: a polygon of a million vertices has C near 10^8,
 * hundreds of thousands of crossings a line, which even sorted once a line
 * cost seconds.  Below one crossing in COUNT_RATIO pixels the sort (about
 * one pass for a polygon's usual few coherent edges) costs less than the
 * cells' pass.
 *
 * The lines are counted in bands of BAND_CELLS cells, and each edge walks
 * all its lines in a band at once: its state stays in registers and the
 * band's cells in the cache, where stepping every edge a line at a time
 * fetched every edge's state from memory once a line.
 */
enum { COUNT_RATIO = 8, BAND_CELLS = 1 << 16 };

static bool count_instead(Edge *const *table, size_t nedges, Rect clip)
{
	if (nedges == 0 || nedges > INT32_MAX)
		return false; /* a cell's sum must fit in int32_t */
	uint64_t crossings = 0;
	int64_t top = table[0]->y_first, bottom = top;
	for (size_t i = 0; i < nedges; i++) {
		crossings += (uint64_t)(table[i]->y_end - table[i]->y_first);
		bottom = imax64(bottom, table[i]->y_end);
	}
	return crossings * COUNT_RATIO > (uint64_t)(bottom - top) * (uint64_t)(clip.x1 - clip.x0);
}

/* Walks edge e down the lines [from, to) of the band at band_y, adding its crossings. */
static void edge_count(const Walk *w, Edge *e, int64_t from, int64_t to, int32_t *cells,
                       int64_t band_y, int64_t x0, int64_t width, int32_t weight)
{
	/* Stepped in a copy, which stays in registers across the stores to the cells. */
	Edge s = *e;
	for (int64_t y = from; y < to; y++) {
		int64_t cell = edge_crossing(w, &s, y) - x0;
		if (cell < width)
			cells[(y - band_y) * width + (cell < 0 ? 0 : cell)] += weight;
		edge_next(w, &s);
	}
	*e = s;
}

/* Lights the inside runs of the band's lines [band_y, band_end) and zeroes their cells. */
static void band_fill(const Walk *w, int32_t *cells, int64_t band_y, int64_t band_end)
{
	Canvas *c = w->c;
	int64_t x0 = c->clip.x0, width = c->clip.x1 - x0;
	int32_t inside_mask = w->rule == POLY_EVEN_ODD ? 1 : -1;
	for (int64_t y = band_y; y < band_end; y++) {
		int32_t *row = cells + (y - band_y) * width, sum = 0;
		int64_t start = 0;
		bool inside = false;
		for (int64_t x = 0; x < width; x++) {
			sum += row[x];
			row[x] = 0;
			if (((sum & inside_mask) != 0) != inside) {
				inside = !inside;
				if (inside)
					start = x;
				else
					canvas_span(c, (int)y, (int)(x0 + start), (int)(x0 + x), w->color);
			}
		}
		if (inside)
			canvas_span(c, (int)y, (int)(x0 + start), (int)(x0 + width), w->color);
	}
}

/* Fills by counting (above) the edges of table, sorted by first line; false without memory. */
static bool fill_counted(const Walk *w, Edge **table, size_t nedges, Edge **active)
{
	const Canvas *c = w->c;
	int64_t x0 = c->clip.x0, width = c->clip.x1 - x0;
	int64_t band = imax64(1, BAND_CELLS / width);
	int32_t *cells = calloc((size_t)(band * width), sizeof *cells);
	if (!cells)
		return false;
	size_t nactive = 0, next = 0;
	int64_t band_y = table[0]->y_first;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > band_y)
			band_y = table[next]->y_first;
		int64_t band_end = band_y + band;
		while (next < nedges && table[next]->y_first < band_end)
			active[nactive++] = table[next++];
		size_t kept = 0;
		for (size_t i = 0; i < nactive; i++) {
			Edge *e = active[i];
			int32_t weight = w->rule == POLY_EVEN_ODD ? 1 : e->winding;
			edge_count(w, e, imax64(e->y_first, band_y), imin64(e->y_end, band_end), cells,
			           band_y, x0, width, weight);
			if (e->y_end > band_end)
				active[kept++] = e;
		}
		nactive = kept;
		band_fill(w, cells, band_y, imin64(band_end, c->clip.y1));
		band_y = band_end;
	}
	free(cells);
	return true;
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

/* Fills scan line y by sorting the crossings and walking them in order. */
static void fill_sorted(const Walk *w, int64_t y, Edge **active, size_t nactive)
{
	sort_crossings(w, y, active, nactive);
	if (w->rule == POLY_EVEN_ODD) {
		for (size_t i = 0; i + 1 < nactive; i += 2)
			span(w->c, y, active[i]->xc, active[i + 1]->xc, w->color);
		return;
	}
	int wind = 0;
	int64_t start = 0;
	for (size_t i = 0; i < nactive; i++) {
		int before = wind;
		wind += active[i]->winding;
		if (before == 0 && wind != 0)
			start = active[i]->xc;
		else if (before != 0 && wind == 0)
			span(w->c, y, start, active[i]->xc, w->color);
	}
}

/*
 * The fill of both kinds: table holds the nedges visible edges (in any
 * order), active room for as many.  The edge table is sorted by first
 * scan line; then the crossings are counted (count_instead) or, line by
 * line, the active edges' crossings sorted and walked.
 */
static void fill_edges(const Walk *w, Edge **table, size_t nedges, Edge **active)
{
	qsort(table, nedges, sizeof *table, cmp_edge_start);
	if (count_instead(table, nedges, w->c->clip) && fill_counted(w, table, nedges, active))
		return;
	size_t nactive = 0, next = 0;
	int64_t y = nedges ? table[0]->y_first : 0;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > y)
			y = table[next]->y_first;
		while (next < nedges && table[next]->y_first == y)
			active[nactive++] = table[next++];

		fill_sorted(w, y, active, nactive);

		/* Next scan line: drop finished edges, step the rest. */
		y++;
		size_t kept = 0;
		for (size_t i = 0; i < nactive; i++)
			if (active[i]->y_end > y) {
				edge_next(w, active[i]);
				active[kept++] = active[i];
			}
		nactive = kept;
	}
}

/*
 * Room for n edges and two lists of them (the table and the active list):
 * on the stack for a few, else one allocation (*heap, to be freed); false
 * without memory.
 */
typedef struct {
	Edge small[SMALL_EDGES];
	Edge *small_active[SMALL_EDGES], *small_table[SMALL_EDGES];
	Edge *edges, **active, **table;
	void *heap;
} EdgeRoom;

static bool edge_room(EdgeRoom *r, size_t n)
{
	r->edges = r->small;
	r->active = r->small_active;
	r->table = r->small_table;
	r->heap = NULL;
	if (n <= SMALL_EDGES)
		return true;
	if (n > SIZE_MAX / (sizeof(Edge) + 2 * sizeof(Edge *)))
		return false;
	r->heap = malloc(n * (sizeof(Edge) + 2 * sizeof(Edge *)));
	if (!r->heap)
		return false;
	r->edges = r->heap;
	r->active = (Edge **)(r->edges + n);
	r->table = r->active + n;
	return true;
}

bool poly_fill_contours(Canvas *c, const Point *pts, const size_t *counts,
                        size_t ncontours, FillRule rule, uint32_t color)
{
	size_t total = 0;
	for (size_t k = 0; k < ncontours; k++)
		total += counts[k];
	if (total < 3 || rect_empty(c->clip))
		return true;
	EdgeRoom r;
	if (!edge_room(&r, total))
		return false;
	size_t nedges = 0, first = 0;
	for (size_t k = 0; k < ncontours; first += counts[k], k++)
		for (size_t i = 0; i < counts[k]; i++) {
			Point p = pts[first + i], q = pts[first + (i + 1) % counts[k]];
			if (edge_make(&r.edges[nedges], p, q, c->clip.y0, c->clip.y1)) {
				r.table[nedges] = &r.edges[nedges];
				nedges++;
			}
		}
	fill_edges(&(Walk){c, rule, color, false}, r.table, nedges, r.active);
	free(r.heap);
	return true;
}

bool poly_fill(Canvas *c, const Point *pts, size_t n, FillRule rule, uint32_t color)
{
	return poly_fill_contours(c, pts, &n, 1, rule, color);
}

bool poly_fill_f(Canvas *c, const PointF *pts, size_t n, FillRule rule, uint32_t color)
{
	if (n < 3 || rect_empty(c->clip))
		return true;
	EdgeRoom r;
	if (!edge_room(&r, n))
		return false;
	size_t nedges = 0;
	for (size_t i = 0; i < n; i++)
		if (edge_make_f(&r.edges[nedges], pts[i], pts[(i + 1) % n], c->clip.y0, c->clip.y1)) {
			r.table[nedges] = &r.edges[nedges];
			nedges++;
		}
	fill_edges(&(Walk){c, rule, color, true}, r.table, nedges, r.active);
	free(r.heap);
	return true;
}
