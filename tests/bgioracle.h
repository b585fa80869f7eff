#ifndef CGLAB_BGIORACLE_H
#define CGLAB_BGIORACLE_H

/*
 * What Borland's shapes must draw, computed for the corpus's suites
 * without the graphics library: outlines and fills from their definitions
 * (a midpoint ellipse decided by the curve's function, pixel centres
 * inside, a circle's pixels on an arc's angles), on the core's lines and
 * circles.
 */

#include <stdint.h>

#include "cglab/canvas.h"

/* The midpoint ellipse of semi-axes a, b > 0 about (cx, cy), its four quadrants. */
void oracle_ellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t colour);

/* fillellipse: the pixel centres inside x^2/a^2 + y^2/b^2 <= 1 in fill, then the outline in line. */
void oracle_fillellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t fill, uint32_t line);

/* arc: the core circle's pixels whose direction lies from st anticlockwise to end degrees. */
void oracle_arc(Canvas *c, int cx, int cy, int st, int end, int r, uint32_t colour);

/* Borland's fill masks of the fill styles EMPTY_FILL..CLOSE_DOT_FILL, row 0 first, bit 7 leftmost. */
extern const unsigned char bgi_masks[12][8];

/*
 * pieslice of radius r from st to end degrees with mask (one of bgi_masks)
 * in fill (RGB): the pixel centres inside the circle whose direction is on
 * the angles (and the centre) get fill where the mask's bit for the
 * screen's (x & 7, y & 7) is 1 and colour 0's black where it is 0; then
 * the arc (oracle_arc) and the two radii to the arc's rounded ends (the
 * core's lines) in line.
 */
void oracle_pieslice(Canvas *c, int cx, int cy, int st, int end, int r, const unsigned char mask[8],
                     uint32_t fill, uint32_t line);

/* rectangle: the four edges as the core's lines, clockwise from the top left. */
void oracle_rectangle(Canvas *c, int left, int top, int right, int bottom, uint32_t colour);

#endif
