/*
 * The exercise mode in the labs that step (e: predict, then reveal),
 * driven headless by event scripts as the window is: the marks, the
 * score, the hint from the trace notes, the answers column, ties, and the
 * stepper held while a step is asked.  The expected steps come from the
 * textbook's arithmetic, worked out in the comments, not from cglab.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ui/tablepanel.h"
#include "ui/zoom.h"
#include "exerciseutil.h"

/* The line (100, 100) -> (130, 120) in window pixels, Bresenham, then e. */
static const char *const bresenham_line = "key b\nclick 1 100 100\nclick 1 130 120\nkey e\n";

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * dx = 30, dy = 20 (y up: the line falls, so the minor step is y - 1 in
 * the lab's coordinates).  The textbook: p0 = 2dy - dx = 10 >= 0, the
 * diagonal (2); p1 = 10 + 2dy - 2dx = -10 < 0, straight on (1); p2 = -10 +
 * 2dy = 30, the diagonal; p3 = 30 - 20 = 10, the diagonal.  In lab
 * coordinates the start (100, 100) is (-220, 132).
 * Answers: step 1 right (2); step 2 wrong (2), then the hint, wrong
 * again (2): shown; step 3 with p typed, 30, right (2); step 4 with
 * p = 11 typed, wrong (hint), then 2 alone: right after the hint.
 */
START_TEST(bresenham_session_marks_and_scores)
{
	char script[1024];
	snprintf(script, sizeof script,
	         "%skey 2\nkey 2\nkey 2\nkey p\nkey 3\nkey 0\nkey Return\nkey 2\n"
	         "key p\nkey 1\nkey 1\nkey Return\nkey 2\n",
	         bresenham_line);
	/* Step 4 is asked again after the wrong value, with the hint: the notes' rule line. */
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){
	        .status = {"step 3 of 30", "exercise: 2 of 3 right, 0 after a hint"},
	        .yours = {{0, "(-219, 131) right"},
	                  {1, "(-218, 130) wrong"},
	                  {2, "(-217, 130) 30 right"},
	                  {3, ""}},
	        .panel_at = {
	            {"Not (-216, 129) with that value: try again with the hint.", THEME_ERROR, 4,
	             2},
	            {"Hint: p < 0: x + 1, same y, p += 2dy; p >= 0: x + 1, y - 1, p += 2dy - 2dx",
	             THEME_TEXT, 4, 3}}});

	snprintf(script + strlen(script), sizeof script - strlen(script), "key 2\n");
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){
	        .status = {"step 4 of 30", /* 4 shown, the 5th asked */
	                   "exercise: 3 of 4 right, 1 after a hint"},
	        .yours = {{3, "(-216, 129) right after a hint"}},
	        .panel_at = {
	            {"Exercise, k = 4: which pixel next?  1: x + 1, same y (-215, 129)  "
	             "2: x + 1, y - 1 (-215, 128)",
	             THEME_ACCENT, 3, 0},
	            {"Right after the hint: k = 3 plots (-216, 129), p_k = 10.", THEME_TEXT, 3,
	             2}}});
}
END_TEST

/*
 * The panel names the step asked as the trace table's first column does,
 * not by a count of its own: a line's first decision is the table's row
 * k = 0 (the textbook's p0), a Cohen-Sutherland line's first iteration
 * the row iter = 1 (that table counts from 1), and the verdict names the
 * step answered so too.  The clipping line is (-20, 40) -> (60, 120)
 * typed in the window 0 0 .. 100 100, both endpoints outside.
 */
static void panel_names_row(const char *lab, const char *script, const char *header,
                            const char *first, const char *want)
{
	Canvas c;
	App *a = lab_run(lab, script, &c);
	Trace *t = app_trace(a);
	ck_assert_ptr_nonnull(t);
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(t, 0, cells));
	ck_assert_str_eq(trace_header(t, 0), header);
	ck_assert_str_eq(cells[0].text, first);
	ck_assert_msg(panel_has(&c, want, THEME_ACCENT), "the panel lacks '%s'", want);
	lab_run_free(a, &c);
}

START_TEST(panel_names_the_step_as_the_table)
{
	panel_names_row("lines", bresenham_line, "k", "0", "Exercise, k = 0: which pixel next?");
	char script[1024];
	snprintf(script, sizeof script, "%skey 2\n", bresenham_line);
	exercise_expect("lines", script,
	                &(ExerciseWant){.panel = {{"Exercise, k = 1: which pixel next?", THEME_ACCENT},
	                                          {"Right: k = 0 plots (-219, 131), p_k = 10.",
	                                           THEME_TEXT}}});
	const char *clip = "key Delete\nkey W\n"
	                   "key 0\nkey space\nkey 0\nkey space\nkey 1\nkey 0\nkey 0\nkey space\n"
	                   "key 1\nkey 0\nkey 0\nkey Return\nkey L\n"
	                   "key minus\nkey 2\nkey 0\nkey space\nkey 4\nkey 0\nkey space\n"
	                   "key 6\nkey 0\nkey space\nkey 1\nkey 2\nkey 0\nkey Return\nkey e\n";
	panel_names_row("clipping", clip, "iter", "1",
	                "Exercise, iter = 1: code0, p0's outcode (four bits, TBRL)?");
}
END_TEST

/*
 * A click in the magnifier answers with the pixel under it.  After step 1
 * (the diagonal, to (101, 101) in window pixels) the magnifier, 12x,
 * follows that pixel; step 2 plots (102, 101), p1 = -10 < 0.  A click on
 * (102, 102), the diagonal, is wrong (the hint); one on (102, 101) is then
 * right after the hint; a click on a pixel no candidate is (104, 98) is
 * wrong too.
 */
START_TEST(clicks_in_the_zoom_answer)
{
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = ZOOM_DEFAULT, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	char script[1024];
	int left = 101 - cols / 2, top = 101 - rows / 2;
#define CLICK(x, y) panel.x0 + ((x) - left) * f + f / 2, panel.y0 + ((y) - top) * f + f / 2
	snprintf(script, sizeof script, "%skey 2\nclick 1 %d %d\nclick 1 %d %d\n", bresenham_line,
	         CLICK(102, 102), CLICK(102, 101));
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){.status = {"step 2 of 30", "exercise: 2 of 2 right, 1 after a hint"},
	                    .yours = {{1, "(-218, 131) right after a hint"}}});
	/* Step 3 plots (103, 102); the magnifier follows (102, 101) now. */
	left = 102 - cols / 2;
	top = 101 - rows / 2;
	snprintf(script + strlen(script), sizeof script - strlen(script), "click 1 %d %d\nclick 1 %d %d\n",
	         CLICK(104, 98), CLICK(104, 98));
#undef CLICK
	exercise_expect("lines", script,
	                &(ExerciseWant){.status = {"exercise: 2 of 3 right, 1 after a hint"},
	                                .yours = {{2, "(-216, 134) wrong"}}});
}
END_TEST

/*
 * While a pixel is asked the magnifier marks its two candidates in the
 * accent colour: hollow squares (a quarter of the square in from its
 * edges), or from ZOOM_KEYS_FROM (16x, the first factor where a digit
 * fits, which the man page names) on, their keys 1 and 2.
 * bresenham_line's first decision, from the start (100, 100) that the
 * magnifier follows: (101, 100), same y, or (101, 101), the diagonal down
 * in window pixels.
 */
START_TEST(zoom_marks_the_candidates)
{
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = ZOOM_DEFAULT, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	int left = 100 - cols / 2, top = 100 - rows / 2;
	Canvas c;
	App *a = lab_run("lines", bresenham_line, &c);
	const int ys[2] = {100, 101};
	for (int i = 0; i < 2; i++) {
		int x = panel.x0 + (101 - left) * f + f / 4, y = panel.y0 + (ys[i] - top) * f + f / 4;
		ck_assert_msg(c.pixels[(size_t)y * (size_t)c.stride + (size_t)x] == THEME_ACCENT,
		              "candidate (101, %d) not marked at (%d, %d)", ys[i], x, y);
	}
	lab_run_free(a, &c);
	/* One factor up (] works while a step is asked), the candidates are their keys, 1 and 2. */
	char script[512], st[512];
	snprintf(script, sizeof script, "%skey bracketright\n", bresenham_line);
	a = lab_run("lines", script, &c);
	app_status(a, st, sizeof st);
	const char *z = strstr(st, "zoom ");
	ck_assert_ptr_nonnull(z);
	f = atoi(z + 5);
	ck_assert_int_eq(f, ZOOM_KEYS_FROM); /* the step after the default's squares */
	cols = (panel.x1 - panel.x0) / f;
	rows = (panel.y1 - panel.y0) / f;
	left = 100 - cols / 2;
	top = 100 - rows / 2;
	for (int i = 0; i < 2; i++)
		ck_assert_msg(text_shown(&c, panel.x0 + (101 - left) * f + (f - FONT_CELL_W) / 2,
		                         panel.y0 + (ys[i] - top) * f + (f - FONT_CELL_H) / 2,
		                         i == 0 ? "1" : "2", THEME_ACCENT),
		              "no key %d in candidate (101, %d) at %dx", i + 1, ys[i], f);
	lab_run_free(a, &c);
}
END_TEST

/*
 * Replays bresenham_line at w x h, then ] ups times, then, when (dx, dy)
 * is not (0, 0), a middle-button drag by that much from inside the panel
 * (the picture moves with the pointer: the magnifier's centre by -dx / f,
 * -dy / f pixels).
 */
static App *candidates_at(int w, int h, int ups, int dx, int dy, Canvas *c)
{
	Rect panel = zoom_panel(w, h - THEME_STATUS_H);
	char script[1024];
	size_t n = (size_t)snprintf(script, sizeof script, "%s", bresenham_line);
	for (int i = 0; i < ups; i++)
		n += (size_t)snprintf(script + n, sizeof script - n, "key bracketright\n");
	int x = panel.x0 + 1, y = panel.y0 + 1;
	if (dx || dy)
		snprintf(script + n, sizeof script - n, "press 2 %d %d\nmotion %d %d\nrelease 2 %d %d\n",
		         x, y, x + dx, y + dy, x + dx, y + dy);
	return lab_run_size("lines", script, w, h, c);
}

/*
 * A candidate's key is drawn in its square only where the square is
 * wholly in the panel: the panel is seldom a multiple of the factor, and
 * in the partial last column or row the digit, drawn unclipped, landed
 * past the panel's edge (at 800x600 and 24x, 8 pixels past it).  At each
 * size and each factor with keys, the magnifier is dragged until the
 * candidate (101, 100) sits in the last column the panel shows, and again
 * until (101, 101) sits in the last row: no pixel outside the panel (its
 * frame included; the status line, which names the zoom's centre, aside)
 * differs from the frame where the magnifier follows the step, its
 * candidates in the middle.  The magnifier starts on bresenham_line's
 * start, (100, 100).
 */
START_TEST(candidate_keys_stay_in_the_panel)
{
	static const int sizes[][2] = {{640, 480}, {800, 600}, {1920, 1080}};
	for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
		int w = sizes[s][0], h = sizes[s][1];
		Rect p = zoom_panel(w, h - THEME_STATUS_H);
		for (int ups = 1; ups <= 3; ups++) {
			Canvas followed;
			App *a = candidates_at(w, h, ups, 0, 0, &followed);
			char st[512];
			app_status(a, st, sizeof st);
			app_free(a);
			const char *z = strstr(st, "zoom ");
			ck_assert_ptr_nonnull(z);
			int f = atoi(z + 5);
			ck_assert_int_ge(f, ZOOM_KEYS_FROM);
			int cols = (p.x1 - p.x0) / f, rows = (p.y1 - p.y0) / f;
			/* The centre that puts the candidate in the last whole column (row) or the partial one. */
			int partial_x = (p.x1 - p.x0) % f != 0, partial_y = (p.y1 - p.y0) % f != 0;
			int cx = 101 - (cols - 1 + partial_x) + cols / 2, cy = 101 - (rows - 1 + partial_y) + rows / 2;
			const int drags[2][2] = {{(100 - cx) * f, 0}, {0, (100 - cy) * f}};
			for (int d = 0; d < 2; d++) {
				Canvas edge;
				a = candidates_at(w, h, ups, drags[d][0], drags[d][1], &edge);
				app_status(a, st, sizeof st);
				char want[64];
				snprintf(want, sizeof want, "zoom %dx at (%d, %d), panned", f, d ? 100 : cx, d ? cy : 100);
				ck_assert_msg(strstr(st, want) != NULL, "%s: no '%s'", st, want);
				for (int y = 0; y < h - THEME_STATUS_H; y++)
					for (int x = 0; x < w; x++) {
						bool in = x >= p.x0 && x < p.x1 && y >= p.y0 && y < p.y1;
						size_t i = (size_t)y * (size_t)edge.stride + (size_t)x;
						if (!in && edge.pixels[i] != followed.pixels[i])
							ck_abort_msg("%dx%d at %dx, candidate in the last %s: pixel (%d, %d) "
							             "outside the panel [%d, %d) x [%d, %d) changed",
							             w, h, f, d ? "row" : "column", x, y, p.x0, p.x1, p.y0, p.y1);
					}
				canvas_free(&edge);
				app_free(a);
			}
			canvas_free(&followed);
		}
	}
}
END_TEST

/*
 * The exact DDA from (100, 100) to (110, 95) in window pixels: dx = 10,
 * dy = 5 up, y = k/2 from the start: step 1's y is exactly half way, a
 * tie, and either pixel is right (the DDA rounds it up, the diagonal; 1,
 * straight on, is taken).  Step 2's y = 1 exactly, the row of the pixel
 * the DDA plotted at step 1: straight on (1) is right.  The DDA's step 0
 * plots the start, which is given.
 */
START_TEST(dda_tie_takes_either_pixel)
{
	char script[512];
	snprintf(script, sizeof script,
	         "key d\nclick 1 100 100\nclick 1 110 95\nkey e\nkey 1\nkey 1\n");
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){
	        .status = {"step 3 of 11", "exercise: 2 of 2 right, 0 after a hint"},
	        .yours = {{0, "given"}, {1, "(-219, 132) right (tie)"}, {2, "(-218, 133) right"}}});
}
END_TEST

/*
 * Hearn and Baker's table for r = 10: p0 = -9, -6, -1 (E each), 6 (SE),
 * -3 (E), 8 (SE), 5 (SE): (1, 10), (2, 10), (3, 10), (4, 9), (5, 9),
 * (6, 8), (7, 7).  Answers: E E E SE right, SE at step 5 wrong twice, then
 * p = 8 typed with SE at step 6, right.
 */
START_TEST(circle_session_e_or_se)
{
	const char *script = "click 1 320 232\nclick 1 330 232\nkey e\n"
	                     "key 1\nkey 1\nkey 1\nkey 2\nkey 2\nkey 2\nkey p\nkey 8\nkey Return\nkey 2\n";
	exercise_expect(
	    "circles", script,
	    &(ExerciseWant){
	        .status = {"step 6 of 7", "exercise: 5 of 6 right, 0 after a hint"},
	        .yours = {{3, "(4, 9) right"}, {4, "(5, 8) wrong"}, {5, "(6, 8) 8 right"}},
	        .panel_at = {{"Exercise, k = 6: which pixel next?  1: E (x + 1, "
	                      "y) (7, 8)  2: SE (x + 1, y - 1) (7, 7)",
	                      THEME_ACCENT, 3, 0}}});
	/* The last step, then the score of the whole run. */
	char more[512];
	snprintf(more, sizeof more, "%skey 2\n", script);
	exercise_expect(
	    "circles", more,
	    &(ExerciseWant){
	        .status = {"exercise: 6 of 7 right, 0 after a hint"},
	        .panel_at = {{"Exercise done: 6 of 7 right, 0 after a hint.", THEME_ACCENT, 3, 0},
	                     /* The key that leaves it in every lab: the shell's Alt+e, not e
	                        (a lab's own key). */
	                     {"Alt+e or Escape: leave the exercise", THEME_TEXT, 3, 1}}});
}
END_TEST

/*
 * While a step is asked the stepper's keys do nothing (they would show it
 * unanswered), and the lab's 1 and 2 (Simple, Dotted) are the answers;
 * Escape ends the exercise, and the stepper then moves again.
 */
START_TEST(stepper_held_while_asked)
{
	char script[512];
	snprintf(script, sizeof script, "%skey Right\nkey Right\nkey space\nkey shift+End\n",
	         bresenham_line);
	exercise_expect("lines", script,
	                &(ExerciseWant){.status = {"step 0 of 30", "exercise: 0 of 0 right"}});
	snprintf(script + strlen(script), sizeof script - strlen(script), "key Escape\nkey Right\n");
	char st[512];
	lab_status("lines", script, st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 30") != NULL, "%s", st);
	ck_assert_msg(strstr(st, "exercise") == NULL, "%s", st);
}
END_TEST

/*
 * A new line starts the exercise again on it, with a fresh score; a lab
 * whose steps ask nothing says so; with nothing drawn there is nothing to
 * ask.
 */
START_TEST(new_run_and_labs_without_questions)
{
	char script[512];
	snprintf(script, sizeof script, "%skey 2\nclick 1 200 200\nclick 1 210 200\n", bresenham_line);
	exercise_expect("lines", script,
	                &(ExerciseWant){.status = {"step 0 of 10", "exercise: 0 of 0 right"}});
	exercise_expect("anim", "menu Exercise",
	                &(ExerciseWant){.status = {"This lab has no exercise yet"}});
	/* Primitives steps in its pipeline view only: outside it, no run, and v to open it. */
	exercise_expect("primitives", "menu Exercise",
	                &(ExerciseWant){.status = {"Nothing to exercise on yet: the exercise asks in "
	                                           "the pipeline view; v opens it, then Alt+e."}});
	exercise_expect("primitives", "key alt+e",
	                &(ExerciseWant){.status = {"v opens it, then Alt+e."}});
	exercise_expect("lines", "key Delete\nkey e",
	                &(ExerciseWant){.status = {"Nothing to exercise on yet"}});
}
END_TEST

/*
 * Alt+e starts the exercise in every lab (or says why not), before the
 * lab's own keys: in Transformations too, where e stays Rotate clockwise.
 * There a translation by (45, 30) drawn, Alt+e asks its first matrix,
 * and e opens the rotation's prompt instead.
 */
START_TEST(alt_e_in_every_lab)
{
	for (size_t i = 0; i < lab_count(); i++) {
		char st[512];
		lab_status(lab_at(i)->name, "key alt+e", st, sizeof st);
		ck_assert_msg(strstr(st, "xercise") != NULL, "%s: Alt+e gives '%s'", lab_at(i)->name, st);
	}
	const char *translate = "key t\nkey 4\nkey 5\nkey space\nkey 3\nkey 0\nkey Return\n";
	char script[512];
	snprintf(script, sizeof script, "%skey alt+e\n", translate);
	exercise_expect("transform", script, &(ExerciseWant){.status = {"exercise: 0 of 0 right"}});
	/* Return on nothing typed is no answer: nothing marked, no hint. */
	snprintf(script, sizeof script, "%skey alt+e\nkey Return\n", translate);
	exercise_expect("transform", script,
	                &(ExerciseWant){.status = {"exercise: 0 of 0 right"},
	                                .panel = {{"No answer typed: type the product after step 1",
	                                           THEME_TEXT}}});
	snprintf(script, sizeof script, "%skey e\n", translate);
	char st[512];
	lab_status("transform", script, st, sizeof st);
	ck_assert_msg(strstr(st, "exercise") == NULL, "e started the exercise: %s", st);
}
END_TEST

/* Ctrl+E exports the table with the answers column, every row of it, asked or not. */
START_TEST(export_has_the_answers)
{
	char script[512], csv[8192];
	snprintf(script, sizeof script, "%skey 2\nkey 1", bresenham_line);
	lab_table_csv("lines", script, csv, sizeof csv);
	ck_assert_msg(strstr(csv, "k,p,x,y,yours\n") != NULL, "%s", csv);
	ck_assert_msg(strstr(csv, "0,10,-219,131,\"(-219, 131) right\"") != NULL ||
	                  strstr(csv, "0,10,-219,131,(-219, 131) right") != NULL,
	              "%s", csv);
	ck_assert_msg(strstr(csv, "1,-10,-218,131,(-218, 131) right") != NULL ||
	                  strstr(csv, "1,-10,-218,131,\"(-218, 131) right\"") != NULL,
	              "%s", csv);
	/* The rows not yet asked too: the panel blanks them, the export has them (the man page). */
	ck_assert_msg(strstr(csv, "\n2,30,-217,130,") != NULL, "%s", csv);
}
END_TEST

/*
 * The table panel gives no answer away: while step 2 is asked its row and
 * the rows after it are blank (the text colour nowhere in their lines),
 * the row of step 1, answered, is there; once the exercise is left
 * (Escape) every row shows again, as at step 1 without an exercise.  Row i's line is the panel's line 2 + i
 * (the title and the header before it).
 */
static long row_ink(const Canvas *c, int i)
{
	Rect r = table_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int row_h = FONT_CELL_H + 2, y = r.y0 + 4 + (2 + i) * row_h;
	return count_color(c, (Rect){r.x0, y, r.x1, y + FONT_CELL_H}, THEME_TEXT);
}

START_TEST(table_hides_the_rows_not_revealed)
{
	char script[512];
	snprintf(script, sizeof script, "%skey T\nkey 2\n", bresenham_line);
	Canvas c;
	App *a = lab_run("lines", script, &c);
	status_has(a, "exercise: 1 of 1 right");
	ck_assert_int_gt(row_ink(&c, 0), 0);
	for (int i = 1; i < 6; i++)
		ck_assert_msg(row_ink(&c, i) == 0, "row %d shown while step 2 is asked", i);
	lab_run_free(a, &c);
	/* Left at step 1: the rows as at step 1 without an exercise. */
	snprintf(script + strlen(script), sizeof script - strlen(script), "key Escape\n");
	a = lab_run("lines", script, &c);
	Canvas plain;
	App *b = lab_run("lines", "key b\nclick 1 100 100\nclick 1 130 120\nkey T\nkey Right\n",
	                 &plain);
	Rect r = table_panel(LAB_W, LAB_H - THEME_STATUS_H);
	for (int i = 0; i < 6; i++) {
		char k[4] = {(char)('0' + i), 0};
		ck_assert_msg(row_ink(&c, i) == row_ink(&plain, i) &&
		                  text_shown(&c, r.x0 + 4, r.y0 + 4 + (2 + i) * (FONT_CELL_H + 2), k,
		                             THEME_TEXT),
		              "row %d not all shown after the exercise", i);
	}
	lab_run_free(b, &plain);
	lab_run_free(a, &c);
}
END_TEST

/*
 * A run of two billion steps (a script's line between far coordinates):
 * the exercise starts on it and holds only the answers reached, where it
 * once asked for all of them at once (48 GB, refused, or under the
 * sanitizers a crash).  dx = 2 000 000 000, dy = 1: p0 = 2dy - dx < 0,
 * straight on (1).
 */
START_TEST(exercise_on_a_run_of_billions_of_steps)
{
	const char *script = "click 1 -1000000000 300\nclick 1 1000000000 301\nkey e\nkey 1\n";
	exercise_expect("lines", script,
	                &(ExerciseWant){.status = {"exercise: 1 of 1 right, 0 after a hint"},
	                                .yours = {{1999999999, ""}}});
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_exercise");
	TCase *t = tcase_create("exercise");
	tcase_add_test(t, bresenham_session_marks_and_scores);
	tcase_add_test(t, panel_names_the_step_as_the_table);
	tcase_add_test(t, clicks_in_the_zoom_answer);
	tcase_add_test(t, zoom_marks_the_candidates);
	tcase_add_test(t, candidate_keys_stay_in_the_panel);
	tcase_add_test(t, dda_tie_takes_either_pixel);
	tcase_add_test(t, circle_session_e_or_se);
	tcase_add_test(t, stepper_held_while_asked);
	tcase_add_test(t, new_run_and_labs_without_questions);
	tcase_add_test(t, alt_e_in_every_lab);
	tcase_add_test(t, export_has_the_answers);
	tcase_add_test(t, table_hides_the_rows_not_revealed);
	tcase_add_test(t, exercise_on_a_run_of_billions_of_steps);
	suite_add_tcase(s, t);
	return s;
}
