/* Benchmarks of lines and circles beside the X server's zero-width primitives. */

#include <stdio.h>
#include <stdlib.h>
#include <X11/Xlib.h>

#include "cglab/circle.h"
#include "cglab/line.h"
#include "core/line_segments.h"
#include "bench.h"

enum { W = 1920, H = 1080, NLINES = 20000, NSHORT = 200000, NCIRCLES = 2000 };

typedef struct {
	Canvas c;
	Display *dpy;
	Pixmap pix;
	GC gc;
	XSegment *seg;
	LineSegment *segs; /* the same segments */
	int nseg;
	XArc *arcs;
	int *r;
} Ctx;

/* The counterpart of XDrawSegments: the whole set in one call. */
static void do_bresenham(void *p)
{
	Ctx *x = p;
	line_draw_segments(&x->c, x->segs, (size_t)x->nseg, 0xffffff);
}

static void do_bresenham_each(void *p)
{
	Ctx *x = p;
	for (int i = 0; i < x->nseg; i++)
		line_draw(&x->c, x->seg[i].x1, x->seg[i].y1, x->seg[i].x2, x->seg[i].y2, 0xffffff);
}

static void do_dda(void *p)
{
	Ctx *x = p;
	for (int i = 0; i < x->nseg; i++)
		line_dda_draw(&x->c, x->seg[i].x1, x->seg[i].y1, x->seg[i].x2, x->seg[i].y2, 0xffffff);
}

static void do_xsegments(void *p)
{
	Ctx *x = p;
	XDrawSegments(x->dpy, x->pix, x->gc, x->seg, x->nseg);
	XSync(x->dpy, False);
}

static void do_circles(void *p)
{
	Ctx *x = p;
	for (int i = 0; i < NCIRCLES; i++)
		circle_draw(&x->c, x->arcs[i].x + x->r[i], x->arcs[i].y + x->r[i], x->r[i], 0xffffff);
}

static void do_xarcs(void *p)
{
	Ctx *x = p;
	XDrawArcs(x->dpy, x->pix, x->gc, x->arcs, NCIRCLES);
	XSync(x->dpy, False);
}

static unsigned long long seed = 42;

static int rnd(int n)
{
	seed ^= seed >> 12;
	seed ^= seed << 25;
	seed ^= seed >> 27;
	return (int)((seed * 2685821657736338717ULL) >> 33) % n;
}

/* The sets of lines measured; every endpoint lies on the canvas. */
typedef enum { SET_RANDOM, SET_SHALLOW, SET_STEEP, SET_SHORT } LineSet;

static XSegment random_segment(LineSet set)
{
	for (;;) {
		XSegment s;
		if (set == SET_SHORT) {
			/* At most 16 steps: the other end within 16 pixels on each axis. */
			s.x1 = (short)(16 + rnd(W - 32));
			s.y1 = (short)(16 + rnd(H - 32));
			s.x2 = (short)(s.x1 - 16 + rnd(33));
			s.y2 = (short)(s.y1 - 16 + rnd(33));
			return s;
		}
		s = (XSegment){(short)rnd(W), (short)rnd(H), (short)rnd(W), (short)rnd(H)};
		int adx = abs(s.x2 - s.x1), ady = abs(s.y2 - s.y1);
		if (set == SET_RANDOM || (set == SET_SHALLOW && adx >= ady) ||
		    (set == SET_STEEP && ady > adx))
			return s;
	}
}

static void line_rows(Ctx *x, LineSet set, const char *what)
{
	double pixels = 0;
	for (int i = 0; i < x->nseg; i++) {
		XSegment s = x->seg[i] = random_segment(set);
		x->segs[i] = (LineSegment){s.x1, s.y1, s.x2, s.y2};
		pixels += (double)line_steps(s.x1, s.y1, s.x2, s.y2) + 1;
	}
	char label[80];
	double ours, ref;
	bench_pair(do_bresenham, do_xsegments, x, &ours, &ref);
	snprintf(label, sizeof label, "Bresenham, %s", what);
	bench_row(label, ours, "XDrawSegments", ref, pixels / 1e6, "Mpx/s");
	bench_pair(do_bresenham_each, do_xsegments, x, &ours, &ref);
	snprintf(label, sizeof label, "  the same, one line_draw a line");
	bench_row(label, ours, "XDrawSegments", ref, pixels / 1e6, "Mpx/s");
	bench_pair(do_dda, do_xsegments, x, &ours, &ref);
	snprintf(label, sizeof label, "DDA, %s", what);
	bench_row(label, ours, "XDrawSegments", ref, pixels / 1e6, "Mpx/s");
}

void bench_lines(BenchEnv *env)
{
	Ctx x = {.dpy = env->dpy};
	canvas_new_window(&x.c, W, H);
	x.pix = XCreatePixmap(env->dpy, RootWindow(env->dpy, env->screen), W, H, 24);
	x.gc = XCreateGC(env->dpy, x.pix, 0, NULL);
	XSetForeground(env->dpy, x.gc, 0xffffff);
	x.seg = malloc(NSHORT * sizeof *x.seg);
	x.segs = malloc(NSHORT * sizeof *x.segs);
	bench_heading("Lines on 1920x1080 (20,000 segments a run; 200,000 short ones)");
	x.nseg = NLINES;
	line_rows(&x, SET_RANDOM, "random lines");
	line_rows(&x, SET_SHALLOW, "random shallow lines");
	line_rows(&x, SET_STEEP, "random steep lines");
	x.nseg = NSHORT;
	line_rows(&x, SET_SHORT, "short lines (<= 16 steps)");

	x.arcs = malloc(NCIRCLES * sizeof *x.arcs);
	x.r = malloc(NCIRCLES * sizeof *x.r);
	double cpx = 0;
	for (int i = 0; i < NCIRCLES; i++) {
		int r = 2 + rnd(300), cx = rnd(W), cy = rnd(H);
		x.r[i] = r;
		x.arcs[i] = (XArc){(short)(cx - r), (short)(cy - r), (unsigned short)(2 * r),
		                   (unsigned short)(2 * r), 0, 360 * 64};
		cpx += 5.657 * r; /* about 8 r / sqrt 2 pixels */
	}
	bench_heading("Random circles, radius 2..301, on 1920x1080 (2,000 a run)");
	double ours, ref;
	bench_pair(do_circles, do_xarcs, &x, &ours, &ref);
	bench_row("midpoint circle", ours, "XDrawArcs", ref, cpx / 1e6, "Mpx/s");
	free(x.seg);
	free(x.segs);
	free(x.arcs);
	free(x.r);
	XFreeGC(env->dpy, x.gc);
	XFreePixmap(env->dpy, x.pix);
	canvas_free(&x.c);
}
