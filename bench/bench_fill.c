/*
 * Benchmarks of the flood fill beside OpenCV's cv::floodFill on the same
 * image from the same seed (when OpenCV was found at configure time), and on
 * the empty canvas beside memset of a buffer of the same size.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/fill.h"
#include "bench.h"
#ifdef CGBENCH_OPENCV
#include "cvfill.h"
#endif

enum { W = 1920, H = 1080, WALL = 0xffffff };

typedef struct {
	Canvas c;
	int seed_x, seed_y;
	uint32_t colour, cv_colour; /* alternate, so every run recolours the same region */
	FillStats stats;
	Connectivity conn;
	int value;
#ifdef CGBENCH_OPENCV
	CvFill *cv;
	long cv_area;
#endif
} Ctx;

static void do_flood(void *p)
{
	Ctx *x = p;
	x->colour = x->colour == 0x102030 ? 0x304050 : 0x102030;
	fill_flood(&x->c, x->seed_x, x->seed_y, x->colour, x->conn, &x->stats);
}

static void do_memset(void *p)
{
	Ctx *x = p;
	x->value ^= 1;
	/* A scratch buffer of the same size: the canvas keeps its region. */
	static uint32_t *scratch;
	if (!scratch)
		scratch = malloc((size_t)W * H * 4);
	memset(scratch, x->value, (size_t)W * H * 4);
}

#ifdef CGBENCH_OPENCV
static void do_cv(void *p)
{
	Ctx *x = p;
	x->cv_colour = x->cv_colour == 0x102030 ? 0x304050 : 0x102030;
	x->cv_area = cvfill_run(x->cv, x->seed_x, x->seed_y, x->cv_colour, (int)x->conn);
}
#endif

/* One shape, 4- and 8-connected: beside cv::floodFill, and (empty) beside memset. */
static void run_shape(Ctx *x, const char *what, bool with_memset)
{
	static const Connectivity conns[2] = {FILL_4, FILL_8};
	Canvas saved;
	canvas_new_window(&saved, W, H);
	size_t bytes = (size_t)saved.stride * H * 4;
	memcpy(saved.pixels, x->c.pixels, bytes);
	for (int k = 0; k < 2; k++) {
		memcpy(x->c.pixels, saved.pixels, bytes);
		x->conn = conns[k];
		x->colour = x->cv_colour = 0;
		do_flood(x);
		size_t px = x->stats.pixels;
		char label[80];
		double ours = 0, ref = 0;
		snprintf(label, sizeof label, "%s, %d-conn. (%zu px)", what, (int)x->conn, px);
#ifdef CGBENCH_OPENCV
		x->cv = cvfill_new(saved.pixels, W, H, saved.stride);
		do_cv(x);
		bench_pair(do_flood, do_cv, x, &ours, &ref);
		bench_row(label, ours, "cv::floodFill", ref, (double)px / 1e6, "Mpx/s");
		if ((size_t)x->cv_area != px)
			printf("  (cv::floodFill filled %ld pixels, not the same region)\n", x->cv_area);
		cvfill_free(x->cv);
#else
		printf("  %-52s %10.4g Mpx/s\n", label, (double)px / bench_median(do_flood, x) / 1e6);
#endif
		if (with_memset) {
			bench_pair(do_flood, do_memset, x, &ours, &ref);
			/* The reference's rate counts every pixel of the buffer. */
			snprintf(label, sizeof label, "%s, %d-conn., pixel rate", what, (int)x->conn);
			bench_row_rates(label, (double)px / ours, "memset of the canvas",
			                (double)W * H / ref, "Mpx/s");
		}
	}
	canvas_free(&saved);
}

static void wall(Canvas *c, int x0, int y0, int x1, int y1)
{
	canvas_fill_rect(c, (Rect){x0, y0, x1, y1}, WALL);
}

/* A serpentine of 3-pixel horizontal corridors: 1-pixel walls every 4 rows, alternate gaps. */
static void horizontal_maze(Canvas *c)
{
	canvas_clear(c, 0);
	for (int y = 3; y < H; y += 4) {
		int gap = (y / 4) % 2 ? 0 : W - 3;
		wall(c, 0, y, gap, y + 1);
		wall(c, gap + 3, y, W, y + 1);
	}
}

/* The same serpentine turned upright: 1-pixel walls every 4 columns, 1080 pixels tall. */
static void vertical_maze(Canvas *c)
{
	canvas_clear(c, 0);
	for (int x = 3; x < W; x += 4) {
		int gap = (x / 4) % 2 ? 0 : H - 3;
		wall(c, x, 0, x + 1, gap);
		wall(c, x, gap + 3, x + 1, H);
	}
}

/* 30 percent of the pixels are walls, at random. */
static void noise(Canvas *c)
{
	unsigned long long s = 99;
	canvas_clear(c, 0);
	for (int i = 0; i < W * H; i++) {
		s ^= s >> 12;
		s ^= s << 25;
		s ^= s >> 27;
		if ((s * 2685821657736338717ULL) >> 33 < (1ULL << 31) * 3 / 10)
			c->pixels[(i / W) * c->stride + i % W] = WALL;
	}
	c->pixels[0] = 0;
}

/*
 * A checkerboard turned 45 degrees: diamonds between the diagonals
 * x + y = 9i and x - y = 9j, alternately black and white.  Diamonds of one
 * colour meet at single pixels (the odd size puts such contacts both side by
 * side and one above the other), so the region is about half the canvas,
 * reached through one-pixel necks, in runs of 1 to 9 pixels.
 */
static void diagonal_checkerboard(Canvas *c)
{
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			c->pixels[y * c->stride + x] = ((x + y) / 9 + (x - y + 9 * H) / 9) % 2 ? WALL : 0;
}

/* A square spiral: a 3-pixel corridor between 1-pixel walls, from the top-left corner inwards. */
static void spiral(Canvas *c)
{
	canvas_clear(c, 0);
	int l = 0, t = 0, r = W - 1, b = H - 1, from = 0;
	while (r - l >= 8 && b - t >= 8) {
		wall(c, from, t, r + 1, t + 1);     /* top, left to right */
		wall(c, r, t, r + 1, b + 1);        /* right, downwards */
		wall(c, l, b, r + 1, b + 1);        /* bottom */
		wall(c, l, t + 4, l + 1, b + 1);    /* left, up to the next turn */
		from = l;
		l += 4, t += 4, r -= 4, b -= 4;
	}
}

void bench_fill(BenchEnv *env)
{
	(void)env;
	Ctx x = {.seed_x = 1, .seed_y = 1};
	canvas_new_window(&x.c, W, H);
#ifdef CGBENCH_OPENCV
	bench_heading("Flood fill on 1920x1080 (ratio = cv::floodFill's time / ours, same image, 8UC3)");
#else
	bench_heading("Flood fill on 1920x1080 (built without OpenCV: no peer)");
#endif
	canvas_clear(&x.c, 0);
	run_shape(&x, "empty canvas", true);
	horizontal_maze(&x.c);
	run_shape(&x, "horizontal 3-px corridors", false);
	vertical_maze(&x.c);
	run_shape(&x, "vertical 3-px corridors", false);
	noise(&x.c);
	x.seed_x = x.seed_y = 0;
	run_shape(&x, "30% noise", false);
	diagonal_checkerboard(&x.c);
	run_shape(&x, "diagonal checkerboard", false);
	spiral(&x.c);
	x.seed_x = 1, x.seed_y = 2;
	run_shape(&x, "spiral", false);
	canvas_free(&x.c);
}
