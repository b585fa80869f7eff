/*
 * The shell's step-through fittings in the labs, driven headless by
 * scripts: the magnifier's marks at a known step, the stepping keys, the
 * trace table's clickable rows, and the keys that must keep a lab's meaning.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cglab/line.h"
#include "cglab/line_dda_acc.h"
#include "ui/plane.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "ui/tablepanel.h"
#include "labutil.h"

/* The status line's text after the script. */
static void status_after(const char *lab, const char *script, char *buf, size_t len)
{
	Canvas c;
	App *a = lab_run(lab, script, &c);
	app_status(a, buf, len);
	canvas_free(&c);
	app_free(a);
}

static uint32_t at(const Canvas *c, int x, int y)
{
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * The line (100, 100) -> (130, 120) in window pixels (y down): dx = 30,
 * dy = 20, so by the textbook p0 = 2dy - dx = 10 >= 0 plots (101, 101),
 * p1 = 10 + 2dy - 2dx = -10 < 0 plots (102, 101) and rejects (102, 102),
 * testing the midpoint (102, 101.5); p2 = -10 + 2dy = 30 then plots
 * (103, 102).  After z and two Right presses, two steps are done: the
 * magnifier (12x, following the step's pixel (102, 101)) shows step 1.
 */
START_TEST(zoom_marks_bresenham_step)
{
	Canvas c;
	App *a = lab_run("lines", "click 1 100 100\nclick 1 130 120\nkey z\nkey Right\nkey Right", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 2 of 30") != NULL, "%s", st);
	ck_assert_msg(strstr(st, "zoom 12x at (102, 101)") != NULL, "%s", st);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = 12, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	int left = 102 - cols / 2, top = 101 - rows / 2;
#define CELL_X(x) (panel.x0 + ((x) - left) * f)
#define CELL_Y(y) (panel.y0 + ((y) - top) * f)
	/* Chosen: a filled square inset f / 4 in the cell; its corner is that colour. */
	ck_assert_uint_eq(at(&c, CELL_X(102) + f / 4, CELL_Y(101) + f / 4), THEME_CHOSEN);
	ck_assert_uint_eq(at(&c, CELL_X(102) + f / 4 + 1, CELL_Y(101) + f / 4 + 1), THEME_CHOSEN);
	/* Rejected: a hollow square, its border the colour, its middle the pixel's own. */
	ck_assert_uint_eq(at(&c, CELL_X(102) + f / 4, CELL_Y(102) + f - 2 - f / 4), THEME_REJECTED);
	ck_assert_uint_ne(at(&c, CELL_X(102) + f / 2 - 1, CELL_Y(102) + f / 2 + 2), THEME_REJECTED);
	/*
	 * The midpoint (102, 101.5): a cross centred where the two cells meet,
	 * at panel (CELL_X(102) + 5.5, CELL_Y(101) + 11.5), rounded up.
	 */
	ck_assert_uint_eq(at(&c, CELL_X(102) + 6, CELL_Y(101) + 12), THEME_MIDPOINT);
	ck_assert_uint_eq(at(&c, CELL_X(102) + 8, CELL_Y(101) + 10), THEME_MIDPOINT);
	/*
	 * Step 1's pixel is drawn, magnified, in the line's colour round its mark
	 * (step 0's is under the start point's marker); step 2's not yet.
	 */
	ck_assert_uint_eq(at(&c, CELL_X(102) + 1, CELL_Y(101) + 1), theme_palette[0]);
	ck_assert_uint_eq(at(&c, CELL_X(103) + 1, CELL_Y(102) + 1), at(&c, CELL_X(104) + 1, CELL_Y(104) + 1));
	ck_assert_uint_ne(at(&c, CELL_X(103) + 1, CELL_Y(102) + 1), theme_palette[0]);
	/* The picture itself, left of the panel, has step 1 and not step 2. */
	ck_assert_uint_eq(at(&c, 102, 101), theme_palette[0]);
	ck_assert_uint_ne(at(&c, 103, 102), theme_palette[0]);
#undef CELL_X
#undef CELL_Y
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The magnifier shows the line's pixels, not the endpoint labels drawn over
 * them: at the last step, zoomed on the end point (130, 120) whose label
 * "(x, y)" is drawn beside it, no label colour is in the panel, though the
 * picture beside it has the labels; the end pixel is magnified in the line's
 * colour.
 */
START_TEST(zoom_leaves_out_labels)
{
	Canvas c;
	App *a = lab_run("lines", "click 1 100 100\nclick 1 130 120\nkey z\nkey Right\nkey shift+End", &c);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	ck_assert_int_gt(count_color(&c, (Rect){0, 0, panel.x0 - 2, LAB_H - THEME_STATUS_H}, THEME_ACCENT), 20);
	ck_assert_int_eq(count_color(&c, panel, THEME_ACCENT), 0);
	int f = 12, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	int x = panel.x0 + (130 - (130 - cols / 2)) * f, y = panel.y0 + (120 - (120 - rows / 2)) * f;
	ck_assert_uint_eq(at(&c, x + 1, y + 1), theme_palette[0]);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * A lab without a picture hook of its own (Circles) is magnified without its
 * text too: a circle whose first step lies under the title shows no title
 * pixel in the zoom, while the title is there beside it.
 */
START_TEST(circles_zoom_leaves_out_text)
{
	Canvas c;
	App *a = lab_run("circles", "click 1 60 100\nclick 1 60 10\nkey z\nkey Right", &c);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	ck_assert_int_gt(count_color(&c, (Rect){0, 0, panel.x0 - 2, 20}, THEME_ACCENT), 20);
	ck_assert_int_eq(count_color(&c, panel, THEME_ACCENT), 0);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* At the last step the picture is the finished one, pixel for pixel. */
START_TEST(last_step_is_whole_picture)
{
	static const char *const algos[] = {"b", "d", "a"};
	for (int i = 0; i < 3; i++) {
		char s1[200], s2[300];
		snprintf(s1, sizeof s1, "key %s\nclick 1 300 200\nclick 1 120 150", algos[i]);
		snprintf(s2, sizeof s2, "%s\nkey Right\nkey shift+End", s1);
		Canvas whole, stepped;
		App *a = lab_run("lines", s1, &whole), *b = lab_run("lines", s2, &stepped);
		int h = LAB_H - THEME_STATUS_H, bad = -1;
		for (int p = 0; p < LAB_W * h && bad < 0; p++)
			if (whole.pixels[p] != stepped.pixels[p])
				bad = p;
		ck_assert_msg(bad < 0, "%s: first difference at (%d, %d): %06x, stepped %06x", algos[i],
		              bad % LAB_W, bad / LAB_W, bad < 0 ? 0 : whole.pixels[bad],
		              bad < 0 ? 0 : stepped.pixels[bad]);
		canvas_free(&whole);
		canvas_free(&stepped);
		app_free(a);
		app_free(b);
	}
}
END_TEST

/* The stepping keys; Bresenham has n = 30 steps, the DDAs n + 1 = 31 points. */
START_TEST(stepping_keys)
{
	const char *line = "click 1 100 100\nclick 1 130 120\n";
	char script[512], st[256];
	static const struct {
		const char *keys, *want;
	} cases[] = {
		{"key Right", "step 1 of 30"},
		{"key Right\nkey shift+End", "step 30 of 30"},
		{"key Right\nkey shift+End\nkey Left", "step 29 of 30"},
		{"key Right\nkey Right\nkey shift+Home", "step 0 of 30"},
		{"key Right\nkey space\ntick 250", "step 3 of 30, playing"},
		{"key d\nkey Right", "step 1 of 31"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		snprintf(script, sizeof script, "%s%s", strncmp(cases[i].keys, "key d", 5) == 0 ? "key d\n" : "",
		         line);
		snprintf(script + strlen(script), sizeof script - strlen(script), "%s",
		         strncmp(cases[i].keys, "key d", 5) == 0 ? cases[i].keys + 6 : cases[i].keys);
		status_after("lines", script, st, sizeof st);
		ck_assert_msg(strstr(st, cases[i].want) != NULL, "%s: %s", cases[i].keys, st);
	}
	/* Escape stops stepping; without a line Right steps nothing; Shift+Home is not Home. */
	status_after("lines", "click 1 100 100\nclick 1 130 120\nkey Right\nkey Escape", st, sizeof st);
	ck_assert_msg(strstr(st, "step") == NULL, "%s", st);
	status_after("lines", "key Right", st, sizeof st);
	ck_assert_msg(strstr(st, "step") == NULL && strncmp(st, "Lines", 5) == 0, "%s", st);
	status_after("lines", "key shift+Home", st, sizeof st);
	ck_assert_msg(strncmp(st, "Lines", 5) == 0, "%s", st);
}
END_TEST

/* A click on the table's row r shows step r + 1 (row r is the step taken last). */
START_TEST(table_row_click)
{
	Rect r = table_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int row_h = FONT_CELL_H + 2, y = r.y0 + 4 + 2 * row_h + 5 * row_h + row_h / 2;
	char script[256], st[256];
	snprintf(script, sizeof script, "click 1 100 100\nclick 1 130 120\nkey T\nclick 1 %d %d",
	         r.x0 + 10, y);
	status_after("lines", script, st, sizeof st);
	ck_assert_msg(strstr(st, "step 6 of 30") != NULL, "%s", st);
}
END_TEST

/* [ ] change the zoom in Lines, but stay the Curves lab's t back / forward. */
START_TEST(lab_keys_keep_meaning)
{
	char st[256];
	status_after("lines", "key z\nkey bracketright", st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 16x") != NULL, "%s", st);
	status_after("curves", "key z\nkey bracketright", st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 12x") != NULL, "%s", st);
	/* The wheel still changes it there. */
	status_after("curves", "motion 100 100\nkey z\nclick 4 100 100", st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 16x") != NULL, "%s", st);
	/* t is still Terrain: the menu shows it checked. */
	Canvas c;
	App *a = lab_run("curves", "key t\nkey T", &c);
	size_t n;
	const MenuEntry *m = app_menu(a, &n);
	int terrain = app_menu_find(a, "Terrain"), table = app_menu_find(a, "Trace table");
	ck_assert(terrain >= 0 && table >= 0 && m[terrain].checked && m[table].checked);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The circle of radius 10 about window pixel (300, 200): by Hearn & Baker's
 * table p0 = 1 - r = -9 < 0 plots (1, 10), p1 = -6 < 0 plots (2, 10) (E)
 * and rejects (2, 9) (SE), testing the midpoint (2, 9.5): in window pixels
 * (y down) chosen (302, 190), rejected (302, 191), midpoint (302, 190.5).
 */
START_TEST(zoom_marks_midpoint_circle_step)
{
	Canvas c;
	App *a = lab_run("circles", "click 1 300 200\nclick 1 300 190\nkey z\nkey Right\nkey Right", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 2 of 7") != NULL, "%s", st);
	ck_assert_msg(strstr(st, "zoom 12x at (302, 190)") != NULL, "%s", st);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int f = 12, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	int left = 302 - cols / 2, top = 190 - rows / 2;
	int cx = panel.x0 + (302 - left) * f, cy = panel.y0 + (190 - top) * f;
	ck_assert_uint_eq(at(&c, cx + f / 4 + 1, cy + f / 4 + 1), THEME_CHOSEN);
	ck_assert_uint_eq(at(&c, cx + f / 4, cy + f + f - 2 - f / 4), THEME_REJECTED);
	ck_assert_uint_eq(at(&c, cx + 6, cy + 12), THEME_MIDPOINT);
	/* The picture: (302, 190) and its mirror (298, 190) are lit, (303, 190) not yet. */
	ck_assert_uint_eq(at(&c, 302, 190), theme_palette[0]);
	ck_assert_uint_eq(at(&c, 298, 190), theme_palette[0]);
	ck_assert_uint_ne(at(&c, 303, 190), theme_palette[0]);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * Both circles, stepped to the end, are the finished picture; and since
 * d = 2p + 1 Bresenham's circle is the midpoint circle pixel for pixel.
 */
START_TEST(circles_last_step_and_same_pixels)
{
	Canvas mid, bres, stepped;
	const char *draw = "click 1 350 180\nclick 1 350 113\nmotion 0 0";
	char s2[256], s3[256];
	snprintf(s2, sizeof s2, "key b\n%s", draw);
	snprintf(s3, sizeof s3, "key b\n%s\nkey Right\nkey shift+End", draw);
	App *a = lab_run("circles", draw, &mid), *b = lab_run("circles", s2, &bres),
	    *d = lab_run("circles", s3, &stepped);
	int h = LAB_H - THEME_STATUS_H, bad = -1, bad2 = -1;
	/* The captions differ (they name the algorithm): compare below them. */
	for (int p = 40 * LAB_W; p < LAB_W * h; p++) {
		if (bad < 0 && mid.pixels[p] != bres.pixels[p])
			bad = p;
		if (bad2 < 0 && bres.pixels[p] != stepped.pixels[p])
			bad2 = p;
	}
	ck_assert_msg(bad < 0, "midpoint and Bresenham differ at (%d, %d)", bad % LAB_W, bad / LAB_W);
	ck_assert_msg(bad2 < 0, "the last step differs at (%d, %d)", bad2 % LAB_W, bad2 / LAB_W);
	long lit = count_color(&mid, (Rect){0, 40, LAB_W, h}, theme_palette[0]);
	ck_assert_int_gt(lit, 4 * 8 * 40); /* four circles of r = 67 were there to compare */
	char st[256];
	app_status(b, st, sizeof st);
	ck_assert_msg(strstr(st, "d = 2p + 1") != NULL, "%s", st);
	canvas_free(&mid);
	canvas_free(&bres);
	canvas_free(&stepped);
	app_free(a);
	app_free(b);
	app_free(d);
}
END_TEST

/*
 * The clicks (40, 100), (380, 300) are the line (-160, 132) -> (180, -68)
 * of the 400-pixel world panel, whose window is (-100, -80) - (100, 80).
 * Cohen-Sutherland replaces p0 (code 1001) on the top edge y = 80 at
 * x = -160 + 52 * 340 / 200 = -71.6, then p1 (0010) on the right edge
 * x = 100, then accepts: 3 iterations.  Liang-Barsky and Cyrus-Beck take
 * their 4 boundaries.  n no longer steps Sutherland-Hodgman (Right does): it
 * is no key of the lab.  Ctrl+E writes the table into the current
 * directory, never over an existing file.
 */
START_TEST(clipping_steps)
{
	const char *line = "key Delete\nclick 1 40 100\nclick 1 380 300\n";
	char script[256], st[256];
	snprintf(script, sizeof script, "%skey Right\nkey shift+End", line);
	status_after("clipping", script, st, sizeof st);
	ck_assert_msg(strstr(st, "step 3 of 3") != NULL, "%s", st);
	snprintf(script, sizeof script, "%skey 2\nkey Right", line);
	status_after("clipping", script, st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 4") != NULL, "%s", st);
	snprintf(script, sizeof script, "%skey 3\nkey Right\nkey Right", line);
	status_after("clipping", script, st, sizeof st);
	ck_assert_msg(strstr(st, "Cyrus-Beck") && strstr(st, "step 2 of 4") != NULL, "%s", st);

	char cwd[4096];
	const char *tmp = getenv("TMPDIR");
	ck_assert(tmp && getcwd(cwd, sizeof cwd) && chdir(tmp) == 0);
	snprintf(script, sizeof script, "%skey ctrl+e\nkey ctrl+e", line);
	status_after("clipping", script, st, sizeof st);
	ck_assert_msg(strstr(st, "cglab-clipping-2.csv") != NULL, "%s", st);
	char *csv = test_read_file("cglab-clipping-1.csv", NULL);
	ck_assert_ptr_nonnull(csv);
	ck_assert_msg(strstr(csv, "\n1,\"(-160, 132)\",\"(180, -68)\",1001,0010,0000,top y = 80,"
	                          "\"p0 = (-71.6, 80)\",continue\n") != NULL, "%s", csv);
	ck_assert_msg(strstr(csv, "\n2,\"(-71.6, 80)\",\"(180, -68)\",0000,0010,0000,right x = 100,")
	              != NULL, "%s", csv);
	ck_assert_msg(strstr(csv, ",accept\n") != NULL, "%s", csv);
	free(csv);
	ck_assert(remove("cglab-clipping-1.csv") == 0 && remove("cglab-clipping-2.csv") == 0);
	ck_assert(chdir(cwd) == 0);

	Canvas d, e;
	App *a = lab_run("clipping", "key n", &d);
	App *b = lab_run("clipping", "", &e);
	ck_assert_int_lt(app_menu_find(a, "Step Sutherland-Hodgman"), 0);
	ck_assert_int_eq(memcmp(d.pixels, e.pixels, (size_t)d.width * d.height * 4), 0);
	canvas_free(&d);
	canvas_free(&e);
	app_free(a);
	app_free(b);
}
END_TEST

typedef struct {
	Canvas *m;
	const Plane *p;
	uint32_t bit;
} LabMark;

/* Marks a lab pixel at its device pixel. */
static void lab_mark(void *ctx, int x, int y, int64_t i)
{
	LabMark *k = ctx;
	(void)i;
	Point d = plane_to_device(k->p, x, y);
	k->m->pixels[(size_t)d.y * (size_t)k->m->stride + (size_t)d.x] |= k->bit;
}

/*
 * Compare's drift count is the number of pixels where the accumulating DDA
 * and the DDA disagree, as the core draws them, on a line where they do.
 */
START_TEST(compare_counts_drift)
{
	static const int lines[][4] = {{3, 5, 637, 440}, {10, 10, 300, 203}, {10, 10, 300, 215}};
	int tested = 0;
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
		const int *l = lines[i];
		/*
		 * Both walked in the lab's coordinates (y up), as the lab walks them
		 * (the accumulated sums depend on where the line starts).
		 */
		Plane pl = plane_make(LAB_W, LAB_H - THEME_STATUS_H);
		Point a = plane_to_lab(&pl, l[0], l[1]), b = plane_to_lab(&pl, l[2], l[3]);
		Canvas m;
		ck_assert(canvas_new(&m, LAB_W, LAB_H - THEME_STATUS_H));
		canvas_clear(&m, 0);
		Rect all = {-pl.ox, pl.oy - m.height + 1, m.width - pl.ox, pl.oy + 1};
		LabMark dda = {&m, &pl, 1}, acc = {&m, &pl, 2};
		line_dda_walk(all, a.x, a.y, b.x, b.y, lab_mark, &dda);
		line_dda_accumulating_walk(all, a.x, a.y, b.x, b.y, lab_mark, &acc);
		long differ = 0;
		for (int k = 0; k < m.width * m.height; k++)
			differ += m.pixels[k] == 1 || m.pixels[k] == 2;
		canvas_free(&m);
		if (differ == 0)
			continue;
		char script[128], st[256], want[32];
		snprintf(script, sizeof script, "click 1 %d %d\nclick 1 %d %d\nkey c", l[0], l[1], l[2], l[3]);
		status_after("lines", script, st, sizeof st);
		snprintf(want, sizeof want, " %ld drift", differ);
		ck_assert_msg(strstr(st, want) != NULL, "want%s: %s", want, st);
		tested++;
	}
	ck_assert_msg(tested > 0, "no test line drifts");
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_steps");
	TCase *t = tcase_create("lines");
	tcase_add_test(t, zoom_marks_bresenham_step);
	tcase_add_test(t, zoom_leaves_out_labels);
	tcase_add_test(t, last_step_is_whole_picture);
	tcase_add_test(t, stepping_keys);
	tcase_add_test(t, table_row_click);
	tcase_add_test(t, lab_keys_keep_meaning);
	tcase_add_test(t, compare_counts_drift);
	suite_add_tcase(s, t);
	t = tcase_create("circles");
	tcase_add_test(t, zoom_marks_midpoint_circle_step);
	tcase_add_test(t, circles_last_step_and_same_pixels);
	tcase_add_test(t, circles_zoom_leaves_out_text);
	suite_add_tcase(s, t);
	t = tcase_create("clipping");
	tcase_add_test(t, clipping_steps);
	suite_add_tcase(s, t);
	return s;
}
