/* Benchmarks of the foundation: canvas clear, presenting, polygon fill. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <sys/ipc.h>
#include <sys/shm.h>
#include <X11/extensions/XShm.h>

#include "cglab/canvas.h"
#include "cglab/polyfill.h"
#include "xlib/backbuffer.h"
#include "bench.h"

typedef struct {
	Canvas c;
	uint32_t color;
} ClearCtx;

static void do_clear(void *p)
{
	ClearCtx *x = p;
	x->color ^= 0x010101;
	canvas_clear(&x->c, x->color);
}

static void do_memset(void *p)
{
	ClearCtx *x = p;
	x->color ^= 0x01;
	memset(x->c.pixels, (int)(x->color & 0xff), (size_t)x->c.stride * (size_t)x->c.height * 4);
}

void bench_canvas(BenchEnv *env)
{
	(void)env;
	bench_heading("Canvas clear, 1920x1080 (memory bandwidth)");
	ClearCtx x;
	canvas_new_window(&x.c, 1920, 1080);
	x.color = 0x123456;
	double ours, ref;
	bench_pair(do_clear, do_memset, &x, &ours, &ref);
	double bytes = 1920.0 * 1080 * 4;
	bench_row("canvas_clear (a colour) vs memset", ours, "memset", ref, bytes / 1e9, "GB/s");
	canvas_free(&x.c);
}

typedef struct {
	Backbuffer bb;
	Display *dpy;
	Window win;
	XImage *bare;
	XShmSegmentInfo seg;
	bool shm;
} PresentCtx;

static void do_present(void *p)
{
	PresentCtx *x = p;
	backbuffer_present(&x->bb);
	backbuffer_wait(&x->bb);
	XSync(x->dpy, False);
}

static void do_bare(void *p)
{
	PresentCtx *x = p;
	if (x->shm)
		XShmPutImage(x->dpy, x->win, DefaultGC(x->dpy, DefaultScreen(x->dpy)), x->bare, 0, 0, 0,
		             0, (unsigned)x->bare->width, (unsigned)x->bare->height, False);
	else
		XPutImage(x->dpy, x->win, DefaultGC(x->dpy, DefaultScreen(x->dpy)), x->bare, 0, 0, 0, 0,
		          (unsigned)x->bare->width, (unsigned)x->bare->height);
	XSync(x->dpy, False);
}

static void present_case(BenchEnv *env, int w, int h, bool shm)
{
	PresentCtx x = {.dpy = env->dpy, .shm = shm};
	Visual *vis = DefaultVisual(env->dpy, env->screen);
	int depth = DefaultDepth(env->dpy, env->screen);
	x.win = XCreateSimpleWindow(env->dpy, RootWindow(env->dpy, env->screen), 0, 0, (unsigned)w,
	                            (unsigned)h, 0, 0, 0);
	XMapWindow(env->dpy, x.win);
	XSync(env->dpy, False);
	char err[256];
	if (!backbuffer_init(&x.bb, env->dpy, x.win, vis, depth, shm, err, sizeof err) ||
	    !backbuffer_resize(&x.bb, w, h) || x.bb.shm != shm) {
		printf("  %dx%d %s: unavailable on this display\n", w, h, shm ? "MIT-SHM" : "XPutImage");
		XDestroyWindow(env->dpy, x.win);
		return;
	}
	canvas_clear(&x.bb.canvas, 0x204060);
	/* The bare reference: an image of the same size, put directly. */
	if (shm) {
		x.bare = XShmCreateImage(env->dpy, vis, (unsigned)depth, ZPixmap, NULL, &x.seg,
		                         (unsigned)w, (unsigned)h);
		x.seg.shmid = shmget(IPC_PRIVATE, (size_t)x.bare->bytes_per_line * (size_t)h,
		                     IPC_CREAT | 0600);
		x.seg.shmaddr = x.bare->data = shmat(x.seg.shmid, NULL, 0);
		x.seg.readOnly = True;
		XShmAttach(env->dpy, &x.seg);
		XSync(env->dpy, False);
		shmctl(x.seg.shmid, IPC_RMID, NULL);
	} else {
		x.bare = XCreateImage(env->dpy, vis, (unsigned)depth, ZPixmap, 0,
		                      calloc((size_t)w * (size_t)h, 4), (unsigned)w, (unsigned)h, 32, 0);
	}
	double ours, ref;
	bench_pair(do_present, do_bare, &x, &ours, &ref);
	char what[64];
	snprintf(what, sizeof what, "present %dx%d via %s", w, h, shm ? "MIT-SHM" : "XPutImage");
	bench_row(what, ours, shm ? "bare XShmPutImage+XSync" : "bare XPutImage+XSync", ref,
	          1.0, "frames/s");
	if (shm) {
		XShmDetach(env->dpy, &x.seg);
		XSync(env->dpy, False);
		shmdt(x.seg.shmaddr);
		x.bare->data = NULL;
	}
	XDestroyImage(x.bare);
	backbuffer_free(&x.bb);
	XDestroyWindow(env->dpy, x.win);
	XSync(env->dpy, False);
}

void bench_present(BenchEnv *env)
{
	bench_heading("Presenting a frame (backbuffer_present + wait + XSync)");
	present_case(env, 800, 600, true);
	present_case(env, 1920, 1080, true);
	present_case(env, 800, 600, false);
	present_case(env, 1920, 1080, false);
}

enum { NPOLY = 64 };

typedef struct {
	Canvas c;
	Display *dpy;
	Pixmap pix;
	GC gc;
	Point pts[NPOLY][16];
	XPoint xpts[NPOLY][16];
	int n[NPOLY];
	int count;
	FillRule rule;
} FillCtx;

static void do_fill(void *p)
{
	FillCtx *x = p;
	for (int i = 0; i < x->count; i++)
		poly_fill(&x->c, x->pts[i], (size_t)x->n[i], x->rule, 0xff8800 + (uint32_t)i);
}

static void do_xfill(void *p)
{
	FillCtx *x = p;
	for (int i = 0; i < x->count; i++) {
		XSetForeground(x->dpy, x->gc, 0xff8800 + (unsigned long)i);
		XFillPolygon(x->dpy, x->pix, x->gc, x->xpts[i], x->n[i], Complex, CoordModeOrigin);
	}
	XSync(x->dpy, False);
}

/* Pixels a set of polygons covers, counted with our own fill. */
static double covered(FillCtx *x)
{
	double px = 0;
	Canvas one;
	canvas_new(&one, x->c.width, x->c.height);
	for (int i = 0; i < x->count; i++) {
		canvas_clear(&one, 0);
		poly_fill(&one, x->pts[i], (size_t)x->n[i], x->rule, 1);
		for (int k = 0; k < one.width * one.height; k++)
			px += one.pixels[k];
	}
	canvas_free(&one);
	return px;
}

static void fill_case(BenchEnv *env, FillCtx *x, const char *what)
{
	for (int i = 0; i < x->count; i++)
		for (int k = 0; k < x->n[i]; k++)
			x->xpts[i][k] = (XPoint){(short)x->pts[i][k].x, (short)x->pts[i][k].y};
	XSetFillRule(env->dpy, x->gc, x->rule == POLY_EVEN_ODD ? EvenOddRule : WindingRule);
	double px = covered(x);
	double ours, ref;
	bench_pair(do_fill, do_xfill, x, &ours, &ref);
	bench_row(what, ours, "XFillPolygon on a pixmap", ref, px / 1e6, "Mpx/s");
}

/*
 * A star of many vertices (radii alternating 500 and 300 about the centre):
 * thousands of edges active on a scan line, crossing each other, where
 * sorting the crossings by insertion alone was quadratic; at a million
 * vertices, 10^8 crossings, which polyfill.c counts instead of sorting.
 * Ours only: the X server takes no request of that size.  The same star
 * with real vertices (poly_fill_f, a quarter pixel off the integer ones)
 * goes the same way since poly_fill_f shares the walk; before, it sorted
 * by insertion alone.
 */
typedef struct {
	Canvas *c;
	Point *pts;
	PointF *real;
	size_t n;
} StarCtx;

static void do_star(void *p)
{
	StarCtx *x = p;
	if (x->real)
		poly_fill_f(x->c, x->real, x->n, POLY_EVEN_ODD, 0xffffff);
	else
		poly_fill(x->c, x->pts, x->n, POLY_EVEN_ODD, 0xffffff);
}

static void star_case(Canvas *c, size_t n, bool real)
{
	StarCtx x = {c, malloc(n * sizeof(Point)), real ? malloc(n * sizeof(PointF)) : NULL, n};
	if (!x.pts || (real && !x.real)) {
		free(x.pts);
		free(x.real);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		double a = 2 * M_PI * (double)i / (double)n, r = i % 2 ? 300 : 500;
		x.pts[i] = (Point){960 + (int)lround(r * cos(a)), 540 + (int)lround(r * sin(a))};
		if (real)
			x.real[i] = (PointF){x.pts[i].x + 0.25, x.pts[i].y + 0.25};
	}
	double median, fastest, slowest;
	bench_spread(do_star, &x, &median, &fastest, &slowest);
	char label[64];
	snprintf(label, sizeof label, "star of %zu %svertices, even-odd", n, real ? "real " : "");
	printf("  %-52s %10.4g ms (%.4g..%.4g)\n", label, median * 1e3, fastest * 1e3, slowest * 1e3);
	free(x.pts);
	free(x.real);
}

void bench_polyfill(BenchEnv *env)
{
	bench_heading("Scan-line polygon fill, 1920x1080");
	FillCtx *x = calloc(1, sizeof *x);
	canvas_new_window(&x->c, 1920, 1080);
	x->dpy = env->dpy;
	x->pix = XCreatePixmap(env->dpy, RootWindow(env->dpy, env->screen), 1920, 1080, 24);
	x->gc = XCreateGC(env->dpy, x->pix, 0, NULL);

	/* One full-canvas quadrilateral. */
	x->count = 1;
	x->n[0] = 4;
	Point full[4] = {{0, 0}, {1920, 0}, {1920, 1080}, {0, 1080}};
	memcpy(x->pts[0], full, sizeof full);
	x->rule = POLY_EVEN_ODD;
	fill_case(env, x, "full-canvas quad");

	/* Large convex 12-gons. */
	x->count = 16;
	for (int i = 0; i < x->count; i++) {
		x->n[i] = 12;
		for (int k = 0; k < 12; k++) {
			double a = k * 2 * M_PI / 12 + i;
			x->pts[i][k] = (Point){960 + (int)(500 * cos(a)), 540 + (int)(500 * sin(a))};
		}
	}
	fill_case(env, x, "16 large convex 12-gons");

	/* Large 5-pointed stars, non-zero winding (self-intersecting). */
	for (int i = 0; i < x->count; i++) {
		x->n[i] = 5;
		for (int k = 0; k < 5; k++) {
			double a = k * 4 * M_PI / 5 + i * 0.1;
			x->pts[i][k] = (Point){960 + (int)(520 * sin(a)), 540 - (int)(520 * cos(a))};
		}
	}
	x->rule = POLY_NONZERO;
	fill_case(env, x, "16 large stars, non-zero");
	x->rule = POLY_EVEN_ODD;
	fill_case(env, x, "16 large stars, even-odd");
	star_case(&x->c, 30000, false);
	star_case(&x->c, 1000000, false);
	star_case(&x->c, 30000, true);
	star_case(&x->c, 1000000, true);

	XFreeGC(env->dpy, x->gc);
	XFreePixmap(env->dpy, x->pix);
	canvas_free(&x->c);
	free(x);
}
