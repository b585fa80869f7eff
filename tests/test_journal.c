/*
 * Ctrl+P, the journal page from the window (app/journal.h): where it goes
 * and under which name, that it never replaces a file, that printing
 * leaves the window as it was, and the session's input as the page lists
 * it.  The pages are read back with poppler's pdfinfo and pdftotext.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/journal.h"
#include "ui/theme.h"
#include "labutil.h"
#include "testutil.h"

static char workdir[256];

/* Runs the test in a fresh directory under $TMPDIR, where the pages go. */
static void enter_workdir(void)
{
	test_enter_workdir(workdir, sizeof workdir, "cglab-journal");
}

static void leave_workdir(void)
{
	test_remove_tree(workdir);
}

static App *run_with_clock(const char *lab, const char *script)
{
	App *a = app_new(LAB_W, LAB_H);
	ck_assert(app_open(a, lab_find(lab)));
	app_set_clock(a, test_fixed_now, NULL);
	lab_replay(a, script);
	return a;
}

/* The standard output of a shell command on path, which must succeed. */
static char *run_tool(const char *tool, const char *path)
{
	char cmd[1024];
	snprintf(cmd, sizeof cmd, "%s '%s'%s", tool, path, strstr(tool, "pdftotext") ? " -" : "");
	FILE *f = popen(cmd, "r");
	ck_assert_ptr_nonnull(f);
	char *out = test_read_stream(f, NULL);
	ck_assert_ptr_nonnull(out);
	return out;
}

/* Ctrl+P writes the run's page as PDF in the pictures directory and names it in the status line. */
START_TEST(ctrl_p_prints_the_journal)
{
	enter_workdir();
	App *a = run_with_clock("lines", "click 1 100 100\nclick 1 500 300\nkey ctrl+p\n");
	char want[512], status[700];
	snprintf(want, sizeof want, "%s/cglab-lines-2026-12-13-094501-journal.pdf", workdir);
	app_status(a, status, sizeof status);
	char pages[32];
	ck_assert_int_eq(sscanf(status, "Printed the journal (%31[^)])", pages), 1);
	ck_assert_str_eq(strstr(status, ") to ") + strlen(") to "), want);
	char *info = run_tool("pdfinfo", want);
	const char *at = strstr(info, "\nPages:");
	ck_assert_ptr_nonnull(at);
	ck_assert_int_eq(atoi(at + strlen("\nPages:")), atoi(pages));
	ck_assert_int_gt(atoi(pages), 3);
	char *text = run_tool("pdftotext -raw", want);
	ck_assert(strstr(text, "Experiment 2: Lines\n") == text);
	ck_assert(strstr(text, "\nDate 2026-12-13 09:45\n") != NULL);
	ck_assert(strstr(text, "\nBresenham line (-220, 132) -> (180, -68)\n") != NULL);
	/* The inputs are the lab's: its canvas pixels. */
	ck_assert(strstr(text, "\nInputs\nclick (100, 100)\nclick (500, 300)\n") != NULL);
	free(text);
	free(info);
	app_free(a);
	leave_workdir();
}
END_TEST

/* A second page of the same second takes the next name: a file is never replaced. */
START_TEST(ctrl_p_never_replaces)
{
	enter_workdir();
	FILE *f = fopen("cglab-lines-2026-12-13-094501-journal.pdf", "w");
	ck_assert_ptr_nonnull(f);
	fputs("keep", f);
	fclose(f);
	App *a = run_with_clock("lines", "click 1 100 100\nclick 1 500 300\nkey ctrl+p\nmenu Print journal page\n");
	struct stat st;
	ck_assert_int_eq(stat("cglab-lines-2026-12-13-094501-journal.pdf", &st), 0);
	ck_assert_int_eq((int)st.st_size, 4);
	ck_assert_int_eq(stat("cglab-lines-2026-12-13-094501-1-journal.pdf", &st), 0);
	ck_assert_int_eq(stat("cglab-lines-2026-12-13-094501-2-journal.pdf", &st), 0);
	char status[700];
	app_status(a, status, sizeof status);
	ck_assert(strstr(status, "094501-2-journal.pdf") != NULL);
	app_free(a);
	leave_workdir();
}
END_TEST

/* Printing leaves the window as it was: its theme, table and magnifier, all but the status line. */
START_TEST(ctrl_p_leaves_the_window)
{
	enter_workdir();
	const char *scene = "click 1 100 100\nclick 1 500 300\nkey T\nmotion 300 300\nkey z\n";
	char script[256];
	snprintf(script, sizeof script, "%skey ctrl+p\n", scene);
	App *plain = run_with_clock("lines", scene), *printed = run_with_clock("lines", script);
	Canvas want, got;
	ck_assert(canvas_new(&want, LAB_W, LAB_H) && canvas_new(&got, LAB_W, LAB_H));
	app_draw(plain, &want);
	app_draw(printed, &got);
	for (int y = 0; y < LAB_H - THEME_STATUS_H; y++)
		ck_assert_msg(!memcmp(want.pixels + y * want.stride, got.pixels + y * got.stride,
		                      (size_t)LAB_W * sizeof want.pixels[0]),
		              "row %d differs after Ctrl+P", y);
	canvas_free(&want);
	canvas_free(&got);
	app_free(plain);
	app_free(printed);
	leave_workdir();
}
END_TEST

/* The home screen has no journal: Ctrl+P there writes nothing. */
START_TEST(no_journal_at_home)
{
	enter_workdir();
	App *a = app_new(LAB_W, LAB_H);
	app_set_clock(a, test_fixed_now, NULL);
	lab_replay(a, "key ctrl+p\n");
	ck_assert_int_eq(app_menu_find(a, "Print journal page"), -1);
	ck_assert_int_ne(access("cglab-home-2026-12-13-094501-journal.pdf", F_OK), 0);
	char err[128];
	ck_assert_ptr_null(app_journal(a, NULL, err, sizeof err));
	ck_assert(strstr(err, "no lab is open") != NULL);
	app_free(a);
	leave_workdir();
}
END_TEST

/* The input as the page lists it: clicks, a drag as one line, keys, choices, Clear, time. */
START_TEST(inputs_as_lines)
{
	const Lab *lab = &lab_lines;
	int dda = -1;
	for (size_t i = 0; i < lab->menu_len; i++)
		if (lab->menu[i].label && !strcmp(lab->menu[i].label, "DDA"))
			dda = (int)i;
	ck_assert_int_ge(dda, 0);
	Input log[] = {
		{INPUT_EVENT, 0, {.type = EV_PRESS, .x = 10, .y = 20, .button = 1}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_RELEASE, .x = 10, .y = 20, .button = 1}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_MOTION, .x = 11, .y = 21}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_PRESS, .x = 30, .y = 40, .button = 1}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_MOTION, .x = 31, .y = 41, .button = 1}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_MOTION, .x = 50, .y = 60, .button = 1}, 0, LAB_HALFWAY},
		{INPUT_EVENT, 0, {.type = EV_RELEASE, .x = 50, .y = 60, .button = 1}, 0, LAB_COMPLETED},
		{INPUT_CHOICE, 0, {0}, dda, LAB_SETTLED},
		{INPUT_EVENT, 0, {.type = EV_KEY, .key = 'x'}, 0, LAB_SETTLED},
		{INPUT_EVENT, 0, {.type = EV_TICK, .ms = 16}, 0, LAB_SETTLED},
		{INPUT_EVENT, 0, {.type = EV_TICK, .ms = 17}, 0, LAB_SETTLED},
		{INPUT_CLEAR, 0, {0}, 0, LAB_SETTLED},
	};
	History h = {.log = log, .n = sizeof log / sizeof log[0]};
	char out[1024];
	journal_inputs(&h, lab, out, sizeof out);
	ck_assert_str_eq(out, "click (10, 20)\npress (30, 40)\ndrag to (50, 60)\nrelease (50, 60)\n"
	                      "choose DDA\nkey x\n33 ms of animation time\nclear\n");
	/* Too little room: the lines that fit, then how many were left out. */
	char small[100];
	journal_inputs(&h, lab, small, sizeof small);
	ck_assert_msg(strstr(small, "more inputs, left out here\n") != NULL, "%s", small);
	ck_assert(!strncmp(small, "click (10, 20)\n", 15));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("journal");
	TCase *tc = tcase_create("journal");
	tcase_add_test(tc, ctrl_p_prints_the_journal);
	tcase_add_test(tc, ctrl_p_never_replaces);
	tcase_add_test(tc, ctrl_p_leaves_the_window);
	tcase_add_test(tc, no_journal_at_home);
	tcase_add_test(tc, inputs_as_lines);
	suite_add_tcase(s, tc);
	return s;
}
