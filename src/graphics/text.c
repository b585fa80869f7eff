/*
 * Text.  DEFAULT_FONT is cglab's own 6x11 bitmap font (font.h) at the
 * integer scale charsize; every other font is a stroked Hershey font
 * (hershey.h), chosen in `stroked` below, drawn in thin solid lines.
 *
 * The text's box.  A string occupies a box textwidth wide and textheight
 * high, its top-left corner at the point outtextxy names when justified
 * LEFT_TEXT and TOP_TEXT; CENTER_TEXT moves the box left (up) by half its
 * width (height), rounded down, RIGHT_TEXT (BOTTOM_TEXT) by all of it.  A
 * stroked font's sizes are exact in pixels:
 *   - scale: Borland's factor for charsize 1..10 (3/5, 2/3, 3/4, 1, 4/3,
 *     5/3, 2, 5/2, 3, 4: charsize 4 is the font's own size, one pixel a
 *     Hershey unit) or, for USER_CHAR_SIZE, setusercharsize's multx/divx
 *     across and multy/divy down; SMALL_FONT is a third of that;
 *   - a glyph's advance in pixels is round(advance * scale across), and
 *     textwidth is the sum of the string's advances, so text drawn where
 *     the last ended continues it exactly;
 *   - a point (u, v) of a glyph is drawn round((u - left) * across)
 *     pixels right of the glyph's start and round((v - top) * down) below
 *     the box's top, top being the font's highest point; textheight is
 *     round((bottom - top) * down) + 1, so the ink of every string lies in
 *     the box's rows and a string that holds the font's highest and lowest
 *     points ('#', brackets) fills them; across, the ink lies in the box
 *     but where a glyph's strokes reach past its edges (the script fonts
 *     join their letters so), drawn unclipped as Borland drew them.
 * VERT_DIR turns the box a quarter turn anticlockwise: textheight wide,
 * textwidth high, read from the bottom up; justification places that box
 * as it does a horizontal one (horiz across, vert down).  The text is drawn
 * horizontally into a mask of the box (widened to the strokes) first and
 * copied, turned or not, so both directions are the same pixels.
 */

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/utf8.h"
#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/hershey.h"

/* The Hershey font of each BGI font name (DEFAULT_FONT is the bitmap font). */
static const char *const stroked[] = {
	[TRIPLEX_FONT] = "rowmant",     /* Roman triplex */
	[SMALL_FONT] = "rowmans",       /* Roman simplex, a third of the size */
	[SANS_SERIF_FONT] = "futural",  /* the sans-serif simplex */
	[GOTHIC_FONT] = "gothiceng",    /* English Gothic */
	[SCRIPT_FONT] = "scripts",      /* simplex script */
	[SIMPLEX_FONT] = "rowmans",     /* Roman simplex */
	[TRIPLEX_SCR_FONT] = "scriptc", /* complex script */
	[COMPLEX_FONT] = "rowmand",     /* Roman duplex (complex) */
	[EUROPEAN_FONT] = "futuram",    /* the sans-serif duplex */
	[BOLD_FONT] = "timesrb",        /* Times bold */
};

/* The Greek letters beside each stroked font: Hershey's simplex Greek beside the simplex fonts. */
static const char *const greek[] = {
	[TRIPLEX_FONT] = "greekc",     [SMALL_FONT] = "greeks",   [SANS_SERIF_FONT] = "greeks",
	[GOTHIC_FONT] = "greekc",      [SCRIPT_FONT] = "greeks",  [SIMPLEX_FONT] = "greeks",
	[TRIPLEX_SCR_FONT] = "greekc", [COMPLEX_FONT] = "greekc", [EUROPEAN_FONT] = "greekc",
	[BOLD_FONT] = "greekc",
};

/*
 * The glyph of code point cp in font f (text is UTF-8, a byte that begins
 * no well-formed sequence Latin-1, as for the bitmap font): printable ASCII
 * is f's own; a Greek letter, U+0391..U+03A9 or U+03B1..U+03C9, is the
 * Greek font's, whose 'A'..'X' and 'a'..'x' are alpha..omega in the Greek
 * alphabet's order (final sigma is sigma); anything else is f's '?', for
 * Hershey's fonts hold no other letters.
 */
static const HersheyGlyph *stroke_glyph(const HersheyFont *f, uint32_t cp)
{
	if (cp < 0x80)
		return hershey_glyph(f, (unsigned char)cp);
	const HersheyFont *g = NULL;
	int letter = -1;
	if (cp >= 0x391 && cp <= 0x3a9 && cp != 0x3a2)
		letter = 'A' + (int)(cp - 0x391) - (cp > 0x3a2);
	else if (cp >= 0x3b1 && cp <= 0x3c9)
		letter = 'a' + (int)(cp - 0x3b1) - (cp > 0x3c2);
	if (letter >= 0)
		g = hershey_font(greek[gfx()->font]);
	return g ? hershey_glyph(g, (unsigned char)letter) : hershey_glyph(f, '?');
}

/* A scale as two fractions. */
typedef struct {
	int64_t xn, xd, yn, yd;
} Scale;

static Scale stroke_scale(void)
{
	static const int size[11][2] = {{1, 1}, {3, 5}, {2, 3}, {3, 4}, {1, 1}, {4, 3},
	                                 {5, 3}, {2, 1}, {5, 2}, {3, 1}, {4, 1}};
	Gfx *g = gfx();
	Scale s;
	if (g->charsize == USER_CHAR_SIZE)
		s = (Scale){g->user[0], g->user[1], g->user[2], g->user[3]};
	else
		s = (Scale){size[g->charsize][0], size[g->charsize][1], size[g->charsize][0],
		            size[g->charsize][1]};
	if (g->font == SMALL_FONT) {
		s.xd *= 3;
		s.yd *= 3;
	}
	return s;
}

/* round(v * n / d) for d > 0, halves away from minus infinity. */
static int64_t scaled(int64_t v, int64_t n, int64_t d)
{
	int64_t t = 2 * v * n + d, q = t / (2 * d);
	return t % (2 * d) < 0 ? q - 1 : q;
}

/* The font selected, or NULL for the bitmap font. */
static const HersheyFont *current_font(void)
{
	Gfx *g = gfx();
	return g->font == DEFAULT_FONT ? NULL : hershey_font(stroked[g->font]);
}

/* The bitmap font's integer scale. */
static int bitmap_scale(void)
{
	Gfx *g = gfx();
	int s = g->charsize == USER_CHAR_SIZE ? g->usersize : g->charsize;
	return s < 1 ? 1 : s;
}

/* A length in int, saturated. */
static int clamp_int(int64_t v)
{
	return v > INT_MAX ? INT_MAX : v < 0 ? 0 : (int)v;
}

/* textwidth and textheight open alike, on purpose: each measures in its own
 * axis, by the bitmap font's measure or the stroked font's, and a shared
 * opening would be a function returning two things for five lines. */
int textwidth(const char *textstring)
{
	if (!textstring)
		return 0;
	const HersheyFont *f = current_font();
	if (!f)
		return font_text_width(textstring, bitmap_scale());
	Scale s = stroke_scale();
	int64_t w = 0;
	for (uint32_t cp; w <= INT_MAX && (cp = utf8_next(&textstring)) != 0;) {
		const HersheyGlyph *gl = stroke_glyph(f, cp);
		w += scaled(gl->right - gl->left, s.xn, s.xd);
	}
	return clamp_int(w);
}

/* Opens as textwidth does, on purpose (see there). */
int textheight(const char *textstring)
{
	if (!textstring)
		return 0;
	const HersheyFont *f = current_font();
	if (!f)
		return font_text_height(textstring, bitmap_scale());
	Scale s = stroke_scale();
	return clamp_int(scaled(f->bottom - f->top, s.yn, s.yd) + 1);
}

/*
 * Calls f for each stroke of the string, in pixels from the box's top-left
 * corner, glyph after glyph.  Hershey's glyphs may reach past their edges
 * (the script fonts' joins, '_'), so a stroke may lie left or right of the
 * box.
 */
typedef void (*StrokeFn)(void *ctx, int x0, int y0, int x1, int y1);
static void strokes(const HersheyFont *f, const char *text, StrokeFn fn, void *ctx)
{
	Scale s = stroke_scale();
	int64_t x = 0;
	for (uint32_t cp; (cp = utf8_next(&text)) != 0;) {
		const HersheyGlyph *gl = stroke_glyph(f, cp);
		bool down = false;
		int px = 0, py = 0;
		for (int i = 0; i < gl->n; i++) {
			if (gl->v[i][0] == HERSHEY_PEN_UP) {
				down = false;
				continue;
			}
			int qx = (int)(x + scaled(gl->v[i][0] - gl->left, s.xn, s.xd));
			int qy = (int)scaled(gl->v[i][1] - f->top, s.yn, s.yd);
			if (down)
				fn(ctx, px, py, qx, qy);
			px = qx;
			py = qy;
			down = true;
		}
		x += scaled(gl->right - gl->left, s.xn, s.xd);
	}
}

/* The strokes' extent across, half-open. */
static void extend(void *ctx, int x0, int y0, int x1, int y1)
{
	(void)y0;
	(void)y1;
	int *range = ctx;
	int lo = x0 < x1 ? x0 : x1, hi = x0 < x1 ? x1 : x0;
	range[0] = lo < range[0] ? lo : range[0];
	range[1] = hi + 1 > range[1] ? hi + 1 : range[1];
}

/* A mask whose column 0 is `left` pixels from the box's left edge. */
typedef struct {
	Canvas *mask;
	int left;
} MaskPen;

static void stroke_mask(void *ctx, int x0, int y0, int x1, int y1)
{
	MaskPen *m = ctx;
	line_draw(m->mask, x0 - m->left, y0, x1 - m->left, y1, 1u);
}

/* The limit on a text's box, w * h pixels: beyond it nothing is drawn (grNoLoadMem). */
enum { MAX_TEXT_BOX = 1 << 26 };

void outtextxy(int x, int y, const char *textstring)
{
	if (!textstring || !gfx_begin())
		return;
	Gfx *g = gfx();
	int w = textwidth(textstring), h = textheight(textstring);
	if (w == 0 || h == 0)
		return;
	if ((int64_t)w * h > MAX_TEXT_BOX) {
		g->result = grNoLoadMem;
		return;
	}
	/* The mask covers the box and whatever strokes reach past it across: [left, right). */
	const HersheyFont *f = current_font();
	int range[2] = {0, w};
	if (f)
		strokes(f, textstring, extend, range);
	int left = range[0], mw = range[1] - range[0];
	Canvas mask;
	if ((int64_t)mw * h > MAX_TEXT_BOX || !canvas_new(&mask, mw, h)) {
		g->result = grNoLoadMem;
		return;
	}
	if (f)
		strokes(f, textstring, stroke_mask, &(MaskPen){&mask, left});
	else
		font_draw(&mask, 0, 0, textstring, 1u, bitmap_scale());
	bool vert = g->direction == VERT_DIR;
	int bw = vert ? h : w, bh = vert ? w : h; /* the box on the screen */
	int64_t bx = gfx_x(x), by = gfx_y(y);
	bx -= g->hjust == CENTER_TEXT ? bw / 2 : g->hjust == RIGHT_TEXT ? bw : 0;
	by -= g->vjust == CENTER_TEXT ? bh / 2 : g->vjust == BOTTOM_TEXT ? bh : 0;
	uint32_t color = (uint32_t)g->color;
	for (int v = 0; v < h; v++) {
		const uint32_t *row = mask.pixels + (size_t)v * (size_t)mask.stride;
		for (int mu = 0; mu < mw; mu++) {
			if (!row[mu])
				continue;
			int64_t u = (int64_t)mu + left;
			/* Turned: the string's start at the box's bottom, the glyphs' tops to the left. */
			int64_t sx = vert ? bx + v : bx + u, sy = vert ? by + (w - 1 - u) : by + v;
			if (sx >= INT_MIN && sx <= INT_MAX && sy >= INT_MIN && sy <= INT_MAX)
				canvas_put(&g->canvas, (int)sx, (int)sy, color);
		}
	}
	canvas_free(&mask);
	gfx_end();
}

void outtext(const char *textstring)
{
	Gfx *g = gfx();
	outtextxy(g->cpx, g->cpy, textstring);
	/* As in BGI, only left-justified horizontal text moves the current position. */
	if (textstring && g->open && g->hjust == LEFT_TEXT && g->direction == HORIZ_DIR)
		g->cpx = gfx_add(g->cpx, textwidth(textstring));
}

void settextstyle(int font, int direction, int charsize)
{
	Gfx *g = gfx();
	if (font < DEFAULT_FONT || font > BOLD_FONT) {
		g->result = grInvalidFontNum;
		return;
	}
	g->direction = direction == VERT_DIR ? VERT_DIR : HORIZ_DIR;
	g->charsize = charsize < USER_CHAR_SIZE ? 1 : charsize > 10 ? 10 : charsize;
	if (font != DEFAULT_FONT && !hershey_font(stroked[font])) {
		/* As Borland's: the font is not there, the default font stays. */
		g->result = grFontNotFound;
		font = DEFAULT_FONT;
	}
	g->font = font;
}

void settextjustify(int horiz, int vert)
{
	Gfx *g = gfx();
	if (horiz < LEFT_TEXT || horiz > RIGHT_TEXT || vert < BOTTOM_TEXT || vert > TOP_TEXT) {
		g->result = grError;
		return;
	}
	g->hjust = horiz;
	g->vjust = vert;
}

/*
 * The user's size, which settextstyle's USER_CHAR_SIZE selects: the stroked fonts take the two ratios
 * as they are; the bitmap font, which has integer sizes only, the nearest
 * integer scale of the larger ratio, 1 to 10.
 */
void setusercharsize(int multx, int divx, int multy, int divy)
{
	Gfx *g = gfx();
	if (divx <= 0 || divy <= 0 || multx <= 0 || multy <= 0) {
		g->result = grError;
		return;
	}
	g->user[0] = multx;
	g->user[1] = divx;
	g->user[2] = multy;
	g->user[3] = divy;
	double r = (double)multx / divx > (double)multy / divy ? (double)multx / divx
	                                                       : (double)multy / divy;
	int s = (int)(r + 0.5);
	g->usersize = s < 1 ? 1 : s > 10 ? 10 : s;
}
