/*
 * Lab 1, Primitives: the ten OpenGL Begin/End primitive types.
 *
 * The gallery shows each type on sample vertices, numbered in order, with
 * each assembled piece in its own colour (flat shading takes the provoking
 * vertex's colour).  In the draw view the user's clicked vertices are
 * grouped by the chosen type, so switching the type shows how the same
 * vertices make different primitives.  Both are drawn through the core's
 * pipeline (pipeline.h) with the rasterization state the menu sets
 * (glShadeModel, glPolygonMode, glPointSize, glLineWidth, glLineStipple,
 * glPolygonStipple, GL_LINE_SMOOTH) and the user's clip planes; the
 * pipeline view (pipeview.h) takes the current primitive through the
 * stages one step at a time.  An exercise task (cglab --exercise pipeline)
 * is posed as the user's vertices in object coordinates, drawn through
 * the matrix stacks its OpenGL calls are typed into (pose_task).
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/font.h"
#include "cglab/pipeline.h"
#include "cglab/raster.h"
#include "cglab/trace_pipeline.h"
#include "ui/caption.h"
#include "labs/primitives/clipplanes.h"
#include "labs/primitives/gallery.h"
#include "ui/grow.h"
#include "labs/lab.h"
#include "labs/primitives/matstack.h"
#include "labs/primitives/pipeview.h"
#include "ui/prompt.h"
#include "ui/question.h"
#include "ui/theme.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Left click: add a vertex (draw view) or pick a type (gallery); choosing a\n"
	"type from the menu or by its key also opens the draw view.\n"
	"Vertices v0, v1, ... are grouped as OpenGL groups them; flat shading gives\n"
	"each piece its provoking vertex's colour, smooth shading interpolates.\n"
	"Drag a clip plane's square handles to move it; the ticks mark the side kept.\n"
	"Pipeline view: Right and Left step through the stages, each with its table.\n"
	"m: type a matrix step, e.g. glRotatef(30) or glMatrixMode(GL_PROJECTION);\n"
	"the gallery draws through the matrix stack; Undo takes the last step back.";

enum { POINT_SIZE = 5 }; /* the lab's first glPointSize: large enough to see */

/* glLineStipple settings that k steps through: factor, pattern, name. */
static const struct {
	int factor;
	uint16_t pattern;
	const char *name;
} stipples[] = {
	{1, 0xffff, "off"},
	{1, 0xaaaa, "dotted"},
	{1, 0x00ff, "dashed"},
	{2, 0x1c47, "dash-dot"},
	{4, 0x0f0f, "long dashes"},
};
enum { STIPPLES = sizeof stipples / sizeof stipples[0] };

typedef struct {
	LabView view; /* first: the canvas size and the pointer (lab.h) */
	int prim;     /* ImmPrim */
	bool gallery; /* the gallery, or the user's own vertices */
	bool pipeline; /* the pipeline view of the current primitive */
	bool task;     /* the vertices are a posed task's, drawn through the matrix stacks */
	/* The rasterization state, as the menu sets it. */
	bool smooth;      /* glShadeModel(GL_SMOOTH), else GL_FLAT */
	int polygon_mode; /* RasterPolygonMode */
	int point_size, line_width;
	int stipple; /* index in stipples */
	bool polygon_stipple, line_smooth;
	ClipPlanes planes;
	MatStack mats;     /* the typed matrix steps' stacks, for the gallery */
	Prompt prompt;     /* a matrix step being typed */
	double (*verts)[2]; /* on the heap, bounded only by memory; canvas pixels */
	uint32_t *colors;   /* their colours */
	size_t nverts, cap, color_cap;
	const char *refused; /* why the last press was refused, or NULL */
	bool done; /* the last input completed an action (Undo takes it back) */
} Primitives;

static const char *piece_word(ImmPrim p, size_t count)
{
	bool one = count == 1;
	switch (p) {
	case IMM_POINTS: return one ? "point" : "points";
	case IMM_LINES: case IMM_LINE_STRIP: case IMM_LINE_LOOP: return one ? "segment" : "segments";
	case IMM_TRIANGLES: case IMM_TRIANGLE_STRIP: case IMM_TRIANGLE_FAN:
		return one ? "triangle" : "triangles";
	case IMM_QUADS: case IMM_QUAD_STRIP: return one ? "quad" : "quads";
	default: return one ? "polygon" : "polygons";
	}
}

static bool is_area(ImmPrim p)
{
	return p >= IMM_TRIANGLES;
}

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Primitives *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.width = width;
	s->view.height = height;
	s->prim = IMM_TRIANGLES;
	s->gallery = true;
	s->polygon_mode = RASTER_FILL;
	s->point_size = POINT_SIZE;
	s->line_width = 1;
	planes_init(&s->planes);
	matstack_init(&s->mats);
	return s;
}

static void destroy(void *self)
{
	Primitives *s = self;
	free(s->verts);
	free(s->colors);
	free(s);
}

/* Adds vertex (x, y) of colour color; false (with the reason in refused) if memory runs out. */
static bool add_point(Primitives *s, double x, double y, uint32_t color)
{
	size_t cap = s->cap;
	double(*p)[2] = lab_grow(s->verts, &cap, s->nverts, sizeof *p);
	if (p)
		s->verts = p;
	uint32_t *c = p ? lab_grow(s->colors, &s->color_cap, s->nverts, sizeof *c) : NULL;
	if (!c) {
		s->refused = "out of memory: vertex refused";
		return false;
	}
	s->cap = cap;
	s->colors = c;
	s->verts[s->nverts][0] = x;
	s->verts[s->nverts][1] = y;
	s->colors[s->nverts] = color;
	s->nverts++;
	s->done = true;
	return true;
}

/* Adds the clicked pixel (x, y) as a vertex, its centre, in the palette's next colour. */
static bool add_vertex(Primitives *s, int x, int y)
{
	return add_point(s, x + 0.5, y + 0.5, theme_palette[s->nverts % THEME_PALETTE_LEN]);
}

/* Choosing a type means drawing it: the gallery closes, the next click is a vertex. */
static void draw_type(void *self, int unused)
{
	(void)unused;
	((Primitives *)self)->gallery = false;
}

static void next_type(void *self, int unused)
{
	Primitives *s = self;
	s->prim = (s->prim + 1) % IMM_PRIM_COUNT;
	draw_type(s, unused);
}

/* The sizes step 1, 2, ..., RASTER_MAX_SIZE and round again. */
static void next_point_size(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	s->point_size = s->point_size % RASTER_MAX_SIZE + 1;
}

static void next_line_width(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	s->line_width = s->line_width % RASTER_MAX_SIZE + 1;
}

/* FILL, LINE, POINT and round again. */
static void next_polygon_mode(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	s->polygon_mode = (s->polygon_mode + 1) % 3;
}

static void next_stipple(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	s->stipple = (s->stipple + 1) % STIPPLES;
}

static void add_plane(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	s->done = planes_add(&s->planes);
	s->refused = s->done ? NULL : "glClipPlane: there are six clip planes already";
}

static void type_matrix_step(void *self, int unused)
{
	(void)unused;
	Primitives *s = self;
	prompt_open(&s->prompt, "Matrix step:", PROMPT_TEXT, 0);
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"Points", '1', 0, RADIO_THEN(Primitives, prim, IMM_POINTS, draw_type)},
	{"Lines", '2', 0, RADIO_THEN(Primitives, prim, IMM_LINES, draw_type)},
	{"Line strip", '3', 0, RADIO_THEN(Primitives, prim, IMM_LINE_STRIP, draw_type)},
	{"Line loop", '4', 0, RADIO_THEN(Primitives, prim, IMM_LINE_LOOP, draw_type)},
	{"Triangles", '5', 0, RADIO_THEN(Primitives, prim, IMM_TRIANGLES, draw_type)},
	{"Triangle strip", '6', 0, RADIO_THEN(Primitives, prim, IMM_TRIANGLE_STRIP, draw_type)},
	{"Triangle fan", '7', 0, RADIO_THEN(Primitives, prim, IMM_TRIANGLE_FAN, draw_type)},
	{"Quads", '8', 0, RADIO_THEN(Primitives, prim, IMM_QUADS, draw_type)},
	{"Quad strip", '9', 0, RADIO_THEN(Primitives, prim, IMM_QUAD_STRIP, draw_type)},
	{"Polygon", '0', 0, RADIO_THEN(Primitives, prim, IMM_POLYGON, draw_type)},
	{"Next type", KEY_TAB, 0, ACTION(next_type, 0)},
	{"Gallery", 'g', 0, TOGGLE(Primitives, gallery)},
	{"Pipeline view", 'v', 0, TOGGLE(Primitives, pipeline)},
	SEPARATOR,
	{"glShadeModel(GL_SMOOTH)", 's', 0, TOGGLE(Primitives, smooth)},
	{"Next glPolygonMode", 'w', 0, ACTION(next_polygon_mode, 0)},
	{"Next glPointSize", 'p', 0, ACTION(next_point_size, 0)},
	{"Next glLineWidth", 'l', 0, ACTION(next_line_width, 0)},
	{"Next glLineStipple", 'k', 0, ACTION(next_stipple, 0)},
	{"glPolygonStipple", 'b', 0, TOGGLE(Primitives, polygon_stipple)},
	{"GL_LINE_SMOOTH (antialiased)", 'a', 0, TOGGLE(Primitives, line_smooth)},
	{"Add glClipPlane", 'c', 0, ACTION(add_plane, 0)},
	{"Type a matrix step", 'm', 0, ACTION(type_matrix_step, 0)},
};

/* The 32x32 glPolygonStipple: a checkerboard of 4x4 squares. */
static void polygon_pattern(uint32_t rows[32])
{
	for (int y = 0; y < 32; y++)
		rows[y] = (y / 4) % 2 ? 0x0f0f0f0fu : 0xf0f0f0f0u;
}

static void raster_state(const Primitives *s, RasterState *r)
{
	raster_defaults(r);
	r->shade = s->smooth ? RASTER_SMOOTH : RASTER_FLAT;
	r->polygon_mode = (RasterPolygonMode)s->polygon_mode;
	r->point_size = s->point_size;
	r->line_width = s->line_width;
	r->line_stipple = s->stipple != 0;
	r->stipple_factor = stipples[s->stipple].factor;
	r->stipple_pattern = stipples[s->stipple].pattern;
	r->polygon_stipple = s->polygon_stipple;
	polygon_pattern(r->polygon_pattern);
	r->line_smooth = s->line_smooth;
}

/*
 * The pipeline input for the user's vertices (canvas pixels: glOrtho(0, w,
 * h, 0) makes eye coordinates the canvas's, y down, and a clicked vertex is
 * its pixel's centre) or for sample i in [-1.2, 1.2]^2 (a margin round the
 * unit square leaves room for the labels), drawn into the viewport view
 * (canvas coordinates; GL's window is the whole canvas, raster.h's map).
 * A posed task's vertices go through the matrix stacks as typed, GL's
 * window the rectangle view itself, so that the window coordinates are the
 * task's: glViewport counts from view's lower-left corner, as the matrix
 * stack's (matstack.h) does.
 */
static PipeInput lab_input(const Primitives *s, int sample, Rect view)
{
	PipeInput in;
	Rect win = raster_window_rect(s->view.height, view);
	pipe_state_init(&in.state, win.x1 - win.x0, win.y1 - win.y0);
	in.state.vx = win.x0;
	in.state.vy = win.y0;
	in.left = 0;
	in.height = s->view.height;
	raster_state(s, &in.state.raster);
	if (sample < 0 && s->task) {
		in.state.vx = in.state.vy = 0;
		in.left = view.x0;
		in.height = view.y1;
		matstack_to_state(&s->mats, &in.state, (Rect){0, 0, view.x1 - view.x0, view.y1 - view.y0});
		in.prim = (ImmPrim)s->prim;
		in.n = s->nverts;
		in.xy = (const double(*)[2])s->verts;
		in.colors = s->colors;
	} else if (sample >= 0) {
		in.state.left = in.state.bottom = -1.2;
		in.state.right = in.state.top = 1.2;
		in.prim = (ImmPrim)sample;
		in.xy = gallery_sample((ImmPrim)sample, &in.n);
		in.colors = gallery_colors();
		matstack_to_state(&s->mats, &in.state, win);
	} else {
		in.state.left = 0;
		in.state.right = s->view.width;
		in.state.bottom = s->view.height;
		in.state.top = 0;
		in.prim = (ImmPrim)s->prim;
		in.n = s->nverts;
		in.xy = (const double(*)[2])s->verts;
		in.colors = s->colors;
	}
	planes_to_state(&s->planes, &in.state);
	in.planes = &s->planes;
	return in;
}

static Rect whole(const Primitives *s) { return (Rect){0, 0, s->view.width, s->view.height}; }

static bool press(void *self, int x, int y)
{
	Primitives *s = self;
	s->refused = NULL;
	if (s->pipeline)
		return false;
	if (!s->gallery) {
		if (planes_grab(&s->planes, whole(s), x, y))
			return true;
		if (s->task) /* its vertices are object coordinates, not pixels */
			s->refused = "the posed task's vertices are its own: Delete clears it to click yours";
		else
			add_vertex(s, x, y);
		return true;
	}
	int c = gallery_cell_at(s->view.width, s->view.height, x, y);
	if (c < 0)
		return false;
	s->prim = c;
	s->gallery = false;
	s->done = true;
	return true;
}

static bool motion(void *self, int x, int y)
{
	Primitives *s = self;
	bool moved = planes_drag(&s->planes, whole(s), x, y);
	return lab_view_motion(self, x, y) || moved;
}

static bool release(void *self, int x, int y)
{
	Primitives *s = self;
	if (s->planes.dragging < 0)
		return false;
	planes_drag(&s->planes, whole(s), x, y);
	s->planes.dragging = -1;
	s->done = true;
	return true;
}

static bool clear(void *self)
{
	Primitives *s = self;
	s->nverts = 0;
	s->gallery = true;
	s->task = false;
	planes_init(&s->planes);
	matstack_init(&s->mats);
	return true;
}

/* Types one matrix step of a posed task, as the m prompt takes it. */
static bool type_step(Primitives *s, const char *fmt, const double *v, int n)
{
	char text[MATSTACK_STEP_LEN], err[96];
	size_t used = (size_t)snprintf(text, sizeof text, "%s(", fmt);
	for (int i = 0; i < n && used < sizeof text; i++)
		used += (size_t)snprintf(text + used, sizeof text - used, "%s%g", i ? ", " : "", v[i]);
	if (used < sizeof text)
		snprintf(text + used, sizeof text - used, ")");
	return matstack_apply(&s->mats, text, err, sizeof err);
}

/*
 * pose (lab.h): the pipeline task t as OpenGL code would give it, each
 * call typed into the matrix stacks as the m prompt takes it: its
 * projection (glOrtho's four numbers, or glFrustum's six), then in
 * GL_MODELVIEW the plane's glTranslatef(0, 0, z) when it is moved and the
 * modelview's words in order (each right-multiplied, the last acting
 * first), and glViewport, counted from the stage area's lower-left corner
 * (GL's window is that area: the window coordinates are the task's); its
 * primitive chosen, its vertices given in object coordinates in the key's
 * colours, the rasterization state --trace pipeline's (flat, filled, size
 * and width 1, no stipple, no smoothing, no clip plane); and the pipeline
 * view opened.  Its tables after the view's table of steps are the key's.
 */
static bool pose_task(void *self, const ExerciseTask *t)
{
	Primitives *s = self;
	clear(s);
	s->smooth = s->polygon_stipple = s->line_smooth = false;
	s->polygon_mode = RASTER_FILL;
	s->point_size = s->line_width = 1;
	s->stipple = 0;
	s->prim = t->prim;
	const int *p = t->proj;
	double proj[6] = {p[0], p[1], p[2], p[3], p[4], p[5]};
	double vp[4] = {t->vp[0], t->vp[1], t->vp[2], t->vp[3]}, z[3] = {0, 0, t->eye_z};
	char err[96];
	bool typed = matstack_apply(&s->mats, "glMatrixMode(GL_PROJECTION)", err, sizeof err) &&
	             type_step(s, t->frustum ? "glFrustum" : "glOrtho", proj, t->frustum ? 6 : 4) &&
	             matstack_apply(&s->mats, "glMatrixMode(GL_MODELVIEW)", err, sizeof err) &&
	             (t->eye_z == 0 || type_step(s, "glTranslatef", z, 3));
	static const char *const calls[MV_COUNT] = {"glTranslatef", "glScalef", "glRotatef"};
	for (int i = 0; typed && i < t->nmv; i++)
		typed = type_step(s, calls[t->mv_kind[i]], t->mv[i], t->mv_kind[i] == MV_ROTATE ? 1 : 2);
	typed = typed && type_step(s, "glViewport", vp, 4);
	for (int i = 0; typed && i < t->npoly; i++)
		typed = add_point(s, t->px[i], t->py[i], exercise_pipe_color(i));
	if (!typed) { /* out of memory (every task's calls are taken): as Clear leaves the lab */
		clear(s);
		return false;
	}
	s->gallery = false;
	s->task = s->pipeline = true;
	s->done = false;
	return true;
}

/* While a matrix step is typed, every key goes to the prompt. */
static bool on_key(void *self, unsigned key, unsigned mods)
{
	(void)mods;
	Primitives *s = self;
	if (!s->prompt.active)
		return false;
	if (prompt_key(&s->prompt, key) == PROMPT_ACCEPTED) {
		char err[96];
		if (matstack_apply(&s->mats, s->prompt.text, err, sizeof err))
			s->done = true;
		else
			prompt_refuse(&s->prompt, err);
	}
	return true;
}

static bool captures_keys(const void *self)
{
	return ((const Primitives *)self)->prompt.active;
}

/* The matrix stack panel, in the lower right, once a step is typed. */
static void draw_stack(const Primitives *s, Canvas *c)
{
	if (s->mats.steps == 0 && !s->prompt.active)
		return;
	int w = 58 * FONT_CELL_W, h = matstack_height(&s->mats);
	int bottom = c->height - (s->prompt.active ? 2 * FONT_CELL_H + 12 : 0);
	matstack_draw(&s->mats, c, (Rect){c->width - w - 4, bottom - h - 4, c->width - 4, bottom - 4});
}

/*
 * Draws in through the pipeline and, for filled areas, the pieces' edges
 * on top in the text colour so that the grouping shows.
 */
static void draw_prim(const PipeInput *in, Canvas *c)
{
	PipeRun r;
	Canvas w;
	pipeview_window(in, c, &w);
	if (pipe_run(&in->state, in->prim, in->xy, in->colors, in->n, &r))
		pipeview_framebuffer(&r, &w);
	pipe_run_free(&r);
	if (!is_area(in->prim) || in->state.raster.polygon_mode != RASTER_FILL)
		return;
	PipeInput edges = *in;
	raster_defaults(&edges.state.raster);
	edges.state.raster.polygon_mode = RASTER_LINE;
	uint32_t *white = malloc((in->n ? in->n : 1) * sizeof *white);
	if (!white)
		return;
	for (size_t i = 0; i < in->n; i++)
		white[i] = THEME_TEXT;
	edges.colors = white;
	if (pipe_run(&edges.state, edges.prim, edges.xy, white, edges.n, &r))
		pipeview_framebuffer(&r, &w);
	pipe_run_free(&r);
	free(white);
}

/* The canvas pixel of the fragment vertex i lies in; false when outside the viewport. */
static bool vertex_pixel(const PipeInput *in, size_t i, Point *p)
{
	const PipeState *st = &in->state;
	PipeVertex v = pipe_vertex(st, in->xy[i][0], in->xy[i][1], 0);
	double ndc[3], win[2];
	pipe_window(st, &v, ndc, win);
	if (!(fabs(win[0]) < 1e9 && fabs(win[1]) < 1e9))
		return false;
	int fx = (int)floor(win[0]), fy = (int)floor(win[1]);
	*p = pipeview_canvas_pixel(in, fx, fy);
	return rect_contains((Rect){st->vx, st->vy, st->vx + st->vw, st->vy + st->vh}, fx, fy);
}

/*
 * Vertex markers and their numbers, where the vertices fall in the
 * viewport; each number clear of every marker and of the numbers before it.
 */
static void draw_vertex_labels(Canvas *c, const PipeInput *in)
{
	Labels spots;
	labels_start(&spots, c->clip);
	Point p;
	for (size_t i = 0; i < in->n; i++)
		if (vertex_pixel(in, i, &p))
			labels_take(&spots, (Rect){p.x - 1, p.y - 1, p.x + 2, p.y + 2});
	for (size_t i = 0; i < in->n; i++)
		if (vertex_pixel(in, i, &p))
			pipeview_vertex_label(c, &spots, p, i);
}

static void draw_gallery(Primitives *s, Canvas *c)
{
	for (int i = 0; i < IMM_PRIM_COUNT; i++) {
		Rect r = gallery_cell(s->view.width, s->view.height, i);
		bool selected = i == s->prim;
		canvas_frame(c, r, selected ? THEME_ACCENT : THEME_GRID);
		const char *name = imm_prim_name((ImmPrim)i);
		font_draw(c, r.x0 + (r.x1 - r.x0 - font_text_width(name, 1)) / 2, r.y0 + 6, name,
		          selected ? THEME_ACCENT : THEME_TEXT, 1);
		Rect area = gallery_area(r);
		if (area.x1 == area.x0)
			continue;
		PipeInput in = lab_input(s, i, area);
		draw_prim(&in, c);
		planes_draw(&s->planes, area, c, false);
		Rect saved = c->clip;
		canvas_set_clip(c, rect_intersect(saved, r));
		draw_vertex_labels(c, &in);
		canvas_set_clip(c, saved);
	}
}

static void draw_own(Primitives *s, Canvas *c)
{
	PipeInput in = lab_input(s, -1, whole(s));
	draw_prim(&in, c);
	planes_draw(&s->planes, whole(s), c, true);
	draw_vertex_labels(c, &in);
	char title[96];
	ImmPrim prim = (ImmPrim)s->prim;
	size_t pieces = imm_assemble(prim, s->nverts, NULL, 0);
	snprintf(title, sizeof title, "%s: %zu vertices make %zu %s", imm_prim_name(prim),
	         s->nverts, pieces, piece_word(prim, pieces));
	caption_draw(c, title,
	             s->task        ? "A posed task, through the matrix stacks: v opens its pipeline view."
	             : s->nverts == 0 ? "Click to add vertices; 0-9 or the menu change the type."
	                              : NULL,
	             s->refused);
}

/* The pipeline view's primitive: the selected sample in the gallery, else the user's vertices. */
static PipeInput pipeline_input(const Primitives *s)
{
	Rect area, band;
	pipeview_layout(s->view.width, s->view.height, &area, &band);
	if (s->task && !s->gallery) /* GL's window the stage area, the task's viewport in it */
		return lab_input(s, -1, area);
	/* The viewport: the canvas's shape (a square for a sample), as large as the area allows. */
	int aw = area.x1 - area.x0, ah = area.y1 - area.y0;
	int w = s->gallery ? 1 : s->view.width, h = s->gallery ? 1 : s->view.height;
	if (w < 1 || h < 1)
		w = h = 1;
	int vw = (int)((long)aw * h > (long)ah * w ? (long)ah * w / h : aw);
	int vh = (int)((long)aw * h > (long)ah * w ? ah : (long)aw * h / w);
	int x0 = area.x0 + (aw - vw) / 2;
	return lab_input(s, s->gallery ? s->prim : -1, (Rect){x0, area.y0, x0 + vw, area.y0 + vh});
}

static void draw_stage(Primitives *s, Canvas *c, PipeStage st)
{
	canvas_clear(c, THEME_BG);
	PipeInput in = pipeline_input(s);
	if (!pipeview_draw(&in, st, c))
		caption_draw(c, NULL, NULL, "out of memory: the pipeline view is not drawn");
	prompt_draw(&s->prompt, c);
}

static void draw(void *self, Canvas *c)
{
	Primitives *s = self;
	if (s->pipeline) {
		draw_stage(s, c, STAGE_FRAMEBUFFER);
	} else {
		canvas_clear(c, THEME_BG);
		if (s->gallery)
			draw_gallery(s, c);
		else
			draw_own(s, c);
		draw_stack(s, c);
		prompt_draw(&s->prompt, c);
	}
}

/* Stepping (lab.h's LabSteps): in the pipeline view, one stage a step. */
static int64_t steps_count(const void *self)
{
	return ((const Primitives *)self)->pipeline ? PIPE_STAGES - 1 : 0;
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	draw_stage(self, c, (PipeStage)k);
}

static Trace *steps_trace(const void *self)
{
	PipeInput in = pipeline_input(self);
	return pipeview_steps_table(trace_pipeline(&in.state, in.prim, in.xy, in.colors, in.n));
}

static Point steps_focus(const void *self, int64_t k)
{
	const Primitives *s = self;
	Rect area, band;
	pipeview_layout(s->view.width, s->view.height, &area, &band);
	PipeInput in = pipeline_input(s);
	return pipeview_focus(&in, (PipeStage)k, area);
}

static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	PipeInput in = pipeline_input(self);
	pipeview_overlay(&in, k < 0 ? STAGE_FRAMEBUFFER : (PipeStage)k, v, c);
}

/*
 * The questions of step j (question.h), typed, on one vertex: the first
 * input vertex that comes through clipping as it is (the first vertex
 * after clipping that is an input's, not one a plane made), else input 1
 * and the first vertex after clipping.  Step j shows stage j + 1: before
 * the eye and the clip stage it asks that vertex's eye and clip
 * coordinates (x, y, z, w, the input table's), before the NDC and the
 * window stage its NDC (x, y, z) and window (x, y) coordinates (the
 * clipped table's); the clipping, the fragments and the framebuffer ask
 * nothing.  A wrong answer's hint is the trace notes' line of the stage's
 * rule, as pipeview's rule band shows it ("view volume ...; NDC = clip / w").
 */
static bool steps_question(const void *self, int64_t j, StepQuestion *q)
{
	*q = (StepQuestion){0};
	PipeStage st = (PipeStage)(j + 1);
	if (st != STAGE_EYE && st != STAGE_CLIP && st != STAGE_NDC && st != STAGE_WINDOW)
		return false;
	PipeInput in = pipeline_input(self);
	PipeRun r;
	bool ran = pipe_run(&in.state, in.prim, in.xy, in.colors, in.n, &r);
	size_t nin = ran ? r.nin : 0, nout = ran ? r.nout : 0, out = 0;
	while (out < nout && r.out[out].v.plane != PIPE_ORIGINAL)
		out++;
	bool original = out < nout;
	size_t v = original ? r.out[out].v.source : 0;
	if (!original)
		out = 0;
	pipe_run_free(&r);
	/* The tables: 0 the steps', 1 the input vertices, 2 the vertices after clipping. */
	if (st == STAGE_EYE || st == STAGE_CLIP) {
		if (v >= nin)
			return false;
		bool eye = st == STAGE_EYE;
		question_cell(q, 1, (int64_t)v, eye ? 2 : 3, 1, eye ? "modelview" : "projection",
		              "%s coordinates of v%zu (input %zu): x, y, z, w", eye ? "eye" : "clip", v,
		              v + 1);
		return true;
	}
	if (out >= nout)
		return false; /* nothing comes through clipping */
	char who[48];
	if (original)
		snprintf(who, sizeof who, "v%zu (clipped vertex %zu)", v, out + 1);
	else
		snprintf(who, sizeof who, "clipped vertex %zu", out + 1);
	if (st == STAGE_NDC)
		question_cell(q, 2, (int64_t)out, 4, 1, "view volume", "NDC of %s: x, y, z", who);
	else
		question_cell(q, 2, (int64_t)out, 5, 1, "viewport", "window coordinates of %s: x, y", who);
	return true;
}

static const char *refusal(const void *self)
{
	return ((const Primitives *)self)->refused;
}

static LabProgress progress(void *self)
{
	Primitives *s = self;
	return lab_progress(&s->done, s->planes.dragging < 0 && !s->prompt.active);
}

static void status(const void *self, char *buf, size_t len)
{
	const Primitives *s = self;
	char state[128];
	static const char *const modes[] = {"fill", "line", "point"};
	snprintf(state, sizeof state, "%s, %s, size %d, width %d, stipple %s%s%s, %d planes",
	         s->smooth ? "smooth" : "flat", modes[s->polygon_mode % 3], s->point_size, s->line_width,
	         stipples[s->stipple].name, s->polygon_stipple ? ", polygon stipple" : "",
	         s->line_smooth ? ", antialiased" : "", s->planes.n);
	if (s->pipeline)
		snprintf(buf, len, "pipeline view of %s | %s | Right: step through the stages",
		         s->gallery ? "the gallery's selected type" : s->task ? "the posed task" : "your vertices",
		         state);
	else if (s->gallery)
		snprintf(buf, len, "gallery, %s selected | %s | (%d, %d)",
		         imm_prim_name((ImmPrim)s->prim), state, s->view.pointer.x, s->view.pointer.y);
	else
		snprintf(buf, len, "%s | %zu vertices | %s | (%d, %d)", imm_prim_name((ImmPrim)s->prim),
		         s->nverts, state, s->view.pointer.x, s->view.pointer.y);
}

const Lab lab_primitives = {
	.number = 1, .name = "primitives", .title = "Primitives",
	.summary = "The ten OpenGL Begin/End primitive types on sample and clicked vertices.",
	LAB_CALLBACKS(menu, help), .progress = progress, .refusal = refusal, .press = press,
	.release = release, .motion = motion, .resize = lab_view_resize, .key = on_key,
	.captures_keys = captures_keys, .pose = pose_task, .poses = 1u << EXERCISE_PIPELINE,
	.steps = &(const LabSteps){
		.question = steps_question,
		.no_run = "Nothing to exercise on yet: the exercise asks in the pipeline view; "
		          "v opens it, then Alt+e.",
		LAB_STEPS("the pipeline view, one stage of the OpenGL pipeline a step\n"
		          "(object, eye, clip, clipped, NDC, window, fragments, framebuffer)"),
	},
};
