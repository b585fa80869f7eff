/*
 * graphics.h in a real window, under a private Xvfb: the window shows the
 * same pixels as the headless picture without any flush call, repaints
 * them after being covered, delivers keys (BGI codes) and clicks from the
 * window while stdin stays the program's, WinBGIm's polled mouse
 * (ismouseclick, mousex, mousey, clearmouseclick) and two pages (the
 * active one hidden until setvisualpage) work, and closing the window (or
 * another client destroying it) ends the program with status 0 whatever it
 * is blocked in.  Skips (exit 77) where
 * no Xvfb is installed.
 */

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "cglab/ppm.h"
#include "testutil.h"
#include "xdrive.h"
#include "xvfb.h"

enum { WIN_W = 320, WIN_H = 200 };

static Xvfb server;

static void start_server(void)
{
	if (!xvfb_start(&server, 640, 480, 24, NULL)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
}

static void stop_server(void) { xvfb_stop(&server); }

static const char *program(void)
{
	static char path[1024];
	snprintf(path, sizeof path, "%s/tests/graphics_win",
	         getenv("top_builddir") ? getenv("top_builddir") : ".");
	return path;
}

/* One running program: its window, and pipes to its stdin and from its stdout. */
typedef struct {
	Display *dpy;
	pid_t pid;
	Window win;
	int in_fd, out_fd;
} Prog;

static void start(Prog *p, const char *mode)
{
	p->dpy = XOpenDisplay(server.display);
	ck_assert_ptr_nonnull(p->dpy);
	XSelectInput(p->dpy, DefaultRootWindow(p->dpy), SubstructureNotifyMask);
	XSync(p->dpy, False);
	int in[2], out[2];
	ck_assert_int_eq(pipe(in), 0);
	ck_assert_int_eq(pipe(out), 0);
	p->pid = fork();
	ck_assert_int_ge(p->pid, 0);
	if (p->pid == 0) {
		dup2(in[0], 0);
		dup2(out[1], 1);
		close(in[1]);
		close(out[0]);
		setenv("DISPLAY", server.display, 1);
		unsetenv("CGLAB_GRAPHICS_OUTPUT");
		execl(program(), program(), mode, (char *)NULL);
		_exit(127);
	}
	close(in[0]);
	close(out[1]);
	p->in_fd = in[1];
	p->out_fd = out[0];
	int64_t end = xd_now_ms() + 10000;
	while (xd_now_ms() < end) {
		XEvent ev;
		if (XCheckTypedEvent(p->dpy, MapNotify, &ev)) {
			p->win = ev.xmap.window;
			return;
		}
		xd_sleep_ms(5);
	}
	ck_abort_msg("the program's window never mapped");
}

static int finish(Prog *p, int ms)
{
	int status;
	bool exited = xd_reap(p->pid, ms, &status);
	p->pid = 0;
	ck_assert_msg(exited, "the program did not exit");
	return status;
}

static void stop(Prog *p)
{
	if (p->pid > 0) {
		kill(p->pid, SIGKILL);
		waitpid(p->pid, NULL, 0);
	}
	close(p->in_fd);
	close(p->out_fd);
	XCloseDisplay(p->dpy);
}

/* Reads one line of the program's stdout (up to ms). */
static bool read_line(Prog *p, char *buf, size_t len, int ms)
{
	size_t n = 0;
	int64_t end = xd_now_ms() + ms;
	while (n + 1 < len && xd_now_ms() < end) {
		fd_set rd;
		FD_ZERO(&rd);
		FD_SET(p->out_fd, &rd);
		struct timeval tv = {0, 50000};
		if (select(p->out_fd + 1, &rd, NULL, NULL, &tv) <= 0)
			continue;
		char c;
		if (read(p->out_fd, &c, 1) != 1)
			break;
		if (c == '\n') {
			buf[n] = 0;
			return true;
		}
		buf[n++] = c;
	}
	buf[n] = 0;
	return false;
}

/* The program's next line on stdout is want (within ms). */
static void expect_line_within(Prog *p, const char *want, int ms)
{
	char line[64];
	ck_assert_msg(read_line(p, line, sizeof line, ms), "no line '%s' from the program", want);
	ck_assert_str_eq(line, want);
}

static void expect_line(Prog *p, const char *want) { expect_line_within(p, want, 10000); }

/* The program exits by itself within 10 s, with status code. */
static void expect_exit(Prog *p, int code)
{
	int status = finish(p, 10000);
	ck_assert(WIFEXITED(status));
	ck_assert_int_eq(WEXITSTATUS(status), code);
}

/* The headless picture of the program in mode, its stdin empty: the oracle for the window. */
static void headless_picture_of(const char *mode, Canvas *c)
{
	char dir[] = "/tmp/cglab-xgraphics-XXXXXX";
	ck_assert_ptr_nonnull(mkdtemp(dir));
	char ppm[64];
	snprintf(ppm, sizeof ppm, "%s/out.ppm", dir);
	pid_t pid = fork();
	if (pid == 0) {
		setenv("CGLAB_GRAPHICS_OUTPUT", ppm, 1);
		int null = open("/dev/null", O_RDONLY);
		if (null < 0 || dup2(null, 0) < 0)
			_exit(126);
		execl(program(), program(), mode, (char *)NULL);
		_exit(127);
	}
	int status;
	waitpid(pid, &status, 0);
	ck_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	ck_assert_int_eq(ppm_load(ppm, c), PPM_OK);
	unlink(ppm);
	rmdir(dir);
}

/* The headless picture of the scene alone. */
static void headless_picture(Canvas *c) { headless_picture_of("nowait", c); }

/* Counts pixels of the window that differ from want (24-bit TrueColor server). */
static long differences(Prog *p, const Canvas *want)
{
	XImage *img = XGetImage(p->dpy, p->win, 0, 0, WIN_W, WIN_H, AllPlanes, ZPixmap);
	ck_assert_ptr_nonnull(img);
	long diff = 0;
	for (int y = 0; y < WIN_H; y++)
		for (int x = 0; x < WIN_W; x++)
			diff += ((uint32_t)XGetPixel(img, x, y) & 0xffffffu) !=
			        want->pixels[(size_t)y * (size_t)want->stride + (size_t)x];
	XDestroyImage(img);
	return diff;
}

static long wait_for_picture(Prog *p, const Canvas *want, int ms)
{
	long diff;
	int64_t end = xd_now_ms() + ms;
	while ((diff = differences(p, want)) != 0 && xd_now_ms() < end)
		xd_sleep_ms(20);
	return diff;
}

static void key(Prog *p, KeySym ks)
{
	KeyCode code = XKeysymToKeycode(p->dpy, ks);
	ck_assert(code != 0);
	XTestFakeKeyEvent(p->dpy, code, True, 0);
	XTestFakeKeyEvent(p->dpy, code, False, 0);
	XFlush(p->dpy);
}

/* click_at moves the pointer to (x, y) on the screen and clicks button 1 there. */
static void click_at(Prog *p, int x, int y)
{
	XTestFakeMotionEvent(p->dpy, DefaultScreen(p->dpy), x, y, 0);
	XTestFakeButtonEvent(p->dpy, 1, True, 0);
	XTestFakeButtonEvent(p->dpy, 1, False, 0);
	XFlush(p->dpy);
}

static void close_window(Prog *p) { xd_send_delete(p->dpy, p->win); }

/* start_shown starts the program in mode and waits for the window to show *want, the headless picture. */
static void start_shown(Prog *p, const char *mode, Canvas *want)
{
	headless_picture(want);
	start(p, mode);
	ck_assert_int_eq(wait_for_picture(p, want, 10000), 0);
}

/* exits_by_itself starts the program in mode, its window mapped, and expects it to exit with status 0. */
static void exits_by_itself(const char *mode)
{
	Prog p = {0};
	start(&p, mode);
	expect_exit(&p, 0);
	stop(&p);
}

/* end_at_eof closes the program's stdin, expects it to exit with status 0, and frees the run. */
static void end_at_eof(Prog *p)
{
	close(p->in_fd);
	p->in_fd = -1;
	expect_exit(p, 0);
	stop(p);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * The picture appears while the program blocks in scanf (no delay, getch or
 * kbhit to present it), equals the headless one, survives being covered,
 * and closing the window then ends the program with status 0.
 */
START_TEST(window_shows_and_repaints)
{
	Canvas want;
	Prog p = {0};
	start_shown(&p, "scanf", &want);
	/* Cover the window with a white one, then uncover it: Expose must repaint. */
	Window cover = XCreateSimpleWindow(p.dpy, DefaultRootWindow(p.dpy), 0, 0, WIN_W, WIN_H, 0,
	                                   0, WhitePixel(p.dpy, DefaultScreen(p.dpy)));
	XSetWindowAttributes wa = {.override_redirect = True};
	XChangeWindowAttributes(p.dpy, cover, CWOverrideRedirect, &wa);
	XMapRaised(p.dpy, cover);
	XSync(p.dpy, False);
	xd_sleep_ms(100);
	XDestroyWindow(p.dpy, cover);
	XSync(p.dpy, False);
	ck_assert_int_eq(wait_for_picture(&p, &want, 10000), 0);
	close_window(&p);
	expect_exit(&p, 0);
	stop(&p);
	canvas_free(&want);
}
END_TEST

/* Keys come from the window as BGI codes (arrows: 0 then 72), clicks queue, stdin stays free. */
START_TEST(keys_clicks_and_stdin)
{
	Prog p = {0};
	start(&p, "keys");
	click_at(&p, 50, 60);
	key(&p, XK_a);
	key(&p, XK_Up);
	key(&p, XK_Return);
	key(&p, XK_q);
	static const char *const want[] = {"97", "0", "72", "13", "click 50 60"};
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
		expect_line(&p, want[i]);
	ck_assert_int_eq(write(p.in_fd, "7\n", 2), 2);
	expect_exit(&p, 7);
	stop(&p);
}
END_TEST

/*
 * WinBGIm's polled mouse: ismouseclick sees a queued click, mousex and
 * mousey the pointer where XTest put it, clearmouseclick empties the
 * queue (ismouseclick false, getmouseclick -1 -1), and a motion moves
 * mousex and mousey.  The pointer's y is never its x, and both change
 * ((70, 80), then (120, 30)), so a mousey that returned mousex, or kept
 * the y it first read, fails.
 */
START_TEST(mouse_polled_and_cleared)
{
	Prog p = {0};
	start(&p, "mouse");
	click_at(&p, 70, 80);
	expect_line(&p, "click 1 70 80");
	expect_line(&p, "cleared 0 -1 -1");
	XTestFakeMotionEvent(p.dpy, DefaultScreen(p.dpy), 120, 30, 0);
	XFlush(p.dpy);
	expect_line(&p, "moved 120 30");
	expect_exit(&p, 0);
	stop(&p);
}
END_TEST

/*
 * Two pages in the window: what is drawn on the active page 1 stays
 * hidden, the window showing the visual page 0 (the scene) after a
 * present; setvisualpage(1) then shows page 1 (a green bar on black) with
 * no further call.
 */
START_TEST(pages_in_the_window)
{
	Canvas scene, page1;
	headless_picture(&scene);
	ck_assert(canvas_new(&page1, WIN_W, WIN_H));
	canvas_fill_rect(&page1, (Rect){10, 10, 310, 190}, 0x00aa00);
	Prog p = {0};
	start(&p, "pages");
	expect_line(&p, "hidden");
	ck_assert_int_eq(wait_for_picture(&p, &scene, 10000), 0);
	xd_sleep_ms(200); /* the window thread's presents go on: still the visual page */
	ck_assert_int_eq(differences(&p, &scene), 0);
	ck_assert_int_eq(write(p.in_fd, "\n", 1), 1);
	expect_line(&p, "shown");
	ck_assert_int_eq(wait_for_picture(&p, &page1, 10000), 0);
	end_at_eof(&p);
	canvas_free(&page1);
	canvas_free(&scene);
}
END_TEST

/* Closing the window while the program blocks in getch ends it with status 0. */
START_TEST(close_while_in_getch)
{
	Prog p = {0};
	start(&p, "getch");
	close_window(&p);
	expect_exit(&p, 0);
	stop(&p);
}
END_TEST

/* A program waiting in getch, picture shown, uses no CPU: the window thread sleeps in poll. */
START_TEST(idle_uses_no_cpu)
{
	Canvas want;
	Prog p = {0};
	start_shown(&p, "getch", &want);
	char state;
	long before = test_cpu_ticks(p.pid, &state);
	xd_sleep_ms(1000);
	long after = test_cpu_ticks(p.pid, &state);
	ck_assert_int_ge(before, 0);
	ck_assert_int_eq(after, before);
	stop(&p);
	canvas_free(&want);
}
END_TEST

/* Another client destroying the window ends the program with status 0 too. */
START_TEST(destroyed_by_another_client)
{
	Canvas want;
	Prog p = {0};
	start_shown(&p, "getch", &want);
	XDestroyWindow(p.dpy, p.win);
	XSync(p.dpy, False);
	expect_exit(&p, 0);
	stop(&p);
	canvas_free(&want);
}
END_TEST

/*
 * ... and so does a DestroyNotify that came while the window's thread went
 * from draining its queue to its sleep (graphics_win's "asleep"): the
 * thread must not sleep with the event read but not handled.
 */
START_TEST(destroyed_as_the_thread_sleeps)
{
	exits_by_itself("asleep");
}
END_TEST

/* A program that never waits still maps its window and exits normally at closegraph. */
START_TEST(no_wait_exits_normally)
{
	exits_by_itself("nowait");
}
END_TEST

/*
 * The window tells the session what the lab window does (wmwindow.h): its
 * command line as WM_COMMAND, the host and _NET_WM_PID, and WM_CLASS's
 * instance from $RESOURCE_NAME, a program's -name where it has none.
 */
START_TEST(window_tells_the_session)
{
	setenv("RESOURCE_NAME", "bench7", 1);
	Prog p = {0};
	start(&p, "scanf");
	unsetenv("RESOURCE_NAME");
	char **argv = NULL;
	int argc = 0;
	ck_assert(XGetCommand(p.dpy, p.win, &argv, &argc));
	ck_assert_int_eq(argc, 2);
	ck_assert_str_eq(argv[0], program());
	ck_assert_str_eq(argv[1], "scanf");
	XFreeStringList(argv);
	XClassHint h;
	ck_assert(XGetClassHint(p.dpy, p.win, &h));
	ck_assert_str_eq(h.res_name, "bench7");
	ck_assert_str_eq(h.res_class, "CglabGraphics");
	XFree(h.res_name);
	XFree(h.res_class);
	xd_assert_host_and_pid(p.dpy, p.win, p.pid);
	stop(&p);
}
END_TEST

/* BGI's sixteen colours as the window shows them (the EGA/VGA palette). */
static const uint32_t ega[16] = {
	0x000000, 0x0000aa, 0x00aa00, 0x00aaaa, 0xaa0000, 0xaa00aa, 0xaa5500, 0xaaaaaa,
	0x555555, 0x5555ff, 0x55ff55, 0x55ffff, 0xff5555, 0xff55ff, 0xffff55, 0xffffff,
};

/* What graphics_win's "frames" mode has drawn after frame f: its last pass, k = 300f + 299. */
static void frame_picture(Canvas *c, int f)
{
	int k = f * 300 + 299;
	for (int y = 0; y < WIN_H; y++)
		for (int x = 0; x < WIN_W; x++)
			canvas_put(c, x, y, ega[(x + 3 * y + k) % 16]);
}

/*
 * The program draws without a lock while the window's thread presents
 * every 16 ms from the same pixels: each frame shown at delay(0) is whole
 * and current the moment the program goes on (no pixel of an earlier pass
 * or frame), and a frame drawn with no wait after it at all (the program
 * then blocks reading stdin) still appears whole.  That delay(0) returns
 * only once its present has reached the server is seen by holding a
 * server grab while the program draws a frame: no present can finish
 * then, so no "frame" line may come until the grab ends (a second of
 * silence is asked for; a slower machine only makes the check weaker).
 */
START_TEST(frames_drawn_while_presenting)
{
	Canvas want;
	ck_assert(canvas_new(&want, WIN_W, WIN_H));
	Prog p = {0};
	start(&p, "frames");
	char line[64];
	for (int f = 0; f < 6; f++) {
		if (f > 0) {
			XGrabServer(p.dpy);
			XSync(p.dpy, False);
			ck_assert_int_eq(write(p.in_fd, "\n", 1), 1);
			ck_assert_msg(!read_line(&p, line, sizeof line, 1000),
			              "delay(0) returned before its present was done (frame %d)", f);
			XUngrabServer(p.dpy);
			XSync(p.dpy, False);
		}
		char expect[32];
		snprintf(expect, sizeof expect, "frame %d", f);
		expect_line_within(&p, expect, 30000);
		frame_picture(&want, f);
		long diff = differences(&p, &want);
		ck_assert_msg(diff == 0, "frame %d shown at delay(0): %ld pixels differ", f, diff);
	}
	ck_assert_int_eq(write(p.in_fd, "\n", 1), 1);
	expect_line_within(&p, "drawn", 30000);
	frame_picture(&want, 6);
	ck_assert_int_eq(wait_for_picture(&p, &want, 10000), 0);
	end_at_eof(&p);
	canvas_free(&want);
}
END_TEST

/*
 * A pixel drawn while a present reads the canvas, after the read (the
 * program's graphics_win late: the window's thread draws it from
 * xwin_after_read_hook, which orders the race the same way every run): the
 * present must leave the canvas dirty, so the next delay(0) shows it.  A
 * present that cleared the flag after its read would wipe that pixel's
 * mark and show it never.
 */
START_TEST(store_racing_a_present_is_shown)
{
	Canvas want;
	headless_picture(&want);
	want.pixels[190 * (size_t)want.stride + 300] = ega[13]; /* the late pixel, LIGHTMAGENTA */
	Prog p = {0};
	start(&p, "late");
	expect_line_within(&p, "shown", 30000);
	long diff = differences(&p, &want);
	ck_assert_msg(diff == 0, "the window after delay(0): %ld pixels differ", diff);
	end_at_eof(&p);
	canvas_free(&want);
}
END_TEST

/* Every pixel of c in colour from becomes colour to. */
static void recolour(Canvas *c, uint32_t from, uint32_t to)
{
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] == from)
				c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] = to;
}

/*
 * Mode, palette, DAC and background changes reach the window, each the
 * last change made (graphics_win palettes, after thousands of them made
 * while the window presented): setgraphmode restores the default palette
 * (the scene as the headless run draws it); setpalette(YELLOW, 36) shows
 * the EGA's colour 36 (rgbRGB 100100: 0xff0000) where yellow was;
 * setrgbpalette(36, 0x40, 0x80, 0xc0) the six bits the VGA's DAC keeps,
 * widened (0x41, 0x82, 0xc3); setbkcolor(BLUE) turns the black background
 * 0x0000aa.  A change whose colours the window thread never gets (not
 * published, gfx.h Threads) leaves the window in the colours before it.
 */
START_TEST(palette_changes_reach_the_window)
{
	static const struct {
		const char *line;
		uint32_t from, to;
	} steps[] = {
		{"mode", 0, 0},
		{"palette", 0xffff55u, 0xff0000u},
		{"dac", 0xff0000u, 0x4182c3u},
		{"background", 0x000000u, 0x0000aau},
	};
	Canvas want;
	headless_picture(&want);
	Prog p = {0};
	start(&p, "palettes");
	for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++) {
		expect_line_within(&p, steps[i].line, 30000);
		if (steps[i].from != steps[i].to)
			recolour(&want, steps[i].from, steps[i].to);
		long diff = wait_for_picture(&p, &want, 10000);
		ck_assert_msg(diff == 0, "the window after the %s change: %ld pixels differ",
		              steps[i].line, diff);
		ck_assert_int_eq(write(p.in_fd, "\n", 1), 1);
	}
	end_at_eof(&p);
	canvas_free(&want);
}
END_TEST

/*
 * restorecrtmode closes the window, as the graphics screen went away;
 * setgraphmode(VGALO) maps a new one of VGALO's size, 640x200, showing
 * the scene drawn again, as the headless run's picture has it.
 */
START_TEST(text_screen_closes_the_window)
{
	Canvas want, got;
	headless_picture_of("crtmode", &want);
	ck_assert_int_eq(want.width, 640);
	ck_assert_int_eq(want.height, 200);
	Prog p = {0};
	start(&p, "crtmode");
	Window first = p.win;
	expect_line(&p, "text");
	XEvent ev;
	ck_assert_msg(xd_wait_event(p.dpy, DestroyNotify, first, 10000, &ev),
	              "restorecrtmode left the window");
	ck_assert_int_eq(write(p.in_fd, "\n", 1), 1);
	expect_line(&p, "graphics");
	ck_assert_msg(xd_wait_event(p.dpy, MapNotify, 0, 10000, &ev), "setgraphmode mapped no window");
	p.win = ev.xmap.window;
	XWindowAttributes wa;
	ck_assert(XGetWindowAttributes(p.dpy, p.win, &wa));
	ck_assert_int_eq(wa.width, 640);
	ck_assert_int_eq(wa.height, 200);
	ck_assert(canvas_new(&got, 640, 200));
	long diff = 1;
	for (int64_t end = xd_now_ms() + 10000; diff && xd_now_ms() < end; xd_sleep_ms(20)) {
		xd_read_window(p.dpy, p.win, 640, 200, &got);
		diff = 0;
		for (int y = 0; y < 200; y++)
			for (int x = 0; x < 640; x++)
				diff += got.pixels[y * got.stride + x] != want.pixels[y * want.stride + x];
	}
	ck_assert_msg(diff == 0, "the new window: %ld pixels differ from the headless picture", diff);
	canvas_free(&got);
	canvas_free(&want);
	end_at_eof(&p);
}
END_TEST

Suite *make_suite(void)
{
	xvfb_require();
	signal(SIGPIPE, SIG_IGN);
	Suite *s = suite_create("xgraphics");
	TCase *t = tcase_create("window");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_set_timeout(t, 60);
	tcase_add_test(t, window_shows_and_repaints);
	tcase_add_test(t, keys_clicks_and_stdin);
	tcase_add_test(t, mouse_polled_and_cleared);
	tcase_add_test(t, pages_in_the_window);
	tcase_add_test(t, close_while_in_getch);
	tcase_add_test(t, idle_uses_no_cpu);
	tcase_add_test(t, destroyed_by_another_client);
	tcase_add_test(t, destroyed_as_the_thread_sleeps);
	tcase_add_test(t, no_wait_exits_normally);
	tcase_add_test(t, window_tells_the_session);
	tcase_add_test(t, frames_drawn_while_presenting);
	tcase_add_test(t, store_racing_a_present_is_shown);
	tcase_add_test(t, palette_changes_reach_the_window);
	tcase_add_test(t, text_screen_closes_the_window);
	suite_add_tcase(s, t);
	return s;
}
