#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cglab/trace_pipeline.h"
#include "core/trace_fmt.h"

static void run_destroy(void *state)
{
	pipe_run_free(state);
	free(state);
}

static void reals_cell(TraceCell *c, const double *v, int n)
{
	char e[4][32];
	for (int i = 0; i < n; i++)
		real_text(e[i], sizeof e[i], v[i]);
	if (n == 2)
		cell_text(c, "(%s, %s)", e[0], e[1]);
	else if (n == 3)
		cell_text(c, "(%s, %s, %s)", e[0], e[1], e[2]);
	else
		cell_text(c, "(%s, %s, %s, %s)", e[0], e[1], e[2], e[3]);
}

static const char *const in_headers[] = {"i", "object", "eye", "clip", "colour"};

static bool in_row(Trace *t, int64_t k, TraceCell *cells)
{
	const PipeRun *r = t->state;
	const PipeVertex *v = &r->in[k];
	cell_int(&cells[0], k + 1);
	reals_cell(&cells[1], r->object[k], 2);
	reals_cell(&cells[2], v->eye, 4);
	reals_cell(&cells[3], v->clip, 4);
	reals_cell(&cells[4], v->color, 3);
	return true;
}

static const char *const out_headers[] = {"piece", "vertex", "from", "clip",
                                          "NDC", "window", "in fragment", "colour"};

static bool out_row(Trace *t, int64_t k, TraceCell *cells)
{
	const PipeRun *r = t->state;
	const PipeOut *o = &r->out[k];
	cell_int(&cells[0], (int64_t)o->piece + 1);
	cell_int(&cells[1], k + 1);
	if (o->v.plane == PIPE_ORIGINAL) {
		cell_text(&cells[2], "input %zu", o->v.source + 1);
	} else {
		char tt[32];
		real_text(tt, sizeof tt, o->v.t);
		cell_text(&cells[2], "new: plane %s, t = %s", pipe_plane_name(o->v.plane), tt);
	}
	reals_cell(&cells[3], o->v.clip, 4);
	reals_cell(&cells[4], o->ndc, 3);
	reals_cell(&cells[5], o->win, 2);
	cell_text(&cells[6], "(%d, %d)", o->px, o->py);
	reals_cell(&cells[7], o->v.color, 3);
	return true;
}

static const char *const frag_headers[] = {"k", "piece", "x", "y", "colour", "coverage"};

static bool frag_row(Trace *t, int64_t k, TraceCell *cells)
{
	const PipeRun *r = t->state;
	const PipeFrag *f = &r->frags[k];
	cell_int(&cells[0], k + 1);
	cell_int(&cells[1], (int64_t)f->piece + 1);
	cell_int(&cells[2], f->x);
	cell_int(&cells[3], f->y);
	bool whole = true;
	for (int i = 0; i < 3; i++)
		whole = whole && f->rgb[i] == floor(f->rgb[i]);
	if (whole) {
		cell_text(&cells[4], "%06X", (unsigned)f->color);
	} else {
		char e[3][32];
		for (int i = 0; i < 3; i++)
			real_text(e[i], sizeof e[i], f->rgb[i]);
		cell_text(&cells[4], "(%s, %s, %s) -> %06X", e[0], e[1], e[2], (unsigned)f->color);
	}
	cell_int(&cells[5], f->coverage);
	return true;
}

static const TraceOps in_ops = {5, in_headers, in_row, run_destroy};
static const TraceOps out_ops = {8, out_headers, out_row, NULL};
static const TraceOps frag_ops = {6, frag_headers, frag_row, NULL};

static void state_notes(Trace *t, const PipeState *s)
{
	const double(*m)[3] = s->modelview.m;
	char e[6][32];
	for (int i = 0; i < 6; i++)
		real_text(e[i], sizeof e[i], m[i / 3][i % 3]);
	trace_note(t, "modelview (x, y) -> (%s x + %s y + %s, %s x + %s y + %s)", e[0], e[1], e[2],
	           e[3], e[4], e[5]);
	if (s->eye_z != 0) {
		real_text(e[0], sizeof e[0], s->eye_z);
		trace_note(t, "modelview z: z_e = %s (the plane z = 0 translated)", e[0]);
	}
	double o[6] = {s->left, s->right, s->bottom, s->top, s->znear, s->zfar};
	for (int i = 0; i < 6; i++)
		real_text(e[i], sizeof e[i], o[i]);
	if (s->frustum)
		trace_note(t, "projection glFrustum(%s, %s, %s, %s, %s, %s): x_c = (2n x_e + (r + l) z_e) / "
		           "(r - l), y_c = (2n y_e + (t + b) z_e) / (t - b), z_c = -((f + n) z_e + 2fn w_e) / "
		           "(f - n), w_c = -z_e", e[0], e[1], e[2], e[3], e[4], e[5]);
	else
		trace_note(t, "projection glOrtho(%s, %s, %s, %s, -1, 1): x_c = 2 (x_e - l) / (r - l) - 1, "
		           "y_c = 2 (y_e - b) / (t - b) - 1, z_c = -z_e, w_c = w_e", e[0], e[1], e[2], e[3]);
	for (int p = 0; p < s->nplanes && p < PIPE_MAX_PLANES; p++) {
		for (int i = 0; i < 4; i++)
			real_text(e[i], sizeof e[i], s->plane[p][i]);
		trace_note(t, "clip plane %d: %s x + %s y + %s z + %s >= 0 (eye coordinates)", p + 1,
		           e[0], e[1], e[2], e[3]);
	}
	trace_note(t, "view volume -w <= x, y, z <= w; NDC = clip / w");
	trace_note(t, "viewport (%d, %d, %d, %d): x_w = %d + (x_n + 1) %d / 2, y_w = %d + (y_n + 1) %d / 2 "
	           "(y up); fragment (floor x_w, floor y_w)", s->vx, s->vy, s->vw, s->vh,
	           s->vx, s->vw, s->vy, s->vh);
	trace_note(t, "rasterization: fragment (i, j) is centred at (i + 1/2, j + 1/2); a point lies in "
	           "(floor x_w, floor y_w)");
	trace_note(t, "rasterization: lines by the diamond-exit rule, half-open; polygons by the centres "
	           "inside (on a left or bottom edge: in)");
	const RasterState *r = &s->raster;
	static const char *const modes[] = {"GL_FILL", "GL_LINE", "GL_POINT"};
	trace_note(t, "glShadeModel(%s) glPointSize(%d) glLineWidth(%d) glPolygonMode(%s)%s",
	           r->shade == RASTER_SMOOTH ? "GL_SMOOTH" : "GL_FLAT", r->point_size, r->line_width,
	           (unsigned)r->polygon_mode < 3 ? modes[r->polygon_mode] : "?", r->line_smooth ? " GL_LINE_SMOOTH" : "");
	if (r->line_stipple)
		trace_note(t, "glLineStipple(%d, 0x%04X)", r->stipple_factor, (unsigned)r->stipple_pattern);
	if (r->polygon_stipple)
		trace_note(t, "glPolygonStipple rows 0x%08X, 0x%08X, ...", (unsigned)r->polygon_pattern[0],
		           (unsigned)r->polygon_pattern[1]);
}

Trace *trace_pipeline(const PipeState *s, ImmPrim prim, const double (*xy)[2],
                      const uint32_t *colors, size_t n)
{
	PipeRun *r = malloc(sizeof *r);
	if (!r)
		return NULL;
	if (!pipe_run(s, prim, xy, colors, n, r)) {
		run_destroy(r);
		return NULL;
	}
	/* The first table owns the run; the others share it and are freed with it. */
	Trace *t = trace_new(&in_ops, r, (int64_t)r->nin);
	if (!t)
		return NULL;
	Trace *o = trace_new(&out_ops, r, (int64_t)r->nout);
	Trace *f = o ? trace_new(&frag_ops, r, (int64_t)r->nfrag) : NULL;
	if (!f) {
		trace_free(o);
		trace_free(t);
		return NULL;
	}
	t->next = o;
	o->next = f;
	snprintf(t->title, sizeof t->title, "Pipeline %s, %zu vert%s: object -> eye -> clip",
	         imm_prim_name(prim), n, n == 1 ? "ex" : "ices");
	state_notes(t, s);
	snprintf(o->title, sizeof o->title,
	         "After assembly (%zu primitive%s) and clipping: NDC, window, pixel", r->npieces,
	         r->npieces == 1 ? "" : "s");
	snprintf(f->title, sizeof f->title, "Fragments (%zu), in rasterization order", r->nfrag);
	return t;
}
