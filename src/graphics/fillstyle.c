/*
 * Borland's twelve fill patterns and the user's (setfillpattern): 8x8
 * masks, a byte a row from the top, bit 7 the leftmost pixel, laid on the
 * screen so that pixel (x, y) takes bit 7 - (x & 7) of row y & 7 — the
 * same tiles wherever a figure lies.  A 1 bit is the fill colour, a 0 bit
 * colour 0 (the background): patterned fills are opaque.  The masks are
 * the BGI's, as Free Pascal's Graph unit (graph.pp, fillpatternTable)
 * reproduces them.
 *
 * A fill with a pattern is drawn by the core's solid rasterizers in
 * GFX_FILL_MARK, a value no colour number has, then gfx_fill_finish turns
 * each marked pixel of the figure's box into its pattern colour.
 */

#include <string.h>

#include "graphics/gfx.h"
#include "graphics/graphics.h"

/*
 * Borland's patterns by their graphics.h numbers, the first byte the top
 * row, the high bit of a byte the left pixel (so LTSLASH_FILL's 0x01,
 * 0x02, 0x04, ... climbs to the right).  As Borland's manual names them:
 * EMPTY_FILL all background, SOLID_FILL all fill colour, LINE_FILL ---
 * (two rows on, two off), LTSLASH_FILL /// one pixel wide, SLASH_FILL ///
 * three wide, BKSLASH_FILL \\\ three wide, LTBKSLASH_FILL \\\ close
 * lines, HATCH_FILL a light grid every 4 pixels, XHATCH_FILL a heavy
 * cross-hatch of diamonds, INTERLEAVE_FILL interleaving lines (a check of
 * 2 x 1 cells), WIDE_DOT_FILL and CLOSE_DOT_FILL widely and closely
 * spaced dots.  One row a pattern, alike by nature: eight bytes of bits.
 */
static const unsigned char patterns[USER_FILL][8] = {
	[EMPTY_FILL] = {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},
	[SOLID_FILL] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff},
	[LINE_FILL] = {0xff, 0xff, 0x00, 0x00, 0xff, 0xff, 0x00, 0x00},
	[LTSLASH_FILL] = {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80},
	[SLASH_FILL] = {0x07, 0x0e, 0x1c, 0x38, 0x70, 0xe0, 0xc1, 0x83},
	[BKSLASH_FILL] = {0x07, 0x83, 0xc1, 0xe0, 0x70, 0x38, 0x1c, 0x0e},
	[LTBKSLASH_FILL] = {0x5a, 0x2d, 0x96, 0x4b, 0xa5, 0xd2, 0x69, 0xb4},
	[HATCH_FILL] = {0xff, 0x88, 0x88, 0x88, 0xff, 0x88, 0x88, 0x88},
	[XHATCH_FILL] = {0x18, 0x24, 0x42, 0x81, 0x81, 0x42, 0x24, 0x18},
	[INTERLEAVE_FILL] = {0xcc, 0x33, 0xcc, 0x33, 0xcc, 0x33, 0xcc, 0x33},
	[WIDE_DOT_FILL] = {0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00},
	[CLOSE_DOT_FILL] = {0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00},
};

static const unsigned char *current_pattern(void)
{
	Gfx *g = gfx();
	return g->fillpattern == USER_FILL ? g->userpattern : patterns[g->fillpattern];
}

uint32_t gfx_fill_value(void)
{
	Gfx *g = gfx();
	if (g->fillpattern == EMPTY_FILL)
		return 0;
	if (g->fillpattern == SOLID_FILL)
		return (uint32_t)g->fillcolor;
	return GFX_FILL_MARK;
}

void gfx_fill_finish(Rect box)
{
	Gfx *g = gfx();
	if (gfx_fill_value() != GFX_FILL_MARK)
		return;
	Canvas *c = &g->canvas;
	box = rect_intersect(box, (Rect){0, 0, c->width, c->height});
	const unsigned char *p = current_pattern();
	for (int y = box.y0; y < box.y1; y++) {
		uint32_t *row = c->pixels + (size_t)y * (size_t)c->stride;
		unsigned bits = p[y & 7];
		for (int x = box.x0; x < box.x1; x++)
			if (row[x] == GFX_FILL_MARK)
				row[x] = (bits >> (7 - (x & 7))) & 1u ? (uint32_t)g->fillcolor : 0u;
	}
}

void setfillpattern(const char *upattern, int color)
{
	Gfx *g = gfx();
	if (!upattern) {
		g->result = grError;
		return;
	}
	memcpy(g->userpattern, upattern, sizeof g->userpattern);
	g->fillpattern = USER_FILL;
	g->fillcolor = gfx_color(color);
}

void getfillpattern(char *pattern)
{
	if (pattern)
		memcpy(pattern, gfx()->userpattern, sizeof gfx()->userpattern);
}

/* Alike in shape to modes.c's getlinesettings and gettextsettings, on purpose:
 * each of BGI's get*settings copies the state into its own struct. */
void getfillsettings(struct fillsettingstype *fillinfo)
{
	Gfx *g = gfx();
	if (!fillinfo)
		return;
	fillinfo->pattern = g->fillpattern;
	fillinfo->color = g->fillcolor;
}
