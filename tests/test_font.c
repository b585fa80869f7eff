#include <string.h>

#include "cglab/font.h"
#include "testutil.h"

/* Every printable character has a 5x9 glyph, and all but space have ink. */
START_TEST(every_glyph_has_ink)
{
	for (int ch = 0x21; ch < 0x7f; ch++) {
		int ink = 0;
		for (int y = 0; y < FONT_GLYPH_H; y++)
			for (int x = 0; x < FONT_GLYPH_W; x++)
				ink += font_glyph_ink((uint32_t)ch, x, y);
		ck_assert_msg(ink > 0, "glyph %c is empty", ch);
	}
	for (int y = 0; y < FONT_GLYPH_H; y++)
		for (int x = 0; x < FONT_GLYPH_W; x++)
			ck_assert(!font_glyph_ink(' ', x, y));
}
END_TEST

/* No two printable glyphs are identical (each character is readable). */
START_TEST(glyphs_are_distinct)
{
	for (int a = 0x21; a < 0x7f; a++)
		for (int b = a + 1; b < 0x7f; b++) {
			bool same = true;
			for (int y = 0; y < FONT_GLYPH_H && same; y++)
				for (int x = 0; x < FONT_GLYPH_W && same; x++)
					same = font_glyph_ink((uint32_t)a, x, y) == font_glyph_ink((uint32_t)b, x, y);
			ck_assert_msg(!same, "glyphs %c and %c are identical", a, b);
		}
}
END_TEST

/* Descenders reach below the baseline; capitals do not. */
START_TEST(descenders_below_baseline)
{
	const char *desc = "gjpqy", *caps = "ABCXYZ";
	for (const char *p = desc; *p; p++) {
		bool below = false;
		for (int x = 0; x < FONT_GLYPH_W; x++)
			below |= font_glyph_ink(*p, x, 7) || font_glyph_ink(*p, x, 8);
		ck_assert_msg(below, "%c has no descender", *p);
	}
	for (const char *p = caps; *p; p++)
		for (int x = 0; x < FONT_GLYPH_W; x++)
			ck_assert(!font_glyph_ink(*p, x, 7) && !font_glyph_ink(*p, x, 8));
}
END_TEST

/* Text is measured per cell and per line, times the scale. */
START_TEST(measures)
{
	ck_assert_int_eq(font_text_width("abc", 1), 3 * FONT_CELL_W);
	ck_assert_int_eq(font_text_width("ab\nwxyz", 2), 4 * FONT_CELL_W * 2);
	ck_assert_int_eq(font_text_height("a\nb\nc", 1), 3 * FONT_CELL_H);
	ck_assert_int_eq(font_text_width("", 1), 0);
}
END_TEST

/* Drawn text lights exactly the glyph's ink, at the given origin. */
START_TEST(draw_matches_glyph)
{
	Canvas c;
	canvas_new(&c, 20, 12);
	int end = font_draw(&c, 3, 2, "A", 7, 1);
	ck_assert_int_eq(end, 3 + FONT_CELL_W);
	for (int y = 0; y < 12; y++)
		for (int x = 0; x < 20; x++) {
			bool ink = font_glyph_ink('A', x - 3, y - 2);
			ck_assert_uint_eq(c.pixels[y * 20 + x], ink ? 7u : 0u);
		}
	canvas_free(&c);
}
END_TEST

/* Whether a and b, drawn at scale, light the same pixels. */
static bool same_pixels(const char *a, const char *b, int scale)
{
	Canvas ca, cb;
	canvas_new(&ca, 64, 40);
	canvas_new(&cb, 64, 40);
	font_draw(&ca, 1, 1, a, 1, scale);
	font_draw(&cb, 1, 1, b, 1, scale);
	bool same = memcmp(ca.pixels, cb.pixels, 64 * 40 * 4) == 0;
	canvas_free(&ca);
	canvas_free(&cb);
	return same;
}

/*
 * UTF-8 text is a cell a code point; a byte that begins no well-formed
 * sequence is Latin-1 (an ISO 8859-1 source's "\xe9" is U+00E9); the C1
 * controls, code points without a glyph and stray bytes that decode to
 * them draw as U+FFFD; text off the canvas is safe.
 */
START_TEST(utf8_text)
{
	ck_assert_int_eq(font_text_width("\xc3\xa9", 1), font_text_width("e", 1));
	ck_assert_int_eq(font_text_width("\xce\xb1\xce\xb2\xce\xb3", 2), 3 * FONT_CELL_W * 2);
	ck_assert_int_eq(font_text_width("\xe9t\xe9\n\xc3\xa9", 1), 3 * FONT_CELL_W);
	ck_assert_int_eq(font_text_width("\xf0\x9f\x98\x80", 1), FONT_CELL_W); /* one code point */
	ck_assert_int_eq(font_text_width("\xe2\x98", 1), 2 * FONT_CELL_W);       /* cut: two bytes */
	ck_assert(same_pixels("\xe9t\xe9", "\xc3\xa9t\xc3\xa9", 2));
	ck_assert(!same_pixels("\xc3\xa9", "e", 1));
	ck_assert(same_pixels("\x81", "\xef\xbf\xbd", 1));
	ck_assert(same_pixels("\t", "\xef\xbf\xbd", 1));
	ck_assert(same_pixels("\xf0\x9f\x98\x80", "\xef\xbf\xbd", 1)); /* no glyph: U+FFFD */
	ck_assert(same_pixels("\xe2\x98", "\xc3\xa2\xc2\x98", 1)); /* 'a circumflex', then a C1 */
	ck_assert(!same_pixels("\xef\xbf\xbd", "?", 1));
	Canvas a;
	canvas_new(&a, 8, 12);
	font_draw(&a, -100000, 2000000000, "offscreen \xc3\xa9\xff", 1, 3);
	canvas_free(&a);
}
END_TEST

/* A non-ASCII glyph is drawn at its cell as font_glyph_ink says, the cells before it counted by code point. */
START_TEST(draw_matches_unicode_glyph)
{
	Canvas c;
	canvas_new(&c, 40, 14);
	int end = font_draw(&c, 2, 3, "\xce\xa3\xc3\x85", 3, 1); /* Sigma, A-ring */
	ck_assert_int_eq(end, 2 + 2 * FONT_CELL_W);
	for (int y = 0; y < 14; y++)
		for (int x = 0; x < 40; x++) {
			bool ink = font_glyph_ink(0x3a3, x - 2, y - 3) ||
			           font_glyph_ink(0xc5, x - 2 - FONT_CELL_W, y - 3);
			ck_assert_uint_eq(c.pixels[y * 40 + x], ink ? 3u : 0u);
		}
	canvas_free(&c);
}
END_TEST

/* The pixels of c in color, and the ink pixels of ch's glyph. */
static unsigned ink_of(const Canvas *c, uint32_t color)
{
	unsigned n = 0;
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			n += c->pixels[y * c->stride + x] == color;
	return n;
}

static unsigned ink_of_glyph(char ch)
{
	unsigned n = 0;
	for (int y = 0; y < FONT_GLYPH_H; y++)
		for (int x = 0; x < FONT_GLYPH_W; x++)
			n += font_glyph_ink(ch, x, y);
	return n;
}

/*
 * Hidden text (font_hide_text) inks nothing on the hidden memory and its
 * views, returns the same x, and leaves other memory and later text alone.
 */
START_TEST(hidden_text)
{
	Canvas c, other, view;
	canvas_new(&c, 40, 24);
	canvas_new(&other, 40, 24);
	canvas_sub(&c, (Rect){10, 10, 40, 24}, &view);
	font_hide_text(&c);
	ck_assert(font_text_hidden(&view));
	ck_assert(!font_text_hidden(&other));
	ck_assert_int_eq(font_draw(&c, 2, 2, "AB", 7, 1), 2 + 2 * FONT_CELL_W);
	ck_assert_int_eq(font_draw_outlined(&view, 2, 2, "AB", 7, 9, 1), 2 + 2 * FONT_CELL_W);
	for (int i = 0; i < 40 * 24; i++)
		ck_assert_uint_eq(c.pixels[i], 0u);
	font_draw(&other, 2, 2, "A", 7, 1);
	ck_assert_uint_eq(ink_of(&other, 7), ink_of_glyph('A'));
	font_show_text();
	ck_assert(!font_text_hidden(&view));
	font_draw(&view, 2, 2, "A", 7, 1);
	ck_assert_uint_eq(ink_of(&c, 7), ink_of_glyph('A'));
	canvas_free(&c);
	canvas_free(&other);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("font");
	TCase *t = tcase_create("glyphs");
	tcase_add_test(t, every_glyph_has_ink);
	tcase_add_test(t, glyphs_are_distinct);
	tcase_add_test(t, descenders_below_baseline);
	tcase_add_test(t, measures);
	tcase_add_test(t, draw_matches_glyph);
	tcase_add_test(t, utf8_text);
	tcase_add_test(t, draw_matches_unicode_glyph);
	tcase_add_test(t, hidden_text);
	suite_add_tcase(s, t);
	return s;
}
