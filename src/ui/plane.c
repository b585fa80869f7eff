#include <stdio.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "ui/plane.h"
#include "ui/theme.h"

enum { GRID = 50, TICK = 3 };

Plane plane_make(int width, int height)
{
	return (Plane){width / 2, height / 2, width, height};
}

bool plane_view_motion(void *self, int x, int y)
{
	PlaneView *v = self;
	v->pointer = plane_to_lab(&v->plane, x, y);
	return true;
}

bool plane_view_resize(void *self, int width, int height)
{
	PlaneView *v = self;
	v->plane = plane_make(width, height);
	return true;
}

static const char *const quadrant_names[4] = {"I (+,+)", "II (-,+)", "III (-,-)", "IV (+,-)"};

/* The names go in the outer corners, the top two below the two lines of a lab's caption. */
Rect plane_name_rect(const Plane *p, int q)
{
	const char *name = quadrant_names[q - 1];
	int m = 8, lh = FONT_CELL_H, w = font_text_width(name, 1);
	int x = q == 1 || q == 4 ? p->width - m - w : m;
	int y = q <= 2 ? m + 3 * lh : p->height - m - lh;
	return (Rect){x, y, x + w, y + lh};
}

/*
 * Scale label i (0, 1, ...: the x axis's, then the y axis's) as text and
 * where it goes; false past the last.
 */
static bool scale_label(const Plane *p, int i, char *num, size_t len, Point *at)
{
	for (int x = p->ox % (2 * GRID); x < p->width; x += 2 * GRID)
		if (x != p->ox && i-- == 0) {
			snprintf(num, len, "%d", x - p->ox);
			*at = (Point){x + 2, p->oy + 3};
			return true;
		}
	for (int y = p->oy % (2 * GRID); y < p->height; y += 2 * GRID)
		if (y != p->oy && i-- == 0) {
			snprintf(num, len, "%d", p->oy - y);
			*at = (Point){p->ox + 4, y + 2};
			return true;
		}
	return false;
}

void plane_take_labels(const Plane *p, Labels *l)
{
	char num[16];
	Point at;
	for (int i = 0; scale_label(p, i, num, sizeof num, &at); i++)
		labels_take(l, (Rect){at.x, at.y, at.x + font_text_width(num, 1), at.y + FONT_CELL_H});
	labels_take(l, (Rect){p->ox + 3, p->oy + 3, p->ox + 3 + FONT_CELL_W, p->oy + 3 + FONT_CELL_H});
	for (int q = 1; q <= 4; q++)
		labels_take(l, plane_name_rect(p, q));
}

/* The grid and the axes with their ticks: the plane without its text. */
static void draw_grid(Canvas *c, const Plane *p)
{
	canvas_clear(c, THEME_BG);
	/* The grid, every GRID lab units from the origin. */
	for (int x = p->ox % GRID; x < p->width; x += GRID)
		canvas_fill_rect(c, (Rect){x, 0, x + 1, p->height}, THEME_GRID);
	for (int y = p->oy % GRID; y < p->height; y += GRID)
		canvas_fill_rect(c, (Rect){0, y, p->width, y + 1}, THEME_GRID);
	canvas_fill_rect(c, (Rect){0, p->oy, p->width, p->oy + 1}, THEME_AXIS);
	canvas_fill_rect(c, (Rect){p->ox, 0, p->ox + 1, p->height}, THEME_AXIS);
	/* Ticks every other grid line. */
	for (int x = p->ox % (2 * GRID); x < p->width; x += 2 * GRID)
		if (x != p->ox)
			canvas_fill_rect(c, (Rect){x, p->oy - TICK, x + 1, p->oy + TICK + 1}, THEME_AXIS);
	for (int y = p->oy % (2 * GRID); y < p->height; y += 2 * GRID)
		if (y != p->oy)
			canvas_fill_rect(c, (Rect){p->ox - TICK, y, p->ox + TICK + 1, y + 1}, THEME_AXIS);
}

void plane_draw(Canvas *c, const Plane *p)
{
	draw_grid(c, p);
	/* The ticks' scale labels. */
	textlog_scenery(c, true);
	char num[16];
	Point at;
	for (int i = 0; scale_label(p, i, num, sizeof num, &at); i++)
		font_draw(c, at.x, at.y, num, THEME_AXIS, 1);
	font_draw(c, p->ox + 3, p->oy + 3, "0", THEME_AXIS, 1);
	for (int q = 1; q <= 4; q++) {
		Rect r = plane_name_rect(p, q);
		font_draw(c, r.x0, r.y0, quadrant_names[q - 1], THEME_AXIS, 1);
	}
	textlog_scenery(c, false);
}
