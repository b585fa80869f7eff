/*
 * The popup menu of the real window under a private Xvfb: opened by the
 * right button, drawn as the pure menu_draw draws it, chosen by
 * press-drag-release, closed by Escape.  Skips (exit 77) without Xvfb.
 */

#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "xrun.h"

/* Right-clicks at the window's (200, 150) and waits for the menu to map: its MapNotify in *ev. */
static void right_click_menu(Run *r, XEvent *ev)
{
	XTestFakeMotionEvent(r->dpy, 0, 200, 150, 0);
	XTestFakeButtonEvent(r->dpy, 3, True, 0);
	XTestFakeButtonEvent(r->dpy, 3, False, 0);
	XSync(r->dpy, False);
	ck_assert(xd_wait_event(r->dpy, MapNotify, 0, 30000, ev));
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A right click opens the menu, drawn as the pure menu_draw draws it. */
START_TEST(right_click_opens_menu)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XEvent ev;
	right_click_menu(&r, &ev);
	Window menu = find_menu(&r);
	ck_assert(menu != 0);
	App *a = render("primitives", "", NULL);
	size_t n;
	const MenuEntry *e = app_menu(a, &n);
	MenuLayout l;
	menu_layout(e, n, SCREEN_H, &l);
	XWindowAttributes wa;
	XGetWindowAttributes(r.dpy, menu, &wa);
	ck_assert_int_eq(wa.width, l.width);
	ck_assert_int_eq(wa.height, l.height);
	ck_assert_int_eq(wa.x, 201);
	/* Just below the pointer, or as high as keeps it on the screen. */
	ck_assert_int_eq(wa.y, 151 + l.height <= SCREEN_H ? 151 : SCREEN_H - l.height);
	Canvas want;
	ck_assert(canvas_new(&want, l.width, l.height));
	menu_draw(&want, e, &l, -1);
	Run m = r;
	m.win = menu;
	ck_assert_msg(wait_for_picture(&m, &want, 30000) == 0,
	              "the menu window differs from menu_draw");
	canvas_free(&want);
	app_free(a);
	fake_key(r.dpy, XK_Escape, 0);
	run_close(&r);
}
END_TEST

/* Press-drag-release on an item chooses it and the lab acts. */
START_TEST(menu_drag_chooses)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	App *a = render("primitives", "", NULL);
	size_t n;
	const MenuEntry *e = app_menu(a, &n);
	MenuLayout l;
	menu_layout(e, n, SCREEN_H, &l);
	int idx = app_menu_find(a, "Quad strip");
	XTestFakeMotionEvent(r.dpy, 0, 100, 100, 0);
	XTestFakeButtonEvent(r.dpy, 3, True, 0);
	int top = 101 + l.height <= SCREEN_H ? 101 : SCREEN_H - l.height; /* kept on the screen */
	XTestFakeMotionEvent(r.dpy, 0, 101 + 40, top + (l.top[idx] + l.bottom[idx]) / 2, 0);
	XTestFakeButtonEvent(r.dpy, 3, False, 0);
	XTestFakeMotionEvent(r.dpy, 0, 10, 10, 0);
	XSync(r.dpy, False);
	Canvas want;
	App *b = render("primitives", "menu Quad strip\nmotion 10 10", &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	canvas_free(&want);
	app_free(a);
	app_free(b);
	run_close(&r);
}
END_TEST

/* Escape closes the menu without choosing anything. */
START_TEST(escape_closes_menu)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XEvent ev;
	right_click_menu(&r, &ev);
	Window menu = ev.xmap.window;
	fake_key(r.dpy, XK_Escape, 0);
	XSync(r.dpy, False);
	ck_assert_msg(xd_wait_event(r.dpy, UnmapNotify, menu, 30000, &ev), "the menu stayed open");
	ck_assert(find_menu(&r) == 0);
	/* The picture is the untouched demo scene. */
	ck_assert_int_eq(shows_render(&r, "primitives", "motion 200 150", 30000), 0);
	run_close(&r);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xmenu");
	/* depth24 is also run with cglab under valgrind by make check-valgrind. */
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, right_click_opens_menu);
	tcase_add_test(t, menu_drag_chooses);
	tcase_add_test(t, escape_closes_menu);
	suite_add_tcase(s, t);
	return s;
}
