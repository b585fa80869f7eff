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
#include "cglab/trace_pipeline.h"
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
				snprintf(why, len, "row %lld, %.40s: '%.500s', the key '%.500s'", (long long)k,
				         trace_header(key, c), a[c].text, b[c].text);
				return false;
			}
	}
	return true;
}

/*
 * Every algorithm a lab poses: on each seed, the lab's run is the task's,
 * every table of the key (transform's vertices, the pipeline's vertices
 * after assembly) the lab's table of that number, cell by cell, counted
 * from the lab's table of the key's first title (the pipeline view's
 * first table is its steps, one a stage, lab.h's row a step, and the
 * run's tables follow it), or from its first where none has that title
 * (a lab may title its run in its own words: the Fill lab's).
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
			Trace *run = mine; /* the lab's table titled as the key's first, else its first */
			while (run && strcmp(run->title, key->title))
				run = run->next;
			if (!run)
				run = mine;
			for (int n = 0; table_at(key, n); n++) {
				char why[1200];
				ck_assert_msg(table_at(run, n), "%s seed %d: no table %d", exercise_name(t.algo),
				              seeds[i], n);
				ck_assert_msg(same_table(table_at(run, n), table_at(key, n), why, sizeof why),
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

/* Every algorithm's tasks are posed by one lab, and a lab poses only its own. */
START_TEST(one_lab_a_task)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		int labs = 0;
		for (size_t i = 0; i < lab_count(); i++)
			labs += lab_at(i)->pose && (lab_at(i)->poses >> a & 1u);
		ck_assert_msg(labs == 1, "%s is posed by %d labs", exercise_name((ExerciseAlgo)a), labs);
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

/*
 * The statement stays in the panel above the question while the exercise
 * runs on the task (the status line's notice goes at the first key): after
 * an answer it still starts the panel; left (Escape) and begun again on a
 * line of the student's own, the exercise has no statement.
 */
START_TEST(statement_stays_in_the_panel)
{
	static const char *const statement = "Seed 7: Trace the Bresenham line from (27, 18)";
	Canvas c;
	App *a = lab_run(NULL, "exercise bresenham 7\nkey 1\n", &c);
	ck_assert(panel_has(&c, statement, THEME_DIM));
	ck_assert(panel_has(&c, "Exercise, k = 1: which pixel next?", THEME_ACCENT));
	lab_run_free(a, &c);
	a = lab_run(NULL, "exercise bresenham 7\nkey 1\nkey Escape\nclick 1 100 100\n"
	                  "click 1 130 120\nkey alt+e\n", &c);
	ck_assert(panel_has(&c, "Exercise, k = 0: which pixel next?", THEME_ACCENT));
	ck_assert(!panel_has(&c, "Seed 7:", THEME_DIM));
	lab_run_free(a, &c);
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
 * The tie: seed 1's walk (above) goes on p_5 = -4 + 13 = 9 >= 0, SE (7,
 * 12), p_6 = 9 + 15 - 24 = 0: the rule's SE (8, 11), but p = 0 is a tie
 * (exercise.h), and E (8, 12) is right too, as --answers marks it.
 * Answers: E E E SE E E SE right, then E at k = 7: right (the tie).
 */
START_TEST(circle_tie_takes_either_pixel)
{
	exercise_expect(NULL, "exercise circle 1\nkey 1\nkey 1\nkey 1\nkey 2\nkey 1\nkey 1\nkey 2\nkey 1\n",
	                &(ExerciseWant){.status = {"exercise: 8 of 8 right"},
	                                .yours = {{7, "(8, 12) right (tie)"}}});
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

/*
 * The Clipping lab's tasks (cohen-sutherland, liang-barsky,
 * sutherland-hodgman): a session is the script line, then the cells a
 * student types, each ended by Return.  The cases are alike on purpose,
 * as the typed exercise suite's: each holds its own task and answers.
 */
static void clip_session(char *script, size_t len, const char *line, const char *typed)
{
	snprintf(script, len, "%s", line);
	exercise_type(script, len, typed);
}

/*
 * Cohen-Sutherland, seed 7: the window x 15..39, y 15..30, the line from
 * (54, 13) to (38, 50).  Iteration 1: p0 is below and right (TBRL 0110),
 * p1 above (1000); the AND is 0000: clip.  p0's highest bit is bottom:
 * y = 15, x = 54 - 16 * 2/37 = 1966/37 = 53.135.  Iteration 2: p0 is
 * right (0010), p1 1000: clip p0 at right x = 39, y = 15 + 35 * (523/37)
 * / (560/37) = 15 + 523/16 = 47.6875.  Iteration 3: p0 (39, 47.69) is
 * above (1000), as p1: the AND is 1000, reject.  Answers: iteration 1
 * right; iteration 2's code0 first given as 0110 (the hint), then right;
 * iteration 3's verdict accept twice (wrong, the answer shown): 12 of the
 * 13 cells right, 1 after a hint.
 */
START_TEST(posed_cohen_sutherland_session)
{
	char script[8192];
	clip_session(script, sizeof script, "exercise cohen-sutherland 7\n",
	             "0110\n1000\nclip\nbottom\n53.14 15\n0110");
	exercise_expect(NULL, script,
	                &(ExerciseWant){
	                    .status = {"exercise: 5 of 5 right, 0 after a hint"},
	                    .panel = {{"Not 0110: try again with the hint.", THEME_ERROR},
	                              {"Hint: outcodes TBRL: top y > ymax", THEME_TEXT}}});
	clip_session(script, sizeof script, "exercise cohen-sutherland 7\n",
	             "0110\n1000\nclip\nbottom\n53.14 15\n0110\n0010\n1000\nclip\nright\n"
	             "(39, 47.69)\n1000\n1000\naccept\naccept");
	exercise_expect(NULL, script,
	                &(ExerciseWant){
	                    .status = {"exercise: 12 of 13 right, 1 after a hint"},
	                    .yours = {{0, "0110 | 1000 | clip | bottom | 53.14 15 right"},
	                              {1, "0010 | 1000 | clip | right | (39, 47.69) right after a hint"},
	                              {2, "1000 | 1000 | accept wrong (2 of 3 right)"}},
	                    .panel = {{"Exercise done: 12 of 13 right, 1 after a hint.",
	                               THEME_ACCENT}}});
}
END_TEST

/*
 * Liang-Barsky, seed 7: the window x 20..45, y 17..38, the line from
 * (8, 1) to (44, 10): dx = 36, dy = 9.  Left: p = -36, q = 8 - 20 =
 * -12, r = 1/3, entering: u1 = max(0, 1/3) = 1/3, u2 = 1.  Right: p = 36,
 * q = 45 - 8 = 37, r = 37/36 > 1, leaving: u2 = min(1, 37/36) = 1.
 * Bottom: p = -9, q = 1 - 17 = -16, r = 16/9 > u2: rejected, u1 and u2
 * as they were.  Answers: right, but the right boundary's u2 given as
 * 1.03 (r itself) twice: wrong, the answer shown; 5 of 6 right.
 */
START_TEST(posed_liang_barsky_session)
{
	char script[8192];
	clip_session(script, sizeof script, "exercise liang-barsky 7\n", "0.33\n1\n0.33\n1.03");
	exercise_expect(NULL, script,
	                &(ExerciseWant){
	                    .status = {"exercise: 3 of 3 right, 0 after a hint"},
	                    .panel = {{"Not 1.03: try again with the hint.", THEME_ERROR},
	                              {"Hint: p = -dx, dx, -dy, dy", THEME_TEXT}}});
	clip_session(script, sizeof script, "exercise liang-barsky 7\n",
	             "0.33\n1\n0.33\n1.03\n1.03\n0.333\n1");
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 5 of 6 right, 0 after a hint"},
	                                .yours = {{0, "0.33 | 1 right"},
	                                          {1, "0.33 | 1.03 wrong (1 of 2 right)"},
	                                          {2, "0.333 | 1 right"}},
	                                .panel = {{"Exercise done: 5 of 6 right, 0 after a hint.",
	                                           THEME_ACCENT}}});
}
END_TEST

/*
 * Sutherland-Hodgman, seed 7: the window x 14..36, y 19..40, the polygon
 * v0 (10, 18), v1 (16, 13), v2 (19, 26), v3 (13, 24), clipped bottom,
 * right, top, left.  Bottom (y >= 19), s -> p from v3 -> v0: in-out, the
 * crossing (13 - 3 * 5/6, 19) = (10.5, 19); v0 -> v1 out-out; v1 -> v2
 * out-in, (16 + 3 * 6/13, 19) = (17.38, 19) and v2; v2 -> v3 in-in, v3.
 * Right (x <= 36) and top (y <= 40) keep all four.  Left (x >= 14): from
 * (13, 24) -> (10.5, 19) out-out; -> (17.38, 19) out-in, (14, 19) and
 * (17.38, 19); -> (19, 26) in-in; -> (13, 24) in-out, (14, 26 - 2 * 5/6)
 * = (14, 24.33).  Answers: the bottom's list first without its
 * crossings (the hint), then right; the others right: 4 of 4, 1 after a
 * hint.
 */
START_TEST(posed_sutherland_hodgman_session)
{
	char script[8192];
	clip_session(script, sizeof script, "exercise sutherland-hodgman 7\n",
	             "(19, 26) (13, 24)");
	exercise_expect(NULL, script,
	                &(ExerciseWant){
	                    .panel = {{"Exercise, edge = 1: the output list after this clip edge?",
	                               THEME_ACCENT},
	                              {"Not (19, 26) (13, 24): try again with the hint.", THEME_ERROR},
	                              {"Hint: edge s -> p: in-in emits p, in-out the crossing",
	                               THEME_TEXT}}});
	clip_session(script, sizeof script, "exercise sutherland-hodgman 7\n",
	             "(19, 26) (13, 24)\n(10.5, 19) (17.38, 19) (19, 26) (13, 24)\n"
	             "10.5 19 17.38 19 19 26 13 24\n(10.5, 19) (17.38, 19) (19, 26) (13, 24)\n"
	             "(14, 19) (17.38, 19) (19, 26) (14, 24.33)");
	exercise_expect(NULL, script,
	                &(ExerciseWant){
	                    .status = {"exercise: 4 of 4 right, 1 after a hint"},
	                    .yours = {{0, "(10.5, 19) (17.38, 19) (19, 26) (13, 24) right after a hint"},
	                              {3, "(14, 19) (17.38, 19) (19, 26) (14, 24.33) right"}},
	                    .panel = {{"Exercise done: 4 of 4 right, 1 after a hint.",
	                               THEME_ACCENT}}});
}
END_TEST

/*
 * Seed 3's scan-line task in the Fill lab: the polygon (9, 16) (29, 16)
 * (23, 20) (10, 27), even-odd.  The edge (9, 16)-(29, 16) is horizontal,
 * never active; (29, 16)-(23, 20) is active on 16 <= y < 20, x = 29 at
 * y = 16, 1/m = -6/4 = -1.5; (10, 27)-(9, 16) on 16 <= y < 27, x = 9,
 * 1/m = 1/11.  Line 16 crosses them at 9 and 29, its span ceil(9) ..
 * ceil(29) - 1 = 9..28; line 17 at 9 + 1/11 = 9.09 and 29 - 1.5 = 27.5,
 * its span ceil(9.09) .. ceil(27.5) - 1 = 10..27; line 18 at 9.18 and 26,
 * 10..25.  Answers: line 16 right; line 17's crossings right, its span
 * 10..28 wrong (the hint), then right after it; line 18's crossings
 * right, its span 10..26 wrong twice (the answer shown): 5 of 6 right,
 * one after a hint.
 */
START_TEST(scanline_task_answered)
{
	exercise_expect(NULL, "exercise scanline 3\n",
	                &(ExerciseWant){.status = {"Seed 3: Fill the polygon (9, 16), (29, 16), "
	                                           "(23, 20), (10, 27)"},
	                                .panel = {{"Exercise, y = 16: this scan line's crossings (x)?",
	                                           THEME_ACCENT}}});

	char script[8192] = "exercise scanline 3\n";
	exercise_type(script, sizeof script, "9 29\n9..28\n9.09 27.5\n10..28\n10..27\n9.18 26\n"
	                                     "10..26\n10..26");
	exercise_expect(
	    NULL, script,
	    &(ExerciseWant){.status = {"Polygon filling | scan-line fill",
	                               "exercise: 5 of 6 right, 1 after a hint"},
	                    .yours = {{0, "9 29 | 9..28 right"},
	                              {1, "9.09 27.5 | 10..27 right after a hint"},
	                              {2, "9.18 26 | 10..26 wrong (1 of 2 right)"}},
	                    .panel = {{"Wrong: its spans (x0..x1 each) is 10..25.", THEME_ERROR}}});
}
END_TEST

/*
 * The magnifier's picture of a posed task is the task's pixels: the Fill
 * lab's caption swatch (12 pixels square at (10, 8), under the caption's
 * text, which that picture hides) is not drawn over them.  Seed 3's
 * polygon's top edge runs along y = 16 from x = 9, in the lab's outline
 * colour, THEME_TEXT; (12, 12) above it is the paper.
 */
/*
 * The Fill lab posed on seed's task of algo, ms of time passed, its
 * stepper's picture at step 0 drawn as the magnifier's (its text hidden)
 * into c, a new canvas.
 */
static void fill_posed_picture(ExerciseAlgo algo, int seed, unsigned ms, Canvas *c)
{
	const Lab *lab = lab_find("fill");
	ExerciseTask t;
	exercise_generate(algo, (uint64_t)seed, &t);
	void *state = lab->create(LAB_W, LAB_H - THEME_STATUS_H);
	ck_assert(state && lab->pose(state, &t));
	if (ms)
		ck_assert(lab->tick(state, ms, 0));
	ck_assert(canvas_new(c, LAB_W, LAB_H - THEME_STATUS_H));
	font_hide_text(c);
	lab->steps->draw(state, c, 0);
	font_show_text();
	lab->destroy(state);
}

START_TEST(fill_magnifier_shows_the_task)
{
	Canvas c;
	fill_posed_picture(EXERCISE_SCANLINE, 3, 0, &c);
	ck_assert_uint_eq(canvas_get(&c, 15, 16, 0), THEME_TEXT);
	ck_assert_uint_eq(canvas_get(&c, 12, 12, 0), THEME_BG);
	canvas_free(&c);
}
END_TEST

/*
 * Seed 3's flood-fill task: the region of white pixels x 3..5, y 1..4 in
 * a black ring, the blue island (3, 2) not in it, 4-connected, FloodFill4
 * (right, left, down, up), from (4, 2), given.  fill(5, 2) (right), whose
 * right is black and left set: down, (5, 3); its right black, left (4, 3);
 * its right set, left (3, 3); its left black, down (3, 4).  Answers: (5, 2)
 * right; (5, 1) (up before down: the hint) then (5, 3) right after it;
 * (4, 3) and (3, 3) right; the island (3, 2) twice, wrong (the answer
 * shown, (3, 4)): 4 of 5 right, 1 after a hint.
 */
START_TEST(flood_fill_task_answered)
{
	char script[8192] = "exercise flood-fill 3\n";
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"Seed 3: Flood-fill the white region from the seed "
	                                           "(4, 2), ringed, 4-connected"},
	                                .panel = {{"Exercise, order = 1: the next pixel set (x, y)?",
	                                           THEME_ACCENT}}});
	exercise_type(script, sizeof script, "5 2\n5 1\n5 3\n4 3\n3 3\n3 2\n3 2");
	exercise_expect(
	    NULL, script,
	    &(ExerciseWant){.status = {"flood fill, 4-connected", "exercise: 4 of 5 right, 1 after a hint"},
	                    .yours = {{0, "given"},
	                              {1, "5 2 right"},
	                              {2, "5 3 right after a hint"},
	                              {5, "3 2 wrong (0 of 1 right)"}},
	                    .panel = {{"Wrong: the next pixel set (x, y) is 3, 4.", THEME_ERROR}}});
}
END_TEST

/*
 * Seed 3's boundary-fill task: inside the black boundary, the pixels
 * (7, 1), (7, 2) and x 4..7, y 3..5, 4-connected, the manual's
 * boundaryFill4 (right, down, left, up), from (6, 4).  fill(7, 4)
 * (right); its right is the boundary: down, (7, 5); its right and down
 * boundary: left, (6, 5).  Answers: (7, 4) right; the boundary pixel
 * (8, 4) (the hint), then (7, 5) right after it; (6, 5) right: 3 of 3,
 * 1 after a hint.
 */
START_TEST(boundary_fill_task_answered)
{
	char script[8192] = "exercise boundary-fill 3\n";
	exercise_type(script, sizeof script, "7 4\n8 4\n7 5\n6 5");
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"boundary fill, 4-connected",
	                                           "exercise: 3 of 3 right, 1 after a hint"},
	                                .yours = {{1, "7 4 right"},
	                                          {2, "7 5 right after a hint"},
	                                          {3, "6 5 right"}}});
}
END_TEST

/*
 * Seed 3's span-fill task: the white pixels x 4..8, y 2..5 in a black
 * ring, 4-connected, from (4, 2).  The seed is pushed (line 2 over 4..4,
 * down), popped and its run filled, 4..8 (black at 3 and 9); after a
 * fill, line y + dir over the run is pushed, (3, 4..8), then the leaks on
 * line y - dir past the parent, the seed's empty one at x 4: left of it
 * 4..4, right of it 5..8.  Line 3's pop, fill (4..8) and push of line 4
 * over 4..8 follow (no leak: the run is its parent's), then line 4's of
 * line 5 over 4..8.  Answers: (2, 4, 4), (3, 4, 8) right; line 1 over the
 * whole run (the hint), then 4..4 right after it; (1, 5, 8), (4, 4, 8)
 * right; line 5 over 4..7 twice, wrong (the answer shown): 5 of 6 right,
 * 1 after a hint.
 */
START_TEST(span_fill_task_answered)
{
	char script[8192] = "exercise span-flood-fill 3\n";
	exercise_type(script, sizeof script,
	              "2 4 4\n3 4 8\n1 4 8\n1 4 4\n1 5 8\n4 4 8\n5 4 7\n5 4 7");
	exercise_expect(
	    NULL, script,
	    &(ExerciseWant){.status = {"flood fill, 4-connected", "exercise: 5 of 6 right, 1 after a hint"},
	                    .yours = {{0, "2 4 4 right"},
	                              {4, "1 4 4 right after a hint"},
	                              {13, "5 4 7 wrong (0 of 1 right)"}},
	                    .panel = {{"Wrong: the next span pushed: y, x0, x1 is 5, 4, 8.",
	                               THEME_ERROR}}});
}
END_TEST

/*
 * A posed seed fill's paper is the task's: white, the picture at the
 * top-left (seed 3's flood fill: black at (2, 0), blue at (3, 2)), white
 * beyond it.  Animate is on, and after 20 ms (6 of the 11 pixels at 300 a
 * second) its fill has set pixels of the paper, but the stepper's picture
 * is the run's at step 0, without the animation's marker (a frame in the
 * accent colour round its last pixel).
 */
START_TEST(seed_fill_paper_is_the_task)
{
	Canvas c;
	fill_posed_picture(EXERCISE_FLOOD_FILL, 3, 20, &c);
	ck_assert_uint_eq(canvas_get(&c, 2, 0, 0), EXERCISE_OUTLINE);
	ck_assert_uint_eq(canvas_get(&c, 3, 2, 0), EXERCISE_ISLAND);
	ck_assert_uint_eq(canvas_get(&c, 4, 2, 0), EXERCISE_BACKGROUND);
	ck_assert_uint_eq(canvas_get(&c, 100, 100, 0), EXERCISE_BACKGROUND);
	ck_assert_int_eq(count_color(&c, (Rect){0, 0, 16, 16}, THEME_ACCENT), 0);
	canvas_free(&c);
}
END_TEST

/*
 * Transformations.  Seed 5 transforms the triangle (10, 6), (11, 9), (4,
 * 10) by scale 2 2, then reflect-y: S = [2 0 0; 0 2 0; 0 0 1] is the
 * product after step 1; the mirror in the y axis, [-1 0 0; 0 1 0; 0 0 1],
 * on the left of it gives [-2 0 0; 0 2 0; 0 0 1]: (x, y) goes to (-2x,
 * 2y), the vertices to (-20, 12), (-22, 18) and (-8, 20).  Answers: S,
 * right; [2 0 0; 0 -2 0; 0 0 1] (the x axis's mirror), wrong (the hint),
 * then the product, right after the hint; (-20, 12), right; (22, 18)
 * twice, wrong (the answer shown); (-8, 20), right: 4 of 5 right, 1 after
 * a hint.
 */
START_TEST(transform_posed_and_answered)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise transform 5\n", &c);
	ck_assert_ptr_eq(app_lab(a), lab_find("transform"));
	status_has(a, "Seed 5: Transform the polygon (10, 6), (11, 9), (4, 10) by a scaling with "
	              "sx = 2, sy = 2 about the origin, then a reflection in the y-axis");
	ck_assert(panel_has(&c, "Exercise, k = 1: the product after step 1", THEME_ACCENT));
	lab_run_free(a, &c);
	static const char *const answers[] = {
		"2 0 0 0 2 0 0 0 1", "2 0 0 0 -2 0 0 0 1", "-2 0 0 0 2 0 0 0 1",
		"-20 12",            "22 18",              "22 18",
		"-8 20",
	};
	char script[4096] = "exercise transform 5\n";
	for (size_t i = 0; i < sizeof answers / sizeof answers[0]; i++)
		lab_type_text(script, sizeof script, answers[i]);
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 4 of 5 right, 1 after a hint"}});
}
END_TEST

/*
 * The Curves lab opened by script (an exercise line) on its task: the
 * status line states it, the panel asks the first step.  The cases that
 * use it are written alike on purpose, as the typed exercise suite's:
 * each holds its own task, answers and expected values.
 */
static App *curves_posed(const char *script, const char *statement, const char *asked, Canvas *c)
{
	App *a = lab_run(NULL, script, c);
	ck_assert_ptr_eq(app_lab(a), lab_find("curves"));
	status_has(a, statement);
	ck_assert(panel_has(c, asked, THEME_ACCENT));
	return a;
}

/*
 * Curves, seed 4's Bezier task: t = 0.5, the control points (34, 9),
 * (19, 25), (4, 2), (7, 19), (24, 24), so each level is the midpoints of
 * the one before.  Level 1: (26.5, 17) (11.5, 13.5) (5.5, 10.5)
 * (15.5, 21.5); level 2: (19, 15.25) (8.5, 12) (10.5, 16); level 3:
 * (13.75, 13.625) (9.5, 14); level 4, the curve's point:
 * ((13.75 + 9.5) / 2, (13.625 + 14) / 2) = (11.625, 13.8125).  Typed:
 * level 1 right; level 2 with 61 for 16 (the hint), then right; level 3
 * rounded to two decimals, 13.63 (within 0.01); level 4 "12 14" twice
 * (0.375 off, wrong also as worked from the level 3 typed).  Four levels
 * asked, three right, one after a hint.  The caption moves off the
 * points under it, (34, 9) and (7, 19) on its line (y 8 to 18): to
 * 34 + 3 (the point's square) + 10 = 47.
 */
START_TEST(curves_poses_the_bezier_task)
{
	char script[8192] = "exercise bezier 4\n";
	Canvas c;
	App *a = curves_posed(script,
	                      "Seed 4: Find the point at t = 0.5 of the Bezier curve with the "
	                      "control points (34, 9), (19, 25)",
	                      "Exercise, level = 1: the points of level 1 (x, y each)?", &c);
	ck_assert(text_shown(&c, 47, THEME_CAPTION_Y, "Bezier of degree 4", THEME_ACCENT));
	lab_run_free(a, &c);

	exercise_type(script, sizeof script,
	              "26.5 17 11.5 13.5 5.5 10.5 15.5 21.5\n19 15.25 8.5 12 10.5 61");
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 1 of 1 right, 0 after a hint"},
	                                .panel = {{"Not 19 15.25 8.5 12 10.5 61: try again with the hint.",
	                                           THEME_ERROR}}});

	exercise_type(script, sizeof script,
	              "19 15.25 8.5 12 10.5 16\n13.75 13.63 9.5 14\n12 14\n12 14");
	exercise_expect(
	    "curves", script,
	    &(ExerciseWant){.status = {"exercise: 3 of 4 right, 1 after a hint"},
	                    .yours = {{2, "19 15.25 8.5 12 10.5 16 right after a hint"},
	                              {3, "13.75 13.63 9.5 14 right"},
	                              {4, "12 14 wrong (0 of 1 right)"}}});
}
END_TEST

/*
 * Curves, seed 2's Koch task: the Koch curve to depth 3 on a segment of
 * 27 pixels.  Depth n has 4^n segments of 27 / 3^n and a total length of
 * 27 (4/3)^n: 4 and 36, 16 and 48, 64 and 64.  Typed: depth 1 right;
 * depth 2's length 38 (the hint), then 48; depth 3's segments right, its
 * length 81 twice (wrong).  Six cells asked, five right, one after a
 * hint.  The segment lies in the left half of the 640 pixel canvas,
 * beside the magnifier: from (320 - 27) / 2 = 146.5 to 173.5, so column
 * 160 has its pixels.
 */
START_TEST(curves_poses_the_koch_task)
{
	char script[4096] = "exercise koch 2\n";
	Canvas c;
	App *a = curves_posed(script, "Seed 2: Trace the Koch curve on a segment of length 27 to depth 3.",
	                      "Exercise, n = 1: the number of segments at depth 1?", &c);
	bool drawn = false;
	for (int y = 0; y < c.height; y++)
		drawn |= canvas_get(&c, 160, y, 0) == THEME_PREVIEW;
	ck_assert_msg(drawn, "no pixel of the segment in column 160");
	lab_run_free(a, &c);

	exercise_type(script, sizeof script, "4\n36\n16\n38");
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 3 of 3 right, 0 after a hint"},
	                                .panel = {{"Not 38: try again with the hint.", THEME_ERROR}}});

	exercise_type(script, sizeof script, "48\n64\n81\n81");
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 5 of 6 right, 1 after a hint"}});
}
END_TEST

/*
 * Whether the one-line text is drawn in colour with its first cell's
 * top-left corner anywhere in r: text_shown's test, quiet, at each place.
 */
static bool text_in(const Canvas *c, Rect r, const char *text, uint32_t color)
{
	for (int y = r.y0; y < r.y1; y++)
		for (int x = r.x0; x < r.x1; x++) {
			bool all = true;
			for (int i = 0; text[i] && all; i++)
				for (int gy = 0; gy < FONT_CELL_H && all; gy++)
					for (int gx = 0; gx < FONT_CELL_W && all; gx++) {
						bool ink = gx < FONT_GLYPH_W && gy < FONT_GLYPH_H &&
						           font_glyph_ink(text[i], gx, gy);
						int px = x + i * FONT_CELL_W + gx, py = y + gy;
						all = ink == (canvas_get(c, px, py, ~color) == color);
					}
			if (all)
				return true;
		}
	return false;
}

/* The world panel of the Clipping lab at 640x480: left of the viewport panel. */
static const Rect WORLD = {0, 0, 400, LAB_H - THEME_STATUS_H};

/* The Clipping lab in exercise mode after the script: its frame in *c. */
static App *clip_frame(const char *line, const char *typed, Canvas *c)
{
	char script[8192];
	clip_session(script, sizeof script, line, typed);
	if (!typed[0]) /* nothing typed: the task alone, no Return */
		snprintf(script, sizeof script, "%s", line);
	return lab_run(NULL, script, c);
}

/*
 * Nothing shown before its step (issue #28): Cohen-Sutherland, seed 7 (the
 * task of posed_cohen_sutherland_session).  At k = 0 the picture labels
 * neither endpoint's outcode (0110, 1000: step 0's questions) nor numbers
 * a crossing; after step 0 both outcodes and crossing 1 show, crossing 2
 * not; after step 1, crossing 2.
 */
START_TEST(cohen_sutherland_reveals_by_step)
{
	Canvas c;
	App *a = clip_frame("exercise cohen-sutherland 7\n", "", &c);
	ck_assert(panel_has(&c, "Exercise, iter = 1", THEME_ACCENT));
	ck_assert(!text_in(&c, WORLD, "0110", THEME_OUTSIDE));
	ck_assert(!text_in(&c, WORLD, "1000", THEME_OUTSIDE));
	ck_assert(!text_in(&c, WORLD, "1", THEME_TEXT));
	lab_run_free(a, &c);
	a = clip_frame("exercise cohen-sutherland 7\n", "0110\n1000\nclip\nbottom\n53.14 15", &c);
	ck_assert(panel_has(&c, "Exercise, iter = 2", THEME_ACCENT));
	ck_assert(text_in(&c, WORLD, "0110", THEME_OUTSIDE));
	ck_assert(text_in(&c, WORLD, "1000", THEME_OUTSIDE));
	ck_assert(text_in(&c, WORLD, "1", THEME_TEXT));
	ck_assert(!text_in(&c, WORLD, "2", THEME_TEXT));
	lab_run_free(a, &c);
	a = clip_frame("exercise cohen-sutherland 7\n",
	               "0110\n1000\nclip\nbottom\n53.14 15\n0010\n1000\nclip\nright\n39 47.69", &c);
	ck_assert(panel_has(&c, "Exercise, iter = 3", THEME_ACCENT));
	ck_assert(text_in(&c, WORLD, "2", THEME_TEXT));
	lab_run_free(a, &c);
}
END_TEST

/*
 * Sutherland-Hodgman, seed 7 (posed_sutherland_hodgman_session's task):
 * while the polygon is stepped the caption's first line names
 * Sutherland-Hodgman, not the line clipper.
 */
START_TEST(sutherland_hodgman_caption_names_it)
{
	Canvas c;
	App *a = clip_frame("exercise sutherland-hodgman 7\n", "", &c);
	ck_assert(text_shown(&c, THEME_CAPTION_X, THEME_CAPTION_Y, "Sutherland-Hodgman, clipped",
	                     THEME_ACCENT));
	lab_run_free(a, &c);
}
END_TEST

/*
 * Primitives.  The whole posed run is --trace pipeline's on the task, the
 * fragments too (the key stops before them): the task's state as the
 * generator makes it, the key's colours, --trace's rasterization state;
 * and the view it opens is the pipeline view of the posed task, stage 0.
 */
START_TEST(pipeline_pose_is_the_whole_trace)
{
	const Lab *lab = lab_find("primitives");
	for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_PIPELINE, (uint64_t)seeds[i], &t);
		void *state = lab->create(LAB_W, LAB_H - THEME_STATUS_H);
		ck_assert_ptr_nonnull(state);
		ck_assert(lab->pose(state, &t));
		PipeState st;
		exercise_pipe_state(&t, &st);
		double xy[EXERCISE_MAX_POLY][2];
		uint32_t colors[EXERCISE_MAX_POLY];
		for (int v = 0; v < t.npoly; v++) {
			xy[v][0] = t.px[v];
			xy[v][1] = t.py[v];
			colors[v] = exercise_pipe_color(v);
		}
		Trace *mine = lab->steps->trace(state);
		Trace *cli = trace_pipeline(&st, (ImmPrim)t.prim, (const double(*)[2])xy, colors,
		                            (size_t)t.npoly);
		ck_assert_ptr_nonnull(mine);
		ck_assert_ptr_nonnull(cli);
		ck_assert_int_eq(trace_rows(mine), 7); /* the view's steps, object to framebuffer */
		for (int n = 0; n < 3; n++) {
			char why[1200];
			ck_assert_msg(table_at(mine, n + 1) && table_at(cli, n), "seed %d: no table %d",
			              seeds[i], n);
			ck_assert_msg(same_table(table_at(mine, n + 1), table_at(cli, n), why, sizeof why),
			              "seed %d, table %d: %s", seeds[i], n, why);
		}
		char status[512];
		lab->status(state, status, sizeof status);
		ck_assert_msg(strstr(status, "pipeline view of the posed task") == status, "%s", status);
		trace_free(mine);
		trace_free(cli);
		lab->destroy(state);
	}
}
END_TEST

/*
 * Seed 1: GL_LINES (3, 2), (0, 10), modelview glTranslate(-3, -2), the
 * plane moved to z = -4, glFrustum(-2, 2, -5, 5, 2, 6), glViewport(33, 25,
 * 203, 254).  v0 = (3, 2): eye (3 - 3, 2 - 2, -4, 1) = (0, 0, -4, 1);
 * clip x_c = (2 n x_e + (r + l) z_e) / (r - l) = 0, y_c = 0, z_c = -((f +
 * n) z_e + 2 f n) / (f - n) = -(8 (-4) + 24) / 4 = 2, w_c = -z_e = 4; NDC
 * (0, 0, 2 / 4) = (0, 0, 0.5); window x_w = 33 + (0 + 1) 203 / 2 = 134.5,
 * y_w = 25 + (0 + 1) 254 / 2 = 152.  All four right: 4 of 4.  Its
 * opening checked as the Lines case's is, and its answers as the typed
 * exercises' (test_lab_exercise_typed): alike on purpose, each lab's own
 * task and words in the same few lines.
 */
START_TEST(pipeline_posed_and_answered)
{
	Canvas c;
	App *a = lab_run(NULL, "exercise pipeline 1\n", &c);
	ck_assert_ptr_eq(app_lab(a), lab_find("primitives"));
	status_has(a, "Seed 1: Take the GL_LINES (3, 2), (0, 10) through the pipeline");
	ck_assert(panel_has(&c, "Exercise, step = 1: eye coordinates of v0 (input 1): x, y, z, w?",
	                    THEME_ACCENT));
	lab_run_free(a, &c);
	char script[4096] = "exercise pipeline 1\n";
	static const char *const right[] = {"0 0 -4 1", "0 0 2 4", "0 0 0.5", "134.5 152"};
	for (size_t i = 0; i < sizeof right / sizeof right[0]; i++)
		lab_type_text(script, sizeof script, right[i]);
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 4 of 4 right, 0 after a hint"},
	                                .yours = {{0, "0 0 -4 1 right"},
	                                          {1, "0 0 2 4 right"},
	                                          {2, "given"},
	                                          {3, "0 0 0.5 right"},
	                                          {4, "134.5 152 right"}}});
}
END_TEST

/*
 * Seed 2: GL_LINE_LOOP (0, 4), (0, 2), modelview glScale(2, 2),
 * glOrtho(-6, 4, -1, 9, -1, 1), glViewport(9, 7, 163, 195).  v0 = (0, 4):
 * eye (0, 8, 0, 1); clip x_c = 2 (0 + 6) / 10 - 1 = 0.2, y_c = 2 (8 + 1) /
 * 10 - 1 = 0.8, z_c = 0, w_c = 1; NDC (0.2, 0.8, 0); window x_w = 9 + 1.2
 * 163 / 2 = 106.8, y_w = 7 + 1.8 195 / 2 = 182.5.  The eye right; the eye
 * typed again for the clip, wrong: the projection's rule as the hint, then
 * right after it; the NDC right; the window's y cut to 182 (0.5 off), then
 * 106 182: wrong.  3 of 4 right, 1 after a hint.
 */
START_TEST(pipeline_hint_and_wrong)
{
	char script[4096] = "exercise pipeline 2\n";
	lab_type_text(script, sizeof script, "0 8 0 1");
	lab_type_text(script, sizeof script, "0 8 0 1");
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 1 of 1 right, 0 after a hint"},
	                                .panel = {{"Not 0 8 0 1: try again with the hint.", THEME_ERROR},
	                                          {"Hint: projection glOrtho(-6, 4, -1, 9, -1, 1)",
	                                           THEME_TEXT}}});
	lab_type_text(script, sizeof script, "0.2 0.8 0 1");
	lab_type_text(script, sizeof script, "0.2 0.8 0");
	lab_type_text(script, sizeof script, "106.8 182");
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 3 of 3 right, 1 after a hint"},
	                                .panel = {{"Hint: viewport (9, 7, 163, 195): x_w = 9 + (x_n + 1) "
	                                           "163 / 2", THEME_TEXT}}});
	lab_type_text(script, sizeof script, "106 182");
	exercise_expect(NULL, script,
	                &(ExerciseWant){.status = {"exercise: 3 of 4 right, 1 after a hint"},
	                                .yours = {{1, "0.2 0.8 0 1 right after a hint"},
	                                          {3, "0.2 0.8 0 right"},
	                                          {4, "106 182 wrong (0 of 1 right)"}}});
}
END_TEST

/*
 * A posed task's vertices are its own (object coordinates, not pixels): in
 * the draw view a click is refused and adds none; after Clear a click is
 * the user's vertex again.
 */
START_TEST(pipeline_task_keeps_its_vertices)
{
	const Lab *lab = lab_find("primitives");
	void *state = lab->create(LAB_W, LAB_H - THEME_STATUS_H);
	ck_assert_ptr_nonnull(state);
	ExerciseTask t;
	exercise_generate(EXERCISE_PIPELINE, 2, &t);
	ck_assert(lab->pose(state, &t));
	const Choice *view = NULL;
	for (size_t i = 0; i < lab->menu_len; i++)
		if (lab->menu[i].label && !strcmp(lab->menu[i].label, "Pipeline view"))
			view = &lab->menu[i];
	ck_assert_ptr_nonnull(view);
	choice_apply(view, state); /* the draw view */
	ck_assert_int_eq(lab->steps->count(state), 0);
	lab->press(state, 100, 100);
	ck_assert_str_eq(lab->refusal(state),
	                 "the posed task's vertices are its own: Delete clears it to click yours");
	char st[512];
	lab->status(state, st, sizeof st);
	ck_assert_msg(strstr(st, "GL_LINE_LOOP | 2 vertices") == st, "%s", st);
	lab->clear(state);
	ck_assert(lab->press(state, 100, 100)); /* the gallery's type there, then a vertex */
	ck_assert(lab->press(state, 100, 100));
	ck_assert_ptr_null(lab->refusal(state));
	lab->status(state, st, sizeof st);
	ck_assert_msg(strstr(st, " | 1 vertices") != NULL, "%s", st);
	lab->destroy(state);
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
	tcase_add_test(t, statement_stays_in_the_panel);
	tcase_add_test(t, pose_is_undone);
	tcase_add_test(t, journal_names_the_task);
	tcase_add_test(t, bad_lines_refused);
	tcase_add_test(t, circle_posed_and_answered);
	tcase_add_test(t, circle_tie_takes_either_pixel);
	tcase_add_test(t, bresenham_circle_posed_and_answered);
	tcase_add_test(t, posed_cohen_sutherland_session);
	tcase_add_test(t, posed_liang_barsky_session);
	tcase_add_test(t, posed_sutherland_hodgman_session);
	tcase_add_test(t, scanline_task_answered);
	tcase_add_test(t, fill_magnifier_shows_the_task);
	tcase_add_test(t, transform_posed_and_answered);
	tcase_add_test(t, curves_poses_the_bezier_task);
	tcase_add_test(t, curves_poses_the_koch_task);
	tcase_add_test(t, cohen_sutherland_reveals_by_step);
	tcase_add_test(t, sutherland_hodgman_caption_names_it);
	tcase_add_test(t, flood_fill_task_answered);
	tcase_add_test(t, boundary_fill_task_answered);
	tcase_add_test(t, span_fill_task_answered);
	tcase_add_test(t, seed_fill_paper_is_the_task);
	tcase_add_test(t, pipeline_pose_is_the_whole_trace);
	tcase_add_test(t, pipeline_posed_and_answered);
	tcase_add_test(t, pipeline_hint_and_wrong);
	tcase_add_test(t, pipeline_task_keeps_its_vertices);
	suite_add_tcase(s, t);
	return s;
}
