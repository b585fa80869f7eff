#ifndef CGLAB_WINDOW_H
#define CGLAB_WINDOW_H

/*
 * The top-level window and its window-manager conventions (wmwindow.h):
 * WM_CLASS (the resource name, Cglab), the title, WM_COMMAND, the size
 * hints and window gravity of the user's -geometry, -iconic, and a TrueColor
 * visual (the default one, or a 24-bit TrueColor one when the default is not).
 */

#include <X11/Xlib.h>

#include "app/options.h"

typedef struct {
	Display *dpy;
	int screen;
	Window root, win;
	Visual *visual;
	int depth;
	Colormap cmap;
	bool own_cmap;
	Atom wm_protocols, wm_delete;
	int width, height;
	const char *fixed_title; /* -title, or NULL: the shell's title with the name */
	const char *name;        /* the resource name (-name, $RESOURCE_NAME, cglab) */
} TopWindow;

enum { MIN_WIDTH = 160, MIN_HEIGHT = 120 }; /* at scale 1 */

/*
 * topwin_create makes (but does not map) the window: -geometry's size, else
 * the default size at the interface scale that fits the screen
 * (uiscale.h), at -geometry's place; -title, -name and -iconic as o says.
 * False with err on failure.
 */
bool topwin_create(TopWindow *t, Display *dpy, const Options *o, int scale, char *err,
                   size_t errlen);

/* topwin_set_icon sets _NET_WM_ICON to cglab's icon at 16, 32 and 48 pixels. */
void topwin_set_icon(TopWindow *t);

/*
 * topwin_title is the window's title for the shell's app_title ("cglab" or
 * "cglab: Lines"): -title whole when given, else app_title with the
 * resource name for "cglab" (-name foo: "foo: Lines"), as Xt's title
 * defaults to the name.
 */
void topwin_title(const TopWindow *t, const char *app_title, char *buf, size_t len);

/* topwin_set_title sets the title (wm_set_title) that topwin_title makes of app_title. */
void topwin_set_title(TopWindow *t, const char *app_title);

void topwin_destroy(TopWindow *t);

#endif
