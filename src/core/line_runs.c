#include <string.h>

#include "core/line_runs.h"

/*
 * The pixels between two minor steps of an x-major line form one run, the
 * idea of run-slice (line.c's run_slice, derived there): with two_dx = 2n,
 * two_ady = 2m and r the walk's remainder at a run's first pixel, the run
 * is s = ceil((two_dx - r) / two_ady) pixels, and after the first run every
 * run is base = floor(n / m) or base + 1 pixels.  Written for
 * e = r + base * two_ady - two_dx, the next run is base + 1 exactly when
 * e < 0, and the next run's e is e + C, plus two_ady when e < 0, with
 * C = base * two_ady - two_dx: no multiplication or division in the chain
 * from one run to the next, and the sign of e as a mask in place of a
 * branch.
 */
typedef struct {
	uint32_t *p;   /* the run's first pixel */
	int32_t s;     /* its length */
	int32_t e;     /* the next run's decision, as above */
	int32_t count; /* pixels left to light, this run included */
} Walker;

/*
 * The walker at pixel i of the line, from the closed form of the walk
 * (unsigned 32-bit arithmetic: 2 m i + n < 2^31 as m <= n / 2 <= 16383).
 */
static Walker walker_at(uint32_t *p, int n, int m, int base, ptrdiff_t minor_step, int i,
                        int32_t *before)
{
	const uint32_t two_dx = 2u * (uint32_t)n, two_ady = 2u * (uint32_t)m;
	uint32_t num = two_ady * (uint32_t)i + (uint32_t)n;
	uint32_t k = num / two_dx, r = num % two_dx;
	uint32_t s = (two_dx - r + two_ady - 1) / two_ady;
	int32_t r_next = (int32_t)(r + s * two_ady - two_dx);
	*before = (int32_t)(r / two_ady); /* pixels of its run before pixel i (past the first run) */
	return (Walker){p + i + (ptrdiff_t)k * minor_step, (int32_t)s,
	                r_next + base * (int32_t)two_ady - (int32_t)two_dx, n + 1 - i};
}

/*
 * A run of s pixels, width <= s <= 2 width, in stores of a fixed width
 * (1, 2, 4, 8 or 16 pixels): one group of width pixels at its start and
 * one ending at its end, which overlap unless s = 2 width, and never reach
 * past the run.  A fixed-size memcpy is one vector store (8 or 16 bytes) on
 * every compiler this is built with; widths 8 and 16 take two and four such
 * stores a group.  color4 holds the colour four times.
 */
static inline void store_run(uint32_t *p, int32_t s, const uint32_t *color4, int width)
{
	if (width == 1) {
		p[0] = color4[0];
		p[s - 1] = color4[0];
	} else if (width == 2) {
		memcpy(p, color4, 8);
		memcpy(p + s - 2, color4, 8);
	} else if (width == 4) {
		memcpy(p, color4, 16);
		memcpy(p + s - 4, color4, 16);
	} else { /* 8 or 16: that many pixels at each end, four at a time */
		for (int q = 0; q < width; q += 4) {
			memcpy(p + q, color4, 16);
			memcpy(p + s - width + q, color4, 16);
		}
	}
}

/* One run, then the walker moves to the next. */
static inline void next_run(Walker *w, int32_t base, int32_t C, int32_t two_ady,
                            ptrdiff_t minor_step)
{
	w->p += w->s + minor_step;
	w->count -= w->s;
	int32_t longer = -(w->e < 0); /* all ones when the next run is base + 1 */
	w->s = base - longer;
	w->e += C + (longer & two_ady);
}

/*
 * A run of 1 <= s <= 2 width pixels, the line's last: in the widest stores
 * that fit.
 */
static inline void store_last(uint32_t *p, int32_t s, const uint32_t *color4, int width)
{
	if (s >= width)
		store_run(p, s, color4, width);
	else if (s >= width / 2)
		store_run(p, s, color4, width / 2);
	else
		for (int32_t j = 0; j < s; j++)
			p[j] = color4[0];
}

/*
 * Two walkers, from the first pixel and from the middle one, take their
 * runs in turn so that their two chains of work overlap.  Every run after a
 * walker's first is base or base + 1 pixels, at least width, so it takes
 * the fixed-width stores; so do the ends, without a pixel loop:
 * - The line's first run, from pixel 0's remainder n, is ceil(n / 2m)
 *   pixels: from width / 2 to width, half-width stores.
 * - The second walker starts at the middle pixel, inside a run that began
 *   `before` pixels earlier: it writes that whole run, the first walker's
 *   last pixels included.  The run is base or base + 1 pixels, neither the
 *   line's first (at most 16 pixels) nor its last (at most 32), as the
 *   middle is at least 32 pixels from either end (n >= 64).  So the first
 *   walker ends with its last whole run, and writes nothing when what it
 *   has left lies in the second walker's first run (before > 0).
 * - The line's last run, what the second walker has left, is 1 to
 *   base + 1 pixels: store_last.
 */
static inline __attribute__((always_inline)) void
runs(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color, int width)
{
	const uint32_t color4[4] = {color, color, color, color};
	const int32_t two_ady = 2 * m, base = n / m, C = base * two_ady - 2 * n;
	const int half = (n + 1) / 2;
	int32_t unused, before; /* unused: the first run has no run before it */
	Walker a = walker_at(p, n, m, base, minor_step, 0, &unused);
	Walker b = walker_at(p, n, m, base, minor_step, half, &before);
	a.count = half;
	store_run(a.p, a.s, color4, width / 2);
	next_run(&a, base, C, two_ady, minor_step);
	store_run(b.p - before, before + b.s, color4, width);
	next_run(&b, base, C, two_ady, minor_step);
	while (a.count > a.s && b.count > b.s) {
		store_run(a.p, a.s, color4, width);
		next_run(&a, base, C, two_ady, minor_step);
		store_run(b.p, b.s, color4, width);
		next_run(&b, base, C, two_ady, minor_step);
	}
	while (a.count > a.s) {
		store_run(a.p, a.s, color4, width);
		next_run(&a, base, C, two_ady, minor_step);
	}
	if (before == 0)
		store_run(a.p, a.count, color4, width);
	while (b.count > b.s) {
		store_run(b.p, b.s, color4, width);
		next_run(&b, base, C, two_ady, minor_step);
	}
	store_last(b.p, b.count, color4, width);
}

/*
 * The store width for runs of base to base + 1 pixels, a function each
 * (runs inlined into each) so that the width is a constant in its loops:
 * 2 for runs of 2 to 4 pixels, 4 for 4 to 8, 8 for 8 to 16, 16 for 16 to
 * 32.
 */
static void runs2(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	runs(p, n, m, minor_step, color, 2);
}

static void runs4(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	runs(p, n, m, minor_step, color, 4);
}

static void runs8(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	runs(p, n, m, minor_step, color, 8);
}

static void runs16(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	runs(p, n, m, minor_step, color, 16);
}

void line_runs(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	int base = n / m;
	if (base < 4)
		runs2(p, n, m, minor_step, color);
	else if (base < 8)
		runs4(p, n, m, minor_step, color);
	else if (base < 16)
		runs8(p, n, m, minor_step, color);
	else
		runs16(p, n, m, minor_step, color);
}
