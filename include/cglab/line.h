#ifndef CGLAB_LINE_H
#define CGLAB_LINE_H

/*
 * Bresenham's line (Bresenham 1965), the zero-width line of every other
 * primitive.
 *
 * Pixel rule: both endpoints are lit.  The endpoints are first ordered so
 * that the major axis (x when |dx| >= |dy|, else y) increases; then at each
 * major step i = 0..|d_major| the minor offset is the exact value
 * i*|d_minor|/|d_major| rounded to nearest, with ties (a fraction of exactly
 * one half) rounded away from the start, i.e. a tie steps diagonally.
 * Because the ordering comes first, the same pixels are lit whichever
 * endpoint is given first.  With the X server's line bias of 216 (Xorg's
 * default; `Xvfb -linebias 216`) XDrawLine lights the same pixels.
 *
 * Clipping: only the part of the walk inside the canvas clip rectangle is
 * visited, starting at the exact error term of the first visible step, so a
 * clipped line lights exactly the visible subset of the unclipped line's
 * pixels.  Any int coordinates are safe.
 */

#include "cglab/canvas.h"

/*
 * A line pixel visitor: called for each visible pixel in walk order, with i
 * the pixel's index along the major axis from the normalised start (for
 * dash phases).
 */
typedef void (*LinePlot)(void *ctx, int x, int y, int64_t i);

/* line_draw draws the Bresenham line from (x0,y0) to (x1,y1). */
void line_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color);

/*
 * line_walk visits the pixels of the same line that lie inside clip, calling
 * plot for each.  Returns the number of pixels visited.
 */
int64_t line_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot, void *ctx);

#endif
