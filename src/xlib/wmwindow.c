#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <X11/Xatom.h>

#include "cglab/utf8.h"
#include "xlib/wmwindow.h"

bool wm_pick_visual(Display *dpy, int screen, WmVisual *out)
{
	out->visual = DefaultVisual(dpy, screen);
	out->depth = DefaultDepth(dpy, screen);
	out->cmap = DefaultColormap(dpy, screen);
	out->own_cmap = false;
	if (out->visual->class == TrueColor)
		return true;
	XVisualInfo vi;
	if (!XMatchVisualInfo(dpy, screen, 24, TrueColor, &vi))
		return false;
	out->visual = vi.visual;
	out->depth = vi.depth;
	out->cmap = XCreateColormap(dpy, RootWindow(dpy, screen), vi.visual, AllocNone);
	out->own_cmap = true;
	return true;
}

void wm_set_title(Display *dpy, Window win, const char *title)
{
	char *utf8 = utf8_or_latin1(title);
	if (!utf8)
		return;
	XTextProperty tp;
	if (Xutf8TextListToTextProperty(dpy, &utf8, 1, XStdICCTextStyle, &tp) >= Success) {
		XSetWMName(dpy, win, &tp);
		XSetWMIconName(dpy, win, &tp);
		XFree(tp.value);
	}
	Atom utf8_string = XInternAtom(dpy, "UTF8_STRING", False);
	static const char *const names[] = {"_NET_WM_NAME", "_NET_WM_ICON_NAME"};
	for (int i = 0; i < 2; i++)
		XChangeProperty(dpy, win, XInternAtom(dpy, names[i], False), utf8_string, 8,
		                PropModeReplace, (const unsigned char *)utf8, (int)strlen(utf8));
	free(utf8);
}

WmAtoms wm_set_properties(Display *dpy, Window win, const WmSpec *spec)
{
	XSizeHints *sh = XAllocSizeHints();
	XWMHints *wm = XAllocWMHints();
	XClassHint *cls = XAllocClassHint();
	if (sh)
		*sh = *spec->size;
	if (wm) {
		wm->flags = InputHint | StateHint;
		wm->input = True;
		wm->initial_state = spec->iconic ? IconicState : NormalState;
	}
	if (cls) {
		cls->res_name = (char *)spec->res_name;
		cls->res_class = (char *)spec->res_class;
	}
	/* No names here: wm_set_title sets them, right for any title. */
	XmbSetWMProperties(dpy, win, NULL, NULL, spec->argv, spec->argc, sh, wm, cls);
	XFree(sh);
	XFree(wm);
	XFree(cls);
	wm_set_title(dpy, win, spec->title);
	long pid = (long)getpid(); /* with WM_CLIENT_MACHINE, which XmbSetWMProperties set */
	XChangeProperty(dpy, win, XInternAtom(dpy, "_NET_WM_PID", False), XA_CARDINAL, 32,
	                PropModeReplace, (unsigned char *)&pid, 1);
	WmAtoms a = {XInternAtom(dpy, "WM_PROTOCOLS", False),
	             XInternAtom(dpy, "WM_DELETE_WINDOW", False)};
	XSetWMProtocols(dpy, win, &a.delete_window, 1);
	return a;
}

int wm_own_command(char *buf, size_t len, char **argv, int max)
{
	FILE *f = fopen("/proc/self/cmdline", "rb");
	if (!f)
		return 0;
	size_t n = fread(buf, 1, len - 1, f);
	fclose(f);
	if (n == len - 1)
		return 0; /* cut: better none than a wrong one */
	buf[n] = '\0';
	int argc = 0;
	for (size_t i = 0; i < n && argc < max; i += strlen(buf + i) + 1)
		argv[argc++] = buf + i;
	return argc;
}
