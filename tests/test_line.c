#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/line.h"
#include "core/line_segments.h"
#include "cglab/line_dda_acc.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A gentle slope: the exact staircase, both endpoints lit. */
START_TEST(staircase)
{
	Canvas c;
	canvas_new(&c, 6, 3);
	line_draw(&c, 0, 0, 5, 2, 1);
	/* y = 2x/5: 0, .4, .8, 1.2, 1.6, 2 rounds to 0 0 1 1 2 2. */
	static const char *const want[] = {"##....", "..##..", "....##"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* Ties (an exact half) step diagonally, away from the start. */
START_TEST(ties_step_diagonally)
{
	Canvas c;
	canvas_new(&c, 5, 2);
	line_draw(&c, 0, 0, 4, 1, 1); /* y = x/4: .5 at x = 2 rounds up */
	static const char *const want[] = {"##...", "..###"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* A single point, a horizontal and a vertical line. */
START_TEST(degenerate_and_axis_lines)
{
	Canvas c;
	canvas_new(&c, 4, 4);
	line_draw(&c, 2, 1, 2, 1, 1);
	line_draw(&c, 0, 3, 3, 3, 1);
	line_draw(&c, 0, 0, 0, 2, 1);
	static const char *const want[] = {"#...", "#.#.", "#...", "####"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* Random lines light the same pixels whichever endpoint comes first. */
START_TEST(direction_independent)
{
	Canvas a, b;
	canvas_new(&a, 64, 64);
	canvas_new(&b, 64, 64);
	unsigned long long seed = 99;
	for (int i = 0; i < 2000; i++) {
		int x0 = test_range(&seed, -10, 73), y0 = test_range(&seed, -10, 73);
		int x1 = test_range(&seed, -10, 73), y1 = test_range(&seed, -10, 73);
		canvas_clear(&a, 0);
		canvas_clear(&b, 0);
		line_draw(&a, x0, y0, x1, y1, 1);
		line_draw(&b, x1, y1, x0, y0, 1);
		ck_assert_msg(memcmp(a.pixels, b.pixels, 64 * 64 * 4) == 0, "(%d,%d)-(%d,%d)", x0, y0,
		              x1, y1);
	}
	canvas_free(&a);
	canvas_free(&b);
}
END_TEST

/*
 * Draws lines random lines with draw, their ends up to margin outside a
 * side x side canvas, unclipped and clipped to a random rectangle holding
 * the centre: the clipped picture must be exactly the unclipped one's
 * visible subset.
 */
static void expect_clip_is_subset(void (*draw)(Canvas *, int, int, int, int, uint32_t),
                                  int side, int margin, unsigned long long seed, int lines)
{
	Canvas big, small;
	canvas_new(&big, side, side);
	canvas_new(&small, side, side);
	int lo = -margin, hi = side + margin;
	for (int i = 0; i < lines; i++) {
		int x0 = test_range(&seed, lo, hi), y0 = test_range(&seed, lo, hi);
		int x1 = test_range(&seed, lo, hi), y1 = test_range(&seed, lo, hi);
		Rect clip = {test_range(&seed, 0, side / 2), test_range(&seed, 0, side / 2),
		             test_range(&seed, side / 2, side), test_range(&seed, side / 2, side)};
		canvas_clear(&big, 0);
		canvas_clear(&small, 0);
		draw(&big, x0, y0, x1, y1, 1);
		canvas_set_clip(&small, clip);
		draw(&small, x0, y0, x1, y1, 1);
		/* Mask the unclipped picture by the clip rectangle and compare whole. */
		for (int y = 0; y < side; y++)
			for (int x = 0; x < side; x++)
				if (!rect_contains(clip, x, y))
					big.pixels[y * side + x] = 0;
		ck_assert_msg(memcmp(big.pixels, small.pixels, (size_t)side * side * 4) == 0,
		              "(%d,%d)-(%d,%d) clipped to [%d,%d)x[%d,%d)", x0, y0, x1, y1, clip.x0,
		              clip.x1, clip.y0, clip.y1);
	}
	canvas_free(&big);
	canvas_free(&small);
}

/* Clipping keeps exactly the visible subset of the unclipped line's pixels. */
START_TEST(clip_is_exact_subset)
{
	expect_clip_is_subset(line_draw, 160, 40, 5, 3000);
}
END_TEST

/* A line from far away lights the same visible pixels as the exact walk. */
START_TEST(far_endpoints_exact)
{
	/* Count the visible pixels of a long line with the visitor. */
	Canvas c;
	canvas_new(&c, 100, 100);
	line_draw(&c, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 1);
	/* The diagonal: every (i, i) visible, nothing else. */
	int bad = -1;
	for (int i = 0; i < 100 * 100 && bad < 0; i++)
		if (c.pixels[i] != (i % 100 == i / 100 ? 1u : 0u))
			bad = i;
	ck_assert_msg(bad < 0, "pixel (%d,%d) is %u", bad % 100, bad / 100, bad < 0 ? 0 : c.pixels[bad]);
	canvas_clear(&c, 0);
	line_draw(&c, -1000000000, 50, 1000000000, 50, 1);
	for (int x = 0; x < 100; x++)
		ck_assert_uint_eq(c.pixels[50 * 100 + x], 1);
	line_draw(&c, INT_MIN, INT_MAX, INT_MAX, INT_MIN, 2);
	line_draw(&c, 0, 4000, 50, -4000, 3);
	canvas_free(&c);
}
END_TEST

typedef struct {
	int n;
	bool seen[64];
	int first_x, first_y;
	int64_t first_i;
} Visit;

static void visit(void *ctx, int x, int y, int64_t i)
{
	Visit *v = ctx;
	ck_assert(i >= 0 && i < 64 && !v->seen[i]);
	v->seen[i] = true;
	if (i == 0)
		v->first_x = x, v->first_y = y;
	v->n++;
}

/* The visitor sees max(|dx|, |dy|) + 1 pixels, indexed 0..n from the first endpoint. */
START_TEST(walk_counts)
{
	Visit v = {0};
	int64_t n = line_walk((Rect){-1000, -1000, 1000, 1000}, 10, 20, -30, 5, visit, &v);
	ck_assert_int_eq(n, 41);
	ck_assert_int_eq(v.n, 41);
	for (int i = 0; i <= 40; i++)
		ck_assert(v.seen[i]);
	ck_assert(v.first_x == 10 && v.first_y == 20);
}
END_TEST

/* The pixels a walk visits, each checked against the exact midpoint rule. */
typedef struct {
	int x0, y0, x1, y1; /* the line, x-major or y-major as xmajor says */
	bool xmajor;
	int64_t n;
	int wrong_x, wrong_y; /* the first visited pixel off the line, if any */
	bool wrong;
} Exact;

static void visit_exact(void *ctx, int x, int y, int64_t i)
{
	Exact *e = ctx;
	(void)i;
	int64_t a0 = e->xmajor ? e->x0 : e->y0, b0 = e->xmajor ? e->y0 : e->x0;
	int64_t da = (e->xmajor ? e->x1 : e->y1) - a0, db = (e->xmajor ? e->y1 : e->x1) - b0;
	int64_t a = e->xmajor ? x : y, b = e->xmajor ? y : x;
	/* b = b0 + floor((2 |db| (a - a0) + |da|) / 2|da|) * sign(db), |db| = 1 here. */
	int64_t step = (2 * (a - a0) + da) / (2 * da);
	if (b != b0 + (db < 0 ? -step : step) && !e->wrong)
		e->wrong = true, e->wrong_x = x, e->wrong_y = y;
	e->n++;
}

/*
 * The walk's clip in closed form, where the clip is taller than 2^31 and the
 * line rises one pixel over 2^32: the quotient for the far edge of the clip
 * is near 2^64 and does not fit int64_t (it used to wrap, and nothing was
 * drawn).  The 100 visible pixels, each on the line.
 */
START_TEST(walk_tall_clip_nearly_flat_line)
{
	const struct {
		Rect clip;
		int x0, y0, x1, y1;
		bool xmajor;
	} lines[] = {
		{{0, INT_MIN, 100, INT_MAX}, INT_MIN, INT_MIN, INT_MAX, INT_MIN + 1, true},
		{{0, INT_MIN, 100, INT_MAX}, INT_MIN, INT_MAX, INT_MAX, INT_MAX - 1, true},
		{{0, INT_MIN, 100, INT_MAX}, INT_MAX, INT_MAX - 1, INT_MIN, INT_MAX, true},
		{{INT_MIN, 0, INT_MAX, 100}, INT_MIN, INT_MIN, INT_MIN + 1, INT_MAX, false},
	};
	for (size_t k = 0; k < sizeof lines / sizeof lines[0]; k++) {
		Exact e = {lines[k].x0, lines[k].y0, lines[k].x1, lines[k].y1, lines[k].xmajor, 0, 0, 0, false};
		int64_t n = line_walk(lines[k].clip, e.x0, e.y0, e.x1, e.y1, visit_exact, &e);
		ck_assert_msg(n == 100 && e.n == 100, "line %zu: %lld pixels visited, not 100", k,
		              (long long)e.n);
		ck_assert_msg(!e.wrong, "line %zu: (%d, %d) is off the line", k, e.wrong_x, e.wrong_y);
	}
}
END_TEST

typedef struct {
	Canvas *c;
} Visitor;

static void visit_set(void *ctx, int x, int y, int64_t i)
{
	Visitor *v = ctx;
	(void)i;
	v->c->pixels[y * v->c->stride + x] = 1;
}

typedef struct {
	int64_t minor[512]; /* minor coordinate at each step i */
	bool xmajor;
} Trace;

static void trace(void *ctx, int x, int y, int64_t i)
{
	Trace *t = ctx;
	t->minor[i] = t->xmajor ? y : x;
}

/* DDA and Bresenham differ by at most one pixel on the minor axis, at every step. */
START_TEST(dda_within_one_of_bresenham)
{
	unsigned long long seed = 11;
	Rect all = {-1000, -1000, 1000, 1000};
	long differing = 0;
	for (int k = 0; k < 5000; k++) {
		int x0 = test_range(&seed, -200, 200), y0 = test_range(&seed, -200, 200);
		int x1 = test_range(&seed, -200, 200), y1 = test_range(&seed, -200, 200);
		Trace a, b;
		a.xmajor = b.xmajor = llabs(x1 - x0) >= llabs(y1 - y0);
		int64_t n = line_steps(x0, y0, x1, y1);
		ck_assert_int_eq(line_walk(all, x0, y0, x1, y1, trace, &a), n + 1);
		ck_assert_int_eq(line_dda_walk(all, x0, y0, x1, y1, trace, &b), n + 1);
		for (int64_t i = 0; i <= n; i++) {
			ck_assert_int_le(llabs(a.minor[i] - b.minor[i]), 1);
			differing += a.minor[i] != b.minor[i];
		}
		/* Both light both endpoints. */
		ck_assert_int_eq(b.minor[0], a.xmajor ? y0 : x0);
		ck_assert_int_eq(b.minor[n], a.xmajor ? y1 : x1);
	}
	ck_assert_int_gt(differing, 0); /* they do differ somewhere: ties round differently */
}
END_TEST

typedef struct {
	Point p[256];
	int n;
} Steps;

static void step_collect(void *ctx, int x, int y, int64_t i)
{
	Steps *s = ctx;
	(void)i;
	if (s->n < 256)
		s->p[s->n++] = (Point){x, y};
}

/*
 * The DDA is the exact rounding, every line with both ends on the 0..100
 * grid from four starts (each end point of the grid as the far end): the
 * oracle is the rational inequality b - 1/2 <= b0 + i db / n < b + 1/2,
 * i.e. (2b - 1) n <= 2 (b0 n + i db) < (2b + 1) n, checked in integers, so
 * a tie is decided exactly (0,0)-(22,15) lights (11, 8)).  A double slope
 * fails hundreds of these lines (planted: the old b0 + i * (db / n)).
 */
START_TEST(dda_exact_on_the_grid)
{
	static const Point starts[] = {{0, 0}, {100, 100}, {0, 100}, {57, 33}};
	Rect all = {-1000, -1000, 1000, 1000};
	long ties = 0;
	for (size_t s = 0; s < sizeof starts / sizeof starts[0]; s++)
		for (int x1 = 0; x1 <= 100; x1++)
			for (int y1 = 0; y1 <= 100; y1++) {
				int x0 = starts[s].x, y0 = starts[s].y;
				Steps w = {.n = 0};
				int64_t n = line_steps(x0, y0, x1, y1);
				ck_assert_int_eq(line_dda_walk(all, x0, y0, x1, y1, step_collect, &w), n + 1);
				bool xmajor = abs(x1 - x0) >= abs(y1 - y0);
				int64_t sa = (xmajor ? x1 - x0 : y1 - y0) < 0 ? -1 : 1;
				int64_t a0 = xmajor ? x0 : y0, b0 = xmajor ? y0 : x0;
				int64_t db = xmajor ? y1 - y0 : x1 - x0;
				for (int64_t i = 0; i <= n; i++) {
					int64_t a = xmajor ? w.p[i].x : w.p[i].y, b = xmajor ? w.p[i].y : w.p[i].x;
					ck_assert_int_eq(a, a0 + sa * i);
					int64_t twice = 2 * (b0 * (n ? n : 1) + i * db), nn = n ? n : 1;
					if (!((2 * b - 1) * nn <= twice && twice < (2 * b + 1) * nn))
						ck_abort_msg("(%d,%d)-(%d,%d) step %lld: %lld is not the exact rounding",
						             x0, y0, x1, y1, (long long)i, (long long)b);
					ties += (2 * b - 1) * nn == twice;
				}
			}
	ck_assert_int_gt(ties, 1000);
	Steps w = {.n = 0};
	line_dda_walk(all, 0, 0, 22, 15, step_collect, &w);
	ck_assert(w.p[11].x == 11 && w.p[11].y == 8);
}
END_TEST

/*
 * The accumulating DDA is the manual's program with its float variables:
 * the oracle is that program written out here (float xInc = dx/(float)steps,
 * x += xInc, round_value(v) = floor(v + 0.5)) on random lines; on
 * (542,14)-(476,397) it plots (512, 191), the double variant (511, 191).
 */
static void manual_dda(int x1i, int y1i, int x2i, int y2i, Steps *out)
{
	double X1 = x1i, Y1 = y1i, X2 = x2i, Y2 = y2i;
	double dx = X2 - X1, dy = Y2 - Y1, steps;
	float xInc, yInc, x = (float)X1, y = (float)Y1;
	steps = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
	xInc = steps ? (float)(dx / (float)steps) : 0;
	yInc = steps ? (float)(dy / (float)steps) : 0;
	out->n = 0;
	out->p[out->n++] = (Point){(int)x, (int)y};
	for (int k = 0; k < steps && out->n < 256; k++) {
		x += xInc;
		y += yInc;
		out->p[out->n++] = (Point){(int)floor(x + 0.5), (int)floor(y + 0.5)};
	}
}

START_TEST(dda_accumulating_is_the_manuals)
{
	Rect all = {-100000, -100000, 100000, 100000};
	unsigned long long seed = 5;
	for (int k = 0; k < 3000; k++) {
		int x0 = test_range(&seed, -1000, 1000), y0 = test_range(&seed, -1000, 1000);
		int x1 = x0 + test_range(&seed, -200, 200), y1 = y0 + test_range(&seed, -200, 200);
		Steps want, got = {.n = 0};
		manual_dda(x0, y0, x1, y1, &want);
		line_dda_accumulating_walk(all, x0, y0, x1, y1, step_collect, &got);
		ck_assert_int_eq(got.n, want.n);
		for (int i = 0; i < want.n; i++)
			ck_assert(got.p[i].x == want.p[i].x && got.p[i].y == want.p[i].y);
	}
	Steps f = {.n = 0}, d = {.n = 0};
	line_dda_accumulating_walk(all, 542, 14, 476, 397, step_collect, &f);
	line_dda_accumulating_double_walk(all, 542, 14, 476, 397, step_collect, &d);
	ck_assert(f.p[177].x == 512 && f.p[177].y == 191);
	ck_assert(d.p[177].x == 511 && d.p[177].y == 191);
}
END_TEST

/* DDA ties round towards +infinity: y = x/2 at x = 1 is 0.5, drawn at 1. */
START_TEST(dda_rounding)
{
	Canvas c;
	canvas_new(&c, 3, 2);
	line_dda_draw(&c, 0, 0, 2, 1, 1);
	static const char *const want[] = {"#..", ".##"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_clear(&c, 0);
	line_dda_draw(&c, 2, 1, 0, 0, 1); /* the other way: 0.5 rounds up again */
	static const char *const back[] = {"#..", ".##"};
	ck_assert(canvas_matches_grid(&c, back, 1));
	canvas_clear(&c, 0);
	line_dda_draw(&c, 0, 1, 2, 0, 1); /* y = 1 - x/2: 0.5 at x = 1 goes to 1 */
	static const char *const down[] = {"..#", "##."};
	ck_assert(canvas_matches_grid(&c, down, 1));
	canvas_free(&c);
}
END_TEST

/* The DDA clips its walk: the visible pixels of a clipped line are a subset. */
START_TEST(dda_clip_subset)
{
	expect_clip_is_subset(line_dda_draw, 120, 60, 8, 2000);
	Canvas c;
	canvas_new(&c, 50, 50);
	line_dda_draw(&c, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 1); /* safe, and quick */
	line_dda_draw(&c, -1000000000, 7, 1000000000, 9, 1);
	canvas_free(&c);
}
END_TEST

/* Dotted lights every 4th step; dashed 8 on, 4 off; from the first endpoint. */
START_TEST(style_masks)
{
	Canvas c;
	canvas_new(&c, 26, 1);
	LinePen pen = {LINE_DOTTED, 0};
	line_styled(&c, &pen, 0, 0, 25, 0, 1);
	for (int x = 0; x < 26; x++)
		ck_assert_uint_eq(c.pixels[x], x % 4 == 0 ? 1u : 0u);
	ck_assert_int_eq(pen.phase, 25);
	canvas_clear(&c, 0);
	pen = (LinePen){LINE_DASHED, 0};
	line_styled(&c, &pen, 25, 0, 0, 0, 1); /* drawn right to left */
	for (int x = 0; x < 26; x++)
		ck_assert_uint_eq(c.pixels[x], (25 - x) % 12 < 8 ? 1u : 0u);
	canvas_free(&c);
}
END_TEST

/* The phase runs on along a polyline: two halves equal one whole line. */
START_TEST(style_phase_continues)
{
	Canvas whole, halves;
	canvas_new(&whole, 40, 10);
	canvas_new(&halves, 40, 10);
	LinePen a = {LINE_DASHED, 0}, b = {LINE_DASHED, 0};
	line_styled(&whole, &a, 0, 5, 39, 5, 1);
	line_styled(&halves, &b, 0, 5, 17, 5, 1);
	line_styled(&halves, &b, 17, 5, 39, 5, 1);
	ck_assert_int_eq(memcmp(whole.pixels, halves.pixels, 40 * 10 * 4), 0);
	ck_assert_int_eq(a.phase, b.phase);
	/* With a user mask and a diagonal polyline the lit steps keep their order. */
	LinePen u = {{LINE_DDA, 0x5u, 3, 1}, 1};
	canvas_clear(&halves, 0);
	line_styled(&halves, &u, 0, 0, 9, 9, 1);
	ck_assert_uint_eq(halves.pixels[0], 0);          /* step 0 has phase 1: off */
	ck_assert_uint_eq(halves.pixels[1 * 40 + 1], 1); /* phase 2: on */
	ck_assert_uint_eq(halves.pixels[2 * 40 + 2], 1); /* phase 3 = 0: on */
	canvas_free(&whole);
	canvas_free(&halves);
}
END_TEST

/* A wide horizontal line is the exact rectangle: width 4 covers rows y-2..y+1. */
START_TEST(wide_line_rectangle)
{
	Canvas c;
	canvas_new(&c, 12, 8);
	LinePen pen = {{LINE_BRESENHAM, 1, 1, 4}, 0};
	line_styled(&c, &pen, 2, 4, 9, 4, 1);
	for (int y = 0; y < 8; y++)
		for (int x = 0; x < 12; x++) {
			bool in = x >= 2 && x < 9 && y >= 2 && y < 6;
			ck_assert_msg(c.pixels[y * 12 + x] == (in ? 1u : 0u), "(%d,%d)", x, y);
		}
	/* A zero-length wide line is a square; far endpoints are safe. */
	canvas_clear(&c, 0);
	line_styled(&c, &pen, 5, 5, 5, 5, 1);
	ck_assert_uint_eq(c.pixels[5 * 12 + 5], 1);
	ck_assert_uint_eq(c.pixels[4 * 12 + 4], 1);
	LinePen dash = {{LINE_BRESENHAM, 0xff, 12, 15}, 0};
	line_styled(&c, &dash, INT_MIN, INT_MIN, INT_MAX, INT_MAX, 1);
	line_styled(&c, &dash, -1000000000, 3, 1000000000, 5, 1);
	canvas_free(&c);
}
END_TEST

/* A dashed wide line lights a subset of the solid wide line of equal width. */
START_TEST(wide_dashes_inside_solid)
{
	Canvas solid, dashed;
	canvas_new(&solid, 100, 100);
	canvas_new(&dashed, 100, 100);
	LinePen a = {{LINE_BRESENHAM, 1, 1, 7}, 0}, b = {{LINE_BRESENHAM, 0xff, 12, 7}, 0};
	line_styled(&solid, &a, 5, 10, 90, 80, 1);
	line_styled(&dashed, &b, 5, 10, 90, 80, 1);
	long on = 0, all = 0;
	for (int i = 0; i < 100 * 100; i++) {
		ck_assert(dashed.pixels[i] <= solid.pixels[i]);
		on += dashed.pixels[i];
		all += solid.pixels[i];
	}
	ck_assert(on > all / 2 && on < all); /* 8 of 12 steps lit */
	canvas_free(&solid);
	canvas_free(&dashed);
}
END_TEST

/*
 * A dotted line of width 4 is a row of 4 x 4 squares and a dashed one a row
 * of bars 4 wide, not hatching: each mask bit covers width steps.  On the
 * horizontal line (0,2)-(23,2) the rectangle is y in [0, 4); dotted lights
 * steps 0..3 and 16..19 (x in [0, 4) and [16, 20)); dashed (8 bits on,
 * 4 off, so 32 steps on and 16 off) lights every step, which with butt caps
 * is x in [0, 23): the far endpoint's centre is on the cap, so out.
 */
START_TEST(wide_dots_are_squares)
{
	Canvas c;
	canvas_new(&c, 24, 5);
	LinePen pen = {LINE_DOTTED, 0};
	pen.style.width = 4;
	line_styled(&c, &pen, 0, 2, 23, 2, 1);
	static const char *const dotted[] = {
		"####............####....",
		"####............####....",
		"####............####....",
		"####............####....",
		"........................",
	};
	ck_assert(canvas_matches_grid(&c, dotted, 1));
	canvas_clear(&c, 0);
	pen = (LinePen){LINE_DASHED, 0};
	pen.style.width = 4;
	line_styled(&c, &pen, 0, 2, 23, 2, 1);
	static const char *const dashed[] = {
		"#######################.",
		"#######################.",
		"#######################.",
		"#######################.",
		"........................",
	};
	ck_assert(canvas_matches_grid(&c, dashed, 1));
	canvas_free(&c);
}
END_TEST

/*
 * Regression (fuzz_raster, regression-1): a zero-length wide line a few
 * pixels from INT_MIN overflowed int while computing its square.
 */
START_TEST(regression_wide_point_near_int_min)
{
	Canvas c;
	canvas_new(&c, 8, 8);
	LinePen pen = {{LINE_BRESENHAM, 1, 1, 25}, 0};
	line_styled(&c, &pen, INT_MIN + 6, INT_MIN + 6, INT_MIN + 6, INT_MIN + 6, 1);
	line_styled(&c, &pen, INT_MAX - 3, INT_MAX - 3, INT_MAX - 3, INT_MAX - 3, 1);
	for (int i = 0; i < 64; i++)
		ck_assert_uint_eq(c.pixels[i], 0);
	canvas_free(&c);
}
END_TEST

/*
 * Regression (fuzz_raster, regression-2): a line about 2^30 pixels long
 * overflowed the 32-bit inner loop's error term; it must light the same
 * pixels as the 64-bit walk.
 */
START_TEST(regression_long_line_error_term)
{
	Canvas a, b;
	canvas_new(&a, 64, 64);
	canvas_new(&b, 64, 64);
	static const int lines[][4] = {{-1000000000, -900000000, 20, 20},
	                               {1073741000, 30, -2, 40},
	                               {-5, -1073741800, 40, 60}};
	for (int k = 0; k < 3; k++) {
		canvas_clear(&a, 0);
		canvas_clear(&b, 0);
		line_draw(&a, lines[k][0], lines[k][1], lines[k][2], lines[k][3], 1);
		Visitor v = {&b};
		line_walk(b.clip, lines[k][0], lines[k][1], lines[k][2], lines[k][3], visit_set, &v);
		ck_assert_int_eq(memcmp(a.pixels, b.pixels, 64 * 64 * 4), 0);
		long lit = 0;
		for (int i = 0; i < 64 * 64; i++)
			lit += a.pixels[i];
		ck_assert_int_gt(lit, 10);
	}
	canvas_free(&a);
	canvas_free(&b);
}
END_TEST

/* The 4-connected line adds the major-step-first corner at each diagonal step. */
START_TEST(four_connected_staircase)
{
	Canvas c;
	canvas_new(&c, 6, 3);
	line_draw4(&c, 0, 0, 5, 2, 1);
	static const char *const want[] = {"###...", "..###.", "....##"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_clear(&c, 0);
	line_draw4(&c, 5, 2, 0, 0, 1);
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/*
 * On random lines, clipped or not: the 4-connected line is a superset of
 * line_draw with exactly |dx| + |dy| + 1 pixels (one corner per minor step),
 * the same in both directions, and every pixel but the ends has an edge
 * neighbour in the line on two sides.
 */
START_TEST(four_connected_properties)
{
	unsigned long long seed = 11;
	Canvas a, b, ref;
	canvas_new(&a, 64, 48);
	canvas_new(&b, 64, 48);
	canvas_new(&ref, 64, 48);
	for (int iter = 0; iter < 1000; iter++) {
		int x0 = test_range(&seed, -20, 83), y0 = test_range(&seed, -20, 67);
		int x1 = test_range(&seed, -20, 83), y1 = test_range(&seed, -20, 67);
		canvas_clear(&a, 0);
		canvas_clear(&b, 0);
		canvas_clear(&ref, 0);
		line_draw4(&a, x0, y0, x1, y1, 1);
		line_draw4(&b, x1, y1, x0, y0, 1);
		line_draw(&ref, x0, y0, x1, y1, 1);
		ck_assert_msg(memcmp(a.pixels, b.pixels, 64 * 48 * sizeof *a.pixels) == 0,
		              "(%d,%d)-(%d,%d) depends on direction", x0, y0, x1, y1);
		int count = 0;
		for (int i = 0; i < 64 * 48; i++) {
			ck_assert(ref.pixels[i] == 0 || a.pixels[i] == 1);
			count += a.pixels[i] == 1;
		}
		bool inside = x0 >= 0 && x0 < 64 && x1 >= 0 && x1 < 64 && y0 >= 0 && y0 < 48 && y1 >= 0 && y1 < 48;
		if (!inside)
			continue;
		ck_assert_int_eq(count, abs(x1 - x0) + abs(y1 - y0) + 1);
		/* 4-connected: every lit pixel other than the endpoints has two lit edge neighbours. */
		for (int y = 0; y < 48; y++)
			for (int x = 0; x < 64; x++) {
				if (a.pixels[y * 64 + x] != 1 || (x == x0 && y == y0) || (x == x1 && y == y1))
					continue;
				int nb = (x > 0 && a.pixels[y * 64 + x - 1]) + (x < 63 && a.pixels[y * 64 + x + 1]) +
				         (y > 0 && a.pixels[(y - 1) * 64 + x]) + (y < 47 && a.pixels[(y + 1) * 64 + x]);
				ck_assert_msg(nb == 2, "(%d,%d)-(%d,%d): pixel (%d,%d) has %d edge neighbours",
				              x0, y0, x1, y1, x, y, nb);
			}
	}
	canvas_free(&a);
	canvas_free(&b);
	canvas_free(&ref);
}
END_TEST

/*
 * floor((2ab + d) / 2d), the exact ab/d rounded half up, for 0 <= a, b < 2^32
 * and 0 < d < 2^33, in 64-bit arithmetic only (no __int128, so that 32-bit
 * targets run these oracles too): with ab = qd + r (ab < 2^64 fits),
 * 2ab + d = 2qd + (2r + d) and 0 <= 2r + d < 3d, so the quotient is q, or
 * q + 1 when 2r >= d.  *rem gets (2ab + d) mod 2d.
 */
static uint64_t round_half_up(uint64_t a, uint64_t b, uint64_t d, uint64_t *rem)
{
	uint64_t p = a * b, q = p / d, r = p % d;
	if (2 * r >= d) {
		*rem = 2 * r - d;
		return q + 1;
	}
	*rem = 2 * r + d;
	return q;
}

/*
 * The documented Bresenham rule, evaluated in closed form for each major
 * coordinate of the clip: order the ends so that the major axis increases;
 * at step i the minor offset is floor((2*ady*i + dx) / (2*dx)), the exact
 * i*ady/dx rounded half away from the start.  Lights the visible pixels with
 * colour 1.  An oracle independent of the walk and of its clipping.
 */
static void rule_pixels(Canvas *c, int x0, int y0, int x1, int y1)
{
	int64_t adx = llabs((long long)x1 - x0), ady = llabs((long long)y1 - y0);
	bool xmajor = adx >= ady;
	int64_t a0 = xmajor ? x0 : y0, b0 = xmajor ? y0 : x0;
	int64_t a1 = xmajor ? x1 : y1, b1 = xmajor ? y1 : x1;
	if (a1 < a0) {
		int64_t t = a0; a0 = a1; a1 = t;
		t = b0; b0 = b1; b1 = t;
	}
	int64_t dx = a1 - a0, dminor = llabs((long long)(b1 - b0)), sy = b1 < b0 ? -1 : 1;
	Rect k = c->clip;
	int64_t alo = xmajor ? k.x0 : k.y0, ahi = xmajor ? k.x1 : k.y1;
	for (int64_t a = alo; a < ahi; a++) {
		int64_t i = a - a0;
		if (i < 0 || i > dx)
			continue;
		uint64_t rem;
		int64_t off = dx == 0 ? 0 : (int64_t)round_half_up((uint64_t)dminor, (uint64_t)i, (uint64_t)dx, &rem);
		int64_t b = b0 + sy * off;
		int64_t x = xmajor ? a : b, y = xmajor ? b : a;
		if (x >= k.x0 && x < k.x1 && y >= k.y0 && y < k.y1)
			c->pixels[y * c->stride + x] = 1;
	}
}

/* Whole buffers compared; the first difference reported with the line. */
static void expect_same(const Canvas *got, const Canvas *want, const char *what, int x0, int y0,
                        int x1, int y1)
{
	for (int y = 0; y < got->height; y++)
		for (int x = 0; x < got->width; x++)
			if (got->pixels[y * got->stride + x] != want->pixels[y * want->stride + x])
				ck_abort_msg("%s: (%d,%d)-(%d,%d) clip [%d,%d)x[%d,%d): pixel (%d,%d) is %u, "
				             "expected %u", what, x0, y0, x1, y1, got->clip.x0, got->clip.x1,
				             got->clip.y0, got->clip.y1, x, y,
				             got->pixels[y * got->stride + x], want->pixels[y * want->stride + x]);
}

/* One line three ways: line_draw's inner loops, line_walk's per-pixel walk, the rule. */
static void check_line(Canvas *c[3], Rect clip, int x0, int y0, int x1, int y1)
{
	for (int k = 0; k < 3; k++) {
		canvas_reset_clip(c[k]);
		canvas_clear(c[k], 0);
		canvas_set_clip(c[k], clip);
	}
	line_draw(c[0], x0, y0, x1, y1, 1);
	Visitor v = {c[1]};
	line_walk(c[1]->clip, x0, y0, x1, y1, visit_set, &v);
	rule_pixels(c[2], x0, y0, x1, y1);
	expect_same(c[1], c[2], "line_walk against the rule", x0, y0, x1, y1);
	expect_same(c[0], c[2], "line_draw against the rule", x0, y0, x1, y1);
}

/*
 * line_draw's inner loops (run-slice, the two-ended double step, the
 * unclipped fast path, the 64-bit loop) light exactly the pixels of the
 * per-pixel walk and of the closed-form rule: random lines of every slope
 * inside the canvas, short ones, ones on the run-slice threshold, clipped
 * ones, and ones with far and huge endpoints passing through the canvas.
 */
START_TEST(draw_matches_walk_and_rule)
{
	enum { W = 97, H = 61 };
	Canvas a, b, r;
	canvas_new(&a, W, H);
	canvas_new(&b, W, H);
	canvas_new(&r, W, H);
	Canvas *c[3] = {&a, &b, &r};
	Rect all = {0, 0, W, H};
	unsigned long long seed = 2024;
	for (int n = 0; n < 20000; n++) {
		int kind = n % 6, x0, y0, x1, y1;
		Rect clip = all;
		if (kind == 0) { /* inside: the unclipped fast path */
			x0 = test_range(&seed, 0, W - 1), y0 = test_range(&seed, 0, H - 1);
			x1 = test_range(&seed, 0, W - 1), y1 = test_range(&seed, 0, H - 1);
		} else if (kind == 1) { /* short */
			x0 = test_range(&seed, 0, W - 1), y0 = test_range(&seed, 0, H - 1);
			x1 = x0 + test_range(&seed, -16, 16), y1 = y0 + test_range(&seed, -16, 16);
		} else if (kind == 2) { /* minor length about half or a third of the major: the thresholds */
			int d = test_range(&seed, 1, 60), m = d / test_range(&seed, 2, 3) + test_range(&seed, -1, 1);
			x0 = test_range(&seed, 0, 30), y0 = test_range(&seed, 0, 30);
			bool swap = test_range(&seed, 0, 1);
			x1 = x0 + (swap ? m : d), y1 = y0 + (swap ? d : m);
			if (test_range(&seed, 0, 1)) {
				int t = x0; x0 = x1; x1 = t;
			}
		} else if (kind == 3) { /* clipped: ends outside, a random clip rectangle */
			x0 = test_range(&seed, -2 * W, 3 * W), y0 = test_range(&seed, -2 * H, 3 * H);
			x1 = test_range(&seed, -2 * W, 3 * W), y1 = test_range(&seed, -2 * H, 3 * H);
			clip = (Rect){test_range(&seed, 0, W / 2), test_range(&seed, 0, H / 2),
			              test_range(&seed, W / 2, W), test_range(&seed, H / 2, H)};
		} else { /* far: from anywhere in int to a pixel inside, or through it to its mirror */
			int px = test_range(&seed, 0, W - 1), py = test_range(&seed, 0, H - 1);
			int lim = kind == 4 ? INT_MAX : 1 << 30;
			x0 = (int)(test_rand(&seed) % (unsigned)lim) * (test_range(&seed, 0, 1) ? 1 : -1);
			y0 = (int)(test_rand(&seed) % (unsigned)lim) * (test_range(&seed, 0, 1) ? 1 : -1);
			if (kind == 4)
				x1 = px, y1 = py;
			else
				x1 = 2 * px - x0, y1 = 2 * py - y0;
		}
		check_line(c, clip, x0, y0, x1, y1);
		check_line(c, clip, x1, y1, x0, y0);
	}
	canvas_free(&a);
	canvas_free(&b);
	canvas_free(&r);
}
END_TEST

/* Walks a line drawn in colour 1, checking and erasing each pixel; *bad when one was not lit. */
typedef struct {
	Canvas *c;
	bool bad;
	int64_t n;
} Eraser;

static void visit_erase(void *ctx, int x, int y, int64_t i)
{
	Eraser *e = ctx;
	(void)i;
	uint32_t *p = &e->c->pixels[(size_t)y * (size_t)e->c->stride + (size_t)x];
	e->bad |= *p != 1;
	*p = 0;
	e->n++;
}

/*
 * Lines with long major axes inside tall, wide and square canvases (the
 * fixed-point walk's rounding argument needs majors up to 32767): each
 * lights exactly the walk's pixels, checked by walking it and erasing what
 * it lit; the canvas is empty after each erase when nothing else was lit.
 */
START_TEST(lines_long_majors)
{
	static const int sizes[3][2] = {{40, 32768}, {32768, 40}, {2048, 2048}};
	unsigned long long seed = 77;
	for (int s = 0; s < 3; s++) {
		int w = sizes[s][0], h = sizes[s][1];
		Canvas c;
		ck_assert(canvas_new(&c, w, h));
		for (int k = 0; k < 400; k++) {
			int x0 = test_range(&seed, 0, w - 1), x1 = test_range(&seed, 0, w - 1);
			int y0 = test_range(&seed, 0, h - 1), y1 = test_range(&seed, 0, h - 1);
			if (k % 8 == 0) { /* the longest: end to end */
				if (h > w)
					y0 = 0, y1 = h - 1;
				else
					x0 = 0, x1 = w - 1;
			}
			line_draw(&c, x0, y0, x1, y1, 1);
			Eraser e = {&c, false, 0};
			line_walk(c.clip, x0, y0, x1, y1, visit_erase, &e);
			bool clean = true;
			for (size_t i = 0; clean && i < (size_t)w * (size_t)h; i++)
				clean = c.pixels[i] == 0;
			ck_assert_msg(!e.bad && clean && e.n == line_steps(x0, y0, x1, y1) + 1,
			              "(%d, %d)-(%d, %d) on %dx%d: %s", x0, y0, x1, y1, w, h,
			              e.bad ? "a pixel of the walk not lit" : "a pixel off the walk lit");
		}
		canvas_free(&c);
	}
}
END_TEST

/*
 * Draws (x0, y0)-(x1, y1) in colour 1, walks it erasing what it lit, and
 * fails unless every pixel of the walk was lit and nothing else: the rows
 * the line crosses are empty afterwards.
 */
static void expect_walk_exactly(Canvas *c, int x0, int y0, int x1, int y1)
{
	line_draw(c, x0, y0, x1, y1, 1);
	Eraser e = {c, false, 0};
	line_walk(c->clip, x0, y0, x1, y1, visit_erase, &e);
	int top = y0 < y1 ? y0 : y1, bottom = y0 < y1 ? y1 : y0;
	bool clean = true;
	for (int y = top; clean && y <= bottom; y++)
		for (int x = 0; clean && x < c->width; x++)
			clean = c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] == 0;
	ck_assert_msg(!e.bad && clean, "(%d, %d)-(%d, %d) on %dx%d: %s", x0, y0, x1, y1, c->width,
	              c->height, e.bad ? "a pixel of the walk not lit" : "a pixel off the walk lit");
}

/*
 * The x-major lines that line_draw writes a run at a time in fixed-width
 * stores (runs of 2 to 32 pixels, majors from 64: core/line_runs.h), every
 * minor length for each major length from 63 to 200 and some far longer,
 * drawn both ways, rising and falling; placed in the canvas's corners, so
 * that the last run ends at the last pixel of the buffer (a store past it
 * would be caught by the sanitizers and valgrind).  The rows are packed
 * (stride = width), so a run one pixel too long shows on the next row or
 * beyond the line's end.
 */
START_TEST(runs_every_slope)
{
	enum { W = 1200, H = 160 };
	Canvas c;
	ck_assert(canvas_new(&c, W, H));
	static const int far[] = {255, 256, 511, 1000, 1199};
	for (int k = 0; k < 138 + 5; k++) {
		int n = k < 138 ? 63 + k : far[k - 138];
		for (int m = n / 33; m <= n / 2 + 1 && m < H; m++) {
			int x = W - 1 - n, y = H - 1 - m;
			expect_walk_exactly(&c, x, y, W - 1, H - 1);   /* falling, to the last pixel */
			expect_walk_exactly(&c, W - 1, H - 1, x, y);   /* the same, drawn back */
			expect_walk_exactly(&c, 0, m, n, 0);           /* rising from the left edge */
			expect_walk_exactly(&c, n, 0, 0, m);
		}
	}
	canvas_free(&c);
}
END_TEST

/*
 * line_draw_segments lights what line_draw lights, segment by segment:
 * batches of random segments, most of them steep and long enough for the
 * bands, with short, shallow, clipped and far ones among them, on canvases
 * whose height is no multiple of the band (the last band is partial), with
 * packed and padded rows and clip rectangles smaller than the canvas.
 */
START_TEST(segments_equal_line_draw)
{
	static const int sizes[3][2] = {{300, 203}, {97, 61}, {64, 1000}};
	unsigned long long seed = 4242;
	for (int k = 0; k < 6; k++) {
		int w = sizes[k % 3][0], h = sizes[k % 3][1];
		Canvas a, b;
		ck_assert(k < 3 ? canvas_new(&a, w, h) : canvas_new_window(&a, w, h));
		ck_assert(k < 3 ? canvas_new(&b, w, h) : canvas_new_window(&b, w, h));
		size_t bytes = (size_t)a.stride * (size_t)h * sizeof *a.pixels;
		for (int trial = 0; trial < 60; trial++) {
			Rect clip = trial % 3 ? (Rect){0, 0, w, h}
			                      : (Rect){test_range(&seed, 0, w / 4), test_range(&seed, 0, h / 4),
			                               test_range(&seed, w / 2, w), test_range(&seed, h / 2, h)};
			canvas_reset_clip(&a);
			canvas_reset_clip(&b);
			canvas_clear(&a, 0);
			canvas_clear(&b, 0);
			canvas_set_clip(&a, clip);
			canvas_set_clip(&b, clip);
			LineSegment segs[120];
			int n = test_range(&seed, 0, 120);
			for (int i = 0; i < n; i++) {
				LineSegment *s = &segs[i];
				int kind = test_range(&seed, 0, 9);
				s->x0 = test_range(&seed, 0, w - 1), s->y0 = test_range(&seed, 0, h - 1);
				if (kind < 6) { /* steep */
					s->y1 = test_range(&seed, 0, h - 1);
					int dy = abs(s->y1 - s->y0);
					s->x1 = dy > 0 ? s->x0 + test_range(&seed, -dy + 1, dy - 1) : s->x0;
					if (s->x1 < 0 || s->x1 >= w)
						s->x1 = s->x0;
				} else if (kind == 6) { /* short */
					s->x1 = s->x0 + test_range(&seed, -16, 16), s->y1 = s->y0 + test_range(&seed, -16, 16);
				} else if (kind == 7) { /* any slope */
					s->x1 = test_range(&seed, 0, w - 1), s->y1 = test_range(&seed, 0, h - 1);
				} else { /* ends far outside */
					s->x0 = test_range(&seed, -3 * w, 4 * w), s->y0 = test_range(&seed, -3 * h, 4 * h);
					s->x1 = test_range(&seed, -3 * w, 4 * w), s->y1 = test_range(&seed, -3 * h, 4 * h);
				}
			}
			uint32_t color = 1 + (uint32_t)trial;
			line_draw_segments(&a, segs, (size_t)n, color);
			for (int i = 0; i < n; i++)
				line_draw(&b, segs[i].x0, segs[i].y0, segs[i].x1, segs[i].y1, color);
			ck_assert_msg(memcmp(a.pixels, b.pixels, bytes) == 0,
			              "%dx%d (stride %d), trial %d: %d segments differ from line_draw's", w, h,
			              a.stride, trial, n);
		}
		canvas_free(&a);
		canvas_free(&b);
	}
	/* More steep segments than one batch of walks holds (line_segments.c draws them 4096 at a time). */
	Canvas a, b;
	ck_assert(canvas_new_window(&a, 640, 480));
	ck_assert(canvas_new_window(&b, 640, 480));
	enum { MANY = 10000 };
	LineSegment *many = malloc(MANY * sizeof *many);
	ck_assert_ptr_nonnull(many);
	for (int i = 0; i < MANY; i++) {
		int y0 = test_range(&seed, 0, 479), y1 = test_range(&seed, 0, 479);
		int dy = abs(y1 - y0), x0 = test_range(&seed, 0, 639);
		int x1 = dy > 0 ? x0 + test_range(&seed, -dy + 1, dy - 1) : x0;
		many[i] = (LineSegment){x0, y0, x1 < 0 || x1 > 639 ? x0 : x1, y1};
	}
	line_draw_segments(&a, many, MANY, 7);
	for (int i = 0; i < MANY; i++)
		line_draw(&b, many[i].x0, many[i].y0, many[i].x1, many[i].y1, 7);
	ck_assert_msg(memcmp(a.pixels, b.pixels, (size_t)a.stride * 480 * sizeof *a.pixels) == 0,
	              "%d steep segments differ from line_draw's", MANY);
	free(many);
	canvas_free(&a);
	canvas_free(&b);
}
END_TEST

/* line_dda_draw against line_dda_walk, which rounds the exact value afresh at every step. */
static void check_dda(Canvas *c[2], Rect clip, int x0, int y0, int x1, int y1)
{
	for (int k = 0; k < 2; k++) {
		canvas_reset_clip(c[k]);
		canvas_clear(c[k], 0);
		canvas_set_clip(c[k], clip);
	}
	line_dda_draw(c[0], x0, y0, x1, y1, 1);
	Visitor v = {c[1]};
	line_dda_walk(c[1]->clip, x0, y0, x1, y1, visit_set, &v);
	expect_same(c[0], c[1], "line_dda_draw against line_dda_walk", x0, y0, x1, y1);
}

/*
 * The double rule of an earlier DDA (and of many students') at step i of a
 * line with minor start b0, minor length db, major length n: not the DDA's.
 */
static int64_t dda_double(int64_t b0, int64_t db, int64_t n, int64_t i)
{
	double m = (double)db / (double)n;
	return (int64_t)floor((double)b0 + (double)i * m + 0.5);
}

/*
 * line_dda_draw's walkers light exactly line_dda_walk's pixels: random
 * lines inside, short, clipped and far; lines full of exact ties (minor
 * length n/2, n/4, 3n/2...); and the worst cases, x-major lines about 2^32
 * long whose exact value at a visible step lies within 2^-20 of a half,
 * found by search, where a double expression and exact rounding disagree
 * (the test checks that some do, so exactness is what is tested there).
 */
START_TEST(dda_draw_matches_walk)
{
	enum { W = 97, H = 61 };
	Canvas a, b;
	canvas_new(&a, W, H);
	canvas_new(&b, W, H);
	Canvas *c[2] = {&a, &b};
	Rect all = {0, 0, W, H};
	unsigned long long seed = 31;
	for (int n = 0; n < 20000; n++) {
		int kind = n % 5, x0, y0, x1, y1;
		Rect clip = all;
		if (kind == 0) {
			x0 = test_range(&seed, 0, W - 1), y0 = test_range(&seed, 0, H - 1);
			x1 = test_range(&seed, 0, W - 1), y1 = test_range(&seed, 0, H - 1);
		} else if (kind == 1) { /* exact ties: the minor length a simple fraction of the major */
			int d = 2 * test_range(&seed, 1, 40), num = test_range(&seed, 1, 3);
			int m = d * num / (2 * test_range(&seed, 1, 2));
			x0 = test_range(&seed, 0, 20), y0 = test_range(&seed, 0, 20);
			x1 = x0 + d * (test_range(&seed, 0, 1) ? 1 : -1);
			y1 = y0 + (m > d ? d : m) * (test_range(&seed, 0, 1) ? 1 : -1);
			if (test_range(&seed, 0, 1)) {
				int t = x0; x0 = y0; y0 = t;
				t = x1; x1 = y1; y1 = t;
			}
		} else if (kind == 2) {
			x0 = test_range(&seed, 0, W - 1), y0 = test_range(&seed, 0, H - 1);
			x1 = x0 + test_range(&seed, -16, 16), y1 = y0 + test_range(&seed, -16, 16);
		} else if (kind == 3) {
			x0 = test_range(&seed, -2 * W, 3 * W), y0 = test_range(&seed, -2 * H, 3 * H);
			x1 = test_range(&seed, -2 * W, 3 * W), y1 = test_range(&seed, -2 * H, 3 * H);
			clip = (Rect){test_range(&seed, 0, W / 2), test_range(&seed, 0, H / 2),
			              test_range(&seed, W / 2, W), test_range(&seed, H / 2, H)};
		} else {
			int px = test_range(&seed, 0, W - 1), py = test_range(&seed, 0, H - 1);
			x0 = (int)(test_rand(&seed) % (unsigned)INT_MAX) * (test_range(&seed, 0, 1) ? 1 : -1);
			y0 = (int)(test_rand(&seed) % (unsigned)INT_MAX) * (test_range(&seed, 0, 1) ? 1 : -1);
			x1 = px, y1 = py;
		}
		check_dda(c, clip, x0, y0, x1, y1);
		check_dda(c, clip, x1, y1, x0, y0);
	}
	/*
	 * Worst cases: from (INT_MIN, y0) to (INT_MAX, y0 + db) with db near
	 * 2^32 - 1 - H, so the line crosses the canvas from y = 0 to H.  At the
	 * visible step i = 2^31 + x the remainder of N = 2n*y0 + 2*db*i + n moves
	 * by 2i mod 2n per unit of db: search db for tiny remainders.
	 */
	int64_t n = (int64_t)INT_MAX - INT_MIN;
	int found = 0, disagree = 0;
	for (int64_t db = 4294967295LL - 8 * H; db > 4294967295LL - 64 * H && found < 200; db--) {
		int64_t y0 = -(db / 2) + H / 2 - 1, xv = db % W, i = xv - (int64_t)INT_MIN;
		/* N = 2n*y0 + (2*db*i + n), whose first term is a multiple of 2n. */
		uint64_t r, two_n = 2 * (uint64_t)n;
		int64_t exact = y0 + (int64_t)round_half_up((uint64_t)db, (uint64_t)i, (uint64_t)n, &r);
		if (r > (two_n >> 20) && two_n - r > (two_n >> 20))
			continue;
		if (exact < 0 || exact >= H)
			continue;
		found++;
		disagree += dda_double(y0, db, n, i) != exact;
		check_dda(c, all, INT_MIN, (int)y0, INT_MAX, (int)(y0 + db));
		check_dda(c, all, (int)y0, INT_MIN, (int)(y0 + db), INT_MAX);
	}
	ck_assert_int_gt(found, 20);
	ck_assert_int_gt(disagree, 0);
	canvas_free(&a);
	canvas_free(&b);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("line");
	TCase *t = tcase_create("bresenham");
	tcase_add_test(t, staircase);
	tcase_add_test(t, ties_step_diagonally);
	tcase_add_test(t, degenerate_and_axis_lines);
	tcase_add_test(t, direction_independent);
	tcase_add_test(t, clip_is_exact_subset);
	tcase_add_test(t, far_endpoints_exact);
	tcase_add_test(t, walk_counts);
	tcase_add_test(t, walk_tall_clip_nearly_flat_line);
	tcase_add_test(t, four_connected_staircase);
	tcase_add_test(t, four_connected_properties);
	tcase_add_test(t, draw_matches_walk_and_rule);
	tcase_add_test(t, lines_long_majors);
	tcase_add_test(t, runs_every_slope);
	tcase_add_test(t, segments_equal_line_draw);
	suite_add_tcase(s, t);
	t = tcase_create("dda");
	tcase_add_test(t, dda_within_one_of_bresenham);
	tcase_add_test(t, dda_rounding);
	tcase_add_test(t, dda_exact_on_the_grid);
	tcase_add_test(t, dda_accumulating_is_the_manuals);
	tcase_add_test(t, dda_clip_subset);
	tcase_add_test(t, dda_draw_matches_walk);
	suite_add_tcase(s, t);
	t = tcase_create("styles");
	tcase_add_test(t, style_masks);
	tcase_add_test(t, style_phase_continues);
	tcase_add_test(t, wide_line_rectangle);
	tcase_add_test(t, wide_dashes_inside_solid);
	tcase_add_test(t, wide_dots_are_squares);
	tcase_add_test(t, regression_wide_point_near_int_min);
	tcase_add_test(t, regression_long_line_error_term);
	suite_add_tcase(s, t);
	return s;
}
