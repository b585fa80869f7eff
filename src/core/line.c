#include <math.h>
#include <stdlib.h>

#include "cglab/clip.h"
#include "cglab/line.h"
#include "cglab/line_dda_acc.h"
#include "cglab/polyfill.h"
#include "core/intmath.h"
#include "core/line_runs.h"

/*
 * The walk, derived once for an x-major line; a y-major line is the same
 * walk with the axes exchanged.
 *
 * After ordering, x0 <= x1, dx = x1 - x0 >= ady = |y1 - y0|, sy = sign(y1 - y0).
 * At step i (x = x0 + i) the exact minor offset is i*ady/dx; rounding it to
 * nearest with ties up gives
 *     k(i) = floor((2*ady*i + dx) / (2*dx)),   pixel (x0 + i, y0 + sy*k(i)).
 * Writing 2*ady*i + dx = k*2dx + r with 0 <= r < 2dx, one step adds 2*ady to
 * the numerator: r += 2ady, and since 2ady <= 2dx at most one carry into k.
 * This is Bresenham's decision variable, offset so that it stays positive.
 *
 * Clipping in closed form: k(i) >= kmin  <=>  i >= ceil((2dx*kmin - dx) / 2ady)
 *                          k(i) <= kmax  <=>  i <= ceil((2dx*(kmax+1) - dx) / 2ady) - 1
 * (for ady > 0), with [kmin, kmax] the minor offsets that land in the clip.
 */
typedef struct {
	int64_t i0, i1;   /* visible step range, inclusive; empty if i0 > i1 */
	int64_t k, r;     /* minor offset and remainder at i0 */
	int64_t two_dx, two_ady;
	int sy;
	int64_t major0, minor0;
	int64_t n;     /* the major length */
	bool swapped;  /* the endpoints were exchanged to make the major axis increase */
} Walk;

/* Sets up the walk of a line whose major axis is "a" and minor axis "b". */
static bool walk_init(Walk *w, int64_t a0, int64_t b0, int64_t a1, int64_t b1,
                      int64_t amin, int64_t amax, int64_t bmin, int64_t bmax)
{
	w->swapped = a1 < a0;
	if (w->swapped) {
		int64_t t = a0; a0 = a1; a1 = t;
		t = b0; b0 = b1; b1 = t;
	}
	int64_t dx = a1 - a0, dy = b1 - b0;
	int64_t ady = dy < 0 ? -dy : dy;
	w->sy = dy < 0 ? -1 : 1;
	w->two_dx = 2 * dx;
	w->two_ady = 2 * ady;
	w->major0 = a0;
	w->minor0 = b0;
	w->n = dx;

	int64_t ilo = imax64(0, amin - a0), ihi = imin64(dx, amax - a0);
	int64_t kmin, kmax;
	if (w->sy > 0)
		kmin = bmin - b0, kmax = bmax - b0;
	else
		kmin = b0 - bmax, kmax = b0 - bmin;
	if (kmax < 0 || ilo > ihi)
		return false;
	if (dx == 0) {
		/* A single point. */
		if (kmin > 0)
			return false;
		w->i0 = w->i1 = 0;
		w->k = 0;
		w->r = 0;
		return true;
	}
	if (ady == 0) {
		if (kmin > 0)
			return false;
	} else {
		/* k(i) runs from 0 to ady: a bound beyond ady cuts nothing, and
		 * within it each quotient lies in [0, dx] (so fits int64_t, where
		 * kmax + 1 up to 2^32 over 2ady = 2 would not). */
		if (kmin > ady)
			return false;
		if (kmin > 0)
			ilo = imax64(ilo, wide_ceil_div((Wide)w->two_dx * kmin - dx, w->two_ady));
		if (kmax < ady)
			ihi = imin64(ihi, wide_ceil_div((Wide)w->two_dx * (kmax + 1) - dx, w->two_ady) - 1);
	}
	if (ilo > ihi)
		return false;
	Wide num = (Wide)w->two_ady * ilo + dx;
	w->i0 = ilo;
	w->i1 = ihi;
	w->k = wide_floor_div(num, w->two_dx);
	w->r = wide_mod(num, w->two_dx);
	return true;
}

static bool walk_line(Walk *w, bool *xmajor, Rect clip, int x0, int y0, int x1, int y1)
{
	int64_t adx = llabs((long long)x1 - x0), ady = llabs((long long)y1 - y0);
	*xmajor = adx >= ady;
	if (rect_empty(clip))
		return false;
	if (*xmajor)
		return walk_init(w, x0, y0, x1, y1, clip.x0, clip.x1 - 1, clip.y0, clip.y1 - 1);
	return walk_init(w, y0, x0, y1, x1, clip.y0, clip.y1 - 1, clip.x0, clip.x1 - 1);
}

/*
 * The solid walk's inner loops.  Each starts at pixel p with remainder r
 * (0 <= r < two_dx, two_dx = 2 * the major length, two_ady = 2 * the minor
 * length) and lights count pixels: at every step the pixel, one major step,
 * r += two_ady, and a minor step when r reaches two_dx (then r -= two_dx).
 * They differ only in how they get there; every one lights exactly the
 * pixels of that recurrence (tests/test_line.c compares them with the
 * per-pixel walk of line_walk on random, clipped and huge lines).
 */

/*
 * Run-slice for x-major lines: the pixels between two minor steps form one
 * horizontal run, written as a span without a decision per pixel.  From
 * remainder r the run lasts s = ceil((two_dx - r) / two_ady) pixels; after
 * the first run r < two_ady, so s is base or base + 1 with
 * base = s at r = two_ady - 1 = floor(two_dx / two_ady), and s = base + 1
 * exactly when r + base * two_ady < two_dx.  two_ady > 0.
 */
static void run_slice(uint32_t *p, int32_t r, int32_t two_dx, int32_t two_ady,
                      ptrdiff_t minor_step, int64_t count, uint32_t color)
{
	int32_t s = (two_dx - r + two_ady - 1) / two_ady;
	const int32_t base = two_dx / two_ady, base_len = base * two_ady;
	r += s * two_ady - two_dx;
	while (count > s) {
		for (int32_t j = 0; j < s; j++)
			p[j] = color;
		p += s + minor_step;
		count -= s;
		s = base + (r + base_len < two_dx);
		r += s * two_ady - two_dx;
	}
	for (int64_t j = 0; j < count; j++)
		p[j] = color;
}

/*
 * Symmetric double step: one walker from each end of the visible part, two
 * independent chains of work per iteration, with the decision written for
 * a conditional move rather than a branch.  Walking back from step i to
 * i - 1 is r -= two_ady and a minor step back when r goes negative;
 * written for q = two_dx - 1 - r (also in [0, two_dx)) that is q += two_ady
 * and a step when q reaches two_dx: the forward recurrence, mirrored.
 * Each walker keeps e = r - two_dx (< 0); the step is taken when
 * e + two_ady >= 0.  The pixels at both ends are given: p and back, with
 * the remainder r_back at back.
 */
static void double_step(uint32_t *p, uint32_t *back, int32_t r, int32_t r_back, int32_t two_dx,
                        int32_t two_ady, ptrdiff_t major_step, ptrdiff_t minor_step,
                        int64_t count, uint32_t color)
{
	int32_t e = r - two_dx, eb = (two_dx - 1 - r_back) - two_dx;
	const int32_t dd = two_ady - two_dx;
	const ptrdiff_t diag = major_step + minor_step;
	for (int64_t i = count / 2; i > 0; i--) {
		*p = color;
		*back = color;
		walk2_step(&e, &eb, two_ady, dd, &p, &back, major_step, diag);
	}
	if (count & 1)
		*p = color;
}

/* The same recurrence in 64-bit arithmetic, for lines whose two_dx exceeds 32 bits. */
static void steps_wide(uint32_t *p, int64_t r, int64_t two_dx, int64_t two_ady,
                       ptrdiff_t major_step, ptrdiff_t minor_step, int64_t count,
                       uint32_t color)
{
	for (int64_t i = 0; i < count; i++) {
		*p = color;
		p += major_step;
		r += two_ady;
		if (r >= two_dx) {
			r -= two_dx;
			p += minor_step;
		}
	}
}

/*
 * Clipped x-major lines whose runs average at least this many pixels are
 * drawn by run-slice, the rest by the double step, which measured faster
 * for every shorter run (and for all y-major lines, where a run is no
 * span).  Inside the clip, line_runs takes runs of 2 to 32 pixels (on
 * majors from 64), run-slice the longer runs, fixed_walk the rest.
 */
enum { RUN_SLICE_MIN = 8 };

static void solid_walk(uint32_t *p, int64_t r, int64_t two_dx, int64_t two_ady,
                       ptrdiff_t major_step, ptrdiff_t minor_step, int64_t count,
                       uint32_t color)
{
	if (two_dx > INT32_MAX / 2) { /* so that r + two_ady < 2 two_dx fits in 32 bits */
		steps_wide(p, r, two_dx, two_ady, major_step, minor_step, count, color);
	} else if (two_ady == 0) {
		for (int64_t i = 0; i < count; i++)
			p[i * major_step] = color;
	} else if (major_step == 1 && two_ady * RUN_SLICE_MIN <= two_dx) {
		run_slice(p, (int32_t)r, (int32_t)two_dx, (int32_t)two_ady, minor_step, count, color);
	} else {
		/* The far end: count - 1 steps on, with the carries they make
		 * (count * two_ady < 2^31 * 2^31 fits in 64 bits here). */
		int64_t num = r + (count - 1) * two_ady;
		int64_t carries = num / two_dx;
		uint32_t *back = p + (count - 1) * major_step + carries * minor_step;
		double_step(p, back, (int32_t)r, (int32_t)(num - carries * two_dx), (int32_t)two_dx,
		            (int32_t)two_ady, major_step, minor_step, count, color);
	}
}

/*
 * Lines inside the clip, in fixed point: all steep lines, and shallow ones
 * whose runs are too short for run-slice.  With n the major length
 * (n >= 1) and m the minor one, pixel i (0 <= i <= n) lies at minor offset
 * k(i) = floor((2m i + n) / 2n), the walk's rule, and that equals
 * floor((i M + 2^31) / 2^32) for M = ceil(2^32 m / n).  Writing
 * M = 2^32 m / n + e with 0 <= e < 1, (i M + 2^31) / 2^32 is
 * (2m i + n) / 2n + i e / 2^32: too large by less than n / 2^32, which is
 * under 1 / 2n while 2 n^2 < 2^32 (n <= 46340); and (2m i + n) / 2n, an
 * integer over 2n, is at least 1 / 2n below the next integer, so the floor
 * is the same.  Both ends inside the clip make n <= 32767; a clipped line
 * can be any length, and keeps the exact walk above.  Two walkers, from
 * the first pixel and from the middle, each add M a step.  Measured
 * against the double step on the benchmark's random lines, whose stores
 * mostly miss the cache (BENCHMARKS.md): 4-10 percent faster on steep
 * lines, 3-5 percent on shallow ones.
 */
static void fixed_walk(uint32_t *p, int n, int m, ptrdiff_t major_step, ptrdiff_t minor_step,
                       uint32_t color)
{
	const uint64_t M = (((uint64_t)m << 32) + (uint64_t)n - 1) / (uint64_t)n;
	const int half = (n + 1) / 2; /* the first walker's pixels, and the second's */
	uint64_t a = 1ull << 31, b = a + (uint64_t)half * M;
	uint32_t *front = p, *middle = p + (ptrdiff_t)half * major_step;
	for (int i = 0; i < half; i++) {
		front[(ptrdiff_t)(a >> 32) * minor_step] = color;
		middle[(ptrdiff_t)(b >> 32) * minor_step] = color;
		front += major_step;
		middle += major_step;
		a += M;
		b += M;
	}
	if ((n + 1) % 2) /* the last pixel, n, with an odd count */
		middle[(ptrdiff_t)(b >> 32) * minor_step] = color;
}

void line_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color)
{
	Rect k = c->clip;
	if (rect_contains(k, x0, y0) && rect_contains(k, x1, y1)) {
		/*
		 * Both ends inside the clip (so every coordinate and difference fits
		 * in an int): the whole walk is visible and starts at i = 0, where
		 * k = 0 and r = dx, as walk_init would find.
		 */
		int dx = x1 - x0, dy = y1 - y0;
		int adx = dx < 0 ? -dx : dx, ady = dy < 0 ? -dy : dy;
		bool xmajor = adx >= ady;
		/* Order the ends so that the major axis increases. */
		if (xmajor ? dx < 0 : dy < 0) {
			x0 = x1, y0 = y1, dx = -dx, dy = -dy;
		}
		uint32_t *p = c->pixels + (ptrdiff_t)y0 * c->stride + x0;
		ptrdiff_t down = dy < 0 ? -(ptrdiff_t)c->stride : c->stride;
		if (xmajor && line_runs_fit(adx, ady))
			line_runs(p, adx, ady, down, color);
		else if (xmajor && (ady == 0 || (int64_t)ady * RUN_SLICE_MIN <= adx))
			solid_walk(p, adx, 2 * (int64_t)adx, 2 * (int64_t)ady, 1, down, (int64_t)adx + 1,
			           color);
		else if (xmajor)
			fixed_walk(p, adx, ady, 1, down, color);
		else
			fixed_walk(p, ady, adx, c->stride, dx < 0 ? -1 : 1, color);
		return;
	}
	Walk w;
	bool xmajor;
	if (!walk_line(&w, &xmajor, k, x0, y0, x1, y1))
		return;
	/* Every visited pixel is inside the clip: write through a pointer. */
	ptrdiff_t major_step = xmajor ? 1 : c->stride;
	ptrdiff_t minor_step = (xmajor ? c->stride : 1) * w.sy;
	int64_t a = w.major0 + w.i0, b = w.minor0 + w.sy * w.k;
	int64_t px = xmajor ? a : b, py = xmajor ? b : a;
	uint32_t *p = c->pixels + py * c->stride + px;
	solid_walk(p, w.r, w.two_dx, w.two_ady, major_step, minor_step, w.i1 - w.i0 + 1, color);
}

int64_t line_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot, void *ctx)
{
	Walk w;
	bool xmajor;
	if (!walk_line(&w, &xmajor, clip, x0, y0, x1, y1))
		return 0;
	int64_t b = w.minor0 + w.sy * w.k, r = w.r;
	for (int64_t i = w.i0; i <= w.i1; i++) {
		int64_t a = w.major0 + i, given = w.swapped ? w.n - i : i;
		if (xmajor)
			plot(ctx, (int)a, (int)b, given);
		else
			plot(ctx, (int)b, (int)a, given);
		r += w.two_ady;
		if (r >= w.two_dx) {
			r -= w.two_dx;
			b += w.sy;
		}
	}
	return w.i1 - w.i0 + 1;
}

int64_t line_steps(int x0, int y0, int x1, int y1)
{
	int64_t adx = llabs((long long)x1 - x0), ady = llabs((long long)y1 - y0);
	return adx > ady ? adx : ady;
}

bool line_style_valid(const LineStyle *s)
{
	return s->period >= 1 && s->period <= 32 && s->width >= 1 && s->width <= LINE_MAX_WIDTH &&
	       (s->algo == LINE_BRESENHAM || s->algo == LINE_DDA ||
	        s->algo == LINE_DDA_ACCUMULATING || s->algo == LINE_DDA_ACCUMULATING_DOUBLE);
}

int64_t line_algo_walk(LineAlgo algo, Rect clip, int x0, int y0, int x1, int y1, LinePlot plot,
                       void *ctx)
{
	switch (algo) {
	case LINE_DDA: return line_dda_walk(clip, x0, y0, x1, y1, plot, ctx);
	case LINE_DDA_ACCUMULATING: return line_dda_accumulating_walk(clip, x0, y0, x1, y1, plot, ctx);
	case LINE_DDA_ACCUMULATING_DOUBLE:
		return line_dda_accumulating_double_walk(clip, x0, y0, x1, y1, plot, ctx);
	default: return line_walk(clip, x0, y0, x1, y1, plot, ctx);
	}
}

typedef struct {
	Canvas *c;
	uint32_t color, mask;
	int64_t phase;
	int period;
} Masked;

static bool lit(uint32_t mask, int period, int64_t step)
{
	int64_t k = step % period;
	if (k < 0)
		k += period;
	return (mask >> k) & 1u;
}

static void plot_masked(void *ctx, int x, int y, int64_t i)
{
	Masked *m = ctx;
	if (lit(m->mask, m->period, m->phase + i))
		m->c->pixels[(size_t)y * (size_t)m->c->stride + (size_t)x] = m->color;
}

/* The part of the wide line from fraction t0 to t1 along it: a rectangle. */
static void wide_piece(Canvas *c, double x0, double y0, double x1, double y1, double t0,
                       double t1, double half, uint32_t color)
{
	double dx = x1 - x0, dy = y1 - y0, len = sqrt(dx * dx + dy * dy);
	double nx = -dy / len * half, ny = dx / len * half;
	double ax = x0 + dx * t0, ay = y0 + dy * t0, bx = x0 + dx * t1, by = y0 + dy * t1;
	PointF r[4] = {{ax + nx, ay + ny}, {bx + nx, by + ny}, {bx - nx, by - ny}, {ax - nx, ay - ny}};
	poly_fill_f(c, r, 4, POLY_NONZERO, color);
}

/* A wide line's mask bit k covers steps k * width .. k * width + width - 1. */
static bool lit_wide(const LineStyle *s, int64_t step)
{
	int64_t k = step / s->width;
	if (step < 0 && step % s->width != 0)
		k--;
	return lit(s->mask, s->period, k);
}

static void wide_line(Canvas *c, const LinePen *pen, int x0, int y0, int x1, int y1,
                      uint32_t color)
{
	const LineStyle *s = &pen->style;
	double half = s->width / 2.0;
	int64_t n = line_steps(x0, y0, x1, y1);
	if (n == 0) {
		if (lit_wide(s, pen->phase))
			canvas_fill_rect(c, rect_square(x0, y0, s->width), color);
		return;
	}
	uint32_t full = s->period == 32 ? 0xffffffffu : ((1u << s->period) - 1);
	if ((s->mask & full) == full) {
		wide_piece(c, x0, y0, x1, y1, 0, 1, half, color);
		return;
	}
	/*
	 * Each run of lit steps a..b becomes one rectangle.  A long line far
	 * larger than the canvas walks only the steps whose centre line passes
	 * near the clip rectangle: Liang-Barsky against the clip widened by the
	 * half width gives that parameter range.
	 */
	int64_t i = 0, limit = n;
	if (n > 4 * (int64_t)(c->width + c->height) + 4 * LINE_MAX_WIDTH) {
		double margin = half + 2, t0, t1;
		ClipRect near = {c->clip.x0 - margin, c->clip.y0 - margin, c->clip.x1 + margin,
		                 c->clip.y1 + margin};
		if (!clip_lb(near, (PointF){x0, y0}, (PointF){x1, y1}, &t0, &t1))
			return;
		double lo = floor(t0 * (double)n) - 1, hi = ceil(t1 * (double)n) + 1;
		i = lo < 0 ? 0 : (int64_t)lo;
		limit = hi > (double)n ? n : (int64_t)hi;
	}
	while (i <= limit) {
		if (!lit_wide(s, pen->phase + i)) {
			i++;
			continue;
		}
		int64_t a = i;
		while (i + 1 <= limit && lit_wide(s, pen->phase + i + 1))
			i++;
		double t0 = (double)a / (double)n, t1 = (double)(i + 1) / (double)n;
		wide_piece(c, x0, y0, x1, y1, t0, t1 > 1 ? 1 : t1, half, color);
		i++;
	}
}

void line_styled(Canvas *c, LinePen *pen, int x0, int y0, int x1, int y1, uint32_t color)
{
	const LineStyle *s = &pen->style;
	if (s->width >= 2) {
		wide_line(c, pen, x0, y0, x1, y1, color);
	} else {
		Masked m = {c, color, s->mask, pen->phase, s->period};
		line_algo_walk(s->algo, c->clip, x0, y0, x1, y1, plot_masked, &m);
	}
	pen->phase += line_steps(x0, y0, x1, y1);
}
