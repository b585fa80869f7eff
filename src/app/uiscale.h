#ifndef CGLAB_UISCALE_H
#define CGLAB_UISCALE_H

/*
 * The interface scale for HiDPI screens, and the window's default size.
 *
 * At scale s the shell and the labs draw, as at scale 1, into a picture of
 * (window / s) pixels, and every pixel of it is shown as an s x s square:
 * the font, the interface's lines and the labs' own pixels all grow by s and
 * stay square and sharp, and the algorithms still light single pixels of
 * the lab's picture (its "1:1 pixels", each seen s times larger).  The
 * window and --render show the same picture at every scale; event scripts
 * speak of the lab's pixels, so a script replays alike at any scale.
 */

#include <stdbool.h>

#include "cglab/canvas.h"

enum {
	DEFAULT_WIDTH = 800, /* the default picture (window or --render) at scale 1 */
	DEFAULT_HEIGHT = 600,
	MAX_SCALE = 8,
	DPI_PER_SCALE = 96,  /* Xft.dpi of a scale-1 screen */
	SCREEN_MARGIN_W = 32, /* what a default window leaves of the screen: decorations */
	SCREEN_MARGIN_H = 80, /* and a panel or two */
};

/*
 * uiscale_from_dpi turns an Xft.dpi value (a positive decimal number, as
 * "192" or "144.5") into a scale: dpi / 96 rounded to the nearest whole
 * number, a half rounded down (144 dpi gives 1, 145 gives 2), then clamped
 * to 1..MAX_SCALE.  False for anything that is not such a number.
 */
bool uiscale_from_dpi(const char *dpi, int *scale);

/* uiscale_logical is the lab's side for a window side of device pixels: floor(device / s), at least 1. */
int uiscale_logical(int device, int s);

/* uiscale_point maps a window coordinate (any sign) to the lab's: floor(v / s). */
int uiscale_point(int v, int s);

/*
 * uiscale_magnify shows src in dst at scale s: src's pixel (x, y) fills dst's
 * square [s x, s x + s) x [s y, s y + s); the rest of dst (beyond s times
 * src, as when the window's side is no multiple of s) is black.
 */
void uiscale_magnify(const Canvas *src, Canvas *dst, int s);

/*
 * uiscale_window_size is the default window size at scale s on a screen of
 * screen_w x screen_h: the default 800x600 times s, but no larger than the
 * screen less SCREEN_MARGIN_W x SCREEN_MARGIN_H, each side a multiple of s
 * and at least min_w x min_h (the window's minimum, times s).
 */
void uiscale_window_size(int screen_w, int screen_h, int s, int min_w, int min_h, int *w,
                         int *h);

#endif
