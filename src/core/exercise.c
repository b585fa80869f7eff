#include <stdio.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/prng.h"
#include "cglab/trace_circle.h"
#include "cglab/trace_line.h"

static const char *const names[EXERCISE_ALGO_COUNT] = {
	[EXERCISE_BRESENHAM] = "bresenham",
	[EXERCISE_DDA] = "dda",
	[EXERCISE_CIRCLE] = "circle",
	[EXERCISE_BRESENHAM_CIRCLE] = "bresenham-circle",
};

const char *exercise_name(ExerciseAlgo a)
{
	return a < EXERCISE_ALGO_COUNT ? names[a] : "";
}

bool exercise_lookup(const char *name, ExerciseAlgo *out)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++)
		if (!strcmp(name, names[a])) {
			*out = (ExerciseAlgo)a;
			return true;
		}
	return false;
}

/*
 * Whether the line with major length n and minor length m (0 <= m <= n)
 * has a tie.  Bresenham: p_k = r_k + 2m - 2n = 0 at some step k < n, r_k
 * = (2mk + n) mod 2n (trace_line.h).  DDA: the minor offset k m / n is
 * exactly half way, 2km = n (mod 2n), at some k <= n.
 */
static bool has_tie(ExerciseAlgo a, int n, int m)
{
	for (int k = 0; k <= n; k++) {
		if (a == EXERCISE_BRESENHAM && k < n && (2 * m * k + n) % (2 * n) == 2 * n - 2 * m)
			return true;
		if (a == EXERCISE_DDA && (2 * k * m) % (2 * n) == n)
			return true;
	}
	return false;
}

/*
 * A line of 10-20 rows: Bresenham's n steps, the DDA's n + 1 rows.  The
 * draws, in order: n; the minor length m in [1, n - 1] (neither axis
 * parallel nor diagonal: both candidates are always in play); whether to
 * seek a tie (then the first m from the drawn one on, cyclically, that
 * has one, if any does); steep; reversed; falling; the first endpoint,
 * (x, y) in [0, 40] x [0, 30], then moved by the line's length where the
 * line runs towards negative x or y, so every coordinate is at least 0.
 */
static void generate_line(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	int rows_over_n = a == EXERCISE_DDA ? 1 : 0;
	int n = prng_range(g, EXERCISE_MIN_ROWS - rows_over_n, EXERCISE_MAX_ROWS - rows_over_n);
	int m = prng_range(g, 1, n - 1);
	if (prng_below(g, 2))
		for (int i = 0; i < n - 1; i++) {
			int c = 1 + (m - 1 + i) % (n - 1);
			if (has_tie(a, n, c)) {
				m = c;
				break;
			}
		}
	bool steep = prng_below(g, 2), reversed = prng_below(g, 2), falling = prng_below(g, 2);
	int da = n, db = falling ? -m : m;
	int dx = steep ? db : da, dy = steep ? da : db;
	/* The first endpoint, moved so that the whole line has x, y >= 0. */
	int xs = prng_range(g, 0, 40) + (dx < 0 ? -dx : 0), ys = prng_range(g, 0, 30) + (dy < 0 ? -dy : 0);
	t->x0 = xs;
	t->y0 = ys;
	t->x1 = xs + dx;
	t->y1 = ys + dy;
	if (reversed) {
		int s = t->x0; t->x0 = t->x1; t->x1 = s;
		s = t->y0; t->y0 = t->y1; t->y1 = s;
	}
}

/* The number of rows of a circle of radius r. */
static int64_t circle_rows(ExerciseAlgo a, int r)
{
	CircleTrace c;
	circle_trace_init(&c, r, a == EXERCISE_BRESENHAM_CIRCLE);
	return c.n;
}

/* A circle whose first octant takes 10-20 rows: one draw among those radii (1..100). */
static void generate_circle(ExerciseAlgo a, Prng *g, ExerciseTask *t)
{
	int fit[100], nfit = 0;
	for (int r = 1; r <= 100; r++) {
		int64_t rows = circle_rows(a, r);
		if (rows >= EXERCISE_MIN_ROWS && rows <= EXERCISE_MAX_ROWS)
			fit[nfit++] = r;
	}
	t->r = fit[prng_below(g, (uint64_t)nfit)];
}

void exercise_generate(ExerciseAlgo a, uint64_t seed, ExerciseTask *t)
{
	*t = (ExerciseTask){.algo = a, .seed = seed};
	Prng g;
	/* The algorithm is folded into the seed, so that one roll number gives a
	 * student unrelated tasks in different labs. */
	prng_seed(&g, seed ^ ((uint64_t)a << 56));
	if (a == EXERCISE_CIRCLE || a == EXERCISE_BRESENHAM_CIRCLE)
		generate_circle(a, &g, t);
	else
		generate_line(a, &g, t);
}

void exercise_args(const ExerciseTask *t, char *buf, size_t len)
{
	if (t->algo == EXERCISE_CIRCLE || t->algo == EXERCISE_BRESENHAM_CIRCLE)
		snprintf(buf, len, "%d", t->r);
	else
		snprintf(buf, len, "%d %d %d %d", t->x0, t->y0, t->x1, t->y1);
}

void exercise_statement(const ExerciseTask *t, char *buf, size_t len)
{
	switch (t->algo) {
	case EXERCISE_BRESENHAM:
	case EXERCISE_DDA:
		snprintf(buf, len, "Trace the %s line from (%d, %d) to (%d, %d).",
		         t->algo == EXERCISE_DDA ? "DDA" : "Bresenham", t->x0, t->y0, t->x1, t->y1);
		break;
	default:
		snprintf(buf, len, "Trace the %s circle of radius %d centred at the origin, "
		         "first octant, from (0, %d).",
		         t->algo == EXERCISE_CIRCLE ? "midpoint" : "Bresenham", t->r, t->r);
		break;
	}
}

Trace *exercise_key(const ExerciseTask *t)
{
	switch (t->algo) {
	case EXERCISE_BRESENHAM:
		return trace_bresenham(t->x0, t->y0, t->x1, t->y1);
	case EXERCISE_DDA:
		return trace_dda(t->x0, t->y0, t->x1, t->y1);
	case EXERCISE_CIRCLE:
		return trace_circle(t->r);
	default:
		return trace_circle_bresenham(t->r);
	}
}
