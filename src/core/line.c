#include <stdlib.h>

#include "cglab/line.h"
#include "intmath.h"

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
} Walk;

/* Sets up the walk of a line whose major axis is "a" and minor axis "b". */
static bool walk_init(Walk *w, int64_t a0, int64_t b0, int64_t a1, int64_t b1,
                      int64_t amin, int64_t amax, int64_t bmin, int64_t bmax)
{
	if (a1 < a0) {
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
		if (kmin > 0)
			ilo = imax64(ilo, wide_ceil_div((Wide)w->two_dx * kmin - dx, w->two_ady));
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

void line_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color)
{
	Walk w;
	bool xmajor;
	if (!walk_line(&w, &xmajor, c->clip, x0, y0, x1, y1))
		return;
	/* Every visited pixel is inside the clip: write through a pointer. */
	ptrdiff_t major_step = xmajor ? 1 : c->stride;
	ptrdiff_t minor_step = (xmajor ? c->stride : 1) * w.sy;
	int64_t a = w.major0 + w.i0, b = w.minor0 + w.sy * w.k;
	int64_t px = xmajor ? a : b, py = xmajor ? b : a;
	uint32_t *p = c->pixels + py * c->stride + px;
	int64_t r = w.r;
	for (int64_t i = w.i0; i <= w.i1; i++) {
		*p = color;
		p += major_step;
		r += w.two_ady;
		if (r >= w.two_dx) {
			r -= w.two_dx;
			p += minor_step;
		}
	}
}

int64_t line_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot, void *ctx)
{
	Walk w;
	bool xmajor;
	if (!walk_line(&w, &xmajor, clip, x0, y0, x1, y1))
		return 0;
	int64_t b = w.minor0 + w.sy * w.k, r = w.r;
	for (int64_t i = w.i0; i <= w.i1; i++) {
		int64_t a = w.major0 + i;
		if (xmajor)
			plot(ctx, (int)a, (int)b, i);
		else
			plot(ctx, (int)b, (int)a, i);
		r += w.two_ady;
		if (r >= w.two_dx) {
			r -= w.two_dx;
			b += w.sy;
		}
	}
	return w.i1 - w.i0 + 1;
}
