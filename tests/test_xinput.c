/*
 * Input, time and sleep in the real window under a private Xvfb: Ctrl+Q
 * ends cglab with status 0, an idle or paused window uses no CPU, an
 * animation advances and stops its clock while the window is hidden
 * (unmapped or fully obscured), and abuse leaves it working.  Skips (exit
 * 77) without Xvfb.
 */

#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "xrun.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Ctrl+Q in a lab and q on the home screen end cglab with status 0. */
START_TEST(ctrl_q_exits_zero)
{
	Run r = {0};
	run_start(&r, "anim", NULL);
	fake_key(r.dpy, 'q', MOD_CTRL);
	XSync(r.dpy, False);
	run_expect_exit(run_wait(&r, 120000), 0, "Ctrl+Q");
	run_release(&r);
	const char *home[] = {NULL};
	run_start_argv(&r, home);
	fake_key(r.dpy, 'q', 0);
	XSync(r.dpy, False);
	run_expect_exit(run_wait(&r, 120000), 0, "q on the home screen");
	run_release(&r);
}
END_TEST

/* While nothing animates cglab sleeps: no CPU time and no wake-up in half a second. */
START_TEST(idle_uses_no_cpu)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	Canvas want;
	App *a = render("primitives", "", &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	char state = '?';
	long before = test_cpu_ticks(r.pid, &state), woke = wakeups(r.pid);
	xd_sleep_ms(500);
	long after = test_cpu_ticks(r.pid, &state);
	ck_assert_int_ge(before, 0);
	ck_assert_int_eq(after, before);
	ck_assert_int_eq(wakeups(r.pid), woke);
	ck_assert_msg(state == 'S', "cglab is in state %c while idle", state);
	canvas_free(&want);
	app_free(a);
	run_close(&r);
}
END_TEST

/* Starts the boat animation with a frame log; *log names the log. */
static void start_boat(Run *r, TempDir *d, char *log, size_t len)
{
	char script[320];
	tempdir_make(d);
	tempdir_file(d, "boat.txt", "key 3\n", script, sizeof script);
	tempdir_file(d, "frames.log", NULL, log, len);
	const char *args[] = {"--script", script, "--frame-log", log, NULL};
	run_start_args(r, "anim", args);
}

/* Waits until the frame log has grown by more than n frames past from. */
static bool frames_grow(const char *log, long from, long n)
{
	for (int i = 0; i < 250; i++, xd_sleep_ms(20))
		if (count_lines(log) > from + n)
			return true;
	return false;
}

/*
 * While a scene animates the window's frames advance (the frame log grows and
 * the pixels change); paused, the process sleeps: no frames, no CPU time.
 */
START_TEST(animation_advances_then_sleeps)
{
	TempDir d;
	char log[320];
	Run r = {0};
	start_boat(&r, &d, log, sizeof log);
	Canvas a, b;
	ck_assert(canvas_new(&a, WIN_W, WIN_H));
	ck_assert(canvas_new(&b, WIN_W, WIN_H));
	ck_assert(frames_grow(log, 0, 2));
	read_window(&r, &a);
	ck_assert(frames_grow(log, count_lines(log), 10));
	read_window(&r, &b);
	ck_assert_int_ne(memcmp(a.pixels, b.pixels, (size_t)WIN_W * WIN_H * 4), 0);
	fake_key(r.dpy, ' ', 0);
	XSync(r.dpy, False);
	xd_sleep_ms(300);
	long frames = count_lines(log);
	char state = '?';
	long before = test_cpu_ticks(r.pid, &state);
	xd_sleep_ms(600);
	long after = test_cpu_ticks(r.pid, &state);
	ck_assert_int_eq(after, before);
	ck_assert_msg(state == 'S', "state %c while paused", state);
	ck_assert_int_le(count_lines(log), frames + 1);
	canvas_free(&a);
	canvas_free(&b);
	run_close(&r);
	tempdir_remove(&d);
}
END_TEST

/*
 * Measures 600 ms of a hidden window: no frame and at most one wake-up
 * (an animating window wakes 36 times in that time at 60 Hz).
 */
static void expect_asleep(Run *r, const char *log, const char *why)
{
	xd_sleep_ms(200); /* let the frame in flight, if any, land */
	long frames = count_lines(log), woke = wakeups(r->pid);
	xd_sleep_ms(600);
	long more = wakeups(r->pid) - woke, drawn = count_lines(log) - frames;
	ck_assert_msg(drawn == 0 && more <= 1, "%s: %ld frames and %ld wake-ups in 600 ms", why,
	              drawn, more);
}

/* Unmapped, an animating window stops its clock; mapped again, it resumes. */
START_TEST(unmapped_window_stops_clock)
{
	TempDir d;
	char log[320];
	Run r = {0};
	start_boat(&r, &d, log, sizeof log);
	ck_assert(frames_grow(log, 0, 5));
	XEvent ev;
	XUnmapWindow(r.dpy, r.win);
	XSync(r.dpy, False);
	ck_assert(xd_wait_event(r.dpy, UnmapNotify, r.win, 5000, &ev));
	expect_asleep(&r, log, "unmapped");
	XMapWindow(r.dpy, r.win);
	XSync(r.dpy, False);
	ck_assert(xd_wait_event(r.dpy, MapNotify, r.win, 5000, &ev));
	ck_assert_msg(frames_grow(log, count_lines(log), 5), "no frames after mapping again");
	run_close(&r);
	tempdir_remove(&d);
}
END_TEST

/* Fully covered by another window, it stops its clock; uncovered, it resumes. */
START_TEST(obscured_window_stops_clock)
{
	TempDir d;
	char log[320];
	Run r = {0};
	start_boat(&r, &d, log, sizeof log);
	ck_assert(frames_grow(log, 0, 5));
	XSetWindowAttributes wa = {.override_redirect = True, .background_pixel = 0};
	Window cover = XCreateWindow(r.dpy, DefaultRootWindow(r.dpy), 0, 0, WIN_W + 20, WIN_H + 20,
	                             0, CopyFromParent, InputOutput, CopyFromParent,
	                             CWOverrideRedirect | CWBackPixel, &wa);
	XMapRaised(r.dpy, cover);
	XSync(r.dpy, False);
	expect_asleep(&r, log, "fully obscured");
	XDestroyWindow(r.dpy, cover);
	XSync(r.dpy, False);
	ck_assert_msg(frames_grow(log, count_lines(log), 5), "no frames once uncovered");
	run_close(&r);
	tempdir_remove(&d);
}
END_TEST

/*
 * Abuse: the window resized rapidly for two seconds while animating, the
 * menu opened and closed during the animation, a key held down (auto-repeat
 * as 300 presses): cglab survives and then shows the right picture.
 */
START_TEST(abuse_survives)
{
	TempDir d;
	char script[320];
	tempdir_make(&d);
	tempdir_file(&d, "s.txt", "key 5\n", script, sizeof script);
	Run r = {0};
	const char *args[] = {"--script", script, NULL};
	run_start_args(&r, "anim", args);
	int64_t end = xd_now_ms() + 2000;
	for (int k = 0; xd_now_ms() < end; k++) {
		XResizeWindow(r.dpy, r.win, (unsigned)(1 + (k * 97) % 1500), (unsigned)(1 + (k * 61) % 1000));
		XSync(r.dpy, False);
		xd_sleep_ms(5);
	}
	XResizeWindow(r.dpy, r.win, WIN_W, WIN_H);
	XTestFakeMotionEvent(r.dpy, 0, 200, 150, 0);
	for (int k = 0; k < 10; k++) {
		XTestFakeButtonEvent(r.dpy, 3, True, 0);
		XTestFakeButtonEvent(r.dpy, 3, False, 0);
		XSync(r.dpy, False);
		xd_sleep_ms(30);
		fake_key(r.dpy, XK_Escape, 0);
		XSync(r.dpy, False);
	}
	for (int k = 0; k < 300; k++)
		fake_key(r.dpy, '+', 0);
	fake_key(r.dpy, ' ', 0); /* pause, so the picture stands still */
	XSync(r.dpy, False);
	xd_sleep_ms(300);
	ck_assert_int_eq(waitpid(r.pid, NULL, WNOHANG), 0); /* still running */
	/* Paused, the window shows a steady frame, redrawn on Expose: read it twice. */
	Canvas a, b;
	ck_assert(canvas_new(&a, WIN_W, WIN_H));
	ck_assert(canvas_new(&b, WIN_W, WIN_H));
	read_window(&r, &a);
	xd_sleep_ms(200);
	read_window(&r, &b);
	ck_assert_int_eq(memcmp(a.pixels, b.pixels, (size_t)WIN_W * WIN_H * 4), 0);
	long lit = 0;
	for (int i = 0; i < WIN_W * WIN_H; i++)
		lit += a.pixels[i] != 0x050505 && a.pixels[i] != 0;
	ck_assert_int_gt(lit, 1000);
	canvas_free(&a);
	canvas_free(&b);
	run_close(&r);
	tempdir_remove(&d);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xinput");
	/* depth24 is also run with cglab under valgrind by make check-valgrind. */
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, ctrl_q_exits_zero);
	suite_add_tcase(s, t);
	/* timing: sleeping and pacing, which a slowing tool would distort. */
	t = xrun_case("timing", xrun_start_24);
	tcase_add_test(t, idle_uses_no_cpu);
	tcase_add_test(t, animation_advances_then_sleeps);
	tcase_add_test(t, unmapped_window_stops_clock);
	tcase_add_test(t, obscured_window_stops_clock);
	tcase_add_test(t, abuse_survives);
	suite_add_tcase(s, t);
	return s;
}
