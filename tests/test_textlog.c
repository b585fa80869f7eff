/* The text log (cglab/textlog.h) and the label fittings that use it (ui/label.h). */

#include <string.h>

#include "cglab/font.h"
#include "cglab/textcheck.h"
#include "ui/label.h"
#include "testutil.h"

enum { W = 200, H = 100, WHITE = 0xffffff, BLACK = 0 };

static Canvas canvas_with(TextLog *log)
{
	Canvas c;
	ck_assert(canvas_new(&c, W, H));
	*log = (TextLog){0};
	textlog_start(log, &c);
	return c;
}

static bool same_rect(Rect a, Rect b)
{
	return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

/*
 * Each line of a string is one box, its glyphs' extent; blank lines are
 * none; the same string drawn again at the same place is the same box.
 */
START_TEST(one_box_a_line)
{
	TextLog log;
	Canvas c = canvas_with(&log);
	font_draw(&c, 10, 20, "ab\n\nxyz ", WHITE, 1);
	ck_assert_uint_eq(log.n, 2);
	ck_assert_str_eq(log.boxes[0].text, "ab");
	ck_assert(same_rect(log.boxes[0].box, (Rect){10, 20, 10 + 6 + 5, 20 + 9}));
	ck_assert_str_eq(log.boxes[1].text, "xyz");
	ck_assert(same_rect(log.boxes[1].box, (Rect){10, 42, 10 + 12 + 5, 42 + 9}));
	ck_assert(!log.boxes[0].clipped && !log.boxes[1].clipped);
	font_draw(&c, 10, 20, "ab", WHITE, 1);
	ck_assert_uint_eq(log.n, 2);
	font_draw(&c, 11, 20, "ab", WHITE, 1);
	ck_assert_uint_eq(log.n, 3);
	textlog_free(&log);
	canvas_free(&c);
}
END_TEST

/* A view records in its parent's coordinates, and text past its edge is clipped. */
START_TEST(views_share_the_log)
{
	TextLog log;
	Canvas c = canvas_with(&log), v;
	canvas_sub(&c, (Rect){50, 30, 80, 60}, &v);
	font_draw(&v, 2, 3, "wide text", WHITE, 1);
	ck_assert_uint_eq(log.n, 1);
	ck_assert_int_eq(log.boxes[0].box.x0, 52);
	ck_assert_int_eq(log.boxes[0].box.y0, 33);
	ck_assert(log.boxes[0].clipped);
	Canvas plain;
	ck_assert(canvas_new(&plain, 10, 10));
	ck_assert(!textlog_recording(&plain)); /* recording is off unless asked for */
	font_draw(&plain, 0, 0, "x", WHITE, 1);
	ck_assert_uint_eq(log.n, 1);
	canvas_free(&plain);
	textlog_free(&log);
	ck_assert(!textlog_recording(&c)); /* freeing the log detaches it */
	font_draw(&c, 0, 0, "x", WHITE, 1);
	ck_assert_uint_eq(log.n, 0);
	canvas_free(&c);
}
END_TEST

/* A log records only text drawn on the memory it is attached to; a second start detaches the first. */
START_TEST(a_log_belongs_to_its_pixels)
{
	TextLog a, b = {0};
	Canvas ca = canvas_with(&a), cb;
	ck_assert(canvas_new(&cb, 40, 20));
	textlog_start(&b, &cb);
	font_draw(&ca, 0, 0, "a", WHITE, 1);
	font_draw(&cb, 0, 0, "b", WHITE, 1);
	ck_assert_uint_eq(a.n, 1);
	ck_assert_uint_eq(b.n, 1);
	ck_assert_str_eq(b.boxes[0].text, "b");
	Canvas wrapped; /* another description of ca's memory records in ca's log */
	canvas_wrap(&wrapped, ca.pixels + 3 * ca.stride, ca.width, 5, ca.stride);
	font_draw(&wrapped, 1, 1, "w", WHITE, 1);
	ck_assert_uint_eq(a.n, 2);
	ck_assert_int_eq(a.boxes[1].y, 4);
	TextLog again = {0};
	textlog_start(&again, &ca);
	font_draw(&ca, 9, 9, "x", WHITE, 1);
	ck_assert_uint_eq(a.n, 2);
	ck_assert_uint_eq(again.n, 1);
	textlog_free(&again);
	textlog_free(&a);
	textlog_free(&b);
	canvas_free(&ca);
	canvas_free(&cb);
}
END_TEST

/* Text over text overlaps; a panel's own text does not; a panel over earlier text does. */
START_TEST(overlap_rules)
{
	TextLog log;
	Canvas c = canvas_with(&log);
	size_t i, j;
	font_draw(&c, 0, 0, "one", WHITE, 1);
	textlog_panel(&c, (Rect){0, 40, 100, 60});
	font_draw(&c, 4, 44, "inside", WHITE, 1);
	ck_assert(!textlog_overlap(&log, &i, &j));
	font_draw(&c, 10, 5, "two", WHITE, 1);
	ck_assert(textlog_overlap(&log, &i, &j));
	ck_assert_uint_eq(i, 0);
	ck_assert_uint_eq(j, 3);
	textlog_free(&log);

	textlog_start(&log, &c);
	font_draw(&c, 0, 0, "under", WHITE, 1);
	textlog_panel(&c, (Rect){20, 0, 60, 20});
	ck_assert(textlog_overlap(&log, &i, &j));
	/* A modal cover puts what it hides out of play. */
	textlog_cover(&c, (Rect){0, 0, W, H});
	ck_assert(!textlog_live(&log, 0));
	ck_assert(!textlog_overlap(&log, &i, &j));
	textlog_free(&log);
	canvas_free(&c);
}
END_TEST

/* Pixels drawn over a glyph are counted; the contrast is that of the strokes' surroundings. */
START_TEST(ink_and_contrast)
{
	TextLog log;
	Canvas c = canvas_with(&log);
	font_draw(&c, 10, 10, "H", WHITE, 1);
	ck_assert_int_eq(textlog_ink_lost(&log, 0, &c), 0);
	ck_assert_int_eq(textlog_contrast(&log, 0, &c), 255);
	canvas_fill_rect(&c, (Rect){10, 10, 11, 19}, BLACK); /* the H's left column */
	long column = 0;
	for (int gy = 0; gy < FONT_GLYPH_H; gy++)
		column += font_glyph_ink('H', 0, gy);
	ck_assert_int_gt(column, 0);
	ck_assert_int_eq(textlog_ink_lost(&log, 0, &c), column);
	textlog_free(&log);

	textlog_start(&log, &c);
	canvas_clear(&c, 0xf0f0f0);
	font_draw(&c, 10, 10, "H", WHITE, 1);
	ck_assert_int_lt(textlog_contrast(&log, 0, &c), 16);
	/* Outlined, the same text stands out by the outline's difference. */
	font_draw_outlined(&c, 40, 10, "H", WHITE, BLACK, 1);
	ck_assert_int_eq(textlog_contrast(&log, log.n - 1, &c), 255);
	ck_assert_int_eq(log.boxes[1].kind, TEXT_PANEL);
	ck_assert(same_rect(log.boxes[1].box, (Rect){39, 9, 46, 20}));
	/* Scenery may be drawn over: neither count applies to it. */
	textlog_scenery(&c, true);
	font_draw(&c, 80, 10, "H", WHITE, 1);
	textlog_scenery(&c, false);
	canvas_fill_rect(&c, (Rect){80, 10, 90, 20}, WHITE);
	ck_assert(log.boxes[log.n - 1].scenery);
	ck_assert_int_eq(textlog_ink_lost(&log, log.n - 1, &c), 0);
	ck_assert_int_eq(textlog_contrast(&log, log.n - 1, &c), 256);
	textlog_free(&log);
	canvas_free(&c);
}
END_TEST

static bool meet(Rect a, Rect b)
{
	return !rect_empty(rect_intersect(a, b));
}

/* A label goes inside the bounds, clear of taken places, away from its segment. */
START_TEST(labels_beside_their_points)
{
	Labels l;
	labels_start(&l, (Rect){0, 0, W, H});
	/* A segment going up and left from the bottom right corner: the label can't go right. */
	Point at = labels_place(&l, (Point){W - 2, H - 2}, (Point){0, 0}, "(1, 2)");
	Rect r = {at.x - 1, at.y - 1, at.x + 6 * 6 - 1 + 1, at.y + 9 + 1};
	ck_assert(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= W && r.y1 <= H);
	/* Taken places are left alone. */
	labels_start(&l, (Rect){0, 0, W, H});
	Rect caption = {0, 0, W, 30};
	labels_take(&l, caption);
	at = labels_place(&l, (Point){50, 20}, (Point){150, 90}, "(3, 4)");
	r = (Rect){at.x - 1, at.y - 1, at.x + 35 + 1, at.y + 9 + 1};
	ck_assert(!meet(r, caption));
	/* Away from the segment: the other end lies right and below, the label goes left or up. */
	labels_start(&l, (Rect){0, 0, W, H});
	at = labels_place(&l, (Point){100, 50}, (Point){190, 90}, "(5)");
	ck_assert(at.x + 17 <= 100 || at.y + 9 <= 50);
	/* Two labels of one point do not overlap. */
	Point a = labels_place(&l, (Point){60, 60}, (Point){60, 60}, "v0");
	Point b = labels_place(&l, (Point){62, 60}, (Point){62, 60}, "v1");
	ck_assert(!meet((Rect){a.x - 1, a.y - 1, a.x + 12, a.y + 10},
	                (Rect){b.x - 1, b.y - 1, b.x + 12, b.y + 10}));
}
END_TEST

/* label_fit cuts after a whole word with "..." so that the text fits. */
START_TEST(fit_cuts_after_a_word)
{
	char out[64];
	ck_assert(!label_fit(out, sizeof out, "short", 100));
	ck_assert_str_eq(out, "short");
	ck_assert(label_fit(out, sizeof out, "Midpoint circle, r = 64, first octant", 20 * 6));
	ck_assert_str_eq(out, "Midpoint circle...");
	ck_assert_int_le(font_text_width(out, 1), 20 * 6);
	ck_assert(label_fit(out, sizeof out, "Unbreakable", 6 * 6));
	ck_assert_str_eq(out, "Unb...");
}
END_TEST

/*
 * UTF-8 text: a line's box is a cell a code point, its ink checked glyph by
 * glyph (so nothing is lost over plain paper), and label_fit counts
 * characters, not bytes, and cuts only between whole ones.
 */
START_TEST(utf8_boxes_and_fits)
{
	TextLog log;
	Canvas c = canvas_with(&log);
	font_draw(&c, 10, 20, "\xc3\xa9t\xc3\xa9 \xce\xb1", WHITE, 1);
	ck_assert_uint_eq(log.n, 1);
	ck_assert(same_rect(log.boxes[0].box, (Rect){10, 20, 10 + 4 * 6 + 5, 20 + 9}));
	ck_assert_int_eq(textlog_ink_lost(&log, 0, &c), 0);
	canvas_fill_rect(&c, (Rect){10, 20, 16, 22}, BLACK); /* the first accent's rows */
	long accent = 0;
	for (int gy = 0; gy < 2; gy++)
		for (int gx = 0; gx < FONT_GLYPH_W; gx++)
			accent += font_glyph_ink(0xe9, gx, gy);
	ck_assert_int_gt(accent, 0);
	ck_assert_int_eq(textlog_ink_lost(&log, 0, &c), accent);
	textlog_free(&log);
	canvas_free(&c);

	char out[64];
	const char *fur = "Kreis f\xc3\xbcr Sch\xc3\xbcler"; /* 17 characters, 19 bytes */
	ck_assert(!label_fit(out, sizeof out, fur, 17 * 6));
	ck_assert_str_eq(out, fur);
	ck_assert(label_fit(out, sizeof out, fur, 16 * 6));
	ck_assert_str_eq(out, "Kreis f\xc3\xbcr...");
	ck_assert(label_fit(out, sizeof out, "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9", 5 * 6));
	ck_assert_str_eq(out, "\xc3\xa9\xc3\xa9...");
	ck_assert(label_fit(out, 8, "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9", 100));
	ck_assert_str_eq(out, "\xc3\xa9\xc3\xa9..."); /* 4 bytes and "..." in 8: two whole characters */
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("textlog");
	TCase *t = tcase_create("textlog");
	tcase_add_test(t, one_box_a_line);
	tcase_add_test(t, views_share_the_log);
	tcase_add_test(t, a_log_belongs_to_its_pixels);
	tcase_add_test(t, overlap_rules);
	tcase_add_test(t, ink_and_contrast);
	tcase_add_test(t, labels_beside_their_points);
	tcase_add_test(t, fit_cuts_after_a_word);
	tcase_add_test(t, utf8_boxes_and_fits);
	suite_add_tcase(s, t);
	return s;
}
