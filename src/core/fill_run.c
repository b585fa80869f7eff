#include <string.h>

#include "core/fill_run.h"

bool fill_run_init(FillRun *r, const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                   uint32_t boundary, Connectivity conn)
{
	*r = (FillRun){.sx = x, .sy = y, .color = color, .boundary = boundary,
	               .boundary_mode = boundary_mode, .conn = conn, .old = canvas_get(c, x, y, 0)};
	if (!canvas_new(&r->original, c->width, c->height))
		return false;
	if (!canvas_new(&r->work, c->width, c->height)) {
		canvas_free(&r->original);
		return false;
	}
	canvas_copy(&r->original, c, (Rect){0, 0, c->width, c->height});
	canvas_set_clip(&r->original, c->clip);
	canvas_set_clip(&r->work, c->clip);
	fill_run_rewind(r);
	return true;
}

void fill_run_free(FillRun *r)
{
	canvas_free(&r->original);
	canvas_free(&r->work);
}

void fill_run_rewind(FillRun *r)
{
	memcpy(r->work.pixels, r->original.pixels,
	       (size_t)r->work.height * (size_t)r->work.stride * sizeof *r->work.pixels);
}

bool fill_run_member(const FillRun *r, uint32_t v)
{
	if (r->boundary_mode)
		return v != r->boundary && v != r->color;
	return r->old != r->color && v == r->old;
}
