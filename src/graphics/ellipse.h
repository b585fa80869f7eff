#ifndef CGLAB_GRAPHICS_ELLIPSE_H
#define CGLAB_GRAPHICS_ELLIPSE_H

/*
 * The midpoint ellipse (Van Aken 1984; Kappel 1985), which the core does not
 * have, for BGI's ellipse, arc and fillellipse.
 *
 * Rule: the axis-aligned ellipse x^2/a^2 + y^2/b^2 = 1 in two regions.  In
 * region 1 (slope above -1, from (0, b)) x steps by one and y drops when
 * the midpoint (x + 1, y - 1/2) lies outside; in region 2 (down to (a, 0))
 * y steps by one and x grows when the midpoint (x + 1/2, y - 1) lies inside.
 * The decision variables are kept times 4 so that they stay integers:
 *     p1 = 4b^2 - 4a^2 b + a^2,   p2 = b^2 (2x + 1)^2 + 4a^2 (y - 1)^2 - 4a^2 b^2.
 * The other three quadrants are mirror images.  With a == b the library
 * uses the core's midpoint circle instead.
 */

#include <stdbool.h>
#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"

/* The largest radius drawn; larger radii are clamped (keeps p1, p2 in int64). */
enum { GFX_MAX_RADIUS = 16384 };

/*
 * ellipse_quadrant writes the first quadrant's points (x >= 0, y >= 0),
 * from (0, b) to (a, 0), into out (room for a + b + 2) and returns how many.
 * a, b >= 0.
 */
size_t ellipse_quadrant(int a, int b, Point *out);

/*
 * The arcs of draw.c, shared with the pie slices of shapes.c.  An arc is
 * the pixels of the outline (the midpoint circle when a == b, else the
 * midpoint ellipse) whose direction from the centre, gfx_angle_of (degrees
 * anticlockwise from 3 o'clock in [0, 360), y down), lies on the arc from
 * st anticlockwise to end (gfx_on_arc; 360 degrees or more apart: all).
 * gfx_ellipse_arc draws one in the current colour, centre in screen
 * coordinates, and with THICK_WIDTH the outlines of radii one less and one
 * more too.
 */
double gfx_angle_of(int dx, int dy);
bool gfx_on_arc(double a, int st, int end);
void gfx_ellipse_arc(int x, int y, int st, int end, int a, int b);

/* gfx_box_around is [x - a, x + a] x [y - b, y + b] as a half-open Rect, saturated to int. */
Rect gfx_box_around(int x, int y, int a, int b);

/*
 * shapes.c: gfx_aspect_radius is the y radius of a circle of x radius r
 * under setaspectratio (r * xasp / yasp; r when they are equal), and
 * gfx_set_arccoords records an arc for getarccoords (viewport coordinates).
 */
int gfx_aspect_radius(int r);
void gfx_set_arccoords(int x, int y, int st, int end, int a, int b);

#endif
