#include <math.h>

#include "cglab/circle.h"
#include "core/circle_octant.h"
#include "core/intmath.h"

/* One step of the octant walk: x + 1, and y - 1 when the midpoint is outside. */
static inline void octant_step(int64_t *x, int64_t *y, int64_t *p)
{
	if (*p < 0) {
		*p += 2 * *x + 3;
	} else {
		*p += 2 * *x + 3 - 2 * (*y - 1);
		(*y)--;
	}
	(*x)++;
}

/*
 * The eight mirror images of first-octant point (x, y) about the centre, as
 * the bits of an image mask: 0 (cx + x, cy + y), 1 (cx - x, cy + y),
 * 2 (cx + x, cy - y), 3 (cx - x, cy - y), 4 (cx + y, cy + x),
 * 5 (cx - y, cy + x), 6 (cx + y, cy - x), 7 (cx - y, cy - x).
 */
enum { ALL_IMAGES = 0xff };

/*
 * Walks x in [xa, xb] of the first octant (and no further than its end,
 * x <= y), from the closed-form state at xa, lighting the images in mask.
 * centre is the index of the centre pixel in the canvas's pixels, possibly
 * outside them (it is only ever added to, never dereferenced): the caller
 * passes only images that stay inside the clip over the whole range.  The
 * offsets y * stride and x * stride follow the walk by additions.  Inlined
 * with the constant ALL_IMAGES, the tests of the mask fold away; with
 * another mask they are branches that go the same way at every step of
 * one call.
 */
static inline __attribute__((always_inline)) void
walk_images(uint32_t *pixels, ptrdiff_t centre, ptrdiff_t stride, int64_t r, int64_t xa,
            int64_t xb, unsigned mask, uint32_t color)
{
	int64_t x = xa, y = octant_y_at(r, xa);
	int64_t p = (x + 1) * (x + 1) + y * (y - 1) - r * r;
	ptrdiff_t xs = (ptrdiff_t)x * stride, ys = (ptrdiff_t)y * stride;
	while (x <= y && x <= xb) {
		if (mask & 0x01) pixels[centre + ys + x] = color;
		if (mask & 0x02) pixels[centre + ys - x] = color;
		if (mask & 0x04) pixels[centre - ys + x] = color;
		if (mask & 0x08) pixels[centre - ys - x] = color;
		if (mask & 0x10) pixels[centre + xs + y] = color;
		if (mask & 0x20) pixels[centre + xs - y] = color;
		if (mask & 0x40) pixels[centre - xs + y] = color;
		if (mask & 0x80) pixels[centre - xs - y] = color;
		int64_t y_before = y;
		octant_step(&x, &y, &p);
		xs += stride;
		if (y != y_before)
			ys -= stride;
	}
}

/*
 * Light the image at (u, v), relative to the clip's corner base, when it
 * lies in the clip's w x h: one unsigned comparison a coordinate (a
 * negative one wraps above any width).
 */
static inline void plot_tested(uint32_t *base, ptrdiff_t stride, uint64_t w, uint64_t h, int64_t u,
                               int64_t v, uint32_t color)
{
	if ((uint64_t)u < w && (uint64_t)v < h)
		base[(ptrdiff_t)v * stride + (ptrdiff_t)u] = color;
}

/*
 * A small circle that crosses the clip: the whole octant walked, each image
 * tested against the clip at each step.  For radii up to TESTED_MAX_R this
 * costs less than walk_clipped's set-up (up to 16 square roots for the
 * interval ends and one for each piece's start), which a circle of the
 * size students draw at the edge of a window would spend mostly there.
 * The walk is walk_images's from x = 0, so the points are the same.
 */
enum { TESTED_MAX_R = 256 };
static void walk_tested(Canvas *c, int64_t cx, int64_t cy, int64_t r, uint32_t color)
{
	Rect k = c->clip;
	uint64_t w = (uint64_t)((int64_t)k.x1 - k.x0), h = (uint64_t)((int64_t)k.y1 - k.y0);
	uint32_t *base = c->pixels + (ptrdiff_t)k.y0 * c->stride + k.x0;
	ptrdiff_t stride = c->stride;
	int64_t u = cx - k.x0, v = cy - k.y0; /* the centre, relative to the corner */
	int64_t x = 0, y = r, p = 1 - r;
	while (x <= y) {
		plot_tested(base, stride, w, h, u + x, v + y, color);
		plot_tested(base, stride, w, h, u - x, v + y, color);
		plot_tested(base, stride, w, h, u + x, v - y, color);
		plot_tested(base, stride, w, h, u - x, v - y, color);
		plot_tested(base, stride, w, h, u + y, v + x, color);
		plot_tested(base, stride, w, h, u - y, v + x, color);
		plot_tested(base, stride, w, h, u + y, v - x, color);
		plot_tested(base, stride, w, h, u - y, v - x, color);
		octant_step(&x, &y, &p);
	}
}

/* The largest s >= 0 with s * s < k, or -1 when k <= 0 (k < 2^62). */
static int64_t isqrt_below(int64_t k)
{
	if (k <= 0)
		return -1;
	int64_t s = (int64_t)sqrt((double)k);
	while (s > 0 && s * s >= k)
		s--;
	while ((s + 1) * (s + 1) < k)
		s++;
	return s;
}

/*
 * The steps x in [0, r] at which the walk's y lies in [lo, hi]: [*a, *b],
 * empty when *a > *b.  y(x) = octant_y_at(r, x) is the largest y with
 * y^2 - y < r^2 - x^2, and y^2 - y does not decrease for y >= 0, so for
 * lo >= 1:  y(x) >= lo  <=>  lo^2 - lo < r^2 - x^2  <=>  x^2 < r^2 - lo^2 + lo,
 * a prefix of the steps; y(x) <= hi is the complement of y(x) >= hi + 1.
 * As y(x) <= r, bounds past r are cut to r first (no product overflows).
 */
static void steps_with_y_in(int64_t r, int64_t lo, int64_t hi, int64_t *a, int64_t *b)
{
	*a = 0;
	*b = r;
	if (lo > r || hi < 0) {
		*b = -1;
		return;
	}
	if (lo >= 1)
		*b = isqrt_below(r * r - lo * lo + lo);
	if (hi < r)
		*a = isqrt_below(r * r - (hi + 1) * (hi + 1) + (hi + 1)) + 1;
}

/*
 * A circle that crosses the clip: each image is visible over one interval
 * of steps (its coordinate along the walk's x moves monotonically, and so
 * does the one along y), the intersection of the steps where each of its
 * two coordinates lies in the clip.  The interval ends cut the octant into
 * at most 16 pieces, over each of which the set of visible images is
 * fixed; each piece is walked from its closed-form start with that set.
 */
static void walk_clipped(Canvas *c, int64_t cx, int64_t cy, int64_t r, uint32_t color)
{
	Rect k = c->clip;
	/* Where cx + t, cx - t, cy + t and cy - t lie in the clip, for t >= 0. */
	const int64_t lo[4] = {k.x0 - cx, cx - (k.x1 - 1), k.y0 - cy, cy - (k.y1 - 1)};
	const int64_t hi[4] = {k.x1 - 1 - cx, cx - k.x0, k.y1 - 1 - cy, cy - k.y0};
	/* For each image, the direction its x moves in and the one its y moves in. */
	static const int along_x[8] = {0, 1, 0, 1, 2, 2, 3, 3};
	static const int along_y[8] = {2, 2, 3, 3, 0, 1, 0, 1};
	int64_t first[8], last[8], cuts[16];
	int ncuts = 0;
	for (int i = 0; i < 8; i++) {
		int64_t ya, yb;
		steps_with_y_in(r, lo[along_y[i]], hi[along_y[i]], &ya, &yb);
		first[i] = imax64(imax64(lo[along_x[i]], ya), 0);
		last[i] = imin64(imin64(hi[along_x[i]], yb), r);
		if (first[i] <= last[i]) {
			cuts[ncuts++] = first[i];
			cuts[ncuts++] = last[i] + 1;
		}
	}
	for (int i = 1; i < ncuts; i++)
		for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; j--) {
			int64_t t = cuts[j]; cuts[j] = cuts[j - 1]; cuts[j - 1] = t;
		}
	/* Every visible image lies in the canvas, so its index does too. */
	ptrdiff_t centre = (ptrdiff_t)cy * c->stride + (ptrdiff_t)cx;
	for (int i = 0; i + 1 < ncuts; i++) {
		int64_t xa = cuts[i], xb = cuts[i + 1] - 1;
		if (xa > xb)
			continue;
		unsigned mask = 0;
		for (int m = 0; m < 8; m++)
			if (first[m] <= xa && xa <= last[m])
				mask |= 1u << m;
		if (mask)
			walk_images(c->pixels, centre, c->stride, r, xa, xb, mask, color);
	}
}

void circle_draw(Canvas *c, int cx, int cy, int r, uint32_t color)
{
	if (r < 0 || rect_empty(c->clip))
		return;
	int64_t R = r;
	Rect k = c->clip;
	if ((int64_t)cx - R >= k.x0 && (int64_t)cx + R < k.x1 && (int64_t)cy - R >= k.y0 &&
	    (int64_t)cy + R < k.y1) {
		/* The whole outline inside the clip: every image at every step. */
		walk_images(c->pixels, (ptrdiff_t)cy * c->stride + cx, c->stride, R, 0, R, ALL_IMAGES,
		            color);
		return;
	}
	if (cx + R < k.x0 || cx - R >= k.x1 || cy + R < k.y0 || cy - R >= k.y1)
		return;
	if (R <= TESTED_MAX_R)
		walk_tested(c, cx, cy, R, color);
	else
		walk_clipped(c, cx, cy, R, color);
}

size_t circle_octant(int r, Point *out, size_t cap)
{
	if (r < 0)
		return 0;
	int64_t x = 0, y = r, p = 1 - (int64_t)r;
	size_t n = 0;
	while (x <= y && n < cap) {
		out[n++] = (Point){(int)x, (int)y};
		octant_step(&x, &y, &p);
	}
	if (x > y)
		return n;
	/*
	 * The rest is only counted, in O(log r) rather than by walking up to
	 * r / sqrt 2 more steps: the walk visits x = 0, 1, ... while x <= y(x)
	 * (octant_y_at, the walk's closed form), and x - y(x) only grows, so the
	 * count is one more than the last such x, found by bisection.
	 */
	int64_t lo = x, hi = r; /* x <= y(x) holds at lo */
	while (lo < hi) {
		int64_t mid = lo + (hi - lo + 1) / 2;
		if (mid <= octant_y_at(r, mid))
			lo = mid;
		else
			hi = mid - 1;
	}
	return (size_t)lo + 1;
}

/*
 * The disc, row by row.  A pixel centre strictly inside (dx^2 + dy^2 < r^2)
 * is lit; one exactly on the circle is lit when the interior lies to its
 * right (the left end of a row) or below it (the top point), as the X11 fill
 * rule says, and not at the right end of a row or at the bottom point.
 */
void circle_fill(Canvas *c, int cx, int cy, int r, uint32_t color)
{
	if (r <= 0 || rect_empty(c->clip))
		return;
	int64_t R = r;
	int64_t y0 = imax64((int64_t)cy - R, c->clip.y0), y1 = imin64((int64_t)cy + R, c->clip.y1 - 1);
	for (int64_t y = y0; y <= y1; y++) {
		int64_t dy = y - cy, k = R * R - dy * dy;
		if (k == 0 && dy < 0) {
			/* The top of the circle: on the boundary, interior below, so in. */
			canvas_put(c, cx, (int)y, color);
			continue;
		}
		if (k <= 0)
			continue;
		/* The largest s with s^2 < k: pixels cx - s .. cx + s lie strictly inside.
		 * On a row where k is a square the boundary pixels sit exactly on the
		 * circle; the fill rule takes the left one (interior to its right). */
		int64_t s = (int64_t)sqrt((double)k);
		while (s * s >= k)
			s--;
		while ((s + 1) * (s + 1) < k)
			s++;
		int64_t left = (int64_t)cx - s - ((s + 1) * (s + 1) == k);
		int64_t xa = imax64(left, c->clip.x0), xb = imin64((int64_t)cx + s + 1, c->clip.x1);
		if (xa < xb)
			canvas_span(c, (int)y, (int)xa, (int)xb, color);
	}
}
