/* The Transformations lab and its prompt, driven headless by scripts. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ui/prompt.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "labutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Numbers separated by spaces or commas are accepted, in the expected count. */
START_TEST(prompt_accepts_numbers)
{
	double v[8];
	int n;
	char err[96];
	ck_assert(prompt_parse("45 30", 2, v, 8, &n, err, sizeof err));
	ck_assert(n == 2 && v[0] == 45 && v[1] == 30);
	ck_assert(prompt_parse(" -1.5, .25 ", 2, v, 8, &n, err, sizeof err));
	ck_assert(v[0] == -1.5 && v[1] == 0.25);
	ck_assert(prompt_parse("+90", 1, v, 8, &n, err, sizeof err));
	ck_assert(prompt_parse("0 0 10 0 5 8", 0, v, 8, &n, err, sizeof err));
	ck_assert_int_eq(n, 6);
}
END_TEST

/* Anything else is refused with a message saying what was wrong. */
START_TEST(prompt_rejects_the_rest)
{
	static const struct {
		const char *text;
		int want;
		const char *msg;
	} cases[] = {
		{"abc", 1, "'abc' is not a number"},
		{"12x 3", 2, "'12x' is not a number"},
		{"inf", 1, "'inf' is not a number"},
		{"nan", 1, "'nan' is not a number"},
		{"0x10", 1, "'0x10' is not a number"},
		{"1", 2, "expected 2 numbers, got 1"},
		{"1 2 3", 2, "expected 2 numbers, got 3"},
		{"", 1, "expected 1 number, got 0"},
		{"1e300", 1, "1e300 is out of range"},
		{"1 2 3 4 5", 0, "expected x y pairs for at least 3 vertices, got 5 numbers"},
		{"1 2 3 4", 0, "expected x y pairs for at least 3 vertices, got 4 numbers"},
		{"- 1", 1, "'-' is not a number"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		double v[8];
		int n;
		char err[96] = "";
		ck_assert_msg(!prompt_parse(cases[i].text, cases[i].want, v, 8, &n, err, sizeof err),
		              "'%s' accepted", cases[i].text);
		ck_assert_msg(strncmp(err, cases[i].msg, strlen(cases[i].msg)) == 0, "'%s': %s",
		              cases[i].text, err);
	}
}
END_TEST

/* Typing edits the text; Enter refuses bad input and keeps the prompt; Escape cancels. */
START_TEST(prompt_keys)
{
	Prompt p;
	prompt_open(&p, "Rotate by:", 1, 0);
	prompt_key(&p, 'x');
	ck_assert_int_eq(prompt_key(&p, KEY_RETURN), PROMPT_EDITING);
	ck_assert_str_eq(p.error, "'x' is not a number");
	prompt_key(&p, KEY_BACKSPACE);
	prompt_key(&p, '3');
	prompt_key(&p, '0');
	ck_assert_int_eq(prompt_key(&p, KEY_RETURN), PROMPT_ACCEPTED);
	ck_assert(p.values[0] == 30 && !p.active);
	prompt_open(&p, "Rotate by:", 1, 0);
	ck_assert_int_eq(prompt_key(&p, KEY_ESCAPE), PROMPT_CANCELLED);
}
END_TEST

/* The house's top-left corner device pixel for a lab point, origin (320, 232). */
static int at(const Canvas *c, int lx, int ly)
{
	return (int)c->pixels[(232 - ly) * LAB_W + 320 + lx];
}

/* Translating by (45, 30) moves the result; the original stays dimmed. */
START_TEST(translate_moves_result)
{
	Canvas c;
	/* The house spans lab x 40..160, y 10..140; its inside near (100, 40). */
	App *a = lab_run("transform", "key t\nkey 4\nkey 5\nkey space\nkey 3\nkey 0\nkey Return\n"
	                              "motion 0 470", &c);
	ck_assert_int_eq(at(&c, 100 + 45, 40 + 30), 0x3a5f8f); /* inside the moved house */
	ck_assert_int_eq(at(&c, 50, 20), 0x2a3540);            /* the original, uncovered part */
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "1 step") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* The matrix box goes to a corner the polygons leave free: at 640x480 the house's right side shows. */
START_TEST(matrix_box_leaves_the_house)
{
	Canvas c;
	App *a = lab_run("transform", "motion 0 470", &c);
	ck_assert_int_eq(at(&c, 130, 100), 0x3a5f8f); /* lab (130, 100), under the roof */
	ck_assert_int_eq(at(&c, 100, 40), 0x3a5f8f);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* Reflecting twice about the x axis gives back the original picture; undo too. */
START_TEST(reflect_twice_and_undo)
{
	Canvas none, twice, undone;
	App *a = lab_run("transform", "motion 0 470", &none);
	App *b = lab_run("transform", "key x\nkey x\nmotion 0 470", &twice);
	App *d = lab_run("transform", "key x\nkey u\nmotion 0 470", &undone);
	/*
	 * Compare all but the matrix box (which lists the steps): the house is
	 * back where it was, so the box keeps its corner, the bottom right at
	 * this size (it avoids the house); it grows upwards with the steps.
	 */
	for (int y = 30; y < LAB_H - THEME_STATUS_H; y++) {
		size_t row = (size_t)y * LAB_W, n = y < 300 ? LAB_W : LAB_W - 240;
		ck_assert_msg(memcmp(none.pixels + row, twice.pixels + row, n * 4) == 0, "row %d", y);
	}
	ck_assert_int_eq(memcmp(none.pixels, undone.pixels, (size_t)LAB_W * LAB_H * 4), 0);
	canvas_free(&none);
	canvas_free(&twice);
	canvas_free(&undone);
	app_free(a);
	app_free(b);
	app_free(d);
}
END_TEST

/* Rotating about a clicked pivot: 180 degrees about the house's centre maps it onto itself. */
START_TEST(rotate_about_picked_pivot)
{
	Canvas c;
	/* Pivot (100, 45) in lab units = device (420, 187); the body is symmetric about x = 100. */
	App *a = lab_run("transform", "key p\nkey 1\nkey 8\nkey 0\nkey Return\nclick 1 420 187\n"
	                              "motion 0 470", &c);
	/* The body's lower part (y 10..50) rotates onto y 40..80: (100, 60) is inside both. */
	ck_assert_int_eq(at(&c, 100, 60), 0x3a5f8f);
	ck_assert_int_eq(at(&c, 100, 0), 0x3a5f8f); /* the roof now points down below y = 10 */
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* A bad number in the prompt shows the message and applies nothing. */
START_TEST(bad_prompt_input)
{
	Canvas c, none;
	App *a = lab_run("transform", "key t\nkey x\nkey Return\nmotion 0 470", &c);
	App *b = lab_run("transform", "motion 0 470", &none);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "0 steps") && strstr(st, "type the numbers"), "%s", st);
	/* While the prompt is open, letters go to it, not to the menu accelerators. */
	ck_assert_int_eq(at(&c, 100, 40), at(&none, 100, 40));
	canvas_free(&c);
	canvas_free(&none);
	app_free(a);
	app_free(b);
}
END_TEST

/* Animation: half way through a step the object is part way; at the end it arrives. */
START_TEST(animated_step)
{
	Canvas half, done, quick;
	const char *step = "key t\nkey 2\nkey 0\nkey 0\nkey space\nkey 0\nkey Return\n";
	char s1[256], s2[256];
	snprintf(s1, sizeof s1, "key a\n%stick 400\nmotion 0 470", step);
	snprintf(s2, sizeof s2, "key a\n%stick 400\ntick 600\nmotion 0 470\nkey a", step);
	App *a = lab_run("transform", s1, &half);
	App *b = lab_run("transform", s2, &done);
	char s3[256];
	snprintf(s3, sizeof s3, "%smotion 0 470", step);
	App *d = lab_run("transform", s3, &quick);
	ck_assert(app_animating(a));
	ck_assert(!app_animating(b));
	ck_assert_int_eq(at(&half, 100 + 100, 40), 0x3a5f8f); /* moved 100 of 200 */
	ck_assert_int_ne(at(&half, 100 + 200, 40), 0x3a5f8f);
	ck_assert_int_eq(at(&done, 100 + 200, 40), 0x3a5f8f);
	/* The finished animation equals the unanimated step (below the title lines). */
	size_t off = (size_t)200 * LAB_W, len = (size_t)LAB_W * (LAB_H - 216) * 4;
	ck_assert_int_eq(memcmp(done.pixels + off, quick.pixels + off, len), 0);
	canvas_free(&half);
	canvas_free(&done);
	canvas_free(&quick);
	app_free(a);
	app_free(b);
	app_free(d);
}
END_TEST

/* Typed vertices replace the object. */
START_TEST(typed_vertices)
{
	Canvas c;
	App *a = lab_run("transform", "key v\nkey minus\nkey 5\nkey 0\nkey space\nkey minus\nkey 5\n"
	                              "key 0\nkey space\nkey 5\nkey 0\nkey space\nkey minus\nkey 5\n"
	                              "key 0\nkey space\nkey 0\nkey space\nkey 5\nkey 0\nkey Return\n"
	                              "motion 0 470", &c);
	ck_assert_int_eq(at(&c, 0, 0), 0x3a5f8f);
	ck_assert_int_ne(at(&c, 100, 40), 0x3a5f8f); /* the house is gone */
	canvas_free(&c);
	app_free(a);
}
END_TEST

static void status_of(const char *script, char *buf, size_t len)
{
	lab_status("transform", script, buf, len);
}

static bool drawing_checked(const char *script)
{
	Canvas c;
	App *a = lab_run("transform", script, &c);
	size_t n;
	const MenuEntry *m = app_menu(a, &n);
	int i = app_menu_find(a, "Draw a polygon");
	ck_assert(i >= 0);
	bool on = m[i].checked;
	canvas_free(&c);
	app_free(a);
	return on;
}

/*
 * One thing at a time: drawing a polygon closes an open prompt; starting
 * a step ends a polygon being drawn; Escape leaves a pick, so a later
 * click picks nothing.
 */
START_TEST(one_mode_at_a_time)
{
	char st[256];
	status_of("key t\nmenu Draw a polygon", st, sizeof st);
	ck_assert_msg(strstr(st, "click the vertices") != NULL, "%s", st);
	ck_assert(drawing_checked("key t\nmenu Draw a polygon"));
	status_of("key t\nmenu Draw a polygon\nkey x", st, sizeof st); /* x is a key again */
	ck_assert_msg(strstr(st, "1 step |") != NULL, "%s", st);
	status_of("key g\nclick 1 100 100\nclick 1 150 100\nkey x", st, sizeof st);
	ck_assert_msg(strstr(st, "1 step |") && strstr(st, "choose a step"), "%s", st);
	ck_assert(!drawing_checked("key g\nclick 1 100 100\nclick 1 150 100\nkey x"));
	status_of("key p\nkey 9\nkey 0\nkey Return\nkey Escape\nclick 1 420 132", st, sizeof st);
	ck_assert_msg(strstr(st, "0 steps |") && strstr(st, "choose a step"), "%s", st);
	status_of("key l\nclick 1 420 132\nkey v", st, sizeof st);
	ck_assert_msg(strstr(st, "type the numbers") != NULL, "%s", st);
}
END_TEST

/* Translate by (-300, 0), then rotate 90 degrees about the origin. */
static const char two_steps[] = "key t\nkey minus\nkey 3\nkey 0\nkey 0\nkey space\nkey 0\n"
                                "key Return\nkey r\nkey 9\nkey 0\nkey Return\nmotion 0 470\n";

/* The first difference of a and b left of x = 420 (the matrix box) below y = 30, or -1. */
static long first_difference(const Canvas *a, const Canvas *b)
{
	for (int y = 30; y < LAB_H - THEME_STATUS_H; y++)
		for (int x = 0; x < 420; x++)
			if (a->pixels[y * LAB_W + x] != b->pixels[y * LAB_W + x])
				return (long)y * LAB_W + x;
	return -1;
}

/*
 * One matrix a step: with one step done the picture is that of the
 * translation alone; a step back is exact; the last step is the whole
 * composite.
 */
START_TEST(steps_one_matrix_each)
{
	char script[1024], st[256];
	snprintf(script, sizeof script, "%skey Right", two_steps);
	status_of(script, st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 2") != NULL, "%s", st);
	Canvas one, only, back, last, whole;
	App *a = lab_run("transform", script, &one);
	App *b = lab_run("transform", "key t\nkey minus\nkey 3\nkey 0\nkey 0\nkey space\nkey 0\n"
	                              "key Return\nmotion 0 470", &only);
	snprintf(script, sizeof script, "%skey Right\nkey Right\nkey Left", two_steps);
	App *d = lab_run("transform", script, &back);
	snprintf(script, sizeof script, "%skey Right\nkey shift+End", two_steps);
	App *e = lab_run("transform", script, &last);
	App *w = lab_run("transform", two_steps, &whole);
	long bad = first_difference(&one, &only);
	ck_assert_msg(bad < 0, "step 1 differs from the translation at (%ld, %ld)", bad % LAB_W,
	              bad / LAB_W);
	ck_assert_int_eq(memcmp(one.pixels, back.pixels, sizeof *one.pixels * LAB_W * LAB_H), 0);
	bad = first_difference(&last, &whole);
	ck_assert_msg(bad < 0, "the last step differs at (%ld, %ld)", bad % LAB_W, bad / LAB_W);
	/* The rotated house (device x 180..310, y 372..) is there at the end and not at step 1. */
	ck_assert_int_eq(at(&whole, -75, -180), 0x3a5f8f);
	ck_assert_int_ne(at(&one, -75, -180), 0x3a5f8f);
	lab_runs_free((App *[]){a, b, d, e, w}, (Canvas *[]){&one, &only, &back, &last, &whole}, 5);
}
END_TEST

/*
 * The window's table is `cglab --trace transform` of the same steps and
 * vertices (the house), rotation about the clicked (100, 100) shown as
 * T(p) R T(-p).
 */
START_TEST(table_is_trace_output)
{
	static char window[16384], trace[16384];
	lab_table_csv("transform", "key t\nkey minus\nkey 3\nkey 0\nkey 0\nkey space\nkey 0\n"
	                           "key Return\nkey p\nkey 3\nkey 0\nkey Return\nclick 1 420 132",
	              window, sizeof window);
	trace_csv("transform translate -300 0 rotate-about 30 100 100 40 10 160 10 160 90 135 111 "
	          "135 135 120 135 120 123 100 140 40 90", trace, sizeof trace);
	ck_assert_str_eq(window, trace);
	ck_assert_msg(strstr(window, "T(100, 100) R(30) T(-100, -100)") != NULL, "%s", window);
	ck_assert_msg(strstr(window, "\ni,x,y,x',y'\n1,40,10,") != NULL, "%s", window);
}
END_TEST

/*
 * The magnifier follows the first vertex of step 1, (40, 10) moved to
 * (-260, 10), device (60, 222), and draws the polygon's real edges through
 * it; the table panel shows the vertex table below the steps'.
 */
START_TEST(zoom_edges_and_vertex_table)
{
	char script[1024], st[256];
	snprintf(script, sizeof script, "%skey z\nkey T\nkey Right", two_steps);
	Canvas c;
	App *a = lab_run("transform", script, &c);
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 12x at (60, 222)") != NULL, "%s", st);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	Zoom z;
	zoom_init(&z);
	zoom_toggle(&z, 60, 222);
	ZoomView v = zoom_view(&z, panel);
	PointF m = zoom_to_panel(&v, (PointF){60, 222});
	ck_assert_int_gt(count_color(&c, (Rect){(int)m.x - 1, (int)m.y - 1, (int)m.x + 2, (int)m.y + 2},
	                             THEME_IDEAL), 0);
	/* The bottom edge, to (180, 222): right of the vertex, along its row. */
	PointF e = zoom_to_panel(&v, (PointF){64, 222});
	ck_assert_int_gt(count_color(&c, (Rect){(int)e.x - 1, (int)e.y - 1, (int)e.x + 2, (int)e.y + 2},
	                             THEME_IDEAL), 0);
	Rect r = table_panel(LAB_W, LAB_H - THEME_STATUS_H);
	int below = r.y0 + table_height(2) + 4 + 4;
	ck_assert(text_shown(&c, r.x0 + 4, below, "Vertices, before and after all 2 steps", THEME_TEXT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_transform");
	TCase *t = tcase_create("prompt");
	tcase_add_test(t, prompt_accepts_numbers);
	tcase_add_test(t, prompt_rejects_the_rest);
	tcase_add_test(t, prompt_keys);
	suite_add_tcase(s, t);
	t = tcase_create("transform");
	tcase_add_test(t, translate_moves_result);
	tcase_add_test(t, reflect_twice_and_undo);
	tcase_add_test(t, matrix_box_leaves_the_house);
	tcase_add_test(t, rotate_about_picked_pivot);
	tcase_add_test(t, bad_prompt_input);
	tcase_add_test(t, animated_step);
	tcase_add_test(t, typed_vertices);
	tcase_add_test(t, one_mode_at_a_time);
	tcase_add_test(t, steps_one_matrix_each);
	tcase_add_test(t, table_is_trace_output);
	tcase_add_test(t, zoom_edges_and_vertex_table);
	suite_add_tcase(s, t);
	return s;
}
