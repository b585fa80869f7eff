#include <stdlib.h>

#include "cglab/line.h"
#include "core/line_segments.h"

/*
 * Steep segments band by band.  A steep line writes one pixel a row, each
 * in a cache line of its own, so lines drawn one after another on a large
 * canvas miss the caches near the core at nearly every store.  Drawn all
 * through one band of LINE_BAND_ROWS rows before the next, the stores of a
 * band stay in those caches.  What that gained, and why the band is as
 * tall as it is, was measured: BENCHMARKS.md.
 */

/*
 * A steep segment's walk, resumable at any row.  It lights line_draw's
 * pixels for a y-major line inside the clip (line.c's fixed_walk, whose
 * comment proves its rounding exact): with the ends ordered so that y
 * increases, n = y1 - y0, m = |x1 - x0| and M = ceil(2^32 m / n), row
 * y0 + i has its pixel at x0 + sx floor((i M + 2^31) / 2^32).  Here the
 * pixel's index in the canvas, y stride + x, is kept in the high 32 bits
 * of one 64-bit word and the fraction of x in the low 32, so that a row is
 * one addition: of stride * 2^32 + M when x increases, the carry out of
 * the fraction being the step in x.  When x decreases the word starts at
 * index * 2^32 + 2^31 - 1 and steps by stride * 2^32 - M: for an integer
 * u >= 0, floor((2^32 - 1 - u) / 2^32) = -floor(u / 2^32), with
 * u = 2^31 + i M.  Every index is a pixel of the canvas, so the unsigned
 * words never wrap (the caller checks that indices fit in 32 bits).
 */
typedef struct {
	uint64_t at;   /* the next pixel's index (high 32 bits) and x fraction */
	uint64_t step; /* one row */
	int y, y1;     /* the next row, and the last */
} SteepWalk;

static bool band_drawn(const Canvas *c, const LineSegment *s)
{
	int adx = abs(s->x1 - s->x0), ady = abs(s->y1 - s->y0);
	return ady > adx && ady + 1 >= 2 * LINE_BAND_ROWS && rect_contains(c->clip, s->x0, s->y0) &&
	       rect_contains(c->clip, s->x1, s->y1);
}

static SteepWalk steep_walk(const Canvas *c, const LineSegment *s)
{
	int x0 = s->x0, y0 = s->y0, x1 = s->x1, y1 = s->y1;
	if (y1 < y0) {
		x0 = s->x1, y0 = s->y1, x1 = s->x0, y1 = s->y0;
	}
	uint64_t n = (uint64_t)(y1 - y0), m = (uint64_t)abs(x1 - x0);
	uint64_t M = ((m << 32) + n - 1) / n;
	uint64_t row = (uint64_t)c->stride << 32;
	uint64_t index = ((uint64_t)y0 * (uint64_t)c->stride + (uint64_t)x0) << 32;
	if (x1 >= x0)
		return (SteepWalk){index + (1ull << 31), row + M, y0, y1};
	return (SteepWalk){index + (1ull << 31) - 1, row - M, y0, y1};
}

/* Lights w's pixels on rows w->y up to end - 1 (or its last row); false when it is done. */
static bool walk_band(uint32_t *px, SteepWalk *w, int band_y, uint32_t color)
{
	const int end = band_y + LINE_BAND_ROWS;
	uint64_t at = w->at;
	const uint64_t step = w->step;
	if (w->y == band_y && w->y1 >= end - 1) {
		/* The whole band: a loop of fixed length, two walkers. */
		enum { HALF = LINE_BAND_ROWS / 2 };
		uint64_t at2 = at + HALF * step;
		for (int k = 0; k < HALF; k++) {
			px[at >> 32] = color;
			px[at2 >> 32] = color;
			at += step;
			at2 += step;
		}
		w->at = at2;
		w->y = end;
		return w->y <= w->y1;
	}
	int stop = w->y1 < end ? w->y1 + 1 : end;
	for (int y = w->y; y < stop; y++) {
		px[at >> 32] = color;
		at += step;
	}
	w->at = at;
	w->y = stop;
	return stop <= w->y1;
}

/*
 * Up to this many walks are drawn together: memory for them is taken once a
 * call (with no more than the segments given), and a batch of them already
 * fills every band of the canvas many times over.
 */
enum { BATCH = 4096 };

typedef struct {
	SteepWalk *walks, *going; /* BATCH each */
	size_t n;                 /* walks gathered */
	size_t *first;            /* per band, then where each band's walks begin */
	int bands;
} Batch;

/*
 * The batch's walks sorted by the band they start in (a counting sort),
 * then the bands top to bottom: each band takes up the walks that start in
 * it and lights its rows of every walk still going.
 */
static void draw_batch(Canvas *c, Batch *b, uint32_t color)
{
	size_t *first = b->first;
	for (int k = 0; k <= b->bands; k++)
		first[k] = 0;
	for (size_t i = 0; i < b->n; i++)
		first[b->walks[i].y / LINE_BAND_ROWS + 1]++;
	for (int k = 0; k < b->bands; k++)
		first[k + 1] += first[k];
	SteepWalk *sorted = b->going; /* sorted here, then going in place of the walks */
	for (size_t i = 0; i < b->n; i++)
		sorted[first[b->walks[i].y / LINE_BAND_ROWS]++] = b->walks[i];
	/* first[k] is now where band k + 1's walks begin. */
	SteepWalk *going = b->walks;
	size_t next = 0, live = 0;
	for (int k = 0; k < b->bands; k++) {
		while (next < first[k])
			going[live++] = sorted[next++];
		for (size_t j = 0; j < live;) {
			if (walk_band(c->pixels, &going[j], k * LINE_BAND_ROWS, color))
				j++;
			else
				going[j] = going[--live];
		}
	}
	b->n = 0;
}

void line_draw_segments(Canvas *c, const LineSegment *segs, size_t n, uint32_t color)
{
	/* The walks index pixels in 32 bits. */
	const bool bands = (uint64_t)(c->height - 1) * (uint64_t)c->stride + (uint64_t)c->width <=
	                   UINT32_MAX;
	Batch b = {.bands = (c->height + LINE_BAND_ROWS - 1) / LINE_BAND_ROWS};
	bool have_memory = false, tried = false;
	for (size_t i = 0; i < n; i++) {
		const LineSegment *s = &segs[i];
		if (bands && band_drawn(c, s)) {
			if (!tried) {
				size_t cap = n < BATCH ? n : BATCH;
				b.walks = malloc(cap * sizeof *b.walks);
				b.going = malloc(cap * sizeof *b.going);
				b.first = malloc(((size_t)b.bands + 1) * sizeof *b.first);
				have_memory = b.walks && b.going && b.first;
				tried = true;
			}
			if (have_memory) {
				b.walks[b.n++] = steep_walk(c, s);
				if (b.n == BATCH)
					draw_batch(c, &b, color);
				continue;
			}
		}
		line_draw(c, s->x0, s->y0, s->x1, s->y1, color);
	}
	if (b.n > 0)
		draw_batch(c, &b, color);
	free(b.walks);
	free(b.going);
	free(b.first);
}
