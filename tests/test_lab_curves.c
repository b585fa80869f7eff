/* The Curves lab, driven headless by scripts. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "labutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Three clicks make a quadratic through the first and last points, near its closed form. */
START_TEST(clicked_quadratic)
{
	Canvas c;
	App *a = lab_run("curves", "click 1 100 400\nclick 1 320 60\nclick 1 540 400\nkey c\n"
	                           "motion 5 5", &c);
	/* The apex: t = 1/2 of (100,400) (320,60) (540,400) is (320, 230). */
	bool found = false;
	for (int dy = -1; dy <= 1; dy++)
		found |= c.pixels[(230 + dy) * LAB_W + 320] == THEME_ACCENT;
	ck_assert(found);
	ck_assert_uint_eq(c.pixels[400 * LAB_W + 100], THEME_PREVIEW); /* a control point */
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* Dragging a control point moves it and the curve with it. */
START_TEST(drag_moves_point)
{
	Canvas c;
	App *a = lab_run("curves", "click 1 100 400\nclick 1 320 60\nclick 1 540 400\n"
	                           "press 1 320 60\nmotion 320 200\nrelease 1 320 200\nmotion 5 5", &c);
	ck_assert_uint_eq(c.pixels[200 * LAB_W + 320], THEME_PREVIEW);
	ck_assert_uint_ne(c.pixels[60 * LAB_W + 320], THEME_PREVIEW);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "3 points") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * BackSpace deletes the last point; the methods (de Casteljau and
 * Bernstein) agree closely, as the status says: "3 points" and a gap
 * below 1e-9 px (they differ only by rounding).
 */
START_TEST(delete_and_methods)
{
	Canvas c;
	App *a = lab_run("curves", "click 1 100 400\nclick 1 200 60\nclick 1 300 400\nclick 1 400 60\n"
	                           "key BackSpace\nkey m\nmotion 5 5", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "| Bezier, 3 points |") != NULL, "%s", st);
	const char *gap = strstr(st, "methods differ by ");
	ck_assert_msg(gap != NULL, "%s", st);
	char *end;
	double px = strtod(gap + strlen("methods differ by "), &end);
	ck_assert_msg(strcmp(end, " px") == 0 && px >= 0 && px < 1e-9, "%s", st);
	/* The title names the method the m key chose and the degree left. */
	ck_assert(text_shown(&c, 10, 8, "Bezier of degree 2", THEME_ACCENT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The Koch depth stops at its limit with a message: from depth 3, five Ups
 * reach KOCH_MAX_DEPTH (8) and the sixth says so under the title, which
 * still shows depth 8.
 */
START_TEST(koch_depth_limit)
{
	Canvas c, before;
	App *b = lab_run("curves", "key k\nkey Up\nkey Up\nkey Up\nkey Up\nkey Up\nmotion 5 5", &before);
	App *a = lab_run("curves", "key k\nkey Up\nkey Up\nkey Up\nkey Up\nkey Up\nkey Up\nmotion 5 5",
	                 &c);
	char msg[96];
	snprintf(msg, sizeof msg, "depth %d is the limit (4^%d segments a side)", KOCH_MAX_DEPTH,
	         KOCH_MAX_DEPTH);
	ck_assert(text_shown(&c, 10, 8 + FONT_CELL_H, msg, 0xff7777));
	ck_assert_int_eq(count_color(&before, (Rect){0, 8 + FONT_CELL_H, LAB_W, 8 + 2 * FONT_CELL_H},
	                             0xff7777), 0);
	/* The picture (below the captions) did not change: the depth stayed at 8. */
	size_t off = (size_t)30 * LAB_W, len = (size_t)LAB_W * (LAB_H - 46) * 4;
	ck_assert_int_eq(memcmp(before.pixels + off, c.pixels + off, len), 0);
	char title[64];
	snprintf(title, sizeof title, "Koch snowflake, depth %d:", KOCH_MAX_DEPTH);
	ck_assert(text_shown(&c, 10, 8, title, THEME_ACCENT));
	canvas_free(&c);
	canvas_free(&before);
	app_free(a);
	app_free(b);
}
END_TEST

/* A terrain is the same for the same seed and changes with a new one. */
START_TEST(terrain_seed)
{
	Canvas a1, a2, b;
	App *x = lab_run("curves", "key t\nmotion 5 5", &a1);
	App *y = lab_run("curves", "key t\nmotion 5 5", &a2);
	App *z = lab_run("curves", "key t\nkey n\nmotion 5 5", &b);
	size_t off = (size_t)30 * LAB_W, len = (size_t)LAB_W * (LAB_H - 46) * 4;
	ck_assert_int_eq(memcmp(a1.pixels + off, a2.pixels + off, len), 0);
	ck_assert_int_ne(memcmp(a1.pixels + off, b.pixels + off, len), 0);
	Canvas f;
	App *w = lab_run("curves", "key f\nmotion 5 5", &f);
	char st[256];
	app_status(w, st, sizeof st);
	ck_assert_msg(strncmp(st, "Curves and fractals | fern", 26) == 0, "%s", st);
	canvas_free(&f);
	app_free(w);
	canvas_free(&a1);
	canvas_free(&a2);
	canvas_free(&b);
	app_free(x);
	app_free(y);
	app_free(z);
}
END_TEST

/* The demo's quarters: the Bezier top left, the Koch figure top right, labels at (8, 6) in each. */
enum { DEMO_W = LAB_W / 2, DEMO_H = (LAB_H - THEME_STATUS_H) / 2 };

/* The demo's cubic, as the lab places it in its quarter. */
static void demo_cubic(PointF p[4])
{
	p[0] = (PointF){DEMO_W * 0.1, DEMO_H * 0.85};
	p[1] = (PointF){DEMO_W * 0.25, DEMO_H * 0.15};
	p[2] = (PointF){DEMO_W * 0.75, DEMO_H * 0.2};
	p[3] = (PointF){DEMO_W * 0.9, DEMO_H * 0.8};
}

/* Changing t, the method, the construction, the depth or the shape: the demo's labels follow. */
START_TEST(demo_labels_follow)
{
	static const struct {
		const char *script, *bezier, *koch;
	} cases[] = {
		{"", "Bezier: de Casteljau, construction at t = 0.50", "Koch snowflake, depth 3: 192 segments"},
		{"key bracketright", "Bezier: de Casteljau, construction at t = 0.55", NULL},
		{"key bracketleft\nkey bracketleft", "Bezier: de Casteljau, construction at t = 0.40", NULL},
		{"key m", "Bezier: Bernstein, construction at t = 0.50", NULL},
		{"key c", "Bezier: de Casteljau", NULL},
		{"key Up", NULL, "Koch snowflake, depth 4: 768 segments"},
		{"key Down\nkey Down", NULL, "Koch snowflake, depth 1: 12 segments"},
		{"key 1", NULL, "Koch curve, depth 3: 64 segments"},
		{"key 3\nkey Up", NULL, "Koch anti-snowflake, depth 4: 768 segments"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		Canvas c;
		App *a = lab_run("curves", cases[i].script, &c);
		if (cases[i].bezier)
			ck_assert_msg(text_shown(&c, 8, 6, cases[i].bezier, THEME_DIM), "%s", cases[i].script);
		if (cases[i].koch)
			ck_assert_msg(text_shown(&c, DEMO_W + 8, 6, cases[i].koch, THEME_DIM), "%s",
			              cases[i].script);
		canvas_free(&c);
		app_free(a);
	}
}
END_TEST

/* Whether colour is within one pixel of (x, y). */
static bool near_colour(const Canvas *c, double x, double y, uint32_t colour)
{
	int px = (int)floor(x + 0.5), py = (int)floor(y + 0.5);
	for (int dy = -1; dy <= 1; dy++)
		for (int dx = -1; dx <= 1; dx++)
			if (canvas_get(c, px + dx, py + dy, ~colour) == colour)
				return true;
	return false;
}

/*
 * The demo's construction at t = 1/2: level 1 (three points) is drawn in
 * the first construction colour and level 2 (two points) in the second,
 * along their whole length; the colours differ from each other and from
 * the curve's, which is drawn too.
 */
START_TEST(casteljau_levels_coloured)
{
	for (size_t i = 0; i < THEME_CASTELJAU_LEN; i++) {
		ck_assert_uint_ne(theme_casteljau[i], THEME_ACCENT);
		ck_assert_uint_ne(theme_casteljau[i], THEME_PREVIEW);
		ck_assert_uint_ne(theme_casteljau[i], THEME_IDEAL);
		ck_assert_uint_ne(theme_casteljau[i], THEME_WHITE);
		for (size_t j = 0; j < i; j++)
			ck_assert_uint_ne(theme_casteljau[i], theme_casteljau[j]);
	}
	Canvas c;
	App *a = lab_run("curves", "", &c);
	PointF ctrl[4], lv[10];
	demo_cubic(ctrl);
	bezier_levels(ctrl, 4, 0.5, lv);
	/* Level 1 is lv[4..6], level 2 lv[7..8]. */
	const struct {
		int from, to;
		uint32_t colour;
	} segs[] = {{4, 5, theme_casteljau[0]}, {5, 6, theme_casteljau[0]}, {7, 8, theme_casteljau[1]}};
	for (size_t i = 0; i < 3; i++)
		for (int k = 1; k < 10; k++) {
			PointF a0 = lv[segs[i].from], b0 = lv[segs[i].to];
			double f = k / 10.0, x = a0.x + f * (b0.x - a0.x), y = a0.y + f * (b0.y - a0.y);
			if (fabs(x - lv[9].x) < 5 && fabs(y - lv[9].y) < 5)
				continue; /* under the square of the curve point */
			ck_assert_msg(near_colour(&c, x, y, segs[i].colour), "level segment %zu at %d/10", i, k);
		}
	Rect quarter = {0, 0, DEMO_W, DEMO_H};
	ck_assert_int_gt(count_color(&c, quarter, THEME_ACCENT), 200);
	ck_assert_int_eq(count_color(&c, quarter, theme_casteljau[2]), 0);
	canvas_free(&c);
	app_free(a);
}
END_TEST

static void status_of(const char *script, char *buf, size_t len)
{
	lab_status("curves", script, buf, len);
}

/* The first difference of a and b in rows y0.. (or -1), in pixels. */
static long first_difference(const Canvas *a, const Canvas *b, int y0)
{
	for (long p = (long)y0 * LAB_W; p < (long)LAB_W * (LAB_H - THEME_STATUS_H); p++)
		if (a->pixels[p] != b->pixels[p])
			return p;
	return -1;
}

/*
 * Stepping the demo's cubic: 4 steps (levels 0..3).  With two done, level 1
 * is drawn and level 2 not, and the label says so; a step back from three
 * is exactly two; the last step is the whole picture (below the label).
 */
START_TEST(bezier_steps)
{
	char st[256];
	status_of("key Right", st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 4") != NULL, "%s", st);
	Canvas two, back, last, whole;
	App *a = lab_run("curves", "key Right\nkey Right", &two);
	App *b = lab_run("curves", "key Right\nkey Right\nkey Right\nkey Left", &back);
	App *d = lab_run("curves", "key Right\nkey shift+End", &last);
	App *w = lab_run("curves", "", &whole);
	Rect quarter = {0, 20, DEMO_W, DEMO_H};
	ck_assert_int_gt(count_color(&two, quarter, theme_casteljau[0]), 50);
	ck_assert_int_eq(count_color(&two, quarter, theme_casteljau[1]), 0);
	ck_assert_int_eq(count_color(&two, quarter, THEME_WHITE), 0);
	ck_assert(text_shown(&two, 8, 6, "Bezier: de Casteljau, t = 0.50: level 1 of 0..3", THEME_DIM));
	long bad = first_difference(&two, &back, 0);
	ck_assert_msg(bad < 0, "a step back differs at (%ld, %ld)", bad % LAB_W, bad / LAB_W);
	bad = first_difference(&last, &whole, 20);
	ck_assert_msg(bad < 0, "the last step differs at (%ld, %ld)", bad % LAB_W, bad / LAB_W);
	ck_assert_int_gt(count_color(&last, quarter, THEME_WHITE), 0);
	canvas_free(&two);
	canvas_free(&back);
	canvas_free(&last);
	canvas_free(&whole);
	app_free(a);
	app_free(b);
	app_free(d);
	app_free(w);
}
END_TEST

/* Koch: one depth a step (depth 3: 4 steps); the title names the depth drawn. */
START_TEST(koch_steps)
{
	char st[256];
	status_of("key k\nkey Right", st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 4") != NULL, "%s", st);
	Canvas one, two, back, last, whole;
	App *a = lab_run("curves", "key k\nkey Right", &one);
	App *b = lab_run("curves", "key k\nkey Right\nkey Right", &two);
	App *d = lab_run("curves", "key k\nkey Right\nkey Right\nkey Right\nkey Left", &back);
	App *e = lab_run("curves", "key k\nkey Right\nkey shift+End", &last);
	App *w = lab_run("curves", "key k", &whole);
	ck_assert(text_shown(&one, 10, 8, "Koch snowflake, depth 0: 3 segments", THEME_ACCENT));
	ck_assert(text_shown(&two, 10, 8, "Koch snowflake, depth 1: 12 segments", THEME_ACCENT));
	long bad = first_difference(&two, &back, 0);
	ck_assert_msg(bad < 0, "a step back differs at (%ld, %ld)", bad % LAB_W, bad / LAB_W);
	bad = first_difference(&last, &whole, 0);
	ck_assert_msg(bad < 0, "the last step differs at (%ld, %ld)", bad % LAB_W, bad / LAB_W);
	ck_assert_int_ne(memcmp(one.pixels, two.pixels, sizeof *one.pixels * LAB_W * 400), 0);
	lab_runs_free((App *[]){a, b, d, e, w}, (Canvas *[]){&one, &two, &back, &last, &whole}, 5);
}
END_TEST

/*
 * The window's table is the table of `cglab --trace` for the same input:
 * the demo's cubic at t = 0.55, and the Koch snowflake of depth 3, whose
 * side is the chord of its circumradius 0.4 min(w, h).
 */
START_TEST(tables_are_trace_output)
{
	static char window[65536], trace[65536];
	PointF p[4];
	demo_cubic(p);
	char args[512];
	snprintf(args, sizeof args, "bezier %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g",
	         0.5 + 0.05, p[0].x, p[0].y, p[1].x, p[1].y, p[2].x, p[2].y, p[3].x, p[3].y);
	lab_table_csv("curves", "key bracketright", window, sizeof window);
	trace_csv(args, trace, sizeof trace);
	ck_assert_str_eq(window, trace);
	ck_assert_msg(strstr(window, "level,points\n0,") == window, "%s", window);
	double side = fmin(LAB_W, LAB_H - THEME_STATUS_H) * 0.4 * sqrt(3);
	snprintf(args, sizeof args, "koch 3 %.17g", side);
	lab_table_csv("curves", "key k", window, sizeof window);
	trace_csv(args, trace, sizeof trace);
	ck_assert_str_eq(window, trace);
	ck_assert_msg(strstr(window, "\n3,64,") != NULL, "%s", window);
}
END_TEST

/*
 * The magnifier over the demo's second step: level 1's points as crosses,
 * the middle one (the step's focus) at the middle of the panel; at the
 * last step, the exact curve (the ideal colour) through the curve point.
 */
START_TEST(zoom_shows_exact_curve_and_level)
{
	Canvas c;
	App *a = lab_run("curves", "key z\nkey Right\nkey Right", &c);
	PointF ctrl[4], lv[10];
	demo_cubic(ctrl);
	bezier_levels(ctrl, 4, 0.5, lv);
	char st[256], want[64];
	app_status(a, st, sizeof st);
	snprintf(want, sizeof want, "zoom 12x at (%d, %d)", (int)floor(lv[5].x + 0.5),
	         (int)floor(lv[5].y + 0.5));
	ck_assert_msg(strstr(st, want) != NULL, "%s: %s", want, st);
	Rect panel = zoom_panel(LAB_W, LAB_H - THEME_STATUS_H);
	Zoom z;
	zoom_init(&z);
	zoom_toggle(&z, (int)floor(lv[5].x + 0.5), (int)floor(lv[5].y + 0.5));
	ZoomView v = zoom_view(&z, panel);
	PointF m = zoom_to_panel(&v, lv[5]);
	ck_assert(count_color(&c, (Rect){(int)m.x - 2, (int)m.y - 2, (int)m.x + 3, (int)m.y + 3},
	                      THEME_WHITE) > 0);
	ck_assert_int_eq(count_color(&c, panel, THEME_IDEAL), 0); /* the curve is further down */
	canvas_free(&c);
	app_free(a);
	/* At the last step the focus is the curve point, and the exact curve crosses the panel. */
	a = lab_run("curves", "key z\nkey Right\nkey shift+End", &c);
	ck_assert_int_gt(count_color(&c, panel, THEME_IDEAL), 10 * 12);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The lab's keys keep their meaning beside the zoom's: Shift+Up is still
 * Deeper (the zoom does not pan), Shift+Left pans the zoom, as the help says.
 */
START_TEST(shift_arrows_keep_meaning)
{
	Canvas c;
	App *a = lab_run("curves", "motion 100 100\nkey z\nkey shift+Up", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 12x at (100, 100)") != NULL, "%s", st);
	ck_assert(text_shown(&c, DEMO_W + 8, 6, "Koch snowflake, depth 4: 768 segments", THEME_DIM));
	canvas_free(&c);
	app_free(a);
	a = lab_run("curves", "motion 100 100\nkey z\nkey shift+Left", &c);
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "zoom 12x at (100, 100)") == NULL && strstr(st, "zoom 12x") != NULL,
	              "%s", st);
	ck_assert(text_shown(&c, DEMO_W + 8, 6, "Koch snowflake, depth 3: 192 segments", THEME_DIM));
	canvas_free(&c);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_curves");
	TCase *t = tcase_create("curves");
	tcase_add_test(t, clicked_quadratic);
	tcase_add_test(t, drag_moves_point);
	tcase_add_test(t, delete_and_methods);
	tcase_add_test(t, koch_depth_limit);
	tcase_add_test(t, terrain_seed);
	tcase_add_test(t, demo_labels_follow);
	tcase_add_test(t, casteljau_levels_coloured);
	tcase_add_test(t, bezier_steps);
	tcase_add_test(t, koch_steps);
	tcase_add_test(t, tables_are_trace_output);
	tcase_add_test(t, zoom_shows_exact_curve_and_level);
	tcase_add_test(t, shift_arrows_keep_meaning);
	suite_add_tcase(s, t);
	return s;
}
