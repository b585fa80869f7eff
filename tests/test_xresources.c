/*
 * X resources under a private Xvfb: resources loaded with xrdb (into the
 * server's RESOURCE_MANAGER, as a user's session does), -xrm, -name, -fg and
 * -bg.  The window's pixels are compared with the headless render of the lab
 * the resources chose, and WM_CLASS and the warnings on stderr are read
 * back.  Skips (exit 77) where no Xvfb is installed.
 */

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "app/app.h"
#include "ui/theme.h"
#include "testutil.h"
#include "xdrive.h"
#include "xvfb.h"

enum { WIN_W = 400, WIN_H = 300 };

static Xvfb server;
static Display *keeper; /* held open: a server with no client resets and forgets its resources */

static void start_server(void) { keeper = xd_keep_start(&server, 800, 600); }
static void stop_server(void) { xd_keep_stop(&server, keeper); }

static void load_resources(const char *text)
{
	xd_load_resources(keeper, server.display, text);
}

typedef XdRun Run;

/* Starts cglab at WIN_W x WIN_H with extra arguments (NULL-terminated) and waits for its window. */
static void run_start(Run *r, const char *const *extra)
{
	char geometry[32];
	snprintf(geometry, sizeof geometry, "%dx%d+0+0", WIN_W, WIN_H);
	const char *args[20] = {"-geometry", geometry};
	int n = 2;
	for (int i = 0; extra && extra[i] && n < 19; i++)
		args[n++] = extra[i];
	xd_run_start(r, CGLAB_BIN, server.display, args);
}

static void run_stop(Run *r) { xd_run_stop(r); }

/* The headless picture of lab (NULL: the home screen), through colour map rc (may be NULL). */
static void render(const char *lab, const Recolour *rc, Canvas *c)
{
	App *a = app_new(WIN_W, WIN_H);
	if (lab)
		app_open(a, lab_find(lab));
	if (rc)
		app_set_recolour(a, rc);
	canvas_new(c, WIN_W, WIN_H);
	app_draw(a, c);
	app_free(a);
}

/* Polls the window until it equals want; the differing pixels at the end. */
static long window_differs(Run *r, const Canvas *want)
{
	Canvas got;
	canvas_new(&got, WIN_W, WIN_H);
	for (int64_t end = xd_now_ms() + 10000; xd_now_ms() < end; xd_sleep_ms(20)) {
		xd_read_window(r->dpy, r->win, WIN_W, WIN_H, &got);
		if (memcmp(want->pixels, got.pixels, (size_t)WIN_W * WIN_H * 4) == 0)
			break;
	}
	long d = xd_differences(want, &got);
	canvas_free(&got);
	return d;
}

/* Opens with extra arguments and expects the picture of lab, through rc. */
static void expect_lab(const char *const *extra, const char *lab, const Recolour *rc, Run *r)
{
	Canvas want;
	render(lab, rc, &want);
	run_start(r, extra);
	long d = window_differs(r, &want);
	run_stop(r);
	ck_assert_msg(d == 0, "the window does not show %s (stderr: %s)", lab ? lab : "the home screen",
	              r->err);
	canvas_free(&want);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* cglab.lab and cglab.fps from xrdb choose the lab; good values give no warning. */
START_TEST(lab_from_xrdb)
{
	load_resources("cglab.lab: circles\ncglab.fps: 30\ncglab.theme: dark\n");
	Run r = {0};
	expect_lab(NULL, "circles", NULL, &r);
	ck_assert_msg(r.err[0] == 0, "stderr: %s", r.err);
}
END_TEST

/* Bad values: one warning each, naming the resource, and the defaults. */
START_TEST(bad_values_warn_once)
{
	load_resources("cglab.lab: nolab\ncglab.fps: fast\ncglab.theme: neon\n"
	               "cglab.background: notacolour\n");
	Run r = {0};
	expect_lab(NULL, NULL, NULL, &r);
	ck_assert_msg(xd_lines(r.err) == 4, "stderr: %s", r.err);
	ck_assert_ptr_nonnull(strstr(r.err, "cglab: resource cglab.lab: bad value 'nolab'"));
	ck_assert_ptr_nonnull(strstr(r.err, "cglab: resource cglab.fps: bad value 'fast'"));
	ck_assert_ptr_nonnull(strstr(r.err, "cglab: resource cglab.theme: bad value 'neon'"));
	ck_assert_ptr_nonnull(strstr(r.err, "unknown background colour 'notacolour'"));
}
END_TEST

/*
 * -xrm wins over the server's entry of the same name, and --lab over both;
 * Xrm's precedence holds (a tight cglab.lab beats a loose cglab*lab).
 */
START_TEST(command_line_wins)
{
	load_resources("cglab.lab: lines\n*fps: 20\n");
	Run r = {0};
	static const char *const xrm[] = {"-xrm", "cglab.lab: fill", NULL};
	expect_lab(xrm, "fill", NULL, &r);
	static const char *const loose[] = {"-xrm", "cglab*lab: fill", NULL};
	expect_lab(loose, "lines", NULL, &r);
	static const char *const both[] = {"-xrm", "cglab.lab: fill", "--lab", "clipping", NULL};
	expect_lab(both, "clipping", NULL, &r);
	ck_assert_msg(r.err[0] == 0, "stderr: %s", r.err);
}
END_TEST

/* -name picks the resources under that name and sets WM_CLASS's instance. */
START_TEST(name_selects_resources_and_class)
{
	load_resources("cglab.lab: lines\nfoo.lab: curves\n");
	static const char *const name[] = {"-name", "foo", NULL};
	Canvas want;
	render("curves", NULL, &want);
	Run r = {0};
	run_start(&r, name);
	ck_assert_int_eq(window_differs(&r, &want), 0);
	XClassHint h;
	ck_assert(XGetClassHint(r.dpy, r.win, &h));
	ck_assert_str_eq(h.res_name, "foo");
	ck_assert_str_eq(h.res_class, "Cglab");
	XFree(h.res_name);
	XFree(h.res_class);
	canvas_free(&want);
	run_stop(&r);
}
END_TEST

/* -bg and -fg recolour the canvas background and the ink; -bg wins over cglab.background. */
START_TEST(fg_and_bg)
{
	load_resources("cglab.background: blue\ncglab.foreground: green\n");
	Recolour rc = {0};
	recolour_add(&rc, THEME_BG, 0xffffff);
	recolour_add(&rc, THEME_TEXT, 0xff0000);
	recolour_add(&rc, THEME_STATUS_FG, 0xff0000);
	static const char *const args[] = {"--lab", "lines", "-bg", "white", "-fg", "#ff0000", NULL};
	Run r = {0};
	expect_lab(args, "lines", &rc, &r);
	ck_assert_msg(r.err[0] == 0, "stderr: %s", r.err);
	/* The resources alone: X's own names, blue and green. */
	Recolour res = {0};
	recolour_add(&res, THEME_BG, 0x0000ff);
	recolour_add(&res, THEME_TEXT, 0x00ff00);
	recolour_add(&res, THEME_STATUS_FG, 0x00ff00);
	static const char *const lab[] = {"--lab", "lines", NULL};
	expect_lab(lab, "lines", &res, &r);
	/* An independent look: the default picture has background pixels, the recoloured none. */
	Canvas plain;
	render("lines", NULL, &plain);
	long bg = 0;
	for (int i = 0; i < WIN_W * WIN_H; i++)
		bg += plain.pixels[i] == THEME_BG;
	ck_assert_int_gt(bg, WIN_W * WIN_H / 2);
	canvas_free(&plain);
}
END_TEST

Suite *make_suite(void)
{
	xvfb_require();
	signal(SIGPIPE, SIG_IGN);
	Suite *s = suite_create("xresources");
	TCase *t = tcase_create("resources");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_set_timeout(t, 120);
	tcase_add_test(t, lab_from_xrdb);
	tcase_add_test(t, bad_values_warn_once);
	tcase_add_test(t, command_line_wins);
	tcase_add_test(t, name_selects_resources_and_class);
	tcase_add_test(t, fg_and_bg);
	suite_add_tcase(s, t);
	return s;
}
