#include <check.h>
#include <stdio.h>
#include <X11/Xutil.h>

#include "cglab/ppm.h"
#include "xoracle.h"

void oracle_open(Oracle *o, const char *display, int width, int height)
{
	o->dpy = XOpenDisplay(display);
	ck_assert_msg(o->dpy != NULL, "cannot open %s", display);
	o->width = width;
	o->height = height;
	o->pix = XCreatePixmap(o->dpy, DefaultRootWindow(o->dpy), (unsigned)width, (unsigned)height, 24);
	o->gc = XCreateGC(o->dpy, o->pix, 0, NULL);
	oracle_clear(o);
}

void oracle_close(Oracle *o)
{
	XFreeGC(o->dpy, o->gc);
	XFreePixmap(o->dpy, o->pix);
	XCloseDisplay(o->dpy);
}

void oracle_clear(Oracle *o)
{
	XSetForeground(o->dpy, o->gc, 0);
	XFillRectangle(o->dpy, o->pix, o->gc, 0, 0, (unsigned)o->width, (unsigned)o->height);
	XSetForeground(o->dpy, o->gc, 0xffffff);
}

void oracle_read(Oracle *o, Canvas *c)
{
	XImage *img = XGetImage(o->dpy, o->pix, 0, 0, (unsigned)o->width, (unsigned)o->height,
	                        AllPlanes, ZPixmap);
	ck_assert_ptr_nonnull(img);
	for (int y = 0; y < o->height; y++)
		for (int x = 0; x < o->width; x++)
			c->pixels[y * c->stride + x] = (uint32_t)XGetPixel(img, x, y) & 0xffffff;
	XDestroyImage(img);
}

long oracle_diff(const Canvas *a, const Canvas *b, const char *tag)
{
	long n = 0;
	Canvas d;
	canvas_new(&d, a->width, a->height);
	for (int y = 0; y < a->height; y++)
		for (int x = 0; x < a->width; x++) {
			bool pa = a->pixels[y * a->stride + x] != 0, pb = b->pixels[y * b->stride + x] != 0;
			d.pixels[y * d.stride + x] = pa == pb ? (pa ? 0x404040 : 0) : (pa ? 0xff0000 : 0x00ff00);
			n += pa != pb;
		}
	if (n) {
		char path[256];
		snprintf(path, sizeof path, "/tmp/cglab-%s-ours.ppm", tag);
		ppm_save(path, a);
		snprintf(path, sizeof path, "/tmp/cglab-%s-x.ppm", tag);
		ppm_save(path, b);
		snprintf(path, sizeof path, "/tmp/cglab-%s-diff.ppm", tag);
		ppm_save(path, &d);
		fprintf(stderr, "%s: %ld pixels differ; see %s (red: ours only, green: X only)\n", tag,
		        n, path);
	}
	canvas_free(&d);
	return n;
}
