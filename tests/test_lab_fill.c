/* The Fill lab, driven headless by scripts. */

#include <stdio.h>
#include <stdlib.h>

#include "cglab/polyfill.h"
#include "ui/theme.h"
#include "labutil.h"

enum { RED = 0xe6194b, GREEN = 0x3cb44b };

static const char *const square =
	"key Delete\n"
	"click 1 100 100\nclick 1 300 100\nclick 1 300 300\nclick 1 100 300\nkey Return\n";

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A clicked polygon, closed with Enter, flood-filled from inside. */
START_TEST(flood_inside_polygon)
{
	char script[512];
	snprintf(script, sizeof script, "%skey f\nclick 1 200 200\nmotion 5 400", square);
	Canvas c;
	App *a = lab_run("fill", script, &c);
	/* Inside (excluding the outline) is red, the outline stays, outside is background. */
	ck_assert_int_eq(count_color(&c, (Rect){101, 101, 300, 300}, RED), 199 * 199);
	ck_assert_uint_eq(c.pixels[100 * LAB_W + 200], THEME_TEXT);
	ck_assert_uint_eq(c.pixels[350 * LAB_W + 200], THEME_BG);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "filled 39601 px") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* A second click on the last vertex closes the polygon (a double click). */
START_TEST(double_click_closes)
{
	Canvas a, b;
	App *x = lab_run("fill", "key Delete\nclick 1 100 100\nclick 1 300 120\nclick 1 200 300\n"
	                         "click 1 200 300\nmotion 0 0", &a);
	App *y = lab_run("fill", "key Delete\nclick 1 100 100\nclick 1 300 120\nclick 1 200 300\n"
	                         "key Return\nmotion 0 0", &b);
	ck_assert_int_eq(memcmp(a.pixels, b.pixels, (size_t)LAB_W * LAB_H * 4), 0);
	ck_assert_uint_eq(a.pixels[120 * LAB_W + 300], THEME_TEXT); /* an outline vertex */
	canvas_free(&a);
	canvas_free(&b);
	app_free(x);
	app_free(y);
}
END_TEST

/* Scan-line fill of a clicked polygon equals poly_fill of its vertices. */
START_TEST(scanline_equals_polyfill)
{
	Canvas c, want;
	App *a = lab_run("fill", "key Delete\nclick 1 50 60\nclick 1 400 90\nclick 1 250 400\n"
	                         "click 1 120 300\nkey Return\nkey s\nclick 1 200 200\nmotion 600 20",
	                 &c);
	canvas_new(&want, LAB_W, LAB_H);
	Point p[] = {{50, 60}, {400, 90}, {250, 400}, {120, 300}};
	poly_fill(&want, p, 4, POLY_EVEN_ODD, RED);
	int bad = -1; /* the first pixel inside and not red (nor outline), or outside and red */
	for (int y = 0; y < 460 && bad < 0; y++)
		for (int x = 0; x < LAB_W && bad < 0; x++) {
			uint32_t v = c.pixels[y * LAB_W + x];
			if (want.pixels[y * LAB_W + x] ? v != THEME_TEXT && v != RED : y > 40 && v == RED)
				bad = y * LAB_W + x;
		}
	ck_assert_msg(bad < 0, "pixel (%d,%d) is %06x", bad % LAB_W, bad / LAB_W,
	              bad < 0 ? 0 : c.pixels[bad]);
	canvas_free(&c);
	canvas_free(&want);
	app_free(a);
}
END_TEST

/* The animated fill spreads over ticks and ends at the same picture. */
START_TEST(animation_spreads_then_matches)
{
	char quick[512], part[512], whole[512];
	snprintf(quick, sizeof quick, "%skey f\nclick 1 200 200\nmotion 5 400", square);
	snprintf(part, sizeof part, "%skey a\nkey f\nclick 1 200 200\ntick 1000\nmotion 5 400",
	         square);
	snprintf(whole, sizeof whole, "%skey a\nkey f\nclick 1 200 200\ntick 1000\ntick 9000\n"
	                              "motion 5 400\nkey a", square);
	Canvas q, p, w;
	App *a = lab_run("fill", quick, &q);
	App *b = lab_run("fill", part, &p);
	App *d = lab_run("fill", whole, &w);
	long red_part = count_color(&p, (Rect){0, 40, LAB_W, LAB_H - 16}, RED);
	ck_assert_int_gt(red_part, 0);
	ck_assert_int_lt(red_part, 199 * 199);
	ck_assert(app_animating(b));
	ck_assert(!app_animating(d));
	char st[256];
	app_status(b, st, sizeof st);
	ck_assert_msg(strstr(st, "stack depth") != NULL, "%s", st);
	ck_assert_int_eq(memcmp(q.pixels + 40 * LAB_W, w.pixels + 40 * LAB_W,
	                        (size_t)LAB_W * (LAB_H - 56) * 4), 0);
	canvas_free(&q);
	canvas_free(&p);
	canvas_free(&w);
	app_free(a);
	app_free(b);
	app_free(d);
}
END_TEST

/* On the chessboard, 4-connected stays in one cell; 8-connected leaks diagonally. */
START_TEST(chessboard_connectivity)
{
	/* Board centre (320, 232), unit 464 / 14 = 33: cell (0, 0) centre (320, 232 - 99). */
	Canvas four, eight;
	App *a = lab_run("fill", "key B\nkey f\nkey 4\nclick 1 320 133\nmotion 0 470", &four);
	App *b = lab_run("fill", "key B\nkey f\nkey 8\nclick 1 320 133\nmotion 0 470", &eight);
	long n4 = count_color(&four, (Rect){0, 40, LAB_W, LAB_H - 16}, RED);
	long n8 = count_color(&eight, (Rect){0, 40, LAB_W, LAB_H - 16}, RED);
	/*
	 * The board is drawn turned 45 degrees: cell (0, 0) is the diamond
	 * |x - 320| + |y - 133| <= 33 whose outline is the 8-connected diagonal
	 * lines |dx| + |dy| = 33.  4-connected, the fill is exactly its inside,
	 * |dx| + |dy| < 33: 2 33^2 - 2 33 + 1 = 2113 pixels.
	 */
	long inside = 0, outside = 0;
	Point first = {0, 0};
	for (int y = 40; y < LAB_H - 16; y++) /* below the captions (the colour swatch), above the status */
		for (int x = 0; x < LAB_W; x++)
			if (four.pixels[y * LAB_W + x] == RED) {
				if (abs(x - 320) + abs(y - 133) < 33)
					inside++;
				else if (outside++ == 0)
					first = (Point){x, y};
			}
	ck_assert_msg(outside == 0, "%ld pixels outside cell (0,0), the first (%d,%d)", outside, first.x,
	              first.y);
	ck_assert_int_eq(inside, 2 * 33 * 33 - 2 * 33 + 1);
	/* 8-connected, it slips through the diagonal outlines into the neighbouring cells. */
	ck_assert_uint_eq(eight.pixels[166 * LAB_W + 287], RED);
	ck_assert_uint_eq(eight.pixels[166 * LAB_W + 353], RED);
	ck_assert_uint_ne(four.pixels[166 * LAB_W + 287], RED);
	ck_assert_int_gt(n8, 4 * n4);
	canvas_free(&four);
	canvas_free(&eight);
	app_free(a);
	app_free(b);
}
END_TEST

/* Boundary fill paints over an earlier fill of another colour, up to the outline. */
START_TEST(boundary_over_colours)
{
	char script[768];
	snprintf(script, sizeof script,
	         "%skey f\nclick 1 200 200\nkey c\nkey b\nclick 1 110 110\nmotion 5 400", square);
	Canvas c;
	App *a = lab_run("fill", script, &c);
	ck_assert_int_eq(count_color(&c, (Rect){101, 101, 300, 300}, GREEN), 199 * 199);
	ck_assert_uint_eq(c.pixels[350 * LAB_W + 200], THEME_BG);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* Fewer than three vertices do not make a polygon, and say so under the title. */
START_TEST(degenerate_polygon_refused)
{
	Canvas c;
	App *a = lab_run("fill", "key Delete\nclick 1 100 100\nclick 1 200 100\nkey Return", &c);
	ck_assert(text_shown(&c, 10, 8 + FONT_CELL_H, "a polygon needs at least three vertices", 0xff7777));
	ck_assert_uint_eq(c.pixels[100 * LAB_W + 150], THEME_BG);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * A teaching fill that finds nothing to fill (its seed already has the
 * colour) animates nothing and says so; its empty record has no pixels to
 * copy (the sanitizer build checks that none is read).
 */
START_TEST(teaching_fill_of_nothing)
{
	Canvas c;
	App *a = lab_run("fill", "key a\nkey f\nclick 1 5 5\ntick 893\nresize 60 20\n\nkey f\n"
	                         "click 1 5 5\ntick 893\nresize 640 480", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "filled 0 px") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_fill");
	TCase *t = tcase_create("fill");
	tcase_add_test(t, flood_inside_polygon);
	tcase_add_test(t, double_click_closes);
	tcase_add_test(t, scanline_equals_polyfill);
	tcase_add_test(t, animation_spreads_then_matches);
	tcase_add_test(t, chessboard_connectivity);
	tcase_add_test(t, boundary_over_colours);
	tcase_add_test(t, degenerate_polygon_refused);
	tcase_add_test(t, teaching_fill_of_nothing);
	suite_add_tcase(s, t);
	return s;
}
