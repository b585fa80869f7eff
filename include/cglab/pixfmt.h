#ifndef CGLAB_PIXFMT_H
#define CGLAB_PIXFMT_H

/*
 * Conversion of canvas pixels (0x00RRGGBB) into a TrueColor image format:
 * 16, 24 or 32 bits per pixel, any contiguous channel masks, either byte
 * order.  The X frontend uses it when the screen is not the canvas's own
 * format (depth 16, other masks, a server of the other byte order).
 */

#include <stdbool.h>
#include <stdint.h>

#include "cglab/canvas.h"

typedef struct {
	int bits_per_pixel;             /* 16, 24 or 32 */
	uint32_t red_mask, green_mask, blue_mask;
	bool msb_first;                 /* image byte order: most significant byte first */
} PixelFormat;

/* pixfmt_valid tells whether f can be converted to (masks contiguous, bpp known). */
bool pixfmt_valid(const PixelFormat *f);

/*
 * pixfmt_is_canvas tells whether f is the canvas's own layout on this host
 * (32 bpp, 0xff0000/0xff00/0xff, host byte order), so no conversion is needed.
 */
bool pixfmt_is_canvas(const PixelFormat *f);

/* pixfmt_pack maps one canvas colour to a pixel value of f (channels truncated). */
uint32_t pixfmt_pack(const PixelFormat *f, uint32_t rgb);

/* pixfmt_unpack maps a pixel value of f back to 0x00RRGGBB (channels widened). */
uint32_t pixfmt_unpack(const PixelFormat *f, uint32_t pixel);

/*
 * pixfmt_convert writes rows [y0, y1) of c into dst, an image of format f
 * with bytes_per_line bytes per row.
 */
void pixfmt_convert(const PixelFormat *f, const Canvas *c, int y0, int y1,
                    unsigned char *dst, int bytes_per_line);

/* pixfmt_read reads pixel (x, y) of such an image as 0x00RRGGBB. */
uint32_t pixfmt_read(const PixelFormat *f, const unsigned char *img, int bytes_per_line,
                     int x, int y);

#endif
