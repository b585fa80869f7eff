#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cglab/fill.h"
#include "cglab/fill_order.h"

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

#if defined(__SSE2__)
/* The region's colours, each in the four lanes of a vector. */
typedef struct {
	__m128i old, boundary, color;
} Colours4;

static inline Colours4 colours4(const Region *g)
{
	return (Colours4){_mm_set1_epi32((int)g->old), _mm_set1_epi32((int)g->boundary),
	                  _mm_set1_epi32((int)g->color)};
}

/* Bit k set: pixel k of the four in v is outside the region. */
static inline int outside4(const Colours4 *k, __m128i v, bool boundary_mode)
{
	if (boundary_mode)
		return _mm_movemask_ps(_mm_castsi128_ps(
			_mm_or_si128(_mm_cmpeq_epi32(v, k->boundary), _mm_cmpeq_epi32(v, k->color))));
	return ~_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, k->old))) & 0xf;
}
#endif

/*
 * run_fill recolours the run that starts at x (row[x] is in the region) and
 * returns its end: the first x in (x, end) whose pixel is not in the
 * region, or end.  Reading and writing in one pass: every pixel found in
 * the region is recoloured as it is found (the whole run is filled anyway).
 * With SSE2 it tests and writes four pixels a step, and the last step's
 * k pixels of the run are blended into the four, not written in a loop of
 * k: with runs of two or three pixels (30% noise) that loop's exit was a
 * branch mispredicted about every run (the blend measured 12 percent faster
 * there, and the same on the other shapes).  Once recoloured a pixel is
 * never in the region again, so the test cannot see its own writes.
 */
static inline int run_fill(const Region *g, uint32_t *row, int x, int end, bool boundary_mode)
{
	row[x++] = g->color;
#if defined(__SSE2__)
	const Colours4 k4 = colours4(g);
	const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
	for (; x + 4 <= end; x += 4) {
		__m128i *at = (__m128i *)(void *)(row + x);
		__m128i v = _mm_loadu_si128(at);
		int out = outside4(&k4, v, boundary_mode);
		if (out) {
			int k = __builtin_ctz((unsigned)out);
			__m128i run = _mm_cmplt_epi32(lane, _mm_set1_epi32(k)); /* lanes 0 .. k - 1 */
			_mm_storeu_si128(at, _mm_or_si128(_mm_andnot_si128(run, v), _mm_and_si128(run, k4.color)));
			return x + k;
		}
		_mm_storeu_si128(at, k4.color);
	}
#endif
	while (x < end && (boundary_mode ? row[x] != g->boundary && row[x] != g->color
	                                 : row[x] == g->old))
		row[x++] = g->color;
	return x;
}

static inline bool member_in(const Region *g, uint32_t v, bool boundary_mode)
{
	return boundary_mode ? v != g->boundary && v != g->color : v == g->old;
}

static inline bool inside(Region *g, int x, int y)
{
	uint32_t v = g->c->pixels[(size_t)y * (size_t)g->c->stride + (size_t)x];
	g->reads++;
	return member(g, v);
}

static inline void set(Region *g, int x, int y)
{
	g->c->pixels[(size_t)y * (size_t)g->c->stride + (size_t)x] = g->color;
}

/*
 * Work for the span fill: explore line y over [lo, hi] (inside the clip),
 * reached from the filled run [plo, phi] of line y - dy (the parent).
 */
typedef struct {
	int y, lo, hi, plo, phi, dy;
} Segment;

typedef struct {
	Segment *s;
	size_t n, cap, max;
	bool failed;
} Stack;

/* reserve makes room for k more segments; false (and failed set) when memory runs out. */
static bool reserve(Stack *st, size_t k)
{
	if (st->n + k <= st->cap)
		return true;
	/* Grown by hand, as core's other arrays are (trace_fill.c's frames and
	 * visits, trace_span.c's, check/records.c's plots): core has no grow helper
	 * (ui/grow.h is the labs'), and the arrays differ in type, first size, cap
	 * and what a failure sets. */
	size_t cap = st->cap ? st->cap * 2 : 256;
	while (cap < st->n + k)
		cap *= 2;
	Segment *ns = realloc(st->s, cap * sizeof *ns);
	if (!ns) {
		st->failed = true;
		return false;
	}
	st->s = ns;
	st->cap = cap;
	return true;
}

/* Leak ranges at most this long are tested before they are pushed. */
enum { LEAK_PROBE = 4 };

/*
 * Whether the leak range p0..p1 of line brow may hold a region pixel: true
 * unread when it is longer than LEAK_PROBE (its segment is explored when
 * popped), else whether it does.  With SSE2 the range is read as four
 * pixels at once (where they lie inside the line) and tested without a
 * loop: on 30% noise, whose leaks are mostly a pixel or two, 3 percent
 * faster 4-connected and 7 percent 8-connected; 5 on the checkerboard.
 */
static inline bool leak_in_region(const Region *g, const uint32_t *brow, int p0, int p1,
                                  bool boundary_mode)
{
	if (p1 - p0 >= LEAK_PROBE)
		return true;
#if defined(__SSE2__)
	if (p0 + 4 <= g->c->width) {
		const Colours4 k4 = colours4(g);
		__m128i v = _mm_loadu_si128((const __m128i *)(const void *)(brow + p0));
		return (~outside4(&k4, v, boundary_mode) & ((2 << (p1 - p0)) - 1)) != 0;
	}
#endif
	for (int k = p0; k <= p1; k++)
		if (member_in(g, brow[k], boundary_mode))
			return true;
	return false;
}

/* Parent runs up to this long are first tried as the whole run of the next line. */
enum { SAME_RUN_MAX = 16 };

/* How many lines ahead the general path asks for memory it is about to read. */
enum { PREFETCH_AHEAD = 6 };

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
 *
 * Two savings keep the cost of a short run low: the last run's forward
 * segment is explored next without going through the stack (a corridor or
 * an open area then needs no stack at all), and a leak range of at most
 * LEAK_PROBE pixels is read at once and pushed only when it holds a region
 * pixel.  The order of exploration does not change the result: a pixel is
 * filled when it is first found in a run, and a run is the whole maximal
 * run of region pixels around it.
 */
static inline FillStatus span_fill_mode(Region *g, int x, int y, Connectivity conn,
                                        FillStats *stats, bool boundary_mode)
{
	Rect clip = g->c->clip;
	FillStats local = {0};
	if (!stats)
		stats = &local;
	memset(stats, 0, sizeof *stats);
	if (!rect_contains(clip, x, y) || !inside(g, x, y))
		return FILL_OK;
	const int e = conn == FILL_8 ? 1 : 0;
	uint32_t *const pixels = g->c->pixels;
	const size_t stride = (size_t)g->c->stride;
	Stack st = {0};
	/* The seed's line, as if reached from an empty parent below it. */
	Segment s = {y, x, x, x + 1, x, 1};
	bool have = true;
	size_t filled = 0, reads = 0;
	while (have || st.n > 0) {
		if (!have)
			s = st.s[--st.n];
		have = false;
		uint32_t *row = pixels + (size_t)s.y * stride;
		const int fy = s.y + s.dy, by = s.y - s.dy;
		const bool fwd_ok = fy >= clip.y0 && fy < clip.y1, back_ok = by >= clip.y0 && by < clip.y1;
		if (s.plo <= s.phi && s.phi - s.plo < SAME_RUN_MAX) {
			/*
			 * The line's pixels under the parent run form one maximal run
			 * of their own (the shape of a corridor): fill it and go on.
			 * Its neighbours on the parent's line are the parent run and
			 * the pixels just beyond it, outside the region since the
			 * parent run was maximal, so it has no leaks, whatever range
			 * the segment had; its forward line is explored next.
			 */
			const int a = s.plo, b = s.phi;
			bool same = (a == clip.x0 || !member_in(g, row[a - 1], boundary_mode)) &&
			            (b + 1 == clip.x1 || !member_in(g, row[b + 1], boundary_mode));
			for (int k = a; same && k <= b; k++)
				same = member_in(g, row[k], boundary_mode);
			if (same) {
				for (int k = a; k <= b; k++)
					row[k] = g->color;
				reads += (size_t)(b - a + 3);
				filled += (size_t)(b - a + 1);
				if (fwd_ok) {
					s = (Segment){fy, a - e < clip.x0 ? clip.x0 : a - e,
					              b + e >= clip.x1 ? clip.x1 - 1 : b + e, a, b, s.dy};
					have = true;
				}
				continue;
			}
		}
#if defined(__SSE2__)
		{
			/* Ask for the line PREFETCH_AHEAD lines on, where this
			 * segment's descendants will read (measured: a fifth faster
			 * on 30% noise; the corridors take the path above). */
			int py = s.y + PREFETCH_AHEAD * s.dy;
			if (py >= clip.y0 && py < clip.y1)
				_mm_prefetch((const char *)(const void *)(pixels + (size_t)py * stride + s.lo),
				             _MM_HINT_T0);
		}
#endif
		Segment next;
		bool pending = false;
		int xx = s.lo, from = s.lo;
		while (xx <= s.hi) {
			/* Skip pixels outside the region, then take the run that starts here. */
			while (xx <= s.hi && !member_in(g, row[xx], boundary_mode))
				xx++;
			if (xx > s.hi)
				break;
			int a = xx;
			/* Only a run at the start of the range can reach further left. */
			if (a == s.lo)
				while (a > clip.x0 && member_in(g, row[a - 1], boundary_mode))
					a--;
			int b = run_fill(g, row, xx, clip.x1, boundary_mode) - 1;
			if (a < xx) { /* the part left of the range, found by the backward scan */
				for (int k = a; k < xx; k++)
					row[k] = g->color;
			}
			reads += (size_t)(xx - from) + (size_t)(b - a + 2);
			filled += (size_t)(b - a + 1);
			if (!reserve(&st, 3))
				goto out;
			int lo = a - e < clip.x0 ? clip.x0 : a - e, hi = b + e >= clip.x1 ? clip.x1 - 1 : b + e;
			if (fwd_ok) {
				if (pending)
					st.s[st.n++] = next;
				next = (Segment){fy, lo, hi, a, b, s.dy};
				pending = true;
			}
			if (back_ok) {
				/* The leaks: the run's neighbours on line y - dy beyond the parent. */
				const uint32_t *brow = pixels + (size_t)by * stride;
				int l0 = lo, l1 = s.plo - 1, r0 = s.phi + 1, r1 = hi;
				if (r0 < l0) /* a parent left of the run: the right range starts at lo */
					r0 = l0;
				if (l1 > r1)
					l1 = r1;
				for (int side = 0; side < 2; side++) {
					int p0 = side ? r0 : l0, p1 = side ? r1 : l1;
					if (p0 > p1)
						continue;
					if (leak_in_region(g, brow, p0, p1, boundary_mode))
						st.s[st.n++] = (Segment){by, p0, p1, a, b, -s.dy};
					else
						reads += (size_t)(p1 - p0 + 1);
				}
			}
			xx = b + 2;
			from = xx; /* reads are counted from here on */
		}
		if (xx > s.hi && from <= s.hi)
			reads += (size_t)(s.hi - from + 1);
		if (pending) {
			s = next;
			have = true;
		}
		if (st.n > st.max)
			st.max = st.n;
	}
out:
	g->reads += reads;
	free(st.s);
	stats->pixels = filled;
	stats->reads = g->reads;
	stats->max_depth = st.max;
	return st.failed ? FILL_ERR_NOMEM : FILL_OK;
}

/* The two modes, each with its membership test compiled in. */
static FillStatus span_fill(Region *g, int x, int y, Connectivity conn, FillStats *stats)
{
	return g->boundary_mode ? span_fill_mode(g, x, y, conn, stats, true)
	                        : span_fill_mode(g, x, y, conn, stats, false);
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

/* Neighbour k of a frame is fill_orders[order]'s k-th (fill_order.h). */
static FillStatus teaching_fill(Region *g, int x, int y, Connectivity conn, FillOrder order,
                                FillVisit visit, void *ctx, FillStats *stats)
{
	const int *nb_dx = fill_orders[order].dx, *nb_dy = fill_orders[order].dy;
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
                               FillOrder order, FillVisit visit, void *ctx, FillStats *stats)
{
	Region g;
	return flood_region(c, x, y, color, stats, &g)
	           ? teaching_fill(&g, x, y, conn, order, visit, ctx, stats)
	           : FILL_OK;
}

FillStatus fill_boundary_teaching(Canvas *c, int x, int y, uint32_t color, uint32_t boundary,
                                  Connectivity conn, FillOrder order, FillVisit visit,
                                  void *ctx, FillStats *stats)
{
	Region g = {c, true, 0, boundary, color, 0};
	return teaching_fill(&g, x, y, conn, order, visit, ctx, stats);
}
