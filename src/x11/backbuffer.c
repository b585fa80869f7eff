#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include "backbuffer.h"
#include "xerror.h"

static const char *class_name(int c)
{
	static const char *const names[] = {"StaticGray", "GrayScale", "StaticColor",
	                                    "PseudoColor", "TrueColor", "DirectColor"};
	return c >= 0 && c < 6 ? names[c] : "unknown";
}

bool backbuffer_init(Backbuffer *b, Display *dpy, Window win, Visual *visual, int depth,
                     bool use_shm, char *err, size_t errlen)
{
	memset(b, 0, sizeof *b);
	b->dpy = dpy;
	b->win = win;
	b->visual = visual;
	b->depth = depth;
	if (visual->class != TrueColor) {
		snprintf(err, errlen, "the %s visual (depth %d) is not supported: cglab needs TrueColor",
		         class_name(visual->class), depth);
		return false;
	}
	/* The server's pixel layout for this depth. */
	int nformats = 0, bpp = 0;
	XPixmapFormatValues *fmts = XListPixmapFormats(dpy, &nformats);
	for (int i = 0; i < nformats; i++)
		if (fmts[i].depth == depth)
			bpp = fmts[i].bits_per_pixel;
	XFree(fmts);
	b->format = (PixelFormat){bpp, (uint32_t)visual->red_mask, (uint32_t)visual->green_mask,
	                          (uint32_t)visual->blue_mask, ImageByteOrder(dpy) == MSBFirst};
	if (!pixfmt_valid(&b->format)) {
		snprintf(err, errlen,
		         "the TrueColor visual (depth %d, %d bits per pixel, masks %06lx %06lx %06lx) "
		         "is not supported", depth, bpp, visual->red_mask, visual->green_mask,
		         visual->blue_mask);
		return false;
	}
	b->direct = pixfmt_is_canvas(&b->format);
	b->gc = XCreateGC(dpy, win, 0, NULL);
	int major, minor;
	Bool pixmaps;
	b->shm_ok = use_shm && XShmQueryVersion(dpy, &major, &minor, &pixmaps);
	if (b->shm_ok)
		b->completion = XShmGetEventBase(dpy) + ShmCompletion;
	return true;
}

static void release_image(Backbuffer *b)
{
	backbuffer_wait(b);
	if (!b->image)
		return;
	if (b->shm) {
		XShmDetach(b->dpy, &b->seg);
		XSync(b->dpy, False);
		shmdt(b->seg.shmaddr);
		b->image->data = NULL;
	}
	XDestroyImage(b->image); /* frees data allocated for a plain image */
	b->image = NULL;
	b->shm = false;
	if (!b->direct)
		canvas_free(&b->canvas);
	memset(&b->canvas, 0, sizeof b->canvas);
}

/* Tries a shared image; on any failure leaves no segment and returns false. */
static bool make_shared(Backbuffer *b, int w, int h)
{
	XImage *img = XShmCreateImage(b->dpy, b->visual, (unsigned)b->depth, ZPixmap, NULL, &b->seg,
	                              (unsigned)w, (unsigned)h);
	if (!img)
		return false;
	size_t size = (size_t)img->bytes_per_line * (size_t)img->height;
	b->seg.shmid = shmget(IPC_PRIVATE, size, IPC_CREAT | 0600);
	if (b->seg.shmid < 0) {
		XDestroyImage(img);
		return false;
	}
	b->seg.shmaddr = img->data = shmat(b->seg.shmid, NULL, 0);
	if (b->seg.shmaddr == (char *)-1) {
		shmctl(b->seg.shmid, IPC_RMID, NULL);
		img->data = NULL;
		XDestroyImage(img);
		return false;
	}
	b->seg.readOnly = True;
	xerror_trap_begin(b->dpy);
	Status ok = XShmAttach(b->dpy, &b->seg);
	int code = xerror_trap_end(b->dpy);
	/* Attached or not, the segment goes away with its last user. */
	shmctl(b->seg.shmid, IPC_RMID, NULL);
	if (!ok || code) {
		shmdt(b->seg.shmaddr);
		img->data = NULL;
		XDestroyImage(img);
		return false;
	}
	b->image = img;
	b->shm = true;
	return true;
}

static bool make_plain(Backbuffer *b, int w, int h)
{
	XImage *img = XCreateImage(b->dpy, b->visual, (unsigned)b->depth, ZPixmap, 0, NULL,
	                           (unsigned)w, (unsigned)h, 32, 0);
	if (!img)
		return false;
	img->data = malloc((size_t)img->bytes_per_line * (size_t)h);
	if (!img->data) {
		XDestroyImage(img);
		return false;
	}
	b->image = img;
	return true;
}

bool backbuffer_resize(Backbuffer *b, int w, int h)
{
	release_image(b);
	if (b->shm_ok && !make_shared(b, w, h)) {
		fprintf(stderr, "cglab: MIT-SHM unavailable on this display; using XPutImage\n");
		b->shm_ok = false;
	}
	if (!b->image && !make_plain(b, w, h))
		return false;
	b->width = w;
	b->height = h;
	if (b->direct) {
		canvas_wrap(&b->canvas, (uint32_t *)(void *)b->image->data, w, h,
		            b->image->bytes_per_line / 4);
	} else if (!canvas_new(&b->canvas, w, h)) {
		release_image(b);
		return false;
	}
	return true;
}

void backbuffer_present(Backbuffer *b)
{
	if (!b->image)
		return;
	backbuffer_wait(b);
	if (!b->direct)
		pixfmt_convert(&b->format, &b->canvas, 0, b->height, (unsigned char *)b->image->data,
		               b->image->bytes_per_line);
	if (b->shm) {
		XShmPutImage(b->dpy, b->win, b->gc, b->image, 0, 0, 0, 0, (unsigned)b->width,
		             (unsigned)b->height, True);
		b->busy = true;
	} else {
		XPutImage(b->dpy, b->win, b->gc, b->image, 0, 0, 0, 0, (unsigned)b->width,
		          (unsigned)b->height);
	}
}

static Bool is_completion(Display *dpy, XEvent *ev, XPointer arg)
{
	(void)dpy;
	return ev->type == ((Backbuffer *)(void *)arg)->completion;
}

void backbuffer_wait(Backbuffer *b)
{
	if (!b->busy)
		return;
	XEvent ev;
	XIfEvent(b->dpy, &ev, is_completion, (XPointer)b);
	b->busy = false;
}

bool backbuffer_event(Backbuffer *b, const XEvent *ev)
{
	if (!b->shm_ok && !b->shm)
		return false;
	if (ev->type != b->completion || b->completion == 0)
		return false;
	b->busy = false;
	return true;
}

void backbuffer_free(Backbuffer *b)
{
	release_image(b);
	if (b->gc)
		XFreeGC(b->dpy, b->gc);
	b->gc = NULL;
}
