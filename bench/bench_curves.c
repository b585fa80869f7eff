/* Curves: building and drawing the deepest Koch snowflake, and many-point Bezier curves. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cglab/curve.h"
#include "cglab/line.h"
#include "bench.h"

typedef struct {
	Canvas c;
	PointF *pts, *ctrl, *scratch;
	size_t n, nctrl;
} Ctx;

static void do_build(void *p)
{
	Ctx *x = p;
	x->n = koch_snowflake((PointF){960, -540}, 500, KOCH_MAX_DEPTH, 0, x->pts,
	                      3 * koch_points(KOCH_MAX_DEPTH));
}

static void do_draw(void *p)
{
	Ctx *x = p;
	for (size_t i = 0; i < x->n; i++) {
		PointF a = x->pts[i], b = x->pts[(i + 1) % x->n];
		line_draw(&x->c, (int)a.x, (int)-a.y, (int)b.x, (int)-b.y, 0xffffff);
	}
}

static void do_bezier(void *p)
{
	Ctx *x = p;
	bezier_flatten(x->ctrl, x->nctrl, 1000, x->pts, x->scratch);
}

static void do_bernstein(void *p)
{
	Ctx *x = p;
	for (int i = 0; i <= 1000; i++)
		x->pts[i] = bezier_bernstein(x->ctrl, x->nctrl, i / 1000.0);
}

void bench_curves(BenchEnv *env)
{
	(void)env;
	Ctx x;
	canvas_new_window(&x.c, 1920, 1080);
	x.pts = malloc(3 * koch_points(KOCH_MAX_DEPTH) * sizeof *x.pts);
	x.ctrl = malloc(200 * sizeof *x.ctrl);
	x.scratch = malloc(200 * sizeof *x.scratch);
	bench_heading("Curves (cglab against itself: no outside reference)");
	double build = bench_median(do_build, &x), draw = bench_median(do_draw, &x);
	char what[96];
	snprintf(what, sizeof what, "Koch snowflake depth %d: build %zu points", KOCH_MAX_DEPTH, x.n);
	bench_row_rates(what, x.n / build, "cglab drawing its segments", x.n / draw, "M/s");
	static const size_t counts[] = {4, 20, 200};
	for (size_t k = 0; k < 3; k++) {
		size_t n = counts[k];
		x.nctrl = n;
		for (size_t i = 0; i < n; i++)
			x.ctrl[i] = (PointF){i * 9.0, 500 + 400 * sin(i * 0.7)};
		double cast = bench_median(do_bezier, &x), bern = bench_median(do_bernstein, &x);
		snprintf(what, sizeof what, "Bezier, %zu control points, 1001 points", n);
		bench_row_rates(what, 1001 / cast, "cglab's Bernstein form", 1001 / bern, "Mpt/s");
	}
	free(x.pts);
	free(x.ctrl);
	free(x.scratch);
	canvas_free(&x.c);
}
