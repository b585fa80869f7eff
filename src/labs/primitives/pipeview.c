#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/raster.h"
#include "cglab/trace_pipeline.h"
#include "ui/caption.h"
#include "labs/primitives/pipeview.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"

enum { RULE_LINES = 3, LINE_H = FONT_CELL_H + 2, MARGIN = 8 };

static const char *const stage_names[PIPE_STAGES] = {
	"object coordinates", "eye coordinates (modelview)", "clip coordinates (projection)",
	"after clipping", "normalised device coordinates", "window coordinates (viewport)",
	"fragments", "framebuffer",
};

const char *pipeview_stage_name(PipeStage st)
{
	return (unsigned)st < PIPE_STAGES ? stage_names[st] : "?";
}

void pipeview_layout(int width, int height, Rect *area, Rect *table)
{
	int top = THEME_CAPTION_Y + (2 + RULE_LINES) * LINE_H + 4;
	int th = height * 2 / 5;
	*table = (Rect){MARGIN, height - th, width - MARGIN, height - 4};
	*area = (Rect){MARGIN, top, width - MARGIN, table->y0 - 6};
	if (area->y1 < area->y0 + 8)
		area->y1 = area->y0 + 8;
}

Trace *pipeview_table(Trace *t, PipeStage st)
{
	Trace *in = t, *out = in ? in->next : NULL, *frags = out ? out->next : NULL;
	return st <= STAGE_CLIP ? in : st <= STAGE_WINDOW ? out : frags;
}

/* The stage table's state: how many rows each of the chain's tables has. */
typedef struct {
	int64_t rows[3]; /* inputs, clipped vertices, fragments */
} StageCounts;

static const char *const stage_headers[] = {"step", "stage", "shows", "rows"};

static bool stage_row(Trace *t, int64_t k, TraceCell *cells)
{
	const StageCounts *n = t->state;
	PipeStage st = (PipeStage)(k + 1);
	static const char *const shows[3] = {"input vertices", "clipped vertices", "fragments"};
	int which = st <= STAGE_CLIP ? 0 : st <= STAGE_WINDOW ? 1 : 2;
	snprintf(cells[0].text, sizeof cells[0].text, "%lld", (long long)k + 1);
	snprintf(cells[1].text, sizeof cells[1].text, "%s", pipeview_stage_name(st));
	snprintf(cells[2].text, sizeof cells[2].text, "%s", shows[which]);
	snprintf(cells[3].text, sizeof cells[3].text, "%lld", (long long)n->rows[which]);
	cells[0].numeric = cells[3].numeric = true;
	cells[1].numeric = cells[2].numeric = false;
	return true;
}

static const TraceOps stage_ops = {4, stage_headers, stage_row, free};

Trace *pipeview_steps_table(Trace *chain)
{
	StageCounts *n = chain ? calloc(1, sizeof *n) : NULL;
	if (!n) {
		trace_free(chain);
		return NULL;
	}
	for (int i = 0; i < 3; i++) {
		Trace *t = pipeview_table(chain, i == 0 ? STAGE_OBJECT : i == 1 ? STAGE_CLIPPED : STAGE_FRAGMENTS);
		n->rows[i] = t ? trace_rows(t) : 0;
	}
	Trace *steps = trace_new(&stage_ops, n, PIPE_STAGES - 1);
	if (!steps) {
		trace_free(chain);
		return NULL;
	}
	snprintf(steps->title, sizeof steps->title, "The pipeline, one stage a step (from %s)",
	         pipeview_stage_name(STAGE_OBJECT));
	steps->next = chain;
	return steps;
}

/* The notes of t that state stage st's rule: those lines that begin with one of its words. */
static void stage_rule(const Trace *t, PipeStage st, char lines[RULE_LINES][TRACE_NOTES_MAX])
{
	static const char *const words[PIPE_STAGES][3] = {
		[STAGE_EYE] = {"modelview"},
		[STAGE_CLIP] = {"projection"},
		[STAGE_CLIPPED] = {"clip plane", "view volume"},
		[STAGE_NDC] = {"view volume"},
		[STAGE_WINDOW] = {"viewport"},
		[STAGE_FRAGMENTS] = {"rasterization", "glShadeModel", "glLineStipple"},
	};
	for (int i = 0; i < RULE_LINES; i++)
		lines[i][0] = '\0';
	if (st == STAGE_OBJECT)
		snprintf(lines[0], sizeof lines[0], "glVertex2(x, y): object coordinates (x, y, 0, 1)");
	if (st == STAGE_FRAMEBUFFER)
		snprintf(lines[0], sizeof lines[0],
		         "each fragment written; coverage a < 255 blends: dst' = (src a + dst (255 - a) + "
		         "127) / 255");
	int n = 0;
	for (const char *p = t->notes; *p && n < RULE_LINES;) {
		const char *end = strchr(p, '\n');
		size_t len = end ? (size_t)(end - p) : strlen(p);
		for (int w = 0; w < 3 && words[st][w]; w++)
			if (!strncmp(p, words[st][w], strlen(words[st][w]))) {
				snprintf(lines[n++], sizeof lines[0], "%.*s", (int)len, p);
				break;
			}
		p += len + (end != NULL);
	}
}

/*
 * A table of the trace for the panel: cells of one row at a time, those
 * of columns hide0 .. hide1 - 1 blank.
 */
typedef struct {
	Trace *t;
	TraceCell *cells;
	int64_t cached;
	size_t hide0, hide1;
	const char *headers[TABLE_MAX_COLS];
} TableCtx;

/*
 * The columns of stage st's table (pipeview_table) that later stages
 * compute, blank until then: the clip column before the clip stage, the
 * eye's too at the object stage; NDC, window and pixel after clipping,
 * window and pixel at the NDC stage.  So a stage shows what it has
 * computed and no more, and the exercise's question on the next stage
 * (a vertex's clip coordinates before the clip stage) is not answered
 * in the band under it.
 */
static void hidden_cols(PipeStage st, size_t *from, size_t *to)
{
	/* trace_pipeline.h's columns: input i, object, eye, clip, colour; clipped piece,
	   vertex, from, clip, NDC, window, in fragment, colour. */
	*from = st == STAGE_OBJECT ? 2 : st == STAGE_EYE ? 3 : st == STAGE_CLIPPED ? 4
	      : st == STAGE_NDC ? 5 : 0;
	*to = st == STAGE_OBJECT || st == STAGE_EYE ? 4 : st == STAGE_CLIPPED || st == STAGE_NDC ? 7 : 0;
}

static void table_cell(const void *ctx, int64_t row, size_t col, char *buf, size_t len)
{
	TableCtx *tc = (TableCtx *)ctx; /* the row cache is the only thing written */
	if (row != tc->cached)
		tc->cached = trace_row(tc->t, row, tc->cells) ? row : -1;
	if (col >= tc->hide0 && col < tc->hide1)
		buf[0] = '\0';
	else
		snprintf(buf, len, "%s", tc->cached == row && col < trace_cols(tc->t) ? tc->cells[col].text : "?");
}

static bool draw_table(Canvas *c, Rect r, Trace *t, PipeStage st)
{
	TableCtx tc = {t, malloc(TRACE_MAX_COLS * sizeof(TraceCell)), -1, 0, 0, {0}};
	hidden_cols(st, &tc.hide0, &tc.hide1);
	if (!tc.cells)
		return false;
	size_t ncols = trace_cols(t) > TABLE_MAX_COLS ? TABLE_MAX_COLS : trace_cols(t);
	for (size_t j = 0; j < ncols; j++)
		tc.headers[j] = trace_header(t, j);
	TableSource src = {t->title, ncols, tc.headers, trace_rows(t), table_cell, &tc, NULL};
	TableView view = {0};
	table_draw(c, r, &src, -1, &view);
	free(tc.cells);
	return true;
}

/* A diagram: world (x, y up) fitted into the area, aspect kept, centred. */
typedef struct {
	double x0, y0, x1, y1; /* the world box */
	double scale, ox, oy;
} Fit;

static void fit_add(Fit *f, double x, double y)
{
	if (!isfinite(x) || !isfinite(y))
		return;
	f->x0 = fmin(f->x0, x);
	f->x1 = fmax(f->x1, x);
	f->y0 = fmin(f->y0, y);
	f->y1 = fmax(f->y1, y);
}

static void fit_done(Fit *f, Rect area)
{
	double w = f->x1 - f->x0, h = f->y1 - f->y0, m = fmax(fmax(w, h) * 0.08, 1e-9);
	f->x0 -= m;
	f->x1 += m;
	f->y0 -= m;
	f->y1 += m;
	double aw = area.x1 - area.x0, ah = area.y1 - area.y0;
	f->scale = fmin(aw / (f->x1 - f->x0), ah / (f->y1 - f->y0));
	f->ox = area.x0 + (aw - f->scale * (f->x1 - f->x0)) / 2;
	f->oy = area.y0 + (ah - f->scale * (f->y1 - f->y0)) / 2;
}

static Point fit_px(const Fit *f, double x, double y)
{
	double px = f->ox + (x - f->x0) * f->scale, py = f->oy + (f->y1 - y) * f->scale;
	px = fmax(fmin(px, 1e6), -1e6);
	py = fmax(fmin(py, 1e6), -1e6);
	return (Point){(int)floor(px + 0.5), (int)floor(py + 0.5)};
}

static Rect fit_box(const Fit *f, double x0, double y0, double x1, double y1)
{
	Point a = fit_px(f, x0, y1), b = fit_px(f, x1, y0);
	return (Rect){a.x, a.y, b.x + 1, b.y + 1};
}

/* An edge in the diagram, between canvas pixels, its colour interpolated from a's to b's. */
static void edge(Canvas *c, Point a, Point b, const double *ca, const double *cb)
{
	RasterState rs;
	raster_defaults(&rs);
	rs.shade = RASTER_SMOOTH;
	RasterSink sink = raster_canvas_sink(c);
	PointF wa = raster_window_point(c->height, a.x, a.y), wb = raster_window_point(c->height, b.x, b.y);
	RasterVertex va = {wa.x, wa.y, 1, {ca[0], ca[1], ca[2]}}, vb = {wb.x, wb.y, 1, {cb[0], cb[1], cb[2]}};
	int64_t counter = 0;
	raster_line(&rs, &sink, &counter, &va, &vb, 0);
}

void pipeview_vertex_label(Canvas *c, Labels *spots, Point p, size_t i)
{
	char num[24];
	snprintf(num, sizeof num, "v%zu", i);
	canvas_fill_rect(c, (Rect){p.x - 1, p.y - 1, p.x + 2, p.y + 2}, THEME_ACCENT);
	Point at = spots ? labels_place(spots, p, p, num) : (Point){p.x + 4, p.y - FONT_CELL_H};
	font_draw_outlined(c, at.x, at.y, num, THEME_TEXT, THEME_BG, 1);
}

/* A vertex made by clipping: a hollow square in the current-step colour round its colour. */
static void new_vertex_mark(Canvas *c, Point p, const double *color)
{
	canvas_fill_rect(c, (Rect){p.x - 2, p.y - 2, p.x + 3, p.y + 3}, raster_color(color));
	canvas_frame(c, (Rect){p.x - 4, p.y - 4, p.x + 5, p.y + 5}, THEME_CURRENT);
}

/* The input vertices' xy at stage st (object, eye or clip), divided by w but for the object. */
static void input_xy(const PipeRun *r, size_t i, PipeStage st, double *x, double *y)
{
	const PipeVertex *v = &r->in[i];
	if (st == STAGE_OBJECT) {
		*x = r->object[i][0];
		*y = r->object[i][1];
	} else if (st == STAGE_EYE) {
		*x = v->eye[0] / v->eye[3];
		*y = v->eye[1] / v->eye[3];
	} else {
		*x = v->clip[0];
		*y = v->clip[1];
	}
}

static void draw_axes(Canvas *c, const Fit *f, Rect area)
{
	Point o = fit_px(f, 0, 0);
	if (o.y >= area.y0 && o.y < area.y1)
		canvas_fill_rect(c, (Rect){area.x0, o.y, area.x1, o.y + 1}, THEME_AXIS);
	if (o.x >= area.x0 && o.x < area.x1)
		canvas_fill_rect(c, (Rect){o.x, area.y0, o.x + 1, area.y1}, THEME_AXIS);
}

/*
 * w_c of the plane z = 0's vertices, the same for all of them (1 for
 * glOrtho, -z_e for glFrustum), so that the view volume -w <= x, y <= w is
 * one square in the diagrams of clip coordinates; 1 when there is none.
 */
static double volume_w(const PipeRun *r)
{
	double w = r->nin ? r->in[0].clip[3] : 1;
	return isfinite(w) && w > 0 ? w : 1;
}

/* Stages 0 to 2: the input vertices and the assembled pieces' edges. */
static bool draw_inputs(const PipeInput *in, const PipeRun *r, PipeStage st, Canvas *c, Rect area)
{
	const PipeState *s = &in->state;
	Fit f = {INFINITY, INFINITY, -INFINITY, -INFINITY, 0, 0, 0};
	for (size_t i = 0; i < r->nin; i++) {
		double x, y;
		input_xy(r, i, st, &x, &y);
		fit_add(&f, x, y);
	}
	/* What the view volume holds at the plane's depth: in eye coordinates, in clip coordinates. */
	double depth = s->frustum ? -s->eye_z / s->znear : 1, w = volume_w(r);
	bool seen = depth > 0;
	if (st == STAGE_EYE && seen) {
		fit_add(&f, depth * s->left, depth * s->bottom);
		fit_add(&f, depth * s->right, depth * s->top);
	} else if (st == STAGE_CLIP) {
		fit_add(&f, -w, -w);
		fit_add(&f, w, w);
	}
	if (r->nin == 0 && st == STAGE_OBJECT) {
		fit_add(&f, -1, -1);
		fit_add(&f, 1, 1);
	}
	fit_done(&f, area);
	draw_axes(c, &f, area);
	if (st == STAGE_EYE && seen)
		canvas_frame(c, fit_box(&f, depth * fmin(s->left, s->right), depth * fmin(s->bottom, s->top),
		                        depth * fmax(s->left, s->right), depth * fmax(s->bottom, s->top)),
		             THEME_IDEAL);
	if (st == STAGE_CLIP) {
		canvas_frame(c, fit_box(&f, -w, -w, w, w), THEME_IDEAL);
		if (in->planes)
			planes_draw(in->planes, fit_box(&f, -w, -w, w, w), c, false);
	}
	size_t np = imm_assemble(r->prim, r->nin, NULL, 0);
	ImmPiece *pieces = malloc((np ? np : 1) * sizeof *pieces);
	if (!pieces)
		return false;
	imm_assemble(r->prim, r->nin, pieces, np);
	for (size_t k = 0; k < np; k++) {
		size_t cnt = pieces[k].count ? pieces[k].count : r->nin;
		for (size_t j = 0; cnt > 1 && j < cnt; j++) {
			if (cnt == 2 && j == 1)
				break;
			size_t a = pieces[k].count ? pieces[k].idx[j] : j;
			size_t b = pieces[k].count ? pieces[k].idx[(j + 1) % cnt] : (j + 1) % cnt;
			double ax, ay, bx, by;
			input_xy(r, a, st, &ax, &ay);
			input_xy(r, b, st, &bx, &by);
			edge(c, fit_px(&f, ax, ay), fit_px(&f, bx, by), r->in[a].color, r->in[b].color);
		}
	}
	free(pieces);
	for (size_t i = 0; i < r->nin; i++) {
		double x, y;
		input_xy(r, i, st, &x, &y);
		pipeview_vertex_label(c, NULL, fit_px(&f, x, y), i);
	}
	return true;
}

/* The clipped vertices of piece p: out[first .. end). */
static size_t piece_end(const PipeRun *r, size_t first)
{
	size_t e = first;
	while (e < r->nout && r->out[e].piece == r->out[first].piece)
		e++;
	return e;
}

/* Stages 3 and 4: the clipped pieces in clip coordinates or NDC, new vertices marked. */
static void draw_clipped(const PipeInput *in, const PipeRun *r, PipeStage st, Canvas *c, Rect area)
{
	double w = st == STAGE_NDC ? 1 : volume_w(r);
	Fit f = {-w, -w, w, w, 0, 0, 0};
	fit_done(&f, area);
	draw_axes(c, &f, area);
	Rect box = fit_box(&f, -w, -w, w, w);
	canvas_frame(c, box, THEME_IDEAL);
	if (in->planes)
		planes_draw(in->planes, box, c, false);
	for (size_t first = 0; first < r->nout;) {
		size_t end = piece_end(r, first), cnt = end - first;
		for (size_t j = 0; cnt > 1 && j < (cnt == 2 ? 1 : cnt); j++) {
			const PipeOut *a = &r->out[first + j], *b = &r->out[first + (j + 1) % cnt];
			const double *pa = st == STAGE_NDC ? a->ndc : a->v.clip;
			const double *pb = st == STAGE_NDC ? b->ndc : b->v.clip;
			edge(c, fit_px(&f, pa[0], pa[1]), fit_px(&f, pb[0], pb[1]), a->v.color, b->v.color);
		}
		for (size_t j = first; j < end; j++) {
			const PipeOut *o = &r->out[j];
			const double *p = st == STAGE_NDC ? o->ndc : o->v.clip;
			Point q = fit_px(&f, p[0], p[1]);
			if (o->v.plane == PIPE_ORIGINAL)
				pipeview_vertex_label(c, NULL, q, o->v.source);
			else
				new_vertex_mark(c, q, o->v.color);
		}
		first = end;
	}
}

void pipeview_window(const PipeInput *in, const Canvas *c, Canvas *w)
{
	Canvas whole = *c;
	canvas_reset_clip(&whole);
	canvas_sub(&whole, (Rect){in->left, 0, c->width, in->height}, w);
	Rect k = c->clip;
	canvas_set_clip(w, (Rect){k.x0 - in->left, k.y0, k.x1 - in->left, k.y1});
}

Point pipeview_canvas_pixel(const PipeInput *in, int x, int y)
{
	return (Point){in->left + x, raster_canvas_row(in->height, y)};
}

/* The pixel of the fragment a clipped vertex lies in, on the canvas of the given height. */
static Point out_pixel(const PipeOut *o, int height)
{
	return (Point){o->px, raster_canvas_row(height, o->py)};
}

/* Stage 5: the clipped vertices at their window coordinates in the viewport. */
static void draw_window(const PipeRun *r, Canvas *c)
{
	for (size_t first = 0; first < r->nout;) {
		size_t end = piece_end(r, first), cnt = end - first;
		for (size_t j = 0; cnt > 1 && j < (cnt == 2 ? 1 : cnt); j++) {
			Point a = out_pixel(&r->out[first + j], c->height);
			Point b = out_pixel(&r->out[first + (j + 1) % cnt], c->height);
			line_draw(c, a.x, a.y, b.x, b.y, THEME_DIM);
		}
		for (size_t j = first; j < end; j++) {
			const PipeOut *o = &r->out[j];
			if (o->v.plane == PIPE_ORIGINAL)
				pipeview_vertex_label(c, NULL, out_pixel(o, c->height), o->v.source);
			else
				new_vertex_mark(c, out_pixel(o, c->height), o->v.color);
		}
		first = end;
	}
}

void pipeview_framebuffer(const PipeRun *run, Canvas *c)
{
	RasterSink sink = raster_canvas_sink(c);
	for (size_t i = 0; i < run->nfrag; i++) {
		const PipeFrag *f = &run->frags[i];
		sink.emit(sink.ctx, f->x, f->y, f->rgb, f->coverage);
	}
}

/* The viewport on the canvas of the given height. */
static Rect viewport(const PipeState *s, int height)
{
	return raster_window_rect(height, (Rect){s->vx, s->vy, s->vx + s->vw, s->vy + s->vh});
}

bool pipeview_draw(const PipeInput *in, PipeStage st, Canvas *c)
{
	Trace *t = trace_pipeline(&in->state, in->prim, in->xy, in->colors, in->n);
	PipeRun r = {0};
	bool ok = t && pipe_run(&in->state, in->prim, in->xy, in->colors, in->n, &r);
	if (ok) {
		Rect area, band;
		pipeview_layout(c->width, c->height, &area, &band);
		char title[128];
		/* Numbered as the stepper counts: step k shows stage k, step 0 the input. */
		snprintf(title, sizeof title, "Pipeline, step %d of %d: %s (%s)", (int)st,
		         PIPE_STAGES - 1, pipeview_stage_name(st), imm_prim_name(in->prim));
		caption_draw(c, title, st + 1 < PIPE_STAGES ? "Right: the next stage, Left: back" : NULL,
		             NULL);
		char rule[RULE_LINES][TRACE_NOTES_MAX];
		stage_rule(t, st, rule);
		for (int i = 0; i < RULE_LINES; i++)
			font_draw(c, THEME_CAPTION_X, THEME_CAPTION_Y + (2 + i) * LINE_H, rule[i], THEME_TEXT, 1);
		Rect saved = c->clip;
		canvas_set_clip(c, rect_intersect(saved, area));
		if (st <= STAGE_CLIP)
			ok = draw_inputs(in, &r, st, c, area);
		else if (st <= STAGE_NDC)
			draw_clipped(in, &r, st, c, area);
		canvas_set_clip(c, saved);
		if (st >= STAGE_WINDOW) { /* drawn in GL's window, the run's own pixels */
			Canvas w;
			pipeview_window(in, c, &w);
			/* Within the stage area: a posed task's viewport may be taller than it. */
			Rect vp = viewport(&in->state, w.height);
			canvas_set_clip(&w, rect_intersect(w.clip, (Rect){area.x0 - in->left, area.y0,
			                                                  area.x1 - in->left, area.y1}));
			canvas_frame(&w, vp, THEME_IDEAL);
			canvas_set_clip(&w, rect_intersect(w.clip, vp));
			if (st == STAGE_WINDOW) {
				draw_window(&r, &w);
			} else if (st == STAGE_FRAGMENTS) {
				for (size_t i = 0; i < r.nfrag; i++)
					canvas_put(&w, r.frags[i].x, raster_canvas_row(w.height, r.frags[i].y),
					           r.frags[i].color);
			} else {
				pipeview_framebuffer(&r, &w);
			}
		}
		ok = ok && draw_table(c, band, pipeview_table(t, st), st);
	}
	pipe_run_free(&r);
	trace_free(t);
	return ok;
}

Point pipeview_focus(const PipeInput *in, PipeStage st, Rect area)
{
	PipeRun r = {0};
	Point p = {(area.x0 + area.x1) / 2, (area.y0 + area.y1) / 2};
	if (st >= STAGE_WINDOW && pipe_run(&in->state, in->prim, in->xy, in->colors, in->n, &r)) {
		if (st >= STAGE_FRAGMENTS && r.nfrag)
			p = pipeview_canvas_pixel(in, r.frags[0].x, r.frags[0].y);
		else if (r.nout)
			p = pipeview_canvas_pixel(in, r.out[0].px, r.out[0].py);
	}
	pipe_run_free(&r);
	return p;
}

void pipeview_overlay(const PipeInput *in, PipeStage st, const ZoomView *v, Canvas *c)
{
	PipeRun r = {0};
	if (st >= STAGE_WINDOW && pipe_run(&in->state, in->prim, in->xy, in->colors, in->n, &r)) {
		for (size_t first = 0; first < r.nout;) {
			size_t end = piece_end(&r, first), cnt = end - first;
			for (size_t j = 0; cnt > 1 && j < (cnt == 2 ? 1 : cnt); j++) {
				const PipeOut *a = &r.out[first + j], *b = &r.out[first + (j + 1) % cnt];
				PointF pa = raster_canvas_point(in->height, a->win[0], a->win[1]);
				PointF pb = raster_canvas_point(in->height, b->win[0], b->win[1]);
				pa.x += in->left;
				pb.x += in->left;
				zoom_ideal_segment(v, c, pa, pb, THEME_IDEAL);
			}
			for (size_t j = first; j < end; j++) {
				Point p = pipeview_canvas_pixel(in, r.out[j].px, r.out[j].py);
				zoom_mark(v, c, p.x, p.y, ZOOM_CURRENT, THEME_CURRENT);
			}
			first = end;
		}
	}
	pipe_run_free(&r);
}
