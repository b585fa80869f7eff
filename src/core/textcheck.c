#include <stdlib.h>

#include "cglab/font.h"
#include "cglab/textcheck.h"
#include "cglab/utf8.h"

static bool ink_at(uint32_t ch, int gx, int gy, int scale)
{
	return ch != ' ' && gx >= 0 && gy >= 0 && font_glyph_ink(ch, gx / scale, gy / scale);
}

/*
 * Calls visit for every pixel of string b's glyph cells that lies on c, with
 * whether it is ink and whether it touches ink (one of its four neighbours is).
 */
static void each_cell_pixel(const TextBox *b, const Canvas *c,
                            void (*visit)(void *ctx, bool ink, bool near, uint32_t pixel), void *ctx)
{
	int cx = b->x, cy = b->y, s = b->scale;
	const char *p = b->text;
	for (uint32_t ch; (ch = utf8_next(&p)) != 0;) {
		for (int py = -1; py <= FONT_GLYPH_H * s; py++)
			for (int px = -1; px <= FONT_GLYPH_W * s; px++) {
				int x = cx + px, y = cy + py;
				if (x < 0 || y < 0 || x >= c->width || y >= c->height)
					continue;
				bool near = ink_at(ch, px - 1, py, s) || ink_at(ch, px + 1, py, s) ||
				            ink_at(ch, px, py - 1, s) || ink_at(ch, px, py + 1, s);
				visit(ctx, ink_at(ch, px, py, s), near,
				      c->pixels[(size_t)y * (size_t)c->stride + (size_t)x]);
			}
		cx += FONT_CELL_W * s;
	}
}

typedef struct {
	uint32_t color;
	long lost;
	int least;
} Tally;

static void count_lost(void *ctx, bool ink, bool near, uint32_t pixel)
{
	(void)near;
	Tally *t = ctx;
	t->lost += ink && pixel != t->color;
}

static int luma(uint32_t p)
{
	return (int)((299 * ((p >> 16) & 0xff) + 587 * ((p >> 8) & 0xff) + 114 * (p & 0xff)) / 1000);
}

static void least_contrast(void *ctx, bool ink, bool near, uint32_t pixel)
{
	Tally *t = ctx;
	if (ink || !near)
		return;
	int d = abs(luma(pixel) - luma(t->color));
	if (d < t->least)
		t->least = d;
}

long textlog_ink_lost(const TextLog *log, size_t i, const Canvas *c)
{
	const TextBox *b = &log->boxes[i];
	if (b->kind != TEXT_INK || b->scenery || !textlog_live(log, i))
		return 0;
	Tally t = {b->color, 0, 0};
	each_cell_pixel(b, c, count_lost, &t);
	return t.lost;
}

int textlog_contrast(const TextLog *log, size_t i, const Canvas *c)
{
	const TextBox *b = &log->boxes[i];
	Tally t = {b->color, 0, 256};
	if (b->kind == TEXT_INK && !b->scenery && textlog_live(log, i))
		each_cell_pixel(b, c, least_contrast, &t);
	return t.least;
}
