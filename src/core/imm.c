#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/imm.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "cglab/raster.h"

static const char *const prim_names[IMM_PRIM_COUNT] = {
	"GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
	"GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON",
};

const char *imm_prim_name(ImmPrim p)
{
	return (unsigned)p < IMM_PRIM_COUNT ? prim_names[p] : "?";
}

static void fail(Imm *g, ImmError e)
{
	if (g->error == IMM_OK)
		g->error = e;
}

void imm_init(Imm *g, Canvas *c)
{
	memset(g, 0, sizeof *g);
	g->canvas = c;
	g->projection = xf_identity();
	g->stack[0] = xf_identity();
	g->point_size = 1;
	g->color = 0xffffff;
	raster_defaults(&g->raster);
}

void imm_free(Imm *g)
{
	free(g->verts);
	free(g->colors);
	g->verts = NULL;
	g->colors = NULL;
	g->cap = g->nverts = 0;
}

ImmError imm_error(Imm *g)
{
	ImmError e = g->error;
	g->error = IMM_OK;
	return e;
}

/* Appends one piece if there is room; always counts it. */
static void emit(ImmPiece *out, size_t cap, size_t *n, unsigned count,
                 size_t a, size_t b, size_t c, size_t d)
{
	if (*n < cap)
		out[*n] = (ImmPiece){count, {a, b, c, d}};
	(*n)++;
}

size_t imm_assemble(ImmPrim p, size_t n, ImmPiece *out, size_t cap)
{
	size_t k = 0;
	switch (p) {
	case IMM_POINTS:
		for (size_t i = 0; i < n; i++)
			emit(out, cap, &k, 1, i, 0, 0, 0);
		break;
	case IMM_LINES:
		for (size_t i = 0; i + 1 < n; i += 2)
			emit(out, cap, &k, 2, i, i + 1, 0, 0);
		break;
	case IMM_LINE_STRIP:
	case IMM_LINE_LOOP:
		for (size_t i = 0; i + 1 < n; i++)
			emit(out, cap, &k, 2, i, i + 1, 0, 0);
		if (p == IMM_LINE_LOOP && n > 1)
			emit(out, cap, &k, 2, n - 1, 0, 0, 0);
		break;
	case IMM_TRIANGLES:
		for (size_t i = 0; i + 2 < n; i += 3)
			emit(out, cap, &k, 3, i, i + 1, i + 2, 0);
		break;
	case IMM_TRIANGLE_STRIP:
		for (size_t i = 0; i + 2 < n; i++)
			if (i % 2 == 0)
				emit(out, cap, &k, 3, i, i + 1, i + 2, 0);
			else
				emit(out, cap, &k, 3, i + 1, i, i + 2, 0);
		break;
	case IMM_TRIANGLE_FAN:
		for (size_t i = 1; i + 1 < n; i++)
			emit(out, cap, &k, 3, 0, i, i + 1, 0);
		break;
	case IMM_QUADS:
		for (size_t i = 0; i + 3 < n; i += 4)
			emit(out, cap, &k, 4, i, i + 1, i + 2, i + 3);
		break;
	case IMM_QUAD_STRIP:
		for (size_t i = 0; i + 3 < n; i += 2)
			emit(out, cap, &k, 4, i, i + 1, i + 3, i + 2);
		break;
	case IMM_POLYGON:
		if (n >= 3)
			emit(out, cap, &k, 0, 0, 0, 0, 0);
		break;
	default:
		break;
	}
	return k;
}

size_t imm_provoking(const ImmPiece *pc)
{
	if (pc->count == 0)
		return 0;
	if (pc->count == 2)
		return pc->idx[1];
	size_t last = 0;
	for (unsigned i = 0; i < pc->count; i++)
		last = pc->idx[i] > last ? pc->idx[i] : last;
	return last;
}

void imm_ortho(Imm *g, double left, double right, double bottom, double top)
{
	if (left == right || bottom == top) {
		fail(g, IMM_ERR_BAD_VALUE);
		return;
	}
	double sx = g->canvas->width / (right - left);
	double sy = g->canvas->height / (bottom - top);
	g->projection = (Mat3){{{sx, 0, -left * sx}, {0, sy, -top * sy}, {0, 0, 1}}};
}

void imm_load_identity(Imm *g) { g->stack[g->depth] = xf_identity(); }

void imm_push(Imm *g)
{
	if (g->depth + 1 >= IMM_STACK_DEPTH) {
		fail(g, IMM_ERR_STACK_OVERFLOW);
		return;
	}
	g->stack[g->depth + 1] = g->stack[g->depth];
	g->depth++;
}

void imm_pop(Imm *g)
{
	if (g->depth == 0) {
		fail(g, IMM_ERR_STACK_UNDERFLOW);
		return;
	}
	g->depth--;
}

void imm_mult(Imm *g, Mat3 m) { g->stack[g->depth] = xf_mul(g->stack[g->depth], m); }
void imm_translate(Imm *g, double tx, double ty) { imm_mult(g, xf_translate(tx, ty)); }
void imm_rotate(Imm *g, double degrees) { imm_mult(g, xf_rotate(degrees)); }
void imm_scale(Imm *g, double sx, double sy) { imm_mult(g, xf_scale(sx, sy)); }
Mat3 imm_top(const Imm *g) { return g->stack[g->depth]; }

void imm_color(Imm *g, uint32_t color) { g->color = color & 0xffffffu; }
void imm_point_size(Imm *g, int size) { g->point_size = size < 1 ? 1 : size > 64 ? 64 : size; }
void imm_polygon_mode(Imm *g, ImmPolygonMode mode) { g->mode = mode; }

void imm_raster(Imm *g, const RasterState *s)
{
	g->raster = *s;
	raster_state_clamp(&g->raster);
}

/* Whether the rasterization state asks for anything beyond the plain drawing. */
static bool raster_plain(const RasterState *s)
{
	return s->shade == RASTER_FLAT && s->line_width == 1 && !s->line_stipple &&
	       !s->polygon_stipple && s->polygon_mode == RASTER_FILL && !s->line_smooth;
}

/* Rounds to the nearest int, halves up, saturating far outside int range. */
static int round_device(double v)
{
	if (!(v == v))
		return INT32_MIN;
	double r = floor(v + 0.5);
	if (r < -2147483648.0)
		return INT32_MIN;
	if (r > 2147483647.0)
		return INT32_MAX;
	return (int)r;
}

Point imm_project(const Imm *g, double x, double y)
{
	PointF d = xf_apply(xf_mul(g->projection, g->stack[g->depth]), (PointF){x, y});
	return (Point){round_device(d.x), round_device(d.y)};
}

void imm_begin(Imm *g, ImmPrim p)
{
	if (g->inside) {
		fail(g, IMM_ERR_IN_BEGIN);
		return;
	}
	if ((unsigned)p >= IMM_PRIM_COUNT) {
		fail(g, IMM_ERR_BAD_VALUE);
		return;
	}
	g->inside = true;
	g->prim = p;
	g->nverts = 0;
}

void imm_vertex(Imm *g, double x, double y)
{
	if (!g->inside) {
		fail(g, IMM_ERR_NOT_IN_BEGIN);
		return;
	}
	if (g->nverts == g->cap) {
		size_t cap = g->cap ? g->cap * 2 : 64;
		Point *v = realloc(g->verts, cap * sizeof *v);
		if (v)
			g->verts = v;
		uint32_t *c = v ? realloc(g->colors, cap * sizeof *c) : NULL;
		if (!c) {
			fail(g, IMM_ERR_NOMEM);
			return;
		}
		g->colors = c;
		g->cap = cap;
	}
	g->verts[g->nverts] = imm_project(g, x, y);
	g->colors[g->nverts] = g->color;
	g->nverts++;
}

static void draw_point(Imm *g, Point p, uint32_t color)
{
	canvas_fill_rect(g->canvas, rect_square(p.x, p.y, g->point_size), color);
}

static void draw_outline(Imm *g, const Point *v, size_t n, uint32_t color)
{
	for (size_t i = 0; i < n; i++)
		line_draw(g->canvas, v[i].x, v[i].y, v[(i + 1) % n].x, v[(i + 1) % n].y, color);
}

static void draw_area(Imm *g, const Point *v, size_t n, uint32_t color)
{
	if (g->mode == IMM_OUTLINE)
		draw_outline(g, v, n, color);
	else if (!poly_fill(g->canvas, v, n, POLY_EVEN_ODD, color))
		fail(g, IMM_ERR_NOMEM);
}

static void draw_piece(Imm *g, const ImmPiece *pc)
{
	const Point *v = g->verts;
	Point q[4];
	switch (pc->count) {
	case 0:
		draw_area(g, v, g->nverts, g->colors[0]);
		break;
	case 1:
		draw_point(g, v[pc->idx[0]], g->colors[pc->idx[0]]);
		break;
	case 2:
		line_draw(g->canvas, v[pc->idx[0]].x, v[pc->idx[0]].y, v[pc->idx[1]].x,
		          v[pc->idx[1]].y, g->colors[pc->idx[1]]);
		break;
	default:
		for (unsigned i = 0; i < pc->count; i++)
			q[i] = v[pc->idx[i]];
		draw_area(g, q, pc->count, g->colors[imm_provoking(pc)]);
		break;
	}
}

/*
 * Draws piece k by raster.h's rules (imm.h): each vertex at the centre of
 * its device pixel, in the window frame of raster.h's canvas map.
 */
static void raster_piece(Imm *g, const ImmPiece *pc, int64_t *counter)
{
	RasterState st = g->raster;
	st.point_size = g->point_size > RASTER_MAX_SIZE ? RASTER_MAX_SIZE : g->point_size;
	if (g->mode == IMM_OUTLINE && st.polygon_mode == RASTER_FILL)
		st.polygon_mode = RASTER_LINE;
	RasterSink sink = raster_canvas_sink(g->canvas);
	size_t n = pc->count ? pc->count : g->nverts;
	RasterVertex small[4], *v = small;
	if (!pc->count && !(v = malloc(n * sizeof *v))) {
		fail(g, IMM_ERR_NOMEM);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		size_t at = pc->count ? pc->idx[i] : i;
		PointF w = raster_window_point(g->canvas->height, g->verts[at].x, g->verts[at].y);
		v[i] = raster_vertex(w.x, w.y, g->colors[at]);
	}
	uint32_t flat = g->colors[imm_provoking(pc)];
	if (n == 1) {
		raster_point(&st, &sink, &v[0]);
	} else if (n == 2) {
		if (g->prim != IMM_LINE_STRIP && g->prim != IMM_LINE_LOOP)
			*counter = 0;
		raster_line(&st, &sink, counter, &v[0], &v[1], flat);
	} else {
		raster_polygon(&st, &sink, v, n, flat);
	}
	if (v != small)
		free(v);
}

void imm_end(Imm *g)
{
	if (!g->inside) {
		fail(g, IMM_ERR_NOT_IN_BEGIN);
		return;
	}
	g->inside = false;
	ImmPiece small[32], *pieces = small;
	size_t total = imm_assemble(g->prim, g->nverts, NULL, 0);
	if (total > 32 && !(pieces = malloc(total * sizeof *pieces))) {
		fail(g, IMM_ERR_NOMEM);
		return;
	}
	imm_assemble(g->prim, g->nverts, pieces, total);
	bool plain = raster_plain(&g->raster);
	int64_t counter = 0;
	for (size_t i = 0; i < total; i++)
		if (plain)
			draw_piece(g, &pieces[i]);
		else
			raster_piece(g, &pieces[i], &counter);
	if (pieces != small)
		free(pieces);
}
