/*
 * A student's run against the reference (ui/runview.h), as cglab --check
 * --show opens it, headless: a line whose step 3 is wrong, shown in the
 * Lines lab at its first wrong step, zoomed, with the table.
 */

#include <stdio.h>
#include <stdlib.h>

#include "cglab/trace_line.h"
#include "ui/runview.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "labutil.h"

enum { WRONG = 3 };

/* The reference is Bresenham's (2,2)-(8,4); the student's step 3 is one pixel too low. */
static StudentRun *wrong_line(void)
{
	BresenhamTrace bt;
	bresenham_trace_init(&bt, 2, 2, 8, 4);
	ck_assert_int_eq(bresenham_trace_steps(&bt), 6);
	Point ref[7] = {bresenham_trace_start(&bt)};
	for (int k = 0; k < 6; k++)
		ref[k + 1] = bresenham_trace_step(&bt, k).pixel;
	StudentRun *run = studentrun_new(7, 7, 7);
	ck_assert_ptr_nonnull(run);
	snprintf(run->lab, sizeof run->lab, "lines");
	snprintf(run->function, sizeof run->function, "draw_line");
	snprintf(run->reference, sizeof run->reference, "Bresenham");
	snprintf(run->title, sizeof run->title, "case 1 of 1: line (2,2)-(8,4)");
	snprintf(run->verdict, sizeof run->verdict, "step 3: you plotted ...");
	run->a = (Point){2, 2};
	run->b = (Point){8, 4};
	run->wrong = WRONG;
	for (int j = 0; j < 7; j++) {
		run->ref[j] = ref[j];
		run->yours[j] = ref[j];
		run->yours_at[j + 1] = run->ref_at[j + 1] = j + 1;
	}
	run->yours[WRONG].y++;
	return run;
}

/* The top-left corner of canvas pixel (x, y)'s cell in the magnifier centred on (cx, cy). */
static Point cell(int x, int y, int cx, int cy)
{
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = ZOOM_DEFAULT, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	return (Point){panel.x0 + (x - (cx - cols / 2)) * f, panel.y0 + (y - (cy - rows / 2)) * f};
}

static uint32_t at(const Canvas *c, Point p, int dx, int dy)
{
	return c->pixels[(size_t)(p.y + dy) * (size_t)c->stride + (size_t)(p.x + dx)];
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * Opened at the first wrong step: the status says step 4 of 7; in the
 * magnifier (centred on the student's wrong pixel) the student's pixels are
 * filled orange squares and the reference's sky-blue outlines, and at the
 * wrong step the reference's pixel has a vermilion outline and the
 * student's a vermilion cross; the step after is not drawn yet; the table's
 * row 3 is highlighted and says so.  Right then rings the next step yellow.
 */
START_TEST(show_run_marks_first_wrong_step)
{
	StudentRun *run = wrong_line();
	App *a = app_new(LAB_W, LAB_H);
	ck_assert(app_show_run(a, run));
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 4 of 7") != NULL && strstr(st, "your draw_line against Bresenham"),
	              "%s", st);
	Canvas c;
	ck_assert(canvas_new(&c, LAB_W, LAB_H));
	app_draw(a, &c);
	/* runview_place centres the case, (5, 3), on the 640 x 464 canvas: offset (315, 229). */
	int ox = 315, oy = 229, f = ZOOM_DEFAULT, q = f / 4;
	Point mine = {run->yours[WRONG].x + ox, run->yours[WRONG].y + oy};
	Point theirs = cell(run->ref[WRONG].x + ox, run->ref[WRONG].y + oy, mine.x, mine.y);
	Point wrong = cell(mine.x, mine.y, mine.x, mine.y);
	Point good = cell(run->ref[1].x + ox, run->ref[1].y + oy, mine.x, mine.y);
	Point later = cell(run->ref[WRONG + 1].x + ox, run->ref[WRONG + 1].y + oy, mine.x, mine.y);
	/* A step both got right: the filled square inside the outline. */
	ck_assert_uint_eq(at(&c, good, 0, 0), THEME_IDEAL);
	ck_assert_uint_eq(at(&c, good, q + 1, q), THEME_CHOSEN);
	/* The wrong step: the reference's outline and a cross over the student's square. */
	ck_assert_uint_eq(at(&c, theirs, 0, 0), THEME_REJECTED);
	ck_assert_uint_eq(at(&c, theirs, f - 2, 1), THEME_REJECTED);
	ck_assert_uint_eq(at(&c, wrong, q + 1, q), THEME_CHOSEN);
	ck_assert_uint_eq(at(&c, wrong, f / 2, f / 2), THEME_REJECTED);
	ck_assert_uint_ne(at(&c, wrong, 0, 0), THEME_IDEAL); /* the reference did not plot it */
	/* Not yet done: step 4 has no marks. */
	ck_assert_uint_ne(at(&c, later, q + 1, q), THEME_CHOSEN);
	ck_assert_uint_ne(at(&c, later, 0, 0), THEME_IDEAL);
	/* The table: row 3 highlighted (rows 0..6 all fit), its verdict in the trace. */
	Rect tr = table_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int row_h = FONT_CELL_H + 2, y0 = tr.y0 + 4 + 2 * row_h;
	ck_assert_uint_eq(c.pixels[(y0 + WRONG * row_h + row_h / 2) * LAB_W + tr.x1 - 3], THEME_TABLE_ROW_HI);
	ck_assert_uint_ne(c.pixels[(y0 + 2 * row_h + row_h / 2) * LAB_W + tr.x1 - 3], THEME_TABLE_ROW_HI);
	Trace *t = runview_trace(run);
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(t, WRONG, cells));
	ck_assert_str_eq(cells[3].text, "NO: first wrong step");
	ck_assert(trace_row(t, WRONG - 1, cells));
	ck_assert_str_eq(cells[3].text, "yes");
	trace_free(t);
	/* Right: step 5 of 7, the student's step 4 ringed yellow (the zoom follows it). */
	app_event(a, &(Event){.type = EV_KEY, .key = KEY_RIGHT});
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 5 of 7") != NULL, "%s", st);
	app_draw(a, &c);
	Point next = {run->yours[WRONG + 1].x + ox, run->yours[WRONG + 1].y + oy};
	ck_assert_uint_eq(at(&c, cell(next.x, next.y, next.x, next.y), q, q), THEME_CURRENT);
	canvas_free(&c);
	app_free(a);
	studentrun_free(run);
}
END_TEST

/* A copy is deep, and the Circles lab shows a circle's run too; Clear ends the view. */
START_TEST(show_run_copy_and_clear)
{
	StudentRun *run = wrong_line();
	StudentRun *copy = studentrun_copy(run);
	ck_assert_ptr_nonnull(copy);
	ck_assert_ptr_ne(copy->yours, run->yours);
	ck_assert_int_eq(copy->yours[WRONG].y, run->yours[WRONG].y);
	studentrun_free(run);
	snprintf(copy->lab, sizeof copy->lab, "circles");
	copy->circle = true;
	copy->r = copy->ry = 3;
	App *a = app_new(LAB_W, LAB_H);
	ck_assert(app_show_run(a, copy));
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strncmp(st, "Circles", 7) == 0 && strstr(st, "step 4 of 7"), "%s", st);
	app_event(a, &(Event){.type = EV_KEY, .key = KEY_DELETE});
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "draw_line") == NULL, "%s", st);
	app_free(a);
	studentrun_free(copy);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_runview");
	TCase *t = tcase_create("runview");
	tcase_add_test(t, show_run_marks_first_wrong_step);
	tcase_add_test(t, show_run_copy_and_clear);
	suite_add_tcase(s, t);
	return s;
}
