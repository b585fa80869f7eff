#ifndef CGLAB_RASTER_H
#define CGLAB_RASTER_H

/*
 * The rasterization state of OpenGL 1.x and the rasterizer that obeys the
 * specification's rules (sections 3.3 to 3.5): window-coordinate vertices
 * become fragments, each handed to a sink.
 *
 * The frame is GL's window frame: origin at the lower-left corner, y up,
 * fragment (pixel) (i, j) the unit square [i, i+1) x [j, j+1), its centre
 * at (i + 1/2, j + 1/2).  Vertices keep their real (sub-pixel) positions
 * and their colours their real components (0..255 as reals) until a
 * fragment is made; only then is a component converted to 8 bits, rounded
 * to the nearest integer (halves up) and clamped to 0..255.
 *
 * The rules, each after the specification:
 *   points        glPointSize s (1..16, non-antialiased): for odd s the
 *                 fragment centre (floor(x_w) + 1/2, floor(y_w) + 1/2), for
 *                 even s the pixel corner (floor(x_w + 1/2), floor(y_w + 1/2));
 *                 every fragment whose centre lies in the s x s square
 *                 centred there (s = 1: the fragment (floor x_w, floor y_w)).
 *   lines         the diamond-exit rule (3.4.1): fragment f is produced iff
 *                 the segment meets its diamond |x - x_f| + |y - y_f| < 1/2
 *                 and the segment's end p_b is not inside it, the endpoints
 *                 perturbed by -(e, e^2) for an infinitesimal e (so a centre
 *                 the line passes exactly midway between two fragments
 *                 takes the upper one of an x-major segment of positive
 *                 slope, the lower one of slope 0 or negative slope; the
 *                 left one of a y-major segment).  Segments are half-open:
 *                 the end's fragment is the next segment's start, so a strip
 *                 lights a shared vertex once.  A segment with |dx| >= |dy|
 *                 is x-major (one fragment a column), else y-major (one a
 *                 row).  Smooth colours by the spec's (3.4.1) parameter
 *                 t = (p_r - p_a).(p_b - p_a) / |p_b - p_a|^2 at the fragment
 *                 centre p_r, perspective-correct by the vertices' clip w.
 *   glLineWidth   w (1..16): the segment moved by -(w - 1)/2 along the minor
 *                 axis is rasterized, and each of its fragments becomes a
 *                 column (x-major) or row (y-major) of w fragments, the
 *                 first the one rasterized (3.4.2).
 *   glLineStipple factor f (1..256), 16-bit pattern p: a counter s counts
 *                 the fragments of width-1 rasterization; fragment s is
 *                 drawn iff bit (s / f) mod 16 of p is set.  The counter
 *                 runs on along a strip or loop (or a polygon's outline) and
 *                 is reset for each GL_LINES segment and at each begin.
 *   polygons      point sampling (3.5.1): the fragments whose centres lie
 *                 inside the triangle, by the signs of the three edge
 *                 functions.  A centre exactly on an edge (the spec leaves
 *                 it to the implementation, asking only that two polygons
 *                 sharing the edge do not both light it) is inside iff the
 *                 edge is a left edge (it goes down, the triangle taken
 *                 counter-clockwise) or a bottom edge (horizontal, the
 *                 triangle above it): Mesa's rule, the top-left rule of its
 *                 y-down raster space.  Smooth colours by the barycentric
 *                 coordinates (a, b, c) of the fragment centre,
 *                 f = (a f_a / w_a + b f_b / w_b + c f_c / w_c) /
 *                     (a / w_a + b / w_b + c / w_c)  (w the clip w).
 *                 Quads and polygons are the fan of triangles
 *                 (v0, vi, vi+1), as Mesa draws them.
 *   glPolygonStipple 32 rows of 32 bits: a filled fragment (x, y) is kept
 *                 iff bit 31 - (x mod 32) of row (y mod 32) is set (the most
 *                 significant bit is the leftmost pixel, row 0 the lowest).
 *   glPolygonMode FILL: as above; LINE: the closed outline as lines, one
 *                 stipple counter round it; POINT: each vertex as a point.
 *   glShadeModel  FLAT: every fragment takes the caller's flat colour (the
 *                 provoking vertex GL names for the primitive).
 *   GL_LINE_SMOOTH width 1, after Xiaolin Wu: in each column (x-major) of
 *                 the diamond-exit span the line's y at the column centre
 *                 falls between two fragment centres, which get the
 *                 coverages 1 - d and d (d its distance from the lower one),
 *                 in 255ths rounded to nearest; zero coverage makes none.
 * A sink receives each fragment with its real colour and coverage (255:
 * opaque); the canvas sink writes opaque fragments and blends the others,
 * per component, dst' = (src a + dst (255 - a) + 127) / 255.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "cglab/raster_state.h"

/* A vertex in window coordinates (GL's frame) with its clip w and colour. */
typedef struct {
	double x, y;
	double w;        /* clip w (1 for glOrtho), > 0 */
	double rgb[3];   /* 0..255 as reals */
} RasterVertex;

/* The fragment at (x, y) (GL's frame) with its real colour, 0..255 a component. */
typedef void (*RasterEmit)(void *ctx, int x, int y, const double rgb[3], unsigned coverage);

/* Fragments outside bounds (half-open, GL's frame: the scissor box) are never generated. */
typedef struct {
	Rect bounds;
	RasterEmit emit;
	void *ctx;
} RasterSink;

/* raster_vertex: a vertex at (x, y), clip w 1, of colour 0xRRGGBB. */
RasterVertex raster_vertex(double x, double y, uint32_t color);

/* raster_color is a fragment's 8-bit colour 0xRRGGBB: each component rounded, halves up, clamped. */
uint32_t raster_color(const double rgb[3]);

/*
 * The one map between GL's window frame and a canvas (y down, pixel
 * centres at integers): window (x_w, y_w) of a canvas of height h is the
 * canvas point (x_w - 1/2, h - y_w - 1/2), so fragment (i, j) is canvas
 * pixel (i, h - 1 - j) and the window's origin the canvas's lower-left
 * corner.  raster_canvas_row is that pixel's row; raster_canvas_point the
 * real point, raster_window_point its inverse; raster_window_rect the
 * canvas rectangle r in window coordinates (a glViewport or scissor box).
 */
int raster_canvas_row(int height, int y);
PointF raster_canvas_point(int height, double xw, double yw);
PointF raster_window_point(int height, double x, double y);
Rect raster_window_rect(int height, Rect r);

/* raster_canvas_sink writes into c (by the map above), bounded by c's clip rectangle. */
RasterSink raster_canvas_sink(Canvas *c);

/* raster_point draws one point of the point state, in the vertex's colour. */
void raster_point(const RasterState *s, const RasterSink *k, const RasterVertex *v);

/*
 * raster_line draws the half-open segment a-b: flat in colour flat, smooth
 * from a's colour to b's.  *counter is the stipple counter (0 for a new
 * segment; it runs on along a strip).
 */
void raster_line(const RasterState *s, const RasterSink *k, int64_t *counter,
                 const RasterVertex *a, const RasterVertex *b, uint32_t flat);

/* raster_triangle fills triangle t by point sampling (the polygon stipple applies). */
void raster_triangle(const RasterState *s, const RasterSink *k, const RasterVertex t[3],
                     uint32_t flat);

/* raster_polygon draws the closed polygon v[0..n-1] (a triangle, a quad or a polygon) by the polygon mode. */
void raster_polygon(const RasterState *s, const RasterSink *k, const RasterVertex *v, size_t n,
                    uint32_t flat);

#endif
