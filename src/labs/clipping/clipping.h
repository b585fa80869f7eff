#ifndef CGLAB_CLIPPING_H
#define CGLAB_CLIPPING_H

/*
 * The Clipping lab's state, shared by its files: clipping.c (input, the
 * choices), clipping_draw.c (the world and viewport panels) and
 * clipping_steps.c (stepping the last item).
 *
 * The clip window is always a convex polygon win_poly in lab coordinates
 * (integral, y up): the rectangle win's corners anticlockwise from the
 * bottom-left (clip_sh_rect's order) while win_rect, or a clicked convex
 * polygon, whose bounding box win then is.  A pixel belongs to the window
 * when its centre lies in the closed polygon; a clipped line lights the
 * whole line's pixels that do (or, exterior, that do not).
 */

#include <stdbool.h>
#include <stddef.h>

#include "cglab/clip.h"
#include "cglab/font.h"
#include "cglab/xform.h"
#include "labs/lab.h"
#include "ui/plane.h"
#include "ui/polyedit.h"
#include "ui/prompt.h"
#include "ui/theme.h"

typedef enum { TOOL_LINE, TOOL_POLYGON, TOOL_WINDOW, TOOL_CONVEX } Tool;
typedef enum { CLIP_COHEN_SUTHERLAND, CLIP_LIANG_BARSKY, CLIP_CYRUS_BECK } LineClipper;

/*
 * What the pointer is in the middle of, one thing at a time: the tools
 * start these, and Escape or Undo ends each in its own way.
 */
typedef enum {
	ENTRY_IDLE,        /* nothing half done */
	ENTRY_LINE,        /* a line's first point is set: start */
	ENTRY_POLYGON,     /* a polygon's vertices are being clicked: current */
	ENTRY_CONVEX,      /* a convex window's vertices are being clicked: current */
	ENTRY_DRAG_NEW,    /* dragging out a new window from drag_from */
	ENTRY_DRAG_MOVE,   /* moving the window */
	ENTRY_DRAG_RESIZE, /* moving its bottom-right corner */
	ENTRY_VP_NEW,      /* dragging out a new viewport from drag_from (device pixels) */
	ENTRY_VP_MOVE,     /* moving the viewport */
	ENTRY_VP_RESIZE,   /* moving its bottom-right corner */
} Entry;

typedef enum { ITEM_LINE, ITEM_POLY } ItemKind;

typedef struct {
	PointF *v; /* on the heap */
	size_t n;
} Poly;

typedef struct {
	PointF a, b;
} Line;

typedef struct {
	int width, height;
	int world_w;     /* the world panel's width; the viewport panel is to its right */
	Plane plane;     /* of the world panel */
	Rect vp;         /* the viewport in device pixels, inside clipping_viewport_room() */
	bool vp_set;     /* the user placed it (else it follows the panel's size) */
	bool keep_aspect;
	int tool;        /* Tool */
	int clipper;     /* LineClipper */
	int sh_order;    /* ClipShOrder: a rectangle's edges for Sutherland-Hodgman */
	bool clip_on;
	bool exterior;   /* keep what lies outside the window */
	ClipRect win;    /* lab coordinates, integral; the polygon's bounding box */
	bool win_rect;
	PointF win_poly[CLIP_SH_MAX_STAGES];
	size_t win_n;
	Entry entry;
	Point drag_from;
	ClipRect drag_win;
	PointF drag_poly[CLIP_SH_MAX_STAGES]; /* the window as the drag began */
	size_t drag_n;
	bool drag_rect;
	Rect drag_vp;
	Line *lines;    /* the lists, on the heap */
	size_t nlines, lines_cap;
	PointF start;
	Poly *polys;
	size_t npolys, polys_cap;
	ItemKind *order; /* the kinds of the items, in the order added */
	size_t nitems, order_cap;
	PolyEdit current;
	Prompt prompt;  /* a typed viewport, window, line or polygon */
	Point pointer;  /* lab coordinates */
	char message[128];
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
} Clipping;

/* The line clipper in use: Cyrus-Beck whenever the window is not a rectangle. */
LineClipper clipping_line_clipper(const Clipping *s);
extern const char *const clipping_clipper_names[3];

/*
 * clipping_sh clips v[0..n-1] by the window, Sutherland-Hodgman's stages:
 * a rectangle's edges in the order chosen, a convex window's in its own.
 */
bool clipping_sh(const Clipping *s, const PointF *v, size_t n, ClipShResult *r);

/* Lab point to device pixel (rounded). */
Point clipping_dev(const Clipping *s, PointF q);

/* Whether the pixel whose centre is lab point q belongs to the window. */
bool clipping_in_window(const Clipping *s, PointF q);

/*
 * The viewport panel: right of the world panel, the whole height.  The
 * viewport's room in it: below the panel's title, a pixel in from its
 * edges so that the viewport's frame always shows; a typed viewport's x, y
 * are pixels from the room's top-left corner.
 */
enum { CLIPPING_ROOM_TOP = THEME_CAPTION_Y + FONT_CELL_H + 5 };
Rect clipping_viewport_panel(const Clipping *s);
Rect clipping_viewport_room(const Clipping *s);

/*
 * The viewport panel's frame, the one its formula is computed and printed
 * in: pixel centres, x right and y up, from the room's lower-left pixel
 * (0, 0).  clipping_viewport_up is the viewport's pixel centres in it
 * (xvmin, yvmin) - (xvmax, yvmax); clipping_panel_pixel the device pixel of
 * a panel point (each coordinate rounded to nearest, halves up, first);
 * clipping_panel_to_device that map as a matrix (unrounded).
 */
ClipRect clipping_viewport_up(const Clipping *s);
Point clipping_panel_pixel(const Clipping *s, PointF q);
Mat3 clipping_panel_to_device(const Clipping *s);

/*
 * The window-to-viewport mapping into the panel's frame: the window's
 * bounding box onto the viewport's pixel centres, xv = xvmin + (xw - xwmin)
 * sx, yv = yvmin + (yw - ywmin) sy, or, keeping the aspect ratio, onto the
 * largest box of the window's shape centred in it (sx = sy).  *target (may
 * be NULL) is that box: the xvmin .. yvmax of the formula.
 */
Mat3 clipping_mapping(const Clipping *s, ClipRect *target);

/* The world panel's labels go below its caption's two lines, so no text covers another. */
enum { CLIPPING_LABEL_TOP = THEME_CAPTION_Y + 2 * FONT_CELL_H + 4 };

/*
 * clipping_label_box places a w x h label near anchor inside bounds: below
 * right of it, else below left, above right, above left, and at last pushed
 * inside; so a label is never cut off at a panel's edge.
 */
Rect clipping_label_box(Rect bounds, Point anchor, int gap, int w, int h);

/*
 * The two panels (clipping_draw.c).  step is -1 but while the last item is
 * stepped, and then the world shows only what its first step steps
 * computed: a polygon, Sutherland-Hodgman's stage step (its input clipped
 * by the window's first step edges, the next edge marked; 0..n, n its
 * result, the caption naming Sutherland-Hodgman); a line (0..n - 1, -1
 * when done), not its clipped pixels, only the crossings found so far and,
 * under Cohen-Sutherland, its outcodes from step 1 on.  The viewport, with
 * hide, leaves the last item (and its clipped vertices) out.
 */
void clipping_draw_world(Clipping *s, Canvas *c, long step);
void clipping_draw_viewport(Clipping *s, Canvas *c, bool hide);

/* Stepping the lab's last item (clipping_steps.c). */
extern const LabSteps clipping_steps;

#endif
