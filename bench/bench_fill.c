/* Benchmarks of the seed fills beside memset of the same buffer. */

#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "cglab/fill.h"
#include "bench.h"

enum { W = 1920, H = 1080, WALL = 0xffffff };

typedef struct {
	Canvas c;
	int seed_x, seed_y;
	uint32_t colour; /* alternates, so every run recolours the same region */
	FillStats stats;
	Connectivity conn;
	int value;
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

static void run_case(Ctx *x, const char *what)
{
	double ours, ref;
	do_flood(x);
	size_t px = x->stats.pixels;
	bench_pair(do_flood, do_memset, x, &ours, &ref);
	/* The reference's rate counts every pixel of the buffer. */
	char label[80];
	snprintf(label, sizeof label, "%s (%zu px)", what, px);
	bench_row_rates(label, (double)px / ours, "memset of the canvas", (double)W * H / ref,
	                "Mpx/s");
}

void bench_fill(BenchEnv *env)
{
	(void)env;
	Ctx x = {.seed_x = 5, .seed_y = 5, .conn = FILL_4};
	canvas_new(&x.c, W, H);
	bench_heading("Flood fill on 1920x1080 (pixel rates; ratio = ours / memset's)");
	run_case(&x, "empty canvas, 4-connected");
	x.conn = FILL_8;
	run_case(&x, "empty canvas, 8-connected");

	/* A serpentine maze: 1-pixel walls every 4 rows, 3-pixel corridors, alternate gaps. */
	canvas_clear(&x.c, 0);
	for (int y = 3; y < H; y += 4) {
		canvas_fill_rect(&x.c, (Rect){0, y, W, y + 1}, WALL);
		int gap = (y / 4) % 2 ? 0 : W - 3;
		canvas_fill_rect(&x.c, (Rect){gap, y, gap + 3, y + 1}, 0);
	}
	x.conn = FILL_4;
	x.seed_x = x.seed_y = 0;
	run_case(&x, "serpentine maze, 3-px corridors");

	/* 30 percent noise: the region connected to the seed. */
	unsigned long long s = 99;
	canvas_clear(&x.c, 0);
	for (int i = 0; i < W * H; i++) {
		s ^= s >> 12;
		s ^= s << 25;
		s ^= s >> 27;
		if ((s * 2685821657736338717ULL) >> 33 < (1ULL << 31) * 3 / 10)
			x.c.pixels[i] = WALL;
	}
	x.c.pixels[0] = 0;
	run_case(&x, "30% noise, 4-connected");
	canvas_free(&x.c);
}
