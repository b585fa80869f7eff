#include <stdlib.h>
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
/* A 32-byte span fill, chosen at run time; CANVAS_NO_AVX2 leaves it out
 * (a test suite builds the canvas so, to run the baseline paths anywhere). */
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__)) && \
	!defined(CANVAS_NO_AVX2)
#include <immintrin.h>
#define CANVAS_AVX2 1
#endif

#include "cglab/canvas.h"

enum { CANVAS_MAX_SIDE = 32768 };

static bool canvas_alloc(Canvas *c, int width, int height, int stride)
{
	uint32_t *px = calloc((size_t)stride * (size_t)height, sizeof *px);
	if (!px)
		return false;
	canvas_wrap(c, px, width, height, stride);
	c->owns = true;
	return true;
}

static bool size_valid(int width, int height)
{
	return width >= 1 && height >= 1 && width <= CANVAS_MAX_SIDE && height <= CANVAS_MAX_SIDE;
}

bool canvas_new(Canvas *c, int width, int height)
{
	memset(c, 0, sizeof *c);
	return size_valid(width, height) && canvas_alloc(c, width, height, width);
}

enum { LINE_PIXELS = 16 }; /* 64-byte cache lines */

int canvas_window_stride(int width)
{
	int lines = (width + LINE_PIXELS - 1) / LINE_PIXELS;
	return (lines | 1) * LINE_PIXELS;
}

bool canvas_new_window(Canvas *c, int width, int height)
{
	memset(c, 0, sizeof *c);
	return size_valid(width, height) &&
	       canvas_alloc(c, width, height, canvas_window_stride(width));
}

void canvas_wrap(Canvas *c, uint32_t *pixels, int width, int height, int stride)
{
	c->pixels = pixels;
	c->width = width;
	c->height = height;
	c->stride = stride;
	c->owns = false;
	canvas_reset_clip(c);
}

void canvas_free(Canvas *c)
{
	if (c->owns)
		free(c->pixels);
	memset(c, 0, sizeof *c);
}

Rect rect_intersect(Rect a, Rect b)
{
	Rect r = {
		a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0,
		a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1,
	};
	if (rect_empty(r))
		r.x1 = r.x0, r.y1 = r.y0;
	return r;
}

static int clamp_int(int64_t v)
{
	return v < INT32_MIN ? INT32_MIN : v > INT32_MAX ? INT32_MAX : (int)v;
}

Rect rect_square(int x, int y, int size)
{
	int64_t lo = (size - 1) / 2;
	return (Rect){clamp_int((int64_t)x - lo), clamp_int((int64_t)y - lo),
	              clamp_int((int64_t)x - lo + size), clamp_int((int64_t)y - lo + size)};
}

void canvas_sub(const Canvas *c, Rect r, Canvas *out)
{
	Rect v = rect_intersect(r, c->clip);
	out->owns = false;
	out->stride = c->stride;
	out->width = v.x1 - v.x0;
	out->height = v.y1 - v.y0;
	out->pixels = c->pixels + (size_t)v.y0 * (size_t)c->stride + (size_t)v.x0;
	canvas_reset_clip(out);
}

void canvas_set_clip(Canvas *c, Rect r)
{
	c->clip = rect_intersect(r, (Rect){0, 0, c->width, c->height});
}

void canvas_reset_clip(Canvas *c)
{
	c->clip = (Rect){0, 0, c->width, c->height};
}

/*
 * Fills n pixels.  Runs larger than the caches are written with streaming
 * (non-temporal) stores, as memset does: ordinary stores would first read
 * every line they overwrite, halving the bandwidth.  Shorter runs use
 * ordinary vector stores (gcc -O2 does not vectorize the plain loop), all
 * aligned but the first and the last, so that none is split across two
 * cache lines: 32-byte AVX2 stores where the processor has them (the
 * program is built for the baseline instruction set, so this is chosen at
 * run time), 16-byte SSE2 stores otherwise.  The aligned AVX2 loop measured
 * 1.4x the aligned SSE2 one on 1000-pixel spans and 1.3x on whole rows, and
 * the alignment itself 1.3x unaligned stores.
 */
enum { STREAM_MIN_PIXELS = 1 << 18 }; /* 1 MiB */

#if defined(CANVAS_AVX2)
/* n >= 16.  The head store covers p up to the next 32-byte boundary (1 to 8
 * pixels on, as p is 4-byte aligned); the tail stores end exactly at p + n. */
/* The SSE2 path of canvas_fill_span repeats this loop with 16-byte stores:
 * one loop an instruction set, written twice on purpose. */
__attribute__((target("avx2"))) static void fill32_avx2(uint32_t *p, size_t n, uint32_t color)
{
	__m256i v = _mm256_set1_epi32((int)color);
	uint32_t *end = p + n;
	_mm256_storeu_si256((__m256i *)(void *)p, v);
	p = (uint32_t *)(((uintptr_t)p + 32) & ~(uintptr_t)31);
	for (; p + 16 <= end; p += 16) {
		_mm256_store_si256((__m256i *)(void *)p, v);
		_mm256_store_si256((__m256i *)(void *)(p + 8), v);
	}
	if (p < end) {
		_mm256_storeu_si256((__m256i *)(void *)(end - 16), v);
		_mm256_storeu_si256((__m256i *)(void *)(end - 8), v);
	}
}
#endif

static void fill32(uint32_t *p, size_t n, uint32_t color)
{
	if (color == 0) {
		memset(p, 0, n * sizeof *p);
		return;
	}
#if defined(__SSE2__)
	if (n >= STREAM_MIN_PIXELS) {
		while (((uintptr_t)p & 15) && n) {
			*p++ = color;
			n--;
		}
		__m128i v = _mm_set1_epi32((int)color);
		size_t blocks = n / 16;
		for (size_t i = 0; i < blocks; i++, p += 16) {
			_mm_stream_si128((__m128i *)(void *)p, v);
			_mm_stream_si128((__m128i *)(void *)(p + 4), v);
			_mm_stream_si128((__m128i *)(void *)(p + 8), v);
			_mm_stream_si128((__m128i *)(void *)(p + 12), v);
		}
		_mm_sfence();
		n %= 16;
	}
#endif
#if defined(CANVAS_AVX2)
	if (n >= 16 && __builtin_cpu_supports("avx2")) {
		fill32_avx2(p, n, color);
		return;
	}
#endif
#if defined(__SSE2__)
	if (n >= 8) {
		/* As fill32_avx2, with 16-byte stores: the head store reaches the
		 * next 16-byte boundary, 1 to 4 pixels on. */
		__m128i v = _mm_set1_epi32((int)color);
		uint32_t *end = p + n;
		_mm_storeu_si128((__m128i *)(void *)p, v);
		p = (uint32_t *)(((uintptr_t)p + 16) & ~(uintptr_t)15);
		for (; p + 8 <= end; p += 8) {
			_mm_store_si128((__m128i *)(void *)p, v);
			_mm_store_si128((__m128i *)(void *)(p + 4), v);
		}
		if (p < end) {
			_mm_storeu_si128((__m128i *)(void *)(end - 8), v);
			_mm_storeu_si128((__m128i *)(void *)(end - 4), v);
		}
		return;
	}
#endif
	for (size_t i = 0; i < n; i++)
		p[i] = color;
}

void canvas_span(Canvas *c, int y, int x0, int x1, uint32_t color)
{
	if (y < c->clip.y0 || y >= c->clip.y1)
		return;
	if (x0 < c->clip.x0)
		x0 = c->clip.x0;
	if (x1 > c->clip.x1)
		x1 = c->clip.x1;
	if (x0 >= x1)
		return;
	fill32(c->pixels + (size_t)y * (size_t)c->stride + (size_t)x0, (size_t)(x1 - x0), color);
}

void canvas_fill_rect(Canvas *c, Rect r, uint32_t color)
{
	Rect v = rect_intersect(r, c->clip);
	if (rect_empty(v))
		return;
	size_t n = (size_t)(v.x1 - v.x0);
	if (v.x0 == 0 && n == (size_t)c->stride) {
		/* Whole rows: one contiguous run. */
		fill32(c->pixels + (size_t)v.y0 * n, n * (size_t)(v.y1 - v.y0), color);
		return;
	}
	for (int y = v.y0; y < v.y1; y++)
		fill32(c->pixels + (size_t)y * (size_t)c->stride + (size_t)v.x0, n, color);
}

void canvas_frame(Canvas *c, Rect r, uint32_t color)
{
	if (rect_empty(r))
		return;
	canvas_fill_rect(c, (Rect){r.x0, r.y0, r.x1, r.y0 + 1}, color);
	canvas_fill_rect(c, (Rect){r.x0, r.y1 - 1, r.x1, r.y1}, color);
	canvas_fill_rect(c, (Rect){r.x0, r.y0 + 1, r.x0 + 1, r.y1 - 1}, color);
	canvas_fill_rect(c, (Rect){r.x1 - 1, r.y0 + 1, r.x1, r.y1 - 1}, color);
}

void canvas_clear(Canvas *c, uint32_t color)
{
	canvas_fill_rect(c, c->clip, color);
}

void canvas_blend_rect(Canvas *c, Rect r, uint32_t color, unsigned alpha)
{
	Rect v = rect_intersect(r, c->clip);
	if (alpha > 256)
		alpha = 256;
	unsigned keep = 256 - alpha;
	uint32_t crb = color & 0xff00ffu, cg = color & 0x00ff00u;
	for (int y = v.y0; y < v.y1; y++) {
		uint32_t *p = c->pixels + (size_t)y * (size_t)c->stride;
		for (int x = v.x0; x < v.x1; x++) {
			uint32_t s = p[x];
			uint32_t rb = ((s & 0xff00ffu) * keep + crb * alpha) >> 8;
			uint32_t g = ((s & 0x00ff00u) * keep + cg * alpha) >> 8;
			p[x] = (rb & 0xff00ffu) | (g & 0x00ff00u);
		}
	}
}

void canvas_copy(Canvas *dst, const Canvas *src, Rect r)
{
	Rect v = rect_intersect(rect_intersect(r, (Rect){0, 0, src->width, src->height}), dst->clip);
	if (rect_empty(v))
		return;
	for (int y = v.y0; y < v.y1; y++)
		memmove(dst->pixels + (size_t)y * (size_t)dst->stride + (size_t)v.x0,
		        src->pixels + (size_t)y * (size_t)src->stride + (size_t)v.x0,
		        (size_t)(v.x1 - v.x0) * sizeof *dst->pixels);
}
