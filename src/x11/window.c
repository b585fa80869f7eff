#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <X11/Xatom.h>
#include <X11/Xutil.h>

#include "app/icon.h"
#include "app/resources.h"
#include "app/uiscale.h"
#include "x11/window.h"
#include "xlib/wmwindow.h"

/*
 * Where -geometry puts a w x h window on an sw x sh screen, as XWMGeometry
 * does (no border): a negative offset is from the right or bottom edge,
 * which the window gravity keeps it to (-0-0: SouthEast, the corner),
 * so that a window manager adding its frame moves it inwards.
 */
static void place(const Geometry *g, int sw, int sh, int w, int h, int *x, int *y, int *gravity)
{
	*x = *y = 0;
	*gravity = NorthWestGravity;
	if (!g->has_pos)
		return;
	*x = g->x_negative ? sw - w - g->x : g->x;
	*y = g->y_negative ? sh - h - g->y : g->y;
	static const int gravities[2][2] = {{NorthWestGravity, SouthWestGravity},
	                                    {NorthEastGravity, SouthEastGravity}};
	*gravity = gravities[g->x_negative][g->y_negative];
}

bool topwin_create(TopWindow *t, Display *dpy, const Options *o, int scale, char *err,
                   size_t errlen)
{
	const Geometry *g = &o->geometry;
	memset(t, 0, sizeof *t);
	t->dpy = dpy;
	t->screen = DefaultScreen(dpy);
	t->root = RootWindow(dpy, t->screen);
	t->fixed_title = o->title;
	t->name = resource_name(o);
	WmVisual v;
	wm_pick_visual(dpy, t->screen, &v); /* without TrueColor the backbuffer names the visual */
	t->visual = v.visual;
	t->depth = v.depth;
	t->cmap = v.cmap;
	t->own_cmap = v.own_cmap;
	int sw = DisplayWidth(dpy, t->screen), sh = DisplayHeight(dpy, t->screen);
	/* The default fits the screen it opens on; -geometry's size wins. */
	uiscale_window_size(sw, sh, scale, MIN_WIDTH * scale, MIN_HEIGHT * scale, &t->width,
	                    &t->height);
	if (g->has_size) {
		t->width = g->width;
		t->height = g->height;
	}
	int x, y, gravity;
	place(g, sw, sh, t->width, t->height, &x, &y, &gravity);
	XSetWindowAttributes wa = {
		.background_pixmap = None,
		.border_pixel = 0,
		.colormap = t->cmap,
		.bit_gravity = NorthWestGravity,
		.event_mask = ExposureMask | StructureNotifyMask | KeyPressMask | ButtonPressMask |
		              ButtonReleaseMask | PointerMotionMask | LeaveWindowMask |
		              VisibilityChangeMask,
	};
	t->win = XCreateWindow(dpy, t->root, x, y, (unsigned)t->width, (unsigned)t->height, 0,
	                       t->depth, InputOutput, t->visual,
	                       CWBackPixmap | CWBorderPixel | CWColormap | CWBitGravity | CWEventMask,
	                       &wa);
	if (!t->win) {
		snprintf(err, errlen, "cannot create a window");
		return false;
	}

	XSizeHints size = {
		.flags = PMinSize | (g->has_size ? USSize : PSize) | (g->has_pos ? USPosition : 0) |
		         PWinGravity,
		.min_width = MIN_WIDTH * scale,
		.min_height = MIN_HEIGHT * scale,
		.width = t->width,
		.height = t->height,
		.x = x,
		.y = y,
		.win_gravity = gravity,
	};
	char title[128];
	topwin_title(t, "cglab", title, sizeof title);
	WmSpec spec = {.title = title, .size = &size, .res_name = t->name, .res_class = "Cglab",
	               .argc = o->argc, .argv = o->argv, .iconic = o->iconic};
	WmAtoms atoms = wm_set_properties(dpy, t->win, &spec);
	t->wm_protocols = atoms.protocols;
	t->wm_delete = atoms.delete_window;
	topwin_set_icon(t);
	return true;
}

void topwin_set_icon(TopWindow *t)
{
	static const int sizes[] = {16, 32, 48};
	/* _NET_WM_ICON: for each size, width, height, then ARGB pixels, as longs. */
	enum { TOTAL = 3 * 2 + 16 * 16 + 32 * 32 + 48 * 48 };
	long *data = malloc(TOTAL * sizeof *data);
	if (!data)
		return;
	size_t k = 0;
	for (int i = 0; i < 3; i++) {
		Canvas c;
		if (!canvas_new(&c, sizes[i], sizes[i]))
			break;
		icon_draw(&c);
		data[k++] = sizes[i];
		data[k++] = sizes[i];
		for (int p = 0; p < sizes[i] * sizes[i]; p++)
			data[k++] = (long)(0xff000000u | c.pixels[p]);
		canvas_free(&c);
	}
	XChangeProperty(t->dpy, t->win, XInternAtom(t->dpy, "_NET_WM_ICON", False), XA_CARDINAL, 32,
	                PropModeReplace, (unsigned char *)data, (int)k);
	free(data);
}

void topwin_title(const TopWindow *t, const char *app_title, char *buf, size_t len)
{
	static const char own[] = "cglab";
	if (t->fixed_title)
		snprintf(buf, len, "%s", t->fixed_title);
	else if (!strncmp(app_title, own, strlen(own)))
		snprintf(buf, len, "%s%s", t->name, app_title + strlen(own));
	else
		snprintf(buf, len, "%s", app_title);
}

void topwin_set_title(TopWindow *t, const char *app_title)
{
	char title[128];
	topwin_title(t, app_title, title, sizeof title);
	wm_set_title(t->dpy, t->win, title);
}

void topwin_destroy(TopWindow *t)
{
	if (t->win)
		XDestroyWindow(t->dpy, t->win);
	if (t->own_cmap)
		XFreeColormap(t->dpy, t->cmap);
	t->win = 0;
}
