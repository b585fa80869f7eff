#ifndef CGLAB_WMWINDOW_H
#define CGLAB_WMWINDOW_H

/*
 * What every top-level window cglab makes (the lab window, and the student
 * library's graphics window) shares: the visual it is drawn in, and what it
 * tells the window manager and the session (ICCCM and EWMH).
 */

#include <stdbool.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

typedef struct {
	Visual *visual;
	int depth;
	Colormap cmap;
	bool own_cmap; /* cmap was created for the visual: XFreeColormap it */
} WmVisual;

/*
 * wm_pick_visual chooses the screen's default visual if it is TrueColor,
 * else a 24-bit TrueColor one with a colormap of its own.  False when there
 * is neither: the default is then kept, for the backbuffer to name it.
 */
bool wm_pick_visual(Display *dpy, int screen, WmVisual *out);

typedef struct {
	Atom protocols, delete_window; /* WM_PROTOCOLS and WM_DELETE_WINDOW */
} WmAtoms;

/* What a window says about itself. */
typedef struct {
	const char *title;              /* UTF-8 (a string that is not is taken as Latin-1) */
	const XSizeHints *size;         /* WM_NORMAL_HINTS, copied */
	const char *res_name, *res_class; /* WM_CLASS */
	int argc;                       /* WM_COMMAND: argv[0..argc-1]; argc 0: none */
	char **argv;
	bool iconic;                    /* WM_HINTS' initial state: iconic, else normal */
} WmSpec;

/*
 * wm_set_properties sets the title (wm_set_title), the size hints, input
 * and initial-state WM hints, WM_CLASS, WM_COMMAND, WM_CLIENT_MACHINE (the
 * host name), WM_LOCALE_NAME (the LC_CTYPE locale of the moment),
 * _NET_WM_PID, and WM_PROTOCOLS with WM_DELETE_WINDOW, whose atoms it
 * returns.
 */
WmAtoms wm_set_properties(Display *dpy, Window win, const WmSpec *spec);

/*
 * wm_set_title sets WM_NAME and WM_ICON_NAME (STRING when the title is
 * Latin-1, else COMPOUND_TEXT, as ICCCM asks) and _NET_WM_NAME and
 * _NET_WM_ICON_NAME (UTF8_STRING).
 */
void wm_set_title(Display *dpy, Window win, const char *title);

/*
 * wm_own_command reads this process's command line from /proc/self/cmdline
 * into buf and points argv[0..] (at most max) at its words: the library's
 * WM_COMMAND, which has no argv.  Returns the count, 0 where there is no
 * /proc.
 */
int wm_own_command(char *buf, size_t len, char **argv, int max);

#endif
