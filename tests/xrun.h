#ifndef CGLAB_TEST_XRUN_H
#define CGLAB_TEST_XRUN_H

/*
 * Shared by the X suites (test_xstart, test_xmenu, test_xinput,
 * test_xfaults): a private Xvfb, cglab started as a child process on it
 * (through CGLAB_WRAPPER when set, say valgrind), input through XTest, the
 * window read back with XGetImage and decoded from the visual's own masks,
 * and cglab ended the way a user ends it with its exit status asserted.
 *
 * CGLAB_PLANT in the environment (say "invalid-read") loads the test-only
 * fault library (xfault.c) into every cglab started with that fault, so
 * `make check-valgrind` can prove that a memory error turns it red.
 */

#include <stdint.h>
#include <sys/types.h>
#include <X11/Xlib.h>

#include "app/app.h"
#include "app/replay.h"
#include "testutil.h"
#include "xdrive.h"
#include "xvfb.h"

enum { SCREEN_W = 1024, SCREEN_H = 768, WIN_W = 640, WIN_H = 480 };

/* The server of the running test case (one per case, from its fixture). */
extern Xvfb xrun_server;

/* Fixtures: a SCREEN_W x SCREEN_H server at depth 24, 16, or 24 without MIT-SHM. */
void xrun_start_24(void);
void xrun_start_16(void);
void xrun_start_no_shm(void);
void xrun_stop_server(void);

/* xrun_case makes a test case on one of the servers above, generous timeout. */
TCase *xrun_case(const char *name, void (*start)(void));

/* xrun_skip_without_xvfb exits 77 when configure found no Xvfb. */
void xrun_skip_without_xvfb(void);

/* One running cglab with our own connection watching it. */
typedef struct {
	Display *dpy;
	pid_t pid;    /* 0 once reaped */
	Window win;
	int err_fd;   /* cglab's stderr */
	const char *fault; /* CGLAB_FAULT for xfault.c, or NULL */
	int64_t mapped_ms; /* xd_now_ms() when the MapNotify arrived */
	int64_t read_ms;   /* when the last read_window had its pixels */
	int64_t shown_ms;  /* when wait_for_picture last saw the picture */
} Run;

/*
 * run_spawn starts argv (cglab's arguments, argv[0] ignored) through the
 * wrapper, with r->fault planted; stderr is kept in r->err_fd.
 */
void run_spawn(Run *r, const char *const *argv);

/*
 * run_start_args starts cglab -geometry WIN_WxWIN_H+0+0 --lab lab with extra
 * arguments (NULL-terminated, up to 8) and waits for its window to map.
 */
void run_start_args(Run *r, const char *lab, const char *const *extra);
void run_start(Run *r, const char *lab, const char *extra);

/*
 * run_start_argv starts cglab with exactly argv (after the program name and
 * -display) and waits for its window to map.
 */
void run_start_argv(Run *r, const char *const *argv);

/* run_wait waits up to ms for cglab to exit and returns its wait status. */
int run_wait(Run *r, int ms);

/* run_expect_exit asserts that status is a normal exit with code want. */
void run_expect_exit(int status, int want, const char *how);

/* run_send_delete sends WM_DELETE_WINDOW, as a window manager's close button. */
void run_send_delete(Run *r);

/*
 * run_send_delete_twice closes the window twice in a row, as a user
 * answering cglab's question about unsaved work by closing again; without
 * unsaved work the first close quits and the second finds no window.
 */
void run_send_delete_twice(Run *r);

/*
 * run_close ends cglab as a user does (closing the window, twice:
 * run_send_delete_twice), asserts exit status 0 (under valgrind, 99 means a
 * memory error) and frees the run.
 */
void run_close(Run *r);

/* run_release frees what the run holds once cglab has been reaped. */
void run_release(Run *r);

/* read_stderr reads what cglab wrote to stderr until it closed it. */
void read_stderr(Run *r, char *buf, size_t len);

/* render is the headless picture of a script (c may be NULL) and its shell. */
App *render(const char *lab, const char *script, Canvas *c);
App *render_size(const char *lab, const char *script, int width, int height, Canvas *c);

void fake_key(Display *dpy, unsigned key, unsigned mods);

/* menu_origin: where cglab's menu opens for a right click at (px, py). */
void menu_origin(const MenuLayout *l, int px, int py, int *mx, int *my);

/* inject sends a script through XTest (menu steps click the item). */
void inject(Run *r, const char *lab, const char *script);

/*
 * read_window reads the window's top-left c->width x c->height pixels, each
 * channel at the visual's own precision (a 5-bit red stays 0..31), decoded
 * from the visual's red, green and blue masks; the test fails, saying so,
 * if the window cannot be read (gone, under an X error handler that returns).
 */
void read_window(Run *r, Canvas *c);

/* quantise turns an 0x00RRGGBB picture into what read_window gives on r's visual. */
void quantise(Run *r, Canvas *c);

/*
 * wait_for_picture polls until the window shows want (quantised in place)
 * or ms pass; returns the number of differing pixels and reports the first.
 * On success r->shown_ms is when the matching pixels were read.  -1 if the
 * window cannot be read: an X error, which ends the test process under
 * Xlib's default handler and returns here only under a handler that returns
 * (the failure is then reported once the handler is restored, outside Xlib).
 */
long wait_for_picture(Run *r, Canvas *want, int ms);

/*
 * shows_render_size is wait_for_picture of the headless render of script
 * in lab at width x height (render_size), the render freed after: the
 * number of pixels the window still differs by after ms, 0 once it shows it.
 */
long shows_render_size(Run *r, const char *lab, const char *script, int width, int height, int ms);
long shows_render(Run *r, const char *lab, const char *script, int ms);

/* find_menu returns a mapped override-redirect window other than cglab's. */
Window find_menu(Run *r);

/* segments_of counts System V shared memory segments created by pid. */
int segments_of(pid_t pid);


/* wakeups reads pid's voluntary context switches: one per sleep that ended. */
long wakeups(pid_t pid);

long count_lines(const char *path);

/* A temporary directory under $TMPDIR (else /tmp), removed with what is in it. */
typedef struct {
	char path[256];
} TempDir;
void tempdir_make(TempDir *d);
/* tempdir_file writes text (may be NULL: no file) to dir/name and returns the path. */
const char *tempdir_file(TempDir *d, const char *name, const char *text, char *buf, size_t len);
void tempdir_remove(TempDir *d);

#endif
