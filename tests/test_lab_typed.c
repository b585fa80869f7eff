/*
 * Typed inputs: in every lab that takes points by clicks, the numbers the
 * manual gives, typed into the prompt, draw exactly the frame that the
 * clicks (or the drag) giving the same values draw; a bad answer says why
 * in the prompt and changes nothing.  Driven headless by event scripts.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ui/plane.h"
#include "ui/theme.h"
#include "labutil.h"

enum { SCRIPT_MAX = 8192 };

/* The lab canvas's height: the window less its status line. */
static int lab_h(void)
{
	return LAB_H - THEME_STATUS_H;
}

/* The window pixel of lab point (x, y) on a plane lab's canvas (lines, circles, transform). */
static Point at(int x, int y)
{
	Plane p = plane_make(LAB_W, lab_h());
	return plane_to_device(&p, x, y);
}

/* The window pixel of lab point (x, y) in the Clipping lab's world panel (5/8 of the width). */
static Point world_at(int x, int y)
{
	Plane p = plane_make(LAB_W * 5 / 8, lab_h());
	return plane_to_device(&p, x, y);
}

/* Appends to script the key lines that type text, then Return. */
static void type_text(char *script, const char *text)
{
	lab_type_text(script, SCRIPT_MAX, text);
}

/* Appends a formatted line to script. */
static void add(char *script, const char *fmt, int a, int b)
{
	size_t len = strlen(script);
	snprintf(script + len, SCRIPT_MAX - len, fmt, a, b);
}

/*
 * Replays both scripts in lab, each followed by the same pointer motion, and
 * asserts that the two frames are the same, naming the first pixel that
 * differs.  The frames are not allowed to be the empty lab's: the input
 * must have drawn something.
 */
static void same_frames(const char *lab, const char *typed, const char *clicked)
{
	char a[SCRIPT_MAX], b[SCRIPT_MAX];
	snprintf(a, sizeof a, "%smotion 5 5\n", typed);
	snprintf(b, sizeof b, "%smotion 5 5\n", clicked);
	Canvas ct, cc, c0;
	App *at_ = lab_run(lab, a, &ct), *ac = lab_run(lab, b, &cc), *a0 = lab_run(lab, "motion 5 5", &c0);
	size_t n = (size_t)LAB_W * LAB_H, i = 0;
	while (i < n && ct.pixels[i] == cc.pixels[i])
		i++;
	ck_assert_msg(i == n, "%s: typed and clicked frames differ first at (%zu, %zu): %06x, %06x",
	              lab, i % LAB_W, i / LAB_W, ct.pixels[i], cc.pixels[i]);
	ck_assert_msg(memcmp(ct.pixels, c0.pixels, n * sizeof *c0.pixels) != 0,
	              "%s: the typed input drew nothing", lab);
	App *apps[] = {at_, ac, a0};
	Canvas *frames[] = {&ct, &cc, &c0};
	lab_runs_free(apps, frames, 3);
}

/* Two clicks at lab points (x1, y1) and (x2, y2) of a plane lab. */
static void two_clicks(char *script, int x1, int y1, int x2, int y2)
{
	Point p = at(x1, y1), q = at(x2, y2);
	add(script, "click 1 %d %d\n", p.x, p.y);
	add(script, "click 1 %d %d\n", q.x, q.y);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Lines: x1 y1 x2 y2 typed (by key and from the menu) is the line of two clicks, in each algorithm. */
START_TEST(lines_typed_as_clicked)
{
	static const char *const algos[] = {"", "key d\n", "key a\n"};
	for (size_t k = 0; k < 3; k++) {
		char typed[SCRIPT_MAX], menu[SCRIPT_MAX], clicked[SCRIPT_MAX];
		snprintf(typed, sizeof typed, "%skey t\n", algos[k]);
		type_text(typed, "-150 -60 22 15");
		snprintf(menu, sizeof menu, "%smenu Type endpoints\n", algos[k]);
		type_text(menu, "-150 -60 22 15");
		snprintf(clicked, sizeof clicked, "%s", algos[k]);
		two_clicks(clicked, -150, -60, 22, 15);
		same_frames("lines", typed, clicked);
		same_frames("lines", menu, clicked);
	}
}
END_TEST

/* Circles: x y r typed is the object of a centre click and a click r to its right. */
START_TEST(circles_typed_as_clicked)
{
	static const char *const objects[] = {"", "key 2\nkey b\n", "key 3\nkey f\n"};
	for (size_t k = 0; k < 3; k++) {
		char typed[SCRIPT_MAX], clicked[SCRIPT_MAX];
		snprintf(typed, sizeof typed, "%skey t\n", objects[k]);
		type_text(typed, "30 -20 45");
		snprintf(clicked, sizeof clicked, "%s", objects[k]);
		two_clicks(clicked, 30, -20, 75, -20);
		same_frames("circles", typed, clicked);
	}
}
END_TEST

/* Fill: typed vertices are the clicked polygon, and a typed seed the clicked seed's fill. */
START_TEST(fill_typed_as_clicked)
{
	static const int v[][2] = {{100, 80}, {300, 60}, {260, 300}, {180, 200}, {90, 260}};
	char typed[SCRIPT_MAX] = "key Delete\nkey t\n", clicked[SCRIPT_MAX] = "key Delete\n";
	type_text(typed, "100 80 300 60 260 300 180 200 90 260");
	for (size_t i = 0; i < 5; i++)
		add(clicked, "click 1 %d %d\n", v[i][0], v[i][1]);
	add(clicked, "key Return\n", 0, 0);
	same_frames("fill", typed, clicked);
	/* Then a seed fill in each connectivity and the scan-line fill, seed typed or clicked. */
	static const char *const fills[] = {"key f\n", "key b\nkey 8\n", "key s\n"};
	for (size_t k = 0; k < 3; k++) {
		char t2[SCRIPT_MAX], c2[SCRIPT_MAX];
		snprintf(t2, sizeof t2, "%s%skey i\n", typed, fills[k]);
		type_text(t2, "200 150");
		snprintf(c2, sizeof c2, "%s%sclick 1 200 150\n", clicked, fills[k]);
		same_frames("fill", t2, c2);
	}
}
END_TEST

/* Clipping: a typed window is the dragged one; a typed line and polygon the clicked ones. */
START_TEST(clipping_typed_as_clicked)
{
	/* The same tool in both: the Window tool draws the window's corner grip. */
	char typed[SCRIPT_MAX] = "key Delete\nkey w\nkey W\n", dragged[SCRIPT_MAX] = "key Delete\nkey w\n";
	type_text(typed, "-160 -120 60 100");
	Point p = world_at(-160, 100), q = world_at(60, -120);
	add(dragged, "press 1 %d %d\n", p.x, p.y);
	add(dragged, "motion %d %d\n", q.x, q.y);
	add(dragged, "release 1 %d %d\n", q.x, q.y);
	same_frames("clipping", typed, dragged);

	char tl[SCRIPT_MAX], cl[SCRIPT_MAX];
	snprintf(tl, sizeof tl, "%skey l\nkey L\n", typed);
	type_text(tl, "-180 -140 120 110");
	snprintf(cl, sizeof cl, "%skey l\n", dragged);
	p = world_at(-180, -140), q = world_at(120, 110);
	add(cl, "click 1 %d %d\n", p.x, p.y);
	add(cl, "click 1 %d %d\n", q.x, q.y);
	same_frames("clipping", tl, cl);

	static const int v[][2] = {{-120, -80}, {40, -110}, {110, 30}, {-20, 0}, {-60, 100}};
	char tp[SCRIPT_MAX], cp[SCRIPT_MAX];
	snprintf(tp, sizeof tp, "%skey g\nkey G\n", typed);
	type_text(tp, "-120 -80 40 -110 110 30 -20 0 -60 100");
	snprintf(cp, sizeof cp, "%skey g\n", dragged);
	for (size_t i = 0; i < 5; i++) {
		p = world_at(v[i][0], v[i][1]);
		add(cp, "click 1 %d %d\n", p.x, p.y);
	}
	add(cp, "key Return\n", 0, 0);
	same_frames("clipping", tp, cp);

	/* A convex window (Cyrus-Beck's), typed or clicked, then a line clipped by it. */
	static const int w[][2] = {{-150, -60}, {20, -140}, {160, 0}, {60, 120}, {-120, 80}};
	char tk[SCRIPT_MAX] = "key Delete\nkey 3\nkey k\nkey K\n", ck[SCRIPT_MAX] = "key Delete\nkey 3\nkey k\n";
	type_text(tk, "-150 -60 20 -140 160 0 60 120 -120 80");
	for (size_t i = 0; i < 5; i++) {
		p = world_at(w[i][0], w[i][1]);
		add(ck, "click 1 %d %d\n", p.x, p.y);
	}
	add(ck, "key Return\n", 0, 0);
	same_frames("clipping", tk, ck);
	snprintf(tk + strlen(tk), sizeof tk - strlen(tk), "key l\nkey L\n");
	type_text(tk, "-180 -100 170 90");
	snprintf(ck + strlen(ck), sizeof ck - strlen(ck), "key l\nkey L\n");
	type_text(ck, "-180 -100 170 90");
	same_frames("clipping", tk, ck);
}
END_TEST

/* Transform: a pivot or fixed point typed after the numbers is the clicked one. */
START_TEST(transform_pivot_typed_as_clicked)
{
	char typed[SCRIPT_MAX] = "key p\n", clicked[SCRIPT_MAX] = "key p\n";
	type_text(typed, "90 20 30");
	type_text(clicked, "90");
	Point p = at(20, 30);
	add(clicked, "click 1 %d %d\n", p.x, p.y);
	same_frames("transform", typed, clicked);

	char ts[SCRIPT_MAX] = "key f\n", cs[SCRIPT_MAX] = "key f\n";
	type_text(ts, "1.5 0.5 -40 10");
	type_text(cs, "1.5 0.5");
	p = at(-40, 10);
	add(cs, "click 1 %d %d\n", p.x, p.y);
	same_frames("transform", ts, cs);
}
END_TEST

/*
 * Transform: a mirror line's two points typed are the two clicked, and so
 * are the clicks after Enter with nothing typed.
 */
START_TEST(transform_mirror_typed_as_clicked)
{
	char typed[SCRIPT_MAX] = "key l\n", clicked[SCRIPT_MAX] = "key l\n";
	type_text(typed, "-40 -30 50 60");
	two_clicks(clicked, -40, -30, 50, 60);
	same_frames("transform", typed, clicked);
	char entered[SCRIPT_MAX] = "key l\nkey Return\n";
	two_clicks(entered, -40, -30, 50, 60);
	same_frames("transform", typed, entered);
}
END_TEST

/*
 * A bad answer keeps the prompt open with the message drawn in its second
 * line, and after Escape the frame is the untouched lab's: nothing changed.
 */
static void refused(const char *lab, const char *before, const char *open, const char *text,
                    const char *message)
{
	char script[SCRIPT_MAX];
	snprintf(script, sizeof script, "%s%s", before, open);
	type_text(script, text);
	Canvas c;
	App *a = lab_run(lab, script, &c);
	int y0 = lab_h() - (2 * FONT_CELL_H + 12);
	ck_assert_msg(text_shown(&c, 8, y0 + 7 + FONT_CELL_H, message, THEME_ERROR),
	              "%s: '%s' is not answered '%s'", lab, text, message);
	canvas_free(&c);
	app_free(a);

	char escaped[SCRIPT_MAX + 64], untouched[SCRIPT_MAX + 64];
	snprintf(escaped, sizeof escaped, "%skey Escape\nmotion 5 5\n", script);
	snprintf(untouched, sizeof untouched, "%smotion 5 5\n", before);
	Canvas ce, cu;
	App *ae = lab_run(lab, escaped, &ce), *au = lab_run(lab, untouched, &cu);
	ck_assert_msg(memcmp(ce.pixels, cu.pixels, (size_t)LAB_W * LAB_H * sizeof *cu.pixels) == 0,
	              "%s: the refused '%s' changed the picture", lab, text);
	App *apps[] = {ae, au};
	Canvas *frames[] = {&ce, &cu};
	lab_runs_free(apps, frames, 2);
}

START_TEST(bad_answers_refused)
{
	refused("lines", "", "key t\n", "10 20 30", "expected 4 numbers, got 3");
	refused("lines", "", "key t\n", "1.5 0 10 10",
	        "x1 = 1.5: expected a whole number from -100000 to 100000");
	refused("lines", "", "key t\n", "0 0 10 abc", "'abc' is not a number");
	refused("circles", "", "key t\n", "0 0 -5", "r = -5: expected a whole number from 0 to 100000");
	refused("circles", "", "key t\n", "0 200000 5",
	        "y = 200000: expected a whole number from -100000 to 100000");
	refused("fill", "", "key i\n", "100 100", "choose a fill first: f, b or s");
	refused("fill", "key f\n", "key i\n", "100 900", "y = 900: expected a whole number from 0 to ");
	refused("fill", "", "key t\n", "0 0 10 10 5", "expected x y pairs for at least 3 vertices");
	refused("fill", "", "key t\n", "0 0 10 10 5 7.25", "y3 = 7.25: expected a whole number");
	refused("clipping", "", "key W\n", "10 10 11 40",
	        "a window needs xmax >= xmin + 2 and ymax >= ymin + 2");
	refused("clipping", "", "key W\n", "10 10 40", "expected 4 numbers, got 3");
	refused("clipping", "", "key L\n", "0 0 0.5 9", "x2 = 0.5: expected a whole number");
	refused("clipping", "", "key G\n", "0 0 10 10", "expected x y pairs for at least 3 vertices");
	refused("clipping", "", "key K\n", "0 0 100 0 50 20 100 100 0 100",
	        "not convex at vertex 3 (50, 20)");
	refused("clipping", "", "key K\n", "0 100 59 -81 -95 31 95 31 -59 -81", "not convex: the edges cross");
	refused("clipping", "", "key K\n", "0 0 10 10 20 20", "not a window: the vertices are on one line");
	refused("transform", "", "key p\n", "90 5", "expected 1 number, or 3 with the point px py; got 2");
	refused("transform", "", "key f\n", "2 2 1 1 1", "expected 2 numbers, or 4 with the point px py");
	refused("transform", "", "key l\n", "10 -20 30",
	        "expected x1 y1 x2 y2, or nothing to click the points; got 3 numbers");
	refused("transform", "", "key l\n", "7 -7 7 -7", "the two points must differ");
}
END_TEST

/* Undo takes back a typed input as one action: the frame is the one before it. */
START_TEST(typed_input_undone)
{
	char script[SCRIPT_MAX] = "";
	two_clicks(script, 0, 0, 100, 50);
	char typed[SCRIPT_MAX];
	snprintf(typed, sizeof typed, "%skey t\n", script);
	type_text(typed, "-10 -10 -120 40");
	snprintf(typed + strlen(typed), sizeof typed - strlen(typed), "key BackSpace\nmotion 5 5\n");
	snprintf(script + strlen(script), sizeof script - strlen(script), "motion 5 5\n");
	Canvas cu, cb;
	App *au = lab_run("lines", typed, &cu), *ab = lab_run("lines", script, &cb);
	ck_assert(memcmp(cu.pixels, cb.pixels, (size_t)LAB_W * LAB_H * sizeof *cb.pixels) == 0);
	App *apps[] = {au, ab};
	Canvas *frames[] = {&cu, &cb};
	lab_runs_free(apps, frames, 2);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_typed");
	TCase *t = tcase_create("typed");
	tcase_add_test(t, lines_typed_as_clicked);
	tcase_add_test(t, circles_typed_as_clicked);
	tcase_add_test(t, fill_typed_as_clicked);
	tcase_add_test(t, clipping_typed_as_clicked);
	tcase_add_test(t, transform_pivot_typed_as_clicked);
	tcase_add_test(t, transform_mirror_typed_as_clicked);
	tcase_add_test(t, bad_answers_refused);
	tcase_add_test(t, typed_input_undone);
	suite_add_tcase(s, t);
	return s;
}
