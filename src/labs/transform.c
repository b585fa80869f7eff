/*
 * Lab 6, 2D transformations in homogeneous coordinates.
 *
 * An object (a house, a polygon the user clicks by the rule of polyedit.h,
 * or vertices typed in) is
 * transformed by menu or key choices; numbers are typed into an in-window
 * prompt, points and lines are picked with the mouse.  The original stays,
 * dimmed, under the result; the composed 3x3 matrix of everything applied so
 * far is shown, with the list of steps; Undo removes the last step.  With
 * Animate on, each step moves from the previous result to the new one: its
 * parameter runs from the identity to its value (angle, offset, scale,
 * shear), or, for a reflection, the matrix runs from I to the mirror.
 * Stepping shows the composite one matrix at a time, with the trace table
 * of the matrices, their running product and the vertices (trace_xform.h).
 */

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/font.h"
#include "cglab/textlog.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "cglab/trace_xform.h"
#include "cglab/xform.h"
#include "ui/caption.h"
#include "labs/lab.h"
#include "ui/plane.h"
#include "ui/polyedit.h"
#include "ui/prompt.h"
#include "ui/question.h"
#include "ui/theme.h"
#include "ui/zoom.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Numbers go into the prompt at the bottom (Enter applies, Escape cancels);\n"
	"a pivot or fixed point is typed after the numbers (px py) or clicked next,\n"
	"a mirror line's two points typed (x1 y1 x2 y2) or clicked.  Steps compose:\n"
	"the matrix shown is the product, the last step on the left.  Positive\n"
	"angles turn anticlockwise.";

enum {
	MAX_OPS = 64,
	ANIM_MS = 800,
};

/* What a step picks with the mouse after its numbers: nothing, its point, a line's two points. */
typedef enum { PICK_NONE, PICK_POINT, PICK_LINE } Pick;

/*
 * Where the lab is, one state at a time: every handler (keys, clicks,
 * Undo's progress, the hint and the status) reads it, and nothing else,
 * to know what an input means.
 */
typedef enum {
	MODE_CHOOSING,   /* nothing half done: a key or menu item starts a step */
	MODE_PROMPT,     /* the prompt asks for a step's numbers or the vertices */
	MODE_PICK_POINT, /* the step waits for its pivot or fixed point */
	MODE_PICK_LINE,  /* reflect about a line waits for its points (npicked so far) */
	MODE_DRAWING,    /* clicking a new polygon */
} Mode;

/*
 * Every step once, one row each: its kind (trace_xform.h, whose names the
 * list of steps and `cglab --trace transform` use), menu label and key,
 * its prompt (NULL: none) and how many numbers that wants, then what is
 * picked with the mouse.  The table below and the menu's two groups
 * (moves, then mirrors and shears) come from these rows.
 */
#define MOVES(X)                                                                          \
	X(XS_TRANSLATE, "Translate", 't', "Translate by tx ty:", 2, PICK_NONE)                  \
	X(XS_SCALE, "Scale", 's', "Scale by sx sy:", 2, PICK_NONE)                              \
	X(XS_SCALE_ABOUT, "Scale about a point", 'f',                                           \
	  "Scale by sx sy, then the fixed point px py (or click it):", 2, PICK_POINT)           \
	X(XS_ROTATE, "Rotate anticlockwise", 'r', "Rotate anticlockwise by degrees:", 1,        \
	  PICK_NONE)                                                                            \
	X(XS_ROTATE_CW, "Rotate clockwise", 'e', "Rotate clockwise by degrees:", 1, PICK_NONE)  \
	X(XS_ROTATE_ABOUT, "Rotate about a point", 'p',                                         \
	  "Rotate anticlockwise by degrees, then the pivot px py (or click it):", 1, PICK_POINT)
#define MIRRORS(X)                                                                        \
	X(XS_REFLECT_X, "Reflect about x axis", 'x', NULL, 0, PICK_NONE)                        \
	X(XS_REFLECT_Y, "Reflect about y axis", 'y', NULL, 0, PICK_NONE)                        \
	X(XS_REFLECT_ORIGIN, "Reflect about origin", 'o', NULL, 0, PICK_NONE)                   \
	X(XS_REFLECT_DIAGONAL, "Reflect about y = x", 'd', NULL, 0, PICK_NONE)                  \
	X(XS_REFLECT_ANTIDIAGONAL, "Reflect about y = -x", 'D', NULL, 0, PICK_NONE)             \
	X(XS_REFLECT_LINE, "Reflect about a line", 'l',                                         \
	  "Mirror line through x1 y1 x2 y2 (or click its two points):", 0, PICK_LINE)           \
	X(XS_SHEAR_X, "Shear x", 'k', "Shear x: shx and the reference line y = yref (shx yref):", \
	  2, PICK_NONE)                                                                         \
	X(XS_SHEAR_Y, "Shear y", 'j', "Shear y: shy and the reference line x = xref (shy xref):", \
	  2, PICK_NONE)

enum { TAG_VERTICES = XS_COUNT }; /* the prompt's tag when it asks for vertices */

typedef struct {
	PlaneView view; /* first: the plane and the pointer (plane.h) */
	PointF *base;  /* the object, on the heap */
	size_t nbase;
	XformStep ops[MAX_OPS];
	size_t nops;
	bool animate;
	unsigned anim_ms; /* into the last op's ANIM_MS of animation; ANIM_MS when still */
	int mode;      /* Mode */
	Prompt prompt; /* active exactly in MODE_PROMPT */
	XformStep pending; /* waiting for its numbers or point(s) */
	PointF picked[2];
	int npicked;
	PolyEdit draft; /* MODE_DRAWING: the polygon so far */
	char message[96];
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
	int64_t shown; /* while stepping, the steps done (steps_draw); -1: all of them */
} Transform;

/* What each step asks for: the prompt (NULL: none), numbers, then points to pick. */
static const struct {
	const char *question;
	int numbers;
	Pick pick;
} op_info[XS_COUNT] = {
#define OP_INFO(kind, label, key, question, numbers, pick) [kind] = {question, numbers, pick},
	MOVES(OP_INFO) MIRRORS(OP_INFO)
#undef OP_INFO
};

static const PointF house[] = {{-60, -50}, {60, -50}, {60, 30}, {35, 51}, {35, 75}, {20, 75},
                               {20, 63},   {0, 80},   {-60, 30}};

static Mat3 lerp(Mat3 a, Mat3 b, double t)
{
	Mat3 r;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			r.m[i][j] = a.m[i][j] + t * (b.m[i][j] - a.m[i][j]);
	return r;
}

/*
 * The matrix of step o at fraction t of its way: at t = 1 the step's own
 * (xform_step_matrix, as the trace table has it); before, its parameter
 * runs from the identity's (angle, offset, shear 0; scale 1) to its value,
 * or a reflection's matrix runs from I to the mirror.
 */
static Mat3 op_matrix(const XformStep *o, double t)
{
	XformStep q = *o;
	if (t >= 1)
		return xform_step_matrix(o);
	switch (o->kind) {
	case XS_TRANSLATE: q.p[1] *= t; /* fall through */
	case XS_ROTATE: case XS_ROTATE_CW: case XS_ROTATE_ABOUT: case XS_SHEAR_X: case XS_SHEAR_Y:
		q.p[0] *= t;
		break;
	case XS_SCALE: case XS_SCALE_ABOUT:
		q.p[0] = 1 + t * (o->p[0] - 1);
		q.p[1] = 1 + t * (o->p[1] - 1);
		break;
	default: return lerp(xf_identity(), xform_step_matrix(o), t);
	}
	return xform_step_matrix(&q);
}

/* The steps that make the picture: while stepping, those done; else all of them. */
static size_t steps_shown(const Transform *s)
{
	return s->shown >= 0 && (size_t)s->shown < s->nops ? (size_t)s->shown : s->nops;
}

/*
 * The product of the first n steps, the last applied last; animated: the
 * last of all the steps at its animation fraction.
 */
static Mat3 product(const Transform *s, size_t n, bool animated)
{
	Mat3 m = xf_identity();
	for (size_t i = 0; i < n; i++) {
		double t = animated && i + 1 == s->nops ? (double)s->anim_ms / ANIM_MS : 1;
		m = xf_mul(op_matrix(&s->ops[i], t), m);
	}
	return m;
}

/* The composed matrix of the steps shown (animated only when not stepping). */
static Mat3 composed(const Transform *s, bool animated)
{
	return product(s, steps_shown(s), animated && s->shown < 0);
}

/* The object becomes v[0..n-1] (a heap array the lab now owns), with no steps. */
static void reset_object(Transform *s, PointF *v, size_t n)
{
	free(s->base);
	s->base = v;
	s->nbase = n;
	s->done = true;
	s->nops = 0;
	s->anim_ms = ANIM_MS;
}

/* The house, the object a new lab starts with; false if out of memory. */
static bool house_object(Transform *s)
{
	enum { N = sizeof house / sizeof house[0] };
	PointF *h = malloc(N * sizeof *h);
	if (!h)
		return false;
	for (size_t i = 0; i < N; i++)
		h[i] = (PointF){house[i].x + 100, house[i].y + 60};
	reset_object(s, h, N);
	return true;
}

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Transform *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.plane = plane_make(width, height);
	s->mode = MODE_CHOOSING;
	s->shown = -1;
	if (!house_object(s)) {
		free(s);
		return NULL;
	}
	s->done = false; /* the house is where a new lab starts, not an action to undo or save */
	return s;
}

static void destroy(void *self)
{
	Transform *s = self;
	free(s->base);
	polyedit_free(&s->draft);
	free(s);
}

static void apply(Transform *s, XformStep o)
{
	s->mode = MODE_CHOOSING;
	if (s->nops == MAX_OPS) {
		snprintf(s->message, sizeof s->message, "at most %d steps: undo or clear first", MAX_OPS);
		return;
	}
	s->ops[s->nops++] = o;
	s->done = true;
	s->anim_ms = s->animate ? 0 : ANIM_MS;
}

/* Leaves whatever was half done (a prompt, a pick, a polygon being drawn). */
static void abandon(Transform *s)
{
	s->prompt.active = false;
	polyedit_clear(&s->draft);
	s->npicked = 0;
	s->mode = MODE_CHOOSING;
}

/* Waits for the mouse to pick what the pending step needs. */
static void start_pick(Transform *s, Pick pick)
{
	s->npicked = 0;
	s->mode = pick == PICK_LINE ? MODE_PICK_LINE : MODE_PICK_POINT;
}

static void open_prompt(Transform *s, const char *question, int numbers, int tag)
{
	prompt_open(&s->prompt, question, numbers, tag);
	s->mode = MODE_PROMPT;
}

/* Starts step kind: a prompt, a pick, or at once; whatever was half done is left. */
static void begin(Transform *s, XformKind kind)
{
	abandon(s);
	s->message[0] = 0;
	s->pending = (XformStep){kind, {0}};
	/* A step that picks takes its points typed too, after its numbers: any count, checked when done. */
	if (op_info[kind].question)
		open_prompt(s, op_info[kind].question,
		            op_info[kind].pick != PICK_NONE ? PROMPT_ANY : op_info[kind].numbers, (int)kind);
	else if (op_info[kind].pick != PICK_NONE)
		start_pick(s, op_info[kind].pick);
	else
		apply(s, s->pending);
}

/*
 * The mirror line's answer: its two points x1 y1 x2 y2, which must differ,
 * or nothing, and the points are clicked next.
 */
static bool line_typed(Transform *s, Prompt *p)
{
	if (p->count != 0 && p->count != 4) {
		snprintf(p->error, sizeof p->error,
		         "expected x1 y1 x2 y2, or nothing to click the points; got %d number%s", p->count,
		         p->count == 1 ? "" : "s");
		return false;
	}
	const double *v = p->values;
	if (p->count == 4 && v[0] == v[2] && v[1] == v[3]) {
		snprintf(p->error, sizeof p->error, "the two points must differ");
		return false;
	}
	s->mode = MODE_CHOOSING;
	if (p->count == 0)
		start_pick(s, PICK_LINE);
	else
		apply(s, (XformStep){XS_REFLECT_LINE, {v[0], v[1], v[2], v[3]}});
	return true;
}

/*
 * The prompt's answer: the vertices, the mirror line, or a step's numbers,
 * which a step that picks a point may follow with the point typed (px py);
 * without it the point is clicked next.
 */
static bool prompt_done(void *self, Prompt *p)
{
	Transform *s = self;
	if (p->tag == TAG_VERTICES) {
		size_t n = (size_t)p->count / 2;
		PointF *v = malloc(n * sizeof *v);
		s->mode = MODE_CHOOSING;
		if (!v) {
			snprintf(s->message, sizeof s->message, "out of memory: the vertices were not kept");
			return true;
		}
		for (size_t i = 0; i < n; i++)
			v[i] = (PointF){p->values[2 * i], p->values[2 * i + 1]};
		reset_object(s, v, n);
		return true;
	}
	if (op_info[s->pending.kind].pick == PICK_LINE)
		return line_typed(s, p);
	int numbers = op_info[s->pending.kind].numbers;
	bool picks = op_info[s->pending.kind].pick == PICK_POINT;
	if (picks && p->count != numbers && p->count != numbers + 2) {
		snprintf(p->error, sizeof p->error, "expected %d number%s, or %d with the point px py; got %d",
		         numbers, numbers == 1 ? "" : "s", numbers + 2, p->count);
		return false;
	}
	s->mode = MODE_CHOOSING;
	for (int i = 0; i < numbers; i++)
		s->pending.p[i] = p->values[i];
	if (picks && p->count == numbers) {
		start_pick(s, PICK_POINT);
		return true;
	}
	if (picks) {
		s->pending.p[numbers] = p->values[numbers]; /* the point goes after the numbers */
		s->pending.p[numbers + 1] = p->values[numbers + 1];
	}
	apply(s, s->pending);
	return true;
}

static void picked(Transform *s, PointF q)
{
	s->picked[s->npicked++] = q;
	XformStep *o = &s->pending;
	if (s->mode == MODE_PICK_POINT) {
		/* The pivot goes after the numbers: scale (sx, sy, px, py), rotate (a, px, py). */
		int at = o->kind == XS_SCALE_ABOUT ? 2 : 1;
		o->p[at] = q.x;
		o->p[at + 1] = q.y;
		apply(s, *o);
	} else if (s->npicked == 2) {
		s->mode = MODE_CHOOSING;
		if (s->picked[0].x == q.x && s->picked[0].y == q.y) {
			snprintf(s->message, sizeof s->message, "the two points must differ");
			return;
		}
		*o = (XformStep){XS_REFLECT_LINE, {s->picked[0].x, s->picked[0].y, q.x, q.y}};
		apply(s, *o);
	}
}

static void finish_draft(Transform *s)
{
	s->mode = MODE_CHOOSING;
	if (!polyedit_closable(&s->draft)) {
		snprintf(s->message, sizeof s->message, "a polygon needs at least three vertices");
		polyedit_clear(&s->draft);
		return;
	}
	size_t n;
	Point *d = polyedit_take(&s->draft, &n);
	PointF *v = malloc(n * sizeof *v);
	if (!v) {
		free(d);
		snprintf(s->message, sizeof s->message, "out of memory: the polygon was not kept");
		return;
	}
	for (size_t i = 0; i < n; i++)
		v[i] = (PointF){d[i].x, d[i].y};
	free(d);
	reset_object(s, v, n);
}

static bool take_key(Transform *s, unsigned key)
{
	if (s->mode == MODE_PROMPT) {
		if (prompt_answer(&s->prompt, key, prompt_done, s) == PROMPT_CANCELLED)
			s->mode = MODE_CHOOSING;
		return true;
	}
	if ((key == KEY_RETURN || key == KEY_KP_ENTER) && s->mode == MODE_DRAWING) {
		finish_draft(s);
		return true;
	}
	if (key == KEY_ESCAPE) {
		abandon(s);
		return true;
	}
	return false;
}

static void begin_op(void *self, int kind)
{
	begin(self, (XformKind)kind);
}

static void undo(void *self, int unused)
{
	Transform *s = self;
	(void)unused;
	s->message[0] = 0;
	if (s->nops)
		s->nops--;
	s->anim_ms = ANIM_MS;
	s->done = true;
}

static void forget(void *self, int unused)
{
	(void)unused;
	((Transform *)self)->message[0] = 0;
}

/* Draw a polygon (a radio row: the mode is already MODE_DRAWING), afresh. */
static void draw_polygon_start(void *self, int unused)
{
	Transform *s = self;
	(void)unused;
	abandon(s);
	s->message[0] = 0;
	s->mode = MODE_DRAWING;
}

static void type_vertices(void *self, int unused)
{
	Transform *s = self;
	(void)unused;
	abandon(s);
	s->message[0] = 0;
	open_prompt(s, "Vertices x1 y1 x2 y2 ...:", 0, TAG_VERTICES);
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
#define OP_ROW(kind, label, key, question, numbers, pick) {label, key, 0, ACTION(begin_op, kind)},
	MOVES(OP_ROW)
	SEPARATOR,
	MIRRORS(OP_ROW)
#undef OP_ROW
	SEPARATOR,
	{"Undo", 'u', 0, ACTION(undo, 0)},
	{"Animate", 'a', 0, TOGGLE_THEN(Transform, animate, forget)},
	{"Draw a polygon", 'g', 0, RADIO_THEN(Transform, mode, MODE_DRAWING, draw_polygon_start)},
	{"Type vertices", 'v', 0, ACTION(type_vertices, 0)},
};

static bool press(void *self, int x, int y)
{
	Transform *s = self;
	/* The mirror line's prompt with nothing typed yet: a click is its first point. */
	if (s->mode == MODE_PROMPT && s->prompt.tag == XS_REFLECT_LINE && s->prompt.len == 0) {
		s->prompt.active = false;
		start_pick(s, PICK_LINE);
	}
	if (s->mode == MODE_PROMPT)
		return false;
	s->view.pointer = plane_to_lab(&s->view.plane, x, y);
	s->refused = NULL;
	if (s->mode == MODE_PICK_POINT || s->mode == MODE_PICK_LINE)
		picked(s, (PointF){s->view.pointer.x, s->view.pointer.y});
	else if (s->mode == MODE_DRAWING && polyedit_press(&s->draft, s->view.pointer, &s->refused))
		finish_draft(s);
	else if (s->mode == MODE_DRAWING)
		s->done = !s->refused; /* a vertex of the new polygon */
	return true;
}

static bool on_key(void *self, unsigned key, unsigned mods)
{
	(void)mods;
	return take_key(self, key);
}

/* Whole milliseconds, clamped: ticks of a and b ms leave what one of a + b does (lab.h). */
static bool tick(void *self, unsigned ms, double wall)
{
	Transform *s = self;
	(void)wall;
	if (s->anim_ms >= ANIM_MS)
		return false;
	s->anim_ms = ms >= ANIM_MS - s->anim_ms ? ANIM_MS : s->anim_ms + ms;
	return true;
}

/* Clear: as new, but Animate stays as chosen. */
static bool clear(void *self)
{
	Transform *s = self;
	Transform *fresh = create(s->view.plane.width, s->view.plane.height);
	if (fresh) {
		fresh->animate = s->animate;
		free(s->base);
		polyedit_free(&s->draft);
		*s = *fresh;
		free(fresh);
	}
	return true;
}

/*
 * pose (lab.h): the task's polygon as Type vertices gives it (lab
 * coordinates, y up), then its steps in order as their prompts give them
 * (the numbers, then the pivot or the mirror line's points), shown still
 * even with Animate on; the steps' and the vertices' tables are the key's.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Transform *s = self;
	clear(s);
	size_t n = (size_t)t->npoly;
	PointF *v = malloc(n * sizeof *v);
	if (!v)
		return false;
	for (size_t i = 0; i < n; i++)
		v[i] = (PointF){t->px[i], t->py[i]};
	reset_object(s, v, n);
	for (int i = 0; i < t->nxform; i++)
		apply(s, t->xform[i]);
	s->anim_ms = ANIM_MS;
	return true;
}

static bool animating(const void *self)
{
	return ((const Transform *)self)->anim_ms < ANIM_MS;
}

static bool captures_keys(const void *self)
{
	return ((const Transform *)self)->mode == MODE_PROMPT;
}

static void draw_polygon(Canvas *c, const Plane *pl, const PointF *v, size_t n, uint32_t fill,
                         uint32_t edge)
{
	PointF *d = calloc(n ? n : 1, sizeof *d);
	if (!d)
		return;
	for (size_t i = 0; i < n; i++)
		d[i] = (PointF){pl->ox + v[i].x, pl->oy - v[i].y};
	if (fill)
		poly_fill_f(c, d, n, POLY_EVEN_ODD, fill);
	for (size_t i = 0; i < n; i++) {
		PointF a = d[i], b = d[(i + 1) % n];
		line_draw(c, (int)floor(a.x + 0.5), (int)floor(a.y + 0.5), (int)floor(b.x + 0.5),
		          (int)floor(b.y + 0.5), edge);
	}
	free(d);
}

/*
 * Where the matrix box of w x h goes: in a corner of the plane, beside its
 * quadrant's name (top right first, then bottom right, bottom left, top
 * left), the first that does not cover the polygons' bounding box avoid;
 * top right when none is free.
 */
static Rect matrix_box_place(const Canvas *c, const Plane *p, int w, int h, Rect avoid)
{
	Rect i = plane_name_rect(p, 1), ii = plane_name_rect(p, 2);
	Rect iii = plane_name_rect(p, 3), iv = plane_name_rect(p, 4);
	int right = c->width - w - 8, left = 8;
	Rect places[4] = {
		{right, i.y1 + 4, right + w, i.y1 + 4 + h},
		{right, iv.y0 - 4 - h, right + w, iv.y0 - 4},
		{left, iii.y0 - 4 - h, left + w, iii.y0 - 4},
		{left, ii.y1 + 4, left + w, ii.y1 + 4 + h},
	};
	for (int k = 0; k < 4; k++)
		if (rect_empty(rect_intersect(places[k], avoid)) && places[k].y0 >= ii.y1 &&
		    places[k].y1 <= iii.y0)
			return places[k];
	return places[0];
}

/*
 * grow_bounds is r grown by the device pixels of lab points v[0..n-1] (and a
 * vertex mark's margin), in doubles clamped to just outside the canvas, so
 * that any coordinate is safe; r starts as NO_BOUNDS.
 */
static const Rect NO_BOUNDS = {INT_MAX, INT_MAX, INT_MIN, INT_MIN};

static Rect grow_bounds(Rect r, const Canvas *c, const Plane *p, const PointF *v, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		double x = fmin(fmax(p->ox + v[i].x, -8), c->width + 8);
		double y = fmin(fmax(p->oy - v[i].y, -8), c->height + 8);
		int x0 = (int)floor(x) - 2, y0 = (int)floor(y) - 2;
		r = (Rect){x0 < r.x0 ? x0 : r.x0, y0 < r.y0 ? y0 : r.y0, x0 + 5 > r.x1 ? x0 + 5 : r.x1,
		           y0 + 5 > r.y1 ? y0 + 5 : r.y1};
	}
	return r;
}

/*
 * The box of the composed matrix (while stepping, the product of the steps
 * done) and the last ten steps, by their --trace names; while stepping, the
 * steps not yet done are marked "(next)" and later.
 */
static void draw_matrix(Canvas *c, const Transform *s, Mat3 m, Rect avoid)
{
	char text[1024];
	size_t len = s->shown < 0 ? (size_t)snprintf(text, sizeof text, "Composed matrix\n")
	                          : (size_t)snprintf(text, sizeof text, "Product of steps 1..%zu of %zu\n",
	                                             steps_shown(s), s->nops);
	for (int i = 0; i < 3; i++)
		len += (size_t)snprintf(text + len, sizeof text - len, "[%8.3f %8.3f %9.2f]\n", m.m[i][0],
		                        m.m[i][1], m.m[i][2]);
	len += (size_t)snprintf(text + len, sizeof text - len, "\nSteps, in order:\n");
	size_t first = s->nops > 10 ? s->nops - 10 : 0;
	for (size_t i = first; i < s->nops && len < sizeof text - 64; i++) {
		const XformStep *o = &s->ops[i];
		len += (size_t)snprintf(text + len, sizeof text - len, "%zu. %s", i + 1,
		                        xform_step_name(o->kind));
		for (int k = 0; k < xform_step_params(o->kind); k++)
			len += (size_t)snprintf(text + len, sizeof text - len, " %g", o->p[k]);
		len += (size_t)snprintf(text + len, sizeof text - len, "%s\n",
		                        i >= steps_shown(s) ? " (to come)" : "");
	}
	if (s->nops == 0)
		snprintf(text + len, sizeof text - len, "(none yet)\n");
	int w = font_text_width(text, 1) + 16, h = font_text_height(text, 1) + 12;
	Rect box = matrix_box_place(c, &s->view.plane, w, h, avoid);
	int x0 = box.x0, y0 = box.y0;
	canvas_blend_rect(c, box, THEME_HELP_BG, 200);
	textlog_panel(c, box);
	canvas_frame(c, box, THEME_AXIS);
	font_draw(c, x0 + 8, y0 + 6, text, THEME_TEXT, 1);
}

static void draw(void *self, Canvas *c)
{
	Transform *s = self;
	plane_draw(c, &s->view.plane);
	draw_polygon(c, &s->view.plane, s->base, s->nbase, THEME_XF_ORIGINAL, THEME_AXIS);
	Mat3 m = composed(s, true);
	PointF *v = malloc((s->nbase ? s->nbase : 1) * sizeof *v);
	Rect avoid = grow_bounds(NO_BOUNDS, c, &s->view.plane, s->base, s->nbase);
	if (v) {
		xf_apply_points(m, s->base, s->nbase, v);
		draw_polygon(c, &s->view.plane, v, s->nbase, THEME_XF_RESULT, THEME_ACCENT);
		avoid = grow_bounds(avoid, c, &s->view.plane, v, s->nbase);
		free(v);
	}
	/* A reflection line, or the picked points so far. */
	size_t shown = steps_shown(s);
	if (shown && s->ops[shown - 1].kind == XS_REFLECT_LINE) {
		const double *p = s->ops[shown - 1].p;
		double dx = p[2] - p[0], dy = p[3] - p[1], k = 4000 / hypot(dx, dy);
		Point a = plane_to_device(&s->view.plane, (int)(p[0] - dx * k), (int)(p[1] - dy * k));
		Point b = plane_to_device(&s->view.plane, (int)(p[0] + dx * k), (int)(p[1] + dy * k));
		LinePen pen = {LINE_DASHED, 0};
		line_styled(c, &pen, a.x, a.y, b.x, b.y, THEME_PREVIEW);
	}
	for (int i = 0; i < s->npicked && s->mode == MODE_PICK_LINE; i++) {
		Point d = plane_to_device(&s->view.plane, (int)s->picked[i].x, (int)s->picked[i].y);
		canvas_fill_rect(c, (Rect){d.x - 2, d.y - 2, d.x + 3, d.y + 3}, THEME_PREVIEW);
	}
	polyedit_draw(&s->draft, c, &s->view.plane, s->view.pointer, true, false);
	draw_matrix(c, s, composed(s, false), avoid);
	static const char *const hints[] = {
		[MODE_CHOOSING] = "Choose a transformation from the menu or its key.",
		[MODE_PROMPT] = "Type the numbers; Enter applies, Escape cancels.",
		[MODE_PICK_POINT] = "Click the point.",
		[MODE_PICK_LINE] = "Click two points on the mirror line.",
		[MODE_DRAWING] = "Click the vertices; Enter finishes.",
	};
	const char *hint = s->mode == MODE_PICK_LINE && s->npicked ? "Click the line's second point."
	                                                           : hints[s->mode];
	caption_draw(c, "2D transformations: original dimmed, result bright", hint,
	             s->refused ? s->refused : s->message);
	prompt_draw(&s->prompt, c);
}

static const char *refusal(const void *self)
{
	return ((const Transform *)self)->refused;
}

static LabProgress progress(void *self)
{
	Transform *s = self;
	return lab_progress(&s->done, s->mode == MODE_CHOOSING);
}

static void status(const void *self, char *buf, size_t len)
{
	const Transform *s = self;
	static const char *const doing[] = {
		[MODE_CHOOSING] = "choose a step", [MODE_PROMPT] = "type the numbers",
		[MODE_PICK_POINT] = "click to pick", [MODE_PICK_LINE] = "click to pick",
		[MODE_DRAWING] = "click the vertices",
	};
	snprintf(buf, len, "%zu step%s%s | (%d, %d) | %s", s->nops, s->nops == 1 ? "" : "s",
	         s->animate ? ", animated" : "", s->view.pointer.x, s->view.pointer.y, doing[s->mode]);
}

/*
 * Stepping (lab.h's LabSteps): the run is the composite, one matrix a
 * step; with k steps done the result is the product of the first k
 * matrices applied to the object (no animation), the table the matrices,
 * their running product and the vertices (trace_transform, the same as
 * `cglab --trace transform` with these steps and vertices).
 */
static int64_t steps_count(const void *self)
{
	return (int64_t)((const Transform *)self)->nops;
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Transform *s = self;
	s->shown = k;
	draw(s, c);
	s->shown = -1;
}

static Trace *steps_trace(const void *self)
{
	const Transform *s = self;
	return trace_transform(s->ops, s->nops, s->base, s->nbase);
}

/* The object's vertices after k steps (all of them for k < 0), in exact canvas coordinates. */
static PointF *vertices_after(const Transform *s, int64_t k)
{
	PointF *v = malloc((s->nbase ? s->nbase : 1) * sizeof *v);
	if (!v)
		return NULL;
	size_t n = k >= 0 && (uint64_t)k < s->nops ? (size_t)k : s->nops;
	xf_apply_points(product(s, n, false), s->base, s->nbase, v);
	for (size_t i = 0; i < s->nbase; i++)
		v[i] = (PointF){s->view.plane.ox + v[i].x, s->view.plane.oy - v[i].y};
	return v;
}

/* The focus of step k - 1: the first vertex where it moved it. */
static Point steps_focus(const void *self, int64_t k)
{
	const Transform *s = self;
	PointF *v = vertices_after(s, k);
	Point p = v && s->nbase ? (Point){(int)floor(v[0].x + 0.5), (int)floor(v[0].y + 0.5)}
	                        : (Point){0, 0};
	free(v);
	return p;
}

/* Over the magnifier, the polygon's real edges after the steps done (all for k < 0). */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	const Transform *s = self;
	PointF *p = vertices_after(s, k);
	if (p)
		zoom_ideal_polyline(v, c, p, s->nbase, true, THEME_IDEAL);
	free(p);
}

/*
 * The questions of step j (question.h), typed: the running product after
 * the step's matrix (its nine numbers by rows), and after the last step
 * the object's vertices transformed (x', y'), the first few, from the
 * table after it.
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	const Transform *s = self;
	*q = (StepQuestion){0};
	const char *rule = "p' = M p";
	question_cell(q, 0, j, 3, 1, rule, "the product after step %lld (9 numbers by rows)",
	              (long long)j + 1);
	if ((uint64_t)j + 1 == s->nops)
		for (size_t i = 0; i < s->nbase && q->ncells < QUESTION_CELLS_MAX; i++)
			question_cell(q, 1, (int64_t)i, 3, 2, rule, "vertex %zu transformed: x', y'", i + 1);
	return true;
}

const Lab lab_transform = {
	.number = 6, .name = "transform", .title = "Transformations",
	.summary = "Translation, scaling, rotation, reflection and shear as 3x3 matrices.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .animating = animating,
	.captures_keys = captures_keys, .press = press, .key = on_key, .tick = tick,
	.motion = plane_view_motion, .resize = plane_view_resize,
	.pose = pose_task, .poses = 1u << EXERCISE_TRANSFORM,
	.steps = &(const LabSteps){
		.question = steps_question,
		LAB_STEPS("the composite, one matrix a step (rotation about p: T(p) R T(-p))\n"
		          "the table: each matrix, the running product, then the vertices"),
	},
};
