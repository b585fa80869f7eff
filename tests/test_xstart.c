/*
 * The X frontend's start-up and pixels under a private Xvfb: the window
 * shows the headless render of the same input, from the very first frame,
 * on a 24-bit server, on one without MIT-SHM (the XPutImage fallback) and
 * on a 16-bit one (decoded from the visual's masks by the test itself).
 * Skips (exit 77) where no Xvfb is installed.
 */

#include <stdlib.h>
#include <string.h>
#include <X11/Xutil.h>

#include "app/options.h"
#include "app/uiscale.h"
#include "xrun.h"

static const char *const scene =
	"key g\n"
	"click 1 100 100\nclick 1 300 120\nclick 1 200 300\nclick 1 420 260\n"
	"menu Triangle fan\n"
	"click 1 520 90\n"
	"key w\n"
	"motion 333 222\n";

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The window shows exactly the headless render of the same script. */
START_TEST(window_equals_render)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	inject(&r, "primitives", scene);
	long d = shows_render(&r, "primitives", scene, 30000);
	ck_assert_msg(d == 0, "%ld pixels differ from the headless render", d);
	run_close(&r);
}
END_TEST

/* The same with --no-shm, the XPutImage path, on a server that has MIT-SHM. */
START_TEST(no_shm_option_equals_render)
{
	Run r = {0};
	run_start(&r, "primitives", "--no-shm");
	inject(&r, "primitives", scene);
	Canvas want;
	App *a = render("primitives", scene, &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	ck_assert_int_eq(segments_of(r.pid), 0); /* --no-shm: no segment at all */
	app_free(a);
	canvas_free(&want);
	run_close(&r);
}
END_TEST

/* The command lines a new user tries first, and the size of their window. */
static const struct {
	const char *args[6];
	const char *lab; /* NULL: the home screen */
	int width, height;
} starts[] = {
	{{NULL}, NULL, DEFAULT_WIDTH, DEFAULT_HEIGHT},
	{{"-geometry", "800x600", "--lab", "primitives", NULL}, "primitives", 800, 600},
	{{"--no-shm", "--lab", "fill", NULL}, "fill", DEFAULT_WIDTH, DEFAULT_HEIGHT},
};

/*
 * Started with no input at all, the window shows its picture: every one of
 * many starts of each command line, with nothing but waiting.  (A start that
 * drew before its window was mapped used to present an empty backbuffer and
 * then wait for input forever.)  The latency from MapNotify is reported.
 */
START_TEST(every_start_shows_picture)
{
	/* Under a slowing tool the point is memory errors, not the race. */
	int tries = getenv("CGLAB_WRAPPER") && *getenv("CGLAB_WRAPPER") ? 2 : 12;
	const int i = _i;
	Canvas want;
	App *a = render_size(starts[i].lab, "", starts[i].width, starts[i].height, &want);
	int failed = 0;
	int64_t worst = 0;
	int64_t worst_present = 0;
	TempDir dir;
	tempdir_make(&dir);
	char log[320];
	tempdir_file(&dir, "frames.log", NULL, log, sizeof log);
	for (int k = 0; k < tries; k++) {
		Run r = {0};
		const char *argv[8] = {"--frame-log", log};
		for (int j = 0; starts[i].args[j]; j++)
			argv[2 + j] = starts[i].args[j];
		run_start_argv(&r, argv);
		XWindowAttributes wa;
		ck_assert(XGetWindowAttributes(r.dpy, r.win, &wa));
		ck_assert_int_eq(wa.width, starts[i].width);
		ck_assert_int_eq(wa.height, starts[i].height);
		Canvas expect;
		ck_assert(canvas_new(&expect, want.width, want.height));
		memcpy(expect.pixels, want.pixels, (size_t)want.width * want.height * 4);
		/* Generous against load; the measured latency is printed below. */
		long d = wait_for_picture(&r, &expect, 10000);
		int64_t latency = r.shown_ms - r.mapped_ms;
		if (d != 0)
			failed++;
		else if (latency > worst)
			worst = latency;
		canvas_free(&expect);
		run_close(&r);
		/* cglab's own figure: its first present (CLOCK_MONOTONIC, ns) after the map. */
		FILE *f = fopen(log, "r");
		long long first_ns = 0;
		if (f && fscanf(f, "%lld", &first_ns) == 1 && first_ns / 1000000 - r.mapped_ms > worst_present)
			worst_present = first_ns / 1000000 - r.mapped_ms;
		if (f)
			fclose(f);
	}
	tempdir_remove(&dir);
	fprintf(stderr,
	        "start %d (%s): %d of %d starts blank; slowest: first present %lld ms, picture read "
	        "back %lld ms after MapNotify\n",
	        i, starts[i].lab ? starts[i].lab : "home", failed, tries, (long long)worst_present,
	        (long long)worst);
	ck_assert_msg(failed == 0, "%d of %d starts never showed the picture without input", failed,
	              tries);
	app_free(a);
	canvas_free(&want);
}
END_TEST

/*
 * On the 16-bit server the window's visual really is 5-6-5 and the picture
 * is the render at that precision, decoded by the test from the masks.
 */
START_TEST(depth16_visual_is_565)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XWindowAttributes wa;
	ck_assert(XGetWindowAttributes(r.dpy, r.win, &wa));
	ck_assert_int_eq(wa.depth, 16);
	ck_assert_uint_eq(wa.visual->red_mask, 0xf800);
	ck_assert_uint_eq(wa.visual->green_mask, 0x07e0);
	ck_assert_uint_eq(wa.visual->blue_mask, 0x001f);
	ck_assert_int_eq(shows_render(&r, "primitives", "", 30000), 0);
	run_close(&r);
}
END_TEST

/* The window manager conventions are set: class, names, pid, protocols. */
START_TEST(wm_properties)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XClassHint cls;
	ck_assert(XGetClassHint(r.dpy, r.win, &cls));
	ck_assert_str_eq(cls.res_name, "cglab");
	ck_assert_str_eq(cls.res_class, "Cglab");
	XFree(cls.res_name);
	XFree(cls.res_class);
	Atom type;
	int format;
	unsigned long n, after;
	unsigned char *data = NULL;
	Atom pid_atom = XInternAtom(r.dpy, "_NET_WM_PID", False);
	ck_assert_int_eq(XGetWindowProperty(r.dpy, r.win, pid_atom, 0, 1, False, AnyPropertyType,
	                                    &type, &format, &n, &after, &data), Success);
	ck_assert_uint_eq(n, 1);
	/* Under a wrapper the pid is the wrapper's process, which execs cglab. */
	ck_assert_int_eq(*(long *)(void *)data, r.pid);
	XFree(data);
	/* The title follows the lab (set once the first frame is drawn). */
	char *name = NULL;
	for (int i = 0; i < 250; i++, xd_sleep_ms(20)) {
		if (name)
			XFree(name);
		name = NULL;
		XFetchName(r.dpy, r.win, &name);
		if (name && strcmp(name, "cglab: Primitives") == 0)
			break;
	}
	ck_assert_str_eq(name, "cglab: Primitives");
	XFree(name);
	Atom *protocols;
	int count;
	ck_assert(XGetWMProtocols(r.dpy, r.win, &protocols, &count));
	ck_assert_int_eq(count, 1);
	ck_assert(protocols[0] == XInternAtom(r.dpy, "WM_DELETE_WINDOW", False));
	XFree(protocols);
	run_close(&r);
}
END_TEST

static TCase *start_case(const char *name, void (*start)(void))
{
	TCase *t = xrun_case(name, start);
	tcase_add_test(t, window_equals_render);
	tcase_add_loop_test(t, every_start_shows_picture, 0, (int)(sizeof starts / sizeof starts[0]));
	return t;
}

/*
 * Stepping with the zoom and the trace table on: the window shows the
 * headless render of the same keys (the Curves demo's construction at its
 * second level; the Transformations lab's first of two matrices).
 */
START_TEST(stepped_window_equals_render)
{
	static const struct {
		const char *lab, *script;
	} runs[] = {
		{"curves", "key z\nkey T\nkey Right\nkey Right\nmotion 5 5\n"},
		{"transform", "key x\nkey r\nkey 3\nkey 0\nkey Return\nkey z\nkey T\nkey Right\n"
		              "motion 5 5\n"},
	};
	for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
		Run r = {0};
		run_start(&r, runs[i].lab, NULL);
		inject(&r, runs[i].lab, runs[i].script);
		long d = shows_render(&r, runs[i].lab, runs[i].script, 30000);
		ck_assert_msg(d == 0, "%s: %ld pixels differ from the headless render", runs[i].lab, d);
		run_close(&r);
	}
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xstart");
	/* depth24 is also run with cglab under valgrind by make check-valgrind. */
	TCase *t = start_case("depth24", xrun_start_24);
	tcase_add_test(t, no_shm_option_equals_render);
	tcase_add_test(t, wm_properties);
	tcase_add_test(t, stepped_window_equals_render);
	suite_add_tcase(s, t);
	suite_add_tcase(s, start_case("no-mit-shm", xrun_start_no_shm));
	t = start_case("depth16", xrun_start_16);
	tcase_add_test(t, depth16_visual_is_565);
	suite_add_tcase(s, t);
	return s;
}
