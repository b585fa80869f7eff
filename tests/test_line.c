#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/line.h"
#include "testutil.h"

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

/* Clipping keeps exactly the visible subset of the unclipped line's pixels. */
START_TEST(clip_is_exact_subset)
{
	enum { N = 160 };
	Canvas big, small;
	canvas_new(&big, N, N);
	canvas_new(&small, N, N);
	unsigned long long seed = 5;
	for (int i = 0; i < 3000; i++) {
		int x0 = test_range(&seed, -40, N + 40), y0 = test_range(&seed, -40, N + 40);
		int x1 = test_range(&seed, -40, N + 40), y1 = test_range(&seed, -40, N + 40);
		Rect clip = {test_range(&seed, 0, N / 2), test_range(&seed, 0, N / 2),
		             test_range(&seed, N / 2, N), test_range(&seed, N / 2, N)};
		canvas_clear(&big, 0);
		canvas_clear(&small, 0);
		line_draw(&big, x0, y0, x1, y1, 1);
		canvas_set_clip(&small, clip);
		line_draw(&small, x0, y0, x1, y1, 1);
		/* Mask the unclipped picture by the clip rectangle and compare whole. */
		for (int y = 0; y < N; y++)
			for (int x = 0; x < N; x++)
				if (!rect_contains(clip, x, y))
					big.pixels[y * N + x] = 0;
		ck_assert_msg(memcmp(big.pixels, small.pixels, N * N * 4) == 0,
		              "(%d,%d)-(%d,%d) clipped to [%d,%d)x[%d,%d)", x0, y0, x1, y1, clip.x0,
		              clip.x1, clip.y0, clip.y1);
	}
	canvas_free(&big);
	canvas_free(&small);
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
	for (int y = 0; y < 100; y++)
		for (int x = 0; x < 100; x++)
			ck_assert_uint_eq(c.pixels[y * 100 + x], x == y ? 1u : 0u);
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
	int64_t last;
	bool ordered;
} Visit;

static void visit(void *ctx, int x, int y, int64_t i)
{
	Visit *v = ctx;
	(void)x;
	(void)y;
	v->ordered &= i > v->last;
	v->last = i;
	v->n++;
}

/* The visitor sees max(|dx|, |dy|) + 1 pixels, indices increasing. */
START_TEST(walk_counts)
{
	Visit v = {0, -1, true};
	int64_t n = line_walk((Rect){-1000, -1000, 1000, 1000}, 10, 20, -30, 5, visit, &v);
	ck_assert_int_eq(n, 41);
	ck_assert_int_eq(v.n, 41);
	ck_assert(v.ordered);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("line");
	TCase *t = tcase_create("bresenham");
	tcase_set_timeout(t, 60);
	tcase_add_test(t, staircase);
	tcase_add_test(t, ties_step_diagonally);
	tcase_add_test(t, degenerate_and_axis_lines);
	tcase_add_test(t, direction_independent);
	tcase_add_test(t, clip_is_exact_subset);
	tcase_add_test(t, far_endpoints_exact);
	tcase_add_test(t, walk_counts);
	suite_add_tcase(s, t);
	return s;
}
