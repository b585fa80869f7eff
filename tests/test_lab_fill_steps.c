/*
 * Stepping the Fill lab's last fill: the magnifier's marks at a known step,
 * exact steps back and forth, the last step as the finished picture, and
 * the window's table as `cglab --trace` prints it.
 */

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "cglab/ppm.h"
#include "headless/trace.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "labutil.h"

enum { RED = 0xe6194b, PICTURE_H = LAB_H - THEME_STATUS_H };

static const char square[] =
	"key Delete\nclick 1 100 100\nclick 1 300 100\nclick 1 300 300\nclick 1 100 300\nkey Return\n";

/* Replays the square, then rest, and draws the frame into c. */
static App *on_square(const char *rest, Canvas *c)
{
	char script[512];
	snprintf(script, sizeof script, "%s%s", square, rest);
	return lab_run("fill", script, c);
}

static uint32_t at(const Canvas *c, int x, int y)
{
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

/* Asserts that the status line after a's script shows text, or (shown false) does not. */
static void status_shows(App *a, const char *text, bool shown)
{
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg((strstr(st, text) != NULL) == shown, "%s'%s' in: %s", shown ? "no " : "",
	              text, st);
}

/* The magnifier at 12x centred on canvas pixel (cx, cy): where a cell's square starts. */
typedef struct {
	Rect panel;
	int f, left, top;
} Cells;

static Cells cells_at(int cx, int cy)
{
	Rect p = zoom_panel(LAB_W, PICTURE_H);
	int f = ZOOM_DEFAULT;
	return (Cells){p, f, cx - (p.x1 - p.x0) / f / 2, cy - (p.y1 - p.y0) / f / 2};
}

static int cell_x(const Cells *k, int x) { return k->panel.x0 + (x - k->left) * k->f; }
static int cell_y(const Cells *k, int y) { return k->panel.y0 + (y - k->top) * k->f; }

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * The teaching flood fill of the square from (200, 200) sets (200, 200) at
 * step 0 and its right neighbour (201, 200) at step 1, on top of it on the
 * stack.  After two steps the magnifier, following (201, 200), shows that
 * pixel as chosen (a filled orange square inset f / 4), the frame under it
 * as a thick yellow hollow square over its red pixel, and (202, 200) not
 * yet filled.
 */
START_TEST(zoom_marks_seed_step)
{
	Canvas c;
	App *a = on_square("key a\nkey f\nclick 1 200 200\nkey z\nkey Right\nkey Right", &c);
	status_shows(a, "step 2 of 39601", true);
	status_shows(a, "zoom 12x at (201, 200)", true);
	Cells k = cells_at(201, 200);
	int f = k.f;
	ck_assert_uint_eq(at(&c, cell_x(&k, 201) + f / 4, cell_y(&k, 200) + f / 4), THEME_CHOSEN);
	ck_assert_uint_eq(at(&c, cell_x(&k, 201) + f / 2, cell_y(&k, 200) + f / 2), THEME_CHOSEN);
	ck_assert_uint_eq(at(&c, cell_x(&k, 201), cell_y(&k, 200)), RED); /* the square's corner */
	ck_assert_uint_eq(at(&c, cell_x(&k, 200), cell_y(&k, 200)), THEME_CURRENT);
	ck_assert_uint_eq(at(&c, cell_x(&k, 200) + 1, cell_y(&k, 200) + f / 2), THEME_CURRENT);
	ck_assert_uint_eq(at(&c, cell_x(&k, 200) + f / 2, cell_y(&k, 200) + f / 2), RED);
	ck_assert_uint_eq(at(&c, cell_x(&k, 202) + f / 2, cell_y(&k, 200) + f / 2), THEME_BG);
	ck_assert_uint_eq(at(&c, cell_x(&k, 199) + f / 2, cell_y(&k, 200) + f / 2), THEME_BG);
	ck_assert_uint_eq(at(&c, cell_x(&k, 201) + f / 2, cell_y(&k, 201) + f / 2), THEME_BG);
	/* The grid between the cells. */
	ck_assert_uint_eq(at(&c, cell_x(&k, 202) - 1, cell_y(&k, 200) + 2), THEME_ZOOM_GRID);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The fast flood fill's steps: push the seed's segment, pop it, fill the
 * run 101..299 of row 200.  After three steps row 200 is red and marked
 * chosen across the magnifier, row 199 is not filled, and the square's real
 * edges are drawn over the grid (x = 100 is in view from (101, 200)).
 */
START_TEST(zoom_marks_span_step)
{
	Canvas c;
	App *a = on_square("key f\nclick 1 200 200\nkey z\nkey Right\nkey Right\n"
	                   "key Right", &c);
	status_shows(a, "step 3 of ", true);
	status_shows(a, "zoom 12x at (101, 200)", true);
	Cells k = cells_at(101, 200);
	int f = k.f;
	for (int x = 101; x < 106; x++) {
		ck_assert_uint_eq(at(&c, cell_x(&k, x) + f / 2, cell_y(&k, 200) + f / 2), THEME_CHOSEN);
		ck_assert_uint_eq(at(&c, cell_x(&k, x), cell_y(&k, 200)), RED);
		ck_assert_uint_eq(at(&c, cell_x(&k, x) + f / 2, cell_y(&k, 199) + f / 2), THEME_BG);
	}
	/* The outline pixel x = 100 keeps its colour; the ideal edge runs through its middle. */
	ck_assert_uint_eq(at(&c, cell_x(&k, 100) + 1, cell_y(&k, 199) + 1), THEME_TEXT);
	ck_assert_uint_eq(at(&c, cell_x(&k, 100) + f / 2, cell_y(&k, 198) + 2), THEME_IDEAL);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The neighbour order chooses the pixels drawn at a step, worked by hand.
 * The animated flood fill of the square (interior 101..299 both ways) from
 * (200, 200) goes right in both orders: steps 0..99 set row 200 from x =
 * 200 to 299, where right is the outline; down comes before up in both, so
 * step 100 sets (299, 201).  There right is the outline again, and the
 * orders part: FloodFill4 (n) tries left next and sets (298, 201) at step
 * 101, boundaryFill4 (N) tries down and sets (299, 202).  After 102 steps
 * the picture shows exactly one of the two, and the caption names the
 * boundaryFill order.
 */
START_TEST(order_chooses_the_drawn_pixels)
{
	for (int boundary_order = 0; boundary_order < 2; boundary_order++) {
		char script[4096];
		int len = snprintf(script, sizeof script, "%skey a\nkey f\n%sclick 1 200 200\n", square,
		                   boundary_order ? "key N\n" : "");
		for (int k = 0; k < 102; k++)
			len += snprintf(script + len, sizeof script - (size_t)len, "key Right\n");
		snprintf(script + len, sizeof script - (size_t)len, "motion 0 470");
		Canvas c;
		App *a = lab_run("fill", script, &c);
		status_shows(a, "step 102 of 39601", true);
		ck_assert_uint_eq(at(&c, 299, 200), RED);
		ck_assert_uint_eq(at(&c, 299, 201), RED);
		ck_assert_uint_eq(at(&c, 298, 201), boundary_order ? THEME_BG : RED);
		ck_assert_uint_eq(at(&c, 299, 202), boundary_order ? RED : THEME_BG);
		ck_assert_uint_eq(at(&c, 297, 201), THEME_BG);
		ck_assert(text_shown(&c, THEME_CAPTION_X + 18, THEME_CAPTION_Y,
		                     boundary_order ? "flood fill, 4-connected, boundaryFill order, red"
		                                    : "flood fill, 4-connected, red",
		                     THEME_ACCENT));
		canvas_free(&c);
		app_free(a);
	}
	/* Not animated, the span fill runs, which has no order: the caption names none. */
	char script[1024];
	snprintf(script, sizeof script, "%skey f\nkey N\nclick 1 200 200\nmotion 0 470", square);
	Canvas c;
	App *a = lab_run("fill", script, &c);
	ck_assert_uint_eq(at(&c, 299, 202), RED);
	ck_assert(text_shown(&c, THEME_CAPTION_X + 18, THEME_CAPTION_Y, "flood fill, 4-connected, red",
	                     THEME_ACCENT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* The picture of the lab (the window minus the status line). */
static Canvas picture_after(const char *script, App **app)
{
	Canvas c;
	*app = lab_run("fill", script, &c);
	return c;
}

static bool same_picture(const Canvas *a, const Canvas *b)
{
	return memcmp(a->pixels, b->pixels, (size_t)LAB_W * PICTURE_H * sizeof *a->pixels) == 0;
}

/* Presses key (keys.h) in a's window and draws the window again into c. */
static void press_and_draw(App *a, unsigned key, unsigned mods, Canvas *c)
{
	app_event(a, &(Event){.type = EV_KEY, .key = key, .mods = mods});
	app_draw(a, c);
}

/*
 * For each kind of run (teaching seed fill, span fill, scan-line fill of
 * the house with its holes, under both rules): stepping back from step 5
 * to step 2, picture drawn at each step, is the picture of a fresh run
 * stepped to 2; stepping on to the last step is the finished picture.
 */
START_TEST(steps_are_exact)
{
	const char *const runs[] = {
		"key H\nkey a\nkey b\nkey 4\nclick 1 320 150\ntick 60000",
		"key H\nkey a\nkey N\nkey f\nkey 8\nclick 1 320 150\ntick 60000",
		"key H\nkey f\nkey 8\nkey o\nclick 1 320 150",
		"key H\nkey s\nclick 1 320 150",
		"key H\nkey s\nkey w\nclick 1 320 150",
	};
	for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
		char s1[512], s2[512];
		snprintf(s1, sizeof s1, "%s\nmotion 0 470", runs[i]);
		snprintf(s2, sizeof s2, "%s\nmotion 0 470\nkey Right\nkey Right", runs[i]);
		App *a, *b;
		Canvas whole = picture_after(s1, &a), two = picture_after(s2, &b), stepped;
		ck_assert(canvas_new(&stepped, LAB_W, LAB_H));
		app_draw(a, &stepped);
		for (int k = 1; k <= 5; k++)
			press_and_draw(a, KEY_RIGHT, 0, &stepped);
		for (int k = 4; k >= 2; k--)
			press_and_draw(a, KEY_LEFT, 0, &stepped);
		ck_assert_msg(same_picture(&two, &stepped), "%s: stepping back differs", runs[i]);
		ck_assert_msg(!same_picture(&two, &whole), "%s: step 2 is the whole fill", runs[i]);
		press_and_draw(a, KEY_END, MOD_SHIFT, &stepped);
		ck_assert_msg(same_picture(&whole, &stepped), "%s: the last step differs", runs[i]);
		Canvas *cs[] = {&whole, &two, &stepped};
		for (int j = 0; j < 3; j++)
			canvas_free(cs[j]);
		app_free(a);
		app_free(b);
	}
}
END_TEST

/* Asserts that the files at paths a and b hold the same bytes, more than min of them. */
static void same_files(const char *a, const char *b, long min)
{
	FILE *f = fopen(a, "rb"), *g = fopen(b, "rb");
	ck_assert_msg(f && g, "%s or %s is missing", a, b);
	long n = 0;
	int x, y;
	while ((x = getc(f)) == (y = getc(g)) && x != EOF)
		n++;
	fclose(f);
	fclose(g);
	ck_assert_msg(x == EOF && y == EOF, "%s and %s differ at byte %ld", a, b, n);
	ck_assert_int_gt(n, min);
}

/*
 * The window's table, exported with Ctrl+E, is the table `cglab --trace`
 * prints as CSV for the same fill of the picture the lab showed before it:
 * the teaching fill, the span fill and the scan-line fill.
 */
START_TEST(table_is_trace)
{
	char cwd[4096];
	const char *tmp = getenv("TMPDIR");
	ck_assert(tmp && getcwd(cwd, sizeof cwd) && chdir(tmp) == 0);
	static const struct {
		bool on_square;
		const char *setup, *seed;
		const char *argv[16];
	} cases[] = {
		{true, "key a\nkey f\n", "click 1 200 200\n",
		 {"flood-fill", "before.ppm", "200", "200", "4", "e6194b", "--format", "csv", "-o",
		  "trace.csv"}},
		{true, "key a\nkey N\nkey b\nkey 8\n", "click 1 200 200\n",
		 {"boundary-fill", "manual-boundary", "before.ppm", "200", "200", "e8eef2", "8", "e6194b",
		  "--format", "csv", "-o", "trace.csv"}},
		{true, "key a\nkey N\nkey n\nkey f\nkey 8\n", "click 1 200 200\n",
		 {"flood-fill", "manual-flood", "before.ppm", "200", "200", "8", "e6194b", "--format",
		  "csv", "-o", "trace.csv"}},
		{false, "key H\nkey b\nkey 8\nkey o\n", "click 1 320 150\n",
		 {"span-boundary-fill", "before.ppm", "320", "150", "e8eef2", "8", "e6194b", "--format",
		  "csv", "-o", "trace.csv"}},
		{false, "key Delete\nclick 1 50 60\nclick 1 400 90\nclick 1 250 400\nclick 1 120 300\nkey Return\n"
		 "key s\n", "click 1 200 200\n",
		 {"scanline", "50", "60", "400", "90", "250", "400", "120", "300", "--format", "csv", "-o",
		  "trace.csv"}},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char script[512];
		const char *start = cases[i].on_square ? square : "";
		snprintf(script, sizeof script, "%s%smotion 0 470", start, cases[i].setup);
		Canvas before;
		App *a = lab_run("fill", script, &before);
		ck_assert(ppm_save("before.ppm", &before) == PPM_OK);
		snprintf(script, sizeof script, "%s%s%skey ctrl+e\nmotion 0 470", start, cases[i].setup,
		         cases[i].seed);
		Canvas after;
		App *b = lab_run("fill", script, &after);
		int argc = 0;
		while (cases[i].argv[argc])
			argc++;
		ck_assert_int_eq(trace_run(argc, (char **)cases[i].argv), 0);
		same_files("cglab-fill-1.csv", "trace.csv", 200);
		ck_assert(remove("cglab-fill-1.csv") == 0 && remove("trace.csv") == 0 &&
		          remove("before.ppm") == 0);
		canvas_free(&before);
		canvas_free(&after);
		app_free(a);
		app_free(b);
	}
	ck_assert(chdir(cwd) == 0);
}
END_TEST

/*
 * The animation's keys keep their meaning while the stepper has its own:
 * + doubles the animation's speed, space pauses it, . steps it by one pixel,
 * and Right steps the last fill.
 */
START_TEST(animation_keys_keep_meaning)
{
	Canvas c;
	App *a = on_square("key a\nkey f\nclick 1 200 200\nkey plus\nkey space\n"
	                   "key period\nkey period\nkey Right\nmotion 0 470", &c);
	status_shows(a, "pixel 2 of 39601", true);
	status_shows(a, "step 1 of 39601", true);
	ck_assert(text_shown(&c, THEME_CAPTION_X + 18, THEME_CAPTION_Y,
	                     "flood fill, 4-connected, red, animated x2, paused", THEME_ACCENT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * A polygon reaching two billion lines off the canvas steps only the lines
 * that can be drawn: the run is no longer than the canvas is high, its last
 * step is the finished fill, and the table lists the same lines.
 */
START_TEST(huge_polygon_steps_the_canvas_lines)
{
	Canvas c;
	App *a = lab_run("fill",
	                 "key Delete\nclick 1 -1000000000 -1000000000\nclick 1 1000000000 -1000000000\n"
	                 "click 1 0 1000000000\nkey Return\nkey s\nclick 1 320 240\nkey Right\n"
	                 "key shift+End\nkey T\n",
	                 &c);
	char want[64];
	snprintf(want, sizeof want, "step %d of %d", PICTURE_H, PICTURE_H);
	status_shows(a, want, true);
	ck_assert_uint_eq(at(&c, 320, 240), RED);
	ck_assert_uint_eq(at(&c, 5, PICTURE_H - 1), RED);
	canvas_free(&c);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_fill_steps");
	TCase *t = tcase_create("steps");
	tcase_add_test(t, zoom_marks_seed_step);
	tcase_add_test(t, zoom_marks_span_step);
	tcase_add_test(t, steps_are_exact);
	tcase_add_test(t, order_chooses_the_drawn_pixels);
	tcase_add_test(t, table_is_trace);
	tcase_add_test(t, animation_keys_keep_meaning);
	tcase_add_test(t, huge_polygon_steps_the_canvas_lines);
	suite_add_tcase(s, t);
	return s;
}
