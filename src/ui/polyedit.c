#include <stdlib.h>

#include "cglab/line.h"
#include "ui/grow.h"
#include "ui/polyedit.h"
#include "ui/theme.h"

static bool near(Point a, Point b)
{
	/* In long long: coordinates far apart must not overflow the difference. */
	return llabs((long long)a.x - b.x) <= POLYEDIT_NEAR && llabs((long long)a.y - b.y) <= POLYEDIT_NEAR;
}

bool polyedit_closable(const PolyEdit *e)
{
	return e->n >= 3;
}

PolyEditStep polyedit_click(PolyEdit *e, Point p)
{
	if (polyedit_closable(e) && (near(e->v[0], p) || near(e->v[e->n - 1], p)))
		return POLYEDIT_CLOSE;
	/* lab_grow's push, as every caller writes it (grow.h): typed, so not folded. */
	Point *v = lab_grow(e->v, &e->cap, e->n, sizeof *v);
	if (!v)
		return POLYEDIT_NOMEM;
	e->v = v;
	e->v[e->n++] = p;
	return POLYEDIT_ADDED;
}

bool polyedit_press(PolyEdit *e, Point p, const char **refused)
{
	PolyEditStep step = polyedit_click(e, p);
	if (step == POLYEDIT_NOMEM)
		*refused = "out of memory: vertex refused";
	return step == POLYEDIT_CLOSE;
}

bool polyedit_undo(PolyEdit *e)
{
	if (e->n == 0)
		return false;
	e->n--;
	return true;
}

void polyedit_clear(PolyEdit *e)
{
	e->n = 0;
}

Point *polyedit_take(PolyEdit *e, size_t *n)
{
	*n = e->n;
	if (e->n == 0)
		return NULL;
	Point *v = e->v;
	*e = (PolyEdit){0};
	return v;
}

void polyedit_free(PolyEdit *e)
{
	free(e->v);
	*e = (PolyEdit){0};
}

static Point to_canvas(const Plane *plane, Point p)
{
	return plane ? plane_to_device(plane, p.x, p.y) : p;
}

void polyedit_draw(const PolyEdit *e, Canvas *c, const Plane *plane, Point pointer,
                   bool rubber_band, bool markers)
{
	for (size_t i = 0; i + 1 < e->n; i++) {
		Point a = to_canvas(plane, e->v[i]), b = to_canvas(plane, e->v[i + 1]);
		line_draw(c, a.x, a.y, b.x, b.y, THEME_PREVIEW);
	}
	if (e->n > 0 && rubber_band) {
		Point a = to_canvas(plane, e->v[e->n - 1]), b = to_canvas(plane, pointer);
		line_draw(c, a.x, a.y, b.x, b.y, THEME_PREVIEW);
	}
	for (size_t i = 0; markers && i < e->n; i++) {
		Point a = to_canvas(plane, e->v[i]);
		canvas_fill_rect(c, (Rect){a.x - 2, a.y - 2, a.x + 3, a.y + 3},
		                 i == 0 ? THEME_ACCENT : THEME_PREVIEW);
	}
}
