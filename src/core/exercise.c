#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/pipeline.h"
#include "cglab/fill_order.h"
#include "cglab/prng.h"
#include "cglab/trace_circle.h"
#include "cglab/trace_clip.h"
#include "cglab/trace_curve.h"
#include "cglab/trace_fill.h"
#include "cglab/trace_line.h"
#include "cglab/trace_pipeline.h"
#include "cglab/trace_scan.h"

static const char *const names[EXERCISE_ALGO_COUNT] = {
	[EXERCISE_BRESENHAM] = "bresenham",
	[EXERCISE_DDA] = "dda",
	[EXERCISE_CIRCLE] = "circle",
	[EXERCISE_BRESENHAM_CIRCLE] = "bresenham-circle",
	[EXERCISE_COHEN_SUTHERLAND] = "cohen-sutherland",
	[EXERCISE_LIANG_BARSKY] = "liang-barsky",
	[EXERCISE_SUTHERLAND_HODGMAN] = "sutherland-hodgman",
	[EXERCISE_SCANLINE] = "scanline",
	[EXERCISE_KOCH] = "koch",
	[EXERCISE_BEZIER] = "bezier",
	[EXERCISE_TRANSFORM] = "transform",
	[EXERCISE_PIPELINE] = "pipeline",
	[EXERCISE_FLOOD_FILL] = "flood-fill",
	[EXERCISE_BOUNDARY_FILL] = "boundary-fill",
	[EXERCISE_SPAN_FLOOD_FILL] = "span-flood-fill",
};

const char *exercise_name(ExerciseAlgo a)
{
	return a < EXERCISE_ALGO_COUNT ? names[a] : "";
}

bool exercise_lookup(const char *name, ExerciseAlgo *out)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++)
		if (!strcmp(name, names[a])) {
			*out = (ExerciseAlgo)a;
			return true;
		}
	return false;
}

/*
 * Whether the line with major length n and minor length m (0 <= m <= n)
 * has a tie.  Bresenham: p_k = r_k + 2m - 2n = 0 at some step k < n, r_k
 * = (2mk + n) mod 2n (trace_line.h).  DDA: the minor offset k m / n is
 * exactly half way, 2km = n (mod 2n), at some k <= n.
 */
static bool has_tie(ExerciseAlgo a, int n, int m)
{
	for (int k = 0; k <= n; k++) {
		if (a == EXERCISE_BRESENHAM && k < n && (2 * m * k + n) % (2 * n) == 2 * n - 2 * m)
			return true;
		if (a == EXERCISE_DDA && (2 * k * m) % (2 * n) == n)
			return true;
	}
	return false;
}

/*
 * A line of 10-20 rows: Bresenham's n steps, the DDA's n + 1 rows.  The
 * draws, in order: n; the minor length m in [1, n - 1] (neither axis
 * parallel nor diagonal: both candidates are always in play); whether to
 * seek a tie (then the first m from the drawn one on, cyclically, that
 * has one, if any does); steep; reversed; falling; the first endpoint,
 * (x, y) in [0, 40] x [0, 30], then moved by the line's length where the
 * line runs towards negative x or y, so every coordinate is at least 0.
 */
static void generate_line(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	int rows_over_n = a == EXERCISE_DDA ? 1 : 0;
	int n = prng_range(g, EXERCISE_MIN_ROWS - rows_over_n, EXERCISE_MAX_ROWS - rows_over_n);
	int m = prng_range(g, 1, n - 1);
	if (prng_below(g, 2))
		for (int i = 0; i < n - 1; i++) {
			int c = 1 + (m - 1 + i) % (n - 1);
			if (has_tie(a, n, c)) {
				m = c;
				break;
			}
		}
	bool steep = prng_below(g, 2), reversed = prng_below(g, 2), falling = prng_below(g, 2);
	int da = n, db = falling ? -m : m;
	int dx = steep ? db : da, dy = steep ? da : db;
	/* The first endpoint, moved so that the whole line has x, y >= 0. */
	int xs = prng_range(g, 0, 40) + (dx < 0 ? -dx : 0), ys = prng_range(g, 0, 30) + (dy < 0 ? -dy : 0);
	t->x0 = xs;
	t->y0 = ys;
	t->x1 = xs + dx;
	t->y1 = ys + dy;
	if (reversed) {
		int s = t->x0; t->x0 = t->x1; t->x1 = s;
		s = t->y0; t->y0 = t->y1; t->y1 = s;
	}
}

/* The number of rows of a circle of radius r. */
static int64_t circle_rows(ExerciseAlgo a, int r)
{
	CircleTrace c;
	circle_trace_init(&c, r, a == EXERCISE_BRESENHAM_CIRCLE);
	return c.n;
}

/*
 * Whether the midpoint circle of radius r meets p_k = 0 in its first
 * octant, read from its key's p column (the tie of the rule: "p < 0: E"
 * or "p <= 0: E").  false also when memory runs out.
 */
static bool circle_has_tie(int r)
{
	Trace *key = trace_circle(r);
	TraceCell c[TRACE_MAX_COLS];
	bool tie = false;
	for (int64_t k = 0; key && !tie && k < trace_rows(key); k++)
		tie = trace_row(key, k, c) && !strcmp(c[1].text, "0");
	trace_free(key);
	return tie;
}

/*
 * A circle whose first octant takes 10-20 rows: one draw among those radii
 * (1..100); then, for the midpoint circle, whether to seek a tie (then the
 * first of those radii from the drawn one on, cyclically, whose walk meets
 * p_k = 0).  The Bresenham circle's d_k is odd, never 0: it has no tie.
 */
static void generate_circle(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	int fit[100], nfit = 0;
	for (int r = 1; r <= 100; r++) {
		int64_t rows = circle_rows(a, r);
		if (rows >= EXERCISE_MIN_ROWS && rows <= EXERCISE_MAX_ROWS)
			fit[nfit++] = r;
	}
	int i = (int)prng_below(g, (uint64_t)nfit);
	t->r = fit[i];
	if (a == EXERCISE_CIRCLE && prng_below(g, 2))
		for (int j = 0; j < nfit; j++)
			if (circle_has_tie(fit[(i + j) % nfit])) {
				t->r = fit[(i + j) % nfit];
				break;
			}
}

/*
 * The clippers' window: (xmin, ymin) in [12, 20] x [12, 20], 20-30 wide
 * and 15-25 high; a segment's points in the box around it, [0, 60] x
 * [0, 55], a polygon's within 12 of a corner.
 */
static void draw_window(Prng *g, ExerciseTask *t)
{
	t->xmin = prng_range(g, 12, 20);
	t->ymin = prng_range(g, 12, 20);
	t->xmax = t->xmin + prng_range(g, 20, 30);
	t->ymax = t->ymin + prng_range(g, 15, 25);
}

static bool inside_window(const ExerciseTask *t, int x, int y)
{
	return x >= t->xmin && x <= t->xmax && y >= t->ymin && y <= t->ymax;
}

/*
 * A segment's endpoints: with probability 3/4 both outside the window,
 * else the first inside; each drawn again until it lies where it should.
 */
static void draw_segment(Prng *g, ExerciseTask *t)
{
	bool first_inside = prng_below(g, 4) == 0;
	do {
		t->x0 = prng_range(g, 0, 60);
		t->y0 = prng_range(g, 0, 55);
	} while (inside_window(t, t->x0, t->y0) != first_inside);
	do {
		t->x1 = prng_range(g, 0, 60);
		t->y1 = prng_range(g, 0, 55);
	} while (inside_window(t, t->x1, t->y1) || (t->x1 == t->x0 && t->y1 == t->y0));
}

/*
 * A polygon of 3 or 4 vertices, one in each of as many quadrants about the
 * centre (cx, cy), the quadrants taken in turn anticlockwise (y up) from a
 * drawn one: a simple polygon, concave where a vertex lies near the
 * centre.  Each vertex is 1 to r from the centre on each axis.
 */
static void draw_polygon(Prng *g, ExerciseTask *t, int cx, int cy, int r)
{
	static const int sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
	t->npoly = prng_range(g, 3, 4);
	int skip = t->npoly == 3 ? prng_range(g, 0, 3) : -1, first = prng_range(g, 0, 3), n = 0;
	for (int i = 0; i < 4; i++) {
		int q = (first + i) % 4;
		if (q == skip)
			continue;
		t->px[n] = cx + sx[q] * prng_range(g, 1, r);
		t->py[n] = cy + sy[q] * prng_range(g, 1, r);
		n++;
	}
}

/* A draw among the n values of v. */
static double pick(Prng *g, const double *v, int n)
{
	return v[prng_below(g, (uint64_t)n)];
}

/*
 * A pivot or a mirror's point: with probability 1/2 one of the polygon's
 * vertices (drawn), else a point in [0, 15] x [0, 15].
 */
static void draw_pivot(Prng *g, const ExerciseTask *t, double *x, double *y)
{
	if (prng_below(g, 2)) {
		int i = (int)prng_below(g, (uint64_t)t->npoly);
		*x = t->px[i];
		*y = t->py[i];
	} else {
		*x = prng_range(g, 0, 15);
		*y = prng_range(g, 0, 15);
	}
}

/*
 * One step of a composite: its kind, each of the 14 with probability
 * 1/14, then its numbers in the order of its parameters (trace_xform.h):
 * translations in [-8, 8] (not both 0), angles 90, 180, 270, factors of
 * scales 2, 3, 0.5, -1, of shears 1, 2, 0.5, -1 with the reference line
 * in [-3, 3]; a mirror line y = x + c (c in [-4, 4]), x = a or y = b
 * (a, b in [0, 15]), each with probability 1/3.
 */
static void draw_xform_step(Prng *g, const ExerciseTask *t, XformStep *s)
{
	static const double angles[] = {90, 180, 270}, scales[] = {2, 3, 0.5, -1},
	                    shears[] = {1, 2, 0.5, -1};
	*s = (XformStep){(XformKind)prng_below(g, XS_COUNT), {0}};
	double *p = s->p;
	switch (s->kind) {
	case XS_TRANSLATE:
		do {
			p[0] = prng_range(g, -8, 8);
			p[1] = prng_range(g, -8, 8);
		} while (p[0] == 0 && p[1] == 0);
		break;
	case XS_SCALE:
	case XS_SCALE_ABOUT:
		p[0] = pick(g, scales, 4);
		p[1] = pick(g, scales, 4);
		if (s->kind == XS_SCALE_ABOUT)
			draw_pivot(g, t, &p[2], &p[3]);
		break;
	case XS_ROTATE:
	case XS_ROTATE_CW:
	case XS_ROTATE_ABOUT:
		p[0] = pick(g, angles, 3);
		if (s->kind == XS_ROTATE_ABOUT)
			draw_pivot(g, t, &p[1], &p[2]);
		break;
	case XS_REFLECT_LINE: {
		int form = prng_range(g, 0, 2);
		if (form == 0) { /* y = x + c: through (0, c) and (1, 1 + c) */
			p[1] = prng_range(g, -4, 4);
			p[2] = 1;
			p[3] = 1 + p[1];
		} else if (form == 1) { /* x = a: through (a, 0) and (a, 1) */
			p[0] = p[2] = prng_range(g, 0, 15);
			p[3] = 1;
		} else { /* y = b: through (0, b) and (1, b) */
			p[1] = p[3] = prng_range(g, 0, 15);
			p[2] = 1;
		}
		break;
	}
	case XS_SHEAR_X:
	case XS_SHEAR_Y:
		p[0] = pick(g, shears, 4);
		p[1] = prng_range(g, -3, 3);
		break;
	default: /* the reflections about an axis, the origin or a diagonal: no numbers */
		break;
	}
}

void exercise_pipe_state(const ExerciseTask *t, PipeState *s)
{
	/* As --trace pipeline reads its words: the modelview's in turn, each right-multiplied. */
	pipe_state_init(s, 64, 64);
	for (int i = 0; i < t->nmv; i++) {
		const double *p = t->mv[i];
		Mat3 m = t->mv_kind[i] == MV_TRANSLATE ? xf_translate(p[0], p[1])
		         : t->mv_kind[i] == MV_SCALE   ? xf_scale(p[0], p[1])
		                                       : xf_rotate(p[0]);
		s->modelview = xf_mul(s->modelview, m);
	}
	s->eye_z = t->eye_z;
	s->frustum = t->frustum;
	s->left = t->proj[0];
	s->right = t->proj[1];
	s->bottom = t->proj[2];
	s->top = t->proj[3];
	if (t->frustum) {
		s->znear = t->proj[4];
		s->zfar = t->proj[5];
	}
	s->vx = t->vp[0];
	s->vy = t->vp[1];
	s->vw = t->vp[2];
	s->vh = t->vp[3];
}

/* The pipeline's vertex colours, in turn: given, not asked. */
static const uint32_t pipe_colors[EXERCISE_MAX_POLY] = {0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00};

uint32_t exercise_pipe_color(int i)
{
	return i >= 0 && i < EXERCISE_MAX_POLY ? pipe_colors[i] : 0;
}

/*
 * A pipeline task's primitive and state, then its vertices: the primitive
 * and its number of vertices (GL_TRIANGLES with probability 3/10, the 7
 * others 1/10 each: the triangles are what a class is asked most, and
 * fit least often), the number of modelview words (1 or 2),
 * each word's kind and numbers, glOrtho or glFrustum and its numbers, the
 * viewport, then each vertex in [0, 12] x [0, 12], drawn again (at most
 * 40 times) until it lies strictly inside the view volume.
 */
static void draw_pipeline(Prng *g, ExerciseTask *t)
{
	static const struct {
		ImmPrim prim;
		int n;
	} prims[] = {
		{IMM_POINTS, 3}, {IMM_LINES, 2}, {IMM_LINE_STRIP, 2}, {IMM_LINE_LOOP, 2},
		{IMM_TRIANGLES, 3}, {IMM_TRIANGLES, 3}, {IMM_TRIANGLES, 3},
		{IMM_TRIANGLE_STRIP, 3}, {IMM_TRIANGLE_FAN, 3}, {IMM_POLYGON, 3},
	};
	static const double angles[] = {90, 180, 270}, scales[] = {2, 0.5, -1};
	static const int sizes[] = {4, 5, 8, 10, 20}, halves[] = {1, 2, 4, 5};
	int which = (int)prng_below(g, sizeof prims / sizeof prims[0]);
	t->prim = (int)prims[which].prim;
	t->npoly = prims[which].n;
	t->nmv = prng_range(g, 1, EXERCISE_MAX_MV);
	for (int i = 0; i < t->nmv; i++) {
		t->mv_kind[i] = (ExerciseMvKind)prng_below(g, MV_COUNT);
		double *p = t->mv[i];
		p[0] = p[1] = 0;
		if (t->mv_kind[i] == MV_TRANSLATE) {
			do {
				p[0] = prng_range(g, -4, 4);
				p[1] = prng_range(g, -4, 4);
			} while (p[0] == 0 && p[1] == 0);
		} else if (t->mv_kind[i] == MV_SCALE) {
			p[0] = pick(g, scales, 3);
			p[1] = pick(g, scales, 3);
		} else {
			p[0] = pick(g, angles, 3);
		}
	}
	t->frustum = prng_below(g, 2);
	int *pr = t->proj;
	if (t->frustum) {
		int a = halves[prng_below(g, 4)];
		int b = halves[prng_below(g, 4)];
		pr[0] = -a;
		pr[1] = a;
		pr[2] = -b;
		pr[3] = b;
		pr[4] = prng_range(g, 1, 2);
		pr[5] = pr[4] + prng_range(g, 2, 8);
		t->eye_z = -prng_range(g, pr[4] + 1, pr[5] - 1);
	} else {
		pr[0] = prng_range(g, -6, 0);
		pr[1] = pr[0] + sizes[prng_below(g, 5)];
		pr[2] = prng_range(g, -6, 0);
		pr[3] = pr[2] + sizes[prng_below(g, 5)];
		pr[4] = pr[5] = 0;
		t->eye_z = 0;
	}
	t->vp[0] = prng_range(g, 0, 40);
	t->vp[1] = prng_range(g, 0, 40);
	t->vp[2] = prng_range(g, 40, 400);
	t->vp[3] = prng_range(g, 40, 400);
	PipeState st;
	exercise_pipe_state(t, &st);
	for (int i = 0; i < t->npoly; i++)
		for (int tries = 0; tries < 40; tries++) {
			t->px[i] = prng_range(g, 0, 12);
			t->py[i] = prng_range(g, 0, 12);
			PipeVertex v = pipe_vertex(&st, t->px[i], t->py[i], pipe_colors[i]);
			double w = v.clip[3];
			if (w > 0 && fabs(v.clip[0]) < w && fabs(v.clip[1]) < w && fabs(v.clip[2]) < w)
				break;
		}
}

bool exercise_has_picture(ExerciseAlgo a)
{
	return a == EXERCISE_FLOOD_FILL || a == EXERCISE_BOUNDARY_FILL ||
	       a == EXERCISE_SPAN_FLOOD_FILL;
}

/*
 * A fill's picture (cglab/exercise.h): the region, the rectangle w x h at
 * (x, y) less the cut rectangle cw x ch at (cx, cy), its outline every
 * other pixel 8-adjacent to it.  in[][] receives the region.
 */
static void draw_picture(ExerciseTask *t, int x, int y, int w, int h, int cx, int cy, int cw,
                         int ch, bool in[EXERCISE_PIC_H][EXERCISE_PIC_W])
{
	for (int j = 0; j < EXERCISE_PIC_H; j++)
		for (int i = 0; i < EXERCISE_PIC_W; i++) {
			bool cut = i >= cx && i < cx + cw && j >= cy && j < cy + ch;
			in[j][i] = i >= x && i < x + w && j >= y && j < y + h && !cut;
		}
	for (int j = 0; j < EXERCISE_PIC_H; j++)
		for (int i = 0; i < EXERCISE_PIC_W; i++) {
			bool near = false;
			for (int dj = -1; dj <= 1; dj++)
				for (int di = -1; di <= 1; di++) {
					int u = i + di, v = j + dj;
					near |= u >= 0 && u < EXERCISE_PIC_W && v >= 0 && v < EXERCISE_PIC_H &&
					        in[v][u];
				}
			t->pic[j][i] = near && !in[j][i] ? PIC_OUTLINE : PIC_BACKGROUND;
		}
}

static bool has_island(const ExerciseTask *t)
{
	for (int y = 0; y < EXERCISE_PIC_H; y++)
		if (memchr(t->pic[y], PIC_ISLAND, EXERCISE_PIC_W))
			return true;
	return false;
}

/* The n-th pixel of the region in raster order, skipping the island (if any). */
static void region_pixel(const ExerciseTask *t, bool in[EXERCISE_PIC_H][EXERCISE_PIC_W],
                         int n, int *x, int *y)
{
	for (int j = 0; j < EXERCISE_PIC_H; j++)
		for (int i = 0; i < EXERCISE_PIC_W; i++)
			if (in[j][i] && t->pic[j][i] != PIC_ISLAND && n-- == 0) {
				*x = i;
				*y = j;
				return;
			}
}

/* A fill's candidate task, drawn in the order cglab/exercise.h gives. */
static void draw_fill(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	int shape = prng_range(g, 0, 2); /* a rectangle, an L, a notched rectangle */
	int w = prng_range(g, 3, 6);
	int h = prng_range(g, 3, 5);
	int cw = 0, ch = 0, side = 0, ox = 0, oy = 0; /* the cut: its size, its offset in the rectangle */
	if (shape == 1) { /* a corner, 0 top left, 1 top right, 2 bottom left, 3 bottom right */
		cw = prng_range(g, 1, w - 1);
		ch = prng_range(g, 1, h - 1);
		side = prng_range(g, 0, 3);
		ox = side % 2 ? w - cw : 0;
		oy = side / 2 ? h - ch : 0;
	} else if (shape == 2) { /* a notch into side 0 top, 1 bottom, 2 left, 3 right */
		side = prng_range(g, 0, 3);
		int along = side < 2 ? w : h, across = side < 2 ? h : w;
		int len = prng_range(g, 1, along - 2), depth = prng_range(g, 1, across - 1);
		int at = prng_range(g, 1, along - 1 - len); /* a pixel of the side left each end */
		cw = side < 2 ? len : depth;
		ch = side < 2 ? depth : len;
		ox = side < 2 ? at : side == 2 ? 0 : w - depth;
		oy = side < 2 ? (side == 0 ? 0 : h - depth) : at;
	}
	int x = prng_range(g, 1, EXERCISE_PIC_W - 1 - w);
	int y = prng_range(g, 1, EXERCISE_PIC_H - 1 - h);
	int cx = x + ox, cy = y + oy;
	bool in[EXERCISE_PIC_H][EXERCISE_PIC_W];
	draw_picture(t, x, y, w, h, cx, cy, cw, ch, in);
	/* An 8-connected span fill takes more than 20 rows for any region of 3 x 3 or more. */
	t->conn = a != EXERCISE_SPAN_FLOOD_FILL && prng_below(g, 2) ? 8 : 4;
	t->order = FILL_ORDER_FLOOD;
	if (a == EXERCISE_BOUNDARY_FILL && prng_below(g, 2))
		t->order = FILL_ORDER_BOUNDARY;
	else if (a == EXERCISE_FLOOD_FILL && prng_below(g, 4) == 0)
		t->order = FILL_ORDER_BOUNDARY;
	int count = 0;
	for (int j = 0; j < EXERCISE_PIC_H; j++)
		for (int i = 0; i < EXERCISE_PIC_W; i++)
			count += in[j][i];
	if (prng_below(g, 2)) {
		int ix = 0, iy = 0;
		region_pixel(t, in, (int)prng_below(g, (uint64_t)count), &ix, &iy);
		t->pic[iy][ix] = PIC_ISLAND;
		count--;
	}
	region_pixel(t, in, (int)prng_below(g, (uint64_t)count), &t->x0, &t->y0);
}

/* Draws a candidate task of a (neither a line nor a circle) from g. */
static void draw_candidate(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	switch (a) {
	case EXERCISE_COHEN_SUTHERLAND:
	case EXERCISE_LIANG_BARSKY:
		draw_window(g, t);
		draw_segment(g, t);
		break;
	case EXERCISE_SUTHERLAND_HODGMAN:
		/* About one of the window's corners, so that two boundaries or more clip. */
		draw_window(g, t);
		{
			int cx = prng_below(g, 2) ? t->xmin : t->xmax;
			int cy = prng_below(g, 2) ? t->ymin : t->ymax;
			draw_polygon(g, t, cx, cy, 12);
		}
		break;
	case EXERCISE_SCANLINE:
		{
			int cx = prng_range(g, 12, 28), cy = prng_range(g, 12, 28);
			draw_polygon(g, t, cx, cy, 11);
		}
		break;
	case EXERCISE_BEZIER: {
		static const int other_t[4] = {25, 75, 40, 60};
		t->nctrl = prng_range(g, 5, 6);
		t->t100 = prng_below(g, 2) ? 50 : other_t[prng_below(g, 4)];
		for (int i = 0; i < t->nctrl; i++) {
			t->cx[i] = prng_range(g, 0, 40);
			t->cy[i] = prng_range(g, 0, 30);
		}
		break;
	}
	case EXERCISE_TRANSFORM: {
		/*
		 * The polygon first, so that a pivot can be one of its vertices.
		 * Its centre is drawn one number at a time (y first): the order of
		 * a call's arguments is unspecified.
		 */
		int cy = prng_range(g, 6, 10), cx = prng_range(g, 6, 10);
		draw_polygon(g, t, cx, cy, 5);
		t->nxform = prng_range(g, 2, EXERCISE_MAX_XFORM);
		for (int i = 0; i < t->nxform; i++)
			draw_xform_step(g, t, &t->xform[i]);
		break;
	}
	case EXERCISE_PIPELINE:
		draw_pipeline(g, t);
		break;
	case EXERCISE_FLOOD_FILL:
	case EXERCISE_BOUNDARY_FILL:
	case EXERCISE_SPAN_FLOOD_FILL:
		draw_fill(a, g, t);
		break;
	default: /* EXERCISE_KOCH */
		t->depth = prng_range(g, 3, 5);
		t->length = prng_range(g, 1, 2);
		for (int i = 0; i < t->depth; i++)
			t->length *= 3;
		break;
	}
}

/* The turn at the polygon's vertex i + 1: the cross product of its edges in and out. */
static long turn(const ExerciseTask *t, int i)
{
	int j = (i + 1) % t->npoly, k = (i + 2) % t->npoly;
	return (long)(t->px[j] - t->px[i]) * (t->py[k] - t->py[i]) -
	       (long)(t->py[j] - t->py[i]) * (t->px[k] - t->px[i]);
}

/* Whether no three vertices in turn of the polygon lie on a line (a triangle of no area). */
static bool polygon_proper(const ExerciseTask *t)
{
	for (int i = 0; i < t->npoly; i++)
		if (turn(t, i) == 0)
			return false;
	return true;
}

/* Whether the polygon turns both ways: concave. */
static bool polygon_concave(const ExerciseTask *t)
{
	bool left = false, right = false;
	for (int i = 0; i < t->npoly; i++) {
		left |= turn(t, i) > 0;
		right |= turn(t, i) < 0;
	}
	return left && right;
}

static ClipRect window(const ExerciseTask *t)
{
	return (ClipRect){t->xmin, t->ymin, t->xmax, t->ymax};
}

/* Whether Cohen-Sutherland rejects the task's segment. */
static bool cs_rejects(const ExerciseTask *t)
{
	CsTable run;
	cs_trace(&run, window(t), (PointF){t->x0, t->y0}, (PointF){t->x1, t->y1});
	return !run.visible;
}

/* Whether a cell's every number has at most 3 digits after the point (and no exponent). */
static bool short_decimals(const char *s)
{
	for (const char *p = s; *p; p++) {
		if (*p == 'e' || *p == 'E')
			return false;
		if (*p == '.' && strspn(p + 1, "0123456789") > 3)
			return false;
	}
	return true;
}

/*
 * Whether a pipeline candidate is a task: its vertices distinct, a
 * triangle's not on a line, each strictly inside the view volume (the
 * draw may have given up), and every cell of the key's two tables a short
 * decimal (false also when memory ran out).
 */
static bool pipeline_fits(const ExerciseTask *t)
{
	for (int i = 0; i < t->npoly; i++)
		for (int j = 0; j < i; j++)
			if (t->px[i] == t->px[j] && t->py[i] == t->py[j])
				return false;
	if (t->prim >= IMM_TRIANGLES && !polygon_proper(t))
		return false;
	PipeState st;
	exercise_pipe_state(t, &st);
	for (int i = 0; i < t->npoly; i++) {
		PipeVertex v = pipe_vertex(&st, t->px[i], t->py[i], pipe_colors[i]);
		double w = v.clip[3];
		if (!(w > 0 && fabs(v.clip[0]) < w && fabs(v.clip[1]) < w && fabs(v.clip[2]) < w))
			return false;
	}
	Trace *key = exercise_key(t);
	bool ok = key != NULL;
	TraceCell c[TRACE_MAX_COLS];
	for (Trace *tb = key; ok && tb; tb = tb->next)
		for (int64_t k = 0; ok && k < trace_rows(tb); k++) {
			ok = trace_row(tb, k, c);
			for (size_t col = 0; ok && col < trace_cols(tb); col++)
				ok = short_decimals(c[col].text);
		}
	trace_free(key);
	return ok;
}

/*
 * Whether the candidate is a task: its polygon (if any) proper and its
 * table of 10 to 20 steps (false also when memory ran out).
 */
static bool fits(const ExerciseTask *t)
{
	if (t->algo == EXERCISE_PIPELINE ? !pipeline_fits(t) : t->npoly && !polygon_proper(t))
		return false;
	Trace *key = exercise_key(t);
	int64_t steps = key ? exercise_steps(t->algo, key) : 0;
	trace_free(key);
	return steps >= EXERCISE_MIN_ROWS && steps <= EXERCISE_MAX_ROWS;
}

/*
 * Each algorithm's number folded into the seed, so that one roll number
 * gives a student other tasks in other labs.  A salt is part of the seed ->
 * task contract (the tests pin it): it is the algorithm's place in
 * ExerciseAlgo when it was added, and never changes when algorithms are
 * added.  pipeline and flood-fill were added side by side and share 11;
 * they read the draws so differently (a primitive and matrices; a shape on
 * a picture) that their tasks are still unrelated.
 */
static const unsigned char salts[] = {
	[EXERCISE_BRESENHAM] = 0,
	[EXERCISE_DDA] = 1,
	[EXERCISE_CIRCLE] = 2,
	[EXERCISE_BRESENHAM_CIRCLE] = 3,
	[EXERCISE_COHEN_SUTHERLAND] = 4,
	[EXERCISE_LIANG_BARSKY] = 5,
	[EXERCISE_SUTHERLAND_HODGMAN] = 6,
	[EXERCISE_SCANLINE] = 7,
	[EXERCISE_KOCH] = 8,
	[EXERCISE_BEZIER] = 9,
	[EXERCISE_TRANSFORM] = 10,
	[EXERCISE_PIPELINE] = 11,
	[EXERCISE_FLOOD_FILL] = 11,
	[EXERCISE_BOUNDARY_FILL] = 12,
	[EXERCISE_SPAN_FLOOD_FILL] = 13,
};

/*
 * An algorithm without a salt would get 0, Bresenham's, and its tasks
 * would follow Bresenham's draws; so the table must name every one (C99
 * has no _Static_assert: the array's size is -1 when it does not).  The
 * table is sized by its last entry, which catches an algorithm added at
 * the end of ExerciseAlgo; SALTED_ALGOS, the algorithms it was written
 * for, catches one added anywhere else.  A new algorithm: give it the
 * next unused salt above (never change one given), then raise this.
 */
enum { SALTED_ALGOS = 15 };
typedef char salts_name_every_algorithm
	[sizeof salts / sizeof salts[0] == EXERCISE_ALGO_COUNT &&
	 (int)EXERCISE_ALGO_COUNT == (int)SALTED_ALGOS ? 1 : -1];

void exercise_generate(ExerciseAlgo a, uint64_t seed, ExerciseTask *t)
{
	*t = (ExerciseTask){.algo = a, .seed = seed};
	Prng g;
	prng_seed(&g, seed ^ ((uint64_t)salts[a] << 56));
	if (a == EXERCISE_CIRCLE || a == EXERCISE_BRESENHAM_CIRCLE)
		generate_circle(a, &g, t);
	else if (a == EXERCISE_BRESENHAM || a == EXERCISE_DDA)
		generate_line(a, &g, t);
	else if (a == EXERCISE_COHEN_SUTHERLAND) {
		/* A third of the segments rejected after a clip (few are, drawn freely). */
		bool reject = prng_below(&g, 3) == 0;
		do
			draw_candidate(a, &g, t);
		while (!fits(t) || cs_rejects(t) != reject);
	} else if (a == EXERCISE_SCANLINE) {
		/* Half of them concave (few are, drawn freely). */
		bool concave = prng_below(&g, 2);
		do
			draw_candidate(a, &g, t);
		while (!fits(t) || polygon_concave(t) != concave);
	} else {
		do
			draw_candidate(a, &g, t);
		while (!fits(t));
	}
}

/* The number of words of a cell ("in-out out-in in-in": 3). */
static int64_t words(const char *s)
{
	int64_t n = 0;
	for (const char *p = s; *p; p++)
		n += *p != ' ' && (p == s || p[-1] == ' ');
	return n;
}

int64_t exercise_steps(ExerciseAlgo a, const Trace *key)
{
	int64_t rows = trace_rows(key);
	switch (a) {
	case EXERCISE_COHEN_SUTHERLAND:
		return 4 * rows;
	case EXERCISE_LIANG_BARSKY:
		return 5 * rows;
	case EXERCISE_KOCH:
		return 4 * (rows - 1);
	case EXERCISE_BEZIER: /* level r has rows - r points */
		return rows * (rows - 1) / 2;
	case EXERCISE_PIPELINE: /* eye and clip an input vertex; clip, NDC, window, fragment an output */
		return 2 * rows + (key->next ? 4 * trace_rows(key->next) : 0);
	case EXERCISE_TRANSFORM: /* matrix and product a step; x' and y' a vertex */
		return 2 * rows + (key->next ? 2 * trace_rows(key->next) : 0);
	case EXERCISE_SUTHERLAND_HODGMAN: {
		/* Each boundary: one case per input edge (column 3), and the output list. */
		int64_t steps = 0;
		TraceCell c[TRACE_MAX_COLS];
		for (int64_t k = 0; k < rows; k++)
			steps += trace_row((Trace *)key, k, c) ? words(c[3].text) + 1 : 0;
		return steps;
	}
	default:
		return rows;
	}
}

bool exercise_col_given(ExerciseAlgo a, int table, size_t col)
{
	/* The object point and colour; the piece, the vertex (the rows' label), its source and colour. */
	if (a == EXERCISE_PIPELINE)
		return table == 0 ? col == 1 || col == 4 : col <= 2 || col == 7;
	/* Liang-Barsky's note, the rule it applies ("entering: u1 = max(u1, r)"), not an answer. */
	if (a == EXERCISE_LIANG_BARSKY)
		return table == 0 && col == 7;
	/* Transformations: the steps' text, and the vertices' own x and y (the statement's polygon). */
	return a == EXERCISE_TRANSFORM && ((table == 0 && col == 1) || (table == 1 && (col == 1 || col == 2)));
}

bool exercise_sheet_title(ExerciseAlgo a, int table, const Trace *key, char *buf, size_t len)
{
	if (a != EXERCISE_TRANSFORM || table != 1)
		return false;
	/* 2 to 4 steps: never one. */
	snprintf(buf, len, "each vertex after the %lld steps", (long long)trace_rows(key));
	return true;
}

size_t exercise_label_col(ExerciseAlgo a, int table)
{
	return a == EXERCISE_PIPELINE && table == 1 ? 1 : 0;
}

/* The modelview words of a pipeline task, each after sep ("translate 2 1"). */
static void mv_text(const ExerciseTask *t, bool calls, char *buf, size_t len)
{
	static const char *const words[MV_COUNT] = {"translate", "scale", "rotate"};
	static const char *const gl[MV_COUNT] = {"glTranslate", "glScale", "glRotate"};
	size_t used = 0;
	buf[0] = 0;
	for (int i = 0; i < t->nmv && used < len; i++) {
		const double *p = t->mv[i];
		int n = t->mv_kind[i] == MV_ROTATE
		            ? snprintf(buf + used, len - used, calls ? "%s%s(%g) about z" : "%s%s %g",
		                       i ? " " : "", calls ? gl[MV_ROTATE] : words[MV_ROTATE], p[0])
		            : snprintf(buf + used, len - used, calls ? "%s%s(%g, %g)" : "%s%s %g %g",
		                       i ? " " : "", (calls ? gl : words)[t->mv_kind[i]], p[0], p[1]);
		used += n > 0 ? (size_t)n : 0;
	}
}

/* Writes the polygon's vertices at buf, each as fmt makes it, after the first sep. */
static void polygon_text(const ExerciseTask *t, const char *fmt, const char *sep, char *buf,
                         size_t len)
{
	size_t used = 0;
	buf[0] = 0;
	for (int i = 0; i < t->npoly && used < len; i++) {
		int n = snprintf(buf + used, len - used, "%s", i ? sep : "");
		used += n > 0 ? (size_t)n : 0;
		if (used < len) {
			n = snprintf(buf + used, len - used, fmt, t->px[i], t->py[i]);
			used += n > 0 ? (size_t)n : 0;
		}
	}
}

/*
 * Writes the composite's steps at buf as --trace transform takes them
 * ("rotate-about 90 3 4"), sep between them and each name after prefix.
 */
static void xform_steps_text(const ExerciseTask *t, const char *prefix, const char *sep,
                             char *buf, size_t len)
{
	size_t used = 0;
	buf[0] = 0;
	for (int i = 0; i < t->nxform && used < len; i++) {
		const XformStep *s = &t->xform[i];
		int n = snprintf(buf + used, len - used, "%s%s%s", i ? sep : "", prefix,
		                 xform_step_name(s->kind));
		used += n > 0 ? (size_t)n : 0;
		for (int j = 0; j < xform_step_params(s->kind) && used < len; j++) {
			n = snprintf(buf + used, len - used, " %g", s->p[j]);
			used += n > 0 ? (size_t)n : 0;
		}
	}
}

/* A number as a sentence writes it: 2, 0.5, -1. */
static void num(char *buf, size_t len, double v)
{
	snprintf(buf, len, "%g", fabs(v) < 5e-13 ? 0.0 : v);
}

/*
 * A shear's rule in x (var "x", along "y") or y: "x' = x + 2y",
 * "x' = x - (y - 1)", "x' = x + 0.5(y + 3)".
 */
static void shear_words(const char *var, const char *along, double f, double ref, char *buf,
                        size_t len)
{
	char k[32] = "", r[32], inner[48];
	if (fabs(f) != 1)
		num(k, sizeof k, fabs(f));
	num(r, sizeof r, fabs(ref));
	if (ref == 0)
		snprintf(inner, sizeof inner, "%s", along);
	else
		snprintf(inner, sizeof inner, "(%s %s %s)", along, ref > 0 ? "-" : "+", r);
	snprintf(buf, len, "%s' = %s %s %s%s", var, var, f < 0 ? "-" : "+", k, inner);
}

/* The mirror line through (x1, y1) and (x2, y2) as an equation: "x = 7", "y = x - 4", "y = 2x + 1". */
static void line_words(double x1, double y1, double x2, double y2, char *buf, size_t len)
{
	char a[32], b[32];
	if (x1 == x2) {
		num(a, sizeof a, x1);
		snprintf(buf, len, "x = %s", a);
		return;
	}
	double m = (y2 - y1) / (x2 - x1), c = y1 - m * x1;
	if (m == 0) {
		num(a, sizeof a, c);
		snprintf(buf, len, "y = %s", a);
		return;
	}
	num(a, sizeof a, m);
	num(b, sizeof b, fabs(c));
	snprintf(buf, len, "y = %s%s%s%s", m == 1 ? "" : m == -1 ? "-" : a, "x",
	         c == 0 ? "" : c > 0 ? " + " : " - ", c == 0 ? "" : b);
}

void exercise_step_words(const XformStep *s, char *buf, size_t len)
{
	/* The mirrors of the reflections without numbers, in XformKind's order. */
	static const char *const mirrors[] = {"the x-axis", "the y-axis", "the origin",
	                                      "the line y = x", "the line y = -x"};
	char a[32], b[32], c[32], d[32], rule[96];
	const double *p = s->p;
	num(a, sizeof a, p[0]);
	num(b, sizeof b, p[1]);
	num(c, sizeof c, p[2]);
	num(d, sizeof d, p[3]);
	switch (s->kind) {
	case XS_TRANSLATE:
		snprintf(buf, len, "a translation with tx = %s, ty = %s", a, b);
		break;
	case XS_SCALE:
		snprintf(buf, len, "a scaling with sx = %s, sy = %s about the origin", a, b);
		break;
	case XS_SCALE_ABOUT:
		snprintf(buf, len, "a scaling with sx = %s, sy = %s about (%s, %s)", a, b, c, d);
		break;
	case XS_ROTATE:
	case XS_ROTATE_CW:
		snprintf(buf, len, "a rotation through %s degrees %s about the origin", a,
		         s->kind == XS_ROTATE ? "anticlockwise" : "clockwise");
		break;
	case XS_ROTATE_ABOUT:
		snprintf(buf, len, "a rotation through %s degrees anticlockwise about (%s, %s)", a, b, c);
		break;
	case XS_REFLECT_X:
	case XS_REFLECT_Y:
	case XS_REFLECT_ORIGIN:
	case XS_REFLECT_DIAGONAL:
	case XS_REFLECT_ANTIDIAGONAL:
		snprintf(buf, len, "a reflection in %s", mirrors[s->kind - XS_REFLECT_X]);
		break;
	case XS_REFLECT_LINE:
		if (p[0] == p[2] && p[1] == p[3]) { /* no line: the identity (xform_step_matrix) */
			snprintf(buf, len, "no reflection (the points (%s, %s) and (%s, %s) make no line)", a,
			         b, c, d);
			break;
		}
		line_words(p[0], p[1], p[2], p[3], rule, sizeof rule);
		snprintf(buf, len, "a reflection in the line %s", rule);
		break;
	case XS_SHEAR_X:
	case XS_SHEAR_Y:
		shear_words(s->kind == XS_SHEAR_X ? "x" : "y", s->kind == XS_SHEAR_X ? "y" : "x", p[0],
		            p[1], rule, sizeof rule);
		snprintf(buf, len, "a shear in %s (%s)", s->kind == XS_SHEAR_X ? "x" : "y", rule);
		break;
	default:
		snprintf(buf, len, "%s", xform_step_name(s->kind));
		break;
	}
}

/* The composite's steps in words at buf, ", then " between them. */
static void xform_steps_words(const ExerciseTask *t, char *buf, size_t len)
{
	size_t used = 0;
	buf[0] = 0;
	for (int i = 0; i < t->nxform && used < len; i++) {
		char w[160];
		exercise_step_words(&t->xform[i], w, sizeof w);
		int n = snprintf(buf + used, len - used, "%s%s", i ? ", then " : "", w);
		used += n > 0 ? (size_t)n : 0;
	}
}

bool exercise_given_text(const ExerciseTask *t, int table, int64_t row, size_t col, char *buf,
                         size_t len)
{
	if (t->algo != EXERCISE_TRANSFORM || table != 0 || col != 1 || row < 0 || row >= t->nxform)
		return false;
	const XformStep *s = &t->xform[row];
	char w[160], a[32], b[32], c[32], nx[32], ny[32], d[32];
	exercise_step_words(s, w, sizeof w);
	/* A step about a point keeps its factors, the matrices a student multiplies. */
	if (s->kind == XS_ROTATE_ABOUT || s->kind == XS_SCALE_ABOUT) {
		bool rot = s->kind == XS_ROTATE_ABOUT;
		const double *q = s->p + (rot ? 1 : 2);
		num(a, sizeof a, s->p[0]);
		num(b, sizeof b, s->p[1]);
		num(c, sizeof c, q[0]);
		num(d, sizeof d, q[1]);
		num(nx, sizeof nx, -q[0]);
		num(ny, sizeof ny, -q[1]);
		if (rot)
			snprintf(buf, len, "%s = T(%s, %s) R(%s) T(%s, %s)", w, c, d, a, nx, ny);
		else
			snprintf(buf, len, "%s = T(%s, %s) S(%s, %s) T(%s, %s)", w, c, d, a, b, nx, ny);
	} else {
		snprintf(buf, len, "%s", w);
	}
	return true;
}

bool exercise_row_given(ExerciseAlgo a, int table, int64_t row)
{
	/* Bezier's level 0, the control points; Koch's n = 0, the segment itself. */
	return table == 0 && row == 0 && (a == EXERCISE_BEZIER || a == EXERCISE_KOCH);
}

/* exercise_statement opens alike, on purpose (see there). */
void exercise_args(const ExerciseTask *t, const char *picture, char *buf, size_t len)
{
	char poly[128];
	polygon_text(t, "%d %d", " ", poly, sizeof poly);
	switch (t->algo) {
	case EXERCISE_CIRCLE:
	case EXERCISE_BRESENHAM_CIRCLE:
		snprintf(buf, len, "%d", t->r);
		break;
	case EXERCISE_COHEN_SUTHERLAND:
	case EXERCISE_LIANG_BARSKY:
		snprintf(buf, len, "%d %d %d %d %d %d %d %d", t->xmin, t->ymin, t->xmax, t->ymax, t->x0,
		         t->y0, t->x1, t->y1);
		break;
	case EXERCISE_SUTHERLAND_HODGMAN:
		snprintf(buf, len, "%d %d %d %d %s", t->xmin, t->ymin, t->xmax, t->ymax, poly);
		break;
	case EXERCISE_SCANLINE:
		snprintf(buf, len, "%s", poly);
		break;
	case EXERCISE_KOCH:
		snprintf(buf, len, "%d %d", t->depth, t->length);
		break;
	case EXERCISE_TRANSFORM: {
		char steps[256];
		xform_steps_text(t, "", " ", steps, sizeof steps);
		snprintf(buf, len, "%s %s", steps, poly);
		break;
	}
	case EXERCISE_PIPELINE: {
		/* The statement has the same shape, on purpose: OpenGL's calls there, --trace's words here. */
		char mv[128], z[32] = "", proj[96];
		const int *p = t->proj;
		mv_text(t, false, mv, sizeof mv);
		if (t->frustum) {
			snprintf(z, sizeof z, " translate-z %d", t->eye_z);
			snprintf(proj, sizeof proj, "frustum %d %d %d %d %d %d", p[0], p[1], p[2], p[3], p[4], p[5]);
		} else {
			snprintf(proj, sizeof proj, "ortho %d %d %d %d", p[0], p[1], p[2], p[3]);
		}
		size_t used = (size_t)snprintf(buf, len, "%s%s%s%s %s viewport %d %d %d %d --",
		                               imm_prim_name((ImmPrim)t->prim), t->nmv ? " " : "", mv, z,
		                               proj, t->vp[0], t->vp[1], t->vp[2], t->vp[3]);
		for (int i = 0; i < t->npoly && used < len; i++)
			used += (size_t)snprintf(buf + used, len - used, " %d %d %06X", t->px[i], t->py[i],
			                         (unsigned)pipe_colors[i]);
		break;
	}
	case EXERCISE_BEZIER: {
		size_t used = (size_t)snprintf(buf, len, "%g", t->t100 / 100.0);
		for (int i = 0; i < t->nctrl && used < len; i++)
			used += (size_t)snprintf(buf + used, len - used, " %d %d", t->cx[i], t->cy[i]);
		break;
	}
	case EXERCISE_FLOOD_FILL:
	case EXERCISE_BOUNDARY_FILL:
	case EXERCISE_SPAN_FLOOD_FILL:
		/* --trace's defaults left out: the order manual-flood (the span fill takes none). */
		snprintf(buf, len, "%s%s%s %d %d%s %d",
		         t->order == FILL_ORDER_FLOOD ? "" : fill_orders[t->order].word,
		         t->order == FILL_ORDER_FLOOD ? "" : " ", picture, t->x0, t->y0,
		         t->algo == EXERCISE_BOUNDARY_FILL ? " 000000" : "", t->conn);
		break;
	default:
		snprintf(buf, len, "%d %d %d %d", t->x0, t->y0, t->x1, t->y1);
		break;
	}
}

/* Opens as exercise_args does, on purpose: the same task in words for the
 * student rather than as --trace's arguments, each case's words in one switch. */
void exercise_statement(const ExerciseTask *t, char *buf, size_t len)
{
	char poly[160];
	polygon_text(t, "(%d, %d)", ", ", poly, sizeof poly);
	switch (t->algo) {
	/* Each walk's start and row 0 said as the key has them: a student who
	 * traces literally from the first endpoint given fills the key's rows. */
	case EXERCISE_BRESENHAM: {
		BresenhamTrace b;
		bresenham_trace_init(&b, t->x0, t->y0, t->x1, t->y1);
		Point s = bresenham_trace_start(&b);
		snprintf(buf, len, "Trace the Bresenham line from (%d, %d) to (%d, %d).  cglab's "
		         "Bresenham walks from the end with the smaller %s: from (%d, %d); row 0 is "
		         "the first pixel after it.", t->x0, t->y0, t->x1, t->y1, b.xmajor ? "x" : "y",
		         s.x, s.y);
		break;
	}
	case EXERCISE_DDA:
		snprintf(buf, len, "Trace the DDA line from (%d, %d) to (%d, %d).  cglab's DDA walks "
		         "as given: from (%d, %d); row 0 is that pixel itself.", t->x0, t->y0, t->x1,
		         t->y1, t->x0, t->y0);
		break;
	case EXERCISE_CIRCLE:
	case EXERCISE_BRESENHAM_CIRCLE:
		snprintf(buf, len, "Trace the %s circle of radius %d centred at the origin, "
		         "first octant: it walks from (0, %d); row 0 is the first point after it.",
		         t->algo == EXERCISE_CIRCLE ? "midpoint" : "Bresenham", t->r, t->r);
		break;
	case EXERCISE_COHEN_SUTHERLAND:
	case EXERCISE_LIANG_BARSKY:
		snprintf(buf, len, "Clip the line from (%d, %d) to (%d, %d) to the window "
		         "x %d..%d, y %d..%d by %s.", t->x0, t->y0, t->x1, t->y1, t->xmin, t->xmax,
		         t->ymin, t->ymax,
		         t->algo == EXERCISE_LIANG_BARSKY ? "Liang-Barsky" : "Cohen-Sutherland");
		break;
	case EXERCISE_SUTHERLAND_HODGMAN:
		snprintf(buf, len, "Clip the polygon %s to the window x %d..%d, y %d..%d by "
		         "Sutherland-Hodgman.", poly, t->xmin, t->xmax, t->ymin, t->ymax);
		break;
	case EXERCISE_SCANLINE:
		snprintf(buf, len, "Fill the polygon %s by the scan-line algorithm (even-odd rule).",
		         poly);
		break;
	case EXERCISE_BEZIER: {
		char ctrl[160];
		size_t used = 0;
		ctrl[0] = 0;
		for (int i = 0; i < t->nctrl && used < sizeof ctrl; i++)
			used += (size_t)snprintf(ctrl + used, sizeof ctrl - used, "%s(%d, %d)", i ? ", " : "",
			                         t->cx[i], t->cy[i]);
		snprintf(buf, len, "Find the point at t = %g of the Bezier curve with the control "
		         "points %s by de Casteljau's construction: each level's points.",
		         t->t100 / 100.0, ctrl);
		break;
	}
	case EXERCISE_TRANSFORM: {
		char steps[512];
		xform_steps_words(t, steps, sizeof steps);
		snprintf(buf, len, "Transform the polygon %s by %s: each step's matrix and the product "
		         "so far, then the vertices after all the steps.", poly, steps);
		break;
	}
	case EXERCISE_PIPELINE: {
		char mv[160], z[64] = "", proj[96];
		const int *p = t->proj;
		mv_text(t, true, mv, sizeof mv);
		if (t->frustum) {
			snprintf(z, sizeof z, ", the plane z = 0 moved to z = %d", t->eye_z);
			snprintf(proj, sizeof proj, "glFrustum(%d, %d, %d, %d, %d, %d)", p[0], p[1], p[2], p[3],
			         p[4], p[5]);
		} else {
			snprintf(proj, sizeof proj, "glOrtho(%d, %d, %d, %d, -1, 1)", p[0], p[1], p[2], p[3]);
		}
		snprintf(buf, len, "Take the %s %s through the pipeline: modelview %s%s%s, %s, "
		         "glViewport(%d, %d, %d, %d).  Each vertex's eye and clip coordinates; then, after "
		         "assembly, each vertex's clip, NDC and window coordinates and its fragment.",
		         imm_prim_name((ImmPrim)t->prim), poly, t->nmv ? mv : "the identity",
		         t->nmv > 1 ? " (the last acts first)" : "", z, proj, t->vp[0], t->vp[1], t->vp[2],
		         t->vp[3]);
		break;
	}
	case EXERCISE_FLOOD_FILL:
	case EXERCISE_BOUNDARY_FILL: {
		const FillOrderInfo *o = &fill_orders[t->order];
		bool eight = t->conn == 8, boundary = t->algo == EXERCISE_BOUNDARY_FILL;
		/* The order said plainly, as the recursion makes its calls (fill_order.h). */
		snprintf(buf, len, "%s from the seed (%d, %d), ringed, %d-connected, by recursion in "
		         "the manual's %s%s: fill(x, y) sets the pixel, then calls itself on its "
		         "neighbours %s%s%s, in that order (y down, as on the grid).%s  Each pixel "
		         "set in order, the stack's depth and frames, top first (after four, \"+N more\").",
		         boundary ? "Boundary-fill the region inside the black boundary"
		                  : "Flood-fill the white region",
		         t->x0, t->y0, t->conn, eight ? o->order8 : o->source4, eight ? "" : " order", o->names4,
		         eight ? ", " : "", eight ? o->names8 : "",
		         !has_island(t) ? "" : boundary ? "  The blue pixel is no boundary."
		                                        : "  The blue pixel is not white.");
		break;
	}
	case EXERCISE_SPAN_FLOOD_FILL:
		snprintf(buf, len, "Span-fill the white region from the seed (%d, %d), ringed, "
		         "%d-connected: each segment pushed and popped and each run filled, in order; "
		         "after a fill the spans pushed are line y + dir over the run%s, then the leaks "
		         "past the parent on line y - dir.%s", t->x0, t->y0, t->conn,
		         t->conn == 8 ? " and a pixel each side" : "",
		         has_island(t) ? "  The blue pixel is not white." : "");
		break;
	default: /* EXERCISE_KOCH */
		snprintf(buf, len, "Trace the Koch curve on a segment of length %d to depth %d.",
		         t->length, t->depth);
		break;
	}
}

Trace *exercise_key(const ExerciseTask *t)
{
	switch (t->algo) {
	case EXERCISE_BRESENHAM:
		return trace_bresenham(t->x0, t->y0, t->x1, t->y1);
	case EXERCISE_DDA:
		return trace_dda(t->x0, t->y0, t->x1, t->y1);
	case EXERCISE_CIRCLE:
		return trace_circle(t->r);
	case EXERCISE_BRESENHAM_CIRCLE:
		return trace_circle_bresenham(t->r);
	case EXERCISE_COHEN_SUTHERLAND:
		return trace_cohen_sutherland(window(t), (PointF){t->x0, t->y0}, (PointF){t->x1, t->y1});
	case EXERCISE_LIANG_BARSKY:
		return trace_liang_barsky(window(t), (PointF){t->x0, t->y0}, (PointF){t->x1, t->y1});
	case EXERCISE_SUTHERLAND_HODGMAN: {
		PointF p[EXERCISE_MAX_POLY];
		for (int i = 0; i < t->npoly; i++)
			p[i] = (PointF){t->px[i], t->py[i]};
		return trace_sutherland_hodgman(window(t), p, (size_t)t->npoly);
	}
	case EXERCISE_SCANLINE: {
		Point p[EXERCISE_MAX_POLY];
		for (int i = 0; i < t->npoly; i++)
			p[i] = (Point){t->px[i], t->py[i]};
		return trace_scanline(p, (size_t)t->npoly, POLY_EVEN_ODD);
	}
	case EXERCISE_BEZIER: {
		PointF p[EXERCISE_MAX_CTRL];
		for (int i = 0; i < t->nctrl; i++)
			p[i] = (PointF){t->cx[i], t->cy[i]};
		Trace *levels = trace_bezier(t->t100 / 100.0, p, (size_t)t->nctrl);
		if (levels) { /* the levels only: the Bernstein table is no question */
			trace_free(levels->next);
			levels->next = NULL;
		}
		return levels;
	}
	case EXERCISE_TRANSFORM: {
		PointF p[EXERCISE_MAX_POLY];
		for (int i = 0; i < t->npoly; i++)
			p[i] = (PointF){t->px[i], t->py[i]};
		return trace_transform(t->xform, (size_t)t->nxform, p, (size_t)t->npoly);
	}
	case EXERCISE_PIPELINE: {
		PipeState st;
		double xy[EXERCISE_MAX_POLY][2];
		exercise_pipe_state(t, &st);
		for (int i = 0; i < t->npoly; i++) {
			xy[i][0] = t->px[i];
			xy[i][1] = t->py[i];
		}
		Trace *in = trace_pipeline(&st, (ImmPrim)t->prim, (const double(*)[2])xy, pipe_colors,
		                           (size_t)t->npoly);
		if (in && in->next) { /* the vertices' two tables: the fragments are no question */
			trace_free(in->next->next);
			in->next->next = NULL;
		}
		return in;
	}
	case EXERCISE_FLOOD_FILL:
	case EXERCISE_BOUNDARY_FILL:
	case EXERCISE_SPAN_FLOOD_FILL: {
		Canvas c;
		if (!exercise_picture(t, &c))
			return NULL;
		bool boundary = t->algo == EXERCISE_BOUNDARY_FILL;
		Connectivity conn = t->conn == 8 ? FILL_8 : FILL_4;
		/* A task's region has at most 20 pixels: a candidate is cut short past that. */
		Trace *key = t->algo == EXERCISE_SPAN_FLOOD_FILL
		                     ? trace_span_fill(&c, t->x0, t->y0, EXERCISE_FILL_COLOR, false, 0, conn)
		                     : trace_seed_fill(&c, t->x0, t->y0, EXERCISE_FILL_COLOR, boundary,
		                                       EXERCISE_OUTLINE, conn, (FillOrder)t->order,
		                                       EXERCISE_MAX_ROWS + 1);
		canvas_free(&c);
		return key;
	}
	default: /* EXERCISE_KOCH */
		return trace_koch(t->depth, t->length);
	}
}

bool exercise_picture(const ExerciseTask *t, Canvas *out)
{
	static const uint32_t colour[] = {
		[PIC_BACKGROUND] = EXERCISE_BACKGROUND,
		[PIC_OUTLINE] = EXERCISE_OUTLINE,
		[PIC_ISLAND] = EXERCISE_ISLAND,
	};
	if (!canvas_new(out, EXERCISE_PIC_W, EXERCISE_PIC_H))
		return false;
	for (int y = 0; y < EXERCISE_PIC_H; y++)
		for (int x = 0; x < EXERCISE_PIC_W; x++)
			canvas_put(out, x, y, colour[t->pic[y][x]]);
	return true;
}
