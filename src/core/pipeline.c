#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/pipeline.h"
#include "cglab/raster.h"

void pipe_state_init(PipeState *s, int width, int height)
{
	memset(s, 0, sizeof *s);
	s->modelview = xf_identity();
	s->left = -1;
	s->right = 1;
	s->bottom = -1;
	s->top = 1;
	s->znear = 1;
	s->zfar = 10;
	s->vw = width;
	s->vh = height;
	raster_defaults(&s->raster);
}

const char *pipe_plane_name(int plane)
{
	static const char *const names[] = {"-x", "+x", "-y", "+y", "-z", "+z", "user 1",
	                                    "user 2", "user 3", "user 4", "user 5", "user 6"};
	return plane >= 0 && plane < PIPE_VIEW_PLANES + PIPE_MAX_PLANES ? names[plane] : "input";
}

double pipe_plane_distance(const PipeState *s, int plane, const PipeVertex *v)
{
	const double *c = v->clip;
	switch (plane) {
	case 0: return c[3] + c[0];
	case 1: return c[3] - c[0];
	case 2: return c[3] + c[1];
	case 3: return c[3] - c[1];
	case 4: return c[3] + c[2];
	case 5: return c[3] - c[2];
	default: {
		const double *p = s->plane[plane - PIPE_VIEW_PLANES];
		return p[0] * v->eye[0] + p[1] * v->eye[1] + p[2] * v->eye[2] + p[3] * v->eye[3];
	}
	}
}

PipeVertex pipe_vertex(const PipeState *s, double x, double y, uint32_t color)
{
	const double(*m)[3] = s->modelview.m;
	PipeVertex v = {{m[0][0] * x + m[0][1] * y + m[0][2], m[1][0] * x + m[1][1] * y + m[1][2], 0,
	                 m[2][0] * x + m[2][1] * y + m[2][2]},
	                {0},
	                {(color >> 16) & 255, (color >> 8) & 255, color & 255},
	                PIPE_ORIGINAL,
	                0,
	                0};
	v.eye[2] = s->eye_z * v.eye[3];
	double rl = s->right - s->left, tb = s->top - s->bottom;
	if (s->frustum) {
		double n = s->znear, f = s->zfar;
		v.clip[0] = (2 * n * v.eye[0] + (s->right + s->left) * v.eye[2]) / rl;
		v.clip[1] = (2 * n * v.eye[1] + (s->top + s->bottom) * v.eye[2]) / tb;
		v.clip[2] = -((f + n) * v.eye[2] + 2 * f * n * v.eye[3]) / (f - n);
		v.clip[3] = -v.eye[2];
		return v;
	}
	double sx = 2 / rl, sy = 2 / tb;
	v.clip[0] = sx * v.eye[0] - (s->right + s->left) / rl * v.eye[3];
	v.clip[1] = sy * v.eye[1] - (s->top + s->bottom) / tb * v.eye[3];
	v.clip[2] = -v.eye[2];
	v.clip[3] = v.eye[3];
	return v;
}

void pipe_projection(const PipeState *s, double p[4][4])
{
	memset(p, 0, 16 * sizeof p[0][0]);
	double rl = s->right - s->left, tb = s->top - s->bottom;
	if (s->frustum) {
		double n = s->znear, f = s->zfar;
		p[0][0] = 2 * n / rl;
		p[0][2] = (s->right + s->left) / rl;
		p[1][1] = 2 * n / tb;
		p[1][2] = (s->top + s->bottom) / tb;
		p[2][2] = -(f + n) / (f - n);
		p[2][3] = -2 * f * n / (f - n);
		p[3][2] = -1;
		return;
	}
	p[0][0] = 2 / rl;
	p[0][3] = -(s->right + s->left) / rl;
	p[1][1] = 2 / tb;
	p[1][3] = -(s->top + s->bottom) / tb;
	p[2][2] = -1;
	p[3][3] = 1;
}

void pipe_window(const PipeState *s, const PipeVertex *v, double ndc[3], double win[2])
{
	for (int i = 0; i < 3; i++)
		ndc[i] = v->clip[i] / v->clip[3];
	win[0] = s->vx + (ndc[0] + 1) * s->vw / 2;
	win[1] = s->vy + (ndc[1] + 1) * s->vh / 2;
}

static int active_planes(const PipeState *s)
{
	int n = s->nplanes < 0 ? 0 : s->nplanes > PIPE_MAX_PLANES ? PIPE_MAX_PLANES : s->nplanes;
	return PIPE_VIEW_PLANES + n;
}

/* The point at t on a -> b, made by plane; source is a's. */
static PipeVertex cut(const PipeVertex *a, const PipeVertex *b, double t, int plane)
{
	PipeVertex v = *a;
	for (int i = 0; i < 4; i++) {
		v.eye[i] = a->eye[i] + t * (b->eye[i] - a->eye[i]);
		v.clip[i] = a->clip[i] + t * (b->clip[i] - a->clip[i]);
	}
	for (int i = 0; i < 3; i++)
		v.color[i] = a->color[i] + t * (b->color[i] - a->color[i]);
	v.plane = plane;
	v.t = t;
	return v;
}

bool pipe_clip_point(const PipeState *s, const PipeVertex *v)
{
	for (int p = 0; p < active_planes(s); p++)
		if (!(pipe_plane_distance(s, p, v) >= 0))
			return false;
	return true;
}

bool pipe_clip_line(const PipeState *s, PipeVertex *a, PipeVertex *b)
{
	double t0 = 0, t1 = 1;
	int p0 = PIPE_ORIGINAL, p1 = PIPE_ORIGINAL;
	for (int p = 0; p < active_planes(s); p++) {
		double d0 = pipe_plane_distance(s, p, a), d1 = pipe_plane_distance(s, p, b);
		if (!(d0 >= 0) && !(d1 >= 0))
			return false;
		if (d0 < 0 && d0 / (d0 - d1) > t0) {
			t0 = d0 / (d0 - d1);
			p0 = p;
		} else if (d1 < 0 && d0 / (d0 - d1) < t1) {
			t1 = d0 / (d0 - d1);
			p1 = p;
		}
		if (t0 > t1)
			return false;
	}
	PipeVertex na = p0 == PIPE_ORIGINAL ? *a : cut(a, b, t0, p0);
	PipeVertex nb = p1 == PIPE_ORIGINAL ? *b : cut(a, b, t1, p1);
	*a = na;
	*b = nb;
	return true;
}

size_t pipe_clip_polygon(const PipeState *s, const PipeVertex *in, size_t n, PipeVertex **out)
{
	PipeVertex *cur = malloc((n ? n : 1) * sizeof *cur);
	if (!cur)
		return SIZE_MAX;
	if (n)
		memcpy(cur, in, n * sizeof *cur);
	for (int p = 0; p < active_planes(s) && n > 0; p++) {
		/* Each edge emits at most two vertices. */
		PipeVertex *next = malloc(2 * n * sizeof *next);
		if (!next) {
			free(cur);
			return SIZE_MAX;
		}
		size_t m = 0;
		for (size_t i = 0; i < n; i++) {
			const PipeVertex *S = &cur[(i + n - 1) % n], *P = &cur[i];
			double dS = pipe_plane_distance(s, p, S), dP = pipe_plane_distance(s, p, P);
			bool inS = dS >= 0, inP = dP >= 0;
			if (inS != inP)
				next[m++] = cut(S, P, dS / (dS - dP), p);
			if (inP)
				next[m++] = *P;
		}
		free(cur);
		cur = next;
		n = m;
	}
	*out = cur;
	return n;
}

static bool grow(void **p, size_t *cap, size_t need, size_t size)
{
	if (need <= *cap)
		return true;
	size_t c = *cap ? *cap : 16;
	while (c < need)
		c *= 2;
	void *q = realloc(*p, c * size);
	if (!q)
		return false;
	*p = q;
	*cap = c;
	return true;
}

typedef struct {
	PipeRun *run;
	size_t piece;
	bool nomem;
} Recorder;

static void record(void *ctx, int x, int y, const double rgb[3], unsigned coverage)
{
	Recorder *r = ctx;
	PipeRun *run = r->run;
	if (!grow((void **)&run->frags, &run->cap_frag, run->nfrag + 1, sizeof *run->frags)) {
		r->nomem = true;
		return;
	}
	PipeFrag f = {r->piece, x, y, {rgb[0], rgb[1], rgb[2]}, raster_color(rgb), coverage};
	run->frags[run->nfrag++] = f;
}

/* The fragment a window coordinate lies in, saturated far outside int range (NaN to INT32_MIN). */
static int fragment_of(double v)
{
	if (!(v == v))
		return INT32_MIN;
	double r = floor(v);
	return r < -2147483648.0 ? INT32_MIN : r > 2147483647.0 ? INT32_MAX : (int)r;
}

/* Appends v of piece through NDC and the viewport. */
static bool emit_out(const PipeState *s, PipeRun *run, size_t piece, const PipeVertex *v)
{
	if (!grow((void **)&run->out, &run->cap_out, run->nout + 1, sizeof *run->out))
		return false;
	PipeOut o = {piece, *v, {0}, {0}, 0, 0};
	pipe_window(s, v, o.ndc, o.win);
	o.px = fragment_of(o.win[0]);
	o.py = fragment_of(o.win[1]);
	run->out[run->nout++] = o;
	return true;
}

/* The rasterizer's vertex: real window coordinates, clip w, real colour. */
static RasterVertex rv(const PipeOut *o)
{
	return (RasterVertex){o->win[0], o->win[1], o->v.clip[3],
	                      {o->v.color[0], o->v.color[1], o->v.color[2]}};
}

bool pipe_run(const PipeState *s, ImmPrim prim, const double (*xy)[2], const uint32_t *colors,
              size_t n, PipeRun *run)
{
	memset(run, 0, sizeof *run);
	run->prim = prim;
	run->nin = n;
	run->object = malloc((n ? n : 1) * sizeof *run->object);
	run->in = malloc((n ? n : 1) * sizeof *run->in);
	size_t total = imm_assemble(prim, n, NULL, 0);
	ImmPiece *pieces = malloc((total ? total : 1) * sizeof *pieces);
	if (!run->object || !run->in || !pieces) {
		free(pieces);
		return false;
	}
	for (size_t i = 0; i < n; i++) {
		run->object[i][0] = xy[i][0];
		run->object[i][1] = xy[i][1];
		run->in[i] = pipe_vertex(s, xy[i][0], xy[i][1], colors[i]);
		run->in[i].source = i;
	}
	imm_assemble(prim, n, pieces, total);
	run->npieces = total;
	RasterState rs = s->raster;
	raster_state_clamp(&rs);
	Recorder rec = {run, 0, false};
	RasterSink sink = {{s->vx, s->vy, s->vx + s->vw, s->vy + s->vh}, record, &rec};
	int64_t counter = 0;
	bool ok = true;
	for (size_t k = 0; k < total && ok && !rec.nomem; k++) {
		const ImmPiece *pc = &pieces[k];
		size_t cnt = pc->count ? pc->count : n;
		PipeVertex poly[4], *src = poly;
		PipeVertex *all = NULL;
		if (pc->count == 0) {
			all = malloc(n * sizeof *all);
			if (!all) {
				ok = false;
				break;
			}
			memcpy(all, run->in, n * sizeof *all);
			src = all;
		} else {
			for (unsigned i = 0; i < pc->count; i++)
				poly[i] = run->in[pc->idx[i]];
		}
		uint32_t flat = colors[imm_provoking(pc)];
		rec.piece = k;
		size_t first = run->nout;
		if (cnt == 1) {
			if (pipe_clip_point(s, &poly[0]) && (ok = emit_out(s, run, k, &poly[0]))) {
				RasterVertex v = rv(&run->out[first]);
				raster_point(&rs, &sink, &v);
			}
		} else if (cnt == 2) {
			/* The stipple counter runs on along a strip or loop, and restarts for each GL_LINES segment. */
			if (prim != IMM_LINE_STRIP && prim != IMM_LINE_LOOP)
				counter = 0;
			if (pipe_clip_line(s, &poly[0], &poly[1])) {
				ok = emit_out(s, run, k, &poly[0]) && emit_out(s, run, k, &poly[1]);
				if (ok) {
					RasterVertex a = rv(&run->out[first]), b = rv(&run->out[first + 1]);
					raster_line(&rs, &sink, &counter, &a, &b, flat);
				}
			}
		} else {
			PipeVertex *clipped;
			size_t m = pipe_clip_polygon(s, src, cnt, &clipped);
			if (m == SIZE_MAX) {
				ok = false;
			} else {
				for (size_t i = 0; i < m && ok; i++)
					ok = emit_out(s, run, k, &clipped[i]);
				RasterVertex *w = ok && m ? malloc(m * sizeof *w) : NULL;
				for (size_t i = 0; w && i < m; i++)
					w[i] = rv(&run->out[first + i]);
				if (m && !w)
					ok = false;
				else if (m)
					raster_polygon(&rs, &sink, w, m, flat);
				free(w);
				free(clipped);
			}
		}
		free(all);
	}
	free(pieces);
	return ok && !rec.nomem;
}

void pipe_run_free(PipeRun *run)
{
	free(run->object);
	free(run->in);
	free(run->out);
	free(run->frags);
	memset(run, 0, sizeof *run);
}
