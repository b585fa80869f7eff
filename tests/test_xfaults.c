/*
 * The real window when things go wrong, under a private Xvfb: closed by the
 * window manager (asking first with work not saved) or destroyed by another
 * client, its display gone, killed,
 * resized beyond any memory, out of memory, MIT-SHM refused.  Each ends
 * with the status the manual documents and no shared segment left behind.
 * Skips (exit 77) without Xvfb.
 */

#define _GNU_SOURCE /* prlimit */
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <X11/Xutil.h>

#include "xrun.h"

/*
 * Under AddressSanitizer (this suite is built as cglab is) the allocator
 * reserves its address space up front, so an address-space limit cannot make
 * cglab's allocations fail: the limits case does not run there.
 */
#if defined(__SANITIZE_ADDRESS__)
#define ADDRESS_SPACE_LIMITS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ADDRESS_SPACE_LIMITS 0
#endif
#endif
#ifndef ADDRESS_SPACE_LIMITS
#define ADDRESS_SPACE_LIMITS 1
#endif

/* Waits (generously) until no segment created by pid is left. */
static int segments_left(pid_t pid)
{
	for (int tries = 0; tries < 250 && segments_of(pid) > 0; tries++)
		xd_sleep_ms(20);
	return segments_of(pid);
}

/* Total bytes and the mode bits of pid's segments (-1 if none). */
static long segment_bytes(pid_t pid, long *mode)
{
	FILE *f = fopen("/proc/sysvipc/shm", "r");
	ck_assert_ptr_nonnull(f);
	char line[512];
	long total = -1;
	ck_assert(fgets(line, sizeof line, f) != NULL);
	while (fgets(line, sizeof line, f)) {
		long key, shmid, perms, size, cpid;
		if (sscanf(line, "%ld %ld %lo %ld %ld", &key, &shmid, &perms, &size, &cpid) == 5 &&
		    cpid == pid) {
			total = (total < 0 ? 0 : total) + size;
			*mode = perms;
		}
	}
	fclose(f);
	return total;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* WM_DELETE_WINDOW ends cglab with status 0 and no shared segment left. */
START_TEST(wm_delete_exits_cleanly)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	Canvas want;
	App *a = render("primitives", "", &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	ck_assert_int_eq(segments_of(r.pid), 1); /* MIT-SHM is in use */
	pid_t pid = r.pid;
	run_close(&r);
	ck_assert_int_eq(segments_left(pid), 0);
	canvas_free(&want);
	app_free(a);
}
END_TEST

/*
 * The first X error while the question is awaited (0: none).  Xlib calls its
 * handler from inside a request, so the handler only records the error and
 * returns: the test fails once Xlib has returned and the old handler is back,
 * since leaving Xlib by a longjmp (ck_abort_msg under CK_FORK=no) would leave
 * the connection in an undefined state.
 */
static int awaited_error;

static int record_error(Display *dpy, XErrorEvent *e)
{
	(void)dpy;
	if (!awaited_error)
		awaited_error = e->error_code;
	return 0;
}

/*
 * wait_for_picture of the question.  An X error reading the window (which
 * stops wait_for_picture's polls) means the window has gone, so cglab quit at
 * the first close instead of asking: that is said, with how cglab ended,
 * where Xlib's default handler would only end the test with status 1.
 */
static long wait_for_asked(Run *r, Canvas *want)
{
	awaited_error = 0;
	int (*old)(Display *, XErrorEvent *) = XSetErrorHandler(record_error);
	long diff = wait_for_picture(r, want, 30000);
	XSync(r->dpy, False);
	XSetErrorHandler(old);
	if (awaited_error) {
		int status = run_wait(r, 120000);
		ck_abort_msg("the window vanished before the question was seen (X error %d reading it): "
		             "cglab %s %d at the first close instead of asking",
		             awaited_error, WIFEXITED(status) ? "exited with status" : "was killed by signal",
		             WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
	}
	return diff;
}

/*
 * The window manager's close with work not saved asks, as Ctrl+Q does: the
 * window shows what the headless shell shows after the same clicks and a
 * close (app_close: the question in the status line), and cglab goes on; a
 * second close quits with status 0.
 */
START_TEST(wm_delete_asks_with_unsaved_work)
{
	static const char *const line = "click 1 100 100\nclick 1 300 200\n";
	Run r = {0};
	run_start(&r, "lines", NULL);
	inject(&r, "lines", line);
	Canvas want;
	App *a = render("lines", line, &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	run_send_delete(&r);
	app_close(a);
	ck_assert(app_quit_asked(a));
	app_draw(a, &want);
	ck_assert_msg(wait_for_asked(&r, &want) == 0, "the window does not show the question");
	ck_assert_msg(waitpid(r.pid, NULL, WNOHANG) == 0, "cglab ended after showing the question");
	run_send_delete(&r);
	run_expect_exit(run_wait(&r, 120000), 0, "closed again after the question");
	canvas_free(&want);
	app_free(a);
	run_release(&r);
}
END_TEST

/* Another client destroying the window (xdotool windowclose): status 0, nothing left. */
START_TEST(destroyed_by_other_client_exits_zero)
{
	Run r = {0};
	run_start(&r, "anim", NULL); /* animating: puts are in flight when it goes */
	xd_sleep_ms(300);
	ck_assert_int_eq(segments_of(r.pid), 1);
	pid_t pid = r.pid;
	XDestroyWindow(r.dpy, r.win);
	XSync(r.dpy, False);
	int status = run_wait(&r, 120000);
	char err[1024];
	read_stderr(&r, err, sizeof err);
	run_expect_exit(status, 0, "window destroyed by another client");
	ck_assert_msg(err[0] == 0, "stderr: %s", err);
	ck_assert_int_eq(segments_left(pid), 0);
	run_release(&r);
}
END_TEST

/* The display going away: one line, exit status 1, no core dump. */
START_TEST(display_gone_exits_one)
{
	Xvfb own;
	ck_assert(xvfb_start(&own, 800, 600, 24, NULL));
	Xvfb saved = xrun_server;
	xrun_server = own;
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XCloseDisplay(r.dpy);
	r.dpy = NULL;
	xvfb_stop(&own);
	xrun_server = saved;
	int status = run_wait(&r, 120000);
	run_expect_exit(status, 1, "display gone");
	char err[1024];
	read_stderr(&r, err, sizeof err);
	ck_assert_msg(strstr(err, "lost the connection to display") != NULL, "stderr: %s", err);
	ck_assert_ptr_eq(strchr(err, '\n'), err + strlen(err) - 1); /* one line */
	run_release(&r);
}
END_TEST

/* No display at all: one line naming it and suggesting --render; status 1. */
START_TEST(no_display_exits_one)
{
	Run r = {0};
	const char *argv[] = {"cglab", "-display", ":4095", NULL};
	run_spawn(&r, argv);
	run_expect_exit(run_wait(&r, 120000), 1, "no display");
	char err[1024];
	read_stderr(&r, err, sizeof err);
	ck_assert_msg(strstr(err, "cannot open display ':4095'") && strstr(err, "--render"), "%s", err);
	run_release(&r);
}
END_TEST

/* Resizing the window to 1x1 and to 4096x4096 and back: no crash, right pixels. */
START_TEST(extreme_resizes)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	XResizeWindow(r.dpy, r.win, 1, 1);
	XSync(r.dpy, False);
	xd_sleep_ms(100);
	XResizeWindow(r.dpy, r.win, 4096, 4096);
	XSync(r.dpy, False);
	xd_sleep_ms(300);
	XResizeWindow(r.dpy, r.win, WIN_W, WIN_H);
	XSync(r.dpy, False);
	ck_assert_int_eq(shows_render(&r, "primitives", "", 30000), 0);
	run_close(&r);
}
END_TEST

/*
 * A 32767x32767 window: the picture is drawn at the screen's size (the
 * cap), in a segment no larger than the screen (in rows of the window
 * canvas's stride, canvas_window_stride), shown in the window's
 * top-left with black beyond it; shrunk back, the window is right again.
 */
START_TEST(huge_window_draws_screen_size)
{
	Run r = {0};
	run_start(&r, "primitives", NULL);
	ck_assert_int_eq(shows_render(&r, "primitives", "", 30000), 0);
	XResizeWindow(r.dpy, r.win, 32767, 32767);
	XSync(r.dpy, False);
	ck_assert_int_eq(shows_render_size(&r, "primitives", "", SCREEN_W, SCREEN_H, 10000), 0);
	long mode = 0;
	long bytes = segment_bytes(r.pid, &mode);
	ck_assert_msg(bytes > 0 && bytes <= (long)canvas_window_stride(SCREEN_W) * SCREEN_H * 4,
	              "a %ld-byte segment for a %dx%d screen", bytes, SCREEN_W, SCREEN_H);
	XResizeWindow(r.dpy, r.win, WIN_W, WIN_H);
	XSync(r.dpy, False);
	ck_assert_int_eq(shows_render(&r, "primitives", "", 10000), 0);
	run_close(&r);
}
END_TEST

/* Bytes of address space pid has now (VmSize). */
static long address_space(pid_t pid)
{
	char path[64], line[256];
	snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
	FILE *f = fopen(path, "r");
	ck_assert_ptr_nonnull(f);
	long kb = -1;
	while (fgets(line, sizeof line, f))
		if (sscanf(line, "VmSize: %ld kB", &kb) == 1)
			break;
	fclose(f);
	ck_assert_int_gt(kb, 0);
	return kb * 1024;
}

/*
 * Out of memory for a larger picture (its address space limited to what it
 * has plus 1 MiB, as `ulimit -v` would): cglab keeps its picture and says so
 * in the status line and on stderr, the rest of the window is black, MIT-SHM
 * stays in use; with memory back the next resize takes.
 */
START_TEST(allocation_failure_keeps_session)
{
	const bool shm = _i == 0;
	Run r = {0};
	run_start(&r, "lines", shm ? NULL : "--no-shm");
	Canvas want;
	App *a = render("lines", "", &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	struct rlimit old, tight;
	ck_assert_int_eq(prlimit(r.pid, RLIMIT_AS, NULL, &old), 0);
	tight = old;
	tight.rlim_cur = (rlim_t)address_space(r.pid) + (1 << 20);
	ck_assert_int_eq(prlimit(r.pid, RLIMIT_AS, &tight, NULL), 0);
	enum { BIG_W = 1000, BIG_H = 700 }; /* 2.7 MiB a picture: more than is left */
	XResizeWindow(r.dpy, r.win, BIG_W, BIG_H);
	XSync(r.dpy, False);
	/* The old picture, but for its status line; black beyond it. */
	Canvas got;
	ck_assert(canvas_new(&got, BIG_W, BIG_H));
	quantise(&r, &want);
	long same = -1, status_diff = 0, margin = 0;
	for (int tries = 0; tries < 250; tries++, xd_sleep_ms(20)) {
		read_window(&r, &got);
		same = status_diff = margin = 0;
		for (int y = 0; y < BIG_H; y++)
			for (int x = 0; x < BIG_W; x++) {
				uint32_t p = got.pixels[y * BIG_W + x];
				if (x >= WIN_W || y >= WIN_H)
					margin += p != 0;
				else if (y >= WIN_H - 16)
					status_diff += p != want.pixels[y * WIN_W + x];
				else
					same += p == want.pixels[y * WIN_W + x];
			}
		if (status_diff > 0 && margin == 0 && same == (long)WIN_W * (WIN_H - 16))
			break;
	}
	ck_assert_msg(same == (long)WIN_W * (WIN_H - 16), "the picture changed (%ld same)", same);
	ck_assert_msg(status_diff > 0, "no message in the status line");
	ck_assert_msg(margin == 0, "%ld pixels beyond the picture are not black", margin);
	ck_assert_int_eq(waitpid(r.pid, NULL, WNOHANG), 0); /* the session goes on */
	ck_assert_int_eq(segments_of(r.pid), shm ? 1 : 0);
	canvas_free(&want);
	app_free(a);
	/* Memory back: the next resize gets its picture, still through MIT-SHM. */
	ck_assert_int_eq(prlimit(r.pid, RLIMIT_AS, &old, NULL), 0);
	XResizeWindow(r.dpy, r.win, BIG_W - 1, BIG_H);
	XSync(r.dpy, False);
	a = render_size("lines", "", BIG_W - 1, BIG_H, &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	ck_assert_int_eq(segments_of(r.pid), shm ? 1 : 0);
	canvas_free(&want);
	canvas_free(&got);
	app_free(a);
	pid_t pid = r.pid;
	run_send_delete_twice(&r);
	int status = run_wait(&r, 120000);
	char err[1024];
	read_stderr(&r, err, sizeof err);
	run_expect_exit(status, 0, "closed after running out of memory");
	ck_assert_msg(strstr(err, "not enough memory for a 1000x700 picture") != NULL, "stderr: %s",
	              err);
	ck_assert_msg(strstr(err, "MIT-SHM") == NULL, "MIT-SHM was blamed: %s", err);
	ck_assert_int_eq(segments_left(pid), 0);
	run_release(&r);
}
END_TEST

/* SIGTERM and SIGINT end cglab (their default action) without leaving its segment. */
START_TEST(signals_leave_no_segment)
{
	static const int sigs[3] = {SIGTERM, SIGINT, SIGKILL};
	for (int k = 0; k < 3; k++) {
		Run r = {0};
		run_start(&r, "primitives", NULL);
		Canvas want;
		App *a = render("primitives", "", &want);
		ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
		ck_assert_int_eq(segments_of(r.pid), 1); /* MIT-SHM is in use: one segment */
		pid_t pid = r.pid;
		kill(r.pid, sigs[k]);
		int status;
		ck_assert_int_eq(waitpid(r.pid, &status, 0), r.pid);
		r.pid = 0;
		ck_assert_msg(WIFSIGNALED(status) && WTERMSIG(status) == sigs[k],
		              "signal %d: status 0x%x", sigs[k], status);
		/* The server detaches it when it notices the client is gone. */
		ck_assert_msg(segments_left(pid) == 0, "signal %d left a segment", sigs[k]);
		canvas_free(&want);
		app_free(a);
		run_release(&r);
	}
}
END_TEST

/*
 * Killed just before asking the server to attach (cglab stopped there by
 * the fault library, as a hung server would hold it): the segment is
 * already marked for removal, so it goes with the process.
 */
START_TEST(kill_before_attach_leaves_no_segment)
{
	Run r = {.fault = "stop-in-attach"};
	const char *argv[] = {"cglab", "-display", xrun_server.display, "--lab", "lines", NULL};
	run_spawn(&r, argv);
	char state = '?';
	for (int tries = 0; tries < 3000 && state != 'T'; tries++, xd_sleep_ms(20))
		if (test_cpu_ticks(r.pid, &state) < 0)
			break;
	ck_assert_msg(state == 'T', "cglab never reached XShmAttach (state %c)", state);
	long mode = 0;
	ck_assert_int_gt(segment_bytes(r.pid, &mode), 0);
	ck_assert_msg(mode & 01000, "the segment is not marked for removal (mode %lo)", mode);
	pid_t pid = r.pid;
	kill(r.pid, SIGKILL);
	int status;
	ck_assert_int_eq(waitpid(r.pid, &status, 0), r.pid);
	r.pid = 0;
	ck_assert(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
	ck_assert_msg(segments_left(pid) == 0, "SIGKILL before the attach left a segment");
	run_release(&r);
}
END_TEST

/*
 * MIT-SHM attach refused by the server (the fault library names a segment
 * the server cannot attach, as for a client in another IPC namespace):
 * cglab falls back to XPutImage with one informative line, shows the right
 * picture and leaves no segment.
 */
START_TEST(shm_attach_refused_falls_back)
{
	static const char *const scene = "click 1 100 100\nclick 1 300 200\nmotion 333 222\n";
	Run r = {.fault = "shm-refuse"};
	run_start(&r, "lines", NULL);
	inject(&r, "lines", scene);
	Canvas want;
	App *a = render("lines", scene, &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 30000), 0);
	ck_assert_int_eq(segments_of(r.pid), 0);
	run_send_delete_twice(&r);
	int status = run_wait(&r, 120000);
	char err[1024];
	read_stderr(&r, err, sizeof err);
	run_expect_exit(status, 0, "closed after MIT-SHM was refused");
	ck_assert_msg(strstr(err, "MIT-SHM unavailable") != NULL, "stderr: %s", err);
	ck_assert_ptr_eq(strchr(err, '\n'), err + strlen(err) - 1); /* one line */
	canvas_free(&want);
	app_free(a);
	run_release(&r);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xfaults");
	/* depth24 is also run with cglab under valgrind by make check-valgrind. */
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, wm_delete_exits_cleanly);
	tcase_add_test(t, wm_delete_asks_with_unsaved_work);
	tcase_add_test(t, destroyed_by_other_client_exits_zero);
	tcase_add_test(t, display_gone_exits_one);
	tcase_add_test(t, no_display_exits_one);
	tcase_add_test(t, extreme_resizes);
	tcase_add_test(t, huge_window_draws_screen_size);
	tcase_add_test(t, signals_leave_no_segment);
	tcase_add_test(t, kill_before_attach_leaves_no_segment);
	tcase_add_test(t, shm_attach_refused_falls_back);
	suite_add_tcase(s, t);
	/* limits: an address-space limit, which valgrind's own memory would break. */
	if (ADDRESS_SPACE_LIMITS) {
		t = xrun_case("limits", xrun_start_24);
		tcase_add_loop_test(t, allocation_failure_keeps_session, 0, 2);
		suite_add_tcase(s, t);
	} else {
		printf("limits case not run: under AddressSanitizer an address-space limit "
		       "cannot make allocations fail\n");
	}
	return s;
}
