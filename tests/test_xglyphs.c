/*
 * The bitmap font's non-ASCII glyphs against the X server's own rendering of
 * the fonts they were taken from (tools/misc-fixed-glyphs.py): the misc-fixed
 * 6x9 and 5x8 of Debian's xfonts-base, which Xvfb finds in its default font
 * path.  The server reads the PCF files itself, so a mistake in the tool's
 * reading of them (bit or byte order, padding, a row off) shows here.
 *
 * The rule checked, code point by code point over the Basic Multilingual
 * Plane: a glyph is 6x9's when that glyph's ink lies in cglab's 5x9 box,
 * else 5x8's when that one's does, else cglab has none and draws U+FFFD's.
 * Latin-1 Supplement, Latin Extended-A and Greek must all have their
 * glyphs (where the fonts have them), and so must U+FFFD.
 */

#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "cglab/font.h"
#include "testutil.h"
#include "xvfb.h"

static Xvfb server;
static Display *dpy;
static Pixmap pix;
static GC gc;

enum { BOX_W = 16, BOX_H = 16, ORIGIN = 4 }; /* the glyph drawn at (ORIGIN, ORIGIN + ascent) */

static void start_server(void)
{
	if (!xvfb_start(&server, 64, 64, 24, NULL)) {
		fprintf(stderr, "Xvfb did not start\n");
		exit(1);
	}
}

static void stop_server(void) { xvfb_stop(&server); }

/* Each test's own connection (a test runs in a child of its own). */
static void connect_server(void)
{
	dpy = XOpenDisplay(server.display);
	ck_assert_msg(dpy != NULL, "cannot open %s", server.display);
	pix = XCreatePixmap(dpy, DefaultRootWindow(dpy), BOX_W, BOX_H, 1);
	gc = XCreateGC(dpy, pix, 0, NULL);
}

static void disconnect_server(void)
{
	XFreeGC(dpy, gc);
	XFreePixmap(dpy, pix);
	XCloseDisplay(dpy);
}

/* A misc-fixed font of xfonts-base, by its XLFD; the test fails, naming the package, without it. */
static XFontStruct *misc_fixed(const char *xlfd)
{
	XFontStruct *f = XLoadQueryFont(dpy, xlfd);
	ck_assert_msg(f != NULL, "the X server has no %s (install xfonts-base: tools/debian-deps.sh)",
	              xlfd);
	ck_assert_int_eq(f->ascent, 7); /* cglab's baseline is under row 6 */
	return f;
}

/* Whether f has a glyph of its own for cp (Xlib gives a missing one all-zero metrics). */
static bool has(const XFontStruct *f, uint32_t cp)
{
	unsigned b1 = cp >> 8, b2 = cp & 0xff;
	if (b1 < f->min_byte1 || b1 > f->max_byte1 || b2 < f->min_char_or_byte2 ||
	    b2 > f->max_char_or_byte2)
		return false;
	if (!f->per_char)
		return true;
	const XCharStruct *c = &f->per_char[(b1 - f->min_byte1) *
	                                    (f->max_char_or_byte2 - f->min_char_or_byte2 + 1) +
	                                    (b2 - f->min_char_or_byte2)];
	return c->width != 0 || c->lbearing != 0 || c->rbearing != 0 || c->ascent != 0 ||
	       c->descent != 0;
}

/* The server's ink of cp in f: ink[y][x] for the BOX_W x BOX_H pixmap, glyph origin at ORIGIN. */
static void server_ink(XFontStruct *f, uint32_t cp, bool ink[BOX_H][BOX_W])
{
	XSetForeground(dpy, gc, 0);
	XFillRectangle(dpy, pix, gc, 0, 0, BOX_W, BOX_H);
	XSetForeground(dpy, gc, 1);
	XSetFont(dpy, gc, f->fid);
	XChar2b ch = {(unsigned char)(cp >> 8), (unsigned char)(cp & 0xff)};
	XDrawString16(dpy, pix, gc, ORIGIN, ORIGIN + f->ascent, &ch, 1);
	XImage *img = XGetImage(dpy, pix, 0, 0, BOX_W, BOX_H, 1, XYPixmap);
	ck_assert_ptr_nonnull(img);
	for (int y = 0; y < BOX_H; y++)
		for (int x = 0; x < BOX_W; x++)
			ink[y][x] = XGetPixel(img, x, y) != 0;
	XDestroyImage(img);
}

/* Whether the ink lies in cglab's glyph box (columns 0..4, rows 0..8 from the cell's top). */
static bool fits(bool ink[BOX_H][BOX_W])
{
	for (int y = 0; y < BOX_H; y++)
		for (int x = 0; x < BOX_W; x++)
			if (ink[y][x] && (x < ORIGIN || x >= ORIGIN + FONT_GLYPH_W || y < ORIGIN ||
			                  y >= ORIGIN + FONT_GLYPH_H))
				return false;
	return true;
}

/* The glyph cglab should have for cp by the rule above: false if none. */
static bool expected(XFontStruct *const fonts[2], uint32_t cp, bool ink[BOX_H][BOX_W])
{
	for (int i = 0; i < 2; i++)
		if (has(fonts[i], cp)) {
			server_ink(fonts[i], cp, ink);
			if (fits(ink))
				return true;
		}
	return false;
}

static bool required(uint32_t cp)
{
	return (cp >= 0xa0 && cp <= 0x17f) || (cp >= 0x370 && cp <= 0x3ff) || cp == 0xfffd;
}

static void assert_glyph(uint32_t cp, bool ink[BOX_H][BOX_W])
{
	for (int y = 0; y < FONT_GLYPH_H; y++)
		for (int x = 0; x < FONT_GLYPH_W; x++)
			ck_assert_msg(font_glyph_ink(cp, x, y) == ink[ORIGIN + y][ORIGIN + x],
			              "U+%04X: pixel (%d, %d) is %s in cglab's font, not in the X server's",
			              (unsigned)cp, x, y, font_glyph_ink(cp, x, y) ? "ink" : "paper");
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(glyphs_are_misc_fixed)
{
	connect_server();
	XFontStruct *fonts[2] = {misc_fixed("-misc-fixed-medium-r-normal--9-90-75-75-c-60-iso10646-1"),
	                         misc_fixed("-misc-fixed-medium-r-normal--8-80-75-75-c-50-iso10646-1")};
	int own = 0;
	for (uint32_t cp = 0x80; cp <= 0xffff; cp++) {
		if (!font_has_glyph(cp) && !required(cp))
			continue;
		static bool ink[BOX_H][BOX_W];
		bool want = expected(fonts, cp, ink);
		ck_assert_msg(font_has_glyph(cp) == want, "U+%04X: cglab has %s glyph, the fonts %s",
		              (unsigned)cp, font_has_glyph(cp) ? "a" : "no",
		              want ? "have one that fits" : "have none that fits");
		if (want)
			assert_glyph(cp, ink);
		own += want;
	}
	ck_assert_int_ge(own, 0x17f - 0xa0); /* Latin-1 and Extended-A at the least */
	for (int i = 0; i < 2; i++)
		XFreeFont(dpy, fonts[i]);
	disconnect_server();
}
END_TEST

/* A code point with no glyph, a C1 control and a lone surrogate's value draw as U+FFFD. */
START_TEST(others_are_the_replacement)
{
	const uint32_t none[] = {0x81, 0x9f, 0x0600, 0x4e00, 0xd800, 0x10000, 0x10ffff, 0x07};
	for (size_t i = 0; i < sizeof none / sizeof none[0]; i++) {
		ck_assert(!font_has_glyph(none[i]));
		for (int y = 0; y < FONT_GLYPH_H; y++)
			for (int x = 0; x < FONT_GLYPH_W; x++)
				ck_assert(font_glyph_ink(none[i], x, y) == font_glyph_ink(0xfffd, x, y));
	}
}
END_TEST

Suite *make_suite(void)
{
	xvfb_require();
	Suite *s = suite_create("xglyphs");
	TCase *t = tcase_create("misc-fixed");
	tcase_add_unchecked_fixture(t, start_server, stop_server);
	tcase_add_test(t, glyphs_are_misc_fixed);
	tcase_add_test(t, others_are_the_replacement);
	suite_add_tcase(s, t);
	return s;
}
