/*
 * Stepping in the real window under a private Xvfb: the Lines lab's
 * stepping keys, the wheel, the trace table and a click on its row, read
 * back and compared with the headless render of the same input; and
 * cglab --check line FILE --show on a deliberately wrong student file,
 * whose window shows the student's pixels and the reference's at the first
 * wrong step.  Skips (exit 77) without Xvfb.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ui/tablepanel.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "xrun.h"

/* Whether this build uses AddressSanitizer (GCC's macro, or clang's feature test). */
#if defined(__SANITIZE_ADDRESS__)
#define WITH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WITH_ASAN 1
#endif
#endif
#ifndef WITH_ASAN
#define WITH_ASAN 0
#endif

static uint32_t pixel(const Canvas *c, int x, int y)
{
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

/* The top-left corner of canvas pixel (x, y)'s cell in a w x h canvas's magnifier at f on (cx, cy). */
static Point cell(int w, int h, int f, int x, int y, int cx, int cy)
{
	Rect panel = zoom_panel(w, h);
	int cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	return (Point){panel.x0 + (x - (cx - cols / 2)) * f, panel.y0 + (y - (cy - rows / 2)) * f};
}

/*
 * Draws the lab's run with draw (a script), then z, Right three times, the
 * wheel up once over the picture (12x -> 16x), T, and a click on the
 * table's row `row`: the window equals the headless render of the same
 * input, whose status says step row + 1 of n and 16x; the row is
 * highlighted in the window, the one above it not; and, when marked is not
 * NULL, the zoom follows the step to that window pixel, which has the
 * chosen mark (a filled orange square) in the magnifier's middle cell while
 * the cell left of it has none.  Then closes the window.
 */
static void step_in_window(const char *lab, const char *draw, int row, int64_t n,
                           const Point *marked)
{
	Rect tr = table_panel(WIN_W, WIN_H - THEME_STATUS_H);
	int row_h = FONT_CELL_H + 2, y = tr.y0 + 4 + 2 * row_h + row * row_h + row_h / 2;
	char script[512], want_step[64];
	snprintf(script, sizeof script,
	         "%skey z\nkey Right\nkey Right\nkey Right\n"
	         "press 4 150 300\nrelease 4 150 300\nkey T\nclick 1 %d %d\n", draw, tr.x0 + 20, y);
	Run r = {0};
	run_start(&r, lab, NULL);
	inject(&r, lab, script);
	Canvas want, got;
	App *a = render(lab, script, &want);
	char st[256];
	app_status(a, st, sizeof st);
	snprintf(want_step, sizeof want_step, "step %d of %lld", row + 1, (long long)n);
	ck_assert_msg(strstr(st, want_step) && strstr(st, "zoom 16x"), "%s: %s", lab, st);
	ck_assert_int_eq(wait_for_picture(&r, &want, 20000), 0);
	ck_assert(canvas_new(&got, WIN_W, WIN_H));
	read_window(&r, &got);
	ck_assert_uint_eq(pixel(&got, tr.x0 + 1, y), THEME_TABLE_ROW_HI);
	if (row > 0)
		ck_assert_uint_ne(pixel(&got, tr.x0 + 1, y - row_h), THEME_TABLE_ROW_HI);
	if (marked) {
		int f = 16, in = f / 4 + 1, h = WIN_H - THEME_STATUS_H;
		Point c = cell(WIN_W, h, f, marked->x, marked->y, marked->x, marked->y);
		Point left = cell(WIN_W, h, f, marked->x - 1, marked->y, marked->x, marked->y);
		ck_assert_uint_eq(pixel(&got, c.x + in, c.y + in), THEME_CHOSEN);
		ck_assert_uint_ne(pixel(&got, left.x + in, left.y + in), THEME_CHOSEN);
	}
	canvas_free(&got);
	canvas_free(&want);
	app_free(a);
	run_close(&r);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * Lines: the line (100, 100) -> (300, 180) in window pixels, 200 steps; row
 * 5 clicked: x-major, dx = 200, dy = 80, the walk from (100, 100) has step
 * 5's pixel at (105, 102), and (104, 102) is not plotted.
 */
START_TEST(lines_keys_wheel_table)
{
	step_in_window("lines", "click 1 100 100\nclick 1 300 180\n", 5, 200, &(Point){105, 102});
}
END_TEST

/*
 * Circles: radius 10 at the window's (320, 232), 7 first-octant steps; row
 * 5 clicked: step 6 chose (7, 7) (Hearn & Baker's table), window pixel
 * (327, 225); (6, 7) is no pixel of the circle.
 */
START_TEST(circles_keys_wheel_table)
{
	step_in_window("circles", "click 1 320 232\nclick 1 330 232\n", 5, 7, &(Point){327, 225});
}
END_TEST

/* Clipping: the line of the Clipping lab's own test, 3 Cohen-Sutherland steps; row 1 clicked. */
START_TEST(clipping_keys_wheel_table)
{
	step_in_window("clipping", "key Delete\nclick 1 40 100\nclick 1 380 300\n", 1, 3, NULL);
}
END_TEST

/* The build tree's graphics.h for the checker, as tests/test_check.sh sets it. */
static void checker_environment(void)
{
	const char *src = getenv("top_srcdir");
	ck_assert_msg(src, "top_srcdir is set by make check");
	static char cflags[1024];
	snprintf(cflags, sizeof cflags, "-I%s/src/graphics", src);
	setenv("CGLAB_GRAPHICS_CFLAGS", cflags, 1);
}

/*
 * Starts cglab --check KIND tests/check/FILE ARGS... (args: KIND, FILE's
 * name, then ARGS, NULL-terminated, at most 8 in all) with the checker's
 * environment on xrun's server, and waits for its window, whose
 * attributes it leaves in *wa.
 */
static void show_start(Run *r, const char *const *args, XWindowAttributes *wa)
{
	const char *src = getenv("top_srcdir");
	ck_assert_ptr_nonnull(src);
	checker_environment();
	setenv("DISPLAY", xrun_server.display, 1);
	char file[1024];
	snprintf(file, sizeof file, "%s/tests/check/%s", src, args[1]);
	const char *argv[11] = {"cglab", "--check", args[0], file};
	for (int i = 2; args[i]; i++) {
		ck_assert_int_lt(i + 2, 10);
		argv[i + 2] = args[i];
	}
	r->dpy = XOpenDisplay(xrun_server.display);
	ck_assert_ptr_nonnull(r->dpy);
	XSelectInput(r->dpy, DefaultRootWindow(r->dpy), SubstructureNotifyMask);
	XSync(r->dpy, False);
	run_spawn(r, argv);
	XEvent ev;
	ck_assert_msg(xd_wait_event(r->dpy, MapNotify, 0, 120000, &ev), "no window for --show");
	r->win = ev.xmap.window;
	XGetWindowAttributes(r->dpy, r->win, wa);
}

/* Reads the window into got until its pixel p is c, for 20 s at the most: whether it was. */
static bool read_until(Run *r, Canvas *got, Point p, uint32_t c)
{
	bool shown = false;
	for (int i = 0; i < 400 && !shown; i++, xd_sleep_ms(50)) {
		read_window(r, got);
		shown = pixel(got, p.x, p.y) == c;
	}
	return shown;
}

/* Closes the window as its window manager would: cglab exits 1 (a case failed). */
static void show_close(Run *r)
{
	run_send_delete_twice(r);
	run_expect_exit(run_wait(r, 60000), 1, "--check --show closed");
	char err[512];
	read_stderr(r, err, sizeof err);
	run_release(r);
}

/*
 * cglab --check line line_tie.c --algo bresenham --strict --seed 0 --show:
 * the student's Bresenham takes the other side of the tie at step 10 of
 * (10,10)-(30,17) (a failure only under --strict), plotting (20,13)
 * where Bresenham plots (20,14).  The window opens at that step (11 of 21)
 * with the case centred: canvas pixel = student pixel + (w/2 - 20, h/2 - 13),
 * so the student's wrong pixel is the canvas centre, where the magnifier
 * (12x) is centred.  Read back: the student's pixel is a filled orange
 * square with a vermilion cross, the reference's (one below) a vermilion
 * outline; step 9's pixel (19,13), right on both sides, an orange square in a
 * sky-blue outline.  Closed by the window manager, cglab exits 1 (a case
 * failed).
 */
START_TEST(check_show_overlays)
{
	Run r = {0};
	XWindowAttributes wa;
	/* --seed 0: the battery as listed; --strict: the tie is this case's failure. */
	const char *args[] = {"line", "line_tie.c", "--algo", "bresenham", "--strict", "--seed", "0",
	                      "--show", NULL};
	show_start(&r, args, &wa);
	int w = wa.width, h = wa.height - THEME_STATUS_H, f = ZOOM_DEFAULT, q = f / 4;
	int cx = w / 2, cy = h / 2;
	Point mine = cell(w, h, f, cx, cy, cx, cy), theirs = cell(w, h, f, cx, cy + 1, cx, cy);
	Point good = cell(w, h, f, cx - 1, cy, cx, cy);
	Canvas got;
	ck_assert(canvas_new(&got, wa.width, wa.height));
	ck_assert_msg(read_until(&r, &got, theirs, THEME_REJECTED),
	              "no vermilion outline at the reference's wrong pixel");
	ck_assert_uint_eq(pixel(&got, theirs.x + f - 2, theirs.y + f - 2), THEME_REJECTED);
	ck_assert_uint_eq(pixel(&got, mine.x + q + 1, mine.y + q), THEME_CHOSEN);
	ck_assert_uint_eq(pixel(&got, mine.x + f / 2, mine.y + f / 2), THEME_REJECTED);
	ck_assert_uint_eq(pixel(&got, good.x, good.y), THEME_IDEAL);
	ck_assert_uint_eq(pixel(&got, good.x + q + 1, good.y + q), THEME_CHOSEN);
	/* The next step is not drawn yet: no mark in its cell. */
	Point next = cell(w, h, f, cx + 1, cy + 1, cx, cy);
	ck_assert_uint_ne(pixel(&got, next.x + q + 1, next.y + q), THEME_CHOSEN);
	canvas_free(&got);
	show_close(&r);
}
END_TEST

/*
 * cglab --check ellipse ellipse_region1.c --seed 0 --show: the student stops
 * after region 1, so of case 2 (rx 0 ry 5 about (100,100), a vertical line)
 * only the top and bottom are plotted, and the walk's step 1, (100,104) and
 * (100,96), is not.  The window, the Circles lab, opens at step 2 of 2 with
 * the case centred: canvas pixel = student pixel + (w/2 - 100, h/2 - 100);
 * the magnifier centres on the wrong step's pixel, (100,104).  Read back:
 * a vermilion outline there; step 0's (100,105), right on both sides, an
 * orange square in a sky-blue outline.
 */
START_TEST(check_show_ellipse)
{
	Run r = {0};
	XWindowAttributes wa;
	const char *args[] = {"ellipse", "ellipse_region1.c", "--seed", "0", "--show", NULL};
	show_start(&r, args, &wa);
	int w = wa.width, h = wa.height - THEME_STATUS_H, f = ZOOM_DEFAULT, q = f / 4;
	int cx = w / 2, cy = h / 2 + 4;
	Point theirs = cell(w, h, f, cx, cy, cx, cy), good = cell(w, h, f, cx, cy + 1, cx, cy);
	Canvas got;
	ck_assert(canvas_new(&got, wa.width, wa.height));
	ck_assert_msg(read_until(&r, &got, theirs, THEME_REJECTED),
	              "no vermilion outline at the walk's unplotted pixel");
	ck_assert_uint_eq(pixel(&got, theirs.x + f - 2, theirs.y + f - 2), THEME_REJECTED);
	ck_assert_uint_eq(pixel(&got, good.x, good.y), THEME_IDEAL);
	ck_assert_uint_eq(pixel(&got, good.x + q + 1, good.y + q), THEME_CHOSEN);
	canvas_free(&got);
	show_close(&r);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xsteps");
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, lines_keys_wheel_table);
	tcase_add_test(t, circles_keys_wheel_table);
	tcase_add_test(t, clipping_keys_wheel_table);
	/*
	 * A library built with AddressSanitizer cannot run in the checker's
	 * child (its shadow memory exceeds the child's address-space limit),
	 * as tests/test_check.sh says too.
	 */
#if WITH_ASAN
	puts("skip: check_show_overlays, check_show_ellipse: the checker's child cannot run a library "
	     "built with sanitizers");
#else
	tcase_add_test(t, check_show_overlays);
	tcase_add_test(t, check_show_ellipse);
#endif
	suite_add_tcase(s, t);
	return s;
}
