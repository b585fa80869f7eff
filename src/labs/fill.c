/*
 * Lab 4, Polygon filling.
 *
 * The lab keeps its own picture, the paper, because seed fills work on
 * pixels: polygons are drawn on it as outlines in the boundary colour, and
 * fills recolour its pixels.  Left clicks add polygon vertices (with a rubber
 * band) by the rule of polyedit.h: Enter, a click on the first vertex, or a
 * second click on the last one (a double click) closes the polygon.  With a
 * seed fill chosen, a click
 * fills from that pixel; with scan-line fill, a click fills the polygons
 * around the pointer through the edge table and active edge list.  Animate
 * shows the textbook order of a seed fill, or scan-line fill row by row,
 * spreading over time, with the stack depth in the status line.  A seed
 * fill that leaves the polygon it was started in says so and why
 * (fillregion.h); the last fill can be stepped through (lastfill.h).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/fill.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "ui/caption.h"
#include "labs/fill/fillregion.h"
#include "ui/grow.h"
#include "labs/fill/lastfill.h"
#include "labs/lab.h"
#include "ui/polyedit.h"
#include "ui/prompt.h"
#include "ui/question.h"
#include "ui/theme.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Draw: click vertices; Enter, a click on the first vertex or a double click\n"
	"closes (or type them, t: x1 y1 x2 y2 ... in pixels from the top-left; i types\n"
	"a seed point).  Flood fill recolours the seed's colour; boundary fill stops at\n"
	"the outline colour.  Animate plays a seed fill in the textbook recursive\n"
	"order, its neighbours as the manual's FloodFill4 (n) or boundaryFill (N) try\n"
	"them (scan-line: row by row); here Space, +, - and . pause, speed and step\n"
	"that animation, not the stepper: step with Right and Left.  Escape cancels.";

enum {
	ANIM_SECONDS = 4,    /* an animated fill takes about this long */
	ANIM_MIN_RATE = 300, /* pixels (or rows) a second at least */
	BOUNDARY = THEME_TEXT,
};

typedef enum { TOOL_DRAW, TOOL_FLOOD, TOOL_BOUNDARY, TOOL_SCANLINE } Tool;
typedef enum { PRESET_HOUSE, PRESET_STAR, PRESET_CONCAVE, PRESET_CHESS, PRESET_DIAMOND } Preset;

/* A recorded teaching fill, or scan-line rows, revealed over time. */
typedef struct {
	bool on;
	bool rows;              /* scan-line: reveal rows of `image` */
	SeedVisit *visits;      /* seed fills: pixels in visiting order (trace_fill.h) */
	size_t n, shown;
	double rate;            /* pixels (or rows) a second at x1 */
	/*
	 * The time shown so far, elapsed(): from_ms (0, or set by a step) plus
	 * ticked eighths of a millisecond (ms times the speed, a power of two
	 * from 1/8, is a whole number of them), so that ticks of a and b ms
	 * leave what one of a + b does, to the bit (lab.h).
	 */
	double from_ms;
	uint64_t ticked;

	uint32_t color;
	Canvas image;           /* scan-line: the filled result */
	int row0, row1;         /* rows of image that change */
} Anim;

typedef struct {
	LabView view; /* first: the canvas size and the pointer (lab.h) */
	Canvas paper;
	/*
	 * The paper's colour and its ink, the outlines' colour, at which a
	 * boundary fill stops: the lab's own, or a posed task's (white, black),
	 * whose picture (pose_task) lies at the paper's top-left corner.
	 */
	uint32_t ground, ink;
	Canvas picture;       /* the posed task's picture, or none (width 0) */
	int tool;             /* Tool */
	int conn;             /* Connectivity */
	int order;            /* FillOrder: the animated (teaching) fill's neighbour order */
	bool animate, nonzero;
	bool outline4;        /* outlines are drawn 4-connected (line_draw4), else 8 */
	bool paused;          /* the animation waits (space), or steps ('.') */
	double speed;         /* the animation's speed, x1 by default (+ and -) */
	int colour;
	Polygon *polys;       /* the closed polygons, on the heap */
	size_t npolys, cap;
	PolyEdit current;
	FillStats last;
	bool filled_once;
	Anim anim;
	LastFill run;         /* the last fill, for stepping (lastfill.h) */
	char message[160];
	const char *leak;     /* why the last seed fill left its region, or NULL */
	bool failed; /* some fill stopped part way for lack of memory */
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
	Prompt prompt; /* typed vertices (TYPED_VERTICES) or a seed point (TYPED_SEED) */
} Fill;

enum { TYPED_VERTICES, TYPED_SEED }; /* what the prompt's answer is */


static const char *const tool_names[] = {"draw polygon", "flood fill", "boundary fill",
                                         "scan-line fill"};

static void anim_stop(Anim *a)
{
	a->on = false;
	a->n = a->shown = 0;
	canvas_free(&a->image);
}

/*
 * Draws polygon p's outline onto c in the boundary colour: 8-connected
 * Bresenham lines, which an 8-connected fill crosses at every diagonal
 * step, or with 4-connected boundaries, which stop it.
 */
static void outline_on(const Fill *s, Canvas *c, const Polygon *p)
{
	for (size_t i = 0; i < p->n; i++) {
		Point a = p->v[i], b = p->v[(i + 1) % p->n];
		(s->outline4 ? line_draw4 : line_draw)(c, a.x, a.y, b.x, b.y, s->ink);
	}
}

static void outline(Fill *s, const Polygon *p)
{
	outline_on(s, &s->paper, p);
}

/*
 * Keeps the polygon v[0..n-1] (a heap array, which the lab now owns) and
 * outlines it; false, with v freed, if memory runs out.
 */
static bool keep_polygon(Fill *s, Point *v, size_t n)
{
	Polygon *p = lab_grow(s->polys, &s->cap, s->npolys, sizeof *p);
	if (!p) {
		free(v);
		snprintf(s->message, sizeof s->message, "out of memory: the polygon was not kept");
		return false;
	}
	s->polys = p;
	last_fill_free(&s->run); /* the picture changed past the last fill */
	s->polys[s->npolys] = (Polygon){v, n};
	outline(s, &s->polys[s->npolys++]);
	return true;
}

static void add_polygon(Fill *s, const Point *v, size_t n)
{
	Point *copy = malloc(n * sizeof *copy);
	if (!copy) {
		snprintf(s->message, sizeof s->message, "out of memory: the polygon was not kept");
		return;
	}
	memcpy(copy, v, n * sizeof *v);
	keep_polygon(s, copy, n);
}

/* Shape presets, built around (cx, cy) at scale u (pixels per unit). */
static void preset_house(Fill *s, int cx, int cy, int u)
{
	Point body[] = {{cx - 4 * u, cy + 4 * u}, {cx + 4 * u, cy + 4 * u}, {cx + 4 * u, cy - u},
	                {cx, cy - 5 * u}, {cx - 4 * u, cy - u}};
	Point door[] = {{cx - u, cy + 4 * u}, {cx + u, cy + 4 * u}, {cx + u, cy + u}, {cx - u, cy + u}};
	Point window[] = {{cx + 2 * u, cy}, {cx + 3 * u, cy}, {cx + 3 * u, cy + u},
	                  {cx + 2 * u, cy + u}};
	add_polygon(s, body, 5);
	add_polygon(s, door, 4);
	add_polygon(s, window, 4);
}

static void preset_star(Fill *s, int cx, int cy, int u)
{
	Point v[5];
	for (int k = 0; k < 5; k++) {
		double a = k * 4 * M_PI / 5;
		v[k] = (Point){cx + (int)floor(5 * u * sin(a) + 0.5), cy - (int)floor(5 * u * cos(a) + 0.5)};
	}
	add_polygon(s, v, 5);
}

static void preset_concave(Fill *s, int cx, int cy, int u)
{
	Point v[] = {{cx - 5 * u, cy - 4 * u}, {cx + 5 * u, cy - 4 * u}, {cx + 5 * u, cy + 4 * u},
	             {cx + u, cy + 4 * u},     {cx + u, cy - u},        {cx - u, cy - u},
	             {cx - u, cy + 4 * u},     {cx - 5 * u, cy + 4 * u}, {cx - 3 * u, cy}};
	add_polygon(s, v, 9);
}

/* A 4x4 chessboard turned 45 degrees: its cells touch only at corners along diagonals. */
static void preset_chess(Fill *s, int cx, int cy, int u)
{
	int h = 4 * u; /* the board's top corner is 4u above its centre */
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			/* Corner (i, j) of the grid maps to (cx + (i - j) * u, cy + (i + j - 4) * u). */
			Point v[4];
			int ii[4] = {i, i + 1, i + 1, i}, jj[4] = {j, j, j + 1, j + 1};
			for (int k = 0; k < 4; k++)
				v[k] = (Point){cx + (ii[k] - jj[k]) * u, cy + (ii[k] + jj[k]) * u - h};
			add_polygon(s, v, 4);
		}
}

/*
 * A diamond of 45-degree edges around a diamond hole: every step of their
 * Bresenham edges is diagonal, so an 8-connected fill of the ring leaks out
 * of it and into the hole everywhere, unless the boundaries are 4-connected.
 */
static void preset_diamond(Fill *s, int cx, int cy, int u)
{
	Point ring[] = {{cx, cy - 5 * u}, {cx + 5 * u, cy}, {cx, cy + 5 * u}, {cx - 5 * u, cy}};
	Point hole[] = {{cx, cy - 2 * u}, {cx + 2 * u, cy}, {cx, cy + 2 * u}, {cx - 2 * u, cy}};
	add_polygon(s, ring, 4);
	add_polygon(s, hole, 4);
}

static void forget_polygons(Fill *s)
{
	for (size_t i = 0; i < s->npolys; i++)
		free(s->polys[i].v);
	s->npolys = 0;
}

/* The paper with nothing drawn on it: its colour, and a posed task's picture. */
static void lay_ground(Fill *s)
{
	canvas_clear(&s->paper, s->ground);
	if (s->picture.width > 0)
		canvas_copy(&s->paper, &s->picture, s->picture.clip);
}

static void clear_paper(Fill *s)
{
	canvas_free(&s->picture);
	s->ground = THEME_BG;
	s->ink = BOUNDARY;
	lay_ground(s);
	forget_polygons(s);
	polyedit_clear(&s->current);
	s->filled_once = false;
	s->leak = NULL;
	anim_stop(&s->anim);
	last_fill_free(&s->run);
}

static int unit(const Fill *s, int parts)
{
	int m = s->view.width < s->view.height ? s->view.width : s->view.height;
	int u = m / parts;
	return u < 1 ? 1 : u;
}

/* The demo: the four presets in the four quarters, some of them filled. */
static void demo(Fill *s)
{
	int u = unit(s, 28), w = s->view.width, h = s->view.height;
	preset_house(s, w / 4, h / 4 + u, u);
	preset_star(s, 3 * w / 4, h / 4 + u / 2, u);
	preset_concave(s, w / 4, 3 * h / 4, u);
	preset_chess(s, 3 * w / 4, 3 * h / 4 - u / 2, u);
	fill_flood(&s->paper, w / 4 - 2 * u, h / 4 + 2 * u, theme_fill_colours[0], FILL_4, NULL);
	/* The star is polygon 3, after the house's body, door and window. */
	poly_fill(&s->paper, s->polys[3].v, s->polys[3].n, POLY_NONZERO, theme_fill_colours[3]);
	outline(s, &s->polys[3]);
	/* Alternate cells of the board, each boundary-filled from its centre. */
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			if ((i + j) % 2 == 0)
				fill_boundary(&s->paper, 3 * w / 4 + (i - j) * u,
				              3 * h / 4 - u / 2 + (i + j + 1) * u - 4 * u, theme_fill_colours[2],
				              s->ink, FILL_4, NULL);
}

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Fill *s = calloc(1, sizeof *s);
	if (!s || !canvas_new(&s->paper, width, height)) {
		free(s);
		return NULL;
	}
	s->view.width = width;
	s->view.height = height;
	s->conn = FILL_4;
	s->speed = 1;
	s->tool = TOOL_DRAW;
	clear_paper(s);
	demo(s);
	return s;
}

static void destroy(void *self)
{
	Fill *s = self;
	anim_stop(&s->anim);
	free(s->anim.visits);
	last_fill_free(&s->run);
	canvas_free(&s->paper);
	canvas_free(&s->picture);
	forget_polygons(s);
	free(s->polys);
	polyedit_free(&s->current);
	free(s);
}

/* The paper keeps what fits of its pixels at the new size. */
static bool resize(void *self, int w, int h)
{
	Fill *s = self;
	Canvas n;
	if (w < 1 || h < 1 || !canvas_new(&n, w, h))
		return true;
	canvas_clear(&n, s->ground);
	canvas_copy(&n, &s->paper, (Rect){0, 0, w, h});
	canvas_free(&s->paper);
	s->paper = n;
	s->view.width = w;
	s->view.height = h;
	anim_stop(&s->anim);
	last_fill_free(&s->run);
	return true;
}

static void close_polygon(void *self, int unused)
{
	Fill *s = self;
	(void)unused;
	if (polyedit_closable(&s->current)) {
		size_t n;
		Point *v = polyedit_take(&s->current, &n);
		keep_polygon(s, v, n);
	} else {
		snprintf(s->message, sizeof s->message, "a polygon needs at least three vertices");
		polyedit_clear(&s->current);
	}
}

static double anim_rate(size_t n)
{
	double r = (double)n / ANIM_SECONDS;
	return r < ANIM_MIN_RATE ? ANIM_MIN_RATE : r;
}

/* Fills c from (x, y) by the lab's seed method at conn, the fast span fill. */
static FillStatus fill_on(Fill *s, Canvas *c, int x, int y, Connectivity conn, FillStats *stats)
{
	uint32_t col = theme_fill_colours[s->colour];
	if (s->tool == TOOL_BOUNDARY)
		return fill_boundary(c, x, y, col, s->ink, conn, stats);
	return fill_flood(c, x, y, col, conn, stats);
}

/* The reasons a seed fill leaves its region, as the status line gives them. */
static const char leak_diagonal[] =
	"leaked through a diagonal gap: an 8-connected fill needs a 4-connected boundary";
static const char leak_boundary_gap[] =
	"leaked through a gap in the outline: part of it is not in the boundary colour";
static const char leak_flood_gap[] =
	"leaked through a gap in the outline: the seed's colour runs on past it";

/*
 * Judges the fill from (x, y) that turned before into after: if it
 * recoloured pixels outside the seed's region (fillregion.h), says so and
 * why.  An 8-connected fill whose 4-connected twin stays in leaked through
 * a diagonal gap; any other leak went through a gap in the outline.
 */
static void judge_leak(Fill *s, const Canvas *before, const Canvas *after, int x, int y)
{
	bool inside;
	if (fill_leaked(before, after, s->polys, s->npolys, s->ink, x, y, &inside) == 0)
		return;
	const char *why = s->tool == TOOL_BOUNDARY ? leak_boundary_gap : leak_flood_gap;
	Canvas twin;
	if (s->conn == FILL_8 && canvas_new(&twin, before->width, before->height)) {
		canvas_copy(&twin, before, twin.clip);
		FillStats unused;
		if (fill_on(s, &twin, x, y, FILL_4, &unused) == FILL_OK &&
		    fill_leaked(before, &twin, s->polys, s->npolys, s->ink, x, y, NULL) == 0)
			why = leak_diagonal;
		canvas_free(&twin);
	}
	s->leak = why;
	snprintf(s->message, sizeof s->message, "%s: %s",
	         inside ? "Left its polygon" : "Ran into a polygon", why);
}

/*
 * Starts the animation of the teaching fill recorded in the run: its pixels
 * are revealed in the textbook order over time (the paper stays as it was
 * until they are).  False if memory runs out.
 */
static bool animate_run(Fill *s)
{
	const SeedRecord *r = &s->run.seed;
	size_t n = (size_t)r->n;
	SeedVisit *v = realloc(s->anim.visits, (n ? n : 1) * sizeof *v);
	if (!v)
		return false;
	if (n)
		memcpy(v, r->visit, n * sizeof *v); /* an empty record may have no array */
	Anim *a = &s->anim;
	a->visits = v;
	a->n = n;
	a->on = n > 0;
	a->rows = false;
	a->color = s->run.color;
	a->rate = anim_rate(n);
	a->from_ms = 0;
	a->ticked = 0;
	s->last = (FillStats){.pixels = n};
	for (size_t k = 0; k < n; k++)
		if (v[k].depth > s->last.max_depth)
			s->last.max_depth = v[k].depth;
	return true;
}

/*
 * A seed fill from (x, y), kept as the run to step: the fast span fill, or,
 * animated, the teaching fill (trace_fill.h's seed record, the same pixels
 * in the textbook order), revealed over time.
 */
static void seed_fill(Fill *s, int x, int y)
{
	anim_stop(&s->anim);
	Canvas before;
	if (!canvas_new(&before, s->paper.width, s->paper.height)) {
		s->failed = true;
		snprintf(s->message, sizeof s->message, "out of memory: nothing filled");
		return;
	}
	canvas_copy(&before, &s->paper, before.clip);
	bool kept = last_fill_seed(&s->run, &before, x, y, theme_fill_colours[s->colour],
	                           s->tool == TOOL_BOUNDARY, s->ink, (Connectivity)s->conn,
	                           (FillOrder)s->order, s->animate);
	FillStatus st = FILL_OK;
	if (s->animate) {
		if (!kept || !animate_run(s))
			st = FILL_ERR_NOMEM;
		else if (s->npolys > 0) /* judged on the run's last picture, the fill's result */
			judge_leak(s, &before, last_fill_at(&s->run, last_fill_steps(&s->run)), x, y);
	} else {
		st = fill_on(s, &s->paper, x, y, (Connectivity)s->conn, &s->last);
		judge_leak(s, &before, &s->paper, x, y);
		if (!kept)
			snprintf(s->message, sizeof s->message, "out of memory: this fill cannot be stepped");
	}
	canvas_free(&before);
	s->filled_once = true;
	if (st != FILL_OK) {
		s->failed = true;
		snprintf(s->message, sizeof s->message, "out of memory: the fill stopped part way");
	}
}

static const char *failure(const void *self)
{
	const Fill *s = self;
	return s->failed ? "out of memory: a fill stopped part way" : NULL;
}

/*
 * The polygon a scan-line fill fills: the last one whose outline goes round
 * (x, y) (non-zero winding, whatever the fill rule), else the last drawn;
 * -1 when there is none.  A scan-line fill fills a polygon, not a seeded
 * region, so the click only selects.
 */
static int selected_polygon(const Fill *s, int x, int y)
{
	for (size_t i = s->npolys; i-- > 0;)
		if (polygon_winding_at(&s->polys[i], x, y) != 0)
			return (int)i;
	return s->npolys ? (int)s->npolys - 1 : -1;
}

/*
 * Fills polygon sel with the polygons inside it as its inner contours (the
 * house's door and window): each inner contour runs against the outer one,
 * so it is a hole under the non-zero rule as under even-odd.
 */
static bool fill_with_holes(Fill *s, Canvas *target, size_t sel, FillRule rule, uint32_t col)
{
	const Polygon *p = &s->polys[sel];
	size_t total = p->n, nc = 1;
	for (size_t i = 0; i < s->npolys; i++)
		if (i != sel && polygon_inside(p, &s->polys[i])) {
			total += s->polys[i].n;
			nc++;
		}
	Point *pts = malloc(total * sizeof *pts);
	size_t *counts = malloc(nc * sizeof *counts);
	bool ok = pts && counts;
	if (ok) {
		memcpy(pts, p->v, p->n * sizeof *pts);
		counts[0] = p->n;
		size_t at = p->n, c = 1;
		bool outer_positive = polygon_area2(p) > 0;
		for (size_t i = 0; i < s->npolys; i++) {
			const Polygon *q = &s->polys[i];
			if (i == sel || !polygon_inside(p, q))
				continue;
			bool reverse = (polygon_area2(q) > 0) == outer_positive;
			for (size_t k = 0; k < q->n; k++)
				pts[at + k] = q->v[reverse ? q->n - 1 - k : k];
			at += q->n;
			counts[c++] = q->n;
		}
		/* The run to step is this fill, from the paper before it. */
		if (!last_fill_scan(&s->run, &s->paper, pts, counts, nc, rule, col))
			snprintf(s->message, sizeof s->message, "out of memory: this fill cannot be stepped");
		ok = poly_fill_contours(target, pts, counts, nc, rule, col);
	}
	free(pts);
	free(counts);
	return ok;
}

static void scanline_fill(Fill *s, int x, int y)
{
	FillRule rule = s->nonzero ? POLY_NONZERO : POLY_EVEN_ODD;
	uint32_t col = theme_fill_colours[s->colour];
	anim_stop(&s->anim);
	Canvas target = s->paper;
	bool animate = s->animate && canvas_new(&s->anim.image, s->paper.width, s->paper.height);
	if (animate) {
		canvas_copy(&s->anim.image, &s->paper, s->anim.image.clip);
		target = s->anim.image;
	}
	int sel = selected_polygon(s, x, y), hit = 0, top = s->view.height, bottom = 0;
	if (sel >= 0) {
		const Polygon *p = &s->polys[sel];
		if (!fill_with_holes(s, &target, (size_t)sel, rule, col))
			snprintf(s->message, sizeof s->message, "out of memory: nothing filled");
		for (size_t k = 0; k < p->n; k++) {
			top = p->v[k].y < top ? p->v[k].y : top;
			bottom = p->v[k].y > bottom ? p->v[k].y : bottom;
		}
		hit = 1;
	}
	/* Redraw the outlines the fill covered. */
	for (size_t i = 0; i < s->npolys; i++)
		outline_on(s, &target, &s->polys[i]);
	s->last = (FillStats){0};
	if (!hit)
		snprintf(s->message, sizeof s->message, "no polygon to fill: draw one first");
	if (animate && hit) {
		s->anim.on = true;
		s->anim.rows = true;
		s->anim.row0 = top < 0 ? 0 : top;
		s->anim.row1 = bottom >= s->view.height ? s->view.height : bottom + 1;
		s->anim.n = (size_t)(s->anim.row1 > s->anim.row0 ? s->anim.row1 - s->anim.row0 : 0);
		s->anim.rate = anim_rate(s->anim.n) / 20;
		if (s->anim.rate < 30)
			s->anim.rate = 30;
		s->anim.from_ms = 0;
		s->anim.ticked = 0;
	} else if (animate) {
		canvas_free(&s->anim.image);
	}
	s->filled_once = hit > 0;
}

/* The animation time elapsed, in milliseconds. */
static double elapsed(const Anim *a)
{
	return a->from_ms + (double)a->ticked / 8;
}

/* Copies the part of the animation ms more milliseconds reveal onto the paper. */
static void anim_advance(Fill *s, unsigned ms)
{
	Anim *a = &s->anim;
	a->ticked += (uint64_t)ms * (uint64_t)(s->speed * 8);
	double due = elapsed(a) * a->rate / 1000.0;
	size_t want = due < (double)a->n ? (size_t)due : a->n;
	for (; a->shown < want; a->shown++) {
		if (a->rows) {
			int y = a->row0 + (int)a->shown;
			canvas_copy(&s->paper, &a->image, (Rect){0, y, s->paper.width, y + 1});
		} else {
			canvas_put(&s->paper, a->visits[a->shown].x, a->visits[a->shown].y, a->color);
		}
	}
	if (a->shown == a->n)
		anim_stop(a);
}

static bool on_press(Fill *s, int x, int y)
{
	s->message[0] = 0;
	s->leak = NULL;
	s->refused = NULL;
	if (s->tool == TOOL_FLOOD || s->tool == TOOL_BOUNDARY)
		seed_fill(s, x, y);
	else if (s->tool == TOOL_SCANLINE)
		scanline_fill(s, x, y);
	else if (polyedit_press(&s->current, (Point){x, y}, &s->refused))
		close_polygon(s, 0);
	s->done = !s->refused; /* a fill, a vertex or a polygon: one action each */
	return true;
}

static void next_colour(void *self, int unused)
{
	Fill *s = self;
	(void)unused;
	s->colour = (s->colour + 1) % THEME_FILL_COLOURS;
}

/* The animation's speed doubles (by 2) or halves (by -2), from x1/8 to x64. */
static void anim_speed(void *self, int by)
{
	Fill *s = self;
	s->speed = by > 0 ? fmin(64, s->speed * by) : fmax(0.125, s->speed / -by);
}

/* A single step: the animation pauses and shows one more pixel (or row). */
static void anim_step(void *self, int unused)
{
	Fill *s = self;
	(void)unused;
	s->paused = true;
	if (!s->anim.on || s->anim.rate <= 0)
		return;
	/* Time enough for the next pixel: elapsed * rate / 1000 just past shown + 1. */
	s->anim.from_ms = ((double)s->anim.shown + 1.5) * 1000.0 / s->anim.rate;
	s->anim.ticked = 0;
	anim_advance(s, 0);
}

/* A preset replaces the paper with one shape in the middle. */
static void preset(void *self, int which)
{
	static void (*const build[])(Fill *s, int cx, int cy, int u) = {
		[PRESET_HOUSE] = preset_house, [PRESET_STAR] = preset_star,
		[PRESET_CONCAVE] = preset_concave, [PRESET_CHESS] = preset_chess,
		[PRESET_DIAMOND] = preset_diamond};
	Fill *s = self;
	clear_paper(s);
	build[which](s, s->view.width / 2, s->view.height / 2, unit(s, 14));
	s->done = true;
}

/*
 * The boundaries were switched between 8- and 4-connected: the paper is
 * drawn afresh with every outline in the new way (the fills made against
 * the old outlines go; Undo brings them back).
 */
static void redraw_outlines(void *self, int unused)
{
	Fill *s = self;
	(void)unused;
	lay_ground(s);
	anim_stop(&s->anim);
	s->filled_once = false;
	s->leak = NULL;
	last_fill_free(&s->run);
	for (size_t i = 0; i < s->npolys; i++)
		outline(s, &s->polys[i]);
	snprintf(s->message, sizeof s->message, "outlines redrawn %d-connected; fills cleared",
	         s->outline4 ? 4 : 8);
	s->done = true;
}

/* Type vertices, or a seed point: the polygon, or the fill, those clicks would make. */
static void type_input(void *self, int what)
{
	Fill *s = self;
	polyedit_clear(&s->current);
	if (what == TYPED_VERTICES)
		prompt_open(&s->prompt, "Polygon x1 y1 x2 y2 ... (pixels, y down):", 0, what);
	else
		prompt_open(&s->prompt, "Seed point x y (pixels, y down):", 2, what);
}

static bool typed_input(void *self, Prompt *p)
{
	Fill *s = self;
	int v[PROMPT_MAX_VALUES];
	if (p->tag == TYPED_SEED) {
		if (s->tool == TOOL_DRAW) {
			snprintf(p->error, sizeof p->error, "choose a fill first: f, b or s");
			return false;
		}
		if (!prompt_whole(p, 0, 1, 0, s->view.width - 1, "x", v) ||
		    !prompt_whole(p, 1, 1, 0, s->view.height - 1, "y", v + 1))
			return false;
		s->view.pointer = (Point){v[0], v[1]};
		on_press(s, v[0], v[1]);
		return true;
	}
	for (int i = 0; i < p->count; i += 2) {
		char names[32];
		snprintf(names, sizeof names, "x%d y%d", i / 2 + 1, i / 2 + 1);
		if (!prompt_whole(p, i, 2, -PROMPT_COORD_MAX, PROMPT_COORD_MAX, names, v + i))
			return false;
	}
	Point q[PROMPT_MAX_VALUES / 2];
	for (int i = 0; i < p->count / 2; i++)
		q[i] = (Point){v[2 * i], v[2 * i + 1]};
	s->message[0] = 0;
	add_polygon(s, q, (size_t)p->count / 2);
	s->done = true;
	return true;
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"Draw polygon", 'p', 0, RADIO(Fill, tool, TOOL_DRAW)},
	{"Flood fill", 'f', 0, RADIO(Fill, tool, TOOL_FLOOD)},
	{"Boundary fill", 'b', 0, RADIO(Fill, tool, TOOL_BOUNDARY)},
	{"Scan-line fill", 's', 0, RADIO(Fill, tool, TOOL_SCANLINE)},
	SEPARATOR,
	{"4-connected", '4', 0, RADIO(Fill, conn, FILL_4)},
	{"8-connected", '8', 0, RADIO(Fill, conn, FILL_8)},
	{"Neighbours right, left, down, up (FloodFill4)", 'n', 0,
	 RADIO(Fill, order, FILL_ORDER_FLOOD)},
	{"Neighbours right, down, left, up (boundaryFill)", 'N', 0,
	 RADIO(Fill, order, FILL_ORDER_BOUNDARY)},
	{"Animate", 'a', 0, TOGGLE(Fill, animate)},
	{"Non-zero winding", 'w', 0, TOGGLE(Fill, nonzero)},
	{"4-connected boundaries", 'o', 0, TOGGLE_THEN(Fill, outline4, redraw_outlines)},
	{"Next colour", 'c', 0, ACTION(next_colour, 0)},
	SEPARATOR,
	{"Pause animation", ' ', 0, TOGGLE(Fill, paused)},
	{"Animate faster", '+', 0, ACTION(anim_speed, 2)},
	{"Animate slower", '-', 0, ACTION(anim_speed, -2)},
	{"Step the animation", '.', 0, ACTION(anim_step, 0)},
	SEPARATOR,
	{"Close polygon", KEY_RETURN, 0, ACTION(close_polygon, 0)},
	{"House", 'H', 0, ACTION(preset, PRESET_HOUSE)},
	{"Star", 'S', 0, ACTION(preset, PRESET_STAR)},
	{"Concave shape", 'C', 0, ACTION(preset, PRESET_CONCAVE)},
	{"Chessboard", 'B', 0, ACTION(preset, PRESET_CHESS)},
	{"Diamond with a hole", 'D', 0, ACTION(preset, PRESET_DIAMOND)},
	SEPARATOR,
	{"Type vertices", 't', 0, ACTION(type_input, TYPED_VERTICES)},
	{"Type seed point", 'i', 0, ACTION(type_input, TYPED_SEED)},
};

static bool press(void *self, int x, int y)
{
	Fill *s = self;
	s->view.pointer = (Point){x, y};
	return on_press(s, x, y);
}

static bool on_key(void *self, unsigned key, unsigned mods)
{
	Fill *s = self;
	(void)mods;
	if (s->prompt.active) {
		prompt_answer(&s->prompt, key, typed_input, s);
		return true;
	}
	if (key == KEY_KP_ENTER) {
		close_polygon(s, 0);
		s->done = true;
		return true;
	}
	if (key == KEY_ESCAPE) {
		polyedit_clear(&s->current);
		anim_stop(&s->anim);
		return true;
	}
	return false;
}

static bool clear(void *self)
{
	Fill *s = self;
	clear_paper(s);
	s->prompt.active = false;
	return true;
}

/*
 * pose (lab.h).  A scan-line task: its polygon drawn (pixels, y down, as
 * --trace scanline takes them) and filled by scan-line fill, even-odd.  A
 * seed fill's: the paper becomes the task's (exercise_picture's) white,
 * with its picture at the top-left corner, so that the run's pixels are
 * the key's, and black ink (the picture's outline, where a boundary fill
 * stops and a polygon drawn after is outlined; Clear gives back the lab's
 * own paper); the fill, the connectivity and the order are chosen, Animate
 * is turned on for flood and boundary fill (the lab's textbook-order
 * fill, the one whose pixels are asked, is the animated one) and off for
 * the span fill (the fast fill is the span fill), and the seed is clicked.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Fill *s = self;
	clear(s);
	s->message[0] = 0;
	s->refused = NULL;
	if (t->algo == EXERCISE_SCANLINE) {
		Point v[EXERCISE_MAX_POLY];
		for (int i = 0; i < t->npoly; i++)
			v[i] = (Point){t->px[i], t->py[i]};
		s->tool = TOOL_SCANLINE;
		s->nonzero = false;
		add_polygon(s, v, (size_t)t->npoly);
		s->view.pointer = v[0];
		scanline_fill(s, v[0].x, v[0].y); /* the only polygon, wherever clicked */
	} else if (exercise_picture(t, &s->picture)) {
		s->ground = EXERCISE_BACKGROUND;
		s->ink = EXERCISE_OUTLINE;
		lay_ground(s);
		s->tool = t->algo == EXERCISE_BOUNDARY_FILL ? TOOL_BOUNDARY : TOOL_FLOOD;
		s->conn = t->conn == 8 ? FILL_8 : FILL_4;
		s->order = t->order;
		s->animate = t->algo != EXERCISE_SPAN_FLOOD_FILL;
		s->view.pointer = (Point){t->x0, t->y0};
		seed_fill(s, t->x0, t->y0);
	}
	if (s->run.kind != LAST_NONE)
		return true;
	clear(s); /* out of memory */
	return false;
}

static bool captures_keys(const void *self)
{
	return ((const Fill *)self)->prompt.active;
}

static bool tick(void *self, unsigned ms, double wall)
{
	Fill *s = self;
	(void)wall;
	if (!s->anim.on || s->paused)
		return false;
	anim_advance(s, ms);
	return true;
}

static bool animating(const void *self)
{
	const Fill *s = self;
	return s->anim.on && !s->paused;
}

/*
 * Draws the lab with picture in place of the paper (a step of the last
 * fill), with the outlines over it again when outlines is set, and the
 * animation's pixel when live (the paper, not a step of the run, whose
 * own marks are the magnifier's).
 */
static void draw_from(Fill *s, Canvas *c, const Canvas *picture, bool outlines, bool live)
{
	canvas_copy(c, picture, (Rect){0, 0, c->width, c->height});
	for (size_t i = 0; outlines && i < s->npolys; i++)
		outline_on(s, c, &s->polys[i]);
	/* The polygon being drawn, with its rubber-band edge. */
	polyedit_draw(&s->current, c, NULL, (Point){s->view.pointer.x, s->view.pointer.y}, s->tool == TOOL_DRAW, true);
	if (live && s->anim.on && !s->anim.rows && s->anim.shown > 0) {
		Point q = {s->anim.visits[s->anim.shown - 1].x, s->anim.visits[s->anim.shown - 1].y};
		canvas_frame(c, (Rect){q.x - 3, q.y - 3, q.x + 4, q.y + 4}, THEME_ACCENT);
	}
	char title[160];
	char conn[48] = "";
	/* Connectivity is the seed fills'; the order only the animated (teaching)
	 * fill's, the span fill and the Draw tool having none. */
	bool order_runs = s->animate && (s->tool == TOOL_FLOOD || s->tool == TOOL_BOUNDARY);
	if (s->tool != TOOL_SCANLINE)
		snprintf(conn, sizeof conn, ", %d-connected%s", s->conn,
		         order_runs && s->order == FILL_ORDER_BOUNDARY ? ", boundaryFill order" : "");
	char speed[16] = "", animated[48] = "";
	if (s->speed != 1)
		snprintf(speed, sizeof speed, " x%g", s->speed);
	if (s->animate)
		snprintf(animated, sizeof animated, ", animated%s%s", speed, s->paused ? ", paused" : "");
	snprintf(title, sizeof title, "%s%s, %s%s%s%s", tool_names[s->tool], conn,
	         theme_fill_colour_names[s->colour], animated,
	         s->tool == TOOL_SCANLINE ? (s->nonzero ? ", non-zero" : ", even-odd") : "",
	         s->outline4 ? ", 4-connected boundaries" : "");
	const char *hint = s->tool == TOOL_DRAW ? "Click vertices; Enter or a click on the first "
	                                          "vertex closes.  f, b, s choose a fill."
	                   : s->tool == TOOL_SCANLINE ? "Click a polygon (or anywhere: the last drawn) to fill it."
	                                              : "Click a seed pixel to fill from it.";
	/* Not on the magnifier's picture (its text hidden): the swatch would cover pixels. */
	if (!font_text_hidden(c))
		caption_draw_swatch(c, theme_fill_colours[s->colour], title, hint,
		                    s->refused ? s->refused : s->message);
}

static void draw(void *self, Canvas *c)
{
	Fill *s = self;
	draw_from(s, c, &s->paper, false, true);
	prompt_draw(&s->prompt, c);
}

static const char *refusal(const void *self)
{
	return ((const Fill *)self)->refused;
}

static LabProgress progress(void *self)
{
	Fill *s = self;
	return lab_progress(&s->done, s->current.n == 0 && !s->prompt.active);
}

static void status(const void *self, char *buf, size_t len)
{
	const Fill *s = self;
	char fill[96] = "";
	if (s->anim.on && !s->anim.rows)
		snprintf(fill, sizeof fill, " | pixel %zu of %zu, stack depth %zu (max %zu)",
		         s->anim.shown, s->anim.n, s->anim.shown ? (size_t)s->anim.visits[s->anim.shown - 1].depth : 0,
		         s->last.max_depth);
	else if (s->anim.on)
		snprintf(fill, sizeof fill, " | row %zu of %zu", s->anim.shown, s->anim.n);
	else if (s->filled_once && s->tool != TOOL_SCANLINE)
		snprintf(fill, sizeof fill, " | filled %zu px, max stack %zu", s->last.pixels,
		         s->last.max_depth);
	char conn[24] = "";
	if (s->tool != TOOL_SCANLINE)
		snprintf(conn, sizeof conn, ", %d-connected", s->conn);
	snprintf(buf, len, "%s%s%s%s | (%d, %d)%s", tool_names[s->tool], conn, s->leak ? " | " : "",
	         s->leak ? s->leak : "", s->view.pointer.x, s->view.pointer.y, fill);
}

/*
 * Stepping (lab.h's LabSteps): the run is the last fill (lastfill.h), on
 * the paper as the fill found it.  Drawing a polygon, a preset, Clear or
 * new boundaries end it.
 */
static int64_t steps_count(const void *self)
{
	return last_fill_steps(&((const Fill *)self)->run);
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	Fill *s = self;
	draw_from(s, c, last_fill_at(&s->run, k), s->run.kind == LAST_SCAN, false);
}

static Trace *steps_trace(const void *self)
{
	return last_fill_trace(&((const Fill *)self)->run);
}

static Point steps_focus(const void *self, int64_t k)
{
	return last_fill_focus(&((const Fill *)self)->run, k);
}

/* The polygons' real edges, then the marks of step k - 1. */
static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	const Fill *s = self;
	for (size_t i = 0; i < s->npolys; i++)
		for (size_t j = 0; j < s->polys[i].n; j++) {
			Point a = s->polys[i].v[j], b = s->polys[i].v[(j + 1) % s->polys[i].n];
			zoom_ideal_segment(v, c, (PointF){a.x, a.y}, (PointF){b.x, b.y}, THEME_IDEAL);
		}
	last_fill_marks(&s->run, v, c, k);
}

/*
 * The questions of step j (question.h), typed, in the columns of the
 * run's table: a seed fill's next pixel set (x, y; the seed, step 0, is
 * given); a span fill's next span pushed (y, x0, x1; its pops and fills
 * are shown, not asked); a scan line's crossings with the active edges,
 * then its spans.
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	const LastFill *r = &((const Fill *)self)->run;
	*q = (StepQuestion){0};
	switch (r->kind) {
	case LAST_SEED: {
		QuestionCell *c = j > 0 ? question_cell(q, 0, j, 1, 2, "fill(x, y)",
		                                        "the next pixel set (x, y)")
		                        : NULL;
		if (c)
			c->point = true; /* the seed table's x, y are canvas pixels */
		return c != NULL;
	}
	case LAST_SPAN:
		return r->span.step[j].op == SPAN_PUSH &&
		       question_cell(q, 0, j, 2, 3, "after a fill", "the next span pushed: y, x0, x1");
	case LAST_SCAN:
		question_cell(q, 0, j, 3, 1, "an edge is active", "this scan line's crossings (x)");
		question_cell(q, 0, j, 4, 1, "spans:", "its spans (x0..x1 each)");
		return true;
	default:
		return false;
	}
}

const Lab lab_fill = {
	.number = 4, .name = "fill", .title = "Polygon filling",
	.summary = "Flood, boundary and scan-line fills, 4- and 8-connected, step by step.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .animating = animating, .press = press,
	.key = on_key, .captures_keys = captures_keys, .tick = tick, .motion = lab_view_motion, .resize = resize, .failure = failure,
	.pose = pose_task,
	.poses = 1u << EXERCISE_SCANLINE | 1u << EXERCISE_FLOOD_FILL | 1u << EXERCISE_BOUNDARY_FILL |
	         1u << EXERCISE_SPAN_FLOOD_FILL,
	.steps = &(const LabSteps){
		.question = steps_question,
		LAB_STEPS("the last fill; a step is one pixel and its stack (Animate),\n"
		          "one span pushed, popped or filled (fast fill), or one scan line"),
	},
};
