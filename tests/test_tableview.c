/*
 * The trace table in the window, every lab's run at 640x480, 800x600 and
 * 1920x1080: T twice shows it over the whole canvas with the run's notes,
 * and every column's header is drawn whole at some sideways scroll
 * (Ctrl+Right), none left without a way to reach it.  What is drawn is
 * read from the text log (textlog.h).
 */

#include <stdlib.h>
#include <string.h>

#include "cglab/textlog.h"
#include "labutil.h"
#include "testutil.h"
#include "ui/tablepanel.h"
#include "ui/zoom.h"

static const struct {
	const char *lab, *script;
} RUNS[] = {
	{"lines", "click 1 100 100\nclick 1 300 200\n"},
	{"lines", "key d\nclick 1 300 100\nclick 1 100 200\n"},
	{"circles", "click 1 300 200\nclick 1 340 200\n"},
	{"clipping", ""},   /* the demo: Sutherland-Hodgman's stages */
	{"curves", ""},     /* the demo: de Casteljau's levels */
	{"primitives", "key v\n"}, /* the pipeline view: its vertices and fragments */
	{"fill", "key H\nkey o\nkey a\nkey b\nkey 8\nclick 1 400 110\ntick 60000\n"},
	{"transform", "key r\nkey 3\nkey 0\nkey Return\n"},
};

static const int SIZES[][2] = {{640, 480}, {800, 600}, {1920, 1080}};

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

/*
 * Draws a's window with a text log; seen[j] set for each of t's headers
 * drawn whole.  No text is cut at the table's edge, and only the title, a
 * note or a header is ever shortened ("..."): a cell too wide wraps.
 */
static void headers_drawn(App *a, const Trace *t, int w, int h, bool *seen, bool *notes)
{
	Canvas c;
	ck_assert(canvas_new(&c, w, h));
	TextLog log = {0};
	textlog_start(&log, &c);
	app_draw(a, &c);
	for (size_t i = 0; i < log.n; i++) {
		const TextBox *b = &log.boxes[i];
		if (b->kind != TEXT_INK)
			continue;
		size_t n = strlen(b->text);
		Rect full = table_full(w, h);
		bool in_table = b->box.x0 >= full.x0 && b->box.x1 <= full.x1 && b->box.y0 >= full.y0 &&
		                b->box.y1 <= full.y1;
		if (in_table && n >= 3 && !strcmp(b->text + n - 3, "...")) {
			bool allowed = false;
			for (const Trace *u = t; u && !allowed; u = u->next) { /* the tables after it too */
				allowed = shortened_from(b->text, u->title) || shortened_from(b->text, u->notes);
				for (size_t j = 0; j < trace_cols(u) && !allowed; j++)
					allowed = shortened_from(b->text, trace_header(u, j));
			}
			ck_assert_msg(allowed, "%s at %dx%d: a cell is cut: '%s'", t->title, w, h, b->text);
		}
		for (size_t j = 0; j < trace_cols(t); j++)
			if (!strcmp(b->text, trace_header(t, j)) && !b->clipped)
				seen[j] = true;
		/* The notes' first line, shortened or not, is above the header. */
		size_t first = strcspn(t->notes, "\n");
		if (first > 8 && !strncmp(b->text, t->notes, 8))
			*notes = true;
	}
	textlog_free(&log);
	canvas_free(&c);
}

/* Every column of every lab's table can be brought on screen at every size. */
START_TEST(every_column_reachable)
{
	for (size_t r = 0; r < sizeof RUNS / sizeof RUNS[0]; r++)
		for (size_t z = 0; z < 3; z++) {
			int w = SIZES[z][0], h = SIZES[z][1];
			char script[512];
			snprintf(script, sizeof script, "%skey T\nkey T\n", RUNS[r].script);
			App *a = app_new(w, h);
			ck_assert(app_open(a, lab_find(RUNS[r].lab)));
			lab_replay(a, script);
			Trace *t = app_trace(a);
			ck_assert_msg(t != NULL, "%s: no run to trace", RUNS[r].lab);
			bool seen[TRACE_MAX_COLS] = {false}, notes = false;
			size_t n = trace_cols(t);
			for (size_t k = 0; k < n; k++) {
				headers_drawn(a, t, w, h, seen, &notes);
				app_event(a, &(Event){.type = EV_KEY, .key = KEY_RIGHT, .mods = MOD_CTRL});
			}
			for (size_t j = 0; j < n; j++)
				ck_assert_msg(seen[j], "%s at %dx%d: column '%s' never drawn whole", RUNS[r].lab,
				              w, h, trace_header(t, j));
			ck_assert_msg(notes || !t->notes[0], "%s at %dx%d: the notes are not shown",
			              RUNS[r].lab, w, h);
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
	tcase_add_test(tc, every_column_reachable);
	tcase_add_test(tc, t_cycles_the_views);
	tcase_add_test(tc, a_click_on_the_magnifier_centres_it);
	tcase_add_test(tc, a_click_on_the_table_acts_or_says_why_not);
	suite_add_tcase(s, tc);
	return s;
}
