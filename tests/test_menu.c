#include <stdio.h>
#include <string.h>

#include "app/menu.h"
#include "ui/keys.h"
#include "ui/theme.h"
#include "testutil.h"

static MenuEntry entries[5];
static MenuLayout layout;

static void setup(void)
{
	memset(entries, 0, sizeof entries);
	entries[0].label = "Flood fill";
	strcpy(entries[0].accel, "f");
	entries[1].label = "Boundary fill";
	strcpy(entries[1].accel, "b");
	entries[2].label = NULL; /* separator */
	entries[3].label = "Help";
	strcpy(entries[3].accel, "h");
	entries[4].label = "Quit";
	strcpy(entries[4].accel, "Ctrl+q");
	menu_layout(entries, 5, 0, &layout);
}

static int mid(int i)
{
	return (layout.top[i] + layout.bottom[i]) / 2;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Entries are stacked without gaps or overlaps, inside the menu. */
START_TEST(layout_stacks)
{
	ck_assert_int_gt(layout.top[0], 0);
	for (int i = 1; i < 5; i++)
		ck_assert_int_eq(layout.top[i], layout.bottom[i - 1]);
	ck_assert_int_lt(layout.bottom[4], layout.height);
	ck_assert_int_lt(layout.bottom[2] - layout.top[2], layout.bottom[1] - layout.top[1]);
	/* Wide enough for the longest label and accelerator side by side. */
	ck_assert_int_gt(layout.width, layout.accel_x);
}
END_TEST

/* Hits: each item's rows, never a separator, nothing outside. */
START_TEST(hit_testing)
{
	for (int i = 0; i < 5; i++)
		ck_assert_int_eq(menu_hit(entries, &layout, 10, mid(i)), i == 2 ? -1 : i);
	ck_assert_int_eq(menu_hit(entries, &layout, 10, layout.top[1]), 1);
	ck_assert_int_eq(menu_hit(entries, &layout, 10, layout.bottom[1] - 1), 1);
	ck_assert_int_eq(menu_hit(entries, &layout, -1, mid(0)), -1);
	ck_assert_int_eq(menu_hit(entries, &layout, layout.width, mid(0)), -1);
	ck_assert_int_eq(menu_hit(entries, &layout, 10, -3), -1);
	ck_assert_int_eq(menu_hit(entries, &layout, 10, layout.height + 5), -1);
}
END_TEST

/* Press-drag-release: releasing over an item after moving chooses it. */
START_TEST(press_drag_release)
{
	MenuTrack t;
	int chosen = -1;
	menu_track_open(&t, entries, &layout, -1, -1);
	ck_assert_int_eq(menu_track_motion(&t, 20, mid(1)), MENU_STAYS);
	ck_assert_int_eq(t.highlight, 1);
	ck_assert_int_eq(menu_track_release(&t, 20, mid(1), &chosen), MENU_CHOSEN);
	ck_assert_int_eq(chosen, 1);
}
END_TEST

/* Click-then-click: the opening release keeps the menu; a click chooses. */
START_TEST(click_then_click)
{
	MenuTrack t;
	int chosen = -1;
	menu_track_open(&t, entries, &layout, -1, -1);
	ck_assert_int_eq(menu_track_release(&t, -1, -1, &chosen), MENU_STAYS);
	menu_track_motion(&t, 20, mid(3));
	ck_assert_int_eq(menu_track_press(&t, 20, mid(3)), MENU_STAYS);
	ck_assert_int_eq(menu_track_release(&t, 20, mid(3), &chosen), MENU_CHOSEN);
	ck_assert_int_eq(chosen, 3);
}
END_TEST

/* A click outside the open menu closes it; releasing on a separator does not. */
START_TEST(outside_closes)
{
	MenuTrack t;
	int chosen = -1;
	menu_track_open(&t, entries, &layout, -1, -1);
	menu_track_release(&t, -1, -1, &chosen);
	ck_assert_int_eq(menu_track_press(&t, 20, mid(2)), MENU_STAYS);
	ck_assert_int_eq(menu_track_release(&t, 20, mid(2), &chosen), MENU_STAYS);
	ck_assert_int_eq(menu_track_press(&t, layout.width + 10, 5), MENU_CLOSED);
	/* Dragging out and releasing outside closes too. */
	menu_track_open(&t, entries, &layout, -1, -1);
	menu_track_motion(&t, -50, -50);
	ck_assert_int_eq(menu_track_release(&t, -50, -50, &chosen), MENU_CLOSED);
}
END_TEST

/* Keyboard: Down skips separators and wraps, Enter chooses, Escape closes. */
START_TEST(keyboard_navigation)
{
	MenuTrack t;
	int chosen = -1;
	menu_track_open(&t, entries, &layout, -1, -1);
	ck_assert_int_eq(t.highlight, -1);
	menu_track_key(&t, KEY_DOWN, &chosen);
	ck_assert_int_eq(t.highlight, 0);
	menu_track_key(&t, KEY_DOWN, &chosen);
	menu_track_key(&t, KEY_DOWN, &chosen);
	ck_assert_int_eq(t.highlight, 3); /* past the separator */
	menu_track_key(&t, KEY_DOWN, &chosen);
	menu_track_key(&t, KEY_DOWN, &chosen);
	ck_assert_int_eq(t.highlight, 0); /* wrapped */
	menu_track_key(&t, KEY_UP, &chosen);
	ck_assert_int_eq(t.highlight, 4);
	ck_assert_int_eq(menu_track_key(&t, KEY_RETURN, &chosen), MENU_CHOSEN);
	ck_assert_int_eq(chosen, 4);
	menu_track_open(&t, entries, &layout, -1, -1);
	ck_assert_int_eq(menu_track_key(&t, KEY_RETURN, &chosen), MENU_STAYS);
	ck_assert_int_eq(menu_track_key(&t, KEY_ESCAPE, &chosen), MENU_CLOSED);
}
END_TEST

/* The drawn menu shows the highlight bar on the highlighted row only. */
START_TEST(draw_highlight)
{
	Canvas c;
	canvas_new(&c, layout.width, layout.height);
	menu_draw(&c, entries, &layout, 1);
	uint32_t bar = c.pixels[mid(1) * c.stride + 3];
	uint32_t plain = c.pixels[mid(0) * c.stride + 3];
	ck_assert_uint_ne(bar, plain);
	ck_assert_uint_eq(c.pixels[mid(3) * c.stride + 3], plain);
	canvas_free(&c);
}
END_TEST

/* A long menu: 40 items, every fifth a separator, in a menu at most 200 rows high. */
static MenuEntry long_entries[40];
static MenuLayout long_layout;

static void setup_long(void)
{
	static char labels[40][16];
	memset(long_entries, 0, sizeof long_entries);
	for (int i = 0; i < 40; i++) {
		snprintf(labels[i], sizeof labels[i], "Item %d", i);
		long_entries[i].label = i % 5 == 4 ? NULL : labels[i];
	}
	menu_layout(long_entries, 40, 200, &long_layout);
}

/* Entry i lies whole inside the rows the scrolled menu shows. */
static bool seen(const MenuLayout *l, int i)
{
	return l->top[i] - l->scroll >= l->view_top && l->bottom[i] - l->scroll <= l->view_bottom;
}

/* The drawn rows of entry i, scrolled, show the highlight bar. */
static bool drawn_highlighted(const MenuLayout *l, int i)
{
	Canvas c;
	canvas_new(&c, l->width, l->height);
	menu_draw(&c, long_entries, l, i);
	int y = (l->top[i] + l->bottom[i]) / 2 - l->scroll;
	bool hi = c.pixels[y * c.stride + 3] == THEME_MENU_HI_BG;
	canvas_free(&c);
	return hi;
}

/* Taller than its room, the menu scrolls: as high as allowed, with arrow rows at both ends. */
START_TEST(long_menu_scrolls)
{
	ck_assert(long_layout.scrolls);
	ck_assert_int_eq(long_layout.height, 200);
	ck_assert_int_gt(long_layout.view_top, 0);
	ck_assert_int_lt(long_layout.view_bottom, 200);
	ck_assert_int_gt(long_layout.max_scroll, 0);
	ck_assert_int_eq(long_layout.scroll, 0);
	/* Unlimited, or with room enough, it does not. */
	MenuLayout free_layout;
	menu_layout(long_entries, 40, 0, &free_layout);
	ck_assert(!free_layout.scrolls && free_layout.height > 200);
	menu_layout(long_entries, 40, free_layout.height, &free_layout);
	ck_assert(!free_layout.scrolls);
}
END_TEST

/* Presses key in the menu t tracks; the highlight after it. */
static int after_key(MenuTrack *t, unsigned key)
{
	int chosen;
	menu_track_key(t, key, &chosen);
	return t->highlight;
}

/* A tracker of the long menu, opened with the pointer outside it. */
static MenuTrack long_track(void)
{
	MenuTrack t;
	menu_track_open(&t, long_entries, &long_layout, -1, -1);
	return t;
}

/* Down walks every item in turn, each shown whole and drawn highlighted; then it wraps. */
START_TEST(long_menu_every_item_by_keyboard)
{
	MenuTrack t = long_track();
	int visits = 0;
	for (int k = 0; k < 32; k++) {
		int h = after_key(&t, KEY_DOWN);
		ck_assert_ptr_nonnull(long_entries[h].label);
		ck_assert_msg(seen(&long_layout, h) && drawn_highlighted(&long_layout, h),
		              "item %d not shown highlighted", h);
		visits++;
	}
	ck_assert(visits == 32 && t.highlight == 38);
	ck_assert_int_ge(long_layout.scroll, long_layout.max_scroll - THEME_MENU_SEPARATOR_H);
	ck_assert_int_eq(after_key(&t, KEY_DOWN), 0); /* wrapped to the top, and scrolled back */
	ck_assert_int_eq(long_layout.scroll, 0);
	ck_assert(after_key(&t, KEY_UP) == 38 && seen(&long_layout, 38));
	int chosen = -1;
	ck_assert_int_eq(menu_track_key(&t, KEY_RETURN, &chosen), MENU_CHOSEN);
	ck_assert_int_eq(chosen, 38);
}
END_TEST

/* Page Down and Page Up move a page and scroll; Home and End reach both ends. */
START_TEST(long_menu_pages_home_end)
{
	MenuTrack t = long_track();
	ck_assert(after_key(&t, KEY_END) == 38 && seen(&long_layout, 38));
	ck_assert(after_key(&t, KEY_HOME) == 0 && long_layout.scroll == 0);
	int last = 0;
	for (int k = 0; k < 20 && t.highlight != 38; k++) {
		int h = after_key(&t, KEY_PAGE_DOWN);
		ck_assert(h > last && seen(&long_layout, h));
		/* A page is less than the rows shown: the item left behind was on the same page. */
		ck_assert_int_le(long_layout.top[h] - long_layout.top[last],
		                 long_layout.view_bottom - long_layout.view_top);
		last = h;
	}
	ck_assert_int_eq(t.highlight, 38);
	ck_assert_int_eq(after_key(&t, KEY_PAGE_DOWN), 38); /* the end stops a page */
	int up = after_key(&t, KEY_PAGE_UP);
	ck_assert(up < 38 && seen(&long_layout, up));
}
END_TEST

/* The wheel and the arrow rows scroll; a hit then finds the scrolled item. */
START_TEST(long_menu_pointer_scrolls)
{
	MenuTrack t = long_track();
	int chosen = -1;
	menu_track_release(&t, -1, -1, &chosen);
	int y = long_layout.view_top + 2;
	ck_assert_int_eq(menu_hit(long_entries, &long_layout, 10, y), 0);
	menu_track_wheel(&t, 1, 10, y);
	ck_assert_int_gt(long_layout.scroll, 0);
	int under = menu_hit(long_entries, &long_layout, 10, y);
	ck_assert_int_gt(under, 0);
	ck_assert_int_eq(t.highlight, under);
	int before = long_layout.scroll;
	menu_track_motion(&t, 10, long_layout.height - 3); /* onto the bottom arrow */
	ck_assert_int_gt(long_layout.scroll, before);
	ck_assert_int_eq(t.highlight, -1);
	ck_assert_int_eq(menu_track_press(&t, 10, 2), MENU_STAYS); /* the top arrow: a page up */
	ck_assert_int_lt(long_layout.scroll, before);
	menu_track_wheel(&t, -1, 10, y);
	menu_track_wheel(&t, -1, 10, y);
	menu_track_wheel(&t, -1, 10, y);
	ck_assert_int_eq(long_layout.scroll, 0);
	/* Arrow rows choose nothing. */
	ck_assert_int_eq(menu_hit(long_entries, &long_layout, 10, 2), -1);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("menu");
	TCase *t = tcase_create("layout");
	tcase_add_checked_fixture(t, setup, NULL);
	tcase_add_test(t, layout_stacks);
	tcase_add_test(t, hit_testing);
	tcase_add_test(t, draw_highlight);
	suite_add_tcase(s, t);
	t = tcase_create("tracking");
	tcase_add_checked_fixture(t, setup, NULL);
	tcase_add_test(t, press_drag_release);
	tcase_add_test(t, click_then_click);
	tcase_add_test(t, outside_closes);
	tcase_add_test(t, keyboard_navigation);
	suite_add_tcase(s, t);
	t = tcase_create("scrolling");
	tcase_add_checked_fixture(t, setup_long, NULL);
	tcase_add_test(t, long_menu_scrolls);
	tcase_add_test(t, long_menu_every_item_by_keyboard);
	tcase_add_test(t, long_menu_pages_home_end);
	tcase_add_test(t, long_menu_pointer_scrolls);
	suite_add_tcase(s, t);
	return s;
}
