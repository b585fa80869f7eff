/*
 * Lab 5, Clipping, window and viewport: the input and the choices.
 *
 * The left panel is the world, with a clip window; the right panel shows the
 * clipped picture mapped from the window onto a viewport, which is dragged
 * (moved, resized) or typed, with the mapping's numbers.  Lines are drawn
 * with two clicks and clipped by Cohen-Sutherland, Liang-Barsky or
 * Cyrus-Beck, each endpoint labelled with its outcode; polygons are drawn
 * with clicks (polyedit.h: Enter, a click on the first vertex or a double
 * click closes) and clipped by Sutherland-Hodgman.  The window is dragged
 * out, moved or resized with the Window tool, or clicked as any convex
 * polygon with the Convex window tool; exterior clipping keeps what lies
 * outside it.  Everything re-clips live.  clipping.h has the state,
 * clipping_draw.c the pictures, clipping_steps.c the stepping.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "labs/clipping/clipping.h"
#include "ui/grow.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Lines: two clicks.  Polygons: clicks; Enter, a click on the first vertex or\n"
	"a double click closes.  Window tool: drag out a new window, drag inside it\n"
	"to move it, drag its bottom-right corner to resize.  Convex window: click\n"
	"its vertices, Enter closes (lines then clip by Cyrus-Beck).  Viewport: drag\n"
	"in the right panel (inside moves, the corner resizes) or type it (v).\n"
	"W, L and G type a window, a line or a polygon in lab coordinates (y up).\n"
	"Exterior keeps what lies outside the window.";

enum {
	GRAB = 6, /* pixels from the window's corner that resize it */
	VP_MIN = 8, /* the smallest viewport side, pixels */
};

const char *const clipping_clipper_names[3] = {"Cohen-Sutherland", "Liang-Barsky", "Cyrus-Beck"};

LineClipper clipping_line_clipper(const Clipping *s)
{
	return s->win_rect ? (LineClipper)s->clipper : CLIP_CYRUS_BECK;
}

Rect clipping_viewport_panel(const Clipping *s)
{
	return (Rect){s->world_w + 1, 0, s->width, s->height};
}

Rect clipping_viewport_room(const Clipping *s)
{
	return (Rect){s->world_w + 2, CLIPPING_ROOM_TOP, s->width - 1, s->height - 1};
}

/* The viewport the panel starts with: its width, a 4:3 box, below the title. */
static Rect default_viewport(const Clipping *s)
{
	Rect p = clipping_viewport_room(s);
	int x0 = p.x0 + 10, x1 = p.x1 - 11;
	int vw = x1 - x0 > VP_MIN ? x1 - x0 : VP_MIN;
	return (Rect){x0, p.y0 + 16, x0 + vw, p.y0 + 16 + vw * 3 / 4};
}

/* Keeps r inside the room, at least VP_MIN a side. */
static Rect fit_viewport(const Clipping *s, Rect r)
{
	Rect p = clipping_viewport_room(s);
	int w = r.x1 - r.x0, h = r.y1 - r.y0;
	int pw = p.x1 - p.x0, ph = p.y1 - p.y0;
	w = w < VP_MIN ? VP_MIN : w > pw ? pw : w;
	h = h < VP_MIN ? VP_MIN : h > ph ? ph : h;
	int x = r.x0 < p.x0 ? p.x0 : r.x0 + w > p.x1 ? p.x1 - w : r.x0;
	int y = r.y0 < p.y0 ? p.y0 : r.y0 + h > p.y1 ? p.y1 - h : r.y0;
	return (Rect){x, y, x + w, y + h};
}

static void layout(Clipping *s, int w, int h)
{
	s->width = w;
	s->height = h;
	s->world_w = w * 5 / 8;
	s->plane = plane_make(s->world_w, h);
	s->vp = s->vp_set ? fit_viewport(s, s->vp) : default_viewport(s);
}

/* The window becomes the rectangle w: its corners as clip_sh_rect takes them. */
static void set_rect_window(Clipping *s, ClipRect w)
{
	s->win = w;
	s->win_rect = true;
	s->win_n = 4;
	s->win_poly[0] = (PointF){w.xmin, w.ymin};
	s->win_poly[1] = (PointF){w.xmax, w.ymin};
	s->win_poly[2] = (PointF){w.xmax, w.ymax};
	s->win_poly[3] = (PointF){w.xmin, w.ymax};
}

/* The window becomes the convex polygon v[0..n-1], win its bounding box. */
static void set_convex_window(Clipping *s, const PointF *v, size_t n)
{
	s->win_rect = false;
	s->win_n = n;
	memmove(s->win_poly, v, n * sizeof *v);
	s->win = (ClipRect){v[0].x, v[0].y, v[0].x, v[0].y};
	for (size_t i = 1; i < n; i++) {
		s->win.xmin = fmin(s->win.xmin, v[i].x);
		s->win.xmax = fmax(s->win.xmax, v[i].x);
		s->win.ymin = fmin(s->win.ymin, v[i].y);
		s->win.ymax = fmax(s->win.ymax, v[i].y);
	}
}

bool clipping_sh(const Clipping *s, const PointF *v, size_t n, ClipShResult *r)
{
	return clip_sh_order(v, n, s->win_poly, s->win_n,
	                     s->win_rect ? clip_sh_orders[s->sh_order].edge : NULL, r);
}

bool clipping_in_window(const Clipping *s, PointF q)
{
	/* The rectangle's own test: the same closed region, and exact while a drag makes it flat. */
	if (s->win_rect)
		return q.x >= s->win.xmin && q.x <= s->win.xmax && q.y >= s->win.ymin && q.y <= s->win.ymax;
	return clip_convex_contains(s->win_poly, s->win_n, q);
}

Point clipping_dev(const Clipping *s, PointF q)
{
	return plane_to_device(&s->plane, (int)floor(q.x + 0.5), (int)floor(q.y + 0.5));
}

/*
 * The viewport in the panel's frame: pixel centres, x right and y up from
 * the room's lower-left pixel, so that the window's ymin (its bottom) goes
 * to the viewport's bottom with the textbook's yv = yvmin + (yw - ywmin) sy.
 */
ClipRect clipping_viewport_up(const Clipping *s)
{
	Rect v = s->vp, room = clipping_viewport_room(s);
	return (ClipRect){v.x0 - room.x0, room.y1 - v.y1, v.x1 - 1 - room.x0, room.y1 - 1 - v.y0};
}

Point clipping_panel_pixel(const Clipping *s, PointF q)
{
	Rect room = clipping_viewport_room(s);
	double x = fmax(fmin(floor(q.x + 0.5), 1e6), -1e6), y = fmax(fmin(floor(q.y + 0.5), 1e6), -1e6);
	return (Point){room.x0 + (int)x, room.y1 - 1 - (int)y};
}

Mat3 clipping_panel_to_device(const Clipping *s)
{
	Rect room = clipping_viewport_room(s);
	return (Mat3){{{1, 0, room.x0}, {0, -1, room.y1 - 1}, {0, 0, 1}}};
}

Mat3 clipping_mapping(const Clipping *s, ClipRect *target)
{
	ClipRect t = clipping_viewport_up(s);
	double ww = s->win.xmax - s->win.xmin, wh = s->win.ymax - s->win.ymin;
	if (s->keep_aspect && ww > 0 && wh > 0) {
		/* One scale, the smaller; the box of the window's shape centred in the viewport. */
		double sc = fmin((t.xmax - t.xmin) / ww, (t.ymax - t.ymin) / wh);
		double cx = (t.xmin + t.xmax) / 2, cy = (t.ymin + t.ymax) / 2;
		t = (ClipRect){cx - ww * sc / 2, cy - wh * sc / 2, cx + ww * sc / 2, cy + wh * sc / 2};
	}
	if (target)
		*target = t;
	return clip_window_to_viewport(s->win, t);
}

Rect clipping_label_box(Rect bounds, Point anchor, int gap, int w, int h)
{
	int right = anchor.x + gap, left = anchor.x - gap - w;
	int below = anchor.y + gap / 2, above = anchor.y - gap / 2 - h;
	int x = right + w <= bounds.x1 ? right : left >= bounds.x0 ? left : right;
	int y = below + h <= bounds.y1 ? below : above >= bounds.y0 ? above : below;
	/* Pushed inside: a panel narrower than the label keeps its left part. */
	x = x + w > bounds.x1 ? bounds.x1 - w : x;
	y = y + h > bounds.y1 ? bounds.y1 - h : y;
	x = x < bounds.x0 ? bounds.x0 : x;
	y = y < bounds.y0 ? bounds.y0 : y;
	return (Rect){x, y, x + w, y + h};
}

/* Records that an item of kind was added; false if memory runs out. */
static bool note_item(Clipping *s, ItemKind kind)
{
	/* lab_grow's push, as every caller writes it (grow.h): typed, so not folded. */
	ItemKind *o = lab_grow(s->order, &s->order_cap, s->nitems, sizeof *o);
	if (!o)
		return false;
	s->order = o;
	s->order[s->nitems++] = kind;
	return true;
}

/* Keeps the line a-b; false, with the reason in refused, if memory runs out. */
static bool add_line(Clipping *s, PointF a, PointF b)
{
	Line *l = lab_grow(s->lines, &s->lines_cap, s->nlines, sizeof *l);
	if (l)
		s->lines = l;
	if (!l || !note_item(s, ITEM_LINE)) {
		s->refused = "out of memory: line refused";
		return false;
	}
	s->lines[s->nlines++] = (Line){a, b};
	s->done = true;
	return true;
}

/* Keeps the polygon v[0..n-1], a heap array the lab now owns (freed on failure). */
static bool keep_poly(Clipping *s, PointF *v, size_t n)
{
	Poly *p = lab_grow(s->polys, &s->polys_cap, s->npolys, sizeof *p);
	if (p)
		s->polys = p;
	if (!p || !note_item(s, ITEM_POLY)) {
		free(v);
		s->refused = "out of memory: polygon refused";
		return false;
	}
	s->polys[s->npolys++] = (Poly){v, n};
	s->done = true;
	return true;
}

static void forget_items(Clipping *s)
{
	for (size_t i = 0; i < s->npolys; i++)
		free(s->polys[i].v);
	s->nlines = s->npolys = s->nitems = 0;
}

static void destroy(void *self)
{
	Clipping *s = self;
	forget_items(s);
	free(s->lines);
	free(s->polys);
	free(s->order);
	polyedit_free(&s->current);
	free(s);
}

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Clipping *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	layout(s, width, height);
	s->clip_on = true;
	s->clipper = CLIP_COHEN_SUTHERLAND;
	int u = s->world_w < height ? s->world_w : height;
	set_rect_window(s, (ClipRect){-u / 4, -u / 5, u / 4, u / 5});
	/* The demo: lines in all the outcode regions and a concave polygon. */
	static const double demo[][4] = {{-0.45, -0.1, 0.4, 0.35}, {-0.4, 0.4, 0.1, -0.45},
	                                 {-0.2, 0.05, 0.15, -0.1}, {0.3, 0.45, 0.45, -0.2},
	                                 {-0.45, 0.3, -0.1, 0.45}};
	bool ok = true;
	for (size_t i = 0; i < sizeof demo / sizeof demo[0]; i++)
		ok = ok && add_line(s, (PointF){round(demo[i][0] * u), round(demo[i][1] * u)},
		                    (PointF){round(demo[i][2] * u), round(demo[i][3] * u)});
	static const double shape[][2] = {{-0.35, -0.35}, {0.05, -0.42}, {0.0, -0.05},
	                                  {0.33, -0.3}, {0.3, 0.1}, {-0.1, 0.32}};
	enum { NSHAPE = sizeof shape / sizeof shape[0] };
	PointF *v = malloc(NSHAPE * sizeof *v);
	for (size_t i = 0; v && i < NSHAPE; i++)
		v[i] = (PointF){round(shape[i][0] * u), round(shape[i][1] * u)};
	if (!ok || !v || !keep_poly(s, v, NSHAPE)) {
		destroy(s);
		return NULL;
	}
	s->done = false; /* the demo is no action of the user's */
	return s;
}

static bool in_world(const Clipping *s, int x)
{
	return x < s->world_w;
}

static void normalise(ClipRect *w)
{
	if (w->xmin > w->xmax) {
		double t = w->xmin; w->xmin = w->xmax; w->xmax = t;
	}
	if (w->ymin > w->ymax) {
		double t = w->ymin; w->ymin = w->ymax; w->ymax = t;
	}
}

/* The window as the drag began. */
static void restore_window(Clipping *s)
{
	if (s->drag_rect)
		set_rect_window(s, s->drag_win);
	else
		set_convex_window(s, s->drag_poly, s->drag_n);
}

/* Ends whatever was half done, keeping nothing of it. */
static void cancel_entry(Clipping *s)
{
	if (s->entry >= ENTRY_DRAG_NEW && s->entry <= ENTRY_DRAG_RESIZE)
		restore_window(s);
	if (s->entry >= ENTRY_VP_NEW)
		s->vp = s->drag_vp;
	polyedit_clear(&s->current);
	s->entry = ENTRY_IDLE;
}

/*
 * Whether f[0 .. n-1] (n >= 3) can be the window, a convex polygon of at
 * most CLIP_SH_MAX_STAGES vertices; if not, why into why.
 */
static bool convex_window_ok(const PointF *f, size_t n, char *why, size_t len)
{
	size_t at = 0;
	switch (n > CLIP_SH_MAX_STAGES ? CLIP_CONVEX_MANY : clip_convex_check(f, n, &at)) {
	case CLIP_CONVEX_OK:
		return true;
	case CLIP_CONVEX_CONCAVE:
		snprintf(why, len, "not convex at vertex %zu (%g, %g)", at + 1, f[at].x, f[at].y);
		break;
	case CLIP_CONVEX_CROSSING:
		snprintf(why, len, "not convex: the edges cross");
		break;
	case CLIP_CONVEX_FLAT:
		snprintf(why, len, "not a window: the vertices are on one line");
		break;
	case CLIP_CONVEX_MANY:
		snprintf(why, len, "a window has at most %d vertices", CLIP_SH_MAX_STAGES);
		break;
	case CLIP_CONVEX_FEW:
		snprintf(why, len, "a window needs at least three vertices");
		break;
	}
	return false;
}

/* The clicked vertices become the window if they make a convex polygon. */
static void close_convex(Clipping *s, const Point *v, size_t n)
{
	PointF f[CLIP_SH_MAX_STAGES];
	size_t m = n < CLIP_SH_MAX_STAGES ? n : CLIP_SH_MAX_STAGES;
	for (size_t i = 0; i < m; i++)
		f[i] = (PointF){v[i].x, v[i].y};
	if (convex_window_ok(f, n, s->message, sizeof s->message)) {
		set_convex_window(s, f, n);
		s->done = true;
		return;
	}
	size_t len = strlen(s->message);
	snprintf(s->message + len, sizeof s->message - len, ": the window is unchanged");
}

static void close_polygon(void *self, int unused)
{
	Clipping *s = self;
	(void)unused;
	if (s->entry != ENTRY_POLYGON && s->entry != ENTRY_CONVEX)
		return;
	bool convex = s->entry == ENTRY_CONVEX;
	s->entry = ENTRY_IDLE;
	if (!polyedit_closable(&s->current)) {
		polyedit_clear(&s->current);
		snprintf(s->message, sizeof s->message, "a %s needs at least three vertices",
		         convex ? "window" : "polygon");
		return;
	}
	size_t n;
	Point *v = polyedit_take(&s->current, &n);
	if (convex) {
		close_convex(s, v, n);
		free(v);
		return;
	}
	PointF *f = malloc(n * sizeof *f);
	if (!f) {
		free(v);
		s->refused = "out of memory: polygon refused";
		return;
	}
	for (size_t i = 0; i < n; i++)
		f[i] = (PointF){v[i].x, v[i].y};
	free(v);
	keep_poly(s, f, n);
}

static bool near_corner(int x, int y, int cx, int cy)
{
	return abs(x - cx) <= GRAB && abs(y - cy) <= GRAB;
}

/* A press in the viewport panel (device pixels): a new viewport, or move or resize it. */
static void press_viewport(Clipping *s, int x, int y)
{
	Rect v = s->vp;
	cancel_entry(s);
	s->drag_from = (Point){x, y};
	s->drag_vp = v;
	if (near_corner(x, y, v.x1 - 1, v.y1 - 1))
		s->entry = ENTRY_VP_RESIZE;
	else if (x >= v.x0 && x < v.x1 && y >= v.y0 && y < v.y1)
		s->entry = ENTRY_VP_MOVE;
	else
		s->entry = ENTRY_VP_NEW;
}

static void press(Clipping *s, Point p, int dx, int dy)
{
	if (!in_world(s, dx)) {
		if (dx > s->world_w)
			press_viewport(s, dx, dy);
		return;
	}
	PointF q = {p.x, p.y};
	switch (s->tool) {
	case TOOL_LINE:
		if (s->entry == ENTRY_LINE) {
			add_line(s, s->start, q);
			s->entry = ENTRY_IDLE;
		} else {
			cancel_entry(s);
			s->start = q;
			s->entry = ENTRY_LINE;
		}
		break;
	case TOOL_POLYGON:
	case TOOL_CONVEX: {
		Entry e = s->tool == TOOL_POLYGON ? ENTRY_POLYGON : ENTRY_CONVEX;
		if (s->entry != e)
			cancel_entry(s);
		s->entry = e;
		if (polyedit_press(&s->current, p, &s->refused))
			close_polygon(s, 0);
		s->done = !s->refused;
		break;
	}
	case TOOL_WINDOW: {
		ClipRect w = s->win;
		cancel_entry(s);
		s->drag_from = p;
		s->drag_win = w;
		memcpy(s->drag_poly, s->win_poly, s->win_n * sizeof *s->win_poly);
		s->drag_n = s->win_n;
		s->drag_rect = s->win_rect;
		if (s->win_rect && near_corner(p.x, p.y, (int)w.xmax, (int)w.ymin))
			s->entry = ENTRY_DRAG_RESIZE; /* the bottom-right corner */
		else if (clipping_in_window(s, q))
			s->entry = ENTRY_DRAG_MOVE;
		else {
			s->entry = ENTRY_DRAG_NEW;
			set_rect_window(s, (ClipRect){p.x, p.y, p.x, p.y});
		}
		break;
	}
	}
}

static void drag_window(Clipping *s, Point p)
{
	double dx = p.x - s->drag_from.x, dy = p.y - s->drag_from.y;
	ClipRect w = s->drag_win;
	ClipRect r;
	switch (s->entry) {
	case ENTRY_DRAG_NEW:
		r = (ClipRect){s->drag_from.x, s->drag_from.y, p.x, p.y};
		break;
	case ENTRY_DRAG_MOVE:
		if (!s->win_rect) {
			PointF v[CLIP_SH_MAX_STAGES];
			for (size_t i = 0; i < s->drag_n; i++)
				v[i] = (PointF){s->drag_poly[i].x + dx, s->drag_poly[i].y + dy};
			set_convex_window(s, v, s->drag_n);
			return;
		}
		r = (ClipRect){w.xmin + dx, w.ymin + dy, w.xmax + dx, w.ymax + dy};
		break;
	case ENTRY_DRAG_RESIZE:
		r = (ClipRect){w.xmin, w.ymin + dy, w.xmax + dx, w.ymax};
		break;
	default:
		return;
	}
	normalise(&r);
	set_rect_window(s, r);
}

/* Device pixel (x, y) drags the viewport. */
static void drag_viewport(Clipping *s, int x, int y)
{
	int dx = x - s->drag_from.x, dy = y - s->drag_from.y;
	Rect v = s->drag_vp;
	Point a = s->drag_from;
	switch (s->entry) {
	case ENTRY_VP_NEW:
		v = (Rect){a.x < x ? a.x : x, a.y < y ? a.y : y, (a.x > x ? a.x : x) + 1,
		           (a.y > y ? a.y : y) + 1};
		break;
	case ENTRY_VP_MOVE:
		v = (Rect){v.x0 + dx, v.y0 + dy, v.x1 + dx, v.y1 + dy};
		break;
	case ENTRY_VP_RESIZE:
		v.x1 = v.x1 + dx > v.x0 + VP_MIN ? v.x1 + dx : v.x0 + VP_MIN;
		v.y1 = v.y1 + dy > v.y0 + VP_MIN ? v.y1 + dy : v.y0 + VP_MIN;
		break;
	default:
		return;
	}
	s->vp = fit_viewport(s, v);
	s->vp_set = true;
}

static void release(Clipping *s)
{
	if (s->entry >= ENTRY_VP_NEW) {
		/* A click without dragging keeps the old viewport. */
		if (s->entry == ENTRY_VP_NEW &&
		    (s->vp.x1 - s->vp.x0 <= VP_MIN || s->vp.y1 - s->vp.y0 <= VP_MIN))
			s->vp = s->drag_vp;
		s->entry = ENTRY_IDLE;
		s->done = true;
		return;
	}
	if (s->entry < ENTRY_DRAG_NEW)
		return;
	/* A window needs some area: a click without dragging keeps the old one. */
	if (s->win.xmax - s->win.xmin < 2 || s->win.ymax - s->win.ymin < 2)
		restore_window(s);
	s->entry = ENTRY_IDLE;
	s->done = true; /* a new window: everything re-clips */
}

/*
 * The typed inputs, one prompt for each: what two clicks, a drag or the
 * polygon's clicks would give, as whole lab coordinates (y up), and the
 * viewport as x y width height in pixels from its room's top-left corner.
 */
enum { TYPED_VIEWPORT, TYPED_WINDOW, TYPED_LINE, TYPED_POLYGON, TYPED_CONVEX };

static void type_input(void *self, int what)
{
	static const struct {
		const char *question;
		int numbers;
	} ask[] = {
		[TYPED_VIEWPORT] = {NULL, 4},
		[TYPED_WINDOW] = {"Window xmin ymin xmax ymax:", 4},
		[TYPED_LINE] = {"Line x1 y1 x2 y2:", 4},
		[TYPED_POLYGON] = {"Polygon x1 y1 x2 y2 ...:", 0},
		[TYPED_CONVEX] = {"Convex window x1 y1 x2 y2 ...:", 0},
	};
	Clipping *s = self;
	cancel_entry(s);
	Rect p = clipping_viewport_room(s);
	char q[96];
	snprintf(q, sizeof q, "Viewport x y width height (room %d x %d):", p.x1 - p.x0, p.y1 - p.y0);
	prompt_open(&s->prompt, what == TYPED_VIEWPORT ? q : ask[what].question, ask[what].numbers,
	            what);
}

/* The typed viewport, if it lies in the room. */
static bool typed_viewport(Clipping *s, Prompt *pr)
{
	Rect p = clipping_viewport_room(s);
	const double *v = pr->values;
	int pw = p.x1 - p.x0, ph = p.y1 - p.y0;
	if (v[2] < VP_MIN || v[3] < VP_MIN || v[0] < 0 || v[1] < 0 || v[0] + v[2] > pw ||
	    v[1] + v[3] > ph || v[0] != floor(v[0]) || v[1] != floor(v[1]) || v[2] != floor(v[2]) ||
	    v[3] != floor(v[3])) {
		snprintf(pr->error, sizeof pr->error,
		         "whole pixels, at least %d a side, inside the %d x %d room", VP_MIN, pw, ph);
		return false;
	}
	s->vp = (Rect){p.x0 + (int)v[0], p.y0 + (int)v[1], p.x0 + (int)(v[0] + v[2]),
	               p.y0 + (int)(v[1] + v[3])};
	s->vp_set = true;
	s->done = true;
	return true;
}

static bool typed_input(void *self, Prompt *pr)
{
	Clipping *s = self;
	if (pr->tag == TYPED_VIEWPORT)
		return typed_viewport(s, pr);
	int v[PROMPT_MAX_VALUES];
	for (int i = 0; i < pr->count; i += 2) {
		static const char *const pair[] = {"xmin ymin", "xmax ymax"};
		char names[32];
		snprintf(names, sizeof names, "x%d y%d", i / 2 + 1, i / 2 + 1);
		if (!prompt_whole(pr, i, 2, -PROMPT_COORD_MAX, PROMPT_COORD_MAX,
		                  pr->tag == TYPED_WINDOW ? pair[i / 2] : names, v + i))
			return false;
	}
	s->message[0] = 0;
	s->refused = NULL;
	if (pr->tag == TYPED_WINDOW) {
		/* A drag's rule: a window has some area, at least 2 a side. */
		if (v[2] - v[0] < 2 || v[3] - v[1] < 2) {
			snprintf(pr->error, sizeof pr->error,
			         "a window needs xmax >= xmin + 2 and ymax >= ymin + 2");
			return false;
		}
		set_rect_window(s, (ClipRect){v[0], v[1], v[2], v[3]});
		s->done = true;
		return true;
	}
	if (pr->tag == TYPED_LINE)
		return add_line(s, (PointF){v[0], v[1]}, (PointF){v[2], v[3]}), true;
	size_t n = (size_t)pr->count / 2;
	if (pr->tag == TYPED_CONVEX) {
		/* The clicked window's rule: convex, and at most CLIP_SH_MAX_STAGES vertices. */
		PointF f[CLIP_SH_MAX_STAGES];
		for (size_t i = 0; i < n && i < CLIP_SH_MAX_STAGES; i++)
			f[i] = (PointF){v[2 * i], v[2 * i + 1]};
		if (!convex_window_ok(f, n, pr->error, sizeof pr->error))
			return false;
		set_convex_window(s, f, n);
		s->done = true;
		return true;
	}
	PointF *f = malloc(n * sizeof *f);
	if (!f) {
		s->refused = "out of memory: polygon refused";
		return true;
	}
	for (size_t i = 0; i < n; i++)
		f[i] = (PointF){v[2 * i], v[2 * i + 1]};
	keep_poly(s, f, n);
	return true;
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"Draw lines", 'l', 0, RADIO(Clipping, tool, TOOL_LINE)},
	{"Draw polygon", 'g', 0, RADIO(Clipping, tool, TOOL_POLYGON)},
	{"Set window", 'w', 0, RADIO(Clipping, tool, TOOL_WINDOW)},
	{"Convex window", 'k', 0, RADIO(Clipping, tool, TOOL_CONVEX)},
	SEPARATOR,
	{"Cohen-Sutherland", '1', 0, RADIO(Clipping, clipper, CLIP_COHEN_SUTHERLAND)},
	{"Liang-Barsky", '2', 0, RADIO(Clipping, clipper, CLIP_LIANG_BARSKY)},
	{"Cyrus-Beck", '3', 0, RADIO(Clipping, clipper, CLIP_CYRUS_BECK)},
	{"Clip", 'c', 0, TOGGLE(Clipping, clip_on)},
	{"Exterior", 'x', 0, TOGGLE(Clipping, exterior)},
	SEPARATOR,
	{"Edges bottom, right, top, left", '5', 0, RADIO(Clipping, sh_order, CLIP_SH_BRTL)},
	{"Edges left, right, bottom, top (Hearn & Baker)", '6', 0, RADIO(Clipping, sh_order, CLIP_SH_LRBT)},
	{"Edges left, top, right, bottom", '7', 0, RADIO(Clipping, sh_order, CLIP_SH_LTRB)},
	SEPARATOR,
	{"Type viewport", 'v', 0, ACTION(type_input, TYPED_VIEWPORT)},
	{"Keep aspect ratio", 'a', 0, TOGGLE(Clipping, keep_aspect)},
	SEPARATOR,
	{"Close polygon", KEY_RETURN, 0, ACTION(close_polygon, 0)},
	SEPARATOR,
	{"Type window", 'W', 0, ACTION(type_input, TYPED_WINDOW)},
	{"Type line", 'L', 0, ACTION(type_input, TYPED_LINE)},
	{"Type polygon", 'G', 0, ACTION(type_input, TYPED_POLYGON)},
	{"Type convex window", 'K', 0, ACTION(type_input, TYPED_CONVEX)},
};

static bool on_motion(void *self, int x, int y)
{
	Clipping *s = self;
	s->pointer = plane_to_lab(&s->plane, x, y);
	if (s->entry >= ENTRY_VP_NEW)
		drag_viewport(s, x, y);
	else
		drag_window(s, s->pointer);
	return true;
}

static bool on_press(void *self, int x, int y)
{
	Clipping *s = self;
	s->message[0] = 0;
	s->refused = NULL;
	s->pointer = plane_to_lab(&s->plane, x, y);
	press(s, s->pointer, x, y);
	return true;
}

static bool on_release(void *self, int x, int y)
{
	(void)x;
	(void)y;
	release(self);
	return true;
}

static bool on_key(void *self, unsigned key, unsigned mods)
{
	Clipping *s = self;
	(void)mods;
	if (s->prompt.active) {
		prompt_answer(&s->prompt, key, typed_input, s);
		return true;
	}
	if (key == KEY_ESCAPE) {
		if (s->entry < ENTRY_DRAG_NEW)
			cancel_entry(s);
		return true;
	}
	if (key == KEY_KP_ENTER) {
		close_polygon(s, 0);
		return true;
	}
	return false;
}

static bool captures_keys(const void *self)
{
	return ((const Clipping *)self)->prompt.active;
}

static bool on_resize(void *self, int width, int height)
{
	layout(self, width, height);
	return true;
}

static bool clear(void *self)
{
	Clipping *s = self;
	cancel_entry(s);
	forget_items(s);
	s->message[0] = 0;
	s->prompt.active = false;
	return true;
}

/*
 * pose (lab.h): the task's window typed as a rectangle and its segment
 * typed, clipped by the task's clipper, or its polygon typed, clipped
 * round the window from the bottom (Sutherland-Hodgman's bottom, right,
 * top, left: --trace's order); inside, not exterior, in lab coordinates
 * (y up, as the trace's).  Its table is the key's.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Clipping *s = self;
	clear(s);
	s->refused = NULL;
	s->clip_on = true;
	s->exterior = false;
	set_rect_window(s, (ClipRect){t->xmin, t->ymin, t->xmax, t->ymax});
	if (t->algo != EXERCISE_SUTHERLAND_HODGMAN) {
		s->tool = TOOL_LINE;
		s->clipper = t->algo == EXERCISE_LIANG_BARSKY ? CLIP_LIANG_BARSKY : CLIP_COHEN_SUTHERLAND;
		return add_line(s, (PointF){t->x0, t->y0}, (PointF){t->x1, t->y1});
	}
	s->tool = TOOL_POLYGON;
	s->sh_order = CLIP_SH_BRTL;
	PointF *f = malloc((size_t)t->npoly * sizeof *f);
	if (!f) {
		s->refused = "out of memory: polygon refused";
		return false;
	}
	for (int i = 0; i < t->npoly; i++)
		f[i] = (PointF){t->px[i], t->py[i]};
	return keep_poly(s, f, (size_t)t->npoly);
}

static void draw(void *self, Canvas *c)
{
	Clipping *s = self;
	clipping_draw_world(s, c, -1);
	clipping_draw_viewport(s, c, false);
	prompt_draw(&s->prompt, c);
}

static const char *refusal(const void *self)
{
	return ((const Clipping *)self)->refused;
}

static LabProgress progress(void *self)
{
	Clipping *s = self;
	return lab_progress(&s->done, s->entry == ENTRY_IDLE && !s->prompt.active);
}

static void status(const void *self, char *buf, size_t len)
{
	const Clipping *s = self;
	static const char *const hints[] = {"click two points for a line",
	                                    "click vertices; Enter closes",
	                                    "drag a window; drag inside to move, the corner to resize",
	                                    "click a convex window's vertices; Enter closes"};
	PointF at = {s->pointer.x, s->pointer.y};
	char code[16] = "inside";
	if (s->win_rect) {
		memcpy(code, "outcode ", 8);
		clip_outcode_string(clip_outcode(s->win, at), code + 8);
	} else if (!clipping_in_window(s, at)) {
		snprintf(code, sizeof code, "outside");
	}
	const char *hint = s->prompt.active ? (s->prompt.tag == TYPED_VIEWPORT
	                                           ? "type the viewport; Enter sets it, Escape cancels"
	                                           : "type the numbers; Enter sets them, Escape cancels")
	                   : s->entry >= ENTRY_VP_NEW ? "drag the viewport"
	                                              : hints[s->tool];
	/* The clipper of the last item, the one Right steps: polygons are always Sutherland-Hodgman's. */
	bool polygon = s->nitems > 0 && s->order[s->nitems - 1] == ITEM_POLY;
	char sh[64] = "Sutherland-Hodgman";
	if (s->win_rect && s->sh_order != CLIP_SH_BRTL)
		snprintf(sh, sizeof sh, "Sutherland-Hodgman (%s)", clip_sh_orders[s->sh_order].word);
	snprintf(buf, len, "%s%s | (%d, %d) %s | %s",
	         polygon ? sh : clipping_clipper_names[clipping_line_clipper(s)],
	         s->exterior ? ", exterior" : "",
	         s->pointer.x, s->pointer.y, code, hint);
}

const Lab lab_clipping = {
	.number = 5, .name = "clipping", .title = "Clipping",
	.summary = "Cohen-Sutherland, Liang-Barsky, Cyrus-Beck and Sutherland-Hodgman; window to viewport.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .press = on_press, .release = on_release,
	.motion = on_motion, .key = on_key, .resize = on_resize, .captures_keys = captures_keys,
	.steps = &clipping_steps, .pose = pose_task,
	.poses = 1u << EXERCISE_COHEN_SUTHERLAND | 1u << EXERCISE_LIANG_BARSKY |
	         1u << EXERCISE_SUTHERLAND_HODGMAN,
};
