#include <string.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "cglab/utf8.h"
#include "core/font_glyphs.h"
#include "core/font_unicode.h"

enum { REPLACEMENT = 0xfffd };

static bool is_ascii_glyph(uint32_t cp)
{
	return cp >= 0x20 && cp <= 0x7e;
}

/* The imported glyph of cp (font_unicode is sorted), or NULL. */
static const uint8_t *unicode_rows(uint32_t cp)
{
	size_t lo = 0, hi = sizeof font_unicode / sizeof font_unicode[0];
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (font_unicode[mid].cp == cp)
			return font_unicode[mid].rows;
		if (font_unicode[mid].cp < cp)
			lo = mid + 1;
		else
			hi = mid;
	}
	return NULL;
}

bool font_has_glyph(uint32_t cp)
{
	return is_ascii_glyph(cp) || unicode_rows(cp) != NULL;
}

/*
 * An ASCII glyph string holds 9 rows of 5 characters plus a space: 6 per
 * row; an imported glyph's row is a mask, bit 4 its leftmost column.
 */
bool font_glyph_ink(uint32_t cp, int gx, int gy)
{
	if (gx < 0 || gy < 0 || gx >= FONT_GLYPH_W || gy >= FONT_GLYPH_H)
		return false;
	if (is_ascii_glyph(cp))
		return font_glyphs[cp - 0x20][gy * (FONT_GLYPH_W + 1) + gx] == '#';
	const uint8_t *rows = unicode_rows(cp);
	if (!rows)
		rows = unicode_rows(REPLACEMENT);
	return rows[gy] >> (FONT_GLYPH_W - 1 - gx) & 1;
}

int font_text_width(const char *s, int scale)
{
	int widest = 0, cur = 0;
	for (uint32_t cp; (cp = utf8_next(&s)) != 0;) {
		if (cp == '\n') {
			cur = 0;
			continue;
		}
		cur += FONT_CELL_W * scale;
		if (cur > widest)
			widest = cur;
	}
	return widest;
}

int font_text_height(const char *s, int scale)
{
	int lines = 1;
	for (; *s; s++)
		lines += *s == '\n';
	return lines * FONT_CELL_H * scale;
}

static void draw_glyph(Canvas *c, int x, int y, uint32_t cp, uint32_t color, int scale)
{
	Rect cell = {x, y, x + FONT_GLYPH_W * scale, y + FONT_GLYPH_H * scale};
	if (rect_empty(rect_intersect(cell, c->clip)))
		return;
	for (int gy = 0; gy < FONT_GLYPH_H; gy++)
		for (int gx = 0; gx < FONT_GLYPH_W; gx++)
			if (font_glyph_ink(cp, gx, gy))
				canvas_fill_rect(c, (Rect){x + gx * scale, y + gy * scale,
				                           x + (gx + 1) * scale, y + (gy + 1) * scale}, color);
}

/* Records s, drawn at (x, y), in c's text log: a box a line; blank lines hold no text. */
static void record(const Canvas *c, int x, int y, const char *s, uint32_t color, int scale)
{
	for (;;) {
		const char *end = strchr(s, '\n');
		size_t n = end ? (size_t)(end - s) : strlen(s);
		while (n > 0 && s[n - 1] == ' ')
			n--;
		int cells = (int)utf8_count(s, n);
		/* The cells without their trailing spacing: the last column and rows hold no ink. */
		Rect box = {x, y, x + cells * FONT_CELL_W * scale - (FONT_CELL_W - FONT_GLYPH_W) * scale,
		            y + FONT_GLYPH_H * scale};
		if (n > 0)
			textlog_line(c, box, x, y, s, n, color, scale);
		if (!end)
			return;
		s = end + 1;
		y += FONT_CELL_H * scale;
	}
}

/* The memory whose text is hidden now (font_hide_text): stride * rows pixels from base. */
static struct {
	const uint32_t *base;
	size_t len;
} hidden;

void font_hide_text(const Canvas *c)
{
	hidden.base = c->pixels;
	hidden.len = (size_t)c->stride * (size_t)c->height;
}

void font_show_text(void)
{
	hidden.base = NULL;
	hidden.len = 0;
}

bool font_text_hidden(const Canvas *c)
{
	return hidden.base && c->pixels >= hidden.base && c->pixels < hidden.base + hidden.len;
}

/* Draws s with its first cell's top-left corner at (x, y); returns font_draw's x. */
static int draw_string(Canvas *c, int x, int y, const char *s, uint32_t color, int scale)
{
	int cx = x;
	bool ink = !font_text_hidden(c);
	for (uint32_t cp; (cp = utf8_next(&s)) != 0;) {
		if (cp == '\n') {
			cx = x;
			y += FONT_CELL_H * scale;
			continue;
		}
		if (cp != ' ' && ink)
			draw_glyph(c, cx, y, cp, color, scale);
		cx += FONT_CELL_W * scale;
	}
	return cx;
}

int font_draw_outlined(Canvas *c, int x, int y, const char *s, uint32_t color, uint32_t outline,
                       int scale)
{
	if (scale < 1)
		scale = 1;
	/* The outline is not recorded as text, but as one panel, below. */
	for (int dy = -1; dy <= 1; dy++)
		for (int dx = -1; dx <= 1; dx++)
			if (dx || dy)
				draw_string(c, x + dx, y + dy, s, outline, scale);
	/* The outline's extent: the glyphs' box (cells less their spacing) and a pixel. */
	textlog_panel(c, (Rect){x - 1, y - 1,
	                        x + font_text_width(s, scale) - (FONT_CELL_W - FONT_GLYPH_W) * scale + 1,
	                        y + font_text_height(s, scale) - (FONT_CELL_H - FONT_GLYPH_H) * scale + 1});
	return font_draw(c, x, y, s, color, scale);
}

int font_draw(Canvas *c, int x, int y, const char *s, uint32_t color, int scale)
{
	if (scale < 1)
		scale = 1;
	if (textlog_recording(c))
		record(c, x, y, s, color, scale);
	return draw_string(c, x, y, s, color, scale);
}
