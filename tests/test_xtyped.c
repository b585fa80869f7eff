/*
 * Typed inputs in the real window under a private Xvfb: the numbers the
 * manual gives, typed key by key through XTest into a lab's prompt (digits,
 * minus signs, periods, spaces and Return as the keyboard sends them, read
 * through the X frontend's own key translation), draw in the window exactly
 * the frame that the clicks giving the same values draw headless.  The
 * headless suite test_lab_typed proves typed = clicked in the shell; this
 * one proves the keys reach it.  Skips (exit 77) without Xvfb.
 */

#include "labutil.h"
#include "ui/plane.h"
#include "ui/theme.h"
#include "xrun.h"

enum { SCRIPT_MAX = 4096 };

/* The window pixel of lab point (x, y) on a plane lab's canvas (the window less its status line). */
static Point at(int x, int y)
{
	Plane p = plane_make(WIN_W, WIN_H - THEME_STATUS_H);
	return plane_to_device(&p, x, y);
}

/* Appends a click at lab point (x, y) to script. */
static void click_at(char *script, int x, int y)
{
	Point p = at(x, y);
	size_t len = strlen(script);
	snprintf(script + len, SCRIPT_MAX - len, "click 1 %d %d\n", p.x, p.y);
}

/*
 * Starts lab in the window, types open then text (then Return) into it,
 * moves the pointer to (5, 5), and asserts that the window shows the
 * headless frame of clicked followed by the same motion, a frame that is
 * not the untouched lab's (the clicks drew something).
 */
static void typed_shows_clicked(const char *lab, const char *open, const char *text,
                                const char *clicked)
{
	char typed[SCRIPT_MAX], want_script[SCRIPT_MAX];
	snprintf(typed, sizeof typed, "%s", open);
	lab_type_text(typed, sizeof typed, text);
	snprintf(typed + strlen(typed), sizeof typed - strlen(typed), "motion 5 5\n");
	snprintf(want_script, sizeof want_script, "%smotion 5 5\n", clicked);
	Canvas want, untouched;
	App *a = render(lab, want_script, &want), *u = render(lab, "motion 5 5\n", &untouched);
	ck_assert_msg(memcmp(want.pixels, untouched.pixels, (size_t)WIN_W * WIN_H * 4) != 0,
	              "%s: the clicks drew nothing", lab);
	Run r = {0};
	run_start(&r, lab, NULL);
	inject(&r, lab, typed);
	ck_assert_msg(wait_for_picture(&r, &want, 30000) == 0,
	              "%s: '%s' typed into the window does not draw what the clicks draw", lab, text);
	run_close(&r);
	canvas_free(&want);
	canvas_free(&untouched);
	app_free(a);
	app_free(u);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Lines: endpoints typed (negative ones too) are the line of two clicks. */
START_TEST(lines_endpoints_typed)
{
	char clicked[SCRIPT_MAX] = "";
	click_at(clicked, -150, -60);
	click_at(clicked, 22, 15);
	typed_shows_clicked("lines", "key t\n", "-150 -60 22 15", clicked);
}
END_TEST

/* Circles: centre and radius typed are a centre click and a click r to its right. */
START_TEST(circle_centre_radius_typed)
{
	char clicked[SCRIPT_MAX] = "";
	click_at(clicked, 30, -20);
	click_at(clicked, 75, -20);
	typed_shows_clicked("circles", "key t\n", "30 -20 45", clicked);
}
END_TEST

/* Transform: a scaling's factors (with periods) and its fixed point typed are the factors and a click. */
START_TEST(transform_fixed_point_typed)
{
	char clicked[SCRIPT_MAX] = "key f\n";
	lab_type_text(clicked, sizeof clicked, "1.5 0.5");
	click_at(clicked, -40, 10);
	typed_shows_clicked("transform", "key f\n", "1.5 0.5 -40 10", clicked);
}
END_TEST

/* Transform: a mirror line's two points typed (negative ones too) are two clicks on it. */
START_TEST(transform_mirror_line_typed)
{
	char clicked[SCRIPT_MAX] = "key l\n";
	click_at(clicked, -40, -30);
	click_at(clicked, 50, 60);
	typed_shows_clicked("transform", "key l\n", "-40 -30 50 60", clicked);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xtyped");
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, lines_endpoints_typed);
	tcase_add_test(t, circle_centre_radius_typed);
	tcase_add_test(t, transform_fixed_point_typed);
	tcase_add_test(t, transform_mirror_line_typed);
	suite_add_tcase(s, t);
	return s;
}
