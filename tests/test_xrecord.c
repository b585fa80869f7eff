/*
 * --record and Ctrl+S in the real window, under a private Xvfb.  A session
 * is driven through XTest; the window is read back with XGetImage (it must
 * equal the headless render of the injected script), cglab quits with
 * Ctrl+Q, and then `cglab --render --script RECORD` must write the very
 * pixels the window showed.  Skips (exit 77) where no Xvfb is installed.
 */

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <X11/Xlib.h>
#include <X11/XKBlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "app/replay.h"
#include "cglab/ppm.h"
#include "pngdecode.h"
#include "testutil.h"
#include "xdrive.h"
#include "xvfb.h"

enum { SCREEN_W = 1024, SCREEN_H = 768, WIN_W = 640, WIN_H = 480 };

static Xvfb server;
static char dir[256]; /* this test's files: the record, the replay, saved pictures */

static void start_server(void)
{
	if (!xvfb_start(&server, SCREEN_W, SCREEN_H, 24, NULL)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
}
static void stop_server(void) { xvfb_stop(&server); }

static void make_dir(void)
{
	test_make_tmpdir(dir, sizeof dir, "cglab-xrec");
}

static void remove_dir(void)
{
	test_remove_tree(dir);
}

typedef struct {
	Display *dpy;
	pid_t pid;
	Window win;
	int w, h; /* the window's size */
} Run;

/* Runs argv with XDG_PICTURES_DIR set to the test's directory; returns its pid. */
static pid_t spawn(const char *const *argv)
{
	static char env[300];
	snprintf(env, sizeof env, "XDG_PICTURES_DIR=%s", dir);
	const char *const envs[] = {env, NULL};
	return xd_spawn(argv, envs, NULL);
}

/*
 * Starts cglab with the nfirst arguments first (--lab LAB, or --exercise
 * ALGO --seed N), -geometry, --record DIR/rec.txt (and --script script
 * unless NULL) and waits for its window.
 */
static void run_start_with(Run *r, const char *const *first, int nfirst, const char *script)
{
	r->dpy = XOpenDisplay(server.display);
	ck_assert_ptr_nonnull(r->dpy);
	XSelectInput(r->dpy, DefaultRootWindow(r->dpy), SubstructureNotifyMask);
	XSync(r->dpy, False);
	char geometry[32], record[300];
	snprintf(geometry, sizeof geometry, "%dx%d+0+0", WIN_W, WIN_H);
	snprintf(record, sizeof record, "%s/rec.txt", dir);
	const char *argv[16] = {CGLAB_BIN};
	int n = 1;
	for (int i = 0; i < nfirst; i++)
		argv[n++] = first[i];
	const char *const rest[] = {"-display", server.display, "-geometry", geometry, "--record",
	                            record, script ? "--script" : NULL, script, NULL};
	for (size_t i = 0; i < sizeof rest / sizeof rest[0]; i++)
		argv[n++] = rest[i];
	r->pid = spawn(argv);
	XEvent ev;
	ck_assert_msg(xd_wait_event(r->dpy, MapNotify, 0, 10000, &ev), "cglab's window never mapped");
	r->win = ev.xmap.window;
	r->w = WIN_W;
	r->h = WIN_H;
	XSelectInput(r->dpy, r->win, StructureNotifyMask);
}

static void run_start_script(Run *r, const char *lab, const char *script)
{
	const char *const first[] = {"--lab", lab};
	run_start_with(r, first, 2, script);
}

static void run_start(Run *r, const char *lab) { run_start_script(r, lab, NULL); }

static void fake_key(Display *dpy, KeySym ks, bool ctrl)
{
	KeyCode code = XKeysymToKeycode(dpy, ks);
	ck_assert_msg(code != 0, "no keycode for keysym 0x%lx", (unsigned long)ks);
	bool shift = XkbKeycodeToKeysym(dpy, code, 0, 0) != ks;
	KeyCode shift_code = XKeysymToKeycode(dpy, XK_Shift_L);
	KeyCode ctrl_code = XKeysymToKeycode(dpy, XK_Control_L);
	if (shift)
		XTestFakeKeyEvent(dpy, shift_code, True, 0);
	if (ctrl)
		XTestFakeKeyEvent(dpy, ctrl_code, True, 0);
	XTestFakeKeyEvent(dpy, code, True, 0);
	XTestFakeKeyEvent(dpy, code, False, 0);
	if (ctrl)
		XTestFakeKeyEvent(dpy, ctrl_code, False, 0);
	if (shift)
		XTestFakeKeyEvent(dpy, shift_code, False, 0);
}

/* The headless shell after script, in lab, at the window's starting size. */
static App *replay(const char *lab, const char *script, size_t nsteps)
{
	App *a = app_new(WIN_W, WIN_H);
	app_open(a, lab_find(lab));
	Script s;
	char err[256];
	ck_assert_msg(script_parse(script, &s, err, sizeof err), "%s", err);
	size_t n = s.n;
	if (nsteps < n)
		s.n = nsteps;
	ck_assert_msg(replay_script(a, &s, err, sizeof err), "%s", err);
	s.n = n;
	script_free(&s);
	return a;
}

/*
 * Sends a script through XTest as a user would do it: pointer moves, button
 * presses, keys (by keysym), menu choices (a right click, then the item
 * reached with Home and Down, which a menu longer than the screen scrolls
 * to, and Return), and resizes (the window
 * resized by another client, as a window manager would).
 */
static void inject(Run *r, const char *lab, const char *script)
{
	Script s;
	char err[256];
	ck_assert(script_parse(script, &s, err, sizeof err));
	for (size_t i = 0; i < s.n; i++) {
		const Event e = script_event(&s.steps[i]), *ev = &e;
		if (s.steps[i].kind == STEP_MENU) {
			App *a = replay(lab, script, i);
			size_t n;
			const MenuEntry *entries = app_menu(a, &n);
			int idx = app_menu_find(a, s.steps[i].label);
			ck_assert_int_ge(idx, 0);
			int downs = 0; /* Home highlights the first item; each Down the next one */
			for (int k = 0; k < idx; k++)
				downs += entries[k].label != NULL;
			XEvent me;
			XTestFakeButtonEvent(r->dpy, 3, True, 0);
			XTestFakeButtonEvent(r->dpy, 3, False, 0);
			XSync(r->dpy, False);
			ck_assert_msg(xd_wait_event(r->dpy, MapNotify, 0, 10000, &me), "no menu appeared");
			fake_key(r->dpy, XK_Home, false);
			for (int k = 0; k < downs; k++)
				fake_key(r->dpy, XK_Down, false);
			fake_key(r->dpy, XK_Return, false);
			XSync(r->dpy, False);
			ck_assert_msg(xd_wait_event(r->dpy, UnmapNotify, 0, 10000, &me), "the menu stayed");
			app_free(a);
			continue;
		}
		switch (ev->type) {
		case EV_MOTION:
		case EV_PRESS:
		case EV_RELEASE:
			XTestFakeMotionEvent(r->dpy, 0, ev->x, ev->y, 0);
			if (s.steps[i].kind == STEP_CLICK || ev->type == EV_PRESS)
				XTestFakeButtonEvent(r->dpy, (unsigned)ev->button, True, 0);
			if (s.steps[i].kind == STEP_CLICK || ev->type == EV_RELEASE)
				XTestFakeButtonEvent(r->dpy, (unsigned)ev->button, False, 0);
			break;
		case EV_KEY:
			fake_key(r->dpy, ev->key, ev->mods & MOD_CTRL);
			break;
		case EV_RESIZE: {
			XResizeWindow(r->dpy, r->win, (unsigned)ev->width, (unsigned)ev->height);
			XEvent ce;
			ck_assert(xd_wait_event(r->dpy, ConfigureNotify, r->win, 10000, &ce));
			r->w = ev->width;
			r->h = ev->height;
			break;
		}
		default:
			break;
		}
		XSync(r->dpy, False);
	}
	script_free(&s);
}

/* Polls the window until it shows want; returns the differing pixels at the end. */
static long wait_for_picture(Run *r, const Canvas *want, int ms, Canvas *got)
{
	canvas_new(got, r->w, r->h);
	int64_t end = xd_now_ms() + ms;
	long diff;
	for (;;) {
		xd_read_window(r->dpy, r->win, r->w, r->h, got);
		diff = 0;
		for (int i = 0; i < r->w * r->h; i++)
			diff += got->pixels[i] != want->pixels[i];
		if (diff == 0 || xd_now_ms() > end)
			return diff;
		xd_sleep_ms(20);
	}
}

/*
 * Ends the session (with Ctrl+Q, or as a window manager closes it, with
 * WM_DELETE_WINDOW: no input event at all), expects status 0, and renders
 * the record headless into c.  With work not saved the first Quit asks
 * (not recorded), the second quits.
 */
static void quit_and_replay(Run *r, const char *lab, bool ctrl_q, Canvas *c)
{
	if (ctrl_q) {
		fake_key(r->dpy, XK_q, true);
		fake_key(r->dpy, XK_q, true);
		XSync(r->dpy, False);
	} else {
		xd_send_delete_twice(r->dpy, r->win);
	}
	ck_assert_int_eq(xd_wait_exit(r->pid, 10000), 0);
	XCloseDisplay(r->dpy);
	char record[300], out[300];
	snprintf(record, sizeof record, "%s/rec.txt", dir);
	snprintf(out, sizeof out, "%s/replay.ppm", dir);
	const char *argv[] = {CGLAB_BIN, "--render", lab, "--script", record, "-o", out, NULL};
	ck_assert_int_eq(xd_wait_exit(spawn(argv), 60000), 0);
	ck_assert_int_eq(ppm_load(out, c), PPM_OK);
}

/*
 * Renders a headless at its size and polls the window until it shows that
 * picture, into got; the test fails, saying fails, if it does not.
 */
static void expect_window_shows(Run *r, App *a, Canvas *got, const char *fails)
{
	int w, h;
	app_size(a, &w, &h);
	Canvas want;
	canvas_new(&want, w, h);
	app_draw(a, &want);
	ck_assert_msg(wait_for_picture(r, &want, 10000, got) == 0, "%s", fails);
	canvas_free(&want);
}

/* Ends the session as quit_and_replay does; the replayed record must be got, the window's picture. */
static void expect_replay_shows(Run *r, const char *lab, bool ctrl_q, const Canvas *got)
{
	Canvas replayed;
	quit_and_replay(r, lab, ctrl_q, &replayed);
	ck_assert_msg(xd_differences(got, &replayed) == 0,
	              "the replayed record differs from the window");
	canvas_free(&replayed);
}

/* A piece of text the record must hold (kept) or must not, and what its absence (presence) means. */
typedef struct {
	const char *text;
	bool kept;
	const char *says;
} RecordText;

/*
 * expect_record reads the record and asserts each of want's texts (up to
 * the first NULL text) is in it or not, as kept says.
 */
static void expect_record(const RecordText *want)
{
	char record[300], rec[65536];
	snprintf(record, sizeof record, "%s/rec.txt", dir);
	FILE *f = fopen(record, "r");
	ck_assert_ptr_nonnull(f);
	size_t len = fread(rec, 1, sizeof rec - 1, f);
	rec[len] = 0;
	fclose(f);
	for (; want->text; want++)
		ck_assert_msg((strstr(rec, want->text) != NULL) == want->kept, "%s:\n%s", want->says,
		              rec);
}

/* A session recorded and replayed: what is injected where, how it ends, what its record holds. */
typedef struct {
	const char *lab;
	const char *script;
	bool ctrl_q;        /* ended by Ctrl+Q (twice), else by two window manager closes */
	RecordText want[5]; /* up to a NULL text */
} RecordCase;

/*
 * Records rc's script in its lab, checks the window against the headless
 * render of the script, then the replayed record against the window, then
 * the record's texts.
 */
static void record_and_compare(const RecordCase *rc)
{
	make_dir();
	Run r = {0};
	run_start(&r, rc->lab);
	inject(&r, rc->lab, rc->script);
	App *a = replay(rc->lab, rc->script, (size_t)-1);
	Canvas got;
	expect_window_shows(&r, a, &got, "the window differs from the render of the injected script");
	expect_replay_shows(&r, rc->lab, rc->ctrl_q, &got);
	canvas_free(&got);
	app_free(a);
	expect_record(rc->want);
	remove_dir();
}

/* Clicks, a rubber band to the last pointer position, a key and a menu choice replay exactly. */
static const RecordCase lines_case = {
	"lines",
	"motion 100 100\nclick 1 100 100\nmotion 200 150\nmotion 300 200\nclick 1 300 200\n"
	"key d\nmenu Dashed\nclick 1 120 300\nmotion 250 330\nmotion 400 350\n",
	false,
	{{"menu Dashed\n", true, "no menu line in"},
	 {"motion 250 330", false, "a plain motion was kept"},
	 {"motion 400 350\n", true, "the last motion was lost"}},
};

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(record_replays_lines)
{
	record_and_compare(&lines_case);
}
END_TEST

/* A drag (press, motions, release) and a window resize replay exactly. */
static const RecordCase drag_and_resize_case = {
	"curves",
	"click 1 100 300\nclick 1 200 100\nclick 1 400 120\nclick 1 500 320\npress 1 200 100\n"
	"motion 220 140\nmotion 260 200\nrelease 1 260 200\nresize 560 400\nclick 1 520 380\n"
	"motion 30 30\n",
	true,
	{{"motion 220 140\n", true, "a drag's motion was lost"},
	 {"resize 560 400\n", true, "the resize was lost"},
	 {"key ctrl+q", false, "the quit was recorded"},
	 {"motion 30 30\n", true, "the last motion was lost"}},
};

START_TEST(record_replays_drag_and_resize)
{
	record_and_compare(&drag_and_resize_case);
}
END_TEST

/* An animation's ticks are recorded: the paused scene replays to the same frame. */
START_TEST(record_replays_animation)
{
	make_dir();
	Run r = {0};
	run_start(&r, "anim");
	XTestFakeMotionEvent(r.dpy, 0, 320, 200, 0);
	fake_key(r.dpy, XK_3, false);
	XSync(r.dpy, False);
	Canvas got, prev;
	canvas_new(&got, WIN_W, WIN_H);
	canvas_new(&prev, WIN_W, WIN_H);
	/* Pause only once the scene has moved, so that ticks were recorded however slow the machine. */
	xd_sleep_ms(100);
	xd_read_window(r.dpy, r.win, WIN_W, WIN_H, &prev);
	bool moved = false;
	for (int64_t end = xd_now_ms() + 20000; !moved && xd_now_ms() < end; xd_sleep_ms(50)) {
		xd_read_window(r.dpy, r.win, WIN_W, WIN_H, &got);
		moved = memcmp(got.pixels, prev.pixels, (size_t)WIN_W * WIN_H * 4) != 0;
	}
	ck_assert_msg(moved, "the scene never moved");
	fake_key(r.dpy, XK_space, false);
	XSync(r.dpy, False);
	/* Paused: the picture stops changing (five equal reads 100 ms apart). */
	int same = 0;
	for (int64_t end = xd_now_ms() + 20000; same < 5 && xd_now_ms() < end; xd_sleep_ms(100)) {
		xd_read_window(r.dpy, r.win, WIN_W, WIN_H, &got);
		same = memcmp(got.pixels, prev.pixels, (size_t)WIN_W * WIN_H * 4) == 0 ? same + 1 : 0;
		memcpy(prev.pixels, got.pixels, (size_t)WIN_W * WIN_H * 4);
	}
	ck_assert_msg(same == 5, "the paused animation kept changing");
	expect_replay_shows(&r, "anim", false, &got);
	static const RecordText want[] = {
		{"\ntick ", true, "no tick was recorded"},
		{"key space\n", true, "no pause was recorded"},
		{NULL, false, NULL},
	};
	expect_record(want);
	canvas_free(&got);
	canvas_free(&prev);
	remove_dir();
}
END_TEST

/*
 * A record replayed in the window at start-up (--script) shows its picture at
 * the window's size, whatever size it was recorded at; recording that session
 * again gives a record that replays to the same window.
 */
START_TEST(record_replays_in_a_window_of_another_size)
{
	make_dir();
	char script[300];
	snprintf(script, sizeof script, "%s/old.txt", dir);
	FILE *f = fopen(script, "w");
	fputs("resize 300 200\nkey F3\nclick 1 100 100\nclick 1 250 150\nmotion 20 30\n", f);
	fclose(f);
	Run r = {0};
	run_start_script(&r, "lines", script);
	App *a = replay("lines", "resize 300 200\nkey F3\nclick 1 100 100\nclick 1 250 150\n"
	                         "motion 20 30\nresize 640 480\n", (size_t)-1);
	Canvas got;
	expect_window_shows(&r, a, &got, "the window differs from the render of the old record");
	expect_replay_shows(&r, "lines", false, &got);
	canvas_free(&got);
	app_free(a);
	remove_dir();
}
END_TEST


/*
 * A window manager's close that asks in the middle of a drag in Curves is
 * left out of the record, and the rest of the drag is not: its motions and
 * release (which do not answer the question) replay to the point moved.
 */
START_TEST(record_keeps_a_drag_past_a_close_that_asks)
{
	static const char before[] = "click 1 100 300\nclick 1 300 300\npress 1 200 100\n",
	                  after[] = "motion 250 150\nmotion 320 120\nrelease 1 320 120\n";
	make_dir();
	Run r = {0};
	run_start(&r, "curves");
	inject(&r, "curves", before);
	xd_send_delete(r.dpy, r.win);
	App *asked = replay("curves", before, (size_t)-1);
	app_close(asked);
	ck_assert(app_quit_asked(asked));
	Canvas got;
	expect_window_shows(&r, asked, &got, "the window does not show the close's question");
	canvas_free(&got);
	inject(&r, "curves", after);
	char script[256];
	snprintf(script, sizeof script, "%s%s", before, after);
	App *a = replay("curves", script, (size_t)-1);
	expect_window_shows(&r, a, &got, "the window differs from the render of the injected script");
	expect_replay_shows(&r, "curves", false, &got);
	static const RecordText want_record[] = {
		{"motion 320 120\n", true, "the drag after the close was lost"},
		{"release 1 320 120\n", true, "the release after the close was lost"},
		{NULL, false, NULL},
	};
	expect_record(want_record);
	canvas_free(&got);
	app_free(asked);
	app_free(a);
	remove_dir();
}
END_TEST

/* The text of file dir/name into buf (len bytes at most, 0-terminated); the test fails without it. */
static void read_text(const char *name, char *buf, size_t len)
{
	char path[512];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "rb");
	ck_assert_msg(f != NULL, "%s was not written", path);
	size_t n = fread(buf, 1, len - 1, f);
	buf[n] = 0;
	fclose(f);
}

/* Makes dir/name and works there: the directory of the programs started next. */
static void work_in(const char *name)
{
	char path[512];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	ck_assert(mkdir(path, 0700) == 0 || errno == EEXIST);
	ck_assert(chdir(path) == 0);
}

/*
 * An exercise session in the window, recorded and replayed headless: the
 * score line and the answers column are the window's.  Bresenham from
 * (100, 100) to (110, 95) in window pixels: dx = 10, dy = 5 (the line
 * rises), so the exact line is half a pixel up at step 1, a tie (p0 =
 * 2dy - dx = 0), and a whole pixel up at step 2.  The panel's candidates
 * are 1: x + 1, same y and 2: x + 1, y + 1 from the pixel the key plotted
 * last (the diagonal at the tie, p >= 0).  Step 1: 1, the start's row, is
 * right (tie), and that walk goes on with p1 = 0 + 2dy = 10, the
 * diagonal, to the row one up, the key's row: 1 at step 2 is right, and 2
 * is wrong (the hint) first.  p2 = 10 + 2dy - 2dx = 0 in both walks: step
 * 3 with p typed, 0, and 2, right.  p3 = 0 + 2dy - 2dx = -10 < 0: step 4
 * is straight on, and 2, 2 is wrong twice (shown wrong).  Score: 3 of 4
 * right, 1 after a hint.  Ctrl+E exports the table with its answers as
 * cglab-lines-1.csv in the working directory: the window's in win/, the
 * headless replay's of the record in replay/ (the in-process render of
 * the script writes its own in here/).  The two tables must be equal, as
 * the two pictures (the status line with its score among them) are.
 * Right, held while step 5 is asked, only clears Ctrl+E's notice from
 * the status line, so that it shows the score again.
 */
START_TEST(record_replays_an_exercise)
{
	static const char script[] =
		"key b\nclick 1 100 100\nclick 1 110 95\nkey e\nkey 1\nkey 2\nkey 1\n"
		"key p\nkey 0\nkey Return\nkey 2\nkey 2\nkey 2\nkey ctrl+e\nkey Right\nmotion 320 240\n";
	make_dir();
	char cwd[4096];
	ck_assert(getcwd(cwd, sizeof cwd) != NULL);
	Run r = {0};
	work_in("win");
	run_start(&r, "lines");
	inject(&r, "lines", script);
	work_in("here");
	App *a = replay("lines", script, (size_t)-1);
	char st[512];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "exercise: 3 of 4 right, 1 after a hint") != NULL, "%s", st);
	Canvas got, replayed;
	expect_window_shows(&r, a, &got, "the window differs from the render of the injected script");
	work_in("replay");
	quit_and_replay(&r, "lines", true, &replayed);
	ck_assert(chdir(cwd) == 0);
	ck_assert_msg(xd_differences(&got, &replayed) == 0,
	              "the replayed record differs from the window (its score line among it)");
	char window_csv[8192], replayed_csv[8192];
	read_text("win/cglab-lines-1.csv", window_csv, sizeof window_csv);
	read_text("replay/cglab-lines-1.csv", replayed_csv, sizeof replayed_csv);
	ck_assert_msg(strstr(window_csv, "right (tie)") && strstr(window_csv, "right after a hint") &&
	                  strstr(window_csv, " 0 right") && strstr(window_csv, "wrong"),
	              "the window's answers column lacks an answer:\n%s", window_csv);
	ck_assert_msg(!strcmp(window_csv, replayed_csv),
	              "the replayed answers differ from the window's:\n%s\nreplayed:\n%s", window_csv,
	              replayed_csv);
	canvas_free(&got);
	canvas_free(&replayed);
	app_free(a);
	remove_dir();
}
END_TEST

/*
 * cglab --exercise bresenham --seed 7: the window opens in the Lines lab on
 * seed 7's task, from (27, 18) to (26, 30), steep, walked up y: dx = -1,
 * dy = 12, p_0 = 2|dx| - |dy| = -10 < 0: x stays (1); p_1 = -10 + 2 = -8,
 * x stays (answered 2: wrong, then 1 after the hint).  The window is the
 * headless render of the script line and the answers, the record starts
 * with that line, and its replay is the window.
 */
START_TEST(record_replays_a_posed_task)
{
	static const char answers[] = "key 1\nkey 2\nkey 1\nmotion 320 240\n";
	make_dir();
	Run r = {0};
	const char *const first[] = {"--exercise", "bresenham", "--seed", "7"};
	run_start_with(&r, first, 4, NULL);
	inject(&r, "lines", answers);
	char script[256];
	snprintf(script, sizeof script, "exercise bresenham 7\n%s", answers);
	App *a = replay("lines", script, (size_t)-1);
	char st[512];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "2 of 2 right, 1 after a hint") != NULL, "%s", st);
	Canvas got;
	expect_window_shows(&r, a, &got, "the window differs from the render of the posed task");
	expect_replay_shows(&r, "lines", true, &got);
	canvas_free(&got);
	app_free(a);
	const RecordText want[] = {{"\nexercise bresenham 7\n", true, "no exercise line in"},
	                           {NULL, false, NULL}};
	expect_record(want);
	remove_dir();
}
END_TEST

/* Ctrl+S in the window saves, in $XDG_PICTURES_DIR, the picture the window showed. */
START_TEST(ctrl_s_saves_the_window)
{
	make_dir();
	Run r = {0};
	run_start(&r, "lines");
	const char *script = "click 1 100 100\nclick 1 300 200\nmotion 320 240\n";
	inject(&r, "lines", script);
	App *a = replay("lines", script, (size_t)-1);
	Canvas want, got, saved;
	canvas_new(&want, WIN_W, WIN_H);
	app_draw(a, &want);
	ck_assert_int_eq(wait_for_picture(&r, &want, 10000, &got), 0);
	fake_key(r.dpy, XK_s, true);
	XSync(r.dpy, False);
	char path[512] = "";
	for (int64_t end = xd_now_ms() + 10000; !path[0] && xd_now_ms() < end; xd_sleep_ms(20)) {
		DIR *d = opendir(dir);
		struct dirent *e;
		while ((e = readdir(d)) != NULL)
			if (!strncmp(e->d_name, "cglab-lines-", 12))
				snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		closedir(d);
	}
	ck_assert_msg(path[0], "no picture was saved in %s", dir);
	canvas_free(&got);
	quit_and_replay(&r, "lines", false, &got); /* the file is complete once cglab has quit */
	canvas_free(&got);
	png_decode(fopen(path, "rb"), path, DECODE_CRC_DEFAULT, &saved, NULL, 0);
	ck_assert_msg(xd_differences(&want, &saved) == 0, "the saved picture differs from the window");
	canvas_free(&want);
	canvas_free(&saved);
	app_free(a);
	remove_dir();
}
END_TEST

Suite *make_suite(void)
{
	xvfb_require();
	signal(SIGPIPE, SIG_IGN);
	Suite *s = suite_create("xrecord");
	TCase *t = tcase_create("record");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_set_timeout(t, 120);
	tcase_add_test(t, record_replays_lines);
	tcase_add_test(t, record_replays_drag_and_resize);
	tcase_add_test(t, record_replays_animation);
	tcase_add_test(t, record_keeps_a_drag_past_a_close_that_asks);
	tcase_add_test(t, record_replays_in_a_window_of_another_size);
	tcase_add_test(t, ctrl_s_saves_the_window);
	tcase_add_test(t, record_replays_an_exercise);
	tcase_add_test(t, record_replays_a_posed_task);
	suite_add_tcase(s, t);
	return s;
}
