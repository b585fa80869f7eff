#include <math.h>
#include <stdio.h>

#include "cglab/line.h"
#include "cglab/textlog.h"
#include "ui/theme.h"
#include "ui/zoom.h"

static const int factors[] = {ZOOM_FACTORS};
enum { NFACTORS = sizeof factors / sizeof factors[0], PAN_STEP = 4 };

void zoom_init(Zoom *z)
{
	*z = (Zoom){.factor = ZOOM_DEFAULT, .follow = true};
}

void zoom_toggle(Zoom *z, int x, int y)
{
	z->on = !z->on;
	z->dragging = false;
	if (z->on) {
		z->follow = true;
		z->cx = x;
		z->cy = y;
	}
}

void zoom_follow(Zoom *z, int x, int y)
{
	if (z->follow) {
		z->cx = x;
		z->cy = y;
	}
}

static void change_factor(Zoom *z, int dir)
{
	int i = 0;
	while (i + 1 < NFACTORS && factors[i] < z->factor)
		i++;
	i += dir;
	if (i >= 0 && i < NFACTORS)
		z->factor = factors[i];
}

bool zoom_event(Zoom *z, const Event *ev)
{
	if (!z->on)
		return false;
	switch (ev->type) {
	case EV_PRESS:
		if (ev->button == 4 || ev->button == 5) {
			change_factor(z, ev->button == 4 ? 1 : -1);
			return true;
		}
		if (ev->button == 2) {
			z->follow = false;
			z->dragging = true;
			z->drag_x = ev->x;
			z->drag_y = ev->y;
			z->drag_cx = z->cx;
			z->drag_cy = z->cy;
			return true;
		}
		return false;
	case EV_MOTION:
		if (!z->dragging)
			return false;
		/* Dragging the picture: it moves with the pointer, a cell per factor pixels. */
		z->cx = z->drag_cx - (ev->x - z->drag_x) / z->factor;
		z->cy = z->drag_cy - (ev->y - z->drag_y) / z->factor;
		return true;
	case EV_RELEASE:
		if (ev->button != 2 || !z->dragging)
			return false;
		z->dragging = false;
		return true;
	case EV_KEY:
		if (ev->key == '[' || ev->key == ']') {
			change_factor(z, ev->key == ']' ? 1 : -1);
			return true;
		}
		if (ev->mods & MOD_SHIFT) {
			int dx = ev->key == KEY_LEFT ? -1 : ev->key == KEY_RIGHT ? 1 : 0;
			int dy = ev->key == KEY_UP ? -1 : ev->key == KEY_DOWN ? 1 : 0;
			if (dx || dy) {
				z->follow = false;
				z->cx += dx * PAN_STEP;
				z->cy += dy * PAN_STEP;
				return true;
			}
		}
		return false;
	default:
		return false;
	}
}

Rect zoom_panel(int width, int height)
{
	const int margin = 8, top = 40;
	int side = width / 2 - margin;
	if (side > height - top - margin)
		side = height - top - margin;
	if (side < 8 * ZOOM_MIN)
		side = 8 * ZOOM_MIN;
	return (Rect){width - margin - side, top, width - margin, top + side};
}

ZoomView zoom_view(const Zoom *z, Rect panel)
{
	int f = z->factor;
	int cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	return (ZoomView){panel, f, z->cx - cols / 2, z->cy - rows / 2};
}

bool zoom_pixel_at(const ZoomView *v, int x, int y, Point *pixel)
{
	if (x < v->panel.x0 || x >= v->panel.x1 || y < v->panel.y0 || y >= v->panel.y1)
		return false;
	*pixel = (Point){v->left + (x - v->panel.x0) / v->factor, v->top + (y - v->panel.y0) / v->factor};
	return true;
}

void zoom_centre(Zoom *z, int x, int y)
{
	z->follow = false;
	z->cx = x;
	z->cy = y;
}

void zoom_cells(const ZoomView *v, int *cols, int *rows)
{
	*cols = (v->panel.x1 - v->panel.x0 + v->factor - 1) / v->factor;
	*rows = (v->panel.y1 - v->panel.y0 + v->factor - 1) / v->factor;
}

void zoom_whole_cells(const ZoomView *v, int *cols, int *rows)
{
	*cols = (v->panel.x1 - v->panel.x0) / v->factor;
	*rows = (v->panel.y1 - v->panel.y0) / v->factor;
}

/* Draws into dst clipped to the panel as well as dst's own clip. */
static Rect clip_to_panel(const ZoomView *v, Canvas *dst)
{
	Rect saved = dst->clip;
	canvas_set_clip(dst, rect_intersect(saved, v->panel));
	return saved;
}

void zoom_draw_pixels(const ZoomView *v, const Canvas *src, uint32_t *scratch, Canvas *dst)
{
	int cols, rows;
	zoom_cells(v, &cols, &rows);
	for (int j = 0; j < rows; j++)
		for (int i = 0; i < cols; i++) {
			int x = v->left + i, y = v->top + j;
			bool in = x >= 0 && x < src->width && y >= 0 && y < src->height;
			scratch[j * cols + i] = in ? src->pixels[(size_t)y * (size_t)src->stride + (size_t)x]
			                           : THEME_ZOOM_OUTSIDE;
		}
	Rect saved = clip_to_panel(v, dst);
	int f = v->factor;
	canvas_fill_rect(dst, v->panel, THEME_ZOOM_GRID);
	/* An overlay the user opened over the picture: what it hides is out of play. */
	textlog_cover(dst, v->panel);
	textlog_panel(dst, v->panel);
	for (int j = 0; j < rows; j++)
		for (int i = 0; i < cols; i++) {
			int px = v->panel.x0 + i * f, py = v->panel.y0 + j * f;
			canvas_fill_rect(dst, (Rect){px, py, px + f - 1, py + f - 1}, scratch[j * cols + i]);
		}
	dst->clip = saved;
	Rect p = v->panel;
	Rect frame[4] = {{p.x0 - 1, p.y0 - 1, p.x1 + 1, p.y0}, {p.x0 - 1, p.y1, p.x1 + 1, p.y1 + 1},
	                 {p.x0 - 1, p.y0, p.x0, p.y1}, {p.x1, p.y0, p.x1 + 1, p.y1}};
	for (int k = 0; k < 4; k++)
		canvas_fill_rect(dst, frame[k], THEME_ZOOM_FRAME);
}

PointF zoom_to_panel(const ZoomView *v, PointF p)
{
	/* Pixel x covers [x0 + (x - left) f, + f - 1): its centre is (f - 1) / 2 in. */
	double f = v->factor, half = (f - 1) / 2;
	return (PointF){v->panel.x0 + (p.x - v->left) * f + half, v->panel.y0 + (p.y - v->top) * f + half};
}

/* Rounds a panel coordinate to a pixel, saturating far outside the panel. */
static int panel_px(double t)
{
	if (t > 1e8)
		return 100000000;
	if (t < -1e8)
		return -100000000;
	return (int)lround(t);
}

void zoom_ideal_segment(const ZoomView *v, Canvas *dst, PointF a, PointF b, uint32_t color)
{
	PointF pa = zoom_to_panel(v, a), pb = zoom_to_panel(v, b);
	Rect saved = clip_to_panel(v, dst);
	line_draw(dst, panel_px(pa.x), panel_px(pa.y), panel_px(pb.x), panel_px(pb.y), color);
	dst->clip = saved;
}

void zoom_ideal_circle(const ZoomView *v, Canvas *dst, PointF centre, double r, uint32_t color)
{
	zoom_ideal_ellipse(v, dst, centre, r, r, color);
}

void zoom_ideal_ellipse(const ZoomView *v, Canvas *dst, PointF centre, double rx, double ry,
                        uint32_t color)
{
	/* Chords of about 4 panel pixels (the circumference at most pi (rx + ry)), at least 32. */
	double len = M_PI * (rx + ry) * v->factor;
	int n = len / 4 > 32 ? (int)fmin(len / 4, 4096) : 32;
	PointF prev = {centre.x + rx, centre.y};
	for (int i = 1; i <= n; i++) {
		double a = 2 * M_PI * i / n;
		PointF p = {centre.x + rx * cos(a), centre.y + ry * sin(a)};
		zoom_ideal_segment(v, dst, prev, p, color);
		prev = p;
	}
}

void zoom_ideal_polyline(const ZoomView *v, Canvas *dst, const PointF *p, size_t n, bool closed,
                         uint32_t color)
{
	for (size_t i = 0; n > 1 && i + (closed ? 0 : 1) < n; i++)
		zoom_ideal_segment(v, dst, p[i], p[(i + 1) % n], color);
}

void zoom_mark(const ZoomView *v, Canvas *dst, int x, int y, ZoomMark kind, uint32_t color)
{
	int f = v->factor, cols, rows;
	zoom_cells(v, &cols, &rows);
	if ((int64_t)x < (int64_t)v->left - 1 || (int64_t)x > (int64_t)v->left + cols ||
	    (int64_t)y < (int64_t)v->top - 1 || (int64_t)y > (int64_t)v->top + rows)
		return;
	int px = v->panel.x0 + (x - v->left) * f, py = v->panel.y0 + (y - v->top) * f;
	Rect saved = clip_to_panel(v, dst);
	int in = kind == ZOOM_CURRENT ? 0 : f / 4, w = kind == ZOOM_CHOSEN ? 0 : (f >= 12 ? 2 : 1);
	Rect r = {px + in, py + in, px + f - 1 - in, py + f - 1 - in};
	if (w == 0) {
		canvas_fill_rect(dst, r, color);
	} else {
		canvas_fill_rect(dst, (Rect){r.x0, r.y0, r.x1, r.y0 + w}, color);
		canvas_fill_rect(dst, (Rect){r.x0, r.y1 - w, r.x1, r.y1}, color);
		canvas_fill_rect(dst, (Rect){r.x0, r.y0, r.x0 + w, r.y1}, color);
		canvas_fill_rect(dst, (Rect){r.x1 - w, r.y0, r.x1, r.y1}, color);
	}
	dst->clip = saved;
}

void zoom_midpoint(const ZoomView *v, Canvas *dst, PointF p, uint32_t color)
{
	PointF c = zoom_to_panel(v, p);
	int x = panel_px(c.x), y = panel_px(c.y), arm = v->factor / 3 > 2 ? v->factor / 3 : 2;
	Rect saved = clip_to_panel(v, dst);
	line_draw(dst, x - arm, y - arm, x + arm, y + arm, color);
	line_draw(dst, x - arm, y + arm, x + arm, y - arm, color);
	dst->clip = saved;
}

void zoom_label(const Zoom *z, char *buf, size_t len)
{
	snprintf(buf, len, "zoom %dx at (%d, %d)%s", z->factor, z->cx, z->cy, z->follow ? "" : ", panned");
}
