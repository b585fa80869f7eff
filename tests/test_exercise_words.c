/*
 * The exercises' words (cglab/exercise.h): a statement says each task in
 * a student's words, not --trace's: a composite's steps as a textbook
 * names them, a seed fill's recursion order plainly, the pipeline's
 * glRotate with its axis; and a sheet's given rows and cells are the ones
 * the statement gives.  The cases are written alike on purpose: each
 * holds its own task and its words for word.
 */
#include <stdio.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/fill_order.h"
#include "testutil.h"

/* How often needle occurs in s. */
static int occurrences(const char *s, const char *needle)
{
	int n = 0;
	for (const char *at = s; (at = strstr(at, needle)) != NULL; at += strlen(needle))
		n++;
	return n;
}

/* Each kind of step in words, the reference points and lines said as equations. */
START_TEST(step_words_each_kind)
{
	static const struct {
		XformStep s;
		const char *words;
	} cases[] = {
		{{XS_TRANSLATE, {2, -3}}, "a translation with tx = 2, ty = -3"},
		{{XS_SCALE, {0.5, -1}}, "a scaling with sx = 0.5, sy = -1 about the origin"},
		{{XS_SCALE_ABOUT, {2, 3, 6, 4}}, "a scaling with sx = 2, sy = 3 about (6, 4)"},
		{{XS_ROTATE, {90}}, "a rotation through 90 degrees anticlockwise about the origin"},
		{{XS_ROTATE_CW, {270}}, "a rotation through 270 degrees clockwise about the origin"},
		{{XS_ROTATE_ABOUT, {180, 3, 4}}, "a rotation through 180 degrees anticlockwise about (3, 4)"},
		{{XS_REFLECT_X, {0}}, "a reflection in the x-axis"},
		{{XS_REFLECT_Y, {0}}, "a reflection in the y-axis"},
		{{XS_REFLECT_ORIGIN, {0}}, "a reflection in the origin"},
		{{XS_REFLECT_DIAGONAL, {0}}, "a reflection in the line y = x"},
		{{XS_REFLECT_ANTIDIAGONAL, {0}}, "a reflection in the line y = -x"},
		{{XS_REFLECT_LINE, {7, 0, 7, 1}}, "a reflection in the line x = 7"},
		{{XS_REFLECT_LINE, {0, 5, 1, 5}}, "a reflection in the line y = 5"},
		{{XS_REFLECT_LINE, {0, -4, 1, -3}}, "a reflection in the line y = x - 4"},
		{{XS_REFLECT_LINE, {0, 0, 1, 1}}, "a reflection in the line y = x"},
		{{XS_REFLECT_LINE, {0, 1, 1, 3}}, "a reflection in the line y = 2x + 1"},
		{{XS_SHEAR_X, {2, 0}}, "a shear in x (x' = x + 2y)"},
		{{XS_SHEAR_X, {-1, -2}}, "a shear in x (x' = x - (y + 2))"},
		{{XS_SHEAR_Y, {0.5, 3}}, "a shear in y (y' = y + 0.5(x - 3))"},
		{{XS_SHEAR_Y, {1, 0}}, "a shear in y (y' = y + x)"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char buf[256];
		exercise_step_words(&cases[i].s, buf, sizeof buf);
		ck_assert_str_eq(buf, cases[i].words);
	}
}
END_TEST

/*
 * A transform statement of seeds 1-60 names no step by --trace's word
 * ("shear-y", "reflect-diagonal"), and gives each step in words, in
 * order; the sheet's step cell says the same (with the factors of a step
 * about a point).  Seed 3's statement word for word.
 */
START_TEST(transform_statement_in_words)
{
	char st[1024], w[256], cell[256];
	for (uint64_t seed = 1; seed <= 60; seed++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_TRANSFORM, seed, &t);
		exercise_statement(&t, st, sizeof st);
		for (int k = 0; k < XS_COUNT; k++)
			ck_assert_msg(!strstr(st, xform_step_name((XformKind)k)), "seed %llu says %s: %s",
			              (unsigned long long)seed, xform_step_name((XformKind)k), st);
		const char *at = st;
		for (int i = 0; i < t.nxform; i++) {
			exercise_step_words(&t.xform[i], w, sizeof w);
			const char *found = strstr(at, w);
			ck_assert_msg(found, "seed %llu: step %d \"%s\" not in order in %s",
			              (unsigned long long)seed, i + 1, w, st);
			at = found + strlen(w);
			ck_assert(exercise_given_text(&t, 0, i, 1, cell, sizeof cell));
			ck_assert_msg(!strncmp(cell, w, strlen(w)), "seed %llu: the cell %s", (unsigned long long)seed,
			              cell);
		}
		ck_assert(!exercise_given_text(&t, 0, 0, 2, cell, sizeof cell)); /* a matrix: asked */
		ck_assert(!exercise_given_text(&t, 1, 0, 1, cell, sizeof cell)); /* a vertex's x: the key's */
	}
	ExerciseTask t;
	exercise_generate(EXERCISE_TRANSFORM, 3, &t);
	exercise_statement(&t, st, sizeof st);
	ck_assert_str_eq(st, "Transform the polygon (4, 1), (9, 1), (8, 7) by a reflection in the line "
	                     "x = 7, then a shear in y (y' = y + 2x), then a reflection in the line "
	                     "y = x: each step's matrix and the product so far, then the vertices "
	                     "after all the steps.");
	exercise_generate(EXERCISE_TRANSFORM, 2, &t);
	ck_assert(exercise_given_text(&t, 0, 0, 1, cell, sizeof cell));
	ck_assert_str_eq(cell, "a scaling with sx = 0.5, sy = -1 about (0, 2) = T(0, 2) S(0.5, -1) T(0, -2)");
}
END_TEST

/*
 * A seed fill's statement says its order plainly, as the recursion calls
 * its neighbours (fill_order.h's names), for seeds 1-60 of both fills and
 * both connectivities; the 8-connected boundary fill of seed 4 word for
 * word.
 */
START_TEST(fill_statement_order_plain)
{
	static const ExerciseAlgo algos[] = {EXERCISE_FLOOD_FILL, EXERCISE_BOUNDARY_FILL};
	char st[1024], order[160];
	int seen[2][2] = {{0}};
	for (size_t a = 0; a < 2; a++)
		for (uint64_t seed = 1; seed <= 60; seed++) {
			ExerciseTask t;
			exercise_generate(algos[a], seed, &t);
			exercise_statement(&t, st, sizeof st);
			const FillOrderInfo *o = &fill_orders[t.order];
			snprintf(order, sizeof order, "calls itself on its neighbours %s%s%s, in that order",
			         o->names4, t.conn == 8 ? ", " : "", t.conn == 8 ? o->names8 : "");
			ck_assert_msg(strstr(st, order) && !strstr(st, "left out"), "%s seed %llu: %s",
			              exercise_name(algos[a]), (unsigned long long)seed, st);
			seen[t.order][t.conn == 8]++;
		}
	for (int o = 0; o < 2; o++)
		ck_assert_msg(seen[o][0] && seen[o][1], "order %d: %d 4-connected, %d 8-connected", o,
		              seen[o][0], seen[o][1]);
	ExerciseTask t;
	exercise_generate(EXERCISE_BOUNDARY_FILL, 4, &t);
	exercise_statement(&t, st, sizeof st);
	ck_assert_str_eq(st, "Boundary-fill the region inside the black boundary from the seed (1, 5), "
	                     "ringed, 8-connected, by recursion in the manual's boundaryFill8 order: "
	                     "fill(x, y) sets the pixel, then calls itself on its neighbours right, "
	                     "down, left, up, left-up, left-down, right-up, right-down, in that order "
	                     "(y down, as on the grid).  Each pixel set in order, the stack's depth "
	                     "and frames, top first (after four, \"+N more\").");
}
END_TEST

/* Every glRotate of a pipeline statement of seeds 1-60 names its axis, z (some seed has one). */
START_TEST(pipeline_rotate_about_z)
{
	char st[1024];
	int rotations = 0;
	for (uint64_t seed = 1; seed <= 60; seed++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_PIPELINE, seed, &t);
		exercise_statement(&t, st, sizeof st);
		int n = occurrences(st, "glRotate(");
		ck_assert_msg(n == occurrences(st, ") about z"), "seed %llu: %s", (unsigned long long)seed, st);
		rotations += n;
	}
	ck_assert_msg(rotations > 0, "no glRotate in seeds 1-60: the test proves nothing");
}
END_TEST

/* The rows a statement gives whole: Bezier's level 0 and Koch's n = 0, no other. */
START_TEST(given_rows)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		bool whole = a == EXERCISE_BEZIER || a == EXERCISE_KOCH;
		ck_assert(exercise_row_given((ExerciseAlgo)a, 0, 0) == whole);
		ck_assert(!exercise_row_given((ExerciseAlgo)a, 0, 1));
		ck_assert(!exercise_row_given((ExerciseAlgo)a, 1, 0));
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("exercise_words");
	TCase *tc = tcase_create("statements");
	tcase_add_test(tc, step_words_each_kind);
	tcase_add_test(tc, transform_statement_in_words);
	tcase_add_test(tc, fill_statement_order_plain);
	tcase_add_test(tc, pipeline_rotate_about_z);
	tcase_add_test(tc, given_rows);
	suite_add_tcase(s, tc);
	return s;
}
