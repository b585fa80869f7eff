/*
 * Lab 3, Circles: the midpoint (Bresenham) circle and objects built of it.
 *
 * A left click sets the centre; dragging, or moving and clicking again, sets
 * the radius, and the circle follows the pointer meanwhile.  The object
 * (a circle, a triangle with its inscribed and circumscribed circles, or
 * concentric circles) is drawn from that centre and radius, and, as the
 * syllabus asks, in all four quadrants: at (+-x, +-y) of the clicked centre.
 * Show octant marks the first octant's pixels, whose mirror images make the
 * rest of each circle.
 */

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "cglab/circle.h"
#include "cglab/circle_bresenham.h"
#include "cglab/exercise.h"
#include "cglab/trace_circle.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "ui/caption.h"
#include "ui/grow.h"
#include "labs/lab.h"
#include "ui/plane.h"
#include "ui/prompt.h"
#include "ui/question.h"
#include "ui/runview.h"
#include "ui/theme.h"
#include "ui/zoom.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Click the centre; drag, or click again, for the radius.  Escape cancels.\n"
	"Type centre and radius (t) takes x y r in lab coordinates instead.\n"
	"With All quadrants the object is drawn at (x, y), (-x, y), (x, -y), (-x, -y).\n"
	"Show octant marks the pixels the algorithm computes; symmetry gives the rest.\n"
	"Bresenham circle: d_0 = 3 - 2r; since d = 2p + 1 it always picks the same\n"
	"pixels as the midpoint circle (p_0 = 1 - r): compare their trace tables.";

typedef enum { OBJ_CIRCLE, OBJ_TRIANGLE, OBJ_CONCENTRIC } ObjectKind;

typedef struct {
	ObjectKind kind;
	Point centre; /* lab coordinates */
	int r;
	bool quadrants, filled;
	bool bresenham; /* drawn with Bresenham's circle (d = 3 - 2r) */
} Object;

typedef struct {
	PlaneView view;  /* first: the plane and the pointer (plane.h) */
	int kind;        /* ObjectKind */
	bool quadrants, octant, filled;
	bool placing;    /* the centre is set, the radius follows the pointer */
	bool dragging;   /* the button is still held since the centre click */
	Point centre;
	Object *objects; /* on the heap */
	size_t n, cap;
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
	int algo;        /* 0 the midpoint circle, 1 Bresenham's circle */
	StudentRun *shown; /* a --check case shown instead of the objects until Clear, or NULL */
	Prompt prompt; /* Type centre and radius: x y r */
} Circles;

static const char *const kind_names[] = {"circle", "triangle with circles", "concentric circles"};

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Circles *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.plane = plane_make(width, height);
	s->kind = OBJ_CIRCLE;
	s->quadrants = true;
	return s;
}

static void destroy(void *self)
{
	Circles *s = self;
	studentrun_free(s->shown);
	free(s->objects);
	free(s);
}

/* v rounded already, as an int: saturated (a vertex that far is off every canvas). */
static int to_int(double v)
{
	return v >= INT_MAX ? INT_MAX : v <= INT_MIN ? INT_MIN : (int)v;
}

static int radius_to(Point c, Point p)
{
	double dx = (double)p.x - c.x, dy = (double)p.y - c.y; /* exact: no int overflow */
	double r = floor(sqrt(dx * dx + dy * dy) + 0.5);
	return r > 1e9 ? 1000000000 : (int)r;
}

/* Adds the current object at centre with radius r. */
static void place_at(Circles *s, Point centre, int r)
{
	Object *o = lab_grow(s->objects, &s->cap, s->n, sizeof *o);
	if (o) {
		s->objects = o;
		s->objects[s->n++] = (Object){s->kind, centre, r, s->quadrants, s->filled, s->algo == 1};
		s->done = true;
	} else {
		s->refused = "out of memory: object refused";
	}
	s->placing = s->dragging = false;
}

/* The object at the clicked centre, its radius to the pointer. */
static void place(Circles *s)
{
	place_at(s, s->centre, radius_to(s->centre, s->view.pointer));
}

/* Type centre and radius: the object the clicks on those lab pixels would draw. */
static void type_circle(void *self, int unused)
{
	Circles *s = self;
	(void)unused;
	s->placing = s->dragging = false;
	prompt_open(&s->prompt, "Centre x y and radius r:", 3, 0);
}

static bool typed_circle(void *self, Prompt *p)
{
	Circles *s = self;
	if (s->shown) {
		snprintf(p->error, sizeof p->error, "a --check case is shown: Clear it first");
		return false;
	}
	int v[3];
	if (!prompt_whole(p, 0, 2, -PROMPT_COORD_MAX, PROMPT_COORD_MAX, "x y", v) ||
	    !prompt_whole(p, 2, 1, 0, PROMPT_COORD_MAX, "r", v + 2))
		return false;
	s->refused = NULL;
	place_at(s, (Point){v[0], v[1]}, v[2]);
	return true;
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"Circle", '1', 0, RADIO(Circles, kind, OBJ_CIRCLE)},
	{"Triangle with circles", '2', 0, RADIO(Circles, kind, OBJ_TRIANGLE)},
	{"Concentric circles", '3', 0, RADIO(Circles, kind, OBJ_CONCENTRIC)},
	SEPARATOR,
	{"All quadrants", 'a', 0, TOGGLE(Circles, quadrants)},
	{"Show octant", 'o', 0, TOGGLE(Circles, octant)},
	{"Filled", 'f', 0, TOGGLE(Circles, filled)},
	SEPARATOR,
	{"Midpoint circle", 'm', 0, RADIO(Circles, algo, 0)},
	{"Bresenham circle", 'b', 0, RADIO(Circles, algo, 1)},
	SEPARATOR,
	{"Type centre and radius", 't', 0, ACTION(type_circle, 0)},
};

static bool press(void *self, int x, int y)
{
	Circles *s = self;
	if (s->shown)
		return false; /* a shown case takes no objects: Clear first */
	s->view.pointer = plane_to_lab(&s->view.plane, x, y);
	s->refused = NULL;
	if (!s->placing) {
		s->centre = s->view.pointer;
		s->placing = s->dragging = true;
	} else {
		place(s);
	}
	return true;
}

static bool release(void *self, int x, int y)
{
	Circles *s = self;
	if (!s->dragging)
		return false;
	s->view.pointer = plane_to_lab(&s->view.plane, x, y);
	s->dragging = false;
	/* A release away from the centre ends a drag; at the centre it was a click. */
	if (radius_to(s->centre, s->view.pointer) > 0)
		place(s);
	return true;
}

static bool on_key(void *self, unsigned key, unsigned mods)
{
	Circles *s = self;
	(void)mods;
	if (s->prompt.active) {
		prompt_answer(&s->prompt, key, typed_circle, s);
		return true;
	}
	if (key != KEY_ESCAPE || !s->placing)
		return false;
	s->placing = s->dragging = false;
	return true;
}

static bool clear(void *self)
{
	Circles *s = self;
	studentrun_free(s->shown);
	s->shown = NULL;
	s->n = 0;
	s->placing = s->dragging = false;
	s->prompt.active = false;
	return true;
}

/*
 * pose (lab.h): the task's circle, centred at the lab's origin as the task
 * says, a plain circle (not filled) by the task's algorithm, All quadrants
 * as chosen (at the origin its four copies are one); its table is the key's.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Circles *s = self;
	clear(s);
	s->kind = OBJ_CIRCLE;
	s->filled = false;
	s->algo = t->algo == EXERCISE_BRESENHAM_CIRCLE ? 1 : 0;
	s->refused = NULL;
	place_at(s, (Point){0, 0}, t->r);
	return s->refused == NULL;
}

static void ring(Canvas *c, Point d, int r, bool filled, bool bresenham, uint32_t color)
{
	if (filled)
		circle_fill(c, d.x, d.y, r, color);
	if (bresenham)
		circle_bresenham_draw(c, d.x, d.y, r, filled ? THEME_TEXT : color);
	else
		circle_draw(c, d.x, d.y, r, filled ? THEME_TEXT : color);
}

/* One object centred on lab point q. */
static void draw_object(Canvas *c, const Plane *p, ObjectKind kind, Point q, int r, bool filled,
                        bool bres, uint32_t color)
{
	Point d = plane_to_device(p, q.x, q.y);
	switch (kind) {
	case OBJ_CIRCLE:
		ring(c, d, r, filled, bres, color);
		break;
	case OBJ_TRIANGLE: {
		/* An equilateral triangle in the circle of radius r; its incircle has r/2. */
		Point v[3];
		for (int k = 0; k < 3; k++) {
			double a = M_PI / 2 + k * 2 * M_PI / 3;
			v[k] = (Point){to_int(d.x + floor(r * cos(a) + 0.5)),
			               to_int(d.y - floor(r * sin(a) + 0.5))};
		}
		ring(c, d, r, false, bres, color);
		ring(c, d, (r + 1) / 2, filled, bres, color);
		for (int k = 0; k < 3; k++)
			line_draw(c, v[k].x, v[k].y, v[(k + 1) % 3].x, v[(k + 1) % 3].y, THEME_TEXT);
		break;
	}
	case OBJ_CONCENTRIC:
		for (int k = 4; k >= 1; k--)
			ring(c, d, (int)((int64_t)r * k / 4), filled && k % 2 == 0, bres,
			     theme_palette[(k + (int)(color & 7)) % THEME_PALETTE_LEN]);
		break;
	}
	canvas_fill_rect(c, (Rect){d.x - 1, d.y - 1, d.x + 2, d.y + 2}, THEME_ACCENT);
}

/* The first octant of the circle of radius r about q, marked pixel by pixel. */
static void draw_octant(Canvas *c, const Plane *p, Point q, int r)
{
	Point d = plane_to_device(p, q.x, q.y);
	enum { CAP = 4096 };
	Point pts[CAP];
	size_t n = circle_octant(r, pts, CAP);
	for (size_t i = 0; i < n && i < CAP; i++) {
		/* (x, y) of the octant above the centre, y up: device (cx + x, cy - y). */
		canvas_fill_rect(c, (Rect){d.x + pts[i].x - 1, d.y - pts[i].y - 1, d.x + pts[i].x + 2,
		                           d.y - pts[i].y + 2}, THEME_ACCENT);
	}
}

static void draw_all(Canvas *c, const Plane *p, const Object *o, bool octant, uint32_t color)
{
	int copies = o->quadrants ? 4 : 1;
	for (int k = 0; k < copies; k++) {
		Point q = {k & 1 ? -o->centre.x : o->centre.x, k & 2 ? -o->centre.y : o->centre.y};
		draw_object(c, p, o->kind, q, o->r, o->filled, o->bresenham, color);
		if (octant)
			draw_octant(c, p, q, o->r);
	}
}

/* The picture; without_last leaves the last object out (steps_draw draws it step by step). */
static void draw_objects(Circles *s, Canvas *c, bool without_last)
{
	plane_draw(c, &s->view.plane);
	const char *hint = NULL;
	if (s->n == 0 && !s->placing) {
		/* The demo: each object once, in all four quadrants. */
		int u = (s->view.plane.width < s->view.plane.height ? s->view.plane.width : s->view.plane.height) / 10;
		Object demo[3] = {{OBJ_TRIANGLE, {3 * u, 2 * u}, 3 * u / 2, true, false, false},
		                  {OBJ_CONCENTRIC, {u, 4 * u}, u / 2 + 2, true, false, false},
		                  {OBJ_CIRCLE, {4 * u + u / 2, u / 2 + 2}, u / 2, true, true, false}};
		for (int i = 0; i < 3; i++)
			draw_all(c, &s->view.plane, &demo[i], false, theme_palette[i]);
		hint = "Click a centre, then drag or click for the radius: the object appears in all "
		       "four quadrants.";
	}
	for (size_t i = 0; i + (without_last ? 1 : 0) < s->n; i++)
		draw_all(c, &s->view.plane, &s->objects[i], s->octant,
		         theme_palette[i % THEME_PALETTE_LEN]);
	if (s->placing) {
		Object o = {s->kind, s->centre, radius_to(s->centre, s->view.pointer), s->quadrants, s->filled,
		            s->algo == 1};
		draw_all(c, &s->view.plane, &o, s->octant, THEME_PREVIEW);
		Point a = plane_to_device(&s->view.plane, s->centre.x, s->centre.y);
		Point b = plane_to_device(&s->view.plane, s->view.pointer.x, s->view.pointer.y);
		LinePen pen = {LINE_DOTTED, 0};
		line_styled(c, &pen, a.x, a.y, b.x, b.y, THEME_PREVIEW);
	}
	char title[96];
	snprintf(title, sizeof title, "%s circle: %s%s", s->algo ? "Bresenham" : "Midpoint",
	         kind_names[s->kind],
	         s->quadrants ? ", all quadrants" : "");
	caption_draw(c, title, hint, NULL);
}

static void draw(void *self, Canvas *c)
{
	Circles *s = self;
	draw_objects(s, c, false);
	prompt_draw(&s->prompt, c);
}

static bool captures_keys(const void *self)
{
	return ((const Circles *)self)->prompt.active;
}

static const char *refusal(const void *self)
{
	return ((const Circles *)self)->refused;
}

static LabProgress progress(void *self)
{
	Circles *s = self;
	return lab_progress(&s->done, !s->placing && !s->prompt.active);
}

static void status(const void *self, char *buf, size_t len)
{
	const Circles *s = self;
	char algo[96];
	snprintf(algo, sizeof algo, "%s", s->algo ? "Bresenham circle (d = 2p + 1: the midpoint's pixels)"
	                                          : "midpoint circle");
	if (s->placing)
		snprintf(buf, len, "%s, %s | centre (%d, %d) r %d | (%d, %d) | drag or click the radius",
		         algo, kind_names[s->kind], s->centre.x, s->centre.y, radius_to(s->centre, s->view.pointer),
		         s->view.pointer.x, s->view.pointer.y);
	else
		snprintf(buf, len, "%s, %s | (%d, %d) | %s", algo, kind_names[s->kind],
		         s->view.pointer.x, s->view.pointer.y,
		         s->prompt.active ? "type the centre and radius; Enter draws, Escape cancels"
		                          : "click a centre");
}

/*
 * Stepping (lab.h's LabSteps): the run is the last object's circle of
 * radius r, with the algorithm it was drawn with, at each of its copies.  A
 * step is one decision of the first octant, from (0, r) while x < y; each
 * chosen point is plotted with its 8 mirror images, as the algorithm does.
 * While stepping, the object's other parts (triangle, inner rings, fill)
 * are left out.
 */
static const Object *run_object(const Circles *s)
{
	return s->n > 0 ? &s->objects[s->n - 1] : NULL;
}

static void run_trace(const Object *o, CircleTrace *t)
{
	circle_trace_init(t, o->r, o->bresenham);
}

static int64_t steps_count(const void *self)
{
	const Object *o = run_object(self);
	if (!o || o->r <= 0)
		return 0;
	CircleTrace t;
	run_trace(o, &t);
	return t.n;
}

/* The point of the octant step j chose (the start (0, r) for j < 0), centre-relative, y up. */
static Point octant_point(const CircleTrace *t, int64_t j)
{
	return j < 0 ? circle_trace_start(t) : circle_trace_step(t, j).pixel;
}

static void plot8(Canvas *c, Point d, Point p, uint32_t color)
{
	int xs[8] = {p.x, -p.x, p.x, -p.x, p.y, -p.y, p.y, -p.y};
	int ys[8] = {p.y, p.y, -p.y, -p.y, p.x, p.x, -p.x, -p.x};
	for (int i = 0; i < 8; i++)
		canvas_put(c, d.x + xs[i], d.y - ys[i], color);
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Circles *s = self;
	const Object *o = run_object(s);
	if (!o)
		return;
	draw_objects(s, c, true);
	CircleTrace t;
	run_trace(o, &t);
	uint32_t color = theme_palette[(s->n - 1) % THEME_PALETTE_LEN];
	for (int q = 0; q < (o->quadrants ? 4 : 1); q++) {
		Point d = plane_to_device(&s->view.plane, q & 1 ? -o->centre.x : o->centre.x,
		                          q & 2 ? -o->centre.y : o->centre.y);
		for (int64_t j = -1; j < k; j++)
			plot8(c, d, octant_point(&t, j), color);
		canvas_fill_rect(c, (Rect){d.x - 1, d.y - 1, d.x + 2, d.y + 2}, THEME_ACCENT);
	}
}

static Trace *steps_trace(const void *self)
{
	const Object *o = run_object(self);
	if (!o)
		return NULL;
	return o->bresenham ? trace_circle_bresenham(o->r) : trace_circle(o->r);
}

static Point steps_focus(const void *self, int64_t k)
{
	const Circles *s = self;
	const Object *o = run_object(s);
	if (!o)
		return (Point){0, 0};
	CircleTrace t;
	run_trace(o, &t);
	Point d = plane_to_device(&s->view.plane, o->centre.x, o->centre.y), p = octant_point(&t, k - 1);
	return (Point){d.x + p.x, d.y - p.y};
}

/*
 * The ideal circle and, for step k - 1 of the clicked copy's first octant,
 * the chosen pixel, the other candidate (E or SE) and the midpoint tested.
 */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	const Circles *s = self;
	const Object *o = run_object(s);
	if (!o)
		return;
	Point d = plane_to_device(&s->view.plane, o->centre.x, o->centre.y);
	zoom_ideal_circle(v, c, (PointF){d.x, d.y}, o->r, THEME_IDEAL);
	if (k < 0)
		return;
	CircleTrace t;
	run_trace(o, &t);
	if (k == 0) {
		Point p = circle_trace_start(&t);
		zoom_mark(v, c, d.x + p.x, d.y - p.y, ZOOM_CURRENT, THEME_CURRENT);
		return;
	}
	CircleStep st = circle_trace_step(&t, k - 1);
	zoom_mark(v, c, d.x + st.other.x, d.y - st.other.y, ZOOM_REJECTED, THEME_REJECTED);
	zoom_mark(v, c, d.x + st.pixel.x, d.y - st.pixel.y, ZOOM_CHOSEN, THEME_CHOSEN);
	zoom_midpoint(v, c, (PointF){d.x + st.midpoint.x, d.y - st.midpoint.y}, THEME_MIDPOINT);
}

/*
 * The question of step j (question.h): from (x, y), E (x + 1, y) or SE
 * (x + 1, y - 1), by the sign of p_j (d_j for Bresenham's circle), in the
 * clicked copy's first octant.  The midpoint circle's p_j = 0 is a tie, as
 * --answers marks it (cglab/exercise.h): p_k is the midpoint's f less 1/4,
 * so the midpoint is just outside and SE is the rule's, but the textbooks
 * that step E at p <= 0 (E when f(midpoint) <= 1/4) are right too.  The
 * Bresenham circle's d_k = 2p_k + 1 is odd, never 0: never a tie.
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	const Circles *s = self;
	const Object *o = run_object(s);
	if (!o)
		return false;
	CircleTrace t;
	run_trace(o, &t);
	CircleStep st = circle_trace_step(&t, j);
	Point prev = octant_point(&t, j - 1), d = plane_to_device(&s->view.plane, o->centre.x, o->centre.y);
	*q = (StepQuestion){0};
	q->table[0] = (Point){prev.x + 1, prev.y};
	q->table[1] = (Point){prev.x + 1, prev.y - 1};
	for (int i = 0; i < 2; i++)
		q->pixel[i] = (Point){d.x + q->table[i].x, d.y - q->table[i].y};
	snprintf(q->name[0], sizeof q->name[0], "E (x + 1, y)");
	snprintf(q->name[1], sizeof q->name[1], "SE (x + 1, y - 1)");
	q->right = st.pixel.y == prev.y ? 0 : 1;
	q->tie = !o->bresenham && st.p == 0;
	q->has_value = true;
	q->value = st.p;
	q->value_name = o->bresenham ? "d_k" : "p_k";
	q->rule = o->bresenham ? "d < 0" : "p < 0";
	return true;
}

/* Shows a --check case (runview.h) instead of the objects, until Clear. */
static bool show_run(void *self, const StudentRun *run)
{
	Circles *s = self;
	if (!runview_adopt(&s->shown, run, s->view.plane.width, s->view.plane.height))
		return false;
	s->placing = s->dragging = false;
	return true;
}

static const StudentRun *shown(const void *self, Point *pointer)
{
	const Circles *s = self;
	*pointer = plane_to_device(&s->view.plane, s->view.pointer.x, s->view.pointer.y);
	return s->shown;
}

const Lab lab_circles = {
	.number = 3, .name = "circles", .title = "Circles",
	.summary = "The midpoint circle with 8-way symmetry, and objects drawn in all quadrants.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .press = press, .release = release,
	.key = on_key, .captures_keys = captures_keys, .motion = plane_view_motion, .resize = plane_view_resize,
	.show_run = show_run,
	.shown = shown, .pose = pose_task, .poses = 1u << EXERCISE_CIRCLE | 1u << EXERCISE_BRESENHAM_CIRCLE,
	.steps = &(const LabSteps){
		LAB_STEPS("the last object's circle, one first-octant decision a step\n"
		        "(E or SE from (0, r) while x < y, each point with its 8 mirror images)"),
		.question = steps_question,
	},
};
