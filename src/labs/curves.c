/*
 * Lab 7, Curves and fractals.
 *
 * Bezier: left clicks add control points, dragging moves one; the curve has
 * a chosen number of segments, evaluated by de Casteljau or by Bernstein
 * polynomials, with the control polygon and de Casteljau's construction at a
 * movable t.  Koch: the curve, snowflake and anti-snowflake to a chosen
 * depth.  Terrain: random midpoint displacement with a roughness and a seed.
 * Fern: Barnsley's iterated function system.  The demo shows all four.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "cglab/exercise.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "cglab/trace_curve.h"
#include "ui/caption.h"
#include "labs/lab.h"
#include "ui/question.h"
#include "ui/theme.h"
#include "ui/zoom.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Bezier: click up to 256 control points, drag to move them; [ and ] move t\n"
	"for de Casteljau's construction.  Koch: Up and Down change the depth (0..8).\n"
	"Terrain: > rougher, < smoother (the manual's s), n a new seed (also for the fern).\n"
	"Here [ ] stay t and Shift+Up/Down stay Deeper and Shallower: change the zoom\n"
	"with the wheel, pan it with Shift+Left/Right or the middle button.";

enum {
	MAX_CTRL = 256,
	GRAB = 6,
	TERRAIN_N = 513,
	FERN_POINTS = 30000,
};

typedef enum { MODE_ALL, MODE_BEZIER, MODE_KOCH, MODE_TERRAIN, MODE_FERN } Mode;
/*
 * The terrain's roughness s, as the manual defines it (midpoint offsets of
 * s * N(0, 1) * segment length): 0 is flat, 0.15 looks like hills, 0.5 is
 * jagged; beyond 1 the offsets dwarf the panel.
 */
static const double ROUGHNESS_DEFAULT = 0.15, ROUGHNESS_STEP = 0.05, ROUGHNESS_MAX = 1.0;

typedef enum { KOCH_CURVE, KOCH_SNOWFLAKE, KOCH_ANTI } KochShape;

typedef struct {
	LabView view; /* first: the canvas size and the pointer (lab.h) */
	int mode;              /* Mode */
	PointF ctrl[MAX_CTRL]; /* device coordinates */
	size_t nctrl;
	int dragging;          /* index of the point being dragged, or -1 */
	int segments;
	double t;
	bool construction, bernstein;
	int depth;
	int shape;             /* KochShape */
	double koch_length;    /* Koch mode's curve: its segment in pixels (a task's), 0 fitted */
	double roughness;
	uint64_t seed;
	char message[96];
	const char *refused;   /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
	double method_gap;     /* the largest Bernstein - de Casteljau distance drawn */
	int64_t shown;         /* while stepping, the steps done (steps_draw); -1: the whole run */
} Curves;

static const char *const mode_names[] = {"demo", "Bezier", "Koch", "terrain", "fern"};
static const char *const shape_names[] = {"curve", "snowflake", "anti-snowflake"};

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Curves *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.width = width;
	s->view.height = height;
	s->dragging = -1;
	s->segments = 40;
	s->t = 0.5;
	s->construction = true;
	s->depth = 3;
	s->shape = KOCH_SNOWFLAKE;
	s->roughness = ROUGHNESS_DEFAULT;
	s->seed = 1;
	s->shown = -1;
	return s;
}

static void destroy(void *self)
{
	free(self);
}

static int nearest(const Curves *s, int x, int y)
{
	for (size_t i = s->nctrl; i-- > 0;)
		if (fabs(s->ctrl[i].x - x) <= GRAB && fabs(s->ctrl[i].y - y) <= GRAB)
			return (int)i;
	return -1;
}

/*
 * The actions, by the argument of their table row.  Every choice first
 * forgets the last message: it answered an earlier step.
 */
enum { ACT_MORE, ACT_FEWER, ACT_T_UP, ACT_T_DOWN, ACT_DEEPER, ACT_SHALLOWER,
       ACT_SMOOTHER, ACT_ROUGHER, ACT_SEED };

static void forget(void *self, int unused)
{
	(void)unused;
	((Curves *)self)->message[0] = 0;
}

static void act(void *self, int what)
{
	Curves *s = self;
	forget(s, 0);
	switch (what) {
	case ACT_MORE: s->segments = s->segments < 1000 ? s->segments * 2 : 1000; break;
	case ACT_FEWER: s->segments = s->segments > 1 ? s->segments / 2 : 1; break;
	case ACT_T_UP: s->t = fmin(1, s->t + 0.05); break;
	case ACT_T_DOWN: s->t = fmax(0, s->t - 0.05); break;
	case ACT_DEEPER:
		if (s->depth < KOCH_MAX_DEPTH)
			s->depth++;
		else
			snprintf(s->message, sizeof s->message,
			         "depth %d is the limit (4^%d segments a side)", KOCH_MAX_DEPTH,
			         KOCH_MAX_DEPTH);
		break;
	case ACT_SHALLOWER:
		if (s->depth > 0)
			s->depth--;
		break;
	case ACT_ROUGHER: s->roughness = fmin(ROUGHNESS_MAX, s->roughness + ROUGHNESS_STEP); break;
	case ACT_SMOOTHER: s->roughness = fmax(0, s->roughness - ROUGHNESS_STEP); break;
	case ACT_SEED: s->seed++; break;
	}
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"All (demo)", '0', 0, RADIO_THEN(Curves, mode, MODE_ALL, forget)},
	{"Bezier", 'b', 0, RADIO_THEN(Curves, mode, MODE_BEZIER, forget)},
	{"Koch", 'k', 0, RADIO_THEN(Curves, mode, MODE_KOCH, forget)},
	{"Terrain", 't', 0, RADIO_THEN(Curves, mode, MODE_TERRAIN, forget)},
	{"Fern", 'f', 0, RADIO_THEN(Curves, mode, MODE_FERN, forget)},
	SEPARATOR,
	{"More segments", '+', 0, ACTION(act, ACT_MORE)},
	{"Fewer segments", '-', 0, ACTION(act, ACT_FEWER)},
	{"t forward", ']', 0, ACTION(act, ACT_T_UP)},
	{"t back", '[', 0, ACTION(act, ACT_T_DOWN)},
	{"Construction at t", 'c', 0, TOGGLE_THEN(Curves, construction, forget)},
	{"Bernstein (else de Casteljau)", 'm', 0, TOGGLE_THEN(Curves, bernstein, forget)},
	SEPARATOR,
	{"Deeper", KEY_UP, 0, ACTION(act, ACT_DEEPER)},
	{"Shallower", KEY_DOWN, 0, ACTION(act, ACT_SHALLOWER)},
	{"Koch curve", '1', 0, RADIO_THEN(Curves, shape, KOCH_CURVE, forget)},
	{"Snowflake", '2', 0, RADIO_THEN(Curves, shape, KOCH_SNOWFLAKE, forget)},
	{"Anti-snowflake", '3', 0, RADIO_THEN(Curves, shape, KOCH_ANTI, forget)},
	SEPARATOR,
	{"Rougher", '>', 0, ACTION(act, ACT_ROUGHER)},
	{"Smoother", '<', 0, ACTION(act, ACT_SMOOTHER)},
	{"New seed", 'n', 0, ACTION(act, ACT_SEED)},
};

static bool motion(void *self, int x, int y)
{
	Curves *s = self;
	if (s->dragging >= 0)
		s->ctrl[s->dragging] = (PointF){x, y};
	return lab_view_motion(s, x, y);
}

static bool press(void *self, int x, int y)
{
	Curves *s = self;
	s->refused = NULL;
	if (s->mode != MODE_BEZIER) {
		s->mode = MODE_BEZIER; /* a click starts drawing your own curve */
		s->nctrl = 0;
	}
	s->dragging = nearest(s, x, y);
	if (s->dragging < 0 && s->nctrl < MAX_CTRL) {
		s->ctrl[s->nctrl++] = (PointF){x, y};
		s->dragging = (int)s->nctrl - 1;
	} else if (s->dragging < 0) {
		snprintf(s->message, sizeof s->message, "at most %d control points", MAX_CTRL);
		s->refused = s->message;
	}
	s->done = !s->refused; /* a point added, or moved by the drag that follows */
	return true;
}

static bool release(void *self, int x, int y)
{
	(void)x;
	(void)y;
	((Curves *)self)->dragging = -1;
	return false;
}

static bool clear(void *self)
{
	Curves *s = self;
	forget(s, 0);
	s->nctrl = 0;
	s->koch_length = 0;
	return true;
}

/*
 * pose (lab.h): a Bezier task's control points put at its numbers, canvas
 * pixels (y down, as clicked and as the table lists them), and its t, the
 * construction drawn by de Casteljau; a Koch task's curve (not a
 * snowflake) to its depth on a segment of its length in pixels, centred
 * on the canvas however wide (Clear gives the fitted segment back).
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Curves *s = self;
	clear(s);
	s->dragging = -1;
	s->refused = NULL;
	if (t->algo == EXERCISE_KOCH) {
		s->mode = MODE_KOCH;
		s->shape = KOCH_CURVE;
		s->depth = t->depth;
		s->koch_length = t->length;
		return true;
	}
	s->mode = MODE_BEZIER;
	s->construction = true;
	s->bernstein = false;
	s->t = t->t100 / 100.0;
	for (int i = 0; i < t->nctrl; i++)
		s->ctrl[i] = (PointF){t->cx[i], t->cy[i]};
	s->nctrl = (size_t)t->nctrl;
	return true;
}

static void polyline(Canvas *c, const PointF *p, size_t n, bool closed, uint32_t color)
{
	for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); i++) {
		PointF a = p[i], b = p[(i + 1) % n];
		line_draw(c, (int)floor(a.x + 0.5), (int)floor(a.y + 0.5), (int)floor(b.x + 0.5),
		          (int)floor(b.y + 0.5), color);
	}
}

/*
 * The levels of de Casteljau's construction drawn: all of them (n, the
 * control polygon being level 0 and the curve point level n - 1) when it
 * is shown, or while stepping the levels of the steps done.
 */
static size_t levels_shown(const Curves *s, size_t n)
{
	if (s->shown >= 0)
		return (size_t)s->shown < n ? (size_t)s->shown : n;
	return s->construction ? n : 0;
}

static void draw_bezier(Curves *s, Canvas *c, const PointF *ctrl, size_t n, bool detail)
{
	if (n == 0)
		return;
	/* The control polygon, dashed, and the control points. */
	LinePen pen = {LINE_DASHED, 0};
	for (size_t i = 0; i + 1 < n; i++)
		line_styled(c, &pen, (int)ctrl[i].x, (int)ctrl[i].y, (int)ctrl[i + 1].x,
		            (int)ctrl[i + 1].y, THEME_AXIS);
	PointF *scratch = malloc((n + (size_t)s->segments + 1 + n * (n + 1) / 2) * sizeof *scratch);
	if (!scratch)
		return;
	PointF *curve = scratch + n, *levels = curve + s->segments + 1;
	s->method_gap = 0;
	for (int i = 0; i <= s->segments; i++) {
		double t = (double)i / s->segments;
		PointF a = bezier_casteljau(ctrl, n, t, scratch), b = bezier_bernstein(ctrl, n, t);
		curve[i] = s->bernstein ? b : a;
		double gap = hypot(a.x - b.x, a.y - b.y);
		s->method_gap = gap > s->method_gap ? gap : s->method_gap;
	}
	polyline(c, curve, (size_t)s->segments + 1, false, THEME_ACCENT);
	size_t shown = levels_shown(s, n);
	if (detail && n >= 2 && shown > 1) {
		/* Level r (n - r points) in its own colour; level 0 is the control polygon. */
		bezier_levels(ctrl, n, s->t, levels);
		size_t at = n;
		for (size_t r = 1; r < shown && r + 1 < n; r++) {
			polyline(c, levels + at, n - r, false, theme_casteljau[(r - 1) % THEME_CASTELJAU_LEN]);
			at += n - r;
		}
		if (shown == n) {
			PointF p = levels[n * (n + 1) / 2 - 1];
			canvas_fill_rect(c, (Rect){(int)p.x - 3, (int)p.y - 3, (int)p.x + 4, (int)p.y + 4},
			                 THEME_WHITE);
		}
	}
	for (size_t i = 0; i < n; i++)
		canvas_fill_rect(c, (Rect){(int)ctrl[i].x - 2, (int)ctrl[i].y - 2, (int)ctrl[i].x + 3,
		                           (int)ctrl[i].y + 3}, THEME_PREVIEW);
	free(scratch);
}

/*
 * The depth of the Koch figure drawn: the chosen one, or while stepping
 * that of the last step done (step j draws depth j), -1 before the first.
 */
static int koch_depth_shown(const Curves *s)
{
	return s->shown < 0 ? s->depth : (int)(s->shown < s->depth + 1 ? s->shown : s->depth + 1) - 1;
}

/* Whether the Koch figure is Koch mode's curve on a posed segment, which keeps its length. */
static bool koch_posed(const Curves *s)
{
	return s->mode == MODE_KOCH && s->shape == KOCH_CURVE && s->koch_length > 0;
}

/* The Koch curve's segment, or the snowflake's circumradius, in a w x h rectangle. */
static double koch_size(const Curves *s, int w, int h)
{
	if (koch_posed(s))
		return s->koch_length;
	return s->shape == KOCH_CURVE ? w * 0.9 : fmin(w, h) * 0.4;
}

/* The length of one side of the Koch figure (its initiator) in a w x h rectangle. */
static double koch_side(const Curves *s, int w, int h)
{
	return s->shape == KOCH_CURVE ? koch_size(s, w, h) : koch_size(s, w, h) * sqrt(3);
}

/*
 * The Koch figure of depth (0..KOCH_MAX_DEPTH) in the rectangle r, y down
 * on the canvas: a heap array of *n points (the caller frees it), or NULL.
 */
static PointF *koch_figure(const Curves *s, int depth, Rect r, size_t *n)
{
	int w = r.x1 - r.x0, h = r.y1 - r.y0;
	size_t cap = 3 * (koch_points(depth));
	PointF *p = malloc(cap * sizeof *p);
	if (!p)
		return NULL;
	double size = koch_size(s, w, h);
	if (s->shape == KOCH_CURVE) {
		/*
		 * Across 0.9 of the width, or a posed segment centred in the left
		 * half, beside the magnifier (zoom_panel), where it fits; y up in
		 * the curve's own frame: flip into the canvas.
		 */
		double y = r.y0 + h * 0.7, x = r.x0 + w * 0.05;
		if (koch_posed(s))
			x = r.x0 + fmax(w * 0.05, (w / 2.0 - size) / 2);
		*n = koch_curve((PointF){x, -y}, (PointF){x + size, -y}, depth, p, cap);
	} else {
		*n = koch_snowflake((PointF){r.x0 + w / 2.0, -(r.y0 + h / 2.0 + size * 0.1)}, size, depth,
		                    s->shape == KOCH_ANTI, p, cap);
	}
	for (size_t i = 0; i < *n; i++)
		p[i].y = -p[i].y;
	return p;
}

static void draw_koch(const Curves *s, Canvas *c, Rect r)
{
	size_t n;
	int depth = koch_depth_shown(s);
	PointF *p = depth >= 0 ? koch_figure(s, depth, r, &n) : NULL;
	if (!p)
		return;
	if (s->shape != KOCH_CURVE)
		poly_fill_f(c, p, n, POLY_NONZERO, THEME_KOCH);
	polyline(c, p, n, s->shape != KOCH_CURVE, THEME_PREVIEW);
	free(p);
}

/* What the Bezier picture shows: "de Casteljau, t = 0.50" and the construction drawn. */
static void describe_bezier(const Curves *s, size_t n, char *buf, size_t len)
{
	const char *method = s->bernstein ? "Bernstein" : "de Casteljau";
	size_t shown = levels_shown(s, n);
	if (s->shown > 0)
		snprintf(buf, len, "%s, t = %.2f: level %zu of 0..%zu", method, s->t, shown - 1, n - 1);
	else if (s->shown == 0)
		snprintf(buf, len, "%s, t = %.2f: no level yet", method, s->t);
	else if (shown > 0)
		snprintf(buf, len, "%s, construction at t = %.2f", method, s->t);
	else
		snprintf(buf, len, "%s", method);
}

/* What the Koch picture shows: "Koch snowflake, depth 3: 192 segments". */
static void describe_koch(const Curves *s, char *buf, size_t len)
{
	int depth = koch_depth_shown(s);
	if (depth < 0)
		snprintf(buf, len, "Koch %s: step 0, nothing drawn yet", shape_names[s->shape]);
	else
		snprintf(buf, len, "Koch %s, depth %d: %zu segments", shape_names[s->shape], depth,
		         (koch_points(depth) - 1) * (s->shape == KOCH_CURVE ? 1 : 3));
}

/* The demo's cubic in its w x h quarter of the canvas (at the canvas's origin). */
static void demo_controls(int w, int h, PointF out[4])
{
	out[0] = (PointF){w * 0.1, h * 0.85};
	out[1] = (PointF){w * 0.25, h * 0.15};
	out[2] = (PointF){w * 0.75, h * 0.2};
	out[3] = (PointF){w * 0.9, h * 0.8};
}

static void draw_terrain(const Curves *s, Canvas *c, Rect r)
{
	double h[TERRAIN_N];
	int w = r.x1 - r.x0, ht = r.y1 - r.y0;
	terrain_midpoint(h, TERRAIN_N, w, s->roughness, s->seed);
	PointF poly[TERRAIN_N + 2];
	for (int i = 0; i < TERRAIN_N; i++)
		poly[i] = (PointF){r.x0 + (double)w * i / (TERRAIN_N - 1), r.y0 + ht * 0.6 - h[i]};
	poly[TERRAIN_N] = (PointF){r.x1, r.y1};
	poly[TERRAIN_N + 1] = (PointF){r.x0, r.y1};
	/* Sky, the land, then water up to the sea level. */
	canvas_fill_rect(c, r, THEME_SKY);
	poly_fill_f(c, poly, TERRAIN_N + 2, POLY_EVEN_ODD, THEME_LAND);
	polyline(c, poly, TERRAIN_N, false, THEME_RIDGE);
	int sea = r.y0 + ht * 3 / 4;
	for (int x = r.x0; x < r.x1; x++)
		for (int y = sea; y < r.y1; y++)
			if (canvas_get(c, x, y, 0) == THEME_SKY)
				canvas_put(c, x, y, THEME_WATER);
}

static void draw_fern(const Curves *s, Canvas *c, Rect r)
{
	PointF *p = malloc(FERN_POINTS * sizeof *p);
	if (!p)
		return;
	fern_points(s->seed, FERN_POINTS, p);
	double scale = fmin((r.x1 - r.x0) / 6.0, (r.y1 - r.y0) / 10.5);
	double cx = (r.x0 + r.x1) / 2.0;
	for (size_t i = 20; i < FERN_POINTS; i++)
		canvas_put(c, (int)(cx + p[i].x * scale), (int)(r.y1 - 4 - p[i].y * scale), THEME_FERN);
	free(p);
}

static void label(Canvas *c, Rect r, const char *text)
{
	font_draw(c, r.x0 + 8, r.y0 + 6, text, THEME_DIM, 1);
}

/*
 * How far right Bezier mode's caption cap moves so that it hides no
 * control point (a posed task's, near the corner): past the points under
 * it, where it then fits in the width; else 0.
 */
static int caption_shift(const Curves *s, Rect cap, int width)
{
	int dx = 0;
	for (bool moved = s->mode == MODE_BEZIER; moved;) {
		moved = false;
		for (size_t i = 0; i < s->nctrl; i++) {
			int x = (int)s->ctrl[i].x, y = (int)s->ctrl[i].y;
			if (x + 3 > cap.x0 + dx && x - 2 < cap.x1 + dx && y + 3 > cap.y0 && y - 2 < cap.y1) {
				dx = x + 3 + THEME_CAPTION_X - cap.x0;
				moved = true;
			}
		}
	}
	return cap.x1 + dx <= width ? dx : 0;
}

static void draw(void *self, Canvas *c)
{
	Curves *s = self;
	canvas_clear(c, THEME_BG);
	Rect all = {0, 0, c->width, c->height};
	char title[128];
	switch (s->mode) {
	case MODE_ALL: {
		int mx = c->width / 2, my = c->height / 2;
		Rect q[4] = {{0, 0, mx, my}, {mx, 0, c->width, my}, {0, my, mx, c->height},
		             {mx, my, c->width, c->height}};
		Canvas sub;
		canvas_sub(c, q[0], &sub);
		int w = sub.width, h = sub.height;
		PointF demo[4];
		demo_controls(w, h, demo);
		draw_bezier(s, &sub, demo, 4, true);
		char text[96] = "Bezier: ";
		describe_bezier(s, 4, text + strlen(text), sizeof text - strlen(text));
		label(&sub, (Rect){0, 0, w, h}, text);
		canvas_sub(c, q[1], &sub);
		int64_t shown = s->shown;
		s->shown = -1; /* the demo steps its Bezier, not the Koch figure */
		draw_koch(s, &sub, (Rect){0, 0, sub.width, sub.height});
		describe_koch(s, text, sizeof text);
		s->shown = shown;
		label(&sub, (Rect){0, 0, sub.width, sub.height}, text);
		canvas_sub(c, q[2], &sub);
		draw_terrain(s, &sub, (Rect){0, 0, sub.width, sub.height});
		label(&sub, (Rect){0, 0, sub.width, sub.height}, "Midpoint terrain");
		canvas_sub(c, q[3], &sub);
		draw_fern(s, &sub, (Rect){0, 0, sub.width, sub.height});
		label(&sub, (Rect){0, 0, sub.width, sub.height}, "Barnsley fern");
		canvas_fill_rect(c, (Rect){mx, 0, mx + 1, c->height}, THEME_GRID);
		canvas_fill_rect(c, (Rect){0, my, c->width, my + 1}, THEME_GRID);
		return;
	}
	case MODE_BEZIER: {
		draw_bezier(s, c, s->ctrl, s->nctrl, true);
		int used = snprintf(title, sizeof title, "Bezier of degree %zu, %d segments, ",
		                    s->nctrl ? s->nctrl - 1 : 0, s->segments);
		describe_bezier(s, s->nctrl, title + used, sizeof title - (size_t)used);
		break;
	}
	case MODE_KOCH:
		draw_koch(s, c, all);
		describe_koch(s, title, sizeof title);
		break;
	case MODE_TERRAIN:
		draw_terrain(s, c, all);
		snprintf(title, sizeof title, "Midpoint displacement terrain: roughness s = %.2f, seed %llu",
		         s->roughness, (unsigned long long)s->seed);
		break;
	case MODE_FERN:
		draw_fern(s, c, all);
		snprintf(title, sizeof title, "Barnsley fern: %d points, seed %llu", FERN_POINTS,
		         (unsigned long long)s->seed);
		break;
	}
	const char *hint =
		s->mode == MODE_BEZIER && s->nctrl == 0 ? "Click control points; drag one to move it." : NULL;
	Canvas right;
	canvas_sub(c, (Rect){caption_shift(s, caption_rect(title, hint, s->message), c->width), 0,
	                     c->width, c->height}, &right);
	caption_draw(&right, title, hint, s->message);
}

static const char *refusal(const void *self)
{
	return ((const Curves *)self)->refused;
}

static LabProgress progress(void *self)
{
	Curves *s = self;
	return lab_progress(&s->done, s->dragging < 0);
}

static void status(const void *self, char *buf, size_t len)
{
	const Curves *s = self;
	if (s->mode == MODE_BEZIER)
		snprintf(buf, len, "Bezier, %zu points | (%d, %d) | methods differ by %.1e px",
		         s->nctrl, s->view.pointer.x, s->view.pointer.y, s->method_gap);
	else
		snprintf(buf, len, "%s | (%d, %d) | b, k, t, f choose; a click starts a Bezier",
		         mode_names[s->mode], s->view.pointer.x, s->view.pointer.y);
}

/*
 * Stepping (lab.h's LabSteps).  The run is the Bezier construction at t
 * (Bezier mode, and the demo's cubic, whose quarter starts at the canvas's
 * origin), one level a step: step r computes level r, so with k steps done
 * levels 0..k - 1 are drawn; or the Koch figure, one depth a step: step n
 * draws depth n.  Terrain and the fern have no steps.
 */
typedef enum { RUN_NONE, RUN_BEZIER, RUN_KOCH } RunKind;

typedef struct {
	RunKind kind;
	const PointF *ctrl; /* RUN_BEZIER: n control points, canvas pixels */
	size_t n;
	PointF demo[4];
} Run;

static void current_run(const Curves *s, Run *r)
{
	*r = (Run){RUN_NONE, NULL, 0, {{0, 0}}};
	if (s->mode == MODE_KOCH) {
		r->kind = RUN_KOCH;
	} else if (s->mode == MODE_ALL) {
		r->kind = RUN_BEZIER;
		demo_controls(s->view.width / 2, s->view.height / 2, r->demo);
		r->ctrl = r->demo;
		r->n = 4;
	} else if (s->mode == MODE_BEZIER && s->nctrl >= 2) {
		*r = (Run){RUN_BEZIER, s->ctrl, s->nctrl, {{0, 0}}};
	}
}

static int64_t steps_count(const void *self)
{
	const Curves *s = self;
	Run r;
	current_run(s, &r);
	return r.kind == RUN_KOCH ? s->depth + 1 : (int64_t)r.n;
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Curves *s = self;
	s->shown = k;
	draw(s, c);
	s->shown = -1;
}

static Trace *steps_trace(const void *self)
{
	const Curves *s = self;
	Run r;
	current_run(s, &r);
	if (r.kind == RUN_KOCH)
		return trace_koch(s->depth, koch_side(s, s->view.width, s->view.height));
	return r.kind == RUN_BEZIER ? trace_bezier(s->t, r.ctrl, r.n) : NULL;
}

/* Level r's points of the construction at t: a heap array of n (n + 1) / 2 (all levels), or NULL. */
static PointF *run_levels(const Curves *s, const Run *r)
{
	PointF *levels = malloc(r->n * (r->n + 1) / 2 * sizeof *levels);
	if (levels)
		bezier_levels(r->ctrl, r->n, s->t, levels);
	return levels;
}

/* The first point of level r in the levels array: after levels of n, n - 1, ... points. */
static size_t level_start(size_t n, size_t r)
{
	return r * n - r * (r - 1) / 2;
}

/*
 * The focus of step k - 1: the middle point of the level it computed (the
 * first control point before any), or the Koch figure's first point.
 */
static Point steps_focus(const void *self, int64_t k)
{
	const Curves *s = self;
	Run r;
	current_run(s, &r);
	PointF p = {0, 0};
	if (r.kind == RUN_BEZIER) {
		PointF *levels = run_levels(s, &r);
		size_t level = k > 0 ? (size_t)(k - 1) : 0;
		if (levels)
			p = levels[level_start(r.n, level) + (r.n - level - 1) / 2];
		free(levels);
	} else if (r.kind == RUN_KOCH) {
		size_t n;
		PointF *f = koch_figure(s, k > 0 ? (int)(k - 1) : 0,
		                        (Rect){0, 0, s->view.width, s->view.height}, &n);
		if (f)
			p = f[0];
		free(f);
	}
	return (Point){(int)floor(p.x + 0.5), (int)floor(p.y + 0.5)};
}

/*
 * Over the magnifier, the exact curve: the Bezier curve (flattened to a
 * twentieth of a pixel) with, for step k - 1, the exact points of the
 * level it computed as crosses; or the Koch polyline of the depth drawn.
 */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	const Curves *s = self;
	Run r;
	current_run(s, &r);
	if (r.kind == RUN_KOCH) {
		int depth = k < 0 ? s->depth : (int)k - 1;
		size_t n;
		PointF *f = depth >= 0 ? koch_figure(s, depth, (Rect){0, 0, s->view.width, s->view.height},
		                                      &n) : NULL;
		if (f)
			zoom_ideal_polyline(v, c, f, n, s->shape != KOCH_CURVE, THEME_IDEAL);
		free(f);
		return;
	}
	if (r.kind != RUN_BEZIER)
		return;
	size_t need = bezier_flatten_tol(r.ctrl, r.n, 0.05, NULL, 0);
	PointF *curve = need ? malloc(need * sizeof *curve) : NULL;
	if (curve && bezier_flatten_tol(r.ctrl, r.n, 0.05, curve, need) == need)
		zoom_ideal_polyline(v, c, curve, need, false, THEME_IDEAL);
	free(curve);
	PointF *levels = k > 0 ? run_levels(s, &r) : NULL;
	if (levels) {
		size_t level = (size_t)(k - 1), at = level_start(r.n, level);
		for (size_t i = 0; i < r.n - level; i++)
			zoom_midpoint(v, c, levels[at + i], THEME_WHITE);
	}
	free(levels);
}

/*
 * The questions of step j (question.h), typed: the points of the de
 * Casteljau level it computes (level 0, the control points, is given),
 * also right as worked from the student's level before (QuestionCell.level),
 * typed or clicked a point at a time (QuestionCell.points);
 * Koch's segments and total length at depth j (depth 0 is given).
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	Run r;
	current_run(self, &r);
	*q = (StepQuestion){0};
	if (j == 0 || r.kind == RUN_NONE)
		return false;
	if (r.kind == RUN_BEZIER) {
		QuestionCell *c = question_cell(q, 0, j, 1, 1, "P_i^r",
		                                "the points of level %lld (x, y each)", (long long)j);
		c->level = true;
		c->points = true; /* the table's points are canvas coordinates, as clicked */
		c->t = ((const Curves *)self)->t;
		return true;
	}
	question_cell(q, 0, j, 1, 1, "each segment", "the number of segments at depth %lld",
	              (long long)j);
	question_cell(q, 0, j, 3, 1, "each segment", "the total length at depth %lld", (long long)j);
	return true;
}

const Lab lab_curves = {
	.number = 7, .name = "curves", .title = "Curves and fractals",
	.summary = "Bezier curves, the Koch snowflake, fractal terrain and a fern.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .press = press, .release = release,
	.motion = motion, .resize = lab_view_resize, .pose = pose_task,
	.poses = 1u << EXERCISE_BEZIER | 1u << EXERCISE_KOCH,
	.steps = &(const LabSteps){
		.question = steps_question,
		LAB_STEPS("the Bezier construction at t, one de Casteljau level a step\n"
		          "(also the demo's cubic), or in Koch mode one depth a step"),
	},
};
