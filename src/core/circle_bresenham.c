#include "cglab/circle_bresenham.h"
#include "core/circle_octant.h"
#include "core/intmath.h"

/*
 * Walks x in [xa, xb] of the first octant.  The state at xa: y from the
 * closed form (d < 0 exactly when the midpoint rule keeps y, see the
 * header), d = 2(x + 1)^2 + y^2 + (y - 1)^2 - 2r^2, formed as 2p + 1 so
 * that no intermediate leaves int64 (|p| < 1.5 r^2); at x = 0 it is the
 * manual's d_0 = 3 - 2r.
 */
/* check/circle.c's decision walks the midpoint circle alike in shape, with
 * p_0 = 1 - r: the two circles are different algorithms (see there). */
static void walk(Canvas *c, int64_t cx, int64_t cy, int64_t r, int64_t xa, int64_t xb,
                 uint32_t color)
{
	int64_t x = xa, y = octant_y_at(r, xa);
	int64_t d = 2 * ((x + 1) * (x + 1) + y * (y - 1) - r * r) + 1;
	while (x <= y && x <= xb) {
		octant_plot8(c, cx, cy, x, y, color);
		if (d < 0) {
			d += 4 * x + 6;
		} else {
			d += 4 * (x - y) + 10;
			y--;
		}
		x++;
	}
}

void circle_bresenham_draw(Canvas *c, int cx, int cy, int r, uint32_t color)
{
	if (r < 0 || rect_empty(c->clip))
		return;
	int64_t R = r;
	Rect k = c->clip;
	OctantRuns runs = octant_visible_runs(k, cx, cy, R);
	for (int i = 0; i < runs.n; i++)
		walk(c, cx, cy, R, runs.a[i], runs.b[i], color);
}
