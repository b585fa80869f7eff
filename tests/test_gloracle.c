/*
 * The Primitives lab's rasterizer against Mesa's software OpenGL: the same
 * calls (glOrtho, a modelview, glViewport, glBegin/glEnd of each primitive
 * type, flat and smooth) drawn by OSMesa into an RGBA byte buffer and by
 * cglab's pipeline (pipeline.h), compared pixel for pixel on random cases.
 *
 * What is compared, and what is not:
 *   - Ties are the implementation's (the specification says so): a pixel
 *     centre on an edge, a point on a pixel boundary, a line passing midway
 *     between two centres.  Mesa's llvmpipe snaps window coordinates to
 *     1/256 of a pixel (an error of at most 1/512 in each coordinate) and
 *     transforms in float (below 2^-14 here, coordinates under 2^7), so its
 *     vertices are within 1/256 of cglab's exact ones, and a primitive's
 *     boundary moves by at most that.  So a pixel whose centre lies within
 *     TIE = 1/64 (four times the bound) of a boundary of the primitive is
 *     not compared (edges of every triangle Mesa may split a piece into
 *     included); points are drawn only where they lie at least TIE from the
 *     boundaries that decide their square, and a line's fragment is not
 *     compared where any of the diamond-exit rule's decisions is within TIE
 *     of its threshold, nor where an end is within TIE of its column's
 *     centre (Mesa's own threshold, tie_segment).  Everything else must be
 *     equal.  A fixed case (regression_cases) comes before the random ones,
 *     which are drawn one random number a statement, so that every compiler
 *     draws the same.
 *   - Flat colours must be equal.  A smooth colour is cglab's exact
 *     interpolation rounded once; Mesa evaluates the same plane equations
 *     in float: for triangles at least MIN_ALT pixels high (so a colour
 *     changes by at most 255/MIN_ALT per pixel) and coordinates under 2^7,
 *     the terms are under 2^12 units of 1/255 and their float error under
 *     2^-11 units, so Mesa's 8-bit value lies within 1/2 + 1/32 of cglab's
 *     exact real value (COLOR_TOL), a 16-fold margin; and it is checked.
 *     Smooth lines: Mesa's parameter along a line is not the spec's, and
 *     the difference is derived and added (line_difference).
 *   - Smooth quads and polygons are drawn unclipped: Mesa clips the
 *     triangles it splits them into, cglab the whole piece, and a quad's
 *     colour is no plane (both are allowed).  Every other case clips.
 * Skipped (exit 77) when OSMesa cannot make a context.
 */

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/pipeline.h"

enum { W = 61, H = 47, MAXV = 12 };

static const double PI = 3.14159265358979323846;
static const double TIE = 1.0 / 64, COLOR_TOL = 0.5 + 1.0 / 32, MIN_ALT = 2;

static uint64_t rng = 0x9e3779b97f4a7c15u;

static double uniform(double lo, double hi)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

static int pick(int n) { return (int)uniform(0, n) % n; }

/* One case: the state and the vertices, as both renderers take them. */
typedef struct {
	PipeState s;
	ImmPrim prim;
	size_t n;
	double xy[MAXV][2];
	uint32_t colors[MAXV];
	const char *what;
} Case;

static unsigned char mesa[W * H * 4];

/* A pixel compared (CARE) or a tie (NO_CARE); and cglab's exact colour of it. */
static bool care[W * H];
static double exact[W * H][3];
static uint32_t ours[W * H];
static bool ours_set[W * H];
static double line_tol[W * H][3];

static void mesa_draw(const Case *c)
{
	const double(*m)[3] = c->s.modelview.m;
	GLdouble mv[16] = {m[0][0], m[1][0], 0, m[2][0], m[0][1], m[1][1], 0, m[2][1],
	                   0,       0,       1, 0,       m[0][2], m[1][2], 0, m[2][2]};
	glClearColor(0, 0, 0, 0);
	glClear(GL_COLOR_BUFFER_BIT);
	glViewport(c->s.vx, c->s.vy, c->s.vw, c->s.vh);
	/* cglab keeps fragments within the viewport: the scissor does that in GL. */
	glEnable(GL_SCISSOR_TEST);
	glScissor(c->s.vx, c->s.vy, c->s.vw, c->s.vh);
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glOrtho(c->s.left, c->s.right, c->s.bottom, c->s.top, -1, 1);
	glMatrixMode(GL_MODELVIEW);
	glLoadMatrixd(mv);
	glShadeModel(c->s.raster.shade == RASTER_SMOOTH ? GL_SMOOTH : GL_FLAT);
	glPointSize((GLfloat)c->s.raster.point_size);
	static const GLenum modes[IMM_PRIM_COUNT] = {
		GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
		GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
	glBegin(modes[c->prim]);
	for (size_t i = 0; i < c->n; i++) {
		glColor3ub((GLubyte)(c->colors[i] >> 16), (GLubyte)(c->colors[i] >> 8),
		           (GLubyte)c->colors[i]);
		glVertex2d(c->xy[i][0], c->xy[i][1]);
	}
	glEnd();
	glFinish();
}

static void window_of(const Case *c, size_t i, double *x, double *y)
{
	PipeVertex v = pipe_vertex(&c->s, c->xy[i][0], c->xy[i][1], 0);
	double ndc[3], win[2];
	pipe_window(&c->s, &v, ndc, win);
	*x = win[0];
	*y = win[1];
}

/* Distance from (px, py) to the segment a-b. */
static double seg_dist(double px, double py, double ax, double ay, double bx, double by)
{
	double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
	double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
	t = t < 0 ? 0 : t > 1 ? 1 : t;
	return hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/* No pixel near the segment between vertices a and b is compared. */
static void tie_edge(const Case *c, size_t a, size_t b)
{
	double ax, ay, bx, by;
	window_of(c, a, &ax, &ay);
	window_of(c, b, &bx, &by);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			if (seg_dist(x + 0.5, y + 0.5, ax, ay, bx, by) < TIE)
				care[y * W + x] = false;
}

/* A filled piece as its vertex numbers: imm_assemble's idx, or 0 .. n - 1 for the whole list. */
typedef struct {
	size_t n;
	size_t v[MAXV];
} Piece;

/* case_pieces cuts the case's vertices into out's pieces (MAXV * 2 of room), returning how many. */
static size_t case_pieces(const Case *c, Piece *out)
{
	ImmPiece pieces[MAXV * 2];
	size_t np = imm_assemble(c->prim, c->n, pieces, MAXV * 2);
	for (size_t k = 0; k < np; k++) {
		out[k].n = pieces[k].count ? pieces[k].count : c->n;
		for (size_t i = 0; i < out[k].n; i++)
			out[k].v[i] = pieces[k].count ? pieces[k].idx[i] : i;
	}
	return np;
}

/*
 * each_pair calls visit(c, p, i, j) for every pair of positions i < j in
 * every filled piece p of c; it stops at the first visit that returns
 * false, and returns whether none did.
 */
static bool each_pair(const Case *c, bool (*visit)(const Case *, const Piece *, size_t, size_t))
{
	Piece pieces[MAXV * 2];
	size_t np = case_pieces(c, pieces);
	for (const Piece *p = pieces; p < pieces + np; p++)
		for (size_t i = 0; i < p->n; i++)
			for (size_t j = i + 1; j < p->n; j++)
				if (!visit(c, p, i, j))
					return false;
	return true;
}

static bool tie_pair(const Case *c, const Piece *p, size_t i, size_t j)
{
	tie_edge(c, p->v[i], p->v[j]);
	return true;
}

/* Filled primitives: every edge (and diagonal) of every piece is a possible tie. */
static void tie_area(const Case *c)
{
	each_pair(c, tie_pair);
}

/*
 * Lines: in each column (row) a segment crosses, the fragment is decided by
 * where the line is at the column's centre (a tie when it is near the
 * boundary between two rows) and, at the two ends, by whether the segment
 * reaches the diamond |x - x_f| + |y - y_f| < 1/2 and whether its end is in
 * one.  Columns near those thresholds are not compared.
 *
 * And one threshold that is Mesa's, not the rule's: an end's column whose
 * centre is within TIE of the end along the major axis.  llvmpipe decides
 * whether to draw an end's column from the end's unsnapped coordinate
 * against the centre, then draws a parallelogram from the coordinate
 * snapped to 1/256, so an end in (u_c, u_c + 1/512) of a segment running
 * toward -u gets the other answer: a segment ending there lights the
 * fragment whose diamond holds its end, one starting there leaves out the
 * fragment it leaves (measured: x_b = 22.5 + 0.0013 lit, + 0 and + 0.002
 * not; rows the same).  OpenGL 1.x (3.4.1) allows it: a line algorithm may
 * differ from the diamond-exit rule by one fragment at its ends.
 */
static void tie_segment(const Case *c, size_t a, size_t b)
{
	double ax, ay, bx, by;
	window_of(c, a, &ax, &ay);
	window_of(c, b, &bx, &by);
	bool xmajor = fabs(bx - ax) >= fabs(by - ay);
	double ua = xmajor ? ax : ay, va = xmajor ? ay : ax, ub = xmajor ? bx : by, vb = xmajor ? by : bx;
	if (ua == ub)
		return;
	double m = (vb - va) / (ub - ua);
	for (int i = (int)floor(fmin(ua, ub)) - 1; i <= (int)floor(fmax(ua, ub)) + 1; i++) {
		double uc = i + 0.5, vs = va + (uc - ua) * m, f = vs - floor(vs);
		bool tie = f < TIE || f > 1 - TIE;
		/* Near an end: the diamond's reach along the line, and the end's distance to centres. */
		double near_end = fmin(fabs(uc - ua), fabs(uc - ub));
		if (near_end < TIE)
			tie = true;
		if (near_end < 1.5) {
			for (int j = (int)floor(vs) - 1; j <= (int)floor(vs) + 1; j++) {
				double vc = j + 0.5, d = vs - vc;
				double reach_hi = fmin((0.5 - d) / (1 + m), m < 1 ? (0.5 + d) / (1 - m) : 1e9);
				double reach_lo = fmin(m < 1 ? (0.5 - d) / (1 - m) : 1e9, (0.5 + d) / (1 + m));
				if (fabs(d) < 0.5 &&
				    (fabs(fmin(ua, ub) - (uc + reach_hi)) < 2 * TIE ||
				     fabs(fmax(ua, ub) - (uc - reach_lo)) < 2 * TIE))
					tie = true;
				if (fabs(fabs(ub - uc) + fabs(vb - vc) - 0.5) < 2 * TIE)
					tie = true;
			}
		}
		if (!tie)
			continue;
		for (int j = (int)floor(vs) - 2; j <= (int)floor(vs) + 2; j++) {
			int x = xmajor ? i : j, y = xmajor ? j : i;
			if (x >= 0 && x < W && y >= 0 && y < H)
				care[y * W + x] = false;
		}
	}
}

static void tie_lines(const Case *c)
{
	ImmPiece pieces[MAXV * 2];
	size_t np = imm_assemble(c->prim, c->n, pieces, MAXV * 2);
	for (size_t k = 0; k < np; k++)
		tie_segment(c, pieces[k].idx[0], pieces[k].idx[1]);
}

/*
 * Mesa interpolates a line's colours by the fraction of the major axis
 * covered, t' = (u_r - u_a) / du, where the specification (3.4.1) projects
 * the fragment centre onto the segment, t = (p_r - p_a).(p_b - p_a) / L^2,
 * as cglab does.  Writing v* for the line's minor coordinate at the
 * centre's u_r: t = t' + (v_r - v*) dv / L^2, so the two colours differ by
 * |v_r - v*| |dv| / L^2 |c_b - c_a| (the vertices' w being 1): that is added
 * to the fragment's tolerance, per component.
 */
static void line_difference(const PipeRun *r, const PipeFrag *f, double tol[3])
{
	const PipeOut *a = NULL;
	for (size_t i = 0; i + 1 < r->nout && !a; i++)
		if (r->out[i].piece == f->piece)
			a = &r->out[i];
	if (!a)
		return;
	const PipeOut *b = a + 1;
	double dx = b->win[0] - a->win[0], dy = b->win[1] - a->win[1], l2 = dx * dx + dy * dy;
	bool xmajor = fabs(dx) >= fabs(dy);
	double du = xmajor ? dx : dy, dv = xmajor ? dy : dx;
	double ur = (xmajor ? f->x : f->y) + 0.5, vr = (xmajor ? f->y : f->x) + 0.5;
	double ua = xmajor ? a->win[0] : a->win[1], va = xmajor ? a->win[1] : a->win[0];
	double vs = va + (ur - ua) * dv / du, dt = fabs(vr - vs) * fabs(dv) / l2;
	for (int k = 0; k < 3; k++)
		tol[k] = dt * fabs(b->v.color[k] - a->v.color[k]);
}

static void cglab_draw(const Case *c)
{
	memset(ours_set, 0, sizeof ours_set);
	PipeRun r;
	if (!pipe_run(&c->s, c->prim, (const double(*)[2])c->xy, c->colors, c->n, &r)) {
		fprintf(stderr, "out of memory\n");
		exit(99);
	}
	for (size_t i = 0; i < r.nfrag; i++) {
		const PipeFrag *f = &r.frags[i];
		if (f->x < 0 || f->x >= W || f->y < 0 || f->y >= H) {
			fprintf(stderr, "%s: fragment (%d, %d) outside the window\n", c->what, f->x, f->y);
			exit(1);
		}
		size_t at = (size_t)f->y * W + (size_t)f->x;
		ours[at] = f->color;
		ours_set[at] = true;
		memcpy(exact[at], f->rgb, sizeof exact[at]);
		memset(line_tol[at], 0, sizeof line_tol[at]);
		if (c->prim <= IMM_LINE_LOOP)
			line_difference(&r, f, line_tol[at]);
	}
	pipe_run_free(&r);
}

static void dump(const Case *c)
{
	fprintf(stderr, "  %s, %s, point size %d, viewport (%d, %d, %d, %d), glOrtho(%.17g, %.17g, "
	        "%.17g, %.17g), modelview [%.17g %.17g %.17g; %.17g %.17g %.17g], vertices:\n",
	        imm_prim_name(c->prim), c->s.raster.shade == RASTER_SMOOTH ? "smooth" : "flat",
	        c->s.raster.point_size, c->s.vx, c->s.vy, c->s.vw, c->s.vh, c->s.left, c->s.right,
	        c->s.bottom, c->s.top, c->s.modelview.m[0][0], c->s.modelview.m[0][1],
	        c->s.modelview.m[0][2], c->s.modelview.m[1][0], c->s.modelview.m[1][1],
	        c->s.modelview.m[1][2]);
	for (size_t i = 0; i < c->n; i++) {
		double x, y;
		window_of(c, i, &x, &y);
		fprintf(stderr, "    %.17g %.17g %06X  (window %.9g, %.9g)\n", c->xy[i][0], c->xy[i][1],
		        (unsigned)c->colors[i], x, y);
	}
}

typedef struct {
	long cases, compared, skipped, off_by_one;
} Tally;

/* Compares one case; false (with the first difference reported) when they differ. */
static bool compare(const Case *c, Tally *t)
{
	for (size_t i = 0; i < (size_t)W * H; i++)
		care[i] = true;
	if (c->prim == IMM_POINTS)
		; /* the generator keeps points clear of ties */
	else if (c->prim <= IMM_LINE_LOOP)
		tie_lines(c);
	else
		tie_area(c);
	mesa_draw(c);
	cglab_draw(c);
	bool smooth = c->s.raster.shade == RASTER_SMOOTH;
	t->cases++;
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			size_t at = (size_t)y * W + (size_t)x;
			if (!care[at]) {
				t->skipped++;
				continue;
			}
			t->compared++;
			const unsigned char *p = &mesa[at * 4];
			uint32_t theirs = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
			uint32_t mine = ours_set[at] ? ours[at] : 0;
			bool lit_m = theirs != 0, lit_o = ours_set[at] && mine != 0;
			bool ok = theirs == mine;
			if (!ok && smooth && ours_set[at] && lit_m) {
				/* Mesa's component within COLOR_TOL of the exact interpolation. */
				ok = true;
				for (int k = 0; k < 3; k++)
					ok = ok && fabs(p[k] - fmin(fmax(exact[at][k], 0), 255)) <=
					                COLOR_TOL + line_tol[at][k];
				t->off_by_one += ok;
			}
			if (!ok) {
				fprintf(stderr, "%s: pixel (%d, %d) (GL's frame) is %06X (%s) in Mesa, %06X (%s) "
				        "in cglab", c->what, x, y, (unsigned)theirs, lit_m ? "lit" : "unlit",
				        (unsigned)mine, lit_o ? "lit" : "unlit");
				if (ours_set[at])
					fprintf(stderr, ", exact (%.4f, %.4f, %.4f)", exact[at][0], exact[at][1],
					        exact[at][2]);
				fprintf(stderr, "\n");
				dump(c);
				return false;
			}
		}
	return true;
}

/* A random colour none of whose components is 0, so that every lit pixel shows. */
static uint32_t color(void)
{
	uint32_t c = 0;
	for (int k = 0; k < 3; k++)
		c = c << 8 | (uint32_t)(1 + pick(255));
	return c;
}

/* A random state: a viewport within the window, glOrtho, a modelview of rotate, scale, translate. */
static void random_state(Case *c, RasterShade shade)
{
	int vw = 24 + pick(W - 24), vh = 24 + pick(H - 24);
	pipe_state_init(&c->s, vw, vh);
	c->s.vx = pick(W - vw + 1);
	c->s.vy = pick(H - vh + 1);
	c->s.left = uniform(-3, 0);
	c->s.right = c->s.left + uniform(1, 4);
	c->s.bottom = uniform(-3, 0);
	c->s.top = c->s.bottom + uniform(1, 4);
	if (pick(2))
		c->s.top = 2 * c->s.bottom - c->s.top; /* y flipped, as glOrtho(0, w, h, 0) */
	/* One draw a statement: the order of a call's arguments is the compiler's. */
	double sy = uniform(0.5, 1.5), sx = uniform(0.5, 1.5), angle = uniform(0, 360);
	double ty = uniform(-0.5, 0.5), tx = uniform(-0.5, 0.5);
	c->s.modelview = xf_mul(xf_translate(tx, ty), xf_mul(xf_rotate(angle), xf_scale(sx, sy)));
	c->s.raster.shade = shade;
}

/* A point of object space whose window position is (wx, wy): the inverse of the case's map. */
static void object_at(const Case *c, double wx, double wy, double out[2])
{
	double nx = (wx - c->s.vx) * 2 / c->s.vw - 1, ny = (wy - c->s.vy) * 2 / c->s.vh - 1;
	double ex = c->s.left + (nx + 1) * (c->s.right - c->s.left) / 2;
	double ey = c->s.bottom + (ny + 1) * (c->s.top - c->s.bottom) / 2;
	const double(*m)[3] = c->s.modelview.m;
	double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
	ex -= m[0][2];
	ey -= m[1][2];
	out[0] = (m[1][1] * ex - m[0][1] * ey) / det;
	out[1] = (m[0][0] * ey - m[1][0] * ex) / det;
}

/* A vertex at a random window position: inside the viewport, or (clip) up to a third beyond it. */
static void vertex(Case *c, size_t i, bool clip)
{
	double mx = clip ? c->s.vw / 3.0 : 1, my = clip ? c->s.vh / 3.0 : 1;
	double wy = uniform(c->s.vy - my + 1, c->s.vy + c->s.vh + my - 1);
	double wx = uniform(c->s.vx - mx + 1, c->s.vx + c->s.vw + mx - 1);
	object_at(c, wx, wy, c->xy[i]);
	c->colors[i] = color();
}

/* The smallest altitude of triangle a, b, d in window coordinates. */
static double altitude(const Case *c, size_t a, size_t b, size_t d)
{
	double p[3][2];
	size_t v[3] = {a, b, d};
	for (int i = 0; i < 3; i++)
		window_of(c, v[i], &p[i][0], &p[i][1]);
	double area2 = fabs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
	                    (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
	double longest = 0;
	for (int i = 0; i < 3; i++)
		longest = fmax(longest, hypot(p[(i + 1) % 3][0] - p[i][0], p[(i + 1) % 3][1] - p[i][1]));
	return longest > 0 ? area2 / longest : 0;
}

/* Whether each triangle of p with positions i < j as two corners is at least MIN_ALT high. */
static bool stout_pair(const Case *c, const Piece *p, size_t i, size_t j)
{
	for (size_t l = j + 1; l < p->n; l++)
		if (altitude(c, p->v[i], p->v[j], p->v[l]) < MIN_ALT)
			return false;
	return true;
}

/* Whether every triangle Mesa may split the case's pieces into is at least MIN_ALT high. */
static bool stout(const Case *c)
{
	return each_pair(c, stout_pair);
}

/* A convex polygon of n vertices about a random centre: for quads and GL_POLYGON. */
static void convex(Case *c, size_t n, bool clip)
{
	double cx = c->s.vx + uniform(0.3, 0.7) * c->s.vw, cy = c->s.vy + uniform(0.3, 0.7) * c->s.vh;
	double r = fmin(c->s.vw, c->s.vh) * (clip ? uniform(0.4, 0.9) : uniform(0.15, 0.3));
	double a0 = uniform(0, 2 * PI), step = 2 * PI / (double)n;
	for (size_t i = 0; i < n; i++) {
		double a = a0 + step * ((double)i + uniform(-0.3, 0.3));
		object_at(c, cx + r * cos(a), cy + r * sin(a), c->xy[i]);
		c->colors[i] = color();
	}
}

/* Points, clear of ties: each coordinate at least TIE from the boundaries its size is decided by. */
static void make_points(Case *c, int size)
{
	c->prim = IMM_POINTS;
	c->n = 6;
	c->s.raster.point_size = size;
	for (size_t i = 0; i < c->n; i++) {
		double x, y, fx, fy;
		do {
			vertex(c, i, true);
			window_of(c, i, &x, &y);
			double off = size % 2 ? 0 : 0.5;
			fx = x + off - floor(x + off);
			fy = y + off - floor(y + off);
		} while (fx < TIE || fx > 1 - TIE || fy < TIE || fy > 1 - TIE);
	}
}

static void make_case(Case *c, ImmPrim prim, RasterShade shade)
{
	random_state(c, shade);
	c->prim = prim;
	bool planar = prim <= IMM_TRIANGLE_FAN || shade == RASTER_FLAT;
	do {
		if (prim == IMM_QUADS || prim == IMM_POLYGON || prim == IMM_QUAD_STRIP) {
			c->n = prim == IMM_POLYGON ? 5 + (size_t)pick(4) : prim == IMM_QUADS ? 4 : 4;
			convex(c, c->n, planar);
			if (prim == IMM_QUAD_STRIP) { /* the convex quad as a strip: 0, 1, 3, 2 */
				double t[2];
				memcpy(t, c->xy[2], sizeof t);
				memcpy(c->xy[2], c->xy[3], sizeof t);
				memcpy(c->xy[3], t, sizeof t);
			}
		} else {
			c->n = prim <= IMM_LINE_LOOP ? 2 + (size_t)pick(5) : 3 + (size_t)pick(5);
			if (prim == IMM_LINES || prim == IMM_TRIANGLES)
				c->n = prim == IMM_LINES ? 2 * (1 + (size_t)pick(3)) : 3 * (1 + (size_t)pick(2));
			for (size_t i = 0; i < c->n; i++)
				vertex(c, i, true);
		}
	} while (prim >= IMM_TRIANGLES && shade == RASTER_SMOOTH && !stout(c));
}

/*
 * A case drawn once, not at random: the one that found Mesa's threshold at
 * an end's column centre (tie_segment): a smooth GL_LINES whose second
 * segment runs leftward into the viewport and ends at window (22.5013,
 * 42.1482), 0.0013 right of column 22's centre.  Mesa lights fragment
 * (22, 42), whose diamond holds the end; the diamond-exit rule leaves it
 * out, and so must cglab (checked from the end's window position, whatever
 * the comparison skips).
 */
static bool regression_cases(Tally *t)
{
	static const double xy[4][2] = {{4.938698449822601, 1.6149400360226296},
	                                {4.4965533879500308, 1.6420533451583255},
	                                {-2.248493669339422, 1.1803321014590686},
	                                {2.2328516615946836, 1.4514844118582082}};
	static const uint32_t colors[4] = {0xB36993, 0xD7C32B, 0x7E72C9, 0xEB720D};
	Case c = {.prim = IMM_LINES, .n = 4, .what = "GL_LINES smooth, an end by a column centre"};
	pipe_state_init(&c.s, 46, 39);
	c.s.vx = 10;
	c.s.vy = 5;
	c.s.left = -1.9773710467677323;
	c.s.right = 0.82723276223009878;
	c.s.bottom = -0.44485777164624274;
	c.s.top = -1.4757691066121934;
	c.s.modelview = (Mat3){{{-0.56783705327131273, -0.26850058273023114, 0.44244740566894736},
	                        {0.1190619185979052, -1.2805486548059646, 0.16602823573058234},
	                        {0, 0, 1}}};
	c.s.raster.shade = RASTER_SMOOTH;
	memcpy(c.xy, xy, sizeof xy);
	memcpy(c.colors, colors, sizeof colors);
	if (!compare(&c, t))
		return false;
	double bx, by;
	window_of(&c, 3, &bx, &by);
	int fx = (int)floor(bx), fy = (int)floor(by);
	bool in_diamond = fabs(bx - (fx + 0.5)) + fabs(by - (fy + 0.5)) < 0.5;
	if (!in_diamond || ours_set[fy * W + fx]) {
		fprintf(stderr, "%s: the end (%.9g, %.9g) %s the diamond of (%d, %d), which cglab %s\n",
		        c.what, bx, by, in_diamond ? "lies in" : "is no longer in", fx, fy,
		        ours_set[fy * W + fx] ? "lit" : "left out");
		return false;
	}
	return true;
}

/*
 * Under LeakSanitizer: Mesa keeps a few hundred bytes it allocates in
 * OSMesaMakeCurrent past OSMesaDestroyContext; those are Mesa's, not
 * cglab's, so they alone are not reported (LeakSanitizer asks for this
 * hook; other programs never call it).
 */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libOSMesa.so\n"; }

int main(void)
{
	/* llvmpipe draws on one thread: the tests share the machine. */
	setenv("LP_NUM_THREADS", "0", 0);
	OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
	if (!ctx || !OSMesaMakeCurrent(ctx, mesa, GL_UNSIGNED_BYTE, W, H)) {
		printf("SKIP: OSMesa could not make a %dx%d RGBA context\n", W, H);
		return 77;
	}
	printf("oracle: %s, %s\n", (const char *)glGetString(GL_RENDERER),
	       (const char *)glGetString(GL_VERSION));
	static const struct {
		ImmPrim prim;
		RasterShade shade;
		int cases;
		const char *what;
	} plan[] = {
		{IMM_POINTS, RASTER_FLAT, 500, "GL_POINTS"},
		{IMM_LINES, RASTER_FLAT, 600, "GL_LINES flat"},
		{IMM_LINES, RASTER_SMOOTH, 400, "GL_LINES smooth"},
		{IMM_LINE_STRIP, RASTER_FLAT, 300, "GL_LINE_STRIP flat"},
		{IMM_LINE_LOOP, RASTER_FLAT, 400, "GL_LINE_LOOP flat"},
		{IMM_LINE_LOOP, RASTER_SMOOTH, 300, "GL_LINE_LOOP smooth"},
		{IMM_TRIANGLES, RASTER_FLAT, 300, "GL_TRIANGLES flat"},
		{IMM_TRIANGLES, RASTER_SMOOTH, 200, "GL_TRIANGLES smooth"},
		{IMM_TRIANGLE_STRIP, RASTER_FLAT, 100, "GL_TRIANGLE_STRIP flat"},
		{IMM_TRIANGLE_STRIP, RASTER_SMOOTH, 100, "GL_TRIANGLE_STRIP smooth"},
		{IMM_TRIANGLE_FAN, RASTER_FLAT, 100, "GL_TRIANGLE_FAN flat"},
		{IMM_TRIANGLE_FAN, RASTER_SMOOTH, 100, "GL_TRIANGLE_FAN smooth"},
		{IMM_QUADS, RASTER_FLAT, 100, "GL_QUADS flat"},
		{IMM_QUADS, RASTER_SMOOTH, 100, "GL_QUADS smooth"},
		{IMM_QUAD_STRIP, RASTER_FLAT, 100, "GL_QUAD_STRIP flat"},
		{IMM_QUAD_STRIP, RASTER_SMOOTH, 100, "GL_QUAD_STRIP smooth"},
		{IMM_POLYGON, RASTER_FLAT, 100, "GL_POLYGON flat"},
		{IMM_POLYGON, RASTER_SMOOTH, 100, "GL_POLYGON smooth"},
	};
	Tally fixed = {0};
	bool ok = regression_cases(&fixed);
	printf("%-26s %4ld cases, %7ld pixels equal, %6ld ties not compared\n", "fixed", fixed.cases,
	       fixed.compared, fixed.skipped);
	for (size_t p = 0; p < sizeof plan / sizeof plan[0] && ok; p++) {
		Tally t = {0};
		for (int k = 0; k < plan[p].cases && ok; k++) {
			Case c;
			char what[64];
			snprintf(what, sizeof what, "%s case %d", plan[p].what, k + 1);
			c.what = what;
			if (plan[p].prim == IMM_POINTS) {
				random_state(&c, RASTER_FLAT);
				make_points(&c, 1 + k % 5);
			} else {
				make_case(&c, plan[p].prim, plan[p].shade);
			}
			ok = compare(&c, &t);
		}
		printf("%-26s %4ld cases, %7ld pixels equal, %6ld ties not compared, %5ld smooth "
		       "components 1 off within %.4f\n", plan[p].what, t.cases, t.compared, t.skipped,
		       t.off_by_one, COLOR_TOL);
	}
	OSMesaDestroyContext(ctx);
	return ok ? 0 : 1;
}
