/*
 * Exercise tasks posed in the labs (lab.h: pose; cglab --exercise ALGO
 * --seed N in the window, a script's exercise line): the lab's run on a
 * posed task is the task's, its trace table the key's (exercise_key, the
 * table --key prints and --answers marks) cell by cell; the script line
 * opens the task's lab, starts the exercise and states the task; Undo
 * takes the task back, the journal names it, and bad lines are refused.
 */

#include <stdio.h>
#include <string.h>

#include "app/history.h"
#include "app/journal.h"
#include "cglab/exercise.h"
#include "exerciseutil.h"

/* The seeds every pose is checked on: seed 0, the first 60 roll numbers, the largest. */
static const int seeds[] = {0, 1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15,
                            16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31,
                            32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
                            48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 2147483647};

/* Table number i of the chain t (0: t itself), or NULL. */
static Trace *table_at(Trace *t, int i)
{
	while (t && i-- > 0)
		t = t->next;
	return t;
}

/*
 * Whether the lab's table mine is the key's table key, headers and cells;
 * the first difference in why.
 */
static bool same_table(Trace *mine, Trace *key, char *why, size_t len)
{
	if (trace_cols(mine) != trace_cols(key)) {
		snprintf(why, len, "%zu columns, the key %zu", trace_cols(mine), trace_cols(key));
		return false;
	}
	for (size_t c = 0; c < trace_cols(key); c++)
		if (strcmp(trace_header(mine, c), trace_header(key, c))) {
			snprintf(why, len, "column %zu is '%s', the key's '%s'", c, trace_header(mine, c),
			         trace_header(key, c));
			return false;
		}
	if (trace_rows(mine) != trace_rows(key)) {
		snprintf(why, len, "%lld rows, the key %lld", (long long)trace_rows(mine),
		         (long long)trace_rows(key));
		return false;
	}
	static TraceCell a[TRACE_MAX_COLS], b[TRACE_MAX_COLS];
	for (int64_t k = 0; k < trace_rows(key); k++) {
		ck_assert(trace_row(mine, k, a) && trace_row(key, k, b));
		for (size_t c = 0; c < trace_cols(key); c++)
			if (strcmp(a[c].text, b[c].text)) {
				snprintf(why, len, "row %lld, %s: '%s', the key '%s'", (long long)k,
				         trace_header(key, c), a[c].text, b[c].text);
				return false;
			}
	}
	return true;
}

/*
 * Every algorithm a lab poses: on each seed, the lab's run is the task's,
 * every table of the key (transform's vertices, the pipeline's vertices
 * after assembly) the lab's table of that number, cell by cell.
 */
START_TEST(each_pose_is_its_key)
{
	int posed = 0;
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		const Lab *lab = lab_posing(a);
		if (!lab)
			continue;
		posed++;
		for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, (uint64_t)seeds[i], &t);
			void *state = lab->create(LAB_W, LAB_H - THEME_STATUS_H);
			ck_assert_ptr_nonnull(state);
			ck_assert(lab->pose(state, &t));
			Trace *mine = lab->steps->trace(state), *key = exercise_key(&t);
			ck_assert_msg(mine != NULL, "%s seed %d: the %s lab has no run", exercise_name(t.algo),
			              seeds[i], lab->name);
			ck_assert_ptr_nonnull(key);
			ck_assert_int_eq(lab->steps->count(state), trace_rows(mine));
			for (int n = 0; table_at(key, n); n++) {
				char why[1200];
				ck_assert_msg(table_at(mine, n), "%s seed %d: no table %d", exercise_name(t.algo),
				              seeds[i], n);
				ck_assert_msg(same_table(table_at(mine, n), table_at(key, n), why, sizeof why),
				              "%s seed %d, table %d: %s", exercise_name(t.algo), seeds[i], n, why);
			}
			trace_free(mine);
			trace_free(key);
			lab->destroy(state);
		}
	}
	ck_assert_int_gt(posed, 0);
}
END_TEST

/* A lab poses only tasks of its own algorithms, and no two labs pose one. */
START_TEST(one_lab_a_task)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		int labs = 0;
		for (size_t i = 0; i < lab_count(); i++)
			labs += lab_at(i)->pose && (lab_at(i)->poses >> a & 1u);
		ck_assert_msg(labs <= 1, "%s is posed by %d labs", exercise_name((ExerciseAlgo)a), labs);
	}
	for (size_t i = 0; i < lab_count(); i++) {
		const Lab *l = lab_at(i);
		ck_assert_msg(!(l->poses >> EXERCISE_ALGO_COUNT), "%s poses no such algorithm", l->name);
		ck_assert_msg(!l->poses == !l->pose, "%s: poses and pose go together", l->name);
		ck_assert_msg(!l->pose || (l->steps && l->steps->question),
		              "%s poses tasks but asks no questions", l->name);
	}
}
END_TEST

/*
 * The script line, from the home screen: the Lines lab opens on seed 7's
 * Bresenham task (from (27, 18) to (26, 30), steep: its first question is
 * y + 1 and x the same or x - 1), the exercise asks row 0, the status line
 * states the task.
 */
START_TEST(script_line_opens_the_lab_on_the_task)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise bresenham 7\n", &c);
	ck_assert_ptr_eq(app_lab(a), lab_find("lines"));
	status_has(a, "Seed 7: Trace the Bresenham line from (27, 18) to (26, 30).");
	ck_assert(panel_has(&c, "Exercise, k = 0: which pixel next?", THEME_ACCENT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The task answered: seed 7's first step, p_0 = 2|dx| - |dy| = 2 - 12 =
 * -10 < 0, keeps x: candidate 1.  The score counts it.
 */
START_TEST(posed_task_is_answered)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise bresenham 7\nkey 1\n", &c);
	status_has(a, "1 of 1 right");
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* A task in another lab's place: the script line opens the task's lab. */
START_TEST(task_opens_its_own_lab)
{
	Canvas c;
	App *a = lab_run("fill", "exercise dda 3\n", &c);
	ck_assert_ptr_eq(app_lab(a), lab_find("lines"));
	status_has(a, "Seed 3: Trace the DDA line");
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* Undo takes the task back, to the empty lab; Redo poses it again. */
START_TEST(pose_is_undone)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise bresenham 7\n", &c);
	ck_assert_ptr_nonnull(app_trace(a));
	ck_assert_int_eq(trace_rows(app_trace(a)), 12);
	lab_replay(a, "key Escape\nkey BackSpace\n");
	ck_assert_ptr_null(app_trace(a));
	lab_replay(a, "key ctrl+y\n");
	ck_assert_ptr_nonnull(app_trace(a));
	ck_assert_int_eq(trace_rows(app_trace(a)), 12);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* The journal's inputs name the task, and a task posed again at once is counted. */
START_TEST(journal_names_the_task)
{
	Input log[] = {
		{.kind = INPUT_POSE, .choice = EXERCISE_BRESENHAM, .ev.id = 7},
		{.kind = INPUT_POSE, .choice = EXERCISE_DDA, .ev.id = 3, .repeats = 1},
	};
	History h = {.log = log, .n = sizeof log / sizeof log[0]};
	char out[512];
	journal_inputs(&h, lab_find("lines"), out, sizeof out);
	ck_assert_str_eq(out, "exercise bresenham, seed 7\nexercise dda, seed 3 (2 times)\n");
}
END_TEST

/* Bad exercise lines are refused with the line and what was expected. */
START_TEST(bad_lines_refused)
{
	static const char *const bad[] = {
		"exercise\n", "exercise bresenham\n", "exercise nosuch 7\n", "exercise bresenham -1\n",
		"exercise bresenham 2147483648\n", "exercise bresenham 7 8\n", "exercise dda x\n",
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		Script s;
		char err[256];
		ck_assert_msg(!script_parse(bad[i], &s, err, sizeof err), "%s parsed", bad[i]);
		ck_assert_msg(strstr(err, "1: expected 'exercise ALGO N'") == err, "%s: %s", bad[i], err);
	}
}
END_TEST

/*
 * Circles.  Seed 1's midpoint circle has r = 14: p_0 = 1 - r = -13 < 0,
 * E (1, 14), p_1 = -13 + 2x + 1 = -10 (x = 1 after the step), E (2, 14),
 * p_2 = -10 + 5 = -5, E (3, 14), p_3 = -5 + 7 = 2 >= 0, SE (4, 13), p_4 =
 * 2 + 2x + 1 - 2y = 2 + 9 - 26 = -15, E (5, 13), p_5 = -15 + 11 = -4, E
 * (6, 13).  Answers: E three times, right; E at k = 3, wrong (the hint),
 * then SE, right after the hint; p_4 = -15 typed with E, right; SE at
 * k = 5 twice, wrong (the answer shown): 5 of 6 right, 1 after a hint.
 */
START_TEST(circle_posed_and_answered)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise circle 1\n", &c);
	ck_assert_ptr_eq(app_lab(a), lab_find("circles"));
	status_has(a, "Seed 1: Trace the midpoint circle of radius 14 centred at the origin");
	ck_assert(panel_has(&c, "Exercise, k = 0: which pixel next?", THEME_ACCENT));
	lab_run_free(a, &c);
	exercise_expect(NULL,
	                "exercise circle 1\nkey 1\nkey 1\nkey 1\nkey 1\nkey 2\n"
	                "key p\nkey minus\nkey 1\nkey 5\nkey Return\nkey 1\nkey 2\nkey 2\n",
	                &(ExerciseWant){.status = {"exercise: 5 of 6 right, 1 after a hint"},
	                                .yours = {{2, "(3, 14) right"},
	                                          {3, "(4, 13) right after a hint"},
	                                          {4, "(5, 13) -15 right"},
	                                          {5, "(6, 12) wrong"}}});
}
END_TEST

/*
 * Seed 2's Bresenham circle has r = 18: d_0 = 3 - 2r = -33 < 0, E (1, 18),
 * d_1 = -33 + 4x + 6 = -27 (x = 0 before the step), E (2, 18), d_2 = -27 +
 * 4 + 6 = -17, E (3, 18), d_3 = -17 + 8 + 6 = -3, E (4, 18), d_4 = -3 + 12
 * + 6 = 15 >= 0, SE (5, 17).  Answers: E, right; d_1 = -27 typed with E,
 * right; d_2 = -18 typed with E, wrong (the hint), then E, right after the
 * hint; SE at k = 3 twice, wrong; SE at k = 4, right: 4 of 5 right, 1
 * after a hint.
 */
START_TEST(bresenham_circle_posed_and_answered)
{
	exercise_expect(NULL,
	                "exercise bresenham-circle 2\nkey 1\n"
	                "key p\nkey minus\nkey 2\nkey 7\nkey Return\nkey 1\n"
	                "key p\nkey minus\nkey 1\nkey 8\nkey Return\nkey 1\nkey 1\n"
	                "key 2\nkey 2\nkey 2\n",
	                &(ExerciseWant){.status = {"exercise: 4 of 5 right, 1 after a hint"},
	                                .yours = {{1, "(2, 18) -27 right"},
	                                          {2, "(3, 18) right after a hint"},
	                                          {3, "(4, 17) wrong"},
	                                          {4, "(5, 17) right"}}});
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_pose");
	TCase *t = tcase_create("pose");
	tcase_add_test(t, each_pose_is_its_key);
	tcase_add_test(t, one_lab_a_task);
	tcase_add_test(t, script_line_opens_the_lab_on_the_task);
	tcase_add_test(t, posed_task_is_answered);
	tcase_add_test(t, task_opens_its_own_lab);
	tcase_add_test(t, pose_is_undone);
	tcase_add_test(t, journal_names_the_task);
	tcase_add_test(t, bad_lines_refused);
	tcase_add_test(t, circle_posed_and_answered);
	tcase_add_test(t, bresenham_circle_posed_and_answered);
	suite_add_tcase(s, t);
	return s;
}
