#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "cglab/fill.h"
#include "cglab/trace_fill.h"
#include "testutil.h"

enum { BG = 0x000000, WALL = 0xffffff, PAINT = 0xff0000 };

/*
 * The reference: a breadth-first search over an explicit queue, checking the
 * definition directly (flood: the seed's colour; boundary: neither the
 * boundary nor the fill colour), with the same neighbourhoods.
 */
static void reference_fill(Canvas *c, int sx, int sy, uint32_t color, bool boundary_mode,
                           uint32_t boundary, int conn)
{
	if (!rect_contains(c->clip, sx, sy))
		return;
	uint32_t old = c->pixels[sy * c->stride + sx];
#define IN(v) (boundary_mode ? ((v) != boundary && (v) != color) : ((v) == old))
	if (!boundary_mode && old == color)
		return;
	if (!IN(old))
		return;
	size_t cap = (size_t)c->width * c->height + 1, head = 0, tail = 0;
	int *q = malloc(cap * 2 * sizeof *q);
	c->pixels[sy * c->stride + sx] = color;
	q[2 * tail] = sx, q[2 * tail + 1] = sy, tail++;
	static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
	while (head < tail) {
		int x = q[2 * head], y = q[2 * head + 1];
		head++;
		for (int k = 0; k < conn; k++) {
			int nx = x + dx[k], ny = y + dy[k];
			if (!rect_contains(c->clip, nx, ny))
				continue;
			uint32_t v = c->pixels[ny * c->stride + nx];
			if (IN(v)) {
				c->pixels[ny * c->stride + nx] = color;
				q[2 * tail] = nx, q[2 * tail + 1] = ny, tail++;
			}
		}
	}
#undef IN
	free(q);
}

typedef enum { EMPTY, NOISE, MAZE, DIAGONALS, COLUMNS, CHECKER } Kind;

/* A random test image of the given kind. */
static void make_image(Canvas *c, Kind kind, unsigned long long *seed, int percent)
{
	canvas_clear(c, BG);
	int w = c->width, h = c->height;
	switch (kind) {
	case EMPTY:
		break;
	case NOISE:
		for (int i = 0; i < w * h; i++)
			if (test_range(seed, 0, 99) < percent)
				c->pixels[i] = WALL;
		break;
	case MAZE:
		/* Walls on even rows and columns with random openings: a grid maze. */
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				if ((x % 4 == 0 || y % 4 == 0) && test_range(seed, 0, 99) < 85)
					c->pixels[y * w + x] = WALL;
		break;
	case DIAGONALS:
		/* Diagonal walls: leak-proof for 4-connectivity, open for 8. */
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				if ((x + y) % 9 == 0 || (x - y + 900) % 13 == 0)
					c->pixels[y * w + x] = WALL;
		break;
	case COLUMNS:
		/* Vertical 3-pixel corridors, some walls broken: runs like their parents'. */
		for (int y = 0; y < h; y++)
			for (int x = 3; x < w; x += 4)
				if (test_range(seed, 0, 99) < 97)
					c->pixels[y * w + x] = WALL;
		break;
	case CHECKER:
		/* Diamonds of 5 meeting at single pixels, a few of them joined or cut. */
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				if (((x + y) / 5 + (x - y + 5 * h) / 5) % 2 != (test_range(seed, 0, 99) < 3))
					c->pixels[y * w + x] = WALL;
		break;
	}
}

static void compare_with_reference(Kind kind, int percent, bool boundary_mode, bool teaching)
{
	enum { W = 97, H = 71 };
	Canvas a, b;
	canvas_new(&a, W, H);
	canvas_new(&b, W, H);
	unsigned long long seed = 1000 + (unsigned)kind * 31 + (unsigned)percent;
	for (int iter = 0; iter < 60; iter++) {
		make_image(&a, kind, &seed, percent);
		/* Some clip rectangles smaller than the canvas. */
		Rect clip = iter % 3 ? (Rect){0, 0, W, H}
		                     : (Rect){test_range(&seed, 0, 20), test_range(&seed, 0, 20),
		                              test_range(&seed, 60, W), test_range(&seed, 50, H)};
		canvas_set_clip(&a, clip);
		memcpy(b.pixels, a.pixels, W * H * 4);
		canvas_set_clip(&b, clip);
		int sx = test_range(&seed, 0, W - 1), sy = test_range(&seed, 0, H - 1);
		Connectivity conn = iter % 2 ? FILL_8 : FILL_4;
		FillOrder order = (FillOrder)(iter / 2 % FILL_ORDERS); /* the teaching fills' */
		FillStats st;
		FillStatus r;
		if (boundary_mode)
			r = teaching ? fill_boundary_teaching(&a, sx, sy, PAINT, WALL, conn, order, NULL,
			                                      NULL, &st)
			             : fill_boundary(&a, sx, sy, PAINT, WALL, conn, &st);
		else
			r = teaching ? fill_flood_teaching(&a, sx, sy, PAINT, conn, order, NULL, NULL, &st)
			             : fill_flood(&a, sx, sy, PAINT, conn, &st);
		ck_assert_int_eq(r, FILL_OK);
		reference_fill(&b, sx, sy, PAINT, boundary_mode, WALL, conn);
		long painted = 0;
		for (int i = 0; i < W * H; i++)
			painted += b.pixels[i] == PAINT;
		ck_assert_msg(memcmp(a.pixels, b.pixels, W * H * 4) == 0,
		              "kind %d iter %d seed (%d,%d) conn %d differs from the reference", kind,
		              iter, sx, sy, conn);
		ck_assert_uint_eq(st.pixels, (size_t)painted);
	}
	canvas_free(&a);
	canvas_free(&b);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * Span flood fill equals the reference search on empty, noisy, maze,
 * diagonal, corridor and checkerboard images.
 */
START_TEST(flood_equals_reference)
{
	compare_with_reference(EMPTY, 0, false, false);
	for (int p = 5; p <= 40; p += 5)
		compare_with_reference(NOISE, p, false, false);
	compare_with_reference(MAZE, 0, false, false);
	compare_with_reference(DIAGONALS, 0, false, false);
	compare_with_reference(COLUMNS, 0, false, false);
	compare_with_reference(CHECKER, 0, false, false);
}
END_TEST

/* Boundary fill equals the reference, leaving the boundary colour untouched. */
START_TEST(boundary_equals_reference)
{
	for (int p = 10; p <= 40; p += 10)
		compare_with_reference(NOISE, p, true, false);
	compare_with_reference(MAZE, 0, true, false);
	compare_with_reference(DIAGONALS, 0, true, false);
	compare_with_reference(COLUMNS, 0, true, false);
	compare_with_reference(CHECKER, 0, true, false);
}
END_TEST

/* The teaching fills reach the same images as the reference. */
START_TEST(teaching_equals_reference)
{
	compare_with_reference(NOISE, 30, false, true);
	compare_with_reference(MAZE, 0, false, true);
	compare_with_reference(DIAGONALS, 0, true, true);
	compare_with_reference(NOISE, 20, true, true);
}
END_TEST

/* A one-pixel diagonal gap: 8-connected leaks through it, 4-connected does not. */
START_TEST(diagonal_gap_leaks_for_8_only)
{
	static const char *const img[] = {
		"....#....",
		"....#....",
		"....#....",
		"...#.....",
		"..#......",
		".#.......",
		"#........",
	};
	uint32_t legend[256] = {0};
	legend['#'] = WALL;
	Canvas c;
	canvas_new(&c, 9, 7);
	canvas_from_grid(&c, img, legend);
	FillStats st;
	fill_flood(&c, 0, 0, PAINT, FILL_4, &st);
	ck_assert_uint_eq(c.pixels[6 * 9 + 8], BG); /* the other side is untouched */
	ck_assert_uint_eq(st.pixels, 4 + 4 + 4 + 3 + 2 + 1);
	canvas_from_grid(&c, img, legend);
	fill_flood(&c, 0, 0, PAINT, FILL_8, &st);
	ck_assert_uint_eq(c.pixels[6 * 9 + 8], PAINT); /* leaked through the corner */
	canvas_free(&c);
}
END_TEST

/* Boundary fill paints across other colours but stops at the boundary colour. */
START_TEST(boundary_crosses_other_colours)
{
	static const char *const img[] = {
		"#######",
		"#..g..#",
		"#.ggg.#",
		"#..g..#",
		"#######",
	};
	uint32_t legend[256] = {0};
	legend['#'] = WALL;
	legend['g'] = 0x00ff00;
	Canvas c;
	canvas_new(&c, 7, 5);
	canvas_from_grid(&c, img, legend);
	fill_boundary(&c, 1, 1, PAINT, WALL, FILL_4, NULL);
	for (int y = 1; y < 4; y++)
		for (int x = 1; x < 6; x++)
			ck_assert_uint_eq(c.pixels[y * 7 + x], PAINT);
	ck_assert_uint_eq(c.pixels[0], WALL);
	/* A flood from the same seed would have stopped at the green cross. */
	canvas_from_grid(&c, img, legend);
	fill_flood(&c, 1, 1, PAINT, FILL_4, NULL);
	ck_assert_uint_eq(c.pixels[2 * 7 + 3], 0x00ff00);
	canvas_free(&c);
}
END_TEST

/* The span fill reads each pixel about once: under 2.5 reads a pixel on an empty canvas. */
START_TEST(reads_about_once)
{
	Canvas c;
	canvas_new(&c, 500, 400);
	FillStats st;
	fill_flood(&c, 250, 200, PAINT, FILL_4, &st);
	ck_assert_uint_eq(st.pixels, 500 * 400);
	ck_assert_uint_lt(st.reads, 500 * 400 * 5 / 2);
	ck_assert_uint_le(st.max_depth, 8);
	canvas_free(&c);
}
END_TEST

/* Seeds outside the clip, and a fill to the colour already there, do nothing. */
START_TEST(trivial_seeds)
{
	Canvas c;
	canvas_new(&c, 10, 10);
	FillStats st;
	ck_assert_int_eq(fill_flood(&c, -1, 5, PAINT, FILL_4, &st), FILL_OK);
	ck_assert_uint_eq(st.pixels, 0);
	ck_assert_int_eq(fill_flood(&c, 3, 3, BG, FILL_8, &st), FILL_OK);
	ck_assert_uint_eq(st.pixels, 0);
	canvas_set_clip(&c, (Rect){2, 2, 5, 3}); /* one scan line */
	fill_flood(&c, 3, 2, PAINT, FILL_8, &st);
	ck_assert_uint_eq(st.pixels, 3);
	ck_assert_int_eq(fill_boundary(&c, 100000, -7, PAINT, WALL, FILL_4, &st), FILL_OK);
	canvas_free(&c);
}
END_TEST

typedef struct {
	int n;
	size_t max_depth;
	int first_x, first_y, second_x, second_y;
} Order;

static void record(void *ctx, int x, int y, size_t depth)
{
	Order *o = ctx;
	if (o->n == 0)
		o->first_x = x, o->first_y = y;
	if (o->n == 1)
		o->second_x = x, o->second_y = y;
	o->n++;
	if (depth > o->max_depth)
		o->max_depth = depth;
}

/* The teaching fill goes right first, as the textbook recursion does, and reports its depth. */
START_TEST(teaching_order_and_depth)
{
	Canvas c;
	canvas_new(&c, 30, 20);
	Order o = {0};
	FillStats st;
	fill_flood_teaching(&c, 10, 10, PAINT, FILL_4, FILL_ORDER_FLOOD, record, &o, &st);
	ck_assert_int_eq(o.n, 600);
	ck_assert(o.first_x == 10 && o.first_y == 10);
	ck_assert(o.second_x == 11 && o.second_y == 10);
	ck_assert_uint_eq(o.max_depth, st.max_depth);
	ck_assert_uint_gt(st.max_depth, 100); /* the recursion goes deep */
	canvas_free(&c);
}
END_TEST

/* A pixel the teaching fill set and the depth it was set at. */
typedef struct {
	int x, y;
	size_t depth;
} Visit;

typedef struct {
	Visit v[16];
	int n;
} Visits;

static void keep(void *ctx, int x, int y, size_t depth)
{
	Visits *o = ctx;
	if (o->n < 16)
		o->v[o->n] = (Visit){x, y, depth};
	o->n++;
}

/* A 7x7 canvas of WALL with the n pixels px BG: the region, walled on every side. */
static void walled_region(Canvas *c, const Point *px, int n)
{
	ck_assert(canvas_new(c, 7, 7));
	canvas_clear(c, WALL);
	for (int i = 0; i < n; i++)
		c->pixels[px[i].y * c->stride + px[i].x] = BG;
}

/*
 * Fills the region from seed with the flood and the boundary teaching fills
 * and the seed-fill stepper (trace_fill.h, the Fill lab's table), trying
 * neighbours in order, and asserts each visits exactly want, in order, at
 * want's depths.
 */
static void visits_in_order(const Point *region, int n, Point seed, Connectivity conn,
                            FillOrder order, const Visit *want)
{
	for (int kind = 0; kind < 3; kind++) {
		static const char *const names[] = {"flood", "boundary", "stepper"};
		Canvas c;
		walled_region(&c, region, n);
		Visits got = {0};
		if (kind == 0) {
			fill_flood_teaching(&c, seed.x, seed.y, PAINT, conn, order, keep, &got, NULL);
		} else if (kind == 1) {
			fill_boundary_teaching(&c, seed.x, seed.y, PAINT, WALL, conn, order, keep, &got,
			                       NULL);
		} else {
			SeedTrace t;
			ck_assert(seed_trace_init(&t, &c, seed.x, seed.y, PAINT, false, WALL, conn, order));
			SeedStep st;
			while (seed_trace_next(&t, &st))
				keep(&got, st.pixel.x, st.pixel.y, st.depth);
			seed_trace_free(&t);
		}
		const char *ow = fill_orders[order].word;
		ck_assert_msg(got.n == n, "%s, %d-connected, %s: %d pixels set, not %d", names[kind],
		              (int)conn, ow, got.n, n);
		for (int i = 0; i < n; i++)
			ck_assert_msg(got.v[i].x == want[i].x && got.v[i].y == want[i].y &&
			                  got.v[i].depth == want[i].depth,
			              "%s, %d-connected, %s: pixel %d is (%d, %d) at depth %zu, the book's "
			              "(%d, %d) at depth %zu",
			              names[kind], (int)conn, ow, i + 1, got.v[i].x, got.v[i].y, got.v[i].depth,
			              want[i].x, want[i].y, want[i].depth);
		canvas_free(&c);
	}
}

/*
 * The textbook's order of neighbours, worked by hand on two small regions.
 * Hearn & Baker's boundaryFill4 recurses on (x+1, y), (x-1, y), (x, y+1),
 * (x, y-1) -- right, left, down, up, y down the screen -- and the 8-connected
 * fill then on (x+1, y+1), (x-1, y+1), (x+1, y-1), (x-1, y-1).
 *
 * A 3x3 block, x and y 2..4, filled 4-connected from its centre (3, 3):
 *   (3,3) sets, tries right: (4,3) sets (depth 2);
 *   (4,3): right (5,3) wall, left (3,3) done, down: (4,4) sets (3);
 *   (4,4): right wall, left: (3,4) sets (4);
 *   (3,4): right done, left: (2,4) sets (5);
 *   (2,4): right done, left wall, down wall, up: (2,3) sets (6);
 *   (2,3): right (3,3) done, left wall, down done, up: (2,2) sets (7);
 *   (2,2): right: (3,2) sets (8);
 *   (3,2): right: (4,2) sets (9); then every frame returns.
 * One chain, 9 deep.  Up before down would go (4,3), (4,2), (3,2), ...;
 * left before right (2,3), ...
 *
 * An X of five pixels, the centre (3, 3) and its four diagonal neighbours,
 * filled 8-connected from the centre: the four straight neighbours are wall,
 * so the diagonals are tried in the book's order, each a leaf at depth 2:
 * (4,4), (2,4), (4,2), (2,2).
 */
START_TEST(teaching_order_worked_by_hand)
{
	static const Point block[] = {{2, 2}, {3, 2}, {4, 2}, {2, 3}, {3, 3},
	                              {4, 3}, {2, 4}, {3, 4}, {4, 4}};
	static const Visit block4[] = {{3, 3, 1}, {4, 3, 2}, {4, 4, 3}, {3, 4, 4}, {2, 4, 5},
	                               {2, 3, 6}, {2, 2, 7}, {3, 2, 8}, {4, 2, 9}};
	visits_in_order(block, 9, (Point){3, 3}, FILL_4, FILL_ORDER_FLOOD, block4);
	static const Point cross[] = {{3, 3}, {2, 2}, {4, 2}, {2, 4}, {4, 4}};
	static const Visit cross8[] = {{3, 3, 1}, {4, 4, 2}, {2, 4, 2}, {4, 2, 2}, {2, 2, 2}};
	visits_in_order(cross, 5, (Point){3, 3}, FILL_8, FILL_ORDER_FLOOD, cross8);
}
END_TEST

/*
 * The regions that tell the orders apart, worked by hand: a plus and the X
 * above, each pixel of the plus a neighbour of its centre and of no other
 * pixel 4-connected, so each is a leaf at depth 2 and the pixels come in
 * the order the centre tries them.
 *
 * The plus, the centre (3, 3) and (4, 3), (2, 3), (3, 4), (3, 2):
 *   manual-flood (FloodFill4: x+1, x-1, y+1, y-1), 4-connected:
 *     (3,3); (4,3), (2,3), (3,4), (3,2), each at depth 2;
 *   manual-boundary (boundaryFill4: x+1, y+1, x-1, y-1), 4-connected:
 *     (3,3); (4,3), (3,4), (2,3), (3,2).
 * 8-connected the arms touch at their corners, so the plus becomes a chain:
 *   manual-flood (then x+1 y+1, x-1 y+1, x+1 y-1, x-1 y-1):
 *     (3,3) 1; right (4,3) 2; its edges are wall or done, right-down
 *     (5,4) wall, left-down (3,4) 3; its edges done or wall, right-down,
 *     left-down wall, right-up (4,3) done, left-up (2,3) 4; its right-up
 *     (3,2) 5;
 *   manual-boundary (boundaryFill8: then x-1 y-1, x-1 y+1, x+1 y-1,
 *     x+1 y+1): (3,3) 1; right (4,3) 2; its left-up (3,2) 3; its edges
 *     wall or done, left-up (2,1) wall, left-down (2,3) 4; its left-up
 *     (1,2), left-down (1,4) wall, right-up (3,2) done, right-down (3,4) 5.
 * The X 8-connected, manual-boundary: the diagonals in boundaryFill8's
 * order, (2,2), (2,4), (4,2), (4,4), each at depth 2.
 * The 3x3 block 4-connected goes as manual-flood does: from each pixel of
 * its chain the next is the first of right, down, left, up not yet done.
 */
START_TEST(orders_worked_by_hand)
{
	static const Point plus[] = {{3, 3}, {4, 3}, {2, 3}, {3, 4}, {3, 2}};
	static const Visit flood4[] = {{3, 3, 1}, {4, 3, 2}, {2, 3, 2}, {3, 4, 2}, {3, 2, 2}};
	static const Visit boundary4[] = {{3, 3, 1}, {4, 3, 2}, {3, 4, 2}, {2, 3, 2}, {3, 2, 2}};
	static const Visit flood8[] = {{3, 3, 1}, {4, 3, 2}, {3, 4, 3}, {2, 3, 4}, {3, 2, 5}};
	static const Visit boundary8[] = {{3, 3, 1}, {4, 3, 2}, {3, 2, 3}, {2, 3, 4}, {3, 4, 5}};
	visits_in_order(plus, 5, (Point){3, 3}, FILL_4, FILL_ORDER_FLOOD, flood4);
	visits_in_order(plus, 5, (Point){3, 3}, FILL_4, FILL_ORDER_BOUNDARY, boundary4);
	visits_in_order(plus, 5, (Point){3, 3}, FILL_8, FILL_ORDER_FLOOD, flood8);
	visits_in_order(plus, 5, (Point){3, 3}, FILL_8, FILL_ORDER_BOUNDARY, boundary8);
	static const Point cross[] = {{3, 3}, {2, 2}, {4, 2}, {2, 4}, {4, 4}};
	static const Visit cross8[] = {{3, 3, 1}, {2, 2, 2}, {2, 4, 2}, {4, 2, 2}, {4, 4, 2}};
	visits_in_order(cross, 5, (Point){3, 3}, FILL_8, FILL_ORDER_BOUNDARY, cross8);
	static const Point block[] = {{2, 2}, {3, 2}, {4, 2}, {2, 3}, {3, 3},
	                              {4, 3}, {2, 4}, {3, 4}, {4, 4}};
	static const Visit block4[] = {{3, 3, 1}, {4, 3, 2}, {4, 4, 3}, {3, 4, 4}, {2, 4, 5},
	                               {2, 3, 6}, {2, 2, 7}, {3, 2, 8}, {4, 2, 9}};
	visits_in_order(block, 9, (Point){3, 3}, FILL_4, FILL_ORDER_BOUNDARY, block4);
}
END_TEST

/* Builds a serpentine maze of 1-pixel walls with 3-pixel corridors. */
static void serpentine(Canvas *c)
{
	canvas_clear(c, BG);
	for (int y = 3; y < c->height; y += 4) {
		canvas_fill_rect(c, (Rect){0, y, c->width, y + 1}, WALL);
		int gap = (y / 4) % 2 ? 0 : c->width - 3;
		canvas_fill_rect(c, (Rect){gap, y, gap + 3, y + 1}, BG);
	}
}

/*
 * A 4096x4096 region fills with the C stack limited to 256 KiB: the empty
 * canvas, a serpentine maze (the deepest span stack), with both fills.
 */
START_TEST(huge_region_small_stack)
{
	struct rlimit rl = {256 * 1024, 256 * 1024};
	ck_assert_int_eq(setrlimit(RLIMIT_STACK, &rl), 0);
	Canvas c;
	ck_assert(canvas_new(&c, 4096, 4096));
	FillStats st;
	ck_assert_int_eq(fill_flood(&c, 2000, 2000, PAINT, FILL_8, &st), FILL_OK);
	ck_assert_uint_eq(st.pixels, 4096u * 4096u);
	serpentine(&c);
	ck_assert_int_eq(fill_flood(&c, 0, 0, PAINT, FILL_4, &st), FILL_OK);
	ck_assert_uint_eq(st.pixels, 4096u * 4096u - 1024u * (4096u - 3u));
	canvas_clear(&c, BG);
	ck_assert_int_eq(fill_boundary_teaching(&c, 1, 1, PAINT, WALL, FILL_4, FILL_ORDER_FLOOD, NULL,
	                                        NULL, &st),
	                 FILL_OK);
	ck_assert_uint_eq(st.pixels, 4096u * 4096u);
	canvas_free(&c);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("fill");
	TCase *t = tcase_create("reference");
	tcase_add_test(t, flood_equals_reference);
	tcase_add_test(t, boundary_equals_reference);
	tcase_add_test(t, teaching_equals_reference);
	suite_add_tcase(s, t);
	t = tcase_create("rules");
	tcase_add_test(t, diagonal_gap_leaks_for_8_only);
	tcase_add_test(t, boundary_crosses_other_colours);
	tcase_add_test(t, reads_about_once);
	tcase_add_test(t, trivial_seeds);
	tcase_add_test(t, teaching_order_and_depth);
	tcase_add_test(t, teaching_order_worked_by_hand);
	tcase_add_test(t, orders_worked_by_hand);
	suite_add_tcase(s, t);
	t = tcase_create("limits");
	tcase_add_test(t, huge_region_small_stack);
	suite_add_tcase(s, t);
	return s;
}
