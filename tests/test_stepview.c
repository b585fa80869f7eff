/* The step-through fittings: the magnifier, the stepper and the table panel. */

#include <stdio.h>
#include <string.h>

#include "cglab/line.h"
#include "cglab/textcheck.h"
#include "ui/keys.h"
#include "app/stepper.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "testutil.h"

static uint32_t px(const Canvas *c, int x, int y)
{
	return c->pixels[y * c->stride + x];
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * A 4x4 picture at 4x in a 16x16 panel at (20, 10): canvas pixel (i, j) is
 * the 3x3 square at (20 + 4i, 10 + 4j), the fourth row and column the grid.
 */
START_TEST(zoom_magnifies_each_pixel)
{
	Canvas src, dst;
	canvas_new(&src, 4, 4);
	canvas_new(&dst, 40, 30);
	for (int j = 0; j < 4; j++)
		for (int i = 0; i < 4; i++)
			src.pixels[j * 4 + i] = 0x010000u * (uint32_t)(i + 1) + 0x000100u * (uint32_t)(j + 1);
	Zoom z;
	zoom_init(&z);
	z.on = true;
	z.factor = 4;
	z.cx = 2; /* 4 cells across: the left cell is 2 - 4 / 2 = 0 */
	z.cy = 2;
	ZoomView v = zoom_view(&z, (Rect){20, 10, 36, 26});
	ck_assert_int_eq(v.left, 0);
	ck_assert_int_eq(v.top, 0);
	uint32_t scratch[16];
	zoom_draw_pixels(&v, &src, scratch, &dst);
	for (int j = 0; j < 4; j++)
		for (int i = 0; i < 4; i++)
			for (int dy = 0; dy < 4; dy++)
				for (int dx = 0; dx < 4; dx++) {
					uint32_t want = dx == 3 || dy == 3 ? THEME_ZOOM_GRID : src.pixels[j * 4 + i];
					ck_assert_msg(px(&dst, 20 + 4 * i + dx, 10 + 4 * j + dy) == want,
					              "cell (%d,%d) offset (%d,%d)", i, j, dx, dy);
				}
	/* The frame is just outside the panel; nothing else is touched. */
	ck_assert_uint_eq(px(&dst, 19, 10), THEME_ZOOM_FRAME);
	ck_assert_uint_eq(px(&dst, 36, 25), THEME_ZOOM_FRAME);
	ck_assert_uint_eq(px(&dst, 18, 10), 0);
	ck_assert_uint_eq(px(&dst, 37, 25), 0);
	/* Cells beyond the canvas show as outside. */
	z.cx = 0;
	v = zoom_view(&z, (Rect){20, 10, 36, 26});
	zoom_draw_pixels(&v, &src, scratch, &dst);
	ck_assert_uint_eq(px(&dst, 20, 10 + 4), THEME_ZOOM_OUTSIDE);
	ck_assert_uint_eq(px(&dst, 28, 10 + 4), src.pixels[4 + 0]);
	canvas_free(&src);
	canvas_free(&dst);
}
END_TEST

/*
 * The panel may cover the region it magnifies: zooming a canvas into itself
 * shows the picture as it was before the panel was drawn.
 */
START_TEST(zoom_into_same_canvas)
{
	Canvas c;
	canvas_new(&c, 64, 64);
	line_draw(&c, 0, 0, 63, 21, 0xffffff);
	Canvas before;
	canvas_new(&before, 64, 64);
	memcpy(before.pixels, c.pixels, 64 * 64 * sizeof *c.pixels);
	Zoom z;
	zoom_init(&z);
	zoom_toggle(&z, 8, 3);
	z.factor = 4;
	ZoomView v = zoom_view(&z, (Rect){0, 0, 64, 64}); /* 16 cells: left 0, top -5 */
	uint32_t scratch[16 * 16];
	zoom_draw_pixels(&v, &c, scratch, &c);
	for (int j = 0; j < 16; j++)
		for (int i = 0; i < 16; i++) {
			int x = v.left + i, y = v.top + j;
			uint32_t want = x >= 0 && y >= 0 ? before.pixels[y * 64 + x] : THEME_ZOOM_OUTSIDE;
			ck_assert_msg(px(&c, 4 * i + 1, 4 * j + 1) == want, "cell (%d,%d)", i, j);
		}
	canvas_free(&c);
	canvas_free(&before);
}
END_TEST

/*
 * Marks differ by shape: chosen is a filled square in the middle of the
 * cell, rejected a hollow one (its centre untouched), current a frame at the
 * cell's edge; the ideal segment passes through the middle of the squares
 * of pixel centres on it; a midpoint is a cross centred in the panel place
 * of its real coordinates.
 */
START_TEST(zoom_marks_by_shape)
{
	Canvas c;
	canvas_new(&c, 64, 64);
	Zoom z;
	zoom_init(&z);
	zoom_toggle(&z, 4, 4);
	z.factor = 8;
	ZoomView v = zoom_view(&z, (Rect){0, 0, 64, 64}); /* 8 cells: left 0, top 0 */
	zoom_mark(&v, &c, 1, 1, ZOOM_CHOSEN, 0xaa);
	zoom_mark(&v, &c, 3, 1, ZOOM_REJECTED, 0xbb);
	zoom_mark(&v, &c, 5, 1, ZOOM_CURRENT, 0xcc);
	/* Chosen: inset 2 of the 7x7 cell at (8, 8): x, y in 10..12. */
	ck_assert_uint_eq(px(&c, 11, 11), 0xaa);
	ck_assert_uint_eq(px(&c, 10, 10), 0xaa);
	ck_assert_uint_eq(px(&c, 9, 9), 0);
	/* Rejected: a one-pixel outline of the same square, hollow inside. */
	ck_assert_uint_eq(px(&c, 26, 10), 0xbb);
	ck_assert_uint_eq(px(&c, 27, 11), 0);
	/* Current: the cell's edge. */
	ck_assert_uint_eq(px(&c, 40, 8), 0xcc);
	ck_assert_uint_eq(px(&c, 43, 11), 0);
	canvas_clear(&c, 0);
	zoom_ideal_segment(&v, &c, (PointF){0, 0}, (PointF){7, 7}, 0xdd);
	for (int i = 0; i < 8; i++) /* pixel i's centre maps to 8i + 3.5: lit at 8i + 3 or 8i + 4 */
		ck_assert_msg(px(&c, 8 * i + 3, 8 * i + 3) == 0xdd || px(&c, 8 * i + 4, 8 * i + 4) == 0xdd, "%d", i);
	canvas_clear(&c, 0);
	zoom_midpoint(&v, &c, (PointF){2, 1.5}, 0xee); /* 16 + 3.5, 12 + 3.5 */
	ck_assert(px(&c, 20, 16) == 0xee || px(&c, 19, 15) == 0xee);
	ck_assert_uint_eq(px(&c, 20 - 2, 16 - 2) | px(&c, 20 + 2, 16 + 2), 0xee);
	canvas_free(&c);
}
END_TEST

static Event key(unsigned k, unsigned mods)
{
	return (Event){.type = EV_KEY, .key = k, .mods = mods};
}

/* The wheel and [ ] step through the factors; Shift+arrows and a middle drag pan. */
START_TEST(zoom_input)
{
	Zoom z;
	zoom_init(&z);
	Event e = key(']', 0);
	ck_assert(!zoom_event(&z, &e)); /* off: nothing is taken */
	zoom_toggle(&z, 100, 50);
	ck_assert(zoom_event(&z, &e));
	ck_assert_int_eq(z.factor, 16);
	e = (Event){.type = EV_PRESS, .button = 5};
	zoom_event(&z, &e);
	zoom_event(&z, &e);
	ck_assert_int_eq(z.factor, 8);
	for (int i = 0; i < 10; i++)
		zoom_event(&z, &e);
	ck_assert_int_eq(z.factor, ZOOM_MIN);
	e = key(KEY_RIGHT, 0);
	ck_assert(!zoom_event(&z, &e)); /* a plain arrow is the stepper's */
	e = key(KEY_RIGHT, MOD_SHIFT);
	ck_assert(zoom_event(&z, &e));
	ck_assert_int_eq(z.cx, 104);
	ck_assert(!z.follow);
	zoom_follow(&z, 0, 0); /* panned: it no longer follows */
	ck_assert_int_eq(z.cx, 104);
	e = (Event){.type = EV_PRESS, .button = 2, .x = 200, .y = 200};
	ck_assert(zoom_event(&z, &e));
	e = (Event){.type = EV_MOTION, .button = 2, .x = 200 + 4 * 5, .y = 200 - 4 * 3};
	ck_assert(zoom_event(&z, &e));
	ck_assert_int_eq(z.cx, 104 - 5);
	ck_assert_int_eq(z.cy, 50 + 3);
	e = (Event){.type = EV_RELEASE, .button = 2, .x = 0, .y = 0};
	ck_assert(zoom_event(&z, &e));
	e = (Event){.type = EV_MOTION, .x = 0, .y = 0};
	ck_assert(!zoom_event(&z, &e)); /* no drag: motion is the lab's */
	zoom_toggle(&z, 7, 9); /* off, then on again: following once more */
	zoom_toggle(&z, 7, 9);
	ck_assert(z.follow && z.cx == 7 && z.cy == 9);
}
END_TEST

/* The panel fits beside the picture at any canvas size, however small. */
START_TEST(zoom_panel_fits)
{
	const int sizes[][2] = {{640, 464}, {1920, 1064}, {320, 224}, {40, 30}};
	for (size_t i = 0; i < 4; i++) {
		Rect r = zoom_panel(sizes[i][0], sizes[i][1]);
		ck_assert_int_eq(r.x1 - r.x0, r.y1 - r.y0);
		ck_assert_int_ge(r.x1 - r.x0, 8 * ZOOM_MIN);
		if (sizes[i][0] >= 320)
			ck_assert(r.x1 <= sizes[i][0] && r.y1 <= sizes[i][1] && r.x0 >= sizes[i][0] / 2);
	}
}
END_TEST

/* Keys move through the run; stepping back and forth is exact and clamped. */
START_TEST(stepper_keys)
{
	Stepper s;
	stepper_init(&s);
	ck_assert(!stepper_key(&s, KEY_RIGHT, 0)); /* inactive: not taken */
	stepper_start(&s, 10);
	ck_assert(stepper_key(&s, KEY_RIGHT, 0));
	ck_assert(stepper_key(&s, KEY_RIGHT, 0));
	ck_assert_int_eq(s.k, 2);
	stepper_key(&s, KEY_LEFT, 0);
	ck_assert_int_eq(s.k, 1);
	stepper_key(&s, KEY_END, MOD_SHIFT);
	ck_assert_int_eq(s.k, 10);
	stepper_key(&s, KEY_RIGHT, 0);
	ck_assert_int_eq(s.k, 10);
	stepper_key(&s, KEY_HOME, MOD_SHIFT);
	ck_assert_int_eq(s.k, 0);
	stepper_key(&s, KEY_LEFT, 0);
	ck_assert_int_eq(s.k, 0);
	ck_assert(!stepper_key(&s, KEY_HOME, 0));      /* plain Home is the shell's */
	ck_assert(!stepper_key(&s, KEY_RIGHT, MOD_SHIFT)); /* Shift+arrows pan the zoom */
	char buf[64];
	stepper_goto(&s, 7);
	stepper_label(&s, buf, sizeof buf);
	ck_assert_str_eq(buf, "step 7 of 10");
	stepper_resize(&s, 5);
	ck_assert_int_eq(s.k, 5);
	stepper_stop(&s);
	ck_assert(!s.active);
}
END_TEST

/* Playing takes one step per 1000 / rate ms of ticks, carries the rest, stops at the end. */
START_TEST(stepper_plays_at_rate)
{
	Stepper s;
	stepper_init(&s);
	stepper_start(&s, 20);
	ck_assert(!stepper_animating(&s));
	stepper_key(&s, ' ', 0);
	ck_assert(stepper_animating(&s));
	ck_assert_int_eq(s.rate, STEPPER_RATE_DEFAULT); /* 8 a second: 125 ms a step */
	ck_assert(!stepper_tick(&s, 100));
	ck_assert(stepper_tick(&s, 50));    /* 150 ms: one step, 25 ms carried */
	ck_assert_int_eq(s.k, 1);
	stepper_tick(&s, 100);             /* 125 ms: the second */
	ck_assert_int_eq(s.k, 2);
	stepper_key(&s, KEY_PAGE_UP, 0);   /* 16 a second */
	stepper_tick(&s, 1000);
	ck_assert_int_eq(s.k, 18);
	stepper_tick(&s, 1000);            /* past the end: stops there */
	ck_assert_int_eq(s.k, 20);
	ck_assert(!s.playing && !stepper_animating(&s));
	stepper_key(&s, ' ', 0);           /* play again from the start */
	ck_assert(s.playing && s.k == 0);
	for (int i = 0; i < 20; i++)
		stepper_key(&s, KEY_PAGE_DOWN, 0);
	ck_assert_int_eq(s.rate, STEPPER_RATE_MIN);
}
END_TEST

static int cells_made;

static void numbers(const void *ctx, int64_t row, size_t col, char *buf, size_t len)
{
	(void)ctx;
	cells_made++;
	snprintf(buf, len, "%lld", (long long)(row * 10 + (int64_t)col));
}

/*
 * A million-row table draws only the rows on screen, scrolls the current
 * row into view, highlights it, and a click maps back to the row drawn there.
 */
START_TEST(table_on_demand)
{
	static const char *const headers[] = {"a", "b", "c"};
	TableSource src = {"numbers", 3, headers, 1000000, numbers, NULL, NULL};
	Canvas c;
	canvas_new(&c, 400, 300);
	Rect r = {0, 0, 400, 300};
	TableView view = {0}; /* every field zero: no row scrolled, none chosen */
	int visible = table_rows_visible(r);
	ck_assert_int_gt(visible, 10);
	cells_made = 0;
	table_draw(&c, r, &src, 500000, &view);
	ck_assert_int_le(cells_made, 2 * 3 * visible);
	ck_assert(view.top <= 500000 && 500000 < view.top + visible);
	/* The highlighted band is where table_row_at says row 500000 is. */
	int y_hit = -1;
	for (int y = 0; y < 300 && y_hit < 0; y++)
		if (px(&c, 399, y) == THEME_TABLE_ROW_HI)
			y_hit = y;
	ck_assert_int_ge(y_hit, 0);
	ck_assert_int_eq(table_row_at(r, &view, &src, 10, y_hit + 2), 500000);
	ck_assert_int_eq(table_row_at(r, &view, &src, 10, 1), -1);
	/* Scrolling by hand pins the view; following again brings the row back. */
	table_scroll(&view, &src, r, -1000);
	table_draw(&c, r, &src, 500000, &view);
	ck_assert(500000 >= view.top + visible);
	table_follow(&view);
	table_draw(&c, r, &src, 500000, &view);
	ck_assert(view.top <= 500000 && 500000 < view.top + visible);
	/* The end of the table: no row past the last. */
	table_draw(&c, r, &src, 999999, &view);
	ck_assert_int_eq(view.top, 1000000 - visible);
	canvas_free(&c);
}
END_TEST

static void wide_cells(const void *ctx, int64_t row, size_t col, char *buf, size_t len)
{
	(void)ctx;
	snprintf(buf, len, "%lld.%zu-wide", (long long)row, col);
}

/*
 * The header's strings: the marker ("+N more") and how many column headers
 * are drawn beside it; *overlap when any two strings drawn overlap.
 */
static void header_strings(Rect r, size_t *headers, long *more, bool *overlap)
{
	static const char *const names[] = {"column 0", "column 1", "column 2", "column 3",
	                                    "column 4", "column 5", "column 6", "column 7"};
	TableSource src = {"wide", 8, names, 20, wide_cells, NULL, NULL};
	Canvas c;
	canvas_new(&c, 1000, 300);
	TextLog log = {0};
	textlog_start(&log, &c);
	TableView view = {0}; /* every field zero: no row scrolled, none chosen */
	table_draw(&c, r, &src, 0, &view);
	*headers = 0;
	*more = -1;
	/* The strings come in order: the title, then the header's. */
	int header_y = -1, ink = 0;
	for (size_t i = 0; i < log.n && header_y < 0; i++)
		if (log.boxes[i].kind == TEXT_INK && ink++ == 1)
			header_y = log.boxes[i].y;
	for (size_t i = 0; i < log.n; i++) {
		const TextBox *b = &log.boxes[i];
		if (b->kind != TEXT_INK || b->y != header_y)
			continue;
		if (b->text[0] == '+')
			ck_assert_int_eq(sscanf(b->text, "+%ld more", more), 1);
		else
			(*headers)++;
	}
	size_t i, j;
	*overlap = textlog_overlap(&log, &i, &j);
	textlog_free(&log);
	canvas_free(&c);
}

/* Columns left out of a narrow panel are counted at the header's end. */
START_TEST(table_counts_columns_left_out)
{
	size_t headers;
	long more;
	bool overlap;
	header_strings((Rect){0, 0, 1000, 300}, &headers, &more, &overlap);
	ck_assert_uint_eq(headers, 8);
	ck_assert_int_eq(more, -1); /* all shown: no marker */
	ck_assert(!overlap);
	for (int w = 100; w <= 1000; w += 20) {
		header_strings((Rect){0, 0, w, 300}, &headers, &more, &overlap);
		/* Narrow panels leave columns out; every column is either drawn or counted. */
		ck_assert_msg(w > 400 || more > 0, "panel %d wide: no marker", w);
		ck_assert_msg(more > 0 ? headers + (size_t)more == 8 : headers == 8 && more == -1,
		              "panel %d wide: %zu headers and +%ld more", w, headers, more);
		ck_assert_msg(!overlap, "panel %d wide: strings overlap", w);
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("stepview");
	TCase *t = tcase_create("zoom");
	tcase_add_test(t, zoom_magnifies_each_pixel);
	tcase_add_test(t, zoom_into_same_canvas);
	tcase_add_test(t, zoom_marks_by_shape);
	tcase_add_test(t, zoom_input);
	tcase_add_test(t, zoom_panel_fits);
	suite_add_tcase(s, t);
	t = tcase_create("stepper");
	tcase_add_test(t, stepper_keys);
	tcase_add_test(t, stepper_plays_at_rate);
	suite_add_tcase(s, t);
	t = tcase_create("table");
	tcase_add_test(t, table_on_demand);
	tcase_add_test(t, table_counts_columns_left_out);
	suite_add_tcase(s, t);
	return s;
}
