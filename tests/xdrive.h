#ifndef CGLAB_TEST_XDRIVE_H
#define CGLAB_TEST_XDRIVE_H

/*
 * Driving cglab as a child process on a test X server: start it, wait for
 * its window and its exit, read the window's pixels.  Used by the X suites
 * for recording, resources and the desktop, and by xrun.c, the window
 * suites' helper, for its clock, waits and children (check assertions
 * inside).
 */

#include <stdbool.h>
#include <stdint.h>
#include <sys/types.h>
#include <X11/Xlib.h>

#include "cglab/canvas.h"
#include "xvfb.h"

void xd_sleep_ms(int ms);
int64_t xd_now_ms(void);

/*
 * Waits up to ms for an event of type on win (0: any window); a MapNotify,
 * UnmapNotify or DestroyNotify of win reported to its parent counts too.
 */
bool xd_wait_event(Display *dpy, int type, Window win, int ms, XEvent *out);

/*
 * Runs argv (NULL-terminated; argv[0] looked up in PATH unless it holds a
 * slash) with env "NAME=VALUE" strings put into its
 * environment (env may be NULL); its stderr goes to *err_fd when err_fd is
 * not NULL.  Returns the pid.
 */
pid_t xd_spawn(const char *const *argv, const char *const *env, int *err_fd);

/*
 * xd_reap waits up to ms for pid to exit and stores its wait status; past
 * ms it kills pid with SIGKILL, reaps it and returns false.
 */
bool xd_reap(pid_t pid, int ms, int *status);

/* Waits up to ms for pid to exit: its exit status, or -1 if killed by a signal. */
int xd_wait_exit(pid_t pid, int ms);

/* Reads what is left on fd (until EOF, up to len - 1 bytes) into buf, and closes fd. */
void xd_read_all(int fd, char *buf, size_t len);

/* Reads the w x h pixels of a window on a 24-bit TrueColor server into c (w x h). */
void xd_read_window(Display *dpy, Window win, int w, int h, Canvas *c);

/* Counts the pixels in which a and b (of the same size) differ; prints the first. */
long xd_differences(const Canvas *want, const Canvas *got);

/*
 * A server whose resources a test sets: xd_keep_start starts server with a
 * screen of w x h at depth 24 and returns a connection held open to it (a
 * server with no client resets and forgets its resources); it ends the
 * test program (status 1) if the server does not come up.
 */
Display *xd_keep_start(Xvfb *server, int w, int h);
void xd_keep_stop(Xvfb *server, Display *keeper);

/*
 * Loads text as the resources of the server at display with `xrdb -nocpp
 * -load`, or, where xrdb is not installed, by setting RESOURCE_MANAGER on
 * the root window as xrdb does (through keeper, a client that holds the
 * server open: one with no client resets and forgets its resources).
 */
void xd_load_resources(Display *keeper, const char *display, const char *text);

/* cglab as a child with its own connection, and what it wrote on stderr. */
typedef struct {
	Display *dpy;
	pid_t pid;
	Window win;
	int w, h; /* the window's size when it mapped */
	int err_fd;
	char err[4096];
} XdRun;

/*
 * xd_run_start runs `bin -display display args...` (args NULL-terminated,
 * up to 20) with RESOURCE_NAME empty and waits for its window to map.
 */
void xd_run_start(XdRun *r, const char *bin, const char *display, const char *const *args);

/* xd_run_start_env does the same with env's "NAME=VALUE" strings (up to 15) put after it. */
void xd_run_start_env(XdRun *r, const char *bin, const char *display, const char *const *args,
                      const char *const *env);

/* xd_run_stop ends it with SIGTERM, reads its stderr into r->err and closes r->dpy. */
void xd_run_stop(XdRun *r);

/* xd_send_delete sends win WM_DELETE_WINDOW, as a window manager's close button does. */
void xd_send_delete(Display *dpy, Window win);

/*
 * xd_send_delete_twice closes win twice in a row, as a user answering
 * cglab's question about unsaved work by closing again; without unsaved
 * work the first close quits and the second finds no window (its BadWindow
 * is ignored; any other X error aborts).
 */
void xd_send_delete_twice(Display *dpy, Window win);

/*
 * xd_assert_host_and_pid asserts what a window tells the session of its
 * process (ICCCM and EWMH): WM_CLIENT_MACHINE is this host's name and
 * _NET_WM_PID one 32-bit CARDINAL, pid.
 */
void xd_assert_host_and_pid(Display *dpy, Window win, pid_t pid);

/* xd_lines counts the lines of s. */
int xd_lines(const char *s);

#endif
