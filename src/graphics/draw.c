/*
 * The drawing calls, each on the core's rasterizers: the midpoint circle,
 * the scan-line polygon fill, the boundary fill, and the midpoint ellipse
 * of ellipse.c (lines are lines.c's).  Coordinates are relative to the
 * viewport and turned into screen coordinates first (gfx_x, gfx_y); any
 * size is safe: the core clips to the viewport or the screen.
 */

#include <limits.h>
#include <math.h>
#include <stdlib.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "graphics/ellipse.h"
#include "graphics/gfx.h"
#include "graphics/graphics.h"

/* The box [x - a, x + a] x [y - b, y + b] (a, b >= 0), saturated to int. */
Rect gfx_box_around(int x, int y, int a, int b)
{
	int64_t v[4] = {(int64_t)x - a, (int64_t)y - b, (int64_t)x + a + 1, (int64_t)y + b + 1};
	int r[4];
	for (int i = 0; i < 4; i++)
		r[i] = v[i] > INT_MAX ? INT_MAX : v[i] < INT_MIN ? INT_MIN : (int)v[i];
	return (Rect){r[0], r[1], r[2], r[3]};
}

void bar(int left, int top, int right, int bottom)
{
	if (!gfx_begin())
		return;
	left = gfx_x(left);
	right = gfx_x(right);
	top = gfx_y(top);
	bottom = gfx_y(bottom);
	int x0 = left < right ? left : right, x1 = left < right ? right : left;
	int y0 = top < bottom ? top : bottom, y1 = top < bottom ? bottom : top;
	/* Inclusive corners; the +1 saturates at INT_MAX through the core's clip. */
	Rect r = {x0, y0, x1 == INT_MAX ? x1 : x1 + 1, y1 == INT_MAX ? y1 : y1 + 1};
	canvas_fill_rect(&gfx()->canvas, r, gfx_fill_value());
	gfx_fill_finish(r);
	gfx_end();
}

void fillpoly(int numpoints, const int *polypoints)
{
	if (numpoints < 1 || !polypoints || !gfx_begin())
		return;
	Point *pts = malloc((size_t)numpoints * sizeof *pts);
	if (!pts) {
		gfx()->result = grNoScanMem;
		gfx_end();
		return;
	}
	for (int i = 0; i < numpoints; i++)
		pts[i] = (Point){gfx_x(polypoints[2 * i]), gfx_y(polypoints[2 * i + 1])};
	Gfx *g = gfx();
	if (!poly_fill(&g->canvas, pts, (size_t)numpoints, POLY_EVEN_ODD, gfx_fill_value()))
		g->result = grNoScanMem;
	Rect box = {pts[0].x, pts[0].y, pts[0].x, pts[0].y};
	for (int i = 1; i < numpoints; i++) {
		box.x0 = pts[i].x < box.x0 ? pts[i].x : box.x0;
		box.y0 = pts[i].y < box.y0 ? pts[i].y : box.y0;
		box.x1 = pts[i].x > box.x1 ? pts[i].x : box.x1;
		box.y1 = pts[i].y > box.y1 ? pts[i].y : box.y1;
	}
	box.x1 = box.x1 == INT_MAX ? INT_MAX : box.x1 + 1;
	box.y1 = box.y1 == INT_MAX ? INT_MAX : box.y1 + 1;
	gfx_fill_finish(box);
	/* The outline, closed, in the current colour and line style (setwritemode is for lines). */
	GfxFigure f;
	gfx_figure_begin(&f, false);
	for (int i = 0; i < numpoints; i++) {
		Point a = pts[i], b = pts[(i + 1) % numpoints];
		gfx_figure_segment(&f, a.x, a.y, b.x, b.y);
	}
	free(pts);
	gfx_figure_end(&f);
}

void floodfill(int x, int y, int border)
{
	if (!gfx_begin())
		return;
	Gfx *g = gfx();
	if (fill_boundary(&g->canvas, gfx_x(x), gfx_y(y), gfx_fill_value(), (uint32_t)gfx_color(border), FILL_4,
	                  NULL) != FILL_OK)
		g->result = grNoFloodMem;
	gfx_fill_finish(g->canvas.clip);
	gfx_end();
}

/* Circles of thickness 3 are three concentric outlines, r - 1, r and r + 1. */
void circle(int x, int y, int radius)
{
	if (radius < 0 || !gfx_begin())
		return;
	Gfx *g = gfx();
	x = gfx_x(x);
	y = gfx_y(y);
	int r = radius > GFX_MAX_RADIUS ? GFX_MAX_RADIUS : radius;
	int ry = gfx_aspect_radius(r);
	if (ry != r) {
		/* An aspect ratio other than 1: BGI's circle is then an ellipse. */
		gfx_ellipse_arc(x, y, 0, 360, r, ry);
		gfx_end();
		return;
	}
	circle_draw(&g->canvas, x, y, r, (uint32_t)g->color);
	if (g->thickness == THICK_WIDTH) {
		circle_draw(&g->canvas, x, y, r + 1, (uint32_t)g->color);
		if (r > 0)
			circle_draw(&g->canvas, x, y, r - 1, (uint32_t)g->color);
	}
	gfx_end();
}

/* The angle of (dx, dy) from the centre, y down, in degrees anticlockwise in [0, 360). */
double gfx_angle_of(int dx, int dy)
{
	double a = atan2(-(double)dy, (double)dx) * (180.0 / 3.14159265358979323846);
	return a < 0 ? a + 360.0 : a;
}

/* Whether angle a lies on the arc from st anticlockwise to end (both in degrees). */
bool gfx_on_arc(double a, int st, int end)
{
	if ((int64_t)end - st >= 360 || (int64_t)st - end >= 360) /* wide: any two ints */
		return true;
	double s = fmod((double)st, 360.0), span = (double)end - (double)st;
	if (s < 0)
		s += 360.0;
	if (span < 0)
		span += 360.0;
	double d = a - s;
	if (d < 0)
		d += 360.0;
	return d <= span + 1e-9;
}

/* Plots the 4-way mirror images of quadrant points that lie on the arc. */
static void plot_quadrants(int cx, int cy, const Point *q, size_t n, int st, int end,
                           uint32_t color)
{
	Canvas *c = &gfx()->canvas;
	/* A whole outline (fillellipse's, a full arc) needs no angle, an atan2 a pixel. */
	bool whole = (int64_t)end - st >= 360 || (int64_t)st - end >= 360;
	for (size_t i = 0; i < n; i++) {
		int mx[4] = {q[i].x, -q[i].x, -q[i].x, q[i].x};
		int my[4] = {-q[i].y, -q[i].y, q[i].y, q[i].y};
		for (int k = 0; k < 4; k++) {
			/* Points on an axis appear twice; plotting twice is harmless. */
			int px = (int)((int64_t)cx + mx[k]), py = (int)((int64_t)cy + my[k]);
			if ((int64_t)cx + mx[k] != px || (int64_t)cy + my[k] != py)
				continue;
			if (whole || gfx_on_arc(gfx_angle_of(mx[k], my[k]), st, end))
				canvas_put(c, px, py, color);
		}
	}
}

/* The circle's points as quadrant points: the first octant mirrored about x = y. */
static Point *circle_quadrant(int r, size_t *n)
{
	size_t cap = (size_t)r + 2;
	Point *oct = malloc(cap * sizeof *oct);
	Point *q = malloc(2 * cap * sizeof *q);
	if (!oct || !q) {
		free(oct);
		free(q);
		return NULL;
	}
	size_t m = circle_octant(r, oct, cap), k = 0;
	for (size_t i = 0; i < m; i++)
		q[k++] = oct[i];
	for (size_t i = m; i-- > 0;)
		q[k++] = (Point){oct[i].y, oct[i].x};
	free(oct);
	*n = k;
	return q;
}

/* One outline of gfx_ellipse_arc, thin. */
static void thin_arc(int x, int y, int st, int end, int a, int b)
{
	size_t n = 0;
	Point *q;
	if (a == b) {
		q = circle_quadrant(a, &n);
	} else {
		q = malloc(((size_t)a + (size_t)b + 2) * sizeof *q);
		if (q)
			n = ellipse_quadrant(a, b, q);
	}
	if (!q) {
		gfx()->result = grNoScanMem;
		return;
	}
	plot_quadrants(x, y, q, n, st, end, (uint32_t)gfx()->color);
	free(q);
}

/* THICK_WIDTH outlines are three, the radii one less, equal and one more (as Borland's). */
void gfx_ellipse_arc(int x, int y, int st, int end, int a, int b)
{
	a = a > GFX_MAX_RADIUS ? GFX_MAX_RADIUS : a;
	b = b > GFX_MAX_RADIUS ? GFX_MAX_RADIUS : b;
	thin_arc(x, y, st, end, a, b);
	if (gfx()->thickness == THICK_WIDTH) {
		thin_arc(x, y, st, end, a + 1, b + 1);
		if (a > 0 && b > 0)
			thin_arc(x, y, st, end, a - 1, b - 1);
	}
}

void arc(int x, int y, int stangle, int endangle, int radius)
{
	if (radius < 0 || !gfx_begin())
		return;
	int yradius = gfx_aspect_radius(radius);
	gfx_ellipse_arc(gfx_x(x), gfx_y(y), stangle, endangle, radius, yradius);
	gfx_set_arccoords(x, y, stangle, endangle, radius, yradius);
	gfx_end();
}

void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius)
{
	if (xradius < 0 || yradius < 0 || !gfx_begin())
		return;
	gfx_ellipse_arc(gfx_x(x), gfx_y(y), stangle, endangle, xradius, yradius);
	gfx_set_arccoords(x, y, stangle, endangle, xradius, yradius);
	gfx_end();
}

void fillellipse(int x, int y, int xradius, int yradius)
{
	if (xradius < 0 || yradius < 0 || !gfx_begin())
		return;
	int a = xradius > GFX_MAX_RADIUS ? GFX_MAX_RADIUS : xradius;
	int b = yradius > GFX_MAX_RADIUS ? GFX_MAX_RADIUS : yradius;
	Canvas *c = &gfx()->canvas;
	x = gfx_x(x);
	y = gfx_y(y);
	if (a == b) {
		circle_fill(c, x, y, a, gfx_fill_value());
	} else {
		/* Rows of pixel centres inside x^2/a^2 + y^2/b^2 <= 1. */
		for (int dy = -b; dy <= b; dy++) {
			double t = b ? 1.0 - ((double)dy * dy) / ((double)b * b) : 1.0;
			int w = (int)floor(a * sqrt(t > 0 ? t : 0) + 1e-9);
			canvas_span(c, (int)((int64_t)y + dy), (int)((int64_t)x - w),
			            (int)((int64_t)x + w + 1), gfx_fill_value());
		}
	}
	gfx_fill_finish(gfx_box_around(x, y, a, b));
	gfx_ellipse_arc(x, y, 0, 360, a, b);
	gfx_end();
}
