#ifndef CGLAB_CANVAS_H
#define CGLAB_CANVAS_H

/*
 * The canvas: the one pixel buffer every primitive draws into.
 *
 * Pixels are uint32_t 0x00RRGGBB, row-major, `stride` pixels apart (stride >=
 * width), origin top-left, y down.  Integer coordinates name pixel centres.
 * Rectangles are half-open: [x0,x1) x [y0,y1).
 *
 * Every write is clipped to the canvas's clip rectangle, which always lies
 * inside [0,width) x [0,height).  Any int coordinate is safe to pass: pixels
 * outside the clip rectangle are dropped, never written out of bounds.
 * Primitives clip once per primitive and then use the unchecked span writers.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct {
	int x0, y0, x1, y1; /* half-open */
} Rect;

typedef struct {
	uint32_t *pixels;
	int width, height;
	int stride; /* in pixels */
	Rect clip;
	bool owns; /* pixels were allocated by canvas_new or canvas_new_window */
} Canvas;

/* An RGB colour from 8-bit components. */
static inline uint32_t rgb(unsigned r, unsigned g, unsigned b)
{
	return ((r & 0xffu) << 16) | ((g & 0xffu) << 8) | (b & 0xffu);
}

/*
 * canvas_new allocates a width x height canvas (both >= 1, at most 32768),
 * cleared to black.  Returns false (and leaves *c zeroed) on bad size or
 * out of memory.
 */
bool canvas_new(Canvas *c, int width, int height);

/*
 * canvas_window_stride is the row length, in pixels, of the canvas the
 * program draws its window in (the backbuffer's image, and
 * canvas_new_window): at least width, in whole 64-byte cache lines, and an
 * odd number of them, so that the pixels of a column do not crowd into a
 * few of the cache's sets (BENCHMARKS.md has the measurements); the pad is
 * at most 32 pixels a row.  canvas_new keeps rows packed (stride = width),
 * as the file formats and the tests read them.
 */
int canvas_window_stride(int width);

/* canvas_new_window is canvas_new with rows canvas_window_stride(width) apart. */
bool canvas_new_window(Canvas *c, int width, int height);

/* canvas_wrap describes caller-owned memory; canvas_free will not free it. */
void canvas_wrap(Canvas *c, uint32_t *pixels, int width, int height, int stride);

/* canvas_free releases pixels allocated by canvas_new; safe on zeroed canvases. */
void canvas_free(Canvas *c);

/*
 * canvas_sub makes `out` a view of the rectangle r of `c` (intersected with
 * c's clip); out's origin is r's top-left corner.  The view shares pixels.
 */
void canvas_sub(const Canvas *c, Rect r, Canvas *out);

/* canvas_set_clip sets the clip rectangle, intersected with the canvas. */
void canvas_set_clip(Canvas *c, Rect r);
void canvas_reset_clip(Canvas *c);

/*
 * rect_square is the size x size square whose centre pixel is (x, y) (for
 * even sizes, the pixel just below and right of the centre), with its
 * corners clamped to int: safe for any x and y.
 */
Rect rect_square(int x, int y, int size);

/* Rectangle helpers. */
Rect rect_intersect(Rect a, Rect b);
static inline bool rect_empty(Rect r) { return r.x0 >= r.x1 || r.y0 >= r.y1; }
static inline bool rect_contains(Rect r, int x, int y)
{
	return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

/* canvas_put writes one pixel if (x, y) is inside the clip rectangle. */
static inline void canvas_put(Canvas *c, int x, int y, uint32_t color)
{
	if (rect_contains(c->clip, x, y))
		c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] = color;
}

/* canvas_get reads one pixel; outside the canvas it returns `outside`. */
static inline uint32_t canvas_get(const Canvas *c, int x, int y, uint32_t outside)
{
	if (x < 0 || y < 0 || x >= c->width || y >= c->height)
		return outside;
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

/* canvas_span fills pixels [x0, x1) of row y, clipped. */
void canvas_span(Canvas *c, int y, int x0, int x1, uint32_t color);

/* canvas_fill_rect fills the half-open rectangle r, clipped. */
void canvas_fill_rect(Canvas *c, Rect r, uint32_t color);

/* canvas_frame outlines r with a one-pixel border just inside it. */
void canvas_frame(Canvas *c, Rect r, uint32_t color);

/* canvas_clear fills the whole clip rectangle. */
void canvas_clear(Canvas *c, uint32_t color);

/* canvas_blend_rect darkens (alpha < 256) or tints r towards color. */
void canvas_blend_rect(Canvas *c, Rect r, uint32_t color, unsigned alpha);

/*
 * canvas_copy copies the pixels of src in r to the same coordinates of dst;
 * r is clipped to src's bounds and to dst's clip rectangle.  The canvases
 * may have different sizes and strides, and may share pixels.
 */
void canvas_copy(Canvas *dst, const Canvas *src, Rect r);

#endif
