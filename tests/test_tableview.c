/*
 * The trace table in the window, every lab's tables (each line clipper,
 * the scan-line, span and seed fills, Koch, ...) at 640x480, 800x600 and
 * 1920x1080: T twice shows it over the whole canvas with the run's notes,
 * and every cell of every row and column is drawn whole, unhidden, at some
 * sideways scroll (Ctrl+Right) and some scroll down (the wheel), none left
 * without a way to reach it.  What is drawn is read from the text log
 * (textlog.h).
 */

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/textlog.h"
#include "labutil.h"
#include "testutil.h"
#include "ui/tablepanel.h"
#include "ui/zoom.h"

static const struct {
	const char *lab, *script;
	const char *typed, *then; /* typed into the prompt the script opened (then Return), then more */
} RUNS[] = {
	{"lines", "click 1 100 100\nclick 1 300 200\n", NULL, NULL},
	{"lines", "key d\nclick 1 300 100\nclick 1 100 200\n", NULL, NULL},
	{"circles", "click 1 300 200\nclick 1 340 200\n", NULL, NULL},
	{"clipping", "", NULL, NULL}, /* the demo: Sutherland-Hodgman's stages */
	/* A line typed in lab coordinates, crossing the window at every size. */
	{"clipping", "key 1\nkey l\nkey L\n", "-900 -700 800 650", ""},
	{"clipping", "key 2\nkey l\nkey L\n", "-900 -700 800 650", ""},
	{"clipping", "key 3\nkey l\nkey L\n", "-900 -700 800 650", ""},
	{"curves", "", NULL, NULL},       /* the demo: de Casteljau's levels */
	{"curves", "key k\n", NULL, NULL}, /* Koch's segments */
	{"primitives", "key v\n", NULL, NULL}, /* the pipeline view: its vertices and fragments */
	/* A small polygon of window pixels (the Fill lab's coordinates) at every size. */
	{"fill", "key Delete\nkey o\nkey t\n", "100 80 125 78 122 102 98 99",
	 "key a\nkey b\nkey 8\nclick 1 120 100\ntick 60000\n"},
	{"fill", "key Delete\nkey t\n", "100 80 170 70 160 140 90 125", "key s\nclick 1 120 100\n"},
	{"fill", "key Delete\nkey t\n", "100 80 170 70 160 140 90 125", "key f\nkey 4\nclick 1 120 100\n"},
	{"fill", "key Delete\nkey o\nkey t\n", "100 80 170 70 160 140 90 125", "key b\nkey 8\nclick 1 120 100\n"},
	{"transform", "key r\nkey 3\nkey 0\nkey Return\n", NULL, NULL},
};

static const int SIZES[][2] = {{640, 480}, {800, 600}, {1920, 1080}};

/* Appends to script the key lines that type text, then Return. */
static void type_keys(char *script, size_t cap, const char *text)
{
	size_t len = strlen(script);
	for (const char *c = text; *c; c++) {
		const char *name = *c == ' ' ? "space" : *c == '-' ? "minus" : NULL;
		len += (size_t)snprintf(script + len, cap - len, "key %s%.*s\n", name ? name : "",
		                        name ? 0 : 1, c);
	}
	snprintf(script + len, cap - len, "key Return\n");
}

/* Whether text, shortened with "...", is the start of whole (a line of it, when lines). */
static bool shortened_from(const char *text, const char *whole)
{
	size_t n = strlen(text);
	if (n < 3 || strcmp(text + n - 3, "..."))
		return false;
	for (const char *line = whole; line && *line; line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL)
		if (!strncmp(line, text, n - 3))
			return true;
	return false;
}

/* Appends text to out (of cap bytes) without its spaces: a wrapped cell's lines, joined, are the cell. */
static void squeeze_onto(char *out, size_t cap, const char *text)
{
	size_t n = strlen(out);
	for (; *text && n + 1 < cap; text++)
		if (*text != ' ')
			out[n++] = *text;
	out[n] = 0;
}

/* Whether box a and box b share a pixel. */
static bool overlap(Rect a, Rect b)
{
	return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

/* A header-line marker: "<N" (columns off to the left) or "+N more" (to the right). */
static bool marker(const char *text)
{
	return (text[0] == '<' && text[1] >= '0' && text[1] <= '9') ||
	       (text[0] == '+' && strstr(text, " more"));
}

/*
 * What parts two cells in the text read off: a column's text starts at
 * another x.  A line under another at its x (LINE_GAP) is a wrapped cell's
 * next line or, when one column is shown, the next row's cell.
 */
#define CELL_GAP "\x1f"
#define LINE_GAP "\x1e"

/*
 * The length of row (cells parted by CELL_GAP) read off at the start of
 * drawn, and the gap after it, or -1: its cells' lines may be parted by
 * LINE_GAP, and the row ends the text or a gap follows it.
 */
static long row_read(const char *drawn, const char *row)
{
	const char *d = drawn;
	for (; *row; row++, d++) {
		if (*d == LINE_GAP[0] && *row != CELL_GAP[0])
			d++; /* the cell's next line */
		if (*d != *row)
			return -1;
	}
	if (*d && *d != CELL_GAP[0] && *d != LINE_GAP[0])
		return -1;
	return (long)(d - drawn) + (*d != 0);
}

/* Row k's cells in columns first .. first + n - 1, spaces left out, CELL_GAP between, into out. */
static void row_squeezed(Trace *t, int64_t k, size_t first, size_t n, char *out, size_t cap)
{
	TraceCell cells[TRACE_MAX_COLS];
	out[0] = 0;
	ck_assert(trace_row(t, k, cells));
	for (size_t j = first; j < first + n; j++) {
		if (j > first)
			squeeze_onto(out, cap, CELL_GAP);
		squeeze_onto(out, cap, cells[j].text);
	}
}

enum {
	ROWS_TEXT = 1 << 16,
	SCREEN_ROWS = 128, /* more rows than the tallest window shows */
};

/* The last of t's rows read off drawn in the shown columns from col, row k first; k - 1 if none. */
static int64_t rows_read(Trace *t, int64_t k, size_t col, size_t shown, const char *drawn)
{
	static char row[ROWS_TEXT];
	size_t at = 0;
	for (; k < trace_rows(t); k++) {
		row_squeezed(t, k, col, shown, row, sizeof row);
		long len = row_read(drawn + at, row);
		if (len < 0)
			break;
		at += (size_t)len;
	}
	return k - 1;
}

/*
 * What one drawing of the full table showed: its headers drawn whole, the
 * notes, and, in seen (nrows x ncols), each cell of the rows drawn in the
 * columns shown, first of them col.  It asserts what every drawing must
 * be: no text cut at the table's edge, none overlapping other text, only
 * the title, a note or a header ever shortened ("...", a cell too wide
 * wraps), and the rows below the header, read in the order drawn, the
 * table's own rows from some row on, each whole in each column shown.
 * Returns the last row drawn, and the first in *top.
 */
static int64_t table_drawn(App *a, Canvas *c, Trace *t, size_t col, bool *heads, bool *notes,
                           bool *seen, int64_t *top)
{
	int w = c->width, h = c->height;
	TextLog log = {0};
	textlog_start(&log, c);
	app_draw(a, c);
	/* The table's backdrop (its foot is the canvas's, above the status line): text drawn before it is under it. */
	Rect full = table_full(w, h);
	size_t from = log.n;
	for (size_t i = 0; i < log.n && from == log.n; i++)
		if (log.boxes[i].kind == TEXT_PANEL && log.boxes[i].box.x0 == full.x0 &&
		    log.boxes[i].box.y0 == full.y0 && log.boxes[i].box.x1 == full.x1) {
			from = i + 1;
			full = log.boxes[i].box;
		}
	ck_assert_msg(from < log.n, "%s at %dx%d: no full-window table drawn", t->title, w, h);
	size_t ncols = trace_cols(t), shown = 0;
	int header_y = INT_MIN, last_x = INT_MIN;
	static char drawn[ROWS_TEXT];
	drawn[0] = 0;
	for (size_t i = from; i < log.n; i++) {
		const TextBox *b = &log.boxes[i];
		if (b->kind != TEXT_INK || !overlap(b->box, full))
			continue;
		ck_assert_msg(!b->clipped, "%s at %dx%d: '%s' cut at the table's edge", t->title, w, h, b->text);
		for (size_t k = from; k < i; k++)
			ck_assert_msg(log.boxes[k].kind != TEXT_INK || !overlap(log.boxes[k].box, b->box),
			              "%s at %dx%d: '%s' drawn over '%s'", t->title, w, h, b->text,
			              log.boxes[k].text);
		size_t n = strlen(b->text);
		if (n >= 3 && !strcmp(b->text + n - 3, "...")) {
			bool allowed = false;
			for (const Trace *u = t; u && !allowed; u = u->next) { /* the tables after it too */
				allowed = shortened_from(b->text, u->title) || shortened_from(b->text, u->notes);
				for (size_t j = 0; j < trace_cols(u) && !allowed; j++)
					allowed = shortened_from(b->text, trace_header(u, j));
			}
			ck_assert_msg(allowed, "%s at %dx%d: a cell is cut: '%s'", t->title, w, h, b->text);
		}
		for (size_t j = 0; j < ncols; j++)
			if (!strcmp(b->text, trace_header(t, j)))
				heads[j] = true;
		/* The notes' first line, shortened or not, is above the header. */
		if (strcspn(t->notes, "\n") > 8 && !strncmp(b->text, t->notes, 8))
			*notes = true;
		/* The header line: the first column shown's name, whole or shortened, then the rest. */
		if (header_y == INT_MIN && (!strcmp(b->text, trace_header(t, col)) ||
		                            shortened_from(b->text, trace_header(t, col)))) {
			header_y = b->y;
			shown = 1;
		} else if (header_y != INT_MIN && b->y == header_y) {
			shown += !marker(b->text);
		} else if (header_y != INT_MIN && b->y > header_y) {
			if (drawn[0])
				squeeze_onto(drawn, sizeof drawn, b->x != last_x ? CELL_GAP : LINE_GAP);
			squeeze_onto(drawn, sizeof drawn, b->text);
			last_x = b->x;
		}
	}
	ck_assert_msg(header_y != INT_MIN, "%s at %dx%d: column '%s' has no header", t->title, w, h,
	              trace_header(t, col));
	/*
	 * The rows from the one drawn first, read off in order (another table's
	 * text may follow).  The first is *top, the row scrolled to, or up to a
	 * screenful above it when the table's end keeps the view from going so
	 * far down: the one from which most rows are read (rows alike in the
	 * columns shown make a later start read a few).
	 */
	int64_t best = -1, last = -1;
	for (int64_t k = *top; k >= 0 && k > *top - SCREEN_ROWS; k--) {
		int64_t end = rows_read(t, k, col, shown, drawn);
		if (end > last) {
			best = k;
			last = end;
		}
	}
	ck_assert_msg(best >= 0 && last >= best, "%s at %dx%d, column %zu on: row %lld is not drawn whole: '%.80s'",
	              t->title, w, h, col, (long long)*top, drawn);
	*top = best;
	for (int64_t k = best; k <= last; k++)
		for (size_t j = col; j < col + shown; j++)
			seen[k * (int64_t)ncols + (int64_t)j] = true;
	textlog_free(&log);
	return last;
}

/* A press of button on the full table (the wheel: 4 up, 5 down). */
static void wheel(App *a, int w, int h, unsigned button, int64_t times)
{
	Rect full = table_full(w, h);
	for (int64_t i = 0; i < times; i++)
		app_event(a, &(Event){.type = EV_PRESS, .button = button, .x = (full.x0 + full.x1) / 2,
		                      .y = (full.y0 + full.y1) / 2});
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * Every cell of every lab's table can be brought on screen whole at every
 * size: from each column on (Ctrl+Right), the wheel scrolls the rows from
 * the first to the last, and each row is read in every column shown.
 */
START_TEST(every_cell_reachable)
{
	for (size_t r = 0; r < sizeof RUNS / sizeof RUNS[0]; r++)
		for (size_t z = 0; z < 3; z++) {
			int w = SIZES[z][0], h = SIZES[z][1];
			char script[4096];
			snprintf(script, sizeof script, "%s", RUNS[r].script);
			if (RUNS[r].typed)
				type_keys(script, sizeof script, RUNS[r].typed);
			snprintf(script + strlen(script), sizeof script - strlen(script), "%skey T\nkey T\n",
			         RUNS[r].then ? RUNS[r].then : "");
			App *a = app_new(w, h);
			ck_assert(app_open(a, lab_find(RUNS[r].lab)));
			lab_replay(a, script);
			Trace *t = app_trace(a);
			ck_assert_msg(t != NULL, "%s: no run to trace", RUNS[r].lab);
			size_t n = trace_cols(t);
			int64_t rows = trace_rows(t);
			ck_assert_msg(rows > 0, "%s: an empty table", t->title);
			bool heads[TRACE_MAX_COLS] = {false}, notes = false;
			bool *seen = calloc((size_t)rows * n, 1);
			Canvas c;
			ck_assert(seen && canvas_new(&c, w, h));
			for (size_t col = 0; col < n; col++) {
				/* From a column all of whose cells were read, the columns after it are swept later. */
				bool read = true;
				for (int64_t k = 0; k < rows && read; k++)
					read = seen[k * (int64_t)n + (int64_t)col];
				if (read && col + 1 < n) {
					app_event(a, &(Event){.type = EV_KEY, .key = KEY_RIGHT, .mods = MOD_CTRL});
					continue;
				}
				wheel(a, w, h, 4, rows / 3 + 1); /* back to the first row */
				int64_t top = 0, last = -1;
				while (last < rows - 1) {
					int64_t was = last;
					last = table_drawn(a, &c, t, col, heads, &notes, seen, &top);
					ck_assert_msg(last > was, "%s at %dx%d: the wheel does not reach row %lld",
					              t->title, w, h, (long long)was + 1);
					/* Three rows a notch: down to about the last row drawn. */
					int64_t notches = (last - top) / 3 > 1 ? (last - top) / 3 : 1;
					wheel(a, w, h, 5, notches);
					top = top + 3 * notches < rows - 1 ? top + 3 * notches : rows - 1;
				}
				app_event(a, &(Event){.type = EV_KEY, .key = KEY_RIGHT, .mods = MOD_CTRL});
			}
			for (size_t j = 0; j < n; j++)
				ck_assert_msg(heads[j], "%s at %dx%d: column '%s' never drawn whole", t->title, w,
				              h, trace_header(t, j));
			for (int64_t k = 0; k < rows; k++)
				for (size_t j = 0; j < n; j++)
					ck_assert_msg(seen[k * (int64_t)n + (int64_t)j],
					              "%s at %dx%d: row %lld's '%s' never drawn whole", t->title, w, h,
					              (long long)k, trace_header(t, j));
			ck_assert_msg(notes || !t->notes[0], "%s at %dx%d: the notes are not shown", t->title,
			              w, h);
			free(seen);
			canvas_free(&c);
			app_free(a);
		}
}
END_TEST

/* T cycles: the panel, the whole canvas, hidden; the panel leaves the right half to the picture. */
START_TEST(t_cycles_the_views)
{
	App *a = app_new(800, 600);
	ck_assert(app_open(a, lab_find("lines")));
	lab_replay(a, "click 1 100 100\nclick 1 300 200\n");
	Canvas none, panel, full, again;
	ck_assert(canvas_new(&none, 800, 600) && canvas_new(&panel, 800, 600) &&
	          canvas_new(&full, 800, 600) && canvas_new(&again, 800, 600));
	app_draw(a, &none);
	lab_replay(a, "key T\n");
	app_draw(a, &panel);
	lab_replay(a, "key T\n");
	app_draw(a, &full);
	lab_replay(a, "key T\n");
	app_draw(a, &again);
	int y = 300;
	/* The panel covers the left half only; the full table covers the right half too. */
	ck_assert(memcmp(none.pixels + y * 800 + 600, panel.pixels + y * 800 + 600, 100 * 4) == 0);
	ck_assert(memcmp(none.pixels + y * 800 + 600, full.pixels + y * 800 + 600, 100 * 4) != 0);
	ck_assert(memcmp(none.pixels, again.pixels, (size_t)800 * 560 * 4) == 0);
	canvas_free(&none);
	canvas_free(&panel);
	canvas_free(&full);
	canvas_free(&again);
	app_free(a);
}
END_TEST

/* The status line's text after replaying script on a. */
static void status_after(App *a, const char *script, char *buf, size_t len)
{
	lab_replay(a, script);
	app_status(a, buf, len);
}

/*
 * A click on the magnifier centres it on the picture's pixel under the
 * click and says which: clicking the panel's middle then names the same
 * pixel, and the magnified picture moved.
 */
START_TEST(a_click_on_the_magnifier_centres_it)
{
	App *a = app_new(800, 600);
	ck_assert(app_open(a, lab_find("lines")));
	lab_replay(a, "click 1 100 100\nclick 1 300 200\nkey z\n");
	Canvas before, after;
	ck_assert(canvas_new(&before, 800, 600) && canvas_new(&after, 800, 600));
	app_draw(a, &before);
	char status[512];
	status_after(a, "click 1 500 100\n", status, sizeof status);
	const char *m = strstr(status, "magnifier centred on pixel (");
	int px, py, qx, qy;
	ck_assert_msg(m && sscanf(m, "magnifier centred on pixel (%d, %d)", &px, &py) == 2, "%s", status);
	app_draw(a, &after);
	Rect zr = zoom_panel(800, 600);
	bool moved = false;
	for (int y = zr.y0; y < zr.y1 && !moved; y++)
		moved = memcmp(before.pixels + y * 800 + zr.x0, after.pixels + y * 800 + zr.x0,
		               (size_t)(zr.x1 - zr.x0) * 4) != 0;
	ck_assert_msg(moved, "the magnifier shows the same after the click");
	char middle[64];
	snprintf(middle, sizeof middle, "click 1 %d %d\n", (zr.x0 + zr.x1) / 2, (zr.y0 + zr.y1) / 2);
	status_after(a, middle, status, sizeof status);
	m = strstr(status, "magnifier centred on pixel (");
	ck_assert_msg(m && sscanf(m, "magnifier centred on pixel (%d, %d)", &qx, &qy) == 2, "%s", status);
	ck_assert_msg(qx == px && qy == py, "clicked (%d, %d), now (%d, %d) in the middle", px, py, qx, qy);
	canvas_free(&before);
	canvas_free(&after);
	app_free(a);
}
END_TEST

/* A click on the table's title says why no step is shown; one on a row shows its step. */
START_TEST(a_click_on_the_table_acts_or_says_why_not)
{
	App *a = app_new(800, 600);
	ck_assert(app_open(a, lab_find("lines")));
	char status[512];
	status_after(a, "key T\nclick 1 100 46\n", status, sizeof status);
	ck_assert_msg(strstr(status, "no run to trace yet"), "%s", status);
	Rect r = table_panel(800, 600);
	char script[128];
	/* T twice more hides it, for the clicks that draw a line; a fourth T shows the panel again. */
	snprintf(script, sizeof script,
	         "key T\nkey T\nclick 1 100 100\nclick 1 300 200\nkey T\nclick 1 100 %d\n", r.y0 + 6);
	status_after(a, script, status, sizeof status);
	ck_assert_msg(strstr(status, "no step here"), "%s", status);
	/* The first row is under the title and the header. */
	snprintf(script, sizeof script, "click 1 100 %d\n", r.y0 + 4 + 2 * 11 + 5);
	status_after(a, script, status, sizeof status);
	ck_assert_msg(strstr(status, "step 1 of") && !strstr(status, "no step here"), "%s", status);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("tableview");
	TCase *tc = tcase_create("tableview");
	tcase_add_test(tc, every_cell_reachable);
	tcase_add_test(tc, t_cycles_the_views);
	tcase_add_test(tc, a_click_on_the_magnifier_centres_it);
	tcase_add_test(tc, a_click_on_the_table_acts_or_says_why_not);
	suite_add_tcase(s, tc);
	return s;
}
