#ifndef CGLAB_ZOOM_H
#define CGLAB_ZOOM_H

/*
 * The pixel-grid magnifier every lab shares.
 *
 * A square panel shows a region of the lab's picture at an integer factor
 * (ZOOM_MIN..ZOOM_MAX): canvas pixel (x, y) is the factor x factor square
 * whose top-left corner is panel.x0 + (x - left) * factor, with a one-pixel
 * grid line along its right and bottom edges.  Over the grid a lab draws the
 * ideal geometry in exact coordinates (a pixel's centre (x, y) maps to the
 * middle of its square) and marks the current step's decisions, each with a
 * shape as well as a colour: a filled square is a chosen pixel, a hollow
 * square a candidate that was rejected, a cross the midpoint being tested.
 * The colours come from the Okabe-Ito palette (theme.h), which stays
 * distinct for the common colour-vision deficiencies.
 *
 * Input (zoom_event): the wheel and [ ] change the factor, Shift+arrows and
 * a middle-button drag pan (which stops following the step), z toggles it
 * (the lab binds z; zoom_toggle).  While it follows, the lab centres it on
 * the current step with zoom_follow.
 */

#include <stdbool.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "labs/lab.h"
#include "ui/zoom_factors.h"

enum { ZOOM_MIN = 4, ZOOM_MAX = 32, ZOOM_DEFAULT = 12 };


typedef struct {
	bool on;
	int factor;
	int cx, cy;      /* the canvas pixel at the middle of the panel */
	bool follow;     /* centre on the current step (cleared by panning) */
	bool dragging;   /* a middle-button pan is under way */
	int drag_x, drag_y, drag_cx, drag_cy;
} Zoom;

/* Where the panel is and what it shows, fixed for one frame. */
typedef struct ZoomView {
	Rect panel;
	int factor;
	int left, top; /* the canvas pixel whose square starts at the panel's corner */
} ZoomView;

typedef enum {
	ZOOM_CHOSEN,   /* filled square: the pixel this step plots */
	ZOOM_REJECTED, /* hollow square: a candidate it did not take */
	ZOOM_CURRENT,  /* thick hollow square: the step's current pixel */
} ZoomMark;

void zoom_init(Zoom *z);

/* zoom_toggle turns the magnifier on (following, centred on (x, y)) or off. */
void zoom_toggle(Zoom *z, int x, int y);

/*
 * zoom_event handles the magnifier's own input while it is on; it returns
 * true when it used the event (the lab then ignores it).
 */
bool zoom_event(Zoom *z, const Event *ev);

/*
 * zoom_pixel_at is the canvas pixel whose square is under panel point
 * (x, y) in view v; false when (x, y) is outside the panel.
 */
bool zoom_pixel_at(const ZoomView *v, int x, int y, Point *pixel);

/* zoom_centre centres the magnifier on canvas pixel (x, y) and stops it following. */
void zoom_centre(Zoom *z, int x, int y);

/* zoom_follow centres a following magnifier on canvas pixel (x, y). */
void zoom_follow(Zoom *z, int x, int y);

/*
 * zoom_panel is the panel for a canvas of width x height: a square against
 * the right edge, as large as half the width and the height allow, below
 * the caption.
 */
Rect zoom_panel(int width, int height);

/* zoom_view fixes the mapping for one frame. */
ZoomView zoom_view(const Zoom *z, Rect panel);

/*
 * zoom_cells is how many canvas pixels the view shows across and down, a
 * partial last column and row included (the panel need not be a multiple
 * of the factor); zoom_whole_cells counts only the squares wholly inside
 * the panel, where something drawn unclipped in a square stays in it.
 */
void zoom_cells(const ZoomView *v, int *cols, int *rows);
void zoom_whole_cells(const ZoomView *v, int *cols, int *rows);

/*
 * zoom_draw_pixels draws the region of src that the view shows into dst's
 * panel, with its frame and grid.  src and dst may be the same canvas: the
 * region is first copied to scratch (cols * rows pixels, zoom_cells), since
 * the panel may cover the region it magnifies.  Pixels outside src show as
 * the background.
 */
void zoom_draw_pixels(const ZoomView *v, const Canvas *src, uint32_t *scratch, Canvas *dst);

/* zoom_to_panel maps a canvas point (pixel centres at integers) to the panel. */
PointF zoom_to_panel(const ZoomView *v, PointF p);

/* The ideal geometry over the grid, clipped to the panel. */
void zoom_ideal_segment(const ZoomView *v, Canvas *dst, PointF a, PointF b, uint32_t color);
void zoom_ideal_circle(const ZoomView *v, Canvas *dst, PointF centre, double r, uint32_t color);
/* zoom_ideal_ellipse: half-width rx, half-height ry (either may be 0: a segment). */
void zoom_ideal_ellipse(const ZoomView *v, Canvas *dst, PointF centre, double rx, double ry,
                        uint32_t color);
/* zoom_ideal_polyline joins p[0..n-1] (and p[n-1] to p[0] when closed). */
void zoom_ideal_polyline(const ZoomView *v, Canvas *dst, const PointF *p, size_t n, bool closed,
                         uint32_t color);

/* zoom_mark marks canvas pixel (x, y); zoom_midpoint crosses a real point. */
void zoom_mark(const ZoomView *v, Canvas *dst, int x, int y, ZoomMark kind, uint32_t color);
void zoom_midpoint(const ZoomView *v, Canvas *dst, PointF p, uint32_t color);

/* zoom_label writes "zoom 12x at (x, y)" for the status line. */
void zoom_label(const Zoom *z, char *buf, size_t len);

#endif
