#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cglab/fill.h"

/*
 * Which pixels belong to the region.  Flood: the seed's old colour.
 * Boundary: neither the boundary nor the fill colour.  Once recoloured a
 * pixel is never inside again, so no pixel is filled twice.
 */
typedef struct {
	Canvas *c;
	bool boundary_mode;
	uint32_t old, boundary, color;
	size_t reads;
} Region;

/* member tells whether a pixel value belongs to the region. */
static inline bool member(const Region *g, uint32_t v)
{
	return g->boundary_mode ? v != g->boundary && v != g->color : v == g->old;
}

/*
 * run_end returns the first x in [x, end) whose pixel is not in the region,
 * or end: the right end of a run.  With SSE2 it tests four pixels a step.
 */
static int run_end(const Region *g, const uint32_t *row, int x, int end)
{
#if defined(__SSE2__)
	const __m128i old = _mm_set1_epi32((int)g->old), bnd = _mm_set1_epi32((int)g->boundary),
	              col = _mm_set1_epi32((int)g->color);
	for (; x + 4 <= end; x += 4) {
		__m128i v = _mm_loadu_si128((const __m128i *)(const void *)(row + x));
		int out; /* bit k set: pixel x + k is outside the region */
		if (g->boundary_mode)
			out = _mm_movemask_ps(_mm_castsi128_ps(
				_mm_or_si128(_mm_cmpeq_epi32(v, bnd), _mm_cmpeq_epi32(v, col))));
		else
			out = ~_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, old))) & 0xf;
		if (out)
			return x + __builtin_ctz((unsigned)out);
	}
#endif
	while (x < end && member(g, row[x]))
		x++;
	return x;
}

static inline bool inside(Region *g, int x, int y)
{
	uint32_t v = g->c->pixels[(size_t)y * (size_t)g->c->stride + (size_t)x];
	g->reads++;
	return g->boundary_mode ? v != g->boundary && v != g->color : v == g->old;
}

static inline void set(Region *g, int x, int y)
{
	g->c->pixels[(size_t)y * (size_t)g->c->stride + (size_t)x] = g->color;
}

/*
 * Work for the span fill: explore line y over [lo, hi], reached from the
 * filled run [plo, phi] of line y - dy (the parent).
 */
typedef struct {
	int y, lo, hi, plo, phi, dy;
} Segment;

typedef struct {
	Segment *s;
	size_t n, cap, max;
	bool failed;
} Stack;

static void push(Stack *st, const Rect *clip, Segment seg)
{
	if (seg.y < clip->y0 || seg.y >= clip->y1 || st->failed)
		return;
	if (seg.lo < clip->x0)
		seg.lo = clip->x0;
	if (seg.hi >= clip->x1)
		seg.hi = clip->x1 - 1;
	if (seg.lo > seg.hi)
		return;
	if (st->n == st->cap) {
		size_t cap = st->cap ? st->cap * 2 : 256;
		Segment *ns = realloc(st->s, cap * sizeof *ns);
		if (!ns) {
			st->failed = true;
			return;
		}
		st->s = ns;
		st->cap = cap;
	}
	st->s[st->n++] = seg;
	if (st->n > st->max)
		st->max = st->n;
}

/*
 * Heckbert's span fill, generalised to 8-connectivity.  Every run [a, b] of
 * region pixels found on line y (reached from parent run [plo, phi] on line
 * y - dy) is filled, then:
 *   - line y + dy is explored over [a - e, b + e] (e = 1 for 8-connectivity,
 *     0 for 4), the run's neighbours there;
 *   - line y - dy is explored over the run's neighbours that the parent does
 *     not cover, [a - e, plo - 1] and [phi + 1, b + e]: the leaks.
 * The parent's own pixels are filled already, so nothing else on line
 * y - dy can belong to the run's neighbourhood, and each pixel is read about
 * once.
 */
static FillStatus span_fill(Region *g, int x, int y, Connectivity conn, FillStats *stats)
{
	Rect clip = g->c->clip;
	FillStats local = {0};
	if (!stats)
		stats = &local;
	memset(stats, 0, sizeof *stats);
	if (!rect_contains(clip, x, y) || !inside(g, x, y))
		return FILL_OK;
	int e = conn == FILL_8 ? 1 : 0;
	Stack st = {0};
	/* The seed's line, as if reached from an empty parent below it. */
	push(&st, &clip, (Segment){y, x, x, x + 1, x, 1});
	size_t filled = 0, reads = 0;
	while (st.n > 0) {
		Segment s = st.s[--st.n];
		const uint32_t *row = g->c->pixels + (size_t)s.y * (size_t)g->c->stride;
		int xx = s.lo;
		while (xx <= s.hi) {
			/* Skip pixels outside the region, then take the run that starts here. */
			while (xx <= s.hi && !member(g, row[xx]))
				xx++;
			reads += (size_t)(xx - s.lo);
			if (xx > s.hi)
				break;
			int a = xx, b = xx;
			/* Only a run at the start of the range can reach further left. */
			if (a == s.lo)
				while (a > clip.x0 && member(g, row[a - 1]))
					a--;
			b = run_end(g, row, b + 1, clip.x1) - 1;
			reads += (size_t)(b - a + 2);
			canvas_span(g->c, s.y, a, b + 1, g->color);
			filled += (size_t)(b - a + 1);
			push(&st, &clip, (Segment){s.y + s.dy, a - e, b + e, a, b, s.dy});
			if (a - e <= s.plo - 1)
				push(&st, &clip, (Segment){s.y - s.dy, a - e, s.plo - 1, a, b, -s.dy});
			if (s.phi + 1 <= b + e)
				push(&st, &clip, (Segment){s.y - s.dy, s.phi + 1, b + e, a, b, -s.dy});
			xx = b + 2;
			s.lo = xx; /* reads are counted from here on */
		}
	}
	g->reads += reads;
	free(st.s);
	stats->pixels = filled;
	stats->reads = g->reads;
	stats->max_depth = st.max;
	return st.failed ? FILL_ERR_NOMEM : FILL_OK;
}

/*
 * The flood region of the seed (x, y): false when there is nothing to fill
 * (a seed outside the clip, or already the fill colour), stats cleared.
 */
static bool flood_region(Canvas *c, int x, int y, uint32_t color, FillStats *stats, Region *g)
{
	if (stats)
		memset(stats, 0, sizeof *stats);
	if (!rect_contains(c->clip, x, y))
		return false;
	*g = (Region){c, false, canvas_get(c, x, y, 0), 0, color, 0};
	return g->old != color;
}

FillStatus fill_flood(Canvas *c, int x, int y, uint32_t color, Connectivity conn,
                      FillStats *stats)
{
	Region g;
	return flood_region(c, x, y, color, stats, &g) ? span_fill(&g, x, y, conn, stats) : FILL_OK;
}

FillStatus fill_boundary(Canvas *c, int x, int y, uint32_t color, uint32_t boundary,
                         Connectivity conn, FillStats *stats)
{
	Region g = {c, true, 0, boundary, color, 0};
	return span_fill(&g, x, y, conn, stats);
}

/* One frame of the textbook recursion: a pixel and the next neighbour to try. */
typedef struct {
	int x, y;
	int next;
} Frame;

/* The textbook order of neighbours: right, left, down, up, then diagonals. */
static const int nb_dx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
static const int nb_dy[8] = {0, 0, 1, -1, 1, 1, -1, -1};

static FillStatus teaching_fill(Region *g, int x, int y, Connectivity conn, FillVisit visit,
                                void *ctx, FillStats *stats)
{
	FillStats local = {0};
	if (!stats)
		stats = &local;
	memset(stats, 0, sizeof *stats);
	Rect clip = g->c->clip;
	if (!rect_contains(clip, x, y) || !inside(g, x, y))
		return FILL_OK;
	size_t cap = 1024, n = 0;
	Frame *f = malloc(cap * sizeof *f);
	if (!f)
		return FILL_ERR_NOMEM;
	/* Entering a frame sets its pixel: fill(x, y) begins with setpixel. */
	set(g, x, y);
	f[n++] = (Frame){x, y, 0};
	stats->pixels = 1;
	stats->max_depth = 1;
	if (visit)
		visit(ctx, x, y, 1);
	FillStatus status = FILL_OK;
	while (n > 0) {
		Frame *top = &f[n - 1];
		if (top->next == (int)conn) {
			n--; /* all neighbours tried: return */
			continue;
		}
		int k = top->next++;
		int nx = top->x + nb_dx[k], ny = top->y + nb_dy[k];
		if (!rect_contains(clip, nx, ny) || !inside(g, nx, ny))
			continue;
		if (n == cap) {
			Frame *nf = realloc(f, cap * 2 * sizeof *nf);
			if (!nf) {
				status = FILL_ERR_NOMEM;
				break;
			}
			f = nf;
			cap *= 2;
		}
		set(g, nx, ny);
		f[n++] = (Frame){nx, ny, 0};
		stats->pixels++;
		if (n > stats->max_depth)
			stats->max_depth = n;
		if (visit)
			visit(ctx, nx, ny, n);
	}
	free(f);
	stats->reads = g->reads;
	return status;
}

FillStatus fill_flood_teaching(Canvas *c, int x, int y, uint32_t color, Connectivity conn,
                               FillVisit visit, void *ctx, FillStats *stats)
{
	Region g;
	return flood_region(c, x, y, color, stats, &g)
	           ? teaching_fill(&g, x, y, conn, visit, ctx, stats)
	           : FILL_OK;
}

FillStatus fill_boundary_teaching(Canvas *c, int x, int y, uint32_t color, uint32_t boundary,
                                  Connectivity conn, FillVisit visit, void *ctx,
                                  FillStats *stats)
{
	Region g = {c, true, 0, boundary, color, 0};
	return teaching_fill(&g, x, y, conn, visit, ctx, stats);
}
