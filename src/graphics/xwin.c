/*
 * The graphics library's window thread.
 *
 * The thread owns the X connection from xwin_open to xwin_close.  Its loop
 * drains XPending, then presents when the canvas changed and either 16 ms
 * have passed since the last present or the program asked (delay, getch,
 * kbhit, closegraph), then sleeps in poll() on the connection and a wake-up
 * pipe, with a timeout only while a change waits for its 16 ms: an idle
 * window costs nothing.  A drawing call writes to the pipe only when it
 * makes a clean canvas dirty, so at most once a frame.
 *
 * The canvas belongs to the program's thread; this thread only reads it,
 * without a lock (gfx.h, Threads, says why that is safe and complete).  A
 * present is complete when the program waits for it (a flush or the quit
 * of closegraph, requested under qlock, which also hands over the
 * program's stores); otherwise it is periodic, and when it found the
 * canvas dirty it leaves `torn` set: one more present follows a frame
 * later, and the next flush presents even if nothing was drawn since.
 *
 * The backbuffer (src/xlib/backbuffer.c) keeps the last presented frame,
 * so Expose repaints from it without touching the program's canvas.
 */

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include "xlib/backbuffer.h"
#include "xlib/wmwindow.h"
#include "xlib/xerror.h"
#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/xwin.h"

enum {
	FRAME_NS = 16 * 1000 * 1000,
	KEY_QUEUE = 256,
	MOUSE_KINDS = WM_MBUTTONDBLCLK - WM_MOUSEMOVE + 1,
	MOUSE_QUEUE = 32,
};

typedef struct {
	int x[MOUSE_QUEUE], y[MOUSE_QUEUE];
	int head, count;
} ClickQueue;

typedef struct {
	Display *dpy;
	Window win;
	Colormap cmap;
	bool own_cmap;
	Atom wm_protocols, wm_delete;
	Backbuffer bb;
	pthread_t thread;
	bool running;
	int wake[2];           /* the wake-up pipe: [0] read by the thread */
	int64_t last_present;  /* CLOCK_MONOTONIC ns */
	/* Guarded by qlock: */
	pthread_mutex_t qlock;
	pthread_cond_t qcond;
	bool quit;
	bool torn;             /* the last present raced the program's drawing */
	uint64_t flush_req, flush_done;
	int keys[KEY_QUEUE];
	int key_head, key_count;
	bool vk_down[256], vk_pressed[256]; /* GetAsyncKeyState's: held, pressed since asked */
	ClickQueue clicks[MOUSE_KINDS];
	int px, py;
} XWin;

static XWin xw = {
	.qlock = PTHREAD_MUTEX_INITIALIZER,
	.qcond = PTHREAD_COND_INITIALIZER,
	.wake = {-1, -1},
	.px = -1,
	.py = -1,
};

static int64_t now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static void push_key(int code)
{
	if (xw.key_count < KEY_QUEUE) {
		xw.keys[(xw.key_head + xw.key_count) % KEY_QUEUE] = code;
		xw.key_count++;
	}
}

/* Special keys as BGI/WinBGIm report them: 0, then a KEY_ code. */
static int special_key(KeySym ks)
{
	switch (ks) {
	case XK_Up: case XK_KP_Up: return KEY_UP;
	case XK_Down: case XK_KP_Down: return KEY_DOWN;
	case XK_Left: case XK_KP_Left: return KEY_LEFT;
	case XK_Right: case XK_KP_Right: return KEY_RIGHT;
	case XK_Home: case XK_KP_Home: return KEY_HOME;
	case XK_End: case XK_KP_End: return KEY_END;
	case XK_Page_Up: case XK_KP_Page_Up: return KEY_PGUP;
	case XK_Page_Down: case XK_KP_Page_Down: return KEY_PGDN;
	case XK_Insert: case XK_KP_Insert: return KEY_INSERT;
	case XK_Delete: case XK_KP_Delete: return KEY_DELETE;
	case XK_KP_Begin: return KEY_CENTER;
	default:
		if (ks >= XK_F1 && ks <= XK_F9)
			return KEY_F1 + (int)(ks - XK_F1);
		return -1;
	}
}

/* The Windows virtual-key code of a key, or -1: the ones windows.h names. */
static int virtual_key(KeySym ks)
{
	switch (ks) {
	case XK_Return: case XK_KP_Enter: return 0x0D;
	case XK_Escape: return 0x1B;
	case XK_space: return 0x20;
	case XK_Left: case XK_KP_Left: return 0x25;
	case XK_Up: case XK_KP_Up: return 0x26;
	case XK_Right: case XK_KP_Right: return 0x27;
	case XK_Down: case XK_KP_Down: return 0x28;
	default: return -1;
	}
}

static void on_key_release(XKeyEvent *ev)
{
	int vk = virtual_key(XLookupKeysym(ev, 0));
	if (vk < 0)
		return;
	pthread_mutex_lock(&xw.qlock);
	xw.vk_down[vk] = false;
	pthread_mutex_unlock(&xw.qlock);
}

static void on_key(XKeyEvent *ev)
{
	char buf[8];
	KeySym ks = NoSymbol;
	int len = XLookupString(ev, buf, sizeof buf, &ks, NULL);
	int special = special_key(ks);
	int vk = virtual_key(ks);
	pthread_mutex_lock(&xw.qlock);
	if (vk >= 0)
		xw.vk_down[vk] = xw.vk_pressed[vk] = true;
	if (special >= 0) {
		push_key(0);
		push_key(special);
	} else if (len == 1) {
		push_key((unsigned char)buf[0]);
	}
	pthread_cond_broadcast(&xw.qcond);
	pthread_mutex_unlock(&xw.qlock);
}

static void push_click(int kind, int x, int y)
{
	ClickQueue *q = &xw.clicks[kind - WM_MOUSEMOVE];
	if (kind == WM_MOUSEMOVE && q->count > 0) {
		/* Motion keeps only the latest position. */
		q->x[q->head] = x;
		q->y[q->head] = y;
		return;
	}
	if (q->count == MOUSE_QUEUE) {
		q->head = (q->head + 1) % MOUSE_QUEUE;
		q->count--;
	}
	int i = (q->head + q->count) % MOUSE_QUEUE;
	q->x[i] = x;
	q->y[i] = y;
	q->count++;
}

static void on_pointer(int kind, int x, int y)
{
	pthread_mutex_lock(&xw.qlock);
	xw.px = x;
	xw.py = y;
	if (kind)
		push_click(kind, x, y);
	pthread_mutex_unlock(&xw.qlock);
}

static int button_kind(unsigned button, bool press)
{
	switch (button) {
	case Button1: return press ? WM_LBUTTONDOWN : WM_LBUTTONUP;
	case Button2: return press ? WM_MBUTTONDOWN : WM_MBUTTONUP;
	case Button3: return press ? WM_RBUTTONDOWN : WM_RBUTTONUP;
	default: return 0;
	}
}

void (*xwin_after_read_hook)(bool complete);
void (*xwin_before_sleep_hook)(Display *dpy, Window win, int timeout);

/*
 * Presents the canvas.  Clearing `dirty` and deciding whether the present
 * is complete happen together under qlock, so that xwin_flush sees either
 * the flag still set or `torn` (see the file's comment).
 */
static void present(void)
{
	Gfx *g = gfx();
	pthread_mutex_lock(&xw.qlock);
	uint64_t req = xw.flush_req;
	bool complete = req != xw.flush_done || xw.quit;
	bool was_dirty = atomic_exchange(&g->dirty, false);
	xw.torn = !complete && was_dirty;
	pthread_mutex_unlock(&xw.qlock);
	gfx_to_rgb(&xw.bb.canvas);
	if (xwin_after_read_hook)
		xwin_after_read_hook(complete);
	backbuffer_present(&xw.bb);
	XSync(xw.dpy, False);
	xw.last_present = now_ns();
	pthread_mutex_lock(&xw.qlock);
	xw.flush_done = req;
	pthread_cond_broadcast(&xw.qcond);
	pthread_mutex_unlock(&xw.qlock);
}

static void handle(XEvent *ev)
{
	if (backbuffer_event(&xw.bb, ev))
		return;
	switch (ev->type) {
	case Expose:
		if (ev->xexpose.count == 0)
			backbuffer_present(&xw.bb);
		break;
	case KeyPress:
		on_key(&ev->xkey);
		break;
	case KeyRelease:
		on_key_release(&ev->xkey);
		break;
	case ButtonPress:
	case ButtonRelease:
		on_pointer(button_kind(ev->xbutton.button, ev->type == ButtonPress), ev->xbutton.x,
		           ev->xbutton.y);
		break;
	case MotionNotify:
		on_pointer(WM_MOUSEMOVE, ev->xmotion.x, ev->xmotion.y);
		break;
	case DestroyNotify:
		if (ev->xdestroywindow.window == xw.win)
			exit(0); /* another client destroyed the window: as if it were closed */
		break;
	case ClientMessage:
		if (ev->xclient.message_type == xw.wm_protocols &&
		    (Atom)ev->xclient.data.l[0] == xw.wm_delete)
			exit(0); /* closing the window ends the program, as in WinBGIm */
		break;
	default:
		break;
	}
}

static void *run(void *arg)
{
	(void)arg;
	Gfx *g = gfx();
	struct pollfd fds[2] = {{ConnectionNumber(xw.dpy), POLLIN, 0}, {xw.wake[0], POLLIN, 0}};
	for (;;) {
		while (XPending(xw.dpy)) {
			XEvent ev;
			XNextEvent(xw.dpy, &ev);
			handle(&ev);
		}
		if (xerror_top_window_gone())
			exit(0); /* destroyed by another client before its DestroyNotify was read */
		pthread_mutex_lock(&xw.qlock);
		bool quit = xw.quit, flush = xw.flush_req != xw.flush_done;
		bool change = xw.torn || atomic_load(&g->dirty);
		pthread_mutex_unlock(&xw.qlock);
		int64_t wait = change ? xw.last_present + FRAME_NS - now_ns() : -1;
		if (change && (flush || quit || wait <= 0)) {
			present();
			continue;
		}
		if (quit)
			break;
		if (flush) {
			/* Nothing new to show: the request is already met. */
			pthread_mutex_lock(&xw.qlock);
			xw.flush_done = xw.flush_req;
			pthread_cond_broadcast(&xw.qcond);
			pthread_mutex_unlock(&xw.qlock);
			continue;
		}
		/*
		 * The last X call before poll must be one that leaves both of
		 * Xlib's queues empty: XFlush reads what has arrived into
		 * Xlib's queue (_XFlush ends in _XEventsQueued), and poll would
		 * then sleep on an empty socket with the event unread -- a
		 * DestroyNotify read so left the program running without its
		 * window.  XPending flushes, reads and says what is queued.
		 */
		int timeout = wait < 0 ? -1 : (int)((wait + 999999) / 1000000);
		if (xwin_before_sleep_hook)
			xwin_before_sleep_hook(xw.dpy, xw.win, timeout);
		if (XPending(xw.dpy))
			continue;
		if (poll(fds, 2, timeout) < 0 && errno != EINTR) {
			/* The thread ends: release xwin_flush and xwin_key(true). */
			pthread_mutex_lock(&xw.qlock);
			xw.quit = true;
			pthread_cond_broadcast(&xw.qcond);
			pthread_mutex_unlock(&xw.qlock);
			break;
		}
		if (fds[1].revents & POLLIN) {
			char buf[64];
			while (read(xw.wake[0], buf, sizeof buf) > 0)
				;
		}
	}
	return NULL;
}

static void wake_thread(void)
{
	char c = 1;
	/* A full pipe already wakes the thread. */
	if (write(xw.wake[1], &c, 1) < 0 && errno != EAGAIN)
		return;
}

/* The window manager's view of the window: BGI's device does not change size (min = max). */
static void set_hints(int width, int height, const char *title, int left, int top)
{
	XSizeHints size = {
		.flags = PMinSize | PMaxSize | PSize | PPosition,
		.min_width = width, .max_width = width, .width = width,
		.min_height = height, .max_height = height, .height = height,
		.x = left,
		.y = top,
	};
	/* A student's program has no -name: $RESOURCE_NAME, as Xlib's programs read it. */
	const char *name = getenv("RESOURCE_NAME");
	char cmdline[4096], *argv[64];
	WmSpec spec = {.title = title, .size = &size, .res_name = name && *name ? name : "graphics",
	               .res_class = "CglabGraphics",
	               .argc = wm_own_command(cmdline, sizeof cmdline, argv, 64), .argv = argv};
	WmAtoms atoms = wm_set_properties(xw.dpy, xw.win, &spec);
	xw.wm_protocols = atoms.protocols;
	xw.wm_delete = atoms.delete_window;
}

static void close_display(void)
{
	backbuffer_free(&xw.bb);
	if (xw.win)
		XDestroyWindow(xw.dpy, xw.win);
	if (xw.own_cmap)
		XFreeColormap(xw.dpy, xw.cmap);
	XCloseDisplay(xw.dpy);
	xw.dpy = NULL;
	xw.win = 0;
	xw.own_cmap = false;
	for (int i = 0; i < 2; i++) {
		if (xw.wake[i] >= 0)
			close(xw.wake[i]);
		xw.wake[i] = -1;
	}
}

bool xwin_open(int width, int height, const char *title, int left, int top, char *err,
               size_t errlen)
{
	xw.dpy = XOpenDisplay(NULL);
	if (!xw.dpy) {
		const char *name = getenv("DISPLAY");
		snprintf(err, errlen, "cannot open display '%s' (set DISPLAY, or CGLAB_GRAPHICS_OUTPUT"
		         " to draw without one)", name ? name : "");
		return false;
	}
	xerror_install("graphics.h", DisplayString(xw.dpy));
	int screen = DefaultScreen(xw.dpy);
	WmVisual v;
	wm_pick_visual(xw.dpy, screen, &v);
	Visual *visual = v.visual;
	int depth = v.depth;
	xw.cmap = v.cmap;
	xw.own_cmap = v.own_cmap;
	XSetWindowAttributes wa = {
		.background_pixmap = None,
		.border_pixel = 0,
		.colormap = xw.cmap,
		.event_mask = ExposureMask | KeyPressMask | KeyReleaseMask | ButtonPressMask | ButtonReleaseMask |
		              PointerMotionMask | StructureNotifyMask,
	};
	xw.win = XCreateWindow(xw.dpy, RootWindow(xw.dpy, screen), left, top, (unsigned)width,
	                       (unsigned)height, 0, depth, InputOutput, visual,
	                       CWBackPixmap | CWBorderPixel | CWColormap | CWEventMask, &wa);
	if (!xw.win || !backbuffer_init(&xw.bb, xw.dpy, xw.win, visual, depth, true, err, errlen)) {
		if (!xw.win)
			snprintf(err, errlen, "cannot create a window");
		close_display();
		return false;
	}
	xerror_watch_top_window(xw.win);
	if (!backbuffer_resize(&xw.bb, width, height) || pipe(xw.wake) != 0) {
		snprintf(err, errlen, "out of memory for a %dx%d window", width, height);
		close_display();
		return false;
	}
	for (int i = 0; i < 2; i++) {
		fcntl(xw.wake[i], F_SETFL, O_NONBLOCK);
		fcntl(xw.wake[i], F_SETFD, FD_CLOEXEC);
	}
	fcntl(ConnectionNumber(xw.dpy), F_SETFD, FD_CLOEXEC);
	canvas_clear(&xw.bb.canvas, 0);
	set_hints(width, height, title, left, top);
	XMapWindow(xw.dpy, xw.win);
	XSync(xw.dpy, False);
	pthread_mutex_lock(&xw.qlock);
	xw.quit = false;
	xw.torn = false;
	xw.key_head = xw.key_count = 0;
	memset(xw.clicks, 0, sizeof xw.clicks);
	memset(xw.vk_down, 0, sizeof xw.vk_down);
	memset(xw.vk_pressed, 0, sizeof xw.vk_pressed);
	xw.px = xw.py = -1;
	pthread_mutex_unlock(&xw.qlock);
	xw.last_present = 0;
	if (pthread_create(&xw.thread, NULL, run, NULL) != 0) {
		snprintf(err, errlen, "cannot start the window's thread");
		close_display();
		return false;
	}
	xw.running = true;
	return true;
}

void xwin_changed(void)
{
	if (xw.running)
		wake_thread();
}

void xwin_flush(void)
{
	if (!xw.running)
		return;
	pthread_mutex_lock(&xw.qlock);
	if (!xw.torn && !atomic_load(&gfx()->dirty)) {
		pthread_mutex_unlock(&xw.qlock);
		return; /* the window shows every store the program made */
	}
	uint64_t mine = ++xw.flush_req;
	wake_thread();
	while (xw.flush_done < mine && !xw.quit)
		pthread_cond_wait(&xw.qcond, &xw.qlock);
	pthread_mutex_unlock(&xw.qlock);
}

int xwin_key(bool wait)
{
	pthread_mutex_lock(&xw.qlock);
	while (wait && xw.key_count == 0 && !xw.quit)
		pthread_cond_wait(&xw.qcond, &xw.qlock);
	int code = -1;
	if (xw.key_count > 0) {
		code = xw.keys[xw.key_head];
		xw.key_head = (xw.key_head + 1) % KEY_QUEUE;
		xw.key_count--;
	}
	pthread_mutex_unlock(&xw.qlock);
	return code;
}

bool xwin_key_ready(void)
{
	pthread_mutex_lock(&xw.qlock);
	bool ready = xw.key_count > 0;
	pthread_mutex_unlock(&xw.qlock);
	return ready;
}

bool xwin_vkey(int vk, bool *pressed)
{
	if (vk < 0 || vk > 255) {
		*pressed = false;
		return false;
	}
	pthread_mutex_lock(&xw.qlock);
	bool down = xw.vk_down[vk];
	*pressed = xw.vk_pressed[vk];
	xw.vk_pressed[vk] = false;
	pthread_mutex_unlock(&xw.qlock);
	return down;
}

bool xwin_mouse(int kind, bool take, int *x, int *y)
{
	if (kind < WM_MOUSEMOVE || kind > WM_MBUTTONDBLCLK)
		return false;
	pthread_mutex_lock(&xw.qlock);
	ClickQueue *q = &xw.clicks[kind - WM_MOUSEMOVE];
	bool any = q->count > 0;
	if (any) {
		*x = q->x[q->head];
		*y = q->y[q->head];
		if (take) {
			q->head = (q->head + 1) % MOUSE_QUEUE;
			q->count--;
		}
	}
	pthread_mutex_unlock(&xw.qlock);
	return any;
}

void xwin_mouse_clear(int kind)
{
	if (kind < WM_MOUSEMOVE || kind > WM_MBUTTONDBLCLK)
		return;
	pthread_mutex_lock(&xw.qlock);
	xw.clicks[kind - WM_MOUSEMOVE].count = 0;
	pthread_mutex_unlock(&xw.qlock);
}

void xwin_pointer(int *x, int *y)
{
	pthread_mutex_lock(&xw.qlock);
	*x = xw.px;
	*y = xw.py;
	pthread_mutex_unlock(&xw.qlock);
}

bool xwin_close(void)
{
	if (!xw.running)
		return true;
	if (pthread_equal(pthread_self(), xw.thread))
		return false;
	/* The thread presents what is dirty before it stops. */
	pthread_mutex_lock(&xw.qlock);
	xw.quit = true;
	pthread_cond_broadcast(&xw.qcond);
	pthread_mutex_unlock(&xw.qlock);
	wake_thread();
	pthread_join(xw.thread, NULL);
	xw.running = false;
	close_display();
	return true;
}
