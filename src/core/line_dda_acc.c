#include <math.h>
#include <stdlib.h>

#include "cglab/line_dda_acc.h"

void dda_acc_start(DdaAcc *a, int x0, int y0, int x1, int y1, bool in_float)
{
	double dx = (double)x1 - x0, dy = (double)y1 - y0;
	double steps = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
	a->in_float = in_float;
	if (in_float) {
		/* float x = X1, y = Y1;  xInc = dx / (float)steps (a double quotient, stored in a float). */
		a->x = (float)x0;
		a->y = (float)y0;
		a->xinc = steps ? (float)(dx / (double)(float)steps) : 0.0f;
		a->yinc = steps ? (float)(dy / (double)(float)steps) : 0.0f;
	} else {
		a->x = x0;
		a->y = y0;
		a->xinc = steps ? dx / steps : 0;
		a->yinc = steps ? dy / steps : 0;
	}
}

void dda_acc_next(DdaAcc *a)
{
	if (a->in_float) {
		/* A float addition: both operands are floats, the sum rounded to float. */
		a->x = (float)((float)a->x + (float)a->xinc);
		a->y = (float)((float)a->y + (float)a->yinc);
	} else {
		a->x += a->xinc;
		a->y += a->yinc;
	}
}

int64_t dda_acc_round(double v)
{
	return (int64_t)floor(v + 0.5);
}

static int64_t walk(Rect clip, int x0, int y0, int x1, int y1, bool in_float, LinePlot plot,
                    void *ctx)
{
	if (rect_empty(clip))
		return 0;
	/* Nothing to do when the bounding box misses the clip. */
	if ((x0 < x1 ? x1 : x0) < clip.x0 || (x0 < x1 ? x0 : x1) >= clip.x1 ||
	    (y0 < y1 ? y1 : y0) < clip.y0 || (y0 < y1 ? y0 : y1) >= clip.y1)
		return 0;
	int64_t steps = line_steps(x0, y0, x1, y1), count = 0;
	DdaAcc a;
	dda_acc_start(&a, x0, y0, x1, y1, in_float);
	for (int64_t i = 0; i <= steps; i++) {
		if (i)
			dda_acc_next(&a);
		int64_t px = dda_acc_round(a.x), py = dda_acc_round(a.y);
		if (px >= clip.x0 && px < clip.x1 && py >= clip.y0 && py < clip.y1) {
			plot(ctx, (int)px, (int)py, i);
			count++;
		}
	}
	return count;
}

int64_t line_dda_accumulating_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot,
                                   void *ctx)
{
	return walk(clip, x0, y0, x1, y1, true, plot, ctx);
}

int64_t line_dda_accumulating_double_walk(Rect clip, int x0, int y0, int x1, int y1,
                                          LinePlot plot, void *ctx)
{
	return walk(clip, x0, y0, x1, y1, false, plot, ctx);
}

/* A plot callback and its context, the shape of every LinePlot user
 * (check/line.c's collect too): each keeps what it plots its own way. */
typedef struct {
	Canvas *c;
	uint32_t color;
} Solid;

static void plot_solid(void *ctx, int x, int y, int64_t i)
{
	Solid *s = ctx;
	(void)i;
	s->c->pixels[(size_t)y * (size_t)s->c->stride + (size_t)x] = s->color;
}

void line_dda_accumulating_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color)
{
	Solid s = {c, color};
	line_dda_accumulating_walk(c->clip, x0, y0, x1, y1, plot_solid, &s);
}
