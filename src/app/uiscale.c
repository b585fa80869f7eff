#include <stdlib.h>
#include <string.h>

#include "app/uiscale.h"

bool uiscale_from_dpi(const char *dpi, int *scale)
{
	/* Digits, with at most one '.' among them: no sign, exponent or spaces. */
	bool digit = false, point = false;
	for (const char *p = dpi; *p; p++) {
		if (*p >= '0' && *p <= '9')
			digit = true;
		else if (*p == '.' && !point)
			point = true;
		else
			return false;
	}
	if (!digit)
		return false;
	double d = strtod(dpi, NULL);
	if (!(d > 0))
		return false;
	/* Nearest, a half down: the smallest n with n + 0.5 >= dpi / 96. */
	double ratio = d / DPI_PER_SCALE;
	int s = 1;
	while (s < MAX_SCALE && ratio > s + 0.5)
		s++;
	*scale = s;
	return true;
}

int uiscale_logical(int device, int s)
{
	int v = device / s;
	return v > 0 ? v : 1;
}

int uiscale_point(int v, int s)
{
	return v >= 0 ? v / s : -((-v + s - 1) / s);
}

void uiscale_magnify(const Canvas *src, Canvas *dst, int s)
{
	int w = src->width * s < dst->width ? src->width : dst->width / s;
	int h = src->height * s < dst->height ? src->height : dst->height / s;
	for (int y = 0; y < h; y++) {
		const uint32_t *in = src->pixels + (size_t)y * (size_t)src->stride;
		uint32_t *row = dst->pixels + (size_t)(y * s) * (size_t)dst->stride;
		uint32_t *out = row;
		for (int x = 0; x < w; x++)
			for (int k = 0; k < s; k++)
				*out++ = in[x];
		for (int x = w * s; x < dst->width; x++)
			*out++ = 0;
		for (int k = 1; k < s; k++)
			memcpy(row + (size_t)k * (size_t)dst->stride, row, (size_t)dst->width * sizeof *row);
	}
	for (int y = h * s; y < dst->height; y++)
		memset(dst->pixels + (size_t)y * (size_t)dst->stride, 0,
		       (size_t)dst->width * sizeof *dst->pixels);
}

/* The default side on a screen side, by the rule in the header. */
static int fit_side(int want, int screen, int margin, int s, int min)
{
	int room = screen - margin;
	int v = want < room ? want : room;
	v -= v % s;
	return v > min ? v : min;
}

void uiscale_window_size(int screen_w, int screen_h, int s, int min_w, int min_h, int *w, int *h)
{
	*w = fit_side(DEFAULT_WIDTH * s, screen_w, SCREEN_MARGIN_W, s, min_w);
	*h = fit_side(DEFAULT_HEIGHT * s, screen_h, SCREEN_MARGIN_H, s, min_h);
}
