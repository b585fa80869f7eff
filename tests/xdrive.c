#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xutil.h>

#include "testutil.h"
#include "xdrive.h"

void xd_sleep_ms(int ms)
{
	struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
	while (nanosleep(&ts, &ts) != 0 && errno == EINTR)
		;
}

int64_t xd_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

bool xd_wait_event(Display *dpy, int type, Window win, int ms, XEvent *out)
{
	int64_t end = xd_now_ms() + ms;
	for (;;) {
		while (XPending(dpy)) {
			XNextEvent(dpy, out);
			if (out->type == type && (!win || out->xany.window == win ||
			                          (type == MapNotify && out->xmap.window == win) ||
			                          (type == UnmapNotify && out->xunmap.window == win) ||
			                          (type == DestroyNotify &&
			                           out->xdestroywindow.window == win)))
				return true;
		}
		int64_t left = end - xd_now_ms();
		if (left <= 0)
			return false;
		fd_set rd;
		FD_ZERO(&rd);
		FD_SET(ConnectionNumber(dpy), &rd);
		struct timeval tv = {(time_t)(left / 1000), (suseconds_t)(left % 1000 * 1000)};
		select(ConnectionNumber(dpy) + 1, &rd, NULL, NULL, &tv);
	}
}

pid_t xd_spawn(const char *const *argv, const char *const *env, int *err_fd)
{
	int fds[2] = {-1, -1};
	if (err_fd)
		ck_assert_int_eq(pipe(fds), 0);
	pid_t pid = fork();
	ck_assert_int_ge(pid, 0);
	if (pid == 0) {
		if (err_fd) {
			dup2(fds[1], 2);
			close(fds[0]);
			close(fds[1]);
		}
		for (int i = 0; env && env[i]; i++)
			putenv((char *)env[i]);
		execvp(argv[0], (char *const *)argv);
		_exit(127);
	}
	if (err_fd) {
		close(fds[1]);
		*err_fd = fds[0];
	}
	return pid;
}

bool xd_reap(pid_t pid, int ms, int *status)
{
	int64_t end = xd_now_ms() + ms;
	while (xd_now_ms() < end) {
		if (waitpid(pid, status, WNOHANG) == pid)
			return true;
		xd_sleep_ms(10);
	}
	kill(pid, SIGKILL);
	waitpid(pid, status, 0);
	return false;
}

int xd_wait_exit(pid_t pid, int ms)
{
	int status;
	ck_assert_msg(xd_reap(pid, ms, &status), "a cglab did not exit");
	return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void xd_read_all(int fd, char *buf, size_t len)
{
	size_t n = 0;
	for (;;) {
		ssize_t got = read(fd, buf + n, len - 1 - n);
		if (got > 0 && n + (size_t)got < len - 1) {
			n += (size_t)got;
			continue;
		}
		if (got > 0)
			n += (size_t)got;
		if (got < 0 && errno == EINTR)
			continue;
		break;
	}
	buf[n] = 0;
	close(fd);
}

void xd_read_window(Display *dpy, Window win, int w, int h, Canvas *c)
{
	XImage *img = XGetImage(dpy, win, 0, 0, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
	ck_assert_ptr_nonnull(img);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			c->pixels[y * c->stride + x] = (uint32_t)XGetPixel(img, x, y) & 0xffffff;
	XDestroyImage(img);
}

long xd_differences(const Canvas *want, const Canvas *got)
{
	ck_assert_int_eq(want->width, got->width);
	ck_assert_int_eq(want->height, got->height);
	long n = 0;
	for (int y = 0; y < want->height; y++)
		for (int x = 0; x < want->width; x++) {
			uint32_t a = want->pixels[y * want->stride + x], b = got->pixels[y * got->stride + x];
			if (a != b && n++ == 0)
				fprintf(stderr, "first difference at (%d,%d): %06x, expected %06x\n", x, y, b, a);
		}
	return n;
}

void xd_load_resources(Display *keeper, const char *display, const char *text)
{
	char cmd[256];
	snprintf(cmd, sizeof cmd, "xrdb -display %s -nocpp -load - 2>/dev/null", display);
	FILE *p = access("/usr/bin/xrdb", X_OK) == 0 ? popen(cmd, "w") : NULL;
	if (p) {
		fputs(text, p);
		ck_assert_int_eq(pclose(p), 0);
		return;
	}
	XChangeProperty(keeper, DefaultRootWindow(keeper), XA_RESOURCE_MANAGER, XA_STRING, 8,
	                PropModeReplace, (const unsigned char *)text, (int)strlen(text));
	XSync(keeper, False);
}

void xd_run_start(XdRun *r, const char *bin, const char *display, const char *const *args)
{
	xd_run_start_env(r, bin, display, args, NULL);
}

void xd_run_start_env(XdRun *r, const char *bin, const char *display, const char *const *args,
                      const char *const *env)
{
	r->dpy = XOpenDisplay(display);
	ck_assert_ptr_nonnull(r->dpy);
	XSelectInput(r->dpy, DefaultRootWindow(r->dpy), SubstructureNotifyMask);
	XSync(r->dpy, False);
	const char *argv[24] = {bin, "-display", display};
	int n = 3;
	for (int i = 0; args && args[i] && n < 23; i++)
		argv[n++] = args[i];
	const char *envs[16] = {"RESOURCE_NAME="}; /* the caller's, after it, win */
	for (int i = 0; env && env[i] && i < 15; i++)
		envs[i + 1] = env[i];
	r->pid = xd_spawn(argv, envs, &r->err_fd);
	XEvent ev;
	ck_assert_msg(xd_wait_event(r->dpy, MapNotify, 0, 10000, &ev), "%s's window never mapped",
	              bin);
	r->win = ev.xmap.window;
	XWindowAttributes wa;
	ck_assert(XGetWindowAttributes(r->dpy, r->win, &wa));
	r->w = wa.width;
	r->h = wa.height;
}

void xd_run_stop(XdRun *r)
{
	kill(r->pid, SIGTERM);
	waitpid(r->pid, NULL, 0);
	xd_read_all(r->err_fd, r->err, sizeof r->err);
	XCloseDisplay(r->dpy);
}

int xd_lines(const char *s)
{
	int n = 0;
	for (; *s; s++)
		n += *s == '\n';
	return n;
}

Display *xd_keep_start(Xvfb *server, int w, int h)
{
	if (!xvfb_start(server, w, h, 24, NULL)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
	Display *keeper = XOpenDisplay(server->display);
	if (!keeper) {
		fprintf(stderr, "cannot open %s\n", server->display);
		exit(1);
	}
	return keeper;
}

void xd_keep_stop(Xvfb *server, Display *keeper)
{
	XCloseDisplay(keeper);
	xvfb_stop(server);
}

/* Queues one WM_DELETE_WINDOW for win (sent at the next flush). */
static void queue_delete(Display *dpy, Window win)
{
	XEvent ev = {0};
	ev.xclient.type = ClientMessage;
	ev.xclient.window = win;
	ev.xclient.message_type = XInternAtom(dpy, "WM_PROTOCOLS", False);
	ev.xclient.format = 32;
	ev.xclient.data.l[0] = (long)XInternAtom(dpy, "WM_DELETE_WINDOW", False);
	ev.xclient.data.l[1] = CurrentTime;
	XSendEvent(dpy, win, False, NoEventMask, &ev);
}

void xd_send_delete(Display *dpy, Window win)
{
	queue_delete(dpy, win);
	XSync(dpy, False);
}

/* The window gone before the second close reached it: that close had nothing left to do. */
static int ignore_bad_window(Display *dpy, XErrorEvent *e)
{
	(void)dpy;
	if (e->error_code != BadWindow) {
		fprintf(stderr, "X error %d (request %d) closing cglab's window\n", e->error_code,
		        e->request_code);
		abort();
	}
	return 0;
}

void xd_send_delete_twice(Display *dpy, Window win)
{
	int (*old)(Display *, XErrorEvent *) = XSetErrorHandler(ignore_bad_window);
	queue_delete(dpy, win);
	queue_delete(dpy, win);
	XSync(dpy, False);
	XSetErrorHandler(old);
}

void xd_assert_host_and_pid(Display *dpy, Window win, pid_t pid)
{
	XTextProperty tp;
	ck_assert(XGetWMClientMachine(dpy, win, &tp));
	char host[256] = "";
	gethostname(host, sizeof host);
	ck_assert_int_eq(tp.nitems, strlen(host));
	ck_assert(!memcmp(tp.value, host, tp.nitems));
	XFree(tp.value);
	Atom type;
	int format;
	unsigned long n, after;
	unsigned char *data = NULL;
	ck_assert_int_eq(XGetWindowProperty(dpy, win, XInternAtom(dpy, "_NET_WM_PID", False), 0, 1,
	                                    False, XA_CARDINAL, &type, &format, &n, &after, &data),
	                 Success);
	ck_assert(data && n == 1 && format == 32);
	ck_assert_int_eq(*(long *)(void *)data, pid);
	XFree(data);
}
