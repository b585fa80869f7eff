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
static void edge_count(Edge *e, int64_t from, int64_t to, int32_t *cells, int64_t band_y,
                       int64_t x0, int64_t width, int32_t weight)
{
	for (int64_t y = from; y < to; y++) {
		int64_t cell = e->x + (e->e > 0) - x0;
		if (cell < width)
			cells[(y - band_y) * width + (cell < 0 ? 0 : cell)] += weight;
		edge_step(e);
	}
}

/* Lights the inside runs of the band's lines [band_y, band_end) and zeroes their cells. */
static void band_fill(Canvas *c, int32_t *cells, int64_t band_y, int64_t band_end,
                      FillRule rule, uint32_t color)
{
	int64_t x0 = c->clip.x0, width = c->clip.x1 - x0;
	int32_t inside_mask = rule == POLY_EVEN_ODD ? 1 : -1;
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
					canvas_span(c, (int)y, (int)(x0 + start), (int)(x0 + x), color);
			}
		}
		if (inside)
			canvas_span(c, (int)y, (int)(x0 + start), (int)(x0 + width), color);
	}
}

/* Fills by counting (above) the edges of table, sorted by first line; false without memory. */
static bool fill_counted(Canvas *c, Edge **table, size_t nedges, Edge **active, FillRule rule,
                         uint32_t color)
{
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
			int32_t weight = rule == POLY_EVEN_ODD ? 1 : e->winding;
			edge_count(e, imax64(e->y_first, band_y), imin64(e->y_end, band_end), cells,
			           band_y, x0, width, weight);
			if (e->y_end > band_end)
				active[kept++] = e;
		}
		nactive = kept;
		band_fill(c, cells, band_y, imin64(band_end, c->clip.y1), rule, color);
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
static void fill_sorted(Canvas *c, int64_t y, Edge **active, size_t nactive, FillRule rule,
                        uint32_t color)
{
	sort_crossings(active, nactive);
	if (rule == POLY_EVEN_ODD) {
		for (size_t i = 0; i + 1 < nactive; i += 2)
			span(c, y, active[i]->xc, active[i + 1]->xc, color);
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
			span(c, y, start, active[i]->xc, color);
	}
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

	if (count_instead(table, nedges, c->clip) && fill_counted(c, table, nedges, active, rule, color)) {
		free(heap);
		return true;
	}

	size_t nactive = 0, next = 0;
	int64_t y = nedges ? table[0]->y_first : 0;
	while (next < nedges || nactive > 0) {
		if (nactive == 0 && table[next]->y_first > y)
			y = table[next]->y_first;
		while (next < nedges && table[next]->y_first == y)
			active[nactive++] = table[next++];

		fill_sorted(c, y, active, nactive, rule, color);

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
