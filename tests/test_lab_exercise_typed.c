/*
 * The exercise mode's typed questions (e in Fill, Clipping, Transform and
 * Curves): an outcode, a verdict, a span, a matrix, typed through the
 * exercise's panel and marked against the run's table, one hint from the
 * trace notes' rule before the answer is shown, the score kept.  Scripts
 * drive it as the window is; the expected answers are worked out in the
 * comments from the textbook's arithmetic, not taken from cglab.
 */

#include <stdio.h>
#include <string.h>

#include "app/exercise_mode.h"
#include "ui/keys.h"
#include "ui/zoom.h"
#include "exerciseutil.h"

/* Appends the script lines of text to script. */
static void lines(char *script, size_t len, const char *text)
{
	size_t n = strlen(script);
	ck_assert(n + strlen(text) < len);
	snprintf(script + n, len - n, "%s", text);
}

/*
 * Cohen-Sutherland, window 0 0 .. 100 100, line (-20, 40) -> (60, 120), a
 * slope of 1.  Iteration 1: p0 is left of the window (0001, TBRL), p1
 * above it (1000); the AND is 0000, so clip: p0, outside, moves to the
 * boundary of its highest bit, left x = 0, where y = 40 + 20 = 60.
 * Iteration 2: p0 (0, 60) is 0000, p1 still 1000: clip p1 at top y = 100,
 * x = -20 + 60 = 40.  Iteration 3: both 0000, accept.
 * Answers: iteration 1 all right but the boundary (right, then left after
 * the hint); iteration 2's code0 wrong twice (0100), the rest right;
 * iteration 3 right.
 */
/* The Clipping lab's script: a clear canvas, the window (xmin ymin xmax ymax) and the line typed. */
static void clipping_line(char *script, size_t len, const char *window, const char *line)
{
	script[0] = 0;
	lines(script, len, "key Delete\nkey W\n");
	exercise_type(script, len, window);
	lines(script, len, "key L\n");
	exercise_type(script, len, line);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * An outcode is marked as --exercise --answers marks it: as four bits, so
 * "1" is not p0's 0001 (it gets the hint), and "0001" then is.
 */
START_TEST(outcode_typed_as_four_bits)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script, "key e\n");
	exercise_type(script, sizeof script, "1");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.panel = {{"Not 1: try again with the hint.", THEME_ERROR}}});

	exercise_type(script, sizeof script, "0001");
	exercise_expect("clipping", script,
	                &(ExerciseWant){.status = {"exercise: 1 of 1 right, 1 after a hint"}});
}
END_TEST

START_TEST(cohen_sutherland_outcodes_verdict_boundary_endpoint)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script, "key e\n");
	exercise_type(script, sizeof script, "0001\n1000\nclip\nright");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){
	        .status = {"exercise: 3 of 3 right, 0 after a hint"},
	        .panel = {{"Exercise, iter = 1: the boundary: left, right, bottom or top?",
	                   THEME_ACCENT},
	                  {"Not right: try again with the hint.", THEME_ERROR},
	                  {"Hint: an outside endpoint moves to the boundary of its highest set bit",
	                   THEME_TEXT}}});

	exercise_type(script, sizeof script, "left\n(0, 60)\n0100\n0100\n1000\nclip\ntop\n40 100");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){
	        .status = {"exercise: 9 of 10 right, 1 after a hint", "step 2 of 3"},
	        .yours = {{0, "0001 | 1000 | clip | left | (0, 60) right after a hint"},
	                  {1, "0100 | 1000 | clip | top | 40 100 wrong (4 of 5 right)"}},
	        .panel = {{"Right: the new endpoint (x, y) is (40, 100).", THEME_TEXT}}});

	exercise_type(script, sizeof script, "0000\n0000\naccept");
	exercise_expect("clipping", script,
	                &(ExerciseWant){.status = {"exercise: 12 of 13 right, 1 after a hint"},
	                                .panel = {{"Exercise done: 12 of 13 right, 1 after a hint.",
	                                           THEME_ACCENT}}});
}
END_TEST

/*
 * Liang-Barsky on the same window and line: dx = dy = 80; p = -dx, dx,
 * -dy, dy = -80, 80, -80, 80; q = x0 - xmin, xmax - x0, y0 - ymin,
 * ymax - y0 = -20, 120, 40, 60.  Left: r = -20/-80 = 0.25 > 0, entering:
 * u1 = 0.25; right: r = 1.5, leaving, > 1: u2 stays 1; bottom: r = -0.5,
 * entering, < u1: kept; top: r = 0.75, leaving: u2 = 0.75.
 */
START_TEST(liang_barsky_u1_u2)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script, "key 2\nkey e\n");
	exercise_type(script, sizeof script, "0.25\n1\n0.25\n1\n0.25\n1\n0.25\n0.7\n0.7\n");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"exercise: 7 of 8 right, 0 after a hint"},
	                    .yours = {{3, "0.25 | 0.7 wrong (1 of 2 right)"}},
	                    .panel = {{"Wrong: u2 after this boundary is 0.75.", THEME_ERROR}}});
}
END_TEST

/*
 * A flood fill (the teaching fill, 4-connected) in the square (100, 100)
 * .. (300, 300) from (200, 200): fill(x, y) sets the pixel, then fills
 * right first, so the pixels set after the seed (given) are (201, 200),
 * (202, 200), ...
 */
START_TEST(seed_fill_next_pixel)
{
	char script[4096] = "key Delete\nclick 1 100 100\nclick 1 300 100\nclick 1 300 300\n"
	                    "click 1 100 300\nkey Return\nkey a\nkey f\nclick 1 200 200\nkey e\n";
	exercise_type(script, sizeof script, "201 200\n(202, 200)\n200 201\n200 201");
	exercise_expect("fill", script,
	                &(ExerciseWant){.status = {"exercise: 2 of 3 right, 0 after a hint"},
	                                .yours = {{0, "given"},
	                                          {2, "(202, 200) right"},
	                                          {3, "200 201 wrong (0 of 1 right)"}},
	                                .panel = {{"Wrong: the next pixel set (x, y) is 203, 200.",
	                                           THEME_ERROR}}});
}
END_TEST

/*
 * The seed fill's next pixel answered by a click in the magnifier, which
 * follows the pixel set last (the seed (200, 200) while step 1 is asked).
 * The fill of seed_fill_next_pixel: step 1 sets (201, 200), step 2 (202,
 * 200).  A click on (201, 200) is right; one on (200, 201) at step 2
 * wrong (the hint), then one on (202, 200) right after it.
 */
START_TEST(seed_fill_pixel_clicked)
{
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = ZOOM_DEFAULT, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	char script[4096] = "key Delete\nclick 1 100 100\nclick 1 300 100\nclick 1 300 300\n"
	                    "click 1 100 300\nkey Return\nkey a\nkey f\nclick 1 200 200\nkey e\n";
	/* The magnifier's pixel (x, y) seen around the focus (fx, fy): where to click it. */
#define CLICK(fx, fy, x, y)                                                                    \
	panel.x0 + ((x) - ((fx) - cols / 2)) * f + f / 2, panel.y0 + ((y) - ((fy) - rows / 2)) * f + f / 2
	size_t n = strlen(script);
	snprintf(script + n, sizeof script - n, "click 1 %d %d\nclick 1 %d %d\nclick 1 %d %d\n",
	         CLICK(200, 200, 201, 200), CLICK(201, 200, 200, 201), CLICK(201, 200, 202, 200));
#undef CLICK
	exercise_expect(
	    "fill", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 1 after a hint"},
	                    .yours = {{1, "201, 200 right"}, {2, "202, 200 right after a hint"}}});
}
END_TEST

/*
 * The span fill (Flood fill, not animated) of the square (100, 100) ..
 * (300, 300) from (200, 200), 4-connected: step 0 pushes the seed, line
 * 200 over 200..200, going down, its parent run empty.  Its pop (1) and
 * fill (2: the run 101..299 between the outline's columns 100 and 300)
 * are shown, not asked; then, by the rule "after a fill: push line y + dir
 * over the run, and the leaks past the parent on line y - dir": 201 over
 * 101..299 (3), then the leaks on line 199 left of the parent, 101..200
 * (4), and right of it, 201..299 (5).  Answers: step 0 and 3 right; step
 * 4 with the whole run, wrong (the hint), then right after it; step 5
 * wrong twice (the answer shown).
 */
START_TEST(span_fill_next_span_pushed)
{
	char script[4096] = "key Delete\nclick 1 100 100\nclick 1 300 100\nclick 1 300 300\n"
	                    "click 1 100 300\nkey Return\nkey f\nclick 1 200 200\nkey e\n";
	exercise_type(script, sizeof script, "200 200 200\n201 101 299\n199 101 299");
	exercise_expect(
	    "fill", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 0 after a hint"},
	                    .panel = {{"Not 199 101 299: try again with the hint.", THEME_ERROR},
	                              {"Hint: after a fill: push line y + dir over the run, "
	                               "and the leaks past the parent on line y - dir",
	                               THEME_TEXT}}});

	exercise_type(script, sizeof script, "199 101 200\n199 200 299\n199 200 299");
	exercise_expect(
	    "fill", script,
	    &(ExerciseWant){.status = {"exercise: 3 of 4 right, 1 after a hint"},
	                    .yours = {{0, "200 200 200 right"},
	                              {1, "given"}, /* the pop, shown */
	                              {3, "201 101 299 right"},
	                              {4, "199 101 200 right after a hint"},
	                              {5, "199 200 299 wrong (0 of 1 right)"}},
	                    .panel = {{"Wrong: the next span pushed: y, x0, x1 is 199, 201, 299.",
	                               THEME_ERROR}}});
}
END_TEST

/*
 * Translate by (45, 30), then scale by 2 about the origin: the products
 * are T = [1 0 45; 0 1 30; 0 0 1] and S T = [2 0 90; 0 2 60; 0 0 1]; a
 * vertex (x, y) goes to (2x + 90, 2y + 60).
 */
START_TEST(transform_products_and_vertices)
{
	char script[8192] = "key t\n";
	exercise_type(script, sizeof script, "45 30");
	snprintf(script + strlen(script), sizeof script - strlen(script), "key s\n");
	exercise_type(script, sizeof script, "2 2");
	snprintf(script + strlen(script), sizeof script - strlen(script), "menu Exercise\n");
	exercise_type(script, sizeof script, "1 0 45 0 1 30 0 0 1\n[2 0 90; 0 2 60; 0 0 1]");
	Canvas c;
	App *a = lab_run("transform", script, &c);
	exercise_check(
	    a, &c,
	    &(ExerciseWant){
	        .status = {"exercise: 2 of 2 right, 0 after a hint"},
	        .panel = {{"Exercise, k = 2: vertex 1 transformed: x', y'?", THEME_ACCENT}}});
	/* The vertices, as the table after the steps lists them before the steps. */
	Trace *t = app_trace(a);
	ck_assert_ptr_nonnull(t);
	ck_assert_ptr_nonnull(t->next);
	int64_t nv = trace_rows(t->next);
	ck_assert_int_ge(nv, 3);
	for (int64_t i = 0; i < nv && i < 7; i++) {
		TraceCell cells[TRACE_MAX_COLS];
		ck_assert(trace_row(t->next, i, cells));
		char xy[64];
		snprintf(xy, sizeof xy, "%g %g", 2 * atof(cells[1].text) + 90,
		         2 * atof(cells[2].text) + 60);
		exercise_type(script, sizeof script, xy);
	}
	lab_run_free(a, &c);
	char want[64];
	int64_t asked = 2 + (nv < 7 ? nv : 7);
	snprintf(want, sizeof want, "exercise: %lld of %lld right, 0 after a hint", (long long)asked,
	         (long long)asked);
	exercise_expect("transform", script, &(ExerciseWant){.status = {want}});
}
END_TEST

/*
 * Koch: each segment becomes 4 of a third its length, so at depth 1 the
 * figure has 4 times the segments of depth 0 (given, row 0) and 4/3 its
 * total length.
 */
START_TEST(koch_segments_and_length)
{
	char script[4096] = "key k\nkey e\n";
	Canvas c;
	App *a = lab_run("curves", script, &c);
	Trace *t = app_trace(a);
	ck_assert_ptr_nonnull(t);
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(t, 0, cells));
	char answers[128];
	snprintf(answers, sizeof answers, "%lld\n%.2f", 4 * atoll(cells[1].text),
	         atof(cells[3].text) * 4 / 3);
	yours_is(a, 0, "given");
	lab_run_free(a, &c);
	exercise_type(script, sizeof script, answers);
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 2 of 2 right, 0 after a hint"}});
}
END_TEST

/* While a typed cell is asked, every plain key is its text's: e, p, the digits, Right. */
START_TEST(typed_keys_are_the_answers)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script,
	      "key e\nkey Right\nkey e\nkey p\nkey BackSpace\nkey BackSpace\nkey 1\n");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"step 0 of 3"}, .panel = {{"> 1_", THEME_TEXT}}});
	/* Escape clears the text, then leaves. */
	lines(script, sizeof script, "key Escape\n");
	exercise_expect("clipping", script, &(ExerciseWant){.panel = {{"> _", THEME_TEXT}}});
	lines(script, sizeof script, "key Escape\n");
	char st[512];
	lab_status("clipping", script, st, sizeof st);
	ck_assert_msg(strstr(st, "exercise") == NULL, "%s", st);
}
END_TEST

/*
 * The Cohen-Sutherland exercise below (window 0 0 100 100), the first
 * iteration's cells answered as typed, then the window retyped from the
 * menu (the lab's prompt takes the keys) as window.
 */
static void window_retyped(char *script, size_t len, const char *typed, const char *window)
{
	clipping_line(script, len, "0 0 100 100", "-20 40 60 120");
	lines(script, len, "key e\n");
	exercise_type(script, len, typed);
	lines(script, len, "menu Type window\n");
	exercise_type(script, len, window);
}

/*
 * The window retyped (from the menu: the lab's prompt takes the keys)
 * while the first iteration is half answered: the title (the line) and
 * the rows (clip, clip, accept) stay, but in the window 10 10 .. 100 100
 * p0 (-20, 40) moves to the left boundary x = 10, where y = 40 + 30 = 70,
 * not (0, 60): another question, asked again from code0.  The four cells
 * marked stay in the score.
 */
START_TEST(question_changed_half_answered)
{
	char script[8192];
	window_retyped(script, sizeof script, "0001\n1000\nclip\nleft", "10 10 100 100");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"exercise: 4 of 4 right, 0 after a hint"},
	                    .panel = {{"Exercise, iter = 1: code0, p0's outcode (four "
	                               "bits, TBRL)?",
	                               THEME_ACCENT}}});

	exercise_type(script, sizeof script, "0001\n1000\nclip\nleft\n(10, 70)");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"exercise: 9 of 9 right, 0 after a hint"},
	                    .yours = {{0, "0001 | 1000 | clip | left | (10, 70) right"}}});
}
END_TEST

/*
 * Half of the new endpoint typed, "(0, 6", when the window is retyped as
 * in question_changed_half_answered: the re-asked code0 starts with
 * nothing typed, and "0001" then is code0's whole answer (with the
 * half answer kept it would read "(0, 60001").
 */
START_TEST(question_changed_half_typed)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script, "key e\n");
	exercise_type(script, sizeof script, "0001\n1000\nclip\nleft");
	exercise_type(script, sizeof script, "(0, 6");
	script[strlen(script) - strlen("key Return\n")] = 0; /* typed, not marked */
	exercise_expect("clipping", script, &(ExerciseWant){.panel = {{"> (0, 6_", THEME_TEXT}}});

	lines(script, sizeof script, "menu Type window\n");
	exercise_type(script, sizeof script, "10 10 100 100");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.panel = {{"Exercise, iter = 1: code0, p0's outcode (four "
	                               "bits, TBRL)?",
	                               THEME_ACCENT},
	                              {"> _", THEME_TEXT}}});

	exercise_type(script, sizeof script, "0001");
	exercise_expect("clipping", script,
	                &(ExerciseWant){.status = {"exercise: 5 of 5 right, 0 after a hint"}});
}
END_TEST

/*
 * The window retyped as 0 0 100 110 while the first iteration is half
 * answered, the boundary wrong once (its hint shown): p0 (-20, 40) is
 * still left (0001), p1 (60, 120) still above (1000), clip at left x = 0,
 * (0, 60): the iteration asks exactly the same cells, but of another
 * task (the second iteration now clips p1 at y = 110).  A new task's
 * question starts fresh: code0 again, no hint, and the boundary, right
 * this time, is right, not right after a hint.  The three cells marked
 * stay in the score.
 */
START_TEST(same_cells_of_another_task_asked_afresh)
{
	char script[8192];
	window_retyped(script, sizeof script, "0001\n1000\nclip\nright", "0 0 100 110");
	Canvas c;
	App *a = lab_run("clipping", script, &c);
	status_has(a, "exercise: 3 of 3 right, 0 after a hint");
	ck_assert(panel_has(&c, "Exercise, iter = 1: code0, p0's outcode (four bits, TBRL)?",
	                    THEME_ACCENT));
	ck_assert(!panel_has(&c, "Hint:", THEME_TEXT));
	canvas_free(&c);
	app_free(a);

	exercise_type(script, sizeof script, "0001\n1000\nclip\nleft\n(0, 60)");
	exercise_expect("clipping", script,
	                &(ExerciseWant){.status = {"exercise: 8 of 8 right, 0 after a hint"},
	                                .yours = {{0, "0001 | 1000 | clip | left | (0, 60) right"}}});
}
END_TEST

/* A table of one column, "k", its rows numbered. */
static bool one_row(Trace *t, int64_t k, TraceCell *cells)
{
	(void)t;
	snprintf(cells[0].text, sizeof cells[0].text, "%lld", (long long)k);
	return true;
}

/* Types text into the exercise's panel as keys, then marks it (Return). */
static bool answer(ExerciseMode *e, int64_t j, const StepQuestion *q, const char *text)
{
	for (const char *p = text; *p; p++)
		ck_assert_int_eq(exmode_text_key(e, (unsigned char)*p, 0), EXKEY_USED);
	ck_assert_int_eq(exmode_text_key(e, KEY_RETURN, 0), EXKEY_SUBMIT);
	return exmode_answer_text(e, j, q, "");
}

/*
 * Adds to q n typed cells of row row, given as text: cell i labelled
 * "<label> i", its answer "<answer>i".
 */
static void add_cells(StepQuestion *q, int n, int64_t row, const char *label, const char *answer)
{
	for (int i = 0; i < n; i++)
		snprintf(question_cell(q, 0, row, -1, 0, NULL, "%s %d", label, i)->text, QUESTION_TEXT_MAX,
		         "%s%d", answer, i);
}

/*
 * Asks q at step j (exmode_ask, as the stepper does, before the keys) and
 * answers its cells 0 .. n - 1 right, n short of its last.
 */
static void answer_cells(ExerciseMode *e, int64_t j, const StepQuestion *q, int n,
                         const char *answer_prefix)
{
	exmode_ask(e, j, q);
	for (int i = 0; i < n; i++) {
		char text[16];
		snprintf(text, sizeof text, "%s%d", answer_prefix, i);
		ck_assert(!answer(e, j, q, text));
	}
}

/* The score as the status line shows it. */
static void score_is(const ExerciseMode *e, const char *want)
{
	char score[96];
	exmode_score(e, score, sizeof score);
	ck_assert_str_eq(score, want);
}

/*
 * The score's rule, part by part, as the man page states it: "X of Y
 * right, Z after a hint" counts answers marked, a pixel step one answer
 * and each typed cell one; a first wrong answer is not marked (it gets
 * the hint); right at the second try is right and after a hint (in X and
 * in Z); wrong at the second try is marked wrong (in Y only); a tie's
 * other pixel is right; a step the task gives counts nothing.  Last, the
 * "4 of 6" of a run where the cells were marked against the wrong cell:
 * four right, two cells wrong twice each, a third wrong once (its hint
 * pending), counted by the same rule.
 */
START_TEST(score_rule_part_by_part)
{
	ExerciseMode e = {0};
	ck_assert(exmode_start(&e, "a run", "", 8));
	StepQuestion q = {.pixel = {{1, 0}, {1, 1}}, .table = {{1, 0}, {1, 1}}, .right = 1};
	Point straight = q.pixel[0], diagonal = q.pixel[1];
	exmode_give(&e, 0);
	score_is(&e, "0 of 0 right, 0 after a hint");
	ck_assert(exmode_answer(&e, 1, &q, diagonal, ""));
	score_is(&e, "1 of 1 right, 0 after a hint");
	ck_assert(!exmode_answer(&e, 2, &q, straight, "")); /* the hint: nothing marked yet */
	score_is(&e, "1 of 1 right, 0 after a hint");
	ck_assert(exmode_answer(&e, 2, &q, diagonal, ""));
	score_is(&e, "2 of 2 right, 1 after a hint");
	ck_assert(!exmode_answer(&e, 3, &q, straight, ""));
	ck_assert(exmode_answer(&e, 3, &q, straight, ""));
	score_is(&e, "2 of 3 right, 1 after a hint");
	StepQuestion tie = q;
	tie.tie = true;
	ck_assert(exmode_answer(&e, 4, &tie, straight, ""));
	score_is(&e, "3 of 4 right, 1 after a hint");
	ck_assert_int_eq(e.answers[4].mark, ANSWER_RIGHT_TIE);
	/* A typed step of three cells: right; wrong, then right; wrong twice. */
	StepQuestion typed = {0};
	add_cells(&typed, 3, 5, "cell", "c");
	answer_cells(&e, 5, &typed, 1, "c");
	ck_assert(!answer(&e, 5, &typed, "x"));
	ck_assert(!answer(&e, 5, &typed, "c1"));
	score_is(&e, "5 of 6 right, 2 after a hint");
	ck_assert(!answer(&e, 5, &typed, "x"));
	ck_assert(answer(&e, 5, &typed, "x"));
	score_is(&e, "5 of 7 right, 2 after a hint");
	ck_assert_int_eq(e.answers[5].mark, ANSWER_WRONG);
	exmode_stop(&e);

	/* The "4 of 6": four cells right, then answers each meant for another cell. */
	ck_assert(exmode_start(&e, "a run", "", 3));
	StepQuestion five = {0}, next = {0};
	add_cells(&five, 5, 0, "five's", "f");
	add_cells(&next, 5, 1, "next's", "n");
	answer_cells(&e, 0, &five, 4, "f");
	ck_assert(!answer(&e, 0, &five, "f0"));
	ck_assert(answer(&e, 0, &five, "f1")); /* the last cell wrong twice: the step shown */
	exmode_ask(&e, 1, &next);
	ck_assert(!answer(&e, 1, &next, "f2"));
	ck_assert(!answer(&e, 1, &next, "f3"));
	ck_assert(!answer(&e, 1, &next, "f4")); /* wrong once: its hint, not marked */
	score_is(&e, "4 of 6 right, 0 after a hint");
	exmode_stop(&e);
}
END_TEST

/*
 * A question of five cells answered up to its last, then one of three
 * asked at the same step: the prompt, the answer expected and the marking
 * all take the new question's first cell, and its three cells finish the
 * step.
 */
START_TEST(question_shrinks_half_answered)
{
	ExerciseMode e = {0};
	ck_assert(exmode_start(&e, "a run", "", 2));
	StepQuestion five = {0}, three = {0};
	add_cells(&five, 5, 0, "five's", "");
	add_cells(&three, 3, 0, "three's", "t");
	answer_cells(&e, 0, &five, 4, "");
	exmode_ask(&e, 0, &three);
	char prompt[1024];
	exmode_prompt(&e, 0, &three, prompt, sizeof prompt);
	ck_assert_msg(strstr(prompt, "step 1 of 2: three's 0?") != NULL, "%s", prompt);
	ck_assert(!answer(&e, 0, &three, "t0"));
	ck_assert_str_eq(e.said, "Right: three's 0 is t0.");
	ck_assert(!answer(&e, 0, &three, "t1"));
	ck_assert(answer(&e, 0, &three, "t2"));
	ck_assert_int_eq(e.answers[0].mark, ANSWER_RIGHT);
	ck_assert_str_eq(e.answers[0].text, "t0 | t1 | t2");
	char score[96];
	exmode_score(&e, score, sizeof score);
	ck_assert_str_eq(score, "7 of 7 right, 0 after a hint");
	exmode_stop(&e);
}
END_TEST

/*
 * Three cells of 200 characters each are longer together than the record
 * of texts: it holds what fits and ends in "...", and the mark follows it
 * whole in the column.
 */
START_TEST(record_of_long_texts_cut_visibly)
{
	ExerciseMode e = {0};
	ck_assert(exmode_start(&e, "a run", "", 1));
	StepQuestion q = {0};
	char text[201];
	memset(text, 'x', 200);
	text[200] = 0;
	for (int i = 0; i < 3; i++)
		snprintf(question_cell(&q, 0, 0, -1, 0, NULL, "cell %d", i)->text, QUESTION_TEXT_MAX,
		         "%s", text);
	exmode_ask(&e, 0, &q);
	ck_assert(!answer(&e, 0, &q, text));
	ck_assert(!answer(&e, 0, &q, text));
	ck_assert(answer(&e, 0, &q, text));
	const char *rec = e.answers[0].text;
	ck_assert_uint_eq(strlen(rec), EXERCISE_ANSWER_MAX - 1);
	ck_assert_str_eq(rec + strlen(rec) - 3, "...");
	ck_assert(!strncmp(rec, text, 200) && !strncmp(rec + 200, " | ", 3));
	/* The column: the record, then its mark. */
	static const char *const headers[] = {"k"};
	static const TraceOps numbered = {1, headers, one_row, NULL};
	Trace *t = exmode_table(&e, trace_new(&numbered, NULL, 1));
	ck_assert_ptr_nonnull(t);
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(t, 0, cells));
	char want[TRACE_CELL_MAX];
	snprintf(want, sizeof want, "%s right", rec);
	ck_assert_str_eq(cells[1].text, want);
	trace_free(t);
	exmode_stop(&e);
}
END_TEST

/*
 * Cyrus-Beck on the convex window (0, 0) (100, 0) (100, 100) (0, 100),
 * counter-clockwise, and the line a = (-20, 40) -> b = (60, 120), d = b - a
 * = (80, 80).  Per edge, n turned inwards, p = -n . d, q = n . (a - edge
 * start), r = q / p: bottom n = (0, 1): p = -80, q = 40, r = -0.5,
 * entering, t0 = max(0, -0.5) = 0; right n = (-1, 0): p = 80, q = 120,
 * r = 1.5, leaving, t1 = min(1, 1.5) = 1; top n = (0, -1): p = 80, q = 60,
 * r = 0.75, leaving, t1 = 0.75; left n = (1, 0): p = -80, q = -20,
 * r = 0.25, entering, t0 = 0.25.
 */
START_TEST(cyrus_beck_t0_t1)
{
	char script[8192] = "key Delete\nkey K\n";
	exercise_type(script, sizeof script, "0 0 100 0 100 100 0 100");
	lines(script, sizeof script, "key L\n");
	exercise_type(script, sizeof script, "-20 40 60 120");
	lines(script, sizeof script, "key 3\nkey e\n");
	exercise_type(script, sizeof script, "0\n1\n0\n0.5");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"exercise: 3 of 3 right, 0 after a hint"},
	                    .panel = {{"Not 0.5: try again with the hint.", THEME_ERROR},
	                              {"Hint: p = -n . (b - a), q = n . (a - edge start), r = q/p",
	                               THEME_TEXT}}});

	exercise_type(script, sizeof script, "0.5\n0\n0.75\n0.25\n0.75");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){
	        .status = {"exercise: 7 of 8 right, 0 after a hint"},
	        .yours = {{1, "0 | 0.5 wrong (1 of 2 right)"}, {3, "0.25 | 0.75 right"}},
	        .panel = {{"Exercise done: 7 of 8 right, 0 after a hint.", THEME_ACCENT}}});
}
END_TEST

/*
 * Sutherland-Hodgman, window 0 0 .. 100 100 clipped bottom, right, top,
 * left, the triangle v0 (20, -20), v1 (80, 40), v2 (20, 40).  The bottom
 * edge (y >= 0), each vertex p with s the one before it (v2 before v0):
 * v2 -> v0, in-out: the crossing (20, 0); v0 -> v1, out-in: the crossing,
 * a third of the way (y from -20 to 40), (40, 0), then v1; v1 -> v2,
 * in-in: v2.  The output: (20, 0) (40, 0) (80, 40) (20, 40); every vertex
 * of it is inside the right edge, so its output is the same list.
 */
START_TEST(sutherland_hodgman_output_list)
{
	char script[8192];
	clipping_line(script, sizeof script, "0 0 100 100", "-20 40 60 120");
	lines(script, sizeof script, "key G\n");
	exercise_type(script, sizeof script, "20 -20 80 40 20 40");
	lines(script, sizeof script, "key e\n");
	exercise_type(script, sizeof script, "20 0 80 40 20 40");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){
	        .panel = {
	            {"Exercise, edge = 1: the output list after this clip edge?", THEME_ACCENT},
	            {"Not 20 0 80 40 20 40: try again with the hint.", THEME_ERROR},
	            {"Hint: edge s -> p: in-in emits p, in-out the crossing", THEME_TEXT}}});

	exercise_type(script, sizeof script, "(20, 0) (40, 0) (80, 40) (20, 40)\n20 0 40 0 80 40 20 40");
	exercise_expect(
	    "clipping", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 1 after a hint"},
	                    .yours = {{0, "(20, 0) (40, 0) (80, 40) (20, 40) right after a hint"},
	                              {1, "20 0 40 0 80 40 20 40 right"}}});
}
END_TEST

/*
 * A long output list reaches the column and the export whole: 24 vertices
 * zigzagging inside the window 0 0 .. 400 400, v_i = (110 + 10 i, 300 or
 * 200), are all inside the bottom edge, so its output is the same list,
 * v0 first (s = v23 before it: in-in emits p).  Typed as the table writes
 * it, it is 263 characters; the column held 191 before.
 */
START_TEST(sutherland_hodgman_long_list_exported)
{
	char polygon[256] = "", list[512] = "";
	for (int i = 0; i < 24; i++) {
		int x = 110 + 10 * i, y = i % 2 ? 200 : 300;
		snprintf(polygon + strlen(polygon), sizeof polygon - strlen(polygon), "%s%d %d",
		         i ? " " : "", x, y);
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s(%d, %d)", i ? " " : "", x, y);
	}
	ck_assert_uint_eq(strlen(list), 263);
	char script[16384];
	clipping_line(script, sizeof script, "0 0 400 400", "-20 40 60 120");
	lines(script, sizeof script, "key G\n");
	exercise_type(script, sizeof script, polygon);
	lines(script, sizeof script, "key e\n");
	exercise_type(script, sizeof script, list);
	char want[600];
	snprintf(want, sizeof want, "%s right", list);
	exercise_expect("clipping", script,
	                &(ExerciseWant){.status = {"exercise: 1 of 1 right, 0 after a hint"},
	                                .yours = {{0, want}}});

	static char csv[1 << 16];
	lab_table_csv("clipping", script, csv, sizeof csv);
	snprintf(want, sizeof want, ",\"%s right\"\n", list);
	ck_assert_msg(strstr(csv, want) != NULL, "%s lacks %s", csv, want);
}
END_TEST

/*
 * de Casteljau at t = 0.5 (the lab's start) on the control points clicked,
 * (100, 300) (200, 100) (400, 100) (500, 300): each level is the midpoints
 * of the one before, level 1 (150, 200) (300, 100) (450, 200), level 2
 * (225, 150) (375, 150), level 3 the curve's point (300, 150).
 */
START_TEST(de_casteljau_levels)
{
	char script[8192] = "key b\nclick 1 100 300\nclick 1 200 100\nclick 1 400 100\n"
	                    "click 1 500 300\nkey e\n";
	exercise_type(script, sizeof script, "150 200 300 100 450 200\n225 150 375 150\n300 140");
	exercise_expect(
	    "curves", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 0 after a hint"},
	                    .panel = {{"Exercise, level = 3: the points of level 3 (x, y each)?",
	                               THEME_ACCENT},
	                              {"Not 300 140: try again with the hint.", THEME_ERROR}}});

	exercise_type(script, sizeof script, "300 140");
	exercise_expect(
	    "curves", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 3 right, 0 after a hint"},
	                    .yours = {{0, "given"}, {1, "150 200 300 100 450 200 right"}},
	                    .panel = {{"Wrong: the points of level 3 (x, y each) is (300, 150).",
	                               THEME_ERROR}}});
}
END_TEST

/*
 * A student who rounds to two decimals (half up) at every level, each
 * level worked from the rounded one before, on six control points at
 * t = 0.5 (worked exactly in the comments).  Levels, rounded:
 * 1: (211.5, 214) (318.5, 312.5) (335.5, 343.5) (347.5, 294) (348, 189);
 * 2: (265, 263.25) (327, 328) (341.5, 318.75) (347.75, 241.5);
 * 3: (296, 295.625 -> 295.63) (334.25, 323.375 -> 323.38)
 *    (344.625 -> 344.63, 280.125 -> 280.13);
 * 4: ((296 + 334.25) / 2 = 315.125 -> 315.13, (295.63 + 323.38) / 2 =
 *    309.505 -> 309.51) (339.44, 301.755 -> 301.76);
 * 5: ((315.13 + 339.44) / 2 = 327.285 -> 327.29, 305.635 -> 305.64).
 * The exact level 5 is (327.28125, 305.625): 305.64 is 0.015 from it, so
 * only the level worked from the student's level 4 takes it, as
 * --answers does.
 */
START_TEST(de_casteljau_rounded_every_level_right)
{
	char script[8192] = "key b\nclick 1 286 155\nclick 1 137 273\nclick 1 500 352\n"
	                    "click 1 171 335\nclick 1 524 253\nclick 1 172 125\nkey e\n";
	exercise_type(script, sizeof script, "211.5 214 318.5 312.5 335.5 343.5 347.5 294 348 189\n"
	                            "265 263.25 327 328 341.5 318.75 347.75 241.5\n"
	                            "296 295.63 334.25 323.38 344.63 280.13\n"
	                            "315.13 309.51 339.44 301.76\n327.29 305.64");
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 5 of 5 right, 0 after a hint"},
	                                .yours = {{5, "327.29 305.64 right"}}});
}
END_TEST

/*
 * A slip at level 1 is wrong there only: on the control points of
 * de_casteljau_levels, level 1 typed (150, 200) (300, 110) (450, 200),
 * twice; level 2 worked from it is (225, 155) (375, 155), level 3
 * (300, 155), both right (the key's are (225, 150) (375, 150) and
 * (300, 150), right too, as the key's always are).
 */
START_TEST(de_casteljau_slip_wrong_there_only)
{
	char script[8192] = "key b\nclick 1 100 300\nclick 1 200 100\nclick 1 400 100\n"
	                    "click 1 500 300\nkey e\n";
	exercise_type(script, sizeof script, "150 200 300 110 450 200\n(150, 200) (300, 110) (450, 200)");
	exercise_type(script, sizeof script, "225 155 375 155\n300 155");
	exercise_expect(
	    "curves", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 3 right, 0 after a hint"},
	                    .yours = {{1, "(150, 200) (300, 110) (450, 200) wrong (0 of 1 right)"},
	                              {2, "225 155 375 155 right"},
	                              {3, "300 155 right"}}});
}
END_TEST

/*
 * The scan-line fill of the triangle (100, 100) (300, 100) (100, 300):
 * its horizontal edge is never active; the other two are on scan lines
 * 100 <= y < 300, the vertical one at x = 100, the slanted one at
 * x = 300 - (y - 100).  Line 100 crosses them at 100 and 300, its span
 * ceil(100) .. ceil(300) - 1 = 100..299; line 101 at 100 and 299, its span
 * 100..298.
 */
START_TEST(scan_line_crossings_and_spans)
{
	char script[8192] = "key Delete\nclick 1 100 100\nclick 1 300 100\nclick 1 100 300\n"
	                    "key Return\nkey s\nclick 1 150 150\nkey e\n";
	exercise_type(script, sizeof script, "100 300\n100..299\n100 300");
	exercise_expect(
	    "fill", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 0 after a hint"},
	                    .panel = {{"Not 100 300: try again with the hint.", THEME_ERROR},
	                              {"Hint: an edge is active on scan lines y_top <= y < y_max",
	                               THEME_TEXT}}});

	exercise_type(script, sizeof script, "100, 299\n100..299\n100..299");
	exercise_expect("fill", script,
	                &(ExerciseWant){.status = {"exercise: 3 of 4 right, 1 after a hint"},
	                                .yours = {{0, "100 300 | 100..299 right"},
	                                          {1, "100, 299 | 100..299 wrong (1 of 2 right)"}},
	                                .panel = {{"Wrong: its spans (x0..x1 each) is 100..298.",
	                                           THEME_ERROR}}});
}
END_TEST

/*
 * The DDA's value typed with its pixel (v, then the number): the exact
 * DDA from (100, 100) to (109, 97) in window pixels, (-220, 132) to
 * (-211, 135) in the lab's, y up: dx = 9, dy = 3, so y_k = 132 + k/3 and
 * the pixel floor(y_k + 1/2).  Step 1: y = 132.333... -> 132, straight on
 * (1); step 2: 132.666... -> 133, the diagonal (2); step 3: 133 exactly,
 * straight on; step 4: 133.333... -> 133, straight on.  A value is right
 * within the step's precision, as --answers marks the column: 132.33 at
 * step 1 (0.0033 off, under 0.01); 132.6 at step 2 is 0.067 off, wrong
 * (the hint), then the pixel alone right after it; 133 at step 3; 133.3
 * at step 4 (0.033 off) wrong, then 133.34 (0.0067 off) right after the
 * hint.  (Row k of the table is step k + 1 on the panel: row 0, the
 * start, is step 1.)
 */
START_TEST(dda_value_typed_within_precision)
{
	char script[4096] = "key d\nclick 1 100 100\nclick 1 109 97\nkey e\n";
	exercise_expect("lines", script,
	                &(ExerciseWant){.panel = {{"1, 2 or a click in the zoom; v: type y_k first",
	                                           THEME_TEXT}}});

	exercise_type(script, sizeof script, "v132.33");
	lines(script, sizeof script, "key 1\n");
	exercise_type(script, sizeof script, "v132.6");
	lines(script, sizeof script, "key 2\n");
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){.panel = {{"Not (-218, 133) with that value: try again with the hint.",
	                               THEME_ERROR},
	                              {"Hint: plotted pixel: floor(v + 1/2)", THEME_TEXT}}});

	lines(script, sizeof script, "key 2\n");
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){.panel = {{"Right after the hint: k = 2 plots (-218, 133), y_k = "
	                               "132.666666666667.",
	                               THEME_TEXT}}});

	exercise_type(script, sizeof script, "v133");
	lines(script, sizeof script, "key 1\n");
	exercise_type(script, sizeof script, "v133.3");
	lines(script, sizeof script, "key 1\n");
	exercise_type(script, sizeof script, "v133.34");
	lines(script, sizeof script, "key 1\n");
	exercise_expect("lines", script,
	                &(ExerciseWant){.status = {"exercise: 4 of 4 right, 2 after a hint"},
	                                .yours = {{0, "given"},
	                                          {1, "(-219, 132) 132.33 right"},
	                                          {2, "(-218, 133) right after a hint"},
	                                          {3, "(-217, 133) 133 right"},
	                                          {4, "(-216, 133) 133.34 right after a hint"}}});
}
END_TEST

/*
 * A y-major DDA types x_k: (100, 100) to (103, 91) in window pixels,
 * (-220, 132) to (-217, 141), so x_k = -220 + k/3; step 1's x = -219.666...
 * rounds to -220, straight up (1), and -219.67 is right.
 */
START_TEST(dda_value_y_major_is_x)
{
	char script[4096] = "key d\nclick 1 100 100\nclick 1 103 91\nkey e\n";
	exercise_type(script, sizeof script, "v-219.67");
	lines(script, sizeof script, "key 1\n");
	exercise_expect(
	    "lines", script,
	    &(ExerciseWant){.status = {"exercise: 1 of 1 right, 0 after a hint"},
	                    .yours = {{1, "(-220, 133) -219.67 right"}},
	                    .panel = {{"Right: k = 1 plots (-220, 133), x_k = -219.666666666667.",
	                               THEME_TEXT}}});
}
END_TEST

/*
 * A de Casteljau level's points clicked: on the control points of
 * de_casteljau_levels (t = 0.5), level 1 is (150, 200) (300, 100)
 * (450, 200), level 2 (225, 150) (375, 150).  A click on the canvas at
 * (150, 200), left of the magnifier, types "(150, 200)"; the rest typed
 * after it, the level is right.  At level 2 the magnifier (12x) follows
 * level 1's middle point (300, 100): a click on the canvas at (225, 150)
 * and one on the magnifier's pixel (310, 105) type "(225, 150), (310,
 * 105)", wrong (the hint); the level typed then is right after it.
 */
START_TEST(de_casteljau_points_clicked)
{
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = ZOOM_DEFAULT, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	ck_assert_int_gt(panel.x0, 225); /* the canvas clicks miss the magnifier */
	char script[8192] = "key b\nclick 1 100 300\nclick 1 200 100\nclick 1 400 100\n"
	                    "click 1 500 300\nkey e\nclick 1 150 200\n";
	exercise_type(script, sizeof script, ", (300, 100), (450, 200)");
	size_t n = strlen(script);
	snprintf(script + n, sizeof script - n, "click 1 225 150\nclick 1 %d %d\n",
	         panel.x0 + (310 - (300 - cols / 2)) * f + f / 2,
	         panel.y0 + (105 - (100 - rows / 2)) * f + f / 2);
	exercise_expect("curves", script,
	                &(ExerciseWant){.yours = {{1, "(150, 200), (300, 100), (450, 200) right"}},
	                                .panel = {{"> (225, 150), (310, 105)_", THEME_TEXT}}});

	exercise_type(script, sizeof script, "");
	exercise_expect(
	    "curves", script,
	    &(ExerciseWant){
	        .panel = {{"Not (225, 150), (310, 105): try again with the hint.", THEME_ERROR}}});

	exercise_type(script, sizeof script, "225 150 375 150");
	exercise_expect("curves", script,
	                &(ExerciseWant){.status = {"exercise: 2 of 2 right, 1 after a hint"},
	                                .yours = {{2, "225 150 375 150 right after a hint"}}});
}
END_TEST

/*
 * Primitives' pipeline view: the draw view's triangle clicked at canvas
 * (100, 100), (300, 100), (200, 300) on the 640 x 480 lab (a 464-high
 * canvas over the status line), each vertex its pixel's centre.  v0 is
 * (100.5, 100.5); the modelview is the identity, so its eye coordinates
 * are (100.5, 100.5, 0, 1).  glOrtho(0, 640, 464, 0): x_c = 2 (100.5 -
 * 0) / 640 - 1 = -0.6859375, y_c = 2 (100.5 - 464) / (0 - 464) - 1 =
 * 263/464 = 0.566810..., z_c = 0, w_c = 1.  Nothing is clipped, and w = 1:
 * NDC (-0.6859375, 0.566810, 0).  The view's viewport, as its notes state
 * it, is (185, 191, 270, 196): x_w = 185 + 0.3140625 * 135 = 227.398...,
 * y_w = 191 + 1.566810 * 98 = 344.547....  Typed to three or four
 * places, every number is within EXERCISE_TOLERANCE (0.01); 227.42 is
 * not (0.022 off).  The steps: 1 eye, 2 clip, 3 clipping (given), 4 NDC,
 * 5 window, 6 fragments and 7 the framebuffer (given).
 */
static const char prim_triangle[] = "key g\nclick 1 100 100\nclick 1 300 100\nclick 1 200 300\n"
                                    "key v\nmenu Exercise\n";

START_TEST(primitives_eye_clip_ndc_window)
{
	char script[4096];
	snprintf(script, sizeof script, "%s", prim_triangle);
	exercise_expect(
	    "primitives", script,
	    &(ExerciseWant){.panel = {{"Exercise, step = 1: eye coordinates of v0 (input 1): x, y, z, "
	                               "w?", THEME_ACCENT}}});
	/* All right: 4 of 4. */
	exercise_type(script, sizeof script, "100.5 100.5 0 1\n(-0.6859, 0.5668, 0, 1)\n-0.686 0.567 0\n"
	                            "227.4 344.55");
	exercise_expect("primitives", script,
	                &(ExerciseWant){.status = {"exercise: 4 of 4 right, 0 after a hint"},
	                                .yours = {{0, "100.5 100.5 0 1 right"},
	                                          {1, "(-0.6859, 0.5668, 0, 1) right"},
	                                          {2, "given"},
	                                          {3, "-0.686 0.567 0 right"},
	                                          {4, "227.4 344.55 right"},
	                                          {6, "given"}}});
}
END_TEST

/*
 * The same triangle: the NDC typed as the eye coordinates gets the hint of
 * the stage's rule, then right; the window's x twice 227.42, outside the
 * tolerance, wrong.  Asked 4: right the eye, the clip and the NDC after
 * the hint, wrong the window: 3 of 4 right, 1 after a hint.
 */
START_TEST(primitives_hint_then_wrong_twice)
{
	char script[4096];
	snprintf(script, sizeof script, "%s", prim_triangle);
	exercise_type(script, sizeof script, "100.5 100.5 0 1\n-0.6859 0.5668 0 1\n100.5 100.5 0");
	exercise_expect(
	    "primitives", script,
	    &(ExerciseWant){.status = {"exercise: 2 of 2 right, 0 after a hint"},
	                    .panel = {{"Not 100.5 100.5 0: try again with the hint.", THEME_ERROR},
	                              {"Hint: view volume -w <= x, y, z <= w; NDC = clip / w",
	                               THEME_TEXT}}});
	exercise_type(script, sizeof script, "-0.6859 0.5668 0\n227.42 344.55");
	exercise_expect(
	    "primitives", script,
	    &(ExerciseWant){.status = {"exercise: 3 of 3 right, 1 after a hint"},
	                    .yours = {{3, "-0.6859 0.5668 0 right after a hint"}},
	                    .panel = {{"Not 227.42 344.55: try again with the hint.", THEME_ERROR},
	                              {"Hint: viewport (185, 191, 270, 196): x_w = 185 + (x_n + 1) "
	                               "270 / 2", THEME_TEXT}}});
	exercise_type(script, sizeof script, "227.42 344.55");
	exercise_expect("primitives", script,
	                &(ExerciseWant){.status = {"exercise: 3 of 4 right, 1 after a hint"},
	                                .yours = {{4, "227.42 344.55 wrong (0 of 1 right)"}},
	                                .panel = {{"Exercise done: 3 of 4 right, 1 after a hint.",
	                                           THEME_ACCENT}}});
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_exercise_typed");
	TCase *t = tcase_create("typed");
	tcase_add_test(t, cohen_sutherland_outcodes_verdict_boundary_endpoint);
	tcase_add_test(t, outcode_typed_as_four_bits);
	tcase_add_test(t, liang_barsky_u1_u2);
	tcase_add_test(t, seed_fill_next_pixel);
	tcase_add_test(t, span_fill_next_span_pushed);
	tcase_add_test(t, seed_fill_pixel_clicked);
	tcase_add_test(t, transform_products_and_vertices);
	tcase_add_test(t, koch_segments_and_length);
	tcase_add_test(t, typed_keys_are_the_answers);
	tcase_add_test(t, question_changed_half_answered);
	tcase_add_test(t, question_changed_half_typed);
	tcase_add_test(t, same_cells_of_another_task_asked_afresh);
	tcase_add_test(t, score_rule_part_by_part);
	tcase_add_test(t, question_shrinks_half_answered);
	tcase_add_test(t, record_of_long_texts_cut_visibly);
	tcase_add_test(t, cyrus_beck_t0_t1);
	tcase_add_test(t, sutherland_hodgman_output_list);
	tcase_add_test(t, sutherland_hodgman_long_list_exported);
	tcase_add_test(t, de_casteljau_levels);
	tcase_add_test(t, de_casteljau_rounded_every_level_right);
	tcase_add_test(t, de_casteljau_slip_wrong_there_only);
	tcase_add_test(t, scan_line_crossings_and_spans);
	tcase_add_test(t, dda_value_typed_within_precision);
	tcase_add_test(t, dda_value_y_major_is_x);
	tcase_add_test(t, de_casteljau_points_clicked);
	tcase_add_test(t, primitives_eye_clip_ndc_window);
	tcase_add_test(t, primitives_hint_then_wrong_twice);
	suite_add_tcase(s, t);
	return s;
}
