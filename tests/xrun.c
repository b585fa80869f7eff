#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <X11/XKBlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

#include "labutil.h"
#include "xrun.h"

Xvfb xrun_server;

static void start_with(int depth, const char *const *extra)
{
	if (!xvfb_start(&xrun_server, SCREEN_W, SCREEN_H, depth, extra)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
}

void xrun_start_24(void) { start_with(24, NULL); }
void xrun_start_16(void) { start_with(16, NULL); }
void xrun_start_no_shm(void)
{
	static const char *const args[] = {"-extension", "MIT-SHM", NULL};
	start_with(24, args);
}
void xrun_stop_server(void) { xvfb_stop(&xrun_server); }

TCase *xrun_case(const char *name, void (*start)(void))
{
	TCase *t = tcase_create(name);
	tcase_add_unchecked_fixture(t, start, xrun_stop_server);
	/* Generous: the runs under valgrind take seconds each. */
	tcase_set_timeout(t, 600);
	return t;
}

void xrun_skip_without_xvfb(void)
{
	if (!xvfb_available()) {
		printf("SKIP: no Xvfb installed\n");
		exit(77);
	}
	signal(SIGPIPE, SIG_IGN);
}

/*
 * The child's environment for the faults asked for (fault, and CGLAB_PLANT's),
 * planted through the test-only library; NULL when none is.
 */
static const char *const *plant(const char *fault)
{
	static char faults[256];
	static const char *env[4];
	const char *extra = getenv("CGLAB_PLANT");
	if ((!fault || !*fault) && (!extra || !*extra))
		return NULL;
	snprintf(faults, sizeof faults, "CGLAB_FAULT=%s%s%s", fault ? fault : "",
	         fault && extra ? "," : "", extra ? extra : "");
	env[0] = faults;
	env[1] = "LD_PRELOAD=" CGLAB_FAULT_LIB;
	/* Under --enable-sanitizers the fault library is loaded before libasan. */
	env[2] = "ASAN_OPTIONS=verify_asan_link_order=0";
	env[3] = NULL;
	return env;
}

void run_spawn(Run *r, const char *const *args)
{
	const char *argv[48] = {0};
	int argc = 0;
	/* CGLAB_WRAPPER (say "valgrind --error-exitcode=99") runs cglab under a tool. */
	static char wrapper[512];
	const char *w = getenv("CGLAB_WRAPPER");
	if (w && *w) {
		snprintf(wrapper, sizeof wrapper, "%s", w);
		for (char *tok = strtok(wrapper, " "); tok && argc < 24; tok = strtok(NULL, " "))
			argv[argc++] = tok;
	}
	argv[argc++] = CGLAB_BIN;
	for (int i = 1; args[i] && argc < 47; i++)
		argv[argc++] = args[i];
	r->pid = xd_spawn(argv, plant(r->fault), &r->err_fd);
}

void run_start_argv(Run *r, const char *const *args)
{
	r->dpy = XOpenDisplay(xrun_server.display);
	ck_assert_ptr_nonnull(r->dpy);
	XSelectInput(r->dpy, DefaultRootWindow(r->dpy), SubstructureNotifyMask);
	XSync(r->dpy, False);
	const char *argv[40] = {"cglab", "-display", xrun_server.display};
	int argc = 3;
	for (int i = 0; args[i] && argc < 39; i++)
		argv[argc++] = args[i];
	run_spawn(r, argv);
	XEvent ev;
	/* Long enough for a start under valgrind. */
	ck_assert_msg(xd_wait_event(r->dpy, MapNotify, 0, 60000, &ev), "cglab's window never mapped");
	r->mapped_ms = xd_now_ms();
	r->win = ev.xmap.window;
}

void run_start_args(Run *r, const char *lab, const char *const *extra)
{
	static char geometry[32];
	snprintf(geometry, sizeof geometry, "%dx%d+0+0", WIN_W, WIN_H);
	const char *argv[16] = {"-geometry", geometry, "--lab", lab};
	int argc = 4;
	for (int i = 0; extra && extra[i] && argc < 12; i++)
		argv[argc++] = extra[i];
	run_start_argv(r, argv);
}

void run_start(Run *r, const char *lab, const char *extra)
{
	const char *args[2] = {extra, NULL};
	run_start_args(r, lab, args);
}

int run_wait(Run *r, int ms)
{
	int status;
	bool exited = xd_reap(r->pid, ms, &status);
	r->pid = 0;
	ck_assert_msg(exited, "cglab did not exit within %d ms", ms);
	return status;
}

void run_expect_exit(int status, int want, const char *how)
{
	ck_assert_msg(!WIFSIGNALED(status), "%s: cglab was killed by signal %d (%s)", how,
	              WTERMSIG(status), strsignal(WTERMSIG(status)));
	ck_assert_msg(WIFEXITED(status), "%s: cglab did not exit (status 0x%x)", how, status);
	ck_assert_msg(WEXITSTATUS(status) == want, "%s: cglab exited %d, expected %d%s", how,
	              WEXITSTATUS(status), want,
	              WEXITSTATUS(status) == 99 ? " (99: valgrind found a memory error)" : "");
}

void run_send_delete(Run *r) { xd_send_delete(r->dpy, r->win); }

void run_send_delete_twice(Run *r) { xd_send_delete_twice(r->dpy, r->win); }

void run_release(Run *r)
{
	if (r->pid > 0) {
		kill(r->pid, SIGKILL);
		waitpid(r->pid, NULL, 0);
		r->pid = 0;
	}
	if (r->err_fd >= 0)
		close(r->err_fd);
	r->err_fd = -1;
	if (r->dpy)
		XCloseDisplay(r->dpy);
	r->dpy = NULL;
}

void run_close(Run *r)
{
	if (r->pid > 0) {
		run_send_delete_twice(r);
		int status = run_wait(r, 120000);
		if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
			char err[4096];
			read_stderr(r, err, sizeof err);
			fprintf(stderr, "cglab's stderr:\n%s", err);
		}
		run_expect_exit(status, 0, "closed by WM_DELETE_WINDOW");
	}
	run_release(r);
}

void read_stderr(Run *r, char *buf, size_t len)
{
	size_t got = 0;
	ssize_t n;
	while (r->err_fd >= 0 && got < len - 1 &&
	       (n = read(r->err_fd, buf + got, len - 1 - got)) > 0)
		got += (size_t)n;
	buf[got] = 0;
}

App *render_size(const char *lab, const char *script, int width, int height, Canvas *c)
{
	App *a = app_new(width, height);
	ck_assert_ptr_nonnull(a);
	if (lab)
		app_open(a, lab_find(lab));
	lab_replay(a, script);
	if (c) {
		ck_assert(canvas_new(c, width, height));
		app_draw(a, c);
	}
	return a;
}

App *render(const char *lab, const char *script, Canvas *c)
{
	return render_size(lab, script, WIN_W, WIN_H, c);
}

void fake_key(Display *dpy, unsigned key, unsigned mods)
{
	KeySym ks = key;
	KeyCode code = XKeysymToKeycode(dpy, ks);
	ck_assert_msg(code != 0, "no keycode for keysym 0x%x", key);
	bool shift = XkbKeycodeToKeysym(dpy, code, 0, 0) != (KeySym)ks;
	KeyCode shift_code = XKeysymToKeycode(dpy, XK_Shift_L);
	KeyCode ctrl_code = XKeysymToKeycode(dpy, XK_Control_L);
	if (shift)
		XTestFakeKeyEvent(dpy, shift_code, True, 0);
	if (mods & MOD_CTRL)
		XTestFakeKeyEvent(dpy, ctrl_code, True, 0);
	XTestFakeKeyEvent(dpy, code, True, 0);
	XTestFakeKeyEvent(dpy, code, False, 0);
	if (mods & MOD_CTRL)
		XTestFakeKeyEvent(dpy, ctrl_code, False, 0);
	if (shift)
		XTestFakeKeyEvent(dpy, shift_code, False, 0);
}

void menu_origin(const MenuLayout *l, int px, int py, int *mx, int *my)
{
	*mx = px + 1;
	*my = py + 1;
	if (*mx + l->width > SCREEN_W)
		*mx = px - l->width > 0 ? px - l->width : 0;
	if (*my + l->height > SCREEN_H)
		*my = SCREEN_H - l->height > 0 ? SCREEN_H - l->height : 0;
}

/*
 * A menu step right-clicks where the pointer is and clicks the item
 * (click-then-click), finding it with the pure layout of the menu the shell
 * has at that point of the script.
 */
void inject(Run *r, const char *lab, const char *script)
{
	Script s;
	char err[256];
	ck_assert(script_parse(script, &s, err, sizeof err));
	int px = 0, py = 0;
	XTestFakeMotionEvent(r->dpy, 0, px, py, 0);
	for (size_t i = 0; i < s.n; i++) {
		const ScriptStep *st = &s.steps[i];
		const Event e = script_event(st), *ev = &e;
		switch (st->kind) {
		case STEP_CLICK:
			XTestFakeMotionEvent(r->dpy, 0, ev->x, ev->y, 0);
			XTestFakeButtonEvent(r->dpy, (unsigned)ev->button, True, 0);
			XTestFakeButtonEvent(r->dpy, (unsigned)ev->button, False, 0);
			px = ev->x;
			py = ev->y;
			break;
		case STEP_MENU: {
			Script head = s;
			head.n = i;
			App *a = app_new(WIN_W, WIN_H);
			app_open(a, lab_find(lab));
			replay_script(a, &head, err, sizeof err);
			size_t n;
			const MenuEntry *entries = app_menu(a, &n);
			MenuLayout l;
			menu_layout(entries, n, SCREEN_H, &l);
			int idx = app_menu_find(a, st->label), mx, my;
			ck_assert_int_ge(idx, 0);
			menu_origin(&l, px, py, &mx, &my);
			XTestFakeButtonEvent(r->dpy, 3, True, 0);
			XTestFakeButtonEvent(r->dpy, 3, False, 0);
			int ix = mx + 30, iy = my + (l.top[idx] + l.bottom[idx]) / 2;
			XTestFakeMotionEvent(r->dpy, 0, ix, iy, 0);
			XTestFakeButtonEvent(r->dpy, 1, True, 0);
			XTestFakeButtonEvent(r->dpy, 1, False, 0);
			XTestFakeMotionEvent(r->dpy, 0, px, py, 0);
			app_free(a);
			break;
		}
		case STEP_EVENT:
			if (ev->type == EV_MOTION) {
				XTestFakeMotionEvent(r->dpy, 0, ev->x, ev->y, 0);
				px = ev->x;
				py = ev->y;
			} else if (ev->type == EV_PRESS || ev->type == EV_RELEASE) {
				XTestFakeMotionEvent(r->dpy, 0, ev->x, ev->y, 0);
				XTestFakeButtonEvent(r->dpy, (unsigned)ev->button, ev->type == EV_PRESS, 0);
				px = ev->x;
				py = ev->y;
			} else if (ev->type == EV_KEY) {
				fake_key(r->dpy, ev->key, ev->mods);
			}
			break;
		}
	}
	XSync(r->dpy, False);
	script_free(&s);
}

/* A channel of a TrueColor visual: where its bits are and how many. */
typedef struct {
	int shift, bits;
} Channel;

static Channel channel_of(unsigned long m)
{
	Channel k = {0, 0};
	if (!m)
		return k;
	while (!(m & 1)) {
		m >>= 1;
		k.shift++;
	}
	while (m & 1) {
		m >>= 1;
		k.bits++;
	}
	return k;
}

/*
 * The channels of r's window's visual; false if the window cannot be asked
 * (an X error: gone).  Under Xlib's default handler an X error ends the test
 * process first, so false is seen only under a handler that returns.
 */
static bool window_channels(Run *r, Channel *red, Channel *green, Channel *blue)
{
	XWindowAttributes wa;
	if (!XGetWindowAttributes(r->dpy, r->win, &wa))
		return false;
	ck_assert_int_eq(wa.visual->class, TrueColor);
	*red = channel_of(wa.visual->red_mask);
	*green = channel_of(wa.visual->green_mask);
	*blue = channel_of(wa.visual->blue_mask);
	return true;
}

/* read_window but false, c unchanged, if the window cannot be read (window_channels). */
static bool read_window_if_there(Run *r, Canvas *c)
{
	Channel red, green, blue;
	if (!window_channels(r, &red, &green, &blue))
		return false;
	XImage *img = XGetImage(r->dpy, r->win, 0, 0, (unsigned)c->width, (unsigned)c->height,
	                        AllPlanes, ZPixmap);
	if (!img)
		return false;
	r->read_ms = xd_now_ms();
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			unsigned long p = XGetPixel(img, x, y);
			uint32_t rv = (uint32_t)(p >> red.shift) & ((1u << red.bits) - 1);
			uint32_t gv = (uint32_t)(p >> green.shift) & ((1u << green.bits) - 1);
			uint32_t bv = (uint32_t)(p >> blue.shift) & ((1u << blue.bits) - 1);
			c->pixels[y * c->stride + x] = rv << 16 | gv << 8 | bv;
		}
	XDestroyImage(img);
	return true;
}

void read_window(Run *r, Canvas *c)
{
	ck_assert_msg(read_window_if_there(r, c), "window 0x%lx cannot be read: it is gone",
	              (unsigned long)r->win);
}

/* quantise with the visual's channels. */
static void quantise_to(Canvas *c, Channel red, Channel green, Channel blue)
{
	/* An 8-bit channel keeps its high bits on a narrower visual. */
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			uint32_t p = c->pixels[y * c->stride + x];
			c->pixels[y * c->stride + x] = ((p >> 16 & 0xff) >> (8 - red.bits)) << 16 |
			                               ((p >> 8 & 0xff) >> (8 - green.bits)) << 8 |
			                               (p & 0xff) >> (8 - blue.bits);
		}
}

void quantise(Run *r, Canvas *c)
{
	Channel red, green, blue;
	ck_assert_msg(window_channels(r, &red, &green, &blue),
	              "window 0x%lx cannot be asked for its visual: it is gone",
	              (unsigned long)r->win);
	quantise_to(c, red, green, blue);
}

long wait_for_picture(Run *r, Canvas *want, int ms)
{
	Channel red, green, blue;
	if (!window_channels(r, &red, &green, &blue))
		return -1;
	quantise_to(want, red, green, blue);
	Canvas got;
	ck_assert(canvas_new(&got, want->width, want->height));
	long diff = -1;
	int first = -1;
	int64_t end = xd_now_ms() + ms;
	do {
		if (!read_window_if_there(r, &got)) {
			diff = -1;
			break;
		}
		diff = 0;
		first = -1;
		for (int i = 0; i < want->width * want->height; i++)
			if (got.pixels[i] != want->pixels[i]) {
				if (first < 0)
					first = i;
				diff++;
			}
		if (diff == 0) {
			r->shown_ms = r->read_ms;
			break;
		}
		xd_sleep_ms(20);
	} while (xd_now_ms() < end);
	if (diff > 0)
		fprintf(stderr, "%ld pixels differ; first at (%d,%d): window %06x, expected %06x\n",
		        diff, first % want->width, first / want->width, got.pixels[first],
		        want->pixels[first]);
	canvas_free(&got);
	return diff;
}

long shows_render_size(Run *r, const char *lab, const char *script, int width, int height, int ms)
{
	Canvas want;
	App *a = render_size(lab, script, width, height, &want);
	long diff = wait_for_picture(r, &want, ms);
	canvas_free(&want);
	app_free(a);
	return diff;
}

long shows_render(Run *r, const char *lab, const char *script, int ms)
{
	return shows_render_size(r, lab, script, WIN_W, WIN_H, ms);
}

Window find_menu(Run *r)
{
	Window root, parent, *kids = NULL;
	unsigned n = 0;
	Window found = 0;
	XQueryTree(r->dpy, DefaultRootWindow(r->dpy), &root, &parent, &kids, &n);
	for (unsigned i = 0; i < n; i++) {
		XWindowAttributes wa;
		if (kids[i] != r->win && XGetWindowAttributes(r->dpy, kids[i], &wa) &&
		    wa.map_state == IsViewable && wa.override_redirect)
			found = kids[i];
	}
	XFree(kids);
	return found;
}

int segments_of(pid_t pid)
{
	FILE *f = fopen("/proc/sysvipc/shm", "r");
	ck_assert_msg(f != NULL, "/proc/sysvipc/shm: %s", strerror(errno));
	char line[512];
	int n = 0;
	ck_assert(fgets(line, sizeof line, f) != NULL); /* header */
	while (fgets(line, sizeof line, f)) {
		long key, shmid, perms, size, cpid;
		if (sscanf(line, "%ld %ld %lo %ld %ld", &key, &shmid, &perms, &size, &cpid) == 5 &&
		    cpid == pid)
			n++;
	}
	fclose(f);
	return n;
}

long wakeups(pid_t pid)
{
	char path[64], line[256];
	snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
	FILE *f = fopen(path, "r");
	if (!f)
		return -1;
	long n = -1;
	while (fgets(line, sizeof line, f))
		if (sscanf(line, "voluntary_ctxt_switches: %ld", &n) == 1)
			break;
	fclose(f);
	return n;
}

long count_lines(const char *path)
{
	FILE *f = fopen(path, "r");
	long n = 0;
	int ch;
	if (!f)
		return -1;
	while ((ch = fgetc(f)) != EOF)
		n += ch == '\n';
	fclose(f);
	return n;
}

void tempdir_make(TempDir *d)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(d->path, sizeof d->path, "%s/cglab-xtest-XXXXXX", tmp && *tmp ? tmp : "/tmp");
	ck_assert_ptr_nonnull(mkdtemp(d->path));
}

const char *tempdir_file(TempDir *d, const char *name, const char *text, char *buf, size_t len)
{
	snprintf(buf, len, "%s/%s", d->path, name);
	if (text) {
		FILE *f = fopen(buf, "w");
		ck_assert_ptr_nonnull(f);
		fputs(text, f);
		ck_assert_int_eq(fclose(f), 0);
	}
	return buf;
}

void tempdir_remove(TempDir *d)
{
	DIR *dir = opendir(d->path);
	if (!dir)
		return;
	struct dirent *e;
	char path[512];
	while ((e = readdir(dir)))
		if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
			snprintf(path, sizeof path, "%s/%s", d->path, e->d_name);
			unlink(path);
		}
	closedir(dir);
	rmdir(d->path);
}
