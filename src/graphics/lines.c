/*
 * Lines and outlines: line, lineto, linerel, rectangle, drawpoly, in the
 * current colour, line style and write mode, as figures of segments
 * (gfx.h) that fillpoly's outline shares.
 *
 * COPY_PUT draws each segment as it comes: a solid thin line is the core's
 * line_draw, any other style line_styled (the same Bresenham pixels).
 * XOR_PUT draws the whole figure into the mask (a zeroed canvas of the
 * screen's size, kept zeroed between figures), then exclusive-ors the
 * colour into every pixel the mask holds, once: a pixel two segments share
 * (a rectangle's corner, a polyline's vertex, the overlap of a thick line)
 * is inverted once, so drawing a figure twice restores the picture
 * exactly.  That costs the figure's bounding box, not its length.
 *
 * THICK_WIDTH is Borland's: at every pixel of the thin line, and where the
 * style lights it, the two pixels beside it across the major axis too,
 * (x, y - 1) and (x, y + 1) when |dx| >= |dy|, (x - 1, y) and (x + 1, y)
 * otherwise.  Bresenham's pixels move with their endpoints, so that is the
 * thin line drawn three times, its endpoints moved by -1, 0 and +1 across
 * the major axis, each copy starting at the same phase of the style.
 */

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>

#include "graphics/gfx.h"
#include "graphics/graphics.h"

static bool simple(const LineStyle *s)
{
	return s->algo == LINE_BRESENHAM && s->width == 1 && s->period == 1 && (s->mask & 1u);
}

void gfx_figure_begin(GfxFigure *f, bool use_writemode)
{
	Gfx *g = gfx();
	f->pen = gfx_pen();
	f->thick = g->thickness == THICK_WIDTH;
	f->xor = use_writemode && g->writemode == XOR_PUT;
	f->box = (Rect){0, 0, 0, 0};
	if (f->xor && !g->mask.pixels && !canvas_new(&g->mask, g->canvas.width, g->canvas.height)) {
		g->result = grNoScanMem;
		f->xor = false;
		f->skip = true;
		return;
	}
	f->skip = false;
	if (f->xor)
		g->mask.clip = g->canvas.clip;
}

/* The screen pixels a segment of the pen may light: its bounding box grown by the width, clipped. */
static Rect segment_box(const Canvas *c, const LinePen *pen, int x0, int y0, int x1, int y1)
{
	int64_t w = pen->style.width;
	int64_t lx = x0 < x1 ? x0 : x1, hx = x0 < x1 ? x1 : x0;
	int64_t ly = y0 < y1 ? y0 : y1, hy = y0 < y1 ? y1 : y0;
	Rect clip = c->clip;
	Rect r = {lx - w < clip.x0 ? clip.x0 : (int)(lx - w), ly - w < clip.y0 ? clip.y0 : (int)(ly - w),
	          hx + w + 1 > clip.x1 ? clip.x1 : (int)(hx + w + 1),
	          hy + w + 1 > clip.y1 ? clip.y1 : (int)(hy + w + 1)};
	return r;
}

static Rect rect_union(Rect a, Rect b)
{
	if (rect_empty(a))
		return b;
	if (rect_empty(b))
		return a;
	return (Rect){a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0,
	              a.x1 > b.x1 ? a.x1 : b.x1, a.y1 > b.y1 ? a.y1 : b.y1};
}

/* One thin copy of a segment, advancing the pen's phase by its steps. */
static void thin_segment(GfxFigure *f, int x0, int y0, int x1, int y1)
{
	Gfx *g = gfx();
	if (f->xor) {
		f->box = rect_union(f->box, segment_box(&g->canvas, &f->pen, x0, y0, x1, y1));
		line_styled(&g->mask, &f->pen, x0, y0, x1, y1, 1u);
	} else if (simple(&f->pen.style)) {
		line_draw(&g->canvas, x0, y0, x1, y1, (uint32_t)g->color);
		f->pen.phase += line_steps(x0, y0, x1, y1);
	} else {
		line_styled(&g->canvas, &f->pen, x0, y0, x1, y1, (uint32_t)g->color);
	}
}

/* a + d, or a when that would leave int (the copy is then off every screen anyway). */
static int nudge(int a, int d)
{
	int64_t v = (int64_t)a + d;
	return v > INT_MAX || v < INT_MIN ? a : (int)v;
}

void gfx_figure_segment(GfxFigure *f, int x0, int y0, int x1, int y1)
{
	if (f->skip)
		return;
	if (!f->thick) {
		thin_segment(f, x0, y0, x1, y1);
		return;
	}
	int64_t adx = (int64_t)x1 - x0, ady = (int64_t)y1 - y0;
	bool x_major = (adx < 0 ? -adx : adx) >= (ady < 0 ? -ady : ady);
	int64_t phase = f->pen.phase;
	for (int d = -1; d <= 1; d++) {
		f->pen.phase = phase;
		if (x_major)
			thin_segment(f, x0, nudge(y0, d), x1, nudge(y1, d));
		else
			thin_segment(f, nudge(x0, d), y0, nudge(x1, d), y1);
	}
}

void gfx_figure_end(GfxFigure *f)
{
	Gfx *g = gfx();
	if (f->xor) {
		uint32_t color = (uint32_t)g->color;
		for (int y = f->box.y0; y < f->box.y1; y++) {
			uint32_t *m = g->mask.pixels + (size_t)y * (size_t)g->mask.stride;
			uint32_t *p = g->canvas.pixels + (size_t)y * (size_t)g->canvas.stride;
			for (int x = f->box.x0; x < f->box.x1; x++) {
				p[x] ^= color & (0u - m[x]);
				m[x] = 0;
			}
		}
	}
	gfx_end();
}

void line(int x1, int y1, int x2, int y2)
{
	if (!gfx_begin())
		return;
	GfxFigure f;
	gfx_figure_begin(&f, true);
	gfx_figure_segment(&f, gfx_x(x1), gfx_y(y1), gfx_x(x2), gfx_y(y2));
	gfx_figure_end(&f);
}

void lineto(int x, int y)
{
	Gfx *g = gfx();
	int x0 = g->cpx, y0 = g->cpy;
	g->cpx = x;
	g->cpy = y;
	line(x0, y0, x, y);
}

void linerel(int dx, int dy)
{
	Gfx *g = gfx();
	lineto(gfx_add(g->cpx, dx), gfx_add(g->cpy, dy));
}

void rectangle(int left, int top, int right, int bottom)
{
	if (!gfx_begin())
		return;
	int l = gfx_x(left), t = gfx_y(top), r = gfx_x(right), b = gfx_y(bottom);
	GfxFigure f;
	gfx_figure_begin(&f, true);
	gfx_figure_segment(&f, l, t, r, t);
	gfx_figure_segment(&f, r, t, r, b);
	gfx_figure_segment(&f, r, b, l, b);
	gfx_figure_segment(&f, l, b, l, t);
	gfx_figure_end(&f);
}

void drawpoly(int numpoints, const int *polypoints)
{
	if (numpoints < 1 || !polypoints || !gfx_begin())
		return;
	GfxFigure f;
	gfx_figure_begin(&f, true);
	const int *p = polypoints;
	if (numpoints == 1)
		gfx_figure_segment(&f, gfx_x(p[0]), gfx_y(p[1]), gfx_x(p[0]), gfx_y(p[1]));
	for (int i = 1; i < numpoints; i++)
		gfx_figure_segment(&f, gfx_x(p[2 * i - 2]), gfx_y(p[2 * i - 1]), gfx_x(p[2 * i]),
		                   gfx_y(p[2 * i + 1]));
	gfx_figure_end(&f);
}
