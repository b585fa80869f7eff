/*
 * The X frontend's event loop.
 *
 * One select() on the connection.  Events already queued inside Xlib do not
 * wake select, so XPending is drained first; the timeout is the next frame
 * deadline on CLOCK_MONOTONIC while the lab animates and the window is
 * visible, and infinite otherwise, so an idle or hidden (unmapped, fully
 * obscured) cglab makes no wake-ups at all.  The picture is redrawn and
 * presented at most once per pass, only when something changed and only
 * while the window is visible; a change made before the window is mapped
 * (the first picture) or while it is hidden is kept until it can be shown,
 * so the first MapNotify always brings the picture, with no input needed.
 *
 * The window ends by the shell's quit (Ctrl+Q, the menu's Quit, or
 * WM_DELETE_WINDOW, each asking first when work is not saved), or another
 * client destroying it (DestroyNotify, or an error naming it first): all
 * status 0.
 */

#include <errno.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <time.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include "app/app.h"
#include "app/outfile.h"
#include "app/recorder.h"
#include "app/replay.h"
#include "app/uiscale.h"
#include "cglab/exercise.h"
#include "xlib/backbuffer.h"
#include "x11/menuwin.h"
#include "x11/window.h"
#include "x11/x11.h"
#include "xlib/xerror.h"
#include "x11/xresources.h"

typedef struct {
	Display *dpy;
	TopWindow top;
	Backbuffer bb;
	MenuWindow menu;
	App *app;
	int scale;             /* the interface scale: the shell draws into logical, shown s times */
	Canvas logical;        /* the shell's picture when scale > 1 (else bb.canvas is it) */
	bool running;
	bool need_draw;        /* the shell's picture changed since it was last drawn */
	bool need_present;     /* the window lost its pixels (Expose, map, resize) */
	bool resize_pending;   /* a ConfigureNotify (ours or the root's) not yet applied */
	int win_w, win_h;      /* the window's size, from ConfigureNotify */
	int root_w, root_h;    /* the screen's size: the cap on the picture */
	bool mapped;
	bool obscured;         /* VisibilityNotify said fully obscured */
	bool window_gone;      /* destroyed by another client */
	char title[64];
	int64_t next_frame;    /* deadline of the next tick, ns */
	int64_t anim_start;    /* when animation time started counting */
	uint64_t ms_sent;      /* animation ms delivered since anim_start */
	bool animating;
	int64_t frame_ns;      /* the frame period, from --fps */
	FILE *frame_log;       /* --frame-log: one line per presented frame */
	FILE *record;          /* --record: the input as an event script */
	const char *record_path;
	bool record_failed;    /* a write to it failed (reported): the exit status is 1 */
	Recorder recorder;
} X;

static int64_t now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* The local time of day in seconds, for the labs' clocks. */
static double wall_clock(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	struct tm tm;
	time_t secs = ts.tv_sec;
	if (!localtime_r(&secs, &tm))
		return -1;
	return tm.tm_hour * 3600.0 + tm.tm_min * 60.0 + tm.tm_sec + ts.tv_nsec / 1e9;
}

/* The clock that names the pictures Ctrl+S saves. */
static bool local_now(void *ctx, struct tm *now)
{
	(void)ctx;
	time_t t = time(NULL);
	return localtime_r(&t, now) != NULL;
}

/* Keysyms to the abstract key codes: mostly the identity. */
static unsigned translate_key(XKeyEvent *ev, unsigned *mods)
{
	char buf[8];
	KeySym ks = NoSymbol;
	XLookupString(ev, buf, sizeof buf, &ks, NULL);
	*mods = ev->state & (ShiftMask | ControlMask | Mod1Mask);
	*mods = (*mods & ShiftMask ? MOD_SHIFT : 0) | (*mods & ControlMask ? MOD_CTRL : 0) |
	        (*mods & Mod1Mask ? MOD_ALT : 0);
	if (ks >= XK_KP_0 && ks <= XK_KP_9)
		ks = '0' + (ks - XK_KP_0);
	switch (ks) {
	case XK_KP_Add: ks = '+'; break;
	case XK_KP_Subtract: ks = '-'; break;
	case XK_KP_Multiply: ks = '*'; break;
	case XK_KP_Divide: ks = '/'; break;
	case XK_KP_Decimal: ks = '.'; break;
	case XK_ISO_Left_Tab: ks = XK_Tab; break;
	default: break;
	}
	/* A printable key already carries its shift level. */
	if (ks >= 0x20 && ks < 0x100)
		*mods &= ~(unsigned)MOD_SHIFT;
	return ks <= 0xffff ? (unsigned)ks : 0;
}

/*
 * Writes text to the --record file.  The file is line-buffered, so a write
 * that fails fails here, at once: it is reported with its own reason and
 * the recording stops (the session goes on; the exit status will be 1).
 */
static void record_write(X *x, const char *text)
{
	if (!x->record)
		return;
	fputs(text, x->record);
	if (!ferror(x->record))
		return;
	fprintf(stderr, "cglab: cannot write %s: %s; recording stops here\n", x->record_path,
	        strerror(errno ? errno : EIO));
	fclose(x->record);
	x->record = NULL;
	x->record_failed = true;
}

/*
 * Gives ev to the shell, and to the --record file unless it is the Quit
 * that quits (so that the recorded script, replayed in the window, does not
 * close it) or one that only asked (recorder_drop_quit).
 */
static void feed(X *x, Event ev)
{
	char lines[1024] = "";
	size_t own = 0;
	if (x->record)
		recorder_event(&x->recorder, x->app, &ev, lines, sizeof lines, &own);
	app_event(x->app, &ev);
	if (x->record) {
		recorder_drop_quit(&x->recorder, x->app, lines, own);
		record_write(x, lines);
	}
}

static void on_key(X *x, XEvent *ev)
{
	unsigned mods, key = translate_key(&ev->xkey, &mods);
	if (!key)
		return;
	if (x->menu.open) {
		int chosen;
		if (menuwin_key(&x->menu, key, &chosen) == MENU_CHOSEN)
			feed(x, (Event){.type = EV_MENU, .id = chosen});
		return;
	}
	feed(x, (Event){.type = EV_KEY, .key = key, .mods = mods});
}

static int held_button(unsigned state)
{
	if (state & Button1Mask)
		return 1;
	if (state & Button2Mask)
		return 2;
	if (state & Button3Mask)
		return 3;
	return 0;
}

static void on_button(X *x, XEvent *ev)
{
	XButtonEvent *b = &ev->xbutton;
	if (x->menu.open)
		return;
	if (b->button == Button3) {
		if (ev->type == ButtonPress) {
			size_t n;
			const MenuEntry *e = app_menu(x->app, &n);
			menuwin_open(&x->menu, e, n, b->x_root, b->y_root, b->time);
		}
		return;
	}
	feed(x, (Event){.type = ev->type == ButtonPress ? EV_PRESS : EV_RELEASE,
	                .x = uiscale_point(b->x, x->scale), .y = uiscale_point(b->y, x->scale),
	                .button = (int)b->button});
}

static void on_motion(X *x, XEvent *ev)
{
	feed(x, (Event){.type = EV_MOTION, .x = uiscale_point(ev->xmotion.x, x->scale),
	                .y = uiscale_point(ev->xmotion.y, x->scale),
	                .button = held_button(ev->xmotion.state)});
}

static void on_configure(X *x, XEvent *ev)
{
	if (ev->xconfigure.window == x->top.root) {
		x->root_w = ev->xconfigure.width;
		x->root_h = ev->xconfigure.height;
	} else if (ev->xconfigure.window == x->top.win) {
		x->win_w = ev->xconfigure.width;
		x->win_h = ev->xconfigure.height;
	} else {
		return;
	}
	x->resize_pending = true;
}

/* Visible: mapped and not fully obscured.  Hidden, nothing is drawn and the clock stops. */
static bool visible(const X *x)
{
	return x->mapped && !x->obscured && !x->window_gone;
}

/*
 * WM_DELETE_WINDOW, the window manager's close: the shell's Quit (app_close),
 * which with unsaved work only asks, so that a second close quits; run()
 * ends when it quits.  An open menu closes first, so the question is seen.
 */
static void on_client_message(X *x, XEvent *ev)
{
	if (ev->xclient.message_type != x->top.wm_protocols ||
	    (Atom)ev->xclient.data.l[0] != x->top.wm_delete)
		return;
	if (x->menu.open)
		menuwin_close(&x->menu);
	app_close(x->app);
}

static void handle(X *x, XEvent *ev)
{
	if (backbuffer_event(&x->bb, ev))
		return;
	if (ev->type == KeyPress) {
		/* The menu's keyboard grab reports keys to its window: on_key routes them. */
		on_key(x, ev);
		return;
	}
	if (ev->xany.window == x->menu.win && x->menu.open) {
		int chosen;
		if (menuwin_event(&x->menu, ev, &chosen) == MENU_CHOSEN)
			feed(x, (Event){.type = EV_MENU, .id = chosen});
		return;
	}
	if (x->menu.open && (ev->type == ButtonPress || ev->type == ButtonRelease ||
	                     ev->type == MotionNotify)) {
		/* Grabbed pointer events are reported to the menu window. */
		int chosen;
		if (menuwin_event(&x->menu, ev, &chosen) == MENU_CHOSEN)
			feed(x, (Event){.type = EV_MENU, .id = chosen});
		return;
	}
	switch (ev->type) {
	case ButtonPress:
	case ButtonRelease: on_button(x, ev); break;
	case MotionNotify: on_motion(x, ev); break;
	case ConfigureNotify: on_configure(x, ev); break;
	case Expose:
		if (ev->xexpose.count == 0)
			x->need_present = true;
		break;
	case MapNotify:
		if (ev->xmap.window == x->top.win) {
			x->mapped = true;
			x->need_present = true;
		}
		break;
	case UnmapNotify:
		if (ev->xunmap.window == x->top.win)
			x->mapped = false;
		break;
	case VisibilityNotify:
		x->obscured = ev->xvisibility.state == VisibilityFullyObscured;
		break;
	case DestroyNotify:
		if (ev->xdestroywindow.window == x->top.win) {
			x->window_gone = true; /* closed by another client: as the user closing it */
			x->running = false;
		}
		break;
	case ClientMessage: on_client_message(x, ev); break;
	default: break;
	}
}

/*
 * Makes the backbuffer w x h and, at a scale above 1, the shell's picture
 * (w / s) x (h / s); false (nothing changed) if out of memory.
 */
static bool resize_pictures(X *x, int w, int h)
{
	if (x->scale == 1)
		return backbuffer_resize(&x->bb, w, h);
	Canvas logical;
	if (!canvas_new(&logical, uiscale_logical(w, x->scale), uiscale_logical(h, x->scale)))
		return false;
	if (!backbuffer_resize(&x->bb, w, h)) {
		canvas_free(&logical);
		return false;
	}
	canvas_free(&x->logical);
	x->logical = logical;
	return true;
}

/* The size of the shell's picture: the backbuffer's, in the lab's pixels. */
static Event resize_event(const X *x)
{
	return (Event){.type = EV_RESIZE, .width = uiscale_logical(x->bb.width, x->scale),
	               .height = uiscale_logical(x->bb.height, x->scale)};
}

/*
 * Applies a pending resize.  The picture is the window's size but at most
 * the screen's (the root window, which spans every monitor): a window larger
 * than the screen can never show more at once, and shows the picture in its
 * top-left corner with black beyond.  Out of memory, the previous picture
 * stays and the status line says so; the session goes on.
 */
static void apply_resize(X *x)
{
	if (!x->resize_pending)
		return;
	x->resize_pending = false;
	x->need_present = true; /* the part beyond the picture may have changed */
	int w = x->win_w < x->root_w ? x->win_w : x->root_w;
	int h = x->win_h < x->root_h ? x->win_h : x->root_h;
	if (w <= 0 || h <= 0 || (w == x->bb.width && h == x->bb.height))
		return;
	if (!resize_pictures(x, w, h)) {
		char what[96], notice[128];
		snprintf(what, sizeof what, "a %dx%d picture; keeping %dx%d", w, h, x->bb.width,
		         x->bb.height);
		fprintf(stderr, "cglab: not enough memory for %s\n", what);
		snprintf(notice, sizeof notice, "Not enough memory for %s", what);
		app_notice(x->app, notice);
		return;
	}
	feed(x, resize_event(x));
}

/* Delivers the animation time elapsed since the last tick. */
static void tick(X *x, int64_t now)
{
	/* Hidden, the clock stops (no wake-ups); shown again, it restarts from now. */
	bool anim = app_animating(x->app) && visible(x);
	if (anim && !x->animating) {
		x->anim_start = now;
		x->ms_sent = 0;
		x->next_frame = now + x->frame_ns;
	}
	x->animating = anim;
	if (!anim || now < x->next_frame)
		return;
	uint64_t total_ms = (uint64_t)((now - x->anim_start) / 1000000);
	if (total_ms > x->ms_sent) {
		feed(x, (Event){.type = EV_TICK, .ms = (unsigned)(total_ms - x->ms_sent),
		                .wall = wall_clock()});
		x->ms_sent = total_ms;
	}
	x->next_frame += x->frame_ns;
	if (x->next_frame <= now) /* fell behind: skip, don't burst */
		x->next_frame = now + x->frame_ns;
}

static void draw_if_needed(X *x)
{
	/* A change made while hidden is kept until the window can show it. */
	if (app_take_dirty(x->app))
		x->need_draw = true;
	if (x->window_gone)
		return;
	if (strcmp(x->title, app_title(x->app)) != 0) {
		snprintf(x->title, sizeof x->title, "%s", app_title(x->app));
		topwin_set_title(&x->top, x->title);
	}
	if (!visible(x) || (!x->need_draw && !x->need_present))
		return;
	if (x->need_draw) {
		backbuffer_wait(&x->bb);
		if (x->scale > 1) {
			app_draw(x->app, &x->logical);
			uiscale_magnify(&x->logical, &x->bb.canvas, x->scale);
		} else {
			app_draw(x->app, &x->bb.canvas);
		}
		x->need_draw = false;
	}
	backbuffer_present(&x->bb);
	if (x->need_present)
		backbuffer_clear_beyond(&x->bb, x->win_w, x->win_h);
	x->need_present = false;
	if (x->frame_log)
		fprintf(x->frame_log, "%lld\n", (long long)now_ns());
}

static int wait_for_input(X *x)
{
	int fd = ConnectionNumber(x->dpy);
	for (;;) {
		fd_set rd;
		FD_ZERO(&rd);
		FD_SET(fd, &rd);
		struct timeval tv, *timeout = NULL;
		if (x->animating) {
			int64_t left = x->next_frame - now_ns();
			if (left < 0)
				left = 0;
			tv.tv_sec = (time_t)(left / 1000000000);
			tv.tv_usec = (suseconds_t)(left % 1000000000 / 1000);
			timeout = &tv;
		}
		int r = select(fd + 1, &rd, NULL, NULL, timeout);
		if (r >= 0)
			return 0;
		if (errno != EINTR) {
			perror("cglab: select");
			return -1;
		}
	}
}

static int run(X *x)
{
	while (x->running) {
		while (XPending(x->dpy) && x->running && !app_quit_requested(x->app)) {
			XEvent ev;
			XNextEvent(x->dpy, &ev);
			handle(x, &ev);
		}
		if (xerror_top_window_gone())
			x->window_gone = true;
		if (!x->running || x->window_gone || app_quit_requested(x->app))
			break;
		apply_resize(x);
		tick(x, now_ns());
		draw_if_needed(x);
		XFlush(x->dpy);
		if (XPending(x->dpy))
			continue;
		if (wait_for_input(x) < 0)
			return 1;
	}
	return 0;
}

/* script_file_open's sink: the --script's lines, copied into the --record file as read. */
static void record_script_line(void *ctx, const char *line, size_t len)
{
	X *x = ctx;
	if (!x->record)
		return;
	fwrite(line, 1, len, x->record);
	record_write(x, "\n");
}

/*
 * Replays a script into the shell before the window appears; 0, or an exit
 * status.  The script is read once, checked whole, and copied into the
 * --record file as it is read (so a FIFO or a pipe works too), then
 * replayed (app/script_file.h).
 */
static int replay_file(X *x, const char *path)
{
	ScriptFile sf;
	char err[512];
	if (x->record) {
		char head[4200];
		snprintf(head, sizeof head, "# from --script %s\n", path);
		record_write(x, head);
	}
	ScriptStatus st = script_file_open(&sf, path, record_script_line, x, err, sizeof err);
	if (st == SCRIPT_OK) {
		st = replay_script_file(x->app, &sf, err, sizeof err);
		script_file_close(&sf);
	}
	if (st != SCRIPT_OK)
		fprintf(stderr, "cglab: %s\n", err);
	return (int)st;
}

/*
 * cglab --exercise ALGO --seed N: poses the task before the --script, and
 * records it as the script line that poses it (script.h); 0, or 1 when it
 * cannot be posed (reported).
 */
static int pose_exercise(X *x, const Options *o)
{
	char line[96], err[256];
	snprintf(line, sizeof line, "exercise %s %d\n", exercise_name((ExerciseAlgo)o->exercise),
	         o->exercise_seed);
	if (x->record)
		record_write(x, line);
	if (!app_pose_exercise(x->app, o->exercise, o->exercise_seed, err, sizeof err)) {
		fprintf(stderr, "cglab: --exercise: %s\n", err);
		return 1;
	}
	return 0;
}

/*
 * Opens the --record file and writes the session's start: the window's size
 * and the starting screen (the --script replayed at start-up follows, as
 * replay_file reads it).
 */
static bool start_record(X *x, const Options *o)
{
	char err[256];
	x->record_path = o->record;
	if (!(x->record = outfile_stream(o->record, err, sizeof err))) {
		fprintf(stderr, "cglab: cannot write %s: %s\n", o->record, err);
		return false;
	}
	setvbuf(x->record, NULL, _IOLBF, 0); /* complete up to the last event if cglab is killed */
	char lines[1024];
	recorder_start(&x->recorder, x->app, lines, sizeof lines);
	record_write(x, lines);
	return x->record != NULL;
}

/* Writes the held-back motion and closes the --record file; false (reported) on a write error. */
static bool finish_record(X *x, const char *path)
{
	char lines[1024];
	recorder_finish(&x->recorder, lines, sizeof lines);
	record_write(x, lines);
	if (!x->record)
		return false;
	int e = fclose(x->record) != 0 ? errno : 0;
	x->record = NULL;
	if (e)
		fprintf(stderr, "cglab: cannot write %s: %s\n", path, strerror(e));
	return e == 0;
}

int x11_run(const Options *o)
{
	const char *name = o->display ? o->display : XDisplayName(NULL);
	Display *dpy = XOpenDisplay(o->display);
	if (!dpy) {
		fprintf(stderr,
		        "cglab: cannot open display '%s'; set DISPLAY or -display, or run without a "
		        "display: cglab --render LAB -o out.ppm (or under xvfb-run)\n",
		        name && *name ? name : "");
		return 1;
	}
	xerror_install("cglab", DisplayString(dpy));
	/* The user's character set, for WM_LOCALE_NAME; the rest of the C locale stays. */
	if (!setlocale(LC_CTYPE, "") || !XSupportsLocale())
		setlocale(LC_CTYPE, "C");
	Options with_resources = *o;
	XrmDatabase db = xresources_apply(dpy, &with_resources);
	o = &with_resources;
	X x = {.dpy = dpy, .running = true, .scale = o->scale};
	char err[256];
	int status = 1;
	if (!topwin_create(&x.top, dpy, o, x.scale, err, sizeof err) ||
	    !backbuffer_init(&x.bb, dpy, x.top.win, x.top.visual, x.top.depth, !o->no_shm, err,
	                     sizeof err) ||
	    !menuwin_init(&x.menu, dpy, x.top.root, x.top.visual, x.top.depth, x.top.cmap, x.scale,
	                  err, sizeof err)) {
		fprintf(stderr, "cglab: display %s: %s\n", DisplayString(dpy), err);
		goto out;
	}
	x.win_w = x.top.width;
	x.win_h = x.top.height;
	x.root_w = DisplayWidth(dpy, x.top.screen);
	x.root_h = DisplayHeight(dpy, x.top.screen);
	x.need_draw = true;
	xerror_watch_top_window(x.top.win);
	/* The root's ConfigureNotify tells when the screen changes size (RandR). */
	XSelectInput(dpy, x.top.root, StructureNotifyMask);
	int w = x.win_w < x.root_w ? x.win_w : x.root_w, h = x.win_h < x.root_h ? x.win_h : x.root_h;
	x.app = app_new(uiscale_logical(w, x.scale), uiscale_logical(h, x.scale));
	if (!x.app || !resize_pictures(&x, w, h) || (o->lab && !app_open(x.app, lab_find(o->lab))) ||
	    (o->show && !app_show_run(x.app, o->show))) {
		fprintf(stderr, "cglab: out of memory\n");
		goto out;
	}
	app_set_clock(x.app, local_now, NULL);
	app_set_scale(x.app, x.scale);
	Recolour colours;
	xresources_colours(dpy, o, &colours);
	app_set_recolour(x.app, &colours);
	app_set_light(x.app, o->light);
	app_set_max_rows(x.app, o->max_rows);
	app_set_report(x.app, app_report_stderr, NULL);
	x.frame_ns = 1000000000LL / o->fps;
	if (o->record && !start_record(&x, o)) {
		status = 1;
		goto out;
	}
	if (o->exercise >= 0 && (status = pose_exercise(&x, o)) != 0)
		goto out;
	if (o->script && (status = replay_file(&x, o->script)) != 0)
		goto out;
	int aw, ah; /* a script (a recorded one) may have resized the shell: back to the window */
	app_size(x.app, &aw, &ah);
	Event fit = resize_event(&x);
	if (aw != fit.width || ah != fit.height)
		feed(&x, fit);
	status = 1;
	if (o->frame_log && !(x.frame_log = outfile_stream(o->frame_log, err, sizeof err))) {
		fprintf(stderr, "cglab: cannot write %s: %s\n", o->frame_log, err);
		goto out;
	}
	if (x.frame_log)
		setvbuf(x.frame_log, NULL, _IOLBF, 0); /* readable while cglab runs */
	XMapWindow(dpy, x.top.win);
	status = run(&x);
	if ((x.record_failed || (x.record && !finish_record(&x, o->record))) && status == 0)
		status = 1;
out:
	if (x.record)
		fclose(x.record);
	if (x.window_gone)
		x.top.win = 0; /* nothing left to destroy */
	if (x.frame_log)
		fclose(x.frame_log);
	app_free(x.app);
	menuwin_free(&x.menu);
	backbuffer_free(&x.bb);
	canvas_free(&x.logical);
	topwin_destroy(&x.top);
	XCloseDisplay(dpy);
	if (db)
		XrmDestroyDatabase(db);
	return status;
}
