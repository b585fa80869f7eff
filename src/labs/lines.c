/*
 * Lab 2, Lines: DDA and Bresenham in every octant and style.
 *
 * The screen is divided into four quadrants around (0, 0).  The first left
 * click sets a line's start pixel, a rubber band follows the pointer, and
 * the second click draws the line between exactly the two clicked pixels,
 * with the algorithm, style and width current at that moment.  Compare draws
 * the last line with both algorithms and marks and counts the pixels where
 * they differ; Pattern draws the manual's figure (a rectangle, the diamond
 * through its edge midpoints, and the rectangle through the diamond's).
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/circle.h"
#include "cglab/exercise.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/line_dda_acc.h"
#include "cglab/trace_line.h"
#include "ui/caption.h"
#include "ui/label.h"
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
	"Click the start pixel, then the end pixel; Escape cancels a started line.\n"
	"Type endpoints (t) takes x1 y1 x2 y2 in lab coordinates instead.\n"
	"Width applies to dotted, dashed and solid lines (1..15); wide lines\n"
	"follow the X11 model: the pixels whose centres lie in the rectangle.\n"
	"Accumulating DDA is the manual's: it adds the increments, so it may drift.";

enum {
	DEFAULT_SOLID_WIDTH = 5,
};

typedef enum { STYLE_SIMPLE, STYLE_DOTTED, STYLE_DASHED, STYLE_SOLID } StyleKind;

typedef struct {
	Point a, b;    /* lab coordinates of the clicked pixels */
	LineStyle style;
	bool pattern;  /* part of the pattern figure */
} Segment;

typedef struct {
	PlaneView view; /* first: the plane and the pointer (plane.h) */
	int algo;       /* LineAlgo */
	int kind;       /* StyleKind */
	int width;
	bool started;   /* the first click of a line has been made */
	Point start;    /* its lab coordinates */
	bool compare;
	Segment *lines; /* on the heap */
	size_t n, cap;
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
	/* What the last Compare drawing found. */
	long cmp_pixels, cmp_differ, cmp_drift;
	StudentRun *shown; /* a --check case shown instead of the lines until Clear, or NULL */
	Prompt prompt; /* Type endpoints: x1 y1 x2 y2 */
} Lines;

static const char *const algo_names[] = {"Bresenham", "DDA", "accumulating DDA"};

static const char *const kind_names[] = {"simple", "dotted", "dashed", "solid"};

/* The style a new line gets from the current choices. */
static LineStyle current_style(const Lines *s)
{
	LineStyle st = LINE_SIMPLE;
	if (s->kind == STYLE_DOTTED)
		st = LINE_DOTTED;
	else if (s->kind == STYLE_DASHED)
		st = LINE_DASHED;
	st.algo = (LineAlgo)s->algo;
	st.width = s->kind == STYLE_SIMPLE ? 1 : s->width;
	return st;
}

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Lines *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.plane = plane_make(width, height);
	s->algo = LINE_BRESENHAM;
	s->kind = STYLE_SIMPLE;
	s->width = 1;
	return s;
}

static void destroy(void *self)
{
	Lines *s = self;
	studentrun_free(s->shown);
	free(s->lines);
	free(s);
}

static void add_line(Lines *s, Point a, Point b, bool pattern)
{
	Segment *l = lab_grow(s->lines, &s->cap, s->n, sizeof *l);
	if (!l) {
		s->refused = "out of memory: line refused";
		return;
	}
	s->lines = l;
	s->lines[s->n++] = (Segment){a, b, current_style(s), pattern};
	s->done = true;
}

/*
 * The manual's figure, centred on the origin: a rectangle 2w x 2h, the
 * diamond through its edge midpoints, and the rectangle through the
 * diamond's edge midpoints (half the size of the outer one).
 */
static void add_pattern(Lines *s)
{
	int w = s->view.plane.width * 3 / 8, h = s->view.plane.height * 3 / 8;
	Point outer[4] = {{-w, h}, {w, h}, {w, -h}, {-w, -h}};
	Point diamond[4] = {{0, h}, {w, 0}, {0, -h}, {-w, 0}};
	Point inner[4] = {{-w / 2, h / 2}, {w / 2, h / 2}, {w / 2, -h / 2}, {-w / 2, -h / 2}};
	const Point *shapes[3] = {outer, diamond, inner};
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < 4; i++)
			add_line(s, shapes[k][i], shapes[k][(i + 1) % 4], true);
}

static void pattern(void *self, int unused)
{
	(void)unused;
	add_pattern(self);
}

/* Solid lines are wide: a width of 1 becomes the default. */
static void solid_chosen(void *self, int unused)
{
	Lines *s = self;
	(void)unused;
	if (s->width < 2)
		s->width = DEFAULT_SOLID_WIDTH;
}

/* Wider by one pixel, up to 15; a simple line becomes a solid one. */
static void wider(void *self, int unused)
{
	Lines *s = self;
	(void)unused;
	if (s->width < 15)
		s->width++;
	if (s->kind == STYLE_SIMPLE)
		s->kind = STYLE_SOLID;
}

static void narrower(void *self, int unused)
{
	Lines *s = self;
	(void)unused;
	if (s->width > 1)
		s->width--;
}

/* Compare needs a line to compare. */
static void compare_chosen(void *self, int unused)
{
	Lines *s = self;
	(void)unused;
	s->compare = s->compare && s->n > 0;
}

/* Type endpoints: the line two clicks on those lab pixels would draw. */
static void type_endpoints(void *self, int unused)
{
	Lines *s = self;
	(void)unused;
	s->started = false;
	prompt_open(&s->prompt, "Line x1 y1 x2 y2:", 4, 0);
}

static bool typed_endpoints(void *self, Prompt *p)
{
	Lines *s = self;
	if (s->shown) {
		snprintf(p->error, sizeof p->error, "a --check case is shown: Clear it first");
		return false;
	}
	int v[4];
	if (!prompt_whole(p, 0, 4, -PROMPT_COORD_MAX, PROMPT_COORD_MAX, "x1 y1 x2 y2", v))
		return false;
	s->refused = NULL;
	add_line(s, (Point){v[0], v[1]}, (Point){v[2], v[3]}, false);
	s->compare = false;
	return true;
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"DDA", 'd', 0, RADIO(Lines, algo, LINE_DDA)},
	{"Bresenham", 'b', 0, RADIO(Lines, algo, LINE_BRESENHAM)},
	{"Accumulating DDA", 'a', 0, RADIO(Lines, algo, LINE_DDA_ACCUMULATING)},
	SEPARATOR,
	{"Simple", '1', 0, RADIO(Lines, kind, STYLE_SIMPLE)},
	{"Dotted", '2', 0, RADIO(Lines, kind, STYLE_DOTTED)},
	{"Dashed", '3', 0, RADIO(Lines, kind, STYLE_DASHED)},
	{"Solid", '4', 0, RADIO_THEN(Lines, kind, STYLE_SOLID, solid_chosen)},
	{"Wider", '+', 0, ACTION(wider, 0)},
	{"Narrower", '-', 0, ACTION(narrower, 0)},
	SEPARATOR,
	{"Compare", 'c', 0, TOGGLE_THEN(Lines, compare, compare_chosen)},
	{"Pattern", 'p', 0, ACTION(pattern, 0)},
	SEPARATOR,
	{"Type endpoints", 't', 0, ACTION(type_endpoints, 0)},
};

static bool press(void *self, int x, int y)
{
	Lines *s = self;
	if (s->shown)
		return false; /* a shown case takes no lines: Clear first */
	s->view.pointer = plane_to_lab(&s->view.plane, x, y);
	s->refused = NULL;
	if (!s->started) {
		s->start = s->view.pointer;
		s->started = true;
	} else {
		add_line(s, s->start, s->view.pointer, false);
		s->started = false;
	}
	s->compare = false;
	return true;
}

static bool on_key(void *self, unsigned key, unsigned mods)
{
	Lines *s = self;
	(void)mods;
	if (s->prompt.active) {
		prompt_answer(&s->prompt, key, typed_endpoints, s);
		return true;
	}
	if (key != KEY_ESCAPE || !s->started)
		return false;
	s->started = false;
	return true;
}

static bool clear(void *self)
{
	Lines *s = self;
	studentrun_free(s->shown);
	s->shown = NULL;
	s->n = 0;
	s->started = false;
	s->compare = false;
	s->prompt.active = false;
	return true;
}

/*
 * pose (lab.h): the task's line typed, in lab coordinates (y up, as the
 * trace's), simple, by the task's algorithm; its table is the key's.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Lines *s = self;
	clear(s);
	s->algo = t->algo == EXERCISE_DDA ? LINE_DDA : LINE_BRESENHAM;
	s->kind = STYLE_SIMPLE;
	s->refused = NULL;
	add_line(s, (Point){t->x0, t->y0}, (Point){t->x1, t->y1}, false);
	return s->refused == NULL;
}

/*
 * The lines are walked in lab coordinates (y up), as the student clicked
 * them, so that the pixels drawn are the pixels the trace table lists
 * (cglab --trace on the same coordinates); each is then put at its device
 * pixel.  Bresenham's pixels are the mirror images of the device walk's
 * (it lights the same pixels in either direction); the DDA's rounding,
 * floor(v + 0.5), is not symmetric, which is why the lab walks in its own
 * coordinates.
 */

/* The lab points on the canvas's clip: the device rectangle mapped, y flipped. */
static Rect lab_clip(const Plane *p, const Canvas *c)
{
	Rect d = c->clip;
	return (Rect){d.x0 - p->ox, p->oy - d.y1 + 1, d.x1 - p->ox, p->oy - d.y0 + 1};
}

/* walk_lab visits algo's pixels from a to b (lab coordinates) inside clip. */
static void walk_lab(LineAlgo algo, Rect clip, Point a, Point b, LinePlot plot, void *ctx)
{
	line_algo_walk(algo, clip, a.x, a.y, b.x, b.y, plot, ctx);
}

typedef struct {
	Canvas *c;
	const Plane *p;
	LineStyle st;
	uint32_t color;
} LabPlot;

/* Puts step i of a width-1 styled line (lit by line.h's mask rule) at its device pixel. */
static void plot_lab(void *ctx, int x, int y, int64_t i)
{
	const LabPlot *l = ctx;
	if (!((l->st.mask >> (i % l->st.period)) & 1u))
		return;
	Point d = plane_to_device(l->p, x, y);
	canvas_put(l->c, d.x, d.y, l->color);
}

/* A wide line is the X11 rectangle model, a region symmetric about the segment: drawn in device pixels. */
static void draw_segment(Canvas *c, const Plane *p, Point a, Point b, LineStyle st,
                         uint32_t color)
{
	if (st.width >= 2) {
		Point da = plane_to_device(p, a.x, a.y), db = plane_to_device(p, b.x, b.y);
		LinePen pen = {st, 0};
		line_styled(c, &pen, da.x, da.y, db.x, db.y, color);
		return;
	}
	LabPlot l = {c, p, st, color};
	walk_lab(st.algo, lab_clip(p, c), a, b, plot_lab, &l);
}

typedef struct {
	Canvas *mask; /* bit 1: Bresenham, bit 2: DDA, bit 4: accumulating DDA */
	const Plane *p;
	uint32_t bit;
} MaskPlot;

/* Marks a visited lab pixel (inside the mask's clip) in the device mask. */
static void mark(void *ctx, int x, int y, int64_t i)
{
	MaskPlot *m = ctx;
	(void)i;
	Point d = plane_to_device(m->p, x, y);
	m->mask->pixels[(size_t)d.y * (size_t)m->mask->stride + (size_t)d.x] |= m->bit;
}

/*
 * Both algorithms on the last line: Bresenham's pixels in one colour, the
 * DDA's in another, both in white; each differing pixel gets a ring.  The
 * accumulating DDA is walked too: where its pixels differ from the DDA's
 * (the drift of its summed increments) the pixel gets an orange square.
 */
static void draw_compare(Lines *s, Canvas *c)
{
	const Segment *l = &s->lines[s->n - 1];
	const Plane *p = &s->view.plane;
	Canvas m;
	s->cmp_pixels = s->cmp_differ = 0;
	if (!canvas_new(&m, c->width, c->height))
		return;
	Rect clip = lab_clip(p, &m);
	MaskPlot pb = {&m, p, 1}, pd = {&m, p, 2}, pa = {&m, p, 4};
	walk_lab(LINE_BRESENHAM, clip, l->a, l->b, mark, &pb);
	walk_lab(LINE_DDA, clip, l->a, l->b, mark, &pd);
	walk_lab(LINE_DDA_ACCUMULATING, clip, l->a, l->b, mark, &pa);
	s->cmp_drift = 0;
	for (int y = 0; y < m.height; y++)
		for (int x = 0; x < m.width; x++) {
			uint32_t v = m.pixels[y * m.stride + x];
			if (!v)
				continue;
			if (((v >> 2) & 1) != ((v >> 1) & 1)) {
				s->cmp_drift++;
				canvas_frame(c, (Rect){x - 3, y - 3, x + 4, y + 4}, THEME_OUTSIDE);
			}
			v &= 3;
			if (!v) {
				canvas_put(c, x, y, THEME_OUTSIDE);
				continue;
			}
			s->cmp_pixels++;
			canvas_put(c, x, y, v == 3 ? THEME_TEXT : v == 1 ? THEME_MARK_RED : THEME_MARK_GREEN);
			if (v != 3) {
				s->cmp_differ++;
				circle_draw(c, x, y, 4, v == 1 ? THEME_MARK_RED : THEME_MARK_GREEN);
			}
		}
	canvas_free(&m);
}

/* Marks endpoint q of the segment q..other and labels it beside the segment (label.h). */
static void label_point(Canvas *c, Labels *spots, const Plane *p, Point q, Point other)
{
	Point d = plane_to_device(p, q.x, q.y), e = plane_to_device(p, other.x, other.y);
	char text[32];
	snprintf(text, sizeof text, "(%d, %d)", q.x, q.y);
	canvas_fill_rect(c, (Rect){d.x - 1, d.y - 1, d.x + 2, d.y + 2}, THEME_ACCENT);
	Point at = labels_place(spots, d, e, text);
	font_draw_outlined(c, at.x, at.y, text, THEME_ACCENT, THEME_BG, 1);
}

static void title_of(const Lines *s, char *title, size_t len)
{
	snprintf(title, len, "%s, %s, width %d", algo_names[s->algo], kind_names[s->kind],
	         current_style(s).width);
}

/*
 * The text over the picture, last: labels on the last line's endpoints and
 * a started line's first point, clear of the quadrant names and of the
 * caption, then the caption with hint.  The same places for the same state.
 */
static void draw_text(Lines *s, Canvas *c, const char *hint)
{
	char title[96];
	title_of(s, title, sizeof title);
	Labels spots;
	labels_start(&spots, (Rect){0, 0, c->width, c->height});
	labels_take(&spots, caption_rect(title, hint, NULL));
	for (int q = 1; q <= 4; q++)
		labels_take(&spots, plane_name_rect(&s->view.plane, q));
	if (s->n > 0 && !s->lines[s->n - 1].pattern) {
		const Segment *last = &s->lines[s->n - 1];
		label_point(c, &spots, &s->view.plane, last->a, last->b);
		label_point(c, &spots, &s->view.plane, last->b, last->a);
	}
	if (s->started)
		label_point(c, &spots, &s->view.plane, s->start, s->view.pointer);
	caption_draw(c, title, hint, NULL);
}

/*
 * What an empty lab shows: lines from the origin in all sixteen directions
 * of the compass, one style per quadrant (simple, dotted, dashed, solid).
 */
static void draw_demo(Lines *s, Canvas *c)
{
	int r = (s->view.plane.width < s->view.plane.height ? s->view.plane.width : s->view.plane.height) * 2 / 5;
	static const int dir[16][2] = {{4, 0}, {4, 1}, {4, 2}, {4, 4}, {2, 4}, {1, 4}, {0, 4},
	                               {-1, 4}, {-2, 4}, {-4, 4}, {-4, 2}, {-4, 1}, {-4, 0},
	                               {-4, -1}, {-4, -2}, {-4, -4}};
	for (int k = 0; k < 16; k++) {
		int dx = dir[k][0], dy = dir[k][1];
		LineStyle st = dx > 0 && dy >= 0 ? LINE_SIMPLE : dx <= 0 && dy > 0 ? LINE_DOTTED
		                                                                    : LINE_DASHED;
		draw_segment(c, &s->view.plane, (Point){0, 0}, (Point){dx * r / 4, dy * r / 4}, st,
		             theme_palette[k % THEME_PALETTE_LEN]);
		/* The fourth quadrant: solid wide lines, mirrored from the first. */
		if (dx > 0 && dy >= 0 && dy < 4) {
			LineStyle wide = {LINE_BRESENHAM, 1, 1, 5};
			draw_segment(c, &s->view.plane, (Point){0, 0}, (Point){dx * r / 4, -(dy + 1) * r / 5},
			             wide, theme_palette[(k + 6) % THEME_PALETTE_LEN]);
		}
	}
}

/*
 * The picture: with compare, the last line as the comparison of the
 * algorithms; without_last leaves the last line out (steps_draw draws it
 * step by step).
 */
static void draw_lines(Lines *s, Canvas *c, bool compare, bool without_last)
{
	plane_draw(c, &s->view.plane);
	const char *hint = NULL;
	if (s->n == 0 && !s->started) {
		draw_demo(s, c);
		hint = "Click two points to draw a line; the menu picks DDA or Bresenham and the style.";
	}
	size_t upto = compare || without_last ? s->n - 1 : s->n;
	for (size_t i = 0; i < upto; i++) {
		const Segment *l = &s->lines[i];
		draw_segment(c, &s->view.plane, l->a, l->b, l->style,
		             l->pattern ? THEME_PREVIEW : theme_palette[i % THEME_PALETTE_LEN]);
	}
	if (compare && s->n > 0) {
		draw_compare(s, c);
		hint = "Compare: white both, red Bresenham only, green DDA only; orange square:\n"
		       "the accumulating DDA differs from the DDA there (drift)";
	}
	if (s->started)
		draw_segment(c, &s->view.plane, s->start, s->view.pointer, current_style(s), THEME_PREVIEW);
	if (!font_text_hidden(c)) /* the magnifier's picture: no labels, no caption's panel */
		draw_text(s, c, hint);
}

static void draw(void *self, Canvas *c)
{
	Lines *s = self;
	draw_lines(s, c, s->compare, false);
	prompt_draw(&s->prompt, c);
}

static bool captures_keys(const void *self)
{
	return ((const Lines *)self)->prompt.active;
}

static const char *refusal(const void *self)
{
	return ((const Lines *)self)->refused;
}

static LabProgress progress(void *self)
{
	Lines *s = self;
	return lab_progress(&s->done, !s->started && !s->prompt.active);
}

static void status(const void *self, char *buf, size_t len)
{
	const Lines *s = self;
	char cmp[64] = "";
	if (s->compare)
		snprintf(cmp, sizeof cmp, " | compare: %ld px, %ld differ, %ld drift", s->cmp_pixels,
		         s->cmp_differ, s->cmp_drift);
	snprintf(buf, len, "%s %s | (%d, %d)%s | %s", algo_names[s->algo],
	         kind_names[s->kind], s->view.pointer.x, s->view.pointer.y, cmp,
	         s->prompt.active ? "type the endpoints; Enter draws, Escape cancels"
	         : s->started     ? "click the end point"
	                          : "click the start point");
}

/*
 * Stepping (lab.h's LabSteps): the run is the last line, in lab
 * coordinates as clicked (y up: the table is cglab --trace's for them), with
 * the algorithm it was drawn with.  A step is one pixel decision:
 * Bresenham's n steps after its start pixel, the DDA's n + 1 plotted points
 * (step 0 plots the start).  The magnifier works in device pixels: dev()
 * maps.
 */
typedef struct {
	int algo;
	Point a, b; /* lab coordinates */
	uint32_t color;
	Plane plane;
} Run;

static Point dev(const Run *r, Point p)
{
	return plane_to_device(&r->plane, p.x, p.y);
}

static PointF dev_f(const Run *r, PointF p)
{
	return (PointF){r->plane.ox + p.x, r->plane.oy - p.y};
}

static bool last_run(const Lines *s, Run *r)
{
	if (s->n == 0)
		return false;
	const Segment *l = &s->lines[s->n - 1];
	r->algo = l->style.algo;
	r->a = l->a;
	r->b = l->b;
	r->plane = s->view.plane;
	r->color = l->pattern ? THEME_PREVIEW : theme_palette[(s->n - 1) % THEME_PALETTE_LEN];
	return true;
}

static int64_t steps_count(const void *self)
{
	Run r;
	if (!last_run(self, &r))
		return 0;
	if (r.algo == LINE_BRESENHAM) {
		BresenhamTrace t;
		bresenham_trace_init(&t, r.a.x, r.a.y, r.b.x, r.b.y);
		return bresenham_trace_steps(&t);
	}
	return line_steps(r.a.x, r.a.y, r.b.x, r.b.y) + 1;
}

/* The pixel step j (0 <= j < count) plots; Bresenham's step -1 is its start. */
static Point run_pixel(const Run *r, DdaTrace *dda, const BresenhamTrace *bt, int64_t j)
{
	if (r->algo == LINE_BRESENHAM)
		return j < 0 ? bresenham_trace_start(bt) : bresenham_trace_step(bt, j).pixel;
	return dda_trace_step(dda, j < 0 ? 0 : j).pixel;
}

static void run_init(const Run *r, DdaTrace *dda, BresenhamTrace *bt)
{
	bresenham_trace_init(bt, r->a.x, r->a.y, r->b.x, r->b.y);
	dda_trace_init(dda, r->a.x, r->a.y, r->b.x, r->b.y, r->algo);
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Lines *s = self;
	Run r;
	if (!last_run(s, &r))
		return;
	draw_lines(s, c, false, true);
	DdaTrace dda;
	BresenhamTrace bt;
	run_init(&r, &dda, &bt);
	if (r.algo == LINE_BRESENHAM) {
		Point p = dev(&r, bresenham_trace_start(&bt));
		canvas_put(c, p.x, p.y, r.color);
	}
	for (int64_t j = 0; j < k; j++) {
		Point p = dev(&r, run_pixel(&r, &dda, &bt, j));
		canvas_put(c, p.x, p.y, r.color);
	}
	/* The labels and the caption stay on top, where draw put them (a run has no hint). */
	if (!font_text_hidden(c))
		draw_text(s, c, NULL);
}

static Trace *steps_trace(const void *self)
{
	Run r;
	if (!last_run(self, &r))
		return NULL;
	if (r.algo == LINE_BRESENHAM)
		return trace_bresenham(r.a.x, r.a.y, r.b.x, r.b.y);
	if (r.algo == LINE_DDA)
		return trace_dda(r.a.x, r.a.y, r.b.x, r.b.y);
	return trace_dda_accumulating(r.a.x, r.a.y, r.b.x, r.b.y, r.algo == LINE_DDA_ACCUMULATING);
}

static Point steps_focus(const void *self, int64_t k)
{
	Run r;
	if (!last_run(self, &r))
		return (Point){0, 0};
	DdaTrace dda;
	BresenhamTrace bt;
	run_init(&r, &dda, &bt);
	return dev(&r, run_pixel(&r, &dda, &bt, r.algo == LINE_BRESENHAM ? k - 1 : (k > 0 ? k - 1 : 0)));
}

/*
 * The ideal segment between the pixel centres and, for step k - 1, the
 * chosen pixel, the candidate rejected and the point tested: Bresenham's
 * midpoint between the candidates, the DDA's exact (x, y), whose rounding
 * picks one of the two pixels either side on the minor axis.
 */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	Run r;
	if (!last_run(self, &r))
		return;
	zoom_ideal_segment(v, c, dev_f(&r, (PointF){r.a.x, r.a.y}), dev_f(&r, (PointF){r.b.x, r.b.y}),
	                   THEME_IDEAL);
	if (k < 0)
		return;
	DdaTrace dda;
	BresenhamTrace bt;
	run_init(&r, &dda, &bt);
	if (r.algo == LINE_BRESENHAM) {
		if (k == 0) {
			Point p = dev(&r, bresenham_trace_start(&bt));
			zoom_mark(v, c, p.x, p.y, ZOOM_CURRENT, THEME_CURRENT);
			return;
		}
		BresenhamStep st = bresenham_trace_step(&bt, k - 1);
		Point other = dev(&r, st.other), pixel = dev(&r, st.pixel);
		zoom_mark(v, c, other.x, other.y, ZOOM_REJECTED, THEME_REJECTED);
		zoom_mark(v, c, pixel.x, pixel.y, ZOOM_CHOSEN, THEME_CHOSEN);
		zoom_midpoint(v, c, dev_f(&r, st.midpoint), THEME_MIDPOINT);
		return;
	}
	DdaStep st = dda_trace_step(&dda, k > 0 ? k - 1 : 0);
	Point other = st.pixel;
	if (dda.xmajor)
		other.y += st.y < st.pixel.y ? -1 : 1;
	else
		other.x += st.x < st.pixel.x ? -1 : 1;
	other = dev(&r, other);
	Point pixel = dev(&r, st.pixel);
	if (k > 0)
		zoom_mark(v, c, other.x, other.y, ZOOM_REJECTED, THEME_REJECTED);
	zoom_mark(v, c, pixel.x, pixel.y, k > 0 ? ZOOM_CHOSEN : ZOOM_CURRENT,
	          k > 0 ? THEME_CHOSEN : THEME_CURRENT);
	zoom_midpoint(v, c, dev_f(&r, (PointF){st.x, st.y}), THEME_MIDPOINT);
}

/*
 * The question of step j (question.h): the pixel after prev, whose major
 * coordinate the step moves by da (+1 or -1), either keeping its minor
 * coordinate or stepping it by db (+1 or -1) too.  right is the pixel the
 * step plots.
 */
static void pose(StepQuestion *q, const Run *r, bool xmajor, Point prev, Point right, int da,
                 int db)
{
	const char *a = xmajor ? "x" : "y", *m = xmajor ? "y" : "x";
	char sa = da < 0 ? '-' : '+', sb = db < 0 ? '-' : '+';
	Point keep = prev, step = prev;
	if (xmajor) {
		keep.x = step.x = right.x;
		step.y += db;
	} else {
		keep.y = step.y = right.y;
		step.x += db;
	}
	q->table[0] = keep;
	q->table[1] = step;
	q->right = right.x == keep.x && right.y == keep.y ? 0 : 1;
	q->table[q->right] = right; /* never other than one of the two: at most 1 a step */
	for (int i = 0; i < 2; i++)
		q->pixel[i] = dev(r, q->table[i]);
	snprintf(q->name[0], sizeof q->name[0], "%s %c 1, same %s", a, sa, m);
	snprintf(q->name[1], sizeof q->name[1], "%s %c 1, %s %c 1", a, sa, m, sb);
}

/*
 * Bresenham's step j decides by p_j between the walk's two candidates (a
 * tie at p_j = 0); the DDA's step j >= 1 plots the rounded minor value,
 * half way (.5 exactly, the exact DDA only) a tie, and that value
 * unrounded (the table's column of the minor axis) may be typed with the
 * pixel.  The DDA's step 0 plots the start, which the task gives.
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	Run r;
	if (!last_run(self, &r))
		return false;
	DdaTrace dda;
	BresenhamTrace bt;
	run_init(&r, &dda, &bt);
	*q = (StepQuestion){0};
	if (r.algo == LINE_BRESENHAM) {
		BresenhamStep st = bresenham_trace_step(&bt, j);
		Point prev = run_pixel(&r, &dda, &bt, j - 1);
		pose(q, &r, bt.xmajor, prev, st.pixel, 1, bt.sy);
		q->tie = st.p == 0;
		q->has_value = true;
		q->value = st.p;
		q->value_name = "p_k";
		q->rule = "p < 0";
		return true;
	}
	if (j == 0)
		return false;
	Point prev = dda_trace_step(&dda, j - 1).pixel, right = dda_trace_step(&dda, j).pixel;
	pose(q, &r, dda.xmajor, prev, right, (int)dda.sa, dda.db < 0 ? -1 : 1);
	if (!dda.accumulating && dda.n) {
		int64_t twice = 2 * dda.n, num = (2 * j * dda.db + dda.n) % twice;
		q->tie = num == 0; /* floor(v + 1/2) of an exact v + 1/2 that is whole */
	}
	q->has_real = true;
	q->real_col = dda.xmajor ? 2 : 1; /* the dda table's k, x, y, px, py */
	q->value_name = dda.xmajor ? "y_k" : "x_k";
	q->rule = "plotted pixel";
	return true;
}

/* Shows a --check case (runview.h) instead of the lines, until Clear. */
static bool show_run(void *self, const StudentRun *run)
{
	Lines *s = self;
	if (!runview_adopt(&s->shown, run, s->view.plane.width, s->view.plane.height))
		return false;
	s->started = false;
	return true;
}

static const StudentRun *shown(const void *self, Point *pointer)
{
	const Lines *s = self;
	*pointer = plane_to_device(&s->view.plane, s->view.pointer.x, s->view.pointer.y);
	return s->shown;
}

const Lab lab_lines = {
	.number = 2, .name = "lines", .title = "Lines",
	.summary = "DDA and Bresenham lines: simple, dotted, dashed and solid, in every octant.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .press = press, .key = on_key,
	.captures_keys = captures_keys, .motion = plane_view_motion, .resize = plane_view_resize, .show_run = show_run,
	.shown = shown, .pose = pose_task, .poses = 1u << EXERCISE_BRESENHAM | 1u << EXERCISE_DDA,
	.steps = &(const LabSteps){
		LAB_STEPS("the last line, one pixel decision a step\n"
		        "(lab coordinates as clicked, y up; the zoom marks chosen, rejected and the point tested)"),
		.question = steps_question,
	},
};
