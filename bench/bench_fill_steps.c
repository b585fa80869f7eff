/*
 * Stepping a large fill: the Fill lab at 1920x1080 with a teaching flood
 * fill of the empty canvas (about two million steps), the magnifier and
 * the trace table shown.  One step's redraw is a stepping key (the next or
 * the previous step) and the whole window drawn again: the picture at that
 * step, the zoom and the table.  Interactive means under 16 ms (60 Hz).
 */

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "app/app.h"
#include "bench.h"

enum { W = 1920, H = 1080 };

typedef struct {
	App *app;
	Canvas c;
	bool back; /* the next repetition steps back */
} Ctx;

static void key(App *a, unsigned k, unsigned mods)
{
	app_event(a, &(Event){.type = EV_KEY, .key = k, .mods = mods});
}

/* One step, back or forth in turn so the position stays put, and one redraw. */
static void step_and_draw(void *p)
{
	Ctx *x = p;
	key(x->app, x->back ? KEY_LEFT : KEY_RIGHT, 0);
	x->back = !x->back;
	app_draw(x->app, &x->c);
}

static double seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void row(const char *what, Ctx *x)
{
	double med, lo, hi;
	bench_spread(step_and_draw, x, &med, &lo, &hi);
	char st[256];
	app_status(x->app, st, sizeof st);
	const char *step = strstr(st, "step ");
	int len = step ? (int)strcspn(step, "|") : 1;
	while (len > 1 && step && step[len - 1] == ' ')
		len--;
	printf("  %-44s median %7.3f ms, range %7.3f .. %7.3f ms  (%.*s)\n", what, med * 1e3,
	       lo * 1e3, hi * 1e3, len, step ? step : "?");
}

void bench_steps_fill(void)
{
	bench_heading("Stepping a 1920x1080 teaching flood fill (target: under 16 ms a step)");
	Ctx x = {app_new(W, H), {0}, false};
	if (!x.app || !canvas_new_window(&x.c, W, H) || !app_open(x.app, lab_find("fill"))) {
		printf("  out of memory\n");
		return;
	}
	key(x.app, KEY_DELETE, 0); /* an empty canvas */
	key(x.app, 'a', 0);        /* the teaching fill: one pixel a step */
	key(x.app, 'f', 0);
	double t0 = seconds();
	app_event(x.app, &(Event){.type = EV_PRESS, .x = W / 2, .y = H / 2, .button = 1});
	app_event(x.app, &(Event){.type = EV_RELEASE, .x = W / 2, .y = H / 2, .button = 1});
	double t1 = seconds();
	key(x.app, 'z', 0);
	key(x.app, 'T', 0);
	key(x.app, KEY_RIGHT, 0);
	app_draw(x.app, &x.c); /* builds the table: the fill once more */
	double t2 = seconds();
	printf("  the fill, recorded for stepping: %.1f ms; the first table: %.1f ms (once each)\n",
	       (t1 - t0) * 1e3, (t2 - t1) * 1e3);
	row("one step and redraw, near the first step", &x);
	key(x.app, KEY_END, MOD_SHIFT);
	key(x.app, KEY_LEFT, 0);
	app_draw(x.app, &x.c);
	row("one step and redraw, near the last step", &x);
	canvas_free(&x.c);
	app_free(x.app);
}
