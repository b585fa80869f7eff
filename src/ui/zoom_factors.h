#ifndef CGLAB_ZOOM_FACTORS_H
#define CGLAB_ZOOM_FACTORS_H

/*
 * The magnifier's factors (zoom.h), on their own, without its types, so
 * that the man page's generator (tools/man-keys.c, built for the build
 * machine from shellkeys_doc.c) can write them into the text.
 *
 * ZOOM_FACTORS are the factors [ ] and the wheel step through, about 1.5x
 * apart (zoom.c's table).  ZOOM_KEYS_FROM is the first of them at which
 * the exercise writes a candidate's key (1, 2) in its square instead of a
 * hollow square: the font's digit, FONT_CELL_H = 11 pixels, with a pixel
 * clear above and below needs 13, and the factor before, 12, is one short
 * (stepping.c checks that the digit fits; test_lab_exercise that 12 shows
 * squares and the next step digits).  ZOOM_KEYS_FROM_TEXT is it as text,
 * made from it.
 */
#define ZOOM_FACTORS 4, 6, 8, 12, 16, 24, 32
#define ZOOM_KEYS_FROM 16
#define ZOOM_TEXT_(n) #n
#define ZOOM_TEXT(n) ZOOM_TEXT_(n)
#define ZOOM_KEYS_FROM_TEXT ZOOM_TEXT(ZOOM_KEYS_FROM)

#endif
