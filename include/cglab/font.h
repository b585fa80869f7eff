#ifndef CGLAB_FONT_H
#define CGLAB_FONT_H

/*
 * cglab's bitmap font: a 6x11 pixel cell (5x9 glyphs, one column and two
 * rows of spacing), drawn at an integer scale; '\n' starts a new line and
 * text is drawn with its cell's top-left corner at (x, y).
 *
 * Text is UTF-8, one cell a code point (utf8_next): a byte that does not
 * begin a well-formed sequence is read as Latin-1, so an ISO 8859-1 string
 * (a Turbo C source saved so) draws as its author saw it.  Printable ASCII
 * has cglab's own glyphs; Latin-1 Supplement, Latin Extended-A, Greek,
 * general punctuation, arrows and mathematical operators have the X
 * misc-fixed fonts' (font_unicode.h); every other code point, the C0 and C1
 * controls among them, draws as U+FFFD, the replacement glyph.
 */

#include "cglab/canvas.h"

enum {
	FONT_GLYPH_W = 5,
	FONT_GLYPH_H = 9,
	FONT_CELL_W = 6,
	FONT_CELL_H = 11,
};

/* font_glyph_ink tells whether pixel (gx, gy) of code point cp's glyph is ink. */
bool font_glyph_ink(uint32_t cp, int gx, int gy);

/* font_has_glyph tells whether cp has a glyph of its own (else it draws as U+FFFD). */
bool font_has_glyph(uint32_t cp);

/* font_text_width is the width in pixels of the widest line of s at scale. */
int font_text_width(const char *s, int scale);

/* font_text_height is the height in pixels of s's lines at scale. */
int font_text_height(const char *s, int scale);

/* font_draw draws s and returns the x just past its last line's end. */
int font_draw(Canvas *c, int x, int y, const char *s, uint32_t color, int scale);

/*
 * font_draw_outlined draws s in color at (x, y) ringed by a one-pixel
 * outline (every pixel next to a stroke, diagonals too): text that stays
 * readable over any picture.  The outline is the text's own backdrop (a
 * panel, textlog.h), one pixel beyond the cells.
 */
int font_draw_outlined(Canvas *c, int x, int y, const char *s, uint32_t color, uint32_t outline,
                       int scale);

/*
 * A picture without its text (the magnifier's): from font_hide_text(c) to
 * font_show_text(), text drawn on c's pixels -- c or any view of the same
 * memory (canvas_sub, canvas_wrap) -- is laid out as always (the x returned,
 * the text log's record) but no glyph pixel is written.  Whoever draws that
 * picture hides the text for its drawing and shows it again; the canvas
 * itself stays plain pixels.  One picture at a time, on one thread (the
 * app's): font_hide_text replaces the one before.
 */
void font_hide_text(const Canvas *c);
void font_show_text(void);
/* font_text_hidden tells whether text drawn on c's pixels is hidden now. */
bool font_text_hidden(const Canvas *c);

#endif
