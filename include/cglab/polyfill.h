#ifndef CGLAB_POLYFILL_H
#define CGLAB_POLYFILL_H

/*
 * Scan-line polygon fill with an edge table and an active edge list; a
 * polygon with more crossings than an eighth of its lines' pixels (a
 * million vertices) counts them in cells per pixel instead of sorting them:
 * O(E log E + crossings + pixels) either way.
 *
 * Pixel rule (the X11 rule, equal to XFillPolygon): on each scan line y,
 * the edges with ymin <= y < ymax are active (top in, bottom out; horizontal
 * edges never are); each meets the line at its exact rational x; the pixels
 * ceil(x_left) .. ceil(x_right) - 1 of each interior run are lit (left in,
 * right out).  A pixel centre therefore lies inside, or on a left or top
 * boundary.  Two polygons that share an edge light each pixel once.
 *
 * Interior runs come from the fill rule: even-odd (a run between the 1st and
 * 2nd crossing, 3rd and 4th, ...) or non-zero winding (the signed count of
 * edges crossed, +1 going down, -1 going up, is not zero).
 *
 * Degenerate input is fine: fewer than three vertices, zero area, repeated
 * or collinear vertices light nothing more than their area's pixel centres
 * (usually nothing); self-intersecting contours follow the fill rule; any
 * int coordinates are safe and clipped to the canvas clip rectangle.
 */

#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"

typedef enum {
	POLY_EVEN_ODD,
	POLY_NONZERO,
} FillRule;

/*
 * poly_fill fills the closed polygon pts[0..n-1].  Returns false only when
 * memory for the edge table cannot be had (nothing is drawn then).
 */
bool poly_fill(Canvas *c, const Point *pts, size_t n, FillRule rule, uint32_t color);

/*
 * poly_fill_contours fills several closed contours as one shape (holes,
 * chessboards): contour k has counts[k] vertices, stored one after another
 * in pts.
 */
bool poly_fill_contours(Canvas *c, const Point *pts, const size_t *counts,
                        size_t ncontours, FillRule rule, uint32_t color);

/*
 * poly_fill_f fills a polygon with real vertices by the same rule and the
 * same walk (sorted or counted crossings, O(E log E + crossings + pixels)):
 * the crossings are computed in double precision.  Used for wide lines and
 * any shape whose corners are not on pixel centres.
 */
bool poly_fill_f(Canvas *c, const PointF *pts, size_t n, FillRule rule, uint32_t color);

#endif
