#ifndef CGLAB_HERSHEY_H
#define CGLAB_HERSHEY_H

/*
 * The stroked fonts: the public-domain Hershey fonts as Debian's
 * hershey-fonts-data installs them (one .jhf file a font, in the directory
 * configure found, or $CGLAB_GRAPHICS_FONTS), read when a program first
 * selects the font.
 *
 * A .jhf record is a glyph: columns 1-5 a number (ignored), 6-8 the count n
 * of coordinate pairs, then n pairs of characters, each coordinate the
 * character's code minus 'R' (so "R" is 0); the first pair is the glyph's
 * left and right edge (its advance is right - left), and the pair " R" lifts
 * the pen.  A record may go on over further lines.  The fonts used here
 * hold 96 records, ASCII 32 to 127 in order.  y grows downwards.
 */

#include <stdbool.h>

enum { HERSHEY_FIRST = 32, HERSHEY_GLYPHS = 96, HERSHEY_PEN_UP = -128 };

typedef struct {
	int left, right;      /* the glyph's edges: its advance is right - left */
	int n;                /* points in v */
	signed char (*v)[2];  /* x, y; x == HERSHEY_PEN_UP lifts the pen */
} HersheyGlyph;

typedef struct {
	HersheyGlyph glyph[HERSHEY_GLYPHS];
	int top, bottom;      /* the least and the greatest y of every glyph's points */
} HersheyFont;

/*
 * hershey_font is the font in NAME.jhf (e.g. "rowmant"), loaded once and
 * kept; NULL, after one message on stderr naming the file (and the line and
 * what was expected there when it is malformed), when it cannot be read.
 */
const HersheyFont *hershey_font(const char *name);

/* hershey_glyph is the glyph of character ch; characters outside 32..127 are '?'. */
const HersheyGlyph *hershey_glyph(const HersheyFont *f, unsigned char ch);

#endif
