/*
 * Exercises (cglab/exercise.h, cglab/prng.h): the random numbers are
 * SplitMix64's, a seed always gives the same task, every task has 10-20
 * rows and the interesting cases, and a student's rows are marked right,
 * wrong, or right with a tie taken the other way.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/prng.h"
#include "cglab/trace_line.h"
#include "testutil.h"

#define REQUIRE(c) \
	do { \
		if (!(c)) \
			ck_abort_msg("%s:%d: failed: %s", __FILE__, __LINE__, #c); \
	} while (0)

/* The first outputs from seed 0, as Vigna's reference splitmix64.c prints them. */
START_TEST(prng_is_splitmix64)
{
	Prng g;
	prng_seed(&g, 0);
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0xe220a8397b1dcdaf));
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0x6e789e6aa1b965f4));
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0x06c45d188009454f));
}
END_TEST

/* prng_range stays in [lo, hi] and reaches both ends; prng_below(1) is 0. */
START_TEST(prng_range_bounds)
{
	Prng g;
	prng_seed(&g, 42);
	bool lo = false, hi = false;
	for (int i = 0; i < 1000; i++) {
		int v = prng_range(&g, 10, 20);
		REQUIRE(v >= 10 && v <= 20);
		lo |= v == 10;
		hi |= v == 20;
		REQUIRE(prng_below(&g, 1) == 0);
	}
	ck_assert(lo && hi);
	/* The widest range: no overflow in hi - lo + 1. */
	int v = prng_range(&g, INT32_MIN, INT32_MAX);
	(void)v;
}
END_TEST

/*
 * A fixed table of seed -> task: the same on every machine, so a task
 * given by roll number never changes under a student (a change of the
 * generator shows here first, and must be deliberate).
 */
START_TEST(seed_table)
{
	static const struct {
		ExerciseAlgo algo;
		uint64_t seed;
		const char *args;
	} table[] = {
		{EXERCISE_BRESENHAM, 0, "24 4 13 3"},
		{EXERCISE_BRESENHAM, 1, "14 21 6 2"},
		{EXERCISE_BRESENHAM, 2, "35 11 19 23"},
		{EXERCISE_BRESENHAM, 60, "48 42 29 30"},
		{EXERCISE_BRESENHAM, 2147483647, "7 13 26 17"},
		{EXERCISE_DDA, 0, "11 20 2 8"},
		{EXERCISE_DDA, 1, "33 5 23 0"},
		{EXERCISE_DDA, 2, "23 0 9 6"},
		{EXERCISE_DDA, 60, "8 29 18 47"},
		{EXERCISE_DDA, 2147483647, "22 30 32 25"},
		{EXERCISE_CIRCLE, 0, "14"},
		{EXERCISE_CIRCLE, 1, "14"},
		{EXERCISE_CIRCLE, 2, "24"},
		{EXERCISE_CIRCLE, 60, "21"},
		{EXERCISE_CIRCLE, 2147483647, "15"},
		{EXERCISE_BRESENHAM_CIRCLE, 0, "17"},
		{EXERCISE_BRESENHAM_CIRCLE, 1, "25"},
		{EXERCISE_BRESENHAM_CIRCLE, 2, "18"},
		{EXERCISE_BRESENHAM_CIRCLE, 60, "23"},
		{EXERCISE_BRESENHAM_CIRCLE, 2147483647, "28"},
	};
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
		ExerciseTask t;
		char args[64];
		exercise_generate(table[i].algo, table[i].seed, &t);
		exercise_args(&t, args, sizeof args);
		ck_assert_msg(!strcmp(args, table[i].args), "%s seed %llu: '%s', expected '%s'",
		              exercise_name(table[i].algo), (unsigned long long)table[i].seed, args,
		              table[i].args);
	}
}
END_TEST

/* Whether row k of a line's key is a tie: Bresenham p = 0, the DDA's minor value at .5. */
static bool row_is_tie(ExerciseAlgo a, const TraceCell *c)
{
	if (a == EXERCISE_BRESENHAM)
		return !strcmp(c[1].text, "0");
	double x = strtod(c[1].text, NULL), y = strtod(c[2].text, NULL);
	return fabs(x - floor(x) - 0.5) < 1e-12 || fabs(y - floor(y) - 0.5) < 1e-12;
}

/*
 * Every task of seeds 0..1999 has 10 to 20 rows and lies at x, y >= 0;
 * among the line tasks of seeds 1..60 (a class) some are steep, some given
 * against the walk's direction, some falling, and some have a tie.  Over
 * the 2000 seeds the ties are sought: without the seek 796 Bresenham and
 * 653 DDA tasks have one, with it 953 and 793 (a DDA line of odd length
 * has none).
 */
START_TEST(tasks_sized_and_varied)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		int steep = 0, reversed = 0, falling = 0, ties = 0, all_ties = 0;
		for (uint64_t seed = 0; seed < 2000; seed++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, seed, &t);
			Trace *key = exercise_key(&t);
			REQUIRE(key);
			int64_t rows = trace_rows(key);
			ck_assert_msg(rows >= EXERCISE_MIN_ROWS && rows <= EXERCISE_MAX_ROWS,
			              "%s seed %llu: %lld rows", exercise_name((ExerciseAlgo)a),
			              (unsigned long long)seed, (long long)rows);
			bool line = a == EXERCISE_BRESENHAM || a == EXERCISE_DDA;
			if (line) {
				REQUIRE(t.x0 >= 0 && t.y0 >= 0 && t.x1 >= 0 && t.y1 >= 0);
			} else {
				REQUIRE(t.r > 0);
			}
			if (line) {
				TraceCell c[TRACE_MAX_COLS];
				bool tie = false;
				for (int64_t k = 0; k < rows; k++) {
					REQUIRE(trace_row(key, k, c));
					tie |= row_is_tie((ExerciseAlgo)a, c);
				}
				all_ties += tie;
				ties += tie && seed >= 1 && seed <= 60;
			}
			if (line && seed >= 1 && seed <= 60) {
				int dx = abs(t.x1 - t.x0), dy = abs(t.y1 - t.y0);
				bool is_steep = dy > dx;
				steep += is_steep;
				reversed += is_steep ? t.y1 < t.y0 : t.x1 < t.x0;
				falling += (t.x1 - t.x0 < 0) != (t.y1 - t.y0 < 0);
			}
			trace_free(key);
		}
		if (a == EXERCISE_BRESENHAM || a == EXERCISE_DDA)
			ck_assert_msg(steep >= 10 && reversed >= 10 && falling >= 10 && ties >= 10,
			              "%s, seeds 1-60: %d steep, %d reversed, %d falling, %d with a tie",
			              exercise_name((ExerciseAlgo)a), steep, reversed, falling, ties);
		if (a == EXERCISE_BRESENHAM || a == EXERCISE_DDA)
			ck_assert_msg(all_ties >= (a == EXERCISE_BRESENHAM ? 900 : 750),
			              "%s: %d of 2000 tasks with a tie", exercise_name((ExerciseAlgo)a),
			              all_ties);
	}
}
END_TEST

/* Cells: numbers by value (integers exactly, reals within the tolerance), words by letters. */
START_TEST(cells_match)
{
	TraceCell i = {"12", true}, r = {"37.416666666667", true}, p = {"(1.5, -2)", false},
	          w = {"accept", false};
	ck_assert(exercise_cell_matches(&i, "12"));
	ck_assert(exercise_cell_matches(&i, " 12 "));
	ck_assert(exercise_cell_matches(&i, "12.0"));
	ck_assert(!exercise_cell_matches(&i, "12.01"));
	ck_assert(!exercise_cell_matches(&i, "13"));
	ck_assert(!exercise_cell_matches(&i, ""));
	ck_assert(!exercise_cell_matches(&i, "12 13"));
	ck_assert(exercise_cell_matches(&r, "37.42"));
	ck_assert(exercise_cell_matches(&r, "37.41"));
	ck_assert(exercise_cell_matches(&r, "37.416666666667"));
	ck_assert(!exercise_cell_matches(&r, "37.4"));
	ck_assert(!exercise_cell_matches(&r, "37.43"));
	ck_assert(!exercise_cell_matches(&r, "37"));
	ck_assert(exercise_cell_matches(&p, "( 1.50 ,-2 )"));
	ck_assert(!exercise_cell_matches(&p, "(1.5, 2)"));
	ck_assert(!exercise_cell_matches(&p, "1.5, -2"));
	ck_assert(exercise_cell_matches(&w, "Accept"));
	ck_assert(!exercise_cell_matches(&w, "reject"));
}
END_TEST

/* The texts of row k of t's key, for marking. */
typedef struct {
	TraceCell c[TRACE_MAX_COLS];
	const char *texts[TRACE_MAX_COLS];
} Row;

static void key_row(Trace *key, int64_t k, Row *row)
{
	REQUIRE(trace_row(key, k, row->c));
	for (size_t i = 0; i < TRACE_MAX_COLS; i++)
		row->texts[i] = row->c[i].text;
}

/* The key's own rows are right, every one; a changed cell is wrong, and named. */
START_TEST(key_is_right_and_a_change_is_wrong)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		ExerciseTask t;
		exercise_generate((ExerciseAlgo)a, 7, &t);
		ExerciseMarker *m = exercise_marker_new(&t);
		Trace *key = exercise_key(&t);
		REQUIRE(m && key);
		for (int64_t k = 0; k < trace_rows(key); k++) {
			Row row;
			key_row(key, k, &row);
			char changed[64];
			if (k == 3) { /* the last column one off */
				size_t last = trace_cols(key) - 1;
				snprintf(changed, sizeof changed, "%lld", strtoll(row.c[last].text, NULL, 10) + 1);
				row.texts[last] = changed;
			}
			Mark mk;
			REQUIRE(exercise_mark(m, row.texts, &mk));
			if (k == 3) {
				ck_assert_int_eq(mk.verdict, MARK_WRONG);
				ck_assert_uint_eq(mk.col, trace_cols(key) - 1);
				ck_assert_str_eq(mk.expected[mk.col].text, row.c[mk.col].text);
			} else {
				ck_assert_msg(mk.verdict == MARK_RIGHT, "%s row %lld: %d",
				              exercise_name((ExerciseAlgo)a), (long long)k, mk.verdict);
			}
		}
		trace_free(key);
		exercise_marker_free(m);
	}
}
END_TEST

/*
 * Bresenham with the other tie rule, p > 0 steps diagonally, written as a
 * student would for a rising x-major line: every row of it is right, the
 * tie rows as ties, though its rows after a tie differ from the key's.
 */
START_TEST(bresenham_tie_either_way)
{
	ExerciseTask t = {.algo = EXERCISE_BRESENHAM, .x0 = 19, .y0 = 11, .x1 = 35, .y1 = 23};
	ExerciseMarker *m = exercise_marker_new(&t);
	Trace *key = exercise_key(&t);
	REQUIRE(m && key);
	int dx = 16, dy = 12, p = 2 * dy - dx, x = 19, y = 11, ties = 0, differ = 0;
	for (int k = 0; k < dx; k++) {
		bool tie = p == 0;
		x++;
		if (p > 0)
			y++;
		char cells[4][24];
		const char *texts[4] = {cells[0], cells[1], cells[2], cells[3]};
		snprintf(cells[0], 24, "%d", k);
		snprintf(cells[1], 24, "%d", p);
		snprintf(cells[2], 24, "%d", x);
		snprintf(cells[3], 24, "%d", y);
		p += p > 0 ? 2 * dy - 2 * dx : 2 * dy;
		Row row;
		key_row(key, k, &row);
		differ += strcmp(row.c[1].text, cells[1]) || strcmp(row.c[3].text, cells[3]);
		Mark mk;
		REQUIRE(exercise_mark(m, texts, &mk));
		ck_assert_msg(mk.verdict == (tie ? MARK_RIGHT_TIE : MARK_RIGHT), "row %d: %d", k,
		              mk.verdict);
		ties += tie;
	}
	ck_assert_int_ge(ties, 2);
	ck_assert_int_ge(differ, 4);
	trace_free(key);
	exercise_marker_free(m);
}
END_TEST

/* A missing or wrong row at a tie goes on as the key does: the next row is the key's. */
START_TEST(bresenham_missing_row_follows_key)
{
	ExerciseTask t = {.algo = EXERCISE_BRESENHAM, .x0 = 19, .y0 = 11, .x1 = 35, .y1 = 23};
	ExerciseMarker *m = exercise_marker_new(&t);
	Trace *key = exercise_key(&t);
	REQUIRE(m && key);
	Mark mk;
	Row row;
	key_row(key, 0, &row);
	REQUIRE(exercise_mark(m, row.texts, &mk));
	REQUIRE(exercise_mark(m, NULL, &mk)); /* row 1, p = 0: missing */
	ck_assert_int_eq(mk.verdict, MARK_WRONG);
	ck_assert(mk.tie);
	for (int64_t k = 2; k < trace_rows(key); k++) {
		key_row(key, k, &row);
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, MARK_RIGHT);
	}
	trace_free(key);
	exercise_marker_free(m);
}
END_TEST

/* The DDA's .5 accepts either rounding and nothing else; no other row has a second answer. */
START_TEST(dda_tie_either_way)
{
	/* y = 0.5 k: every odd k is a tie. */
	ExerciseTask t = {.algo = EXERCISE_DDA, .x0 = 0, .y0 = 0, .x1 = 10, .y1 = 5};
	ExerciseMarker *m = exercise_marker_new(&t), *m2 = exercise_marker_new(&t);
	Trace *key = exercise_key(&t);
	REQUIRE(m && m2 && key);
	for (int64_t k = 0; k <= 10; k++) {
		Row row;
		key_row(key, k, &row);
		char down[24], up2[24];
		snprintf(down, sizeof down, "%lld", strtoll(row.c[4].text, NULL, 10) - 1);
		snprintf(up2, sizeof up2, "%lld", strtoll(row.c[4].text, NULL, 10) + 1);
		row.texts[4] = down;
		Mark mk;
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, k % 2 ? MARK_RIGHT_TIE : MARK_WRONG);
		ck_assert(mk.tie == (k % 2 == 1));
		row.texts[4] = up2;
		REQUIRE(exercise_mark(m2, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, MARK_WRONG);
	}
	trace_free(key);
	exercise_marker_free(m);
	exercise_marker_free(m2);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("exercise");
	TCase *g = tcase_create("generate");
	tcase_add_test(g, prng_is_splitmix64);
	tcase_add_test(g, prng_range_bounds);
	tcase_add_test(g, seed_table);
	tcase_add_test(g, tasks_sized_and_varied);
	suite_add_tcase(s, g);
	TCase *k = tcase_create("mark");
	tcase_add_test(k, cells_match);
	tcase_add_test(k, key_is_right_and_a_change_is_wrong);
	tcase_add_test(k, bresenham_tie_either_way);
	tcase_add_test(k, bresenham_missing_row_follows_key);
	tcase_add_test(k, dda_tie_either_way);
	suite_add_tcase(s, k);
	return s;
}
