/*
 * The X conventions a packager and a desktop check, under a private Xvfb,
 * with xclock (an Xt program, the conventions' reference) as the oracle
 * wherever it has the same option: -geometry's place, size, hints and
 * window gravity (every form: =WxH, negative offsets, position alone,
 * abbreviated -geom), WM_LOCALE_NAME, WM_CLASS and the title from -name;
 * and by ICCCM and EWMH themselves: WM_COMMAND, WM_CLIENT_MACHINE,
 * _NET_WM_PID, -title in Latin-1 and beyond, -iconic.  Skips (exit 77)
 * where no Xvfb is installed.
 */

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "testutil.h"
#include "xdrive.h"
#include "xvfb.h"

enum { SCREEN_W = 1024, SCREEN_H = 768 };

static Xvfb server;
static Display *keeper;

static void start_server(void) { keeper = xd_keep_start(&server, SCREEN_W, SCREEN_H); }
static void stop_server(void) { xd_keep_stop(&server, keeper); }

/* Starts bin (CGLAB_BIN or "xclock") with args and env (NULL-terminated, may be NULL). */
static void start(XdRun *r, const char *bin, const char *const *args, const char *const *env)
{
	xd_run_start_env(r, bin, server.display, args, env);
}

/* Where a window is and what its WM_NORMAL_HINTS say. */
typedef struct {
	long flags; /* of USPosition, USSize, PWinGravity */
	int gravity;
	int left, top, right, bottom; /* the window's distance from each edge of the screen */
	int width, height;
} Placed;

static Placed placed(const XdRun *r)
{
	Placed p = {0};
	XSizeHints h;
	long supplied;
	ck_assert(XGetWMNormalHints(r->dpy, r->win, &h, &supplied));
	p.flags = h.flags & (USPosition | USSize | PWinGravity);
	p.gravity = h.flags & PWinGravity ? h.win_gravity : NorthWestGravity;
	XWindowAttributes wa;
	ck_assert(XGetWindowAttributes(r->dpy, r->win, &wa));
	int x, y;
	Window child;
	XTranslateCoordinates(r->dpy, r->win, DefaultRootWindow(r->dpy), 0, 0, &x, &y, &child);
	p.width = wa.width;
	p.height = wa.height;
	p.left = x;
	p.top = y;
	p.right = SCREEN_W - x - wa.width;
	p.bottom = SCREEN_H - y - wa.height;
	return p;
}

static const char *const geometries[] = {"200x150-0-0", "=200x150-5+7", "200x150+10-20",
                                         "+3+4",        "-0-0",         "=300x200",
                                         "-12+40"};

/*
 * cglab -geom G is where xclock -bw 0 -geom G is (xclock's default border
 * would move it by the border's width): the same hints, the same gravity,
 * the same distance from the edges the offsets count from, and the same
 * size when G gives one.
 */
START_TEST(geometry_as_xclock)
{
	const char *g = geometries[_i];
	const char *const xclock_args[] = {"-bw", "0", "-geom", g, NULL};
	const char *const cglab_args[] = {"-geom", g, NULL};
	XdRun clock = {0}, lab = {0};
	start(&clock, "xclock", xclock_args, NULL);
	Placed want = placed(&clock);
	xd_run_stop(&clock);
	start(&lab, CGLAB_BIN, cglab_args, NULL);
	Placed got = placed(&lab);
	xd_run_stop(&lab);
	ck_assert_msg(got.flags == want.flags, "%s: hints %#lx, xclock's %#lx", g, got.flags,
	              want.flags);
	ck_assert_msg(got.gravity == want.gravity, "%s: gravity %d, xclock's %d", g, got.gravity,
	              want.gravity);
	/* The gravity (already equal) names the edges the offsets count from. */
	bool east = want.gravity == NorthEastGravity || want.gravity == SouthEastGravity;
	bool from_bottom = want.gravity == SouthWestGravity || want.gravity == SouthEastGravity;
	ck_assert_msg(east ? got.right == want.right : got.left == want.left,
	              "%s: %d from the %s edge, xclock %d", g, east ? got.right : got.left,
	              east ? "right" : "left", east ? want.right : want.left);
	ck_assert_msg(from_bottom ? got.bottom == want.bottom : got.top == want.top,
	              "%s: %d from the %s edge, xclock %d", g, from_bottom ? got.bottom : got.top,
	              from_bottom ? "bottom" : "top", from_bottom ? want.bottom : want.top);
	if (want.flags & USSize) {
		ck_assert_int_eq(got.width, want.width);
		ck_assert_int_eq(got.height, want.height);
	}
}
END_TEST

/* A property of type STRING, as a malloc'd string ("" when absent). */
static char *string_property(const XdRun *r, const char *name)
{
	Atom type;
	int format;
	unsigned long n, after;
	unsigned char *data = NULL;
	char *s;
	if (XGetWindowProperty(r->dpy, r->win, XInternAtom(r->dpy, name, False), 0, 1024, False,
	                       AnyPropertyType, &type, &format, &n, &after, &data) == Success &&
	    data && format == 8) {
		s = strndup((const char *)data, n);
	} else {
		s = strdup("");
	}
	XFree(data);
	return s;
}

/* WM_NAME decoded to UTF-8 whatever its encoding. */
static char *wm_name(const XdRun *r, Atom *encoding)
{
	XTextProperty tp;
	ck_assert(XGetWMName(r->dpy, r->win, &tp));
	*encoding = tp.encoding;
	char **list = NULL;
	int count = 0;
	ck_assert_int_ge(Xutf8TextPropertyToTextList(r->dpy, &tp, &list, &count), Success);
	ck_assert_int_eq(count, 1);
	char *s = strdup(list[0]);
	XFreeStringList(list);
	XFree(tp.value);
	return s;
}

/*
 * The session's properties: WM_COMMAND is the command line word for word,
 * WM_CLIENT_MACHINE this host, _NET_WM_PID the process, and
 * WM_LOCALE_NAME, WM_CLASS's instance and the title (from -name, as Xt
 * defaults the title to the name) are xclock's, in a UTF-8 locale and in C.
 */
START_TEST(session_as_xclock)
{
	static const char *const locales[] = {"LC_ALL=C.UTF-8", "LC_ALL=C"};
	const char *const env[] = {locales[_i], NULL};
	const char *const args[] = {"-name", "bench7", NULL};
	XdRun clock = {0}, lab = {0};
	start(&clock, "xclock", args, env);
	char *want_locale = string_property(&clock, "WM_LOCALE_NAME");
	Atom encoding;
	char *want_name = wm_name(&clock, &encoding);
	XClassHint want_class;
	ck_assert(XGetClassHint(clock.dpy, clock.win, &want_class));
	xd_run_stop(&clock);

	start(&lab, CGLAB_BIN, args, env);
	char *locale = string_property(&lab, "WM_LOCALE_NAME");
	ck_assert_msg(!strcmp(locale, want_locale), "WM_LOCALE_NAME '%s', xclock's '%s'", locale,
	              want_locale);
	char *name = wm_name(&lab, &encoding);
	ck_assert_str_eq(name, want_name);
	XClassHint h;
	ck_assert(XGetClassHint(lab.dpy, lab.win, &h));
	ck_assert_str_eq(h.res_name, want_class.res_name);
	ck_assert_str_eq(h.res_class, "Cglab");

	char **argv = NULL;
	int argc = 0;
	ck_assert(XGetCommand(lab.dpy, lab.win, &argv, &argc));
	const char *const want_argv[] = {CGLAB_BIN, "-display", server.display, "-name", "bench7"};
	ck_assert_int_eq(argc, 5);
	for (int i = 0; i < argc; i++)
		ck_assert_str_eq(argv[i], want_argv[i]);
	XFreeStringList(argv);

	xd_assert_host_and_pid(lab.dpy, lab.win, lab.pid);
	xd_run_stop(&lab);
	free(want_locale);
	free(locale);
	free(want_name);
	free(name);
	XFree(h.res_name);
	XFree(h.res_class);
	XFree(want_class.res_name);
	XFree(want_class.res_class);
}
END_TEST

/* _NET_WM_NAME's bytes (UTF-8), as a malloc'd string. */
static char *net_wm_name(const XdRun *r)
{
	Atom type;
	int format;
	unsigned long n, after;
	unsigned char *data = NULL;
	ck_assert_int_eq(XGetWindowProperty(r->dpy, r->win, XInternAtom(r->dpy, "_NET_WM_NAME", 0),
	                                    0, 1024, False,
	                                    XInternAtom(r->dpy, "UTF8_STRING", False), &type, &format,
	                                    &n, &after, &data),
	                 Success);
	ck_assert_ptr_nonnull(data);
	char *s = strndup((const char *)data, n);
	XFree(data);
	return s;
}

/*
 * -title is the whole title, whatever the lab: WM_NAME in STRING when
 * Latin-1 holds it and in COMPOUND_TEXT when it does not (ICCCM), decoded
 * as xclock's of the same -title; _NET_WM_NAME in UTF-8; a title that is
 * not UTF-8 read as Latin-1.
 */
START_TEST(title_in_any_script)
{
	static const struct {
		const char *arg, *utf8;
		const char *encoding;
	} titles[] = {
		{"Caf\xc3\xa9 lab", "Caf\xc3\xa9 lab", "STRING"},
		{"Gr\xc3\xa4" "fik \xe2\x98\x83", "Gr\xc3\xa4" "fik \xe2\x98\x83", "COMPOUND_TEXT"},
		{"Caf\xe9", "Caf\xc3\xa9", "STRING"},
	};
	const char *const env[] = {"LC_ALL=C.UTF-8", NULL};
	for (size_t i = 0; i < sizeof titles / sizeof titles[0]; i++) {
		const char *const args[] = {"-title", titles[i].arg, "--lab", "lines", NULL};
		XdRun lab = {0};
		start(&lab, CGLAB_BIN, args, env);
		Atom encoding;
		char *name = wm_name(&lab, &encoding);
		char *utf8 = net_wm_name(&lab);
		char *encoding_name = XGetAtomName(lab.dpy, encoding);
		ck_assert_str_eq(name, titles[i].utf8);
		ck_assert_str_eq(utf8, titles[i].utf8);
		ck_assert_str_eq(encoding_name, titles[i].encoding);
		XFree(encoding_name);
		xd_run_stop(&lab);
		if (i < 2) { /* xclock takes valid UTF-8 in a UTF-8 locale alike */
			const char *const clock_args[] = {"-title", titles[i].arg, NULL};
			XdRun clock = {0};
			start(&clock, "xclock", clock_args, env);
			char *want = wm_name(&clock, &encoding);
			ck_assert_str_eq(name, want);
			free(want);
			xd_run_stop(&clock);
		}
		free(name);
		free(utf8);
	}
}
END_TEST

/* -iconic asks for the iconic state in WM_HINTS; without it the state is normal. */
START_TEST(iconic_state)
{
	for (int iconic = 0; iconic < 2; iconic++) {
		const char *const args[] = {iconic ? "-iconic" : "--lab", iconic ? NULL : "lines", NULL};
		XdRun lab = {0};
		start(&lab, CGLAB_BIN, args, NULL);
		XWMHints *h = XGetWMHints(lab.dpy, lab.win);
		ck_assert_ptr_nonnull(h);
		ck_assert(h->flags & StateHint);
		ck_assert_int_eq(h->initial_state, iconic ? IconicState : NormalState);
		XFree(h);
		xd_run_stop(&lab);
	}
}
END_TEST

/*
 * The title and iconic resources, from -xrm, as xclock's: the resource's
 * title in WM_NAME and the iconic state in WM_HINTS; -title on the command
 * line beats a *title resource in both.
 */
START_TEST(shell_resources_as_xclock)
{
	static const struct {
		const char *cglab[5], *xclock[5];
		const char *title;
		int state;
	} cases[] = {
		{{"-xrm", "cglab.title: Lab one", "-xrm", "cglab.iconic: on"},
		 {"-xrm", "xclock.title: Lab one", "-xrm", "xclock.iconic: on"}, "Lab one", IconicState},
		{{"-title", "Given", "-xrm", "*title: Resource"},
		 {"-title", "Given", "-xrm", "*title: Resource"}, "Given", NormalState},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const char *const *runs[] = {cases[i].cglab, cases[i].xclock};
		const char *bins[] = {CGLAB_BIN, "xclock"};
		/* Xt takes an empty $RESOURCE_NAME (xd_run's default) as the name. */
		const char *const names[][2] = {{"RESOURCE_NAME=cglab", NULL}, {"RESOURCE_NAME=xclock", NULL}};
		for (int b = 0; b < 2; b++) {
			XdRun r = {0};
			start(&r, bins[b], runs[b], names[b]);
			Atom encoding;
			char *name = wm_name(&r, &encoding);
			ck_assert_msg(!strcmp(name, cases[i].title), "%s case %zu: WM_NAME '%s', want '%s'",
			              bins[b], i, name, cases[i].title);
			XWMHints *h = XGetWMHints(r.dpy, r.win);
			ck_assert_ptr_nonnull(h);
			int state = h->flags & StateHint ? h->initial_state : NormalState;
			ck_assert_msg(state == cases[i].state, "%s case %zu: state %d, want %d", bins[b], i,
			              state, cases[i].state);
			XFree(h);
			free(name);
			xd_run_stop(&r);
		}
	}
}
END_TEST

Suite *make_suite(void)
{
	if (!xvfb_available()) {
		printf("SKIP: no Xvfb installed\n");
		exit(77);
	}
	if (system("command -v xclock >/dev/null") != 0) {
		printf("ERROR: xclock, the oracle, is not installed (x11-apps, tools/debian-deps.sh)\n");
		exit(99);
	}
	signal(SIGPIPE, SIG_IGN);
	Suite *s = suite_create("xconventions");
	TCase *t = tcase_create("conventions");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_add_loop_test(t, geometry_as_xclock, 0, sizeof geometries / sizeof geometries[0]);
	tcase_add_loop_test(t, session_as_xclock, 0, 2);
	tcase_add_test(t, title_in_any_script);
	tcase_add_test(t, iconic_state);
	tcase_add_test(t, shell_resources_as_xclock);
	suite_add_tcase(s, t);
	return s;
}
