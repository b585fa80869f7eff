#ifndef CGLAB_CIRCLE_H
#define CGLAB_CIRCLE_H

/*
 * The midpoint circle (Pitteway 1967; Bresenham's circle) and the filled
 * disc.
 *
 * Outline rule: in the first octant (0 <= x <= y) the decision variable
 * starts at p0 = 1 - r, the integer form of 5/4 - r, so at each x the
 * algorithm keeps the largest y with  x^2 + y^2 - y < r^2  (the midpoint
 * (x, y - 1/2) lies inside the circle); the other seven octants are its
 * mirror images, so the outline is exactly 8-way symmetric about (cx, cy).
 * This equals XDrawArc(cx - r, cy - r, 2r, 2r, 0, 360*64) for every radius
 * from 2 up (tests/test_xoracle.c checks 2..340).  Two radii differ: r = 0,
 * where X draws nothing and cglab the single pixel (cx, cy); and r = 1,
 * where X draws the whole 3x3 ring and the midpoint rule only its four edge
 * neighbours (at x = 1 the midpoint (1, 1/2) is outside, so y drops to 0 and
 * the octant ends before the diagonal).  A negative radius draws nothing.
 *
 * A circle crossing the clip edge with a radius up to 256 is walked whole,
 * each mirror image tested; a larger one walks only the x ranges whose
 * mirror images can meet the clip rectangle, starting from the closed form
 * of y, so huge circles that graze the canvas cost only their visible part.
 */

#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"

/* circle_draw draws the outline of radius r centred on (cx, cy). */
void circle_draw(Canvas *c, int cx, int cy, int r, uint32_t color);

/*
 * circle_octant writes the first octant's points (x, y), x from 0 up while
 * x <= y, relative to the centre, into out (at most cap), in the
 * algorithm's order, and returns how many there are.
 */
size_t circle_octant(int r, Point *out, size_t cap);

/*
 * circle_fill fills the disc: the pixels whose centres satisfy
 * dx^2 + dy^2 < r^2, plus the boundary pixels that the X11 fill rule takes
 * (the left end of a row, the top point), so it equals
 * XFillArc(cx - r, cy - r, 2r, 2r, 0, 360*64) for every r >= 0 checked.
 */
void circle_fill(Canvas *c, int cx, int cy, int r, uint32_t color);

#endif
