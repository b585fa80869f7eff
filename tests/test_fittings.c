/*
 * The fittings the labs share: choice tables (and the man page's key lists
 * made from them), polygon entry, canvas_copy, and the lists that grow
 * instead of dropping what does not fit.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "app/labkeys_doc.h"
#include "ui/choice.h"
#include "ui/keys.h"
#include "ui/polyedit.h"
#include "ui/theme.h"
#include "labutil.h"

typedef struct {
	int tool;
	bool flag, lit;
	int runs, last_value;
} Toy;

static void toy_run(void *self, int value)
{
	Toy *t = self;
	t->runs++;
	t->last_value = value;
}

static const Choice toy_menu[] = {
	{"Pen", 'p', 0, RADIO(Toy, tool, 3)},
	{"Brush", 'b', 0, RADIO_THEN(Toy, tool, 7, toy_run)},
	SEPARATOR,
	{"Flag", 'f', 0, TOGGLE(Toy, flag)},
	{"Go", 'g', MOD_CTRL, ACTION(toy_run, 42)},
	{"Lit", 'l', 0, ACTION_LIT(toy_run, 5, Toy, lit)},
};
enum { TOY_N = sizeof toy_menu / sizeof toy_menu[0] };

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A radio row stores its value and is checked while the field holds it; toggles flip. */
START_TEST(choice_rows_apply_and_check)
{
	Toy t = {0};
	choice_apply(&toy_menu[0], &t);
	ck_assert_int_eq(t.tool, 3);
	ck_assert(choice_checked(&toy_menu[0], &t));
	ck_assert(!choice_checked(&toy_menu[1], &t));
	choice_apply(&toy_menu[1], &t);
	ck_assert_int_eq(t.tool, 7);
	ck_assert_int_eq(t.runs, 1); /* the _THEN function ran after the change */
	ck_assert_int_eq(t.last_value, 7);
	ck_assert(!choice_checked(&toy_menu[0], &t));
	ck_assert(!choice_checked(&toy_menu[2], &t)); /* a separator is never checked */
	choice_apply(&toy_menu[3], &t);
	ck_assert(t.flag && choice_checked(&toy_menu[3], &t));
	choice_apply(&toy_menu[3], &t);
	ck_assert(!t.flag && !choice_checked(&toy_menu[3], &t));
	choice_apply(&toy_menu[4], &t);
	ck_assert_int_eq(t.last_value, 42);
	ck_assert(!choice_checked(&toy_menu[4], &t));
	ck_assert(!choice_checked(&toy_menu[5], &t));
	t.lit = true;
	ck_assert(choice_checked(&toy_menu[5], &t));
}
END_TEST

/* Keys match with their Ctrl and Alt state; Shift is in the key itself. */
START_TEST(choice_keys)
{
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'b', 0), 1);
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'b', MOD_SHIFT), 1);
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'b', MOD_CTRL), -1);
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'g', 0), -1);
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'g', MOD_CTRL), 4);
	ck_assert_int_eq(choice_for_key(toy_menu, TOY_N, 'B', 0), -1);
}
END_TEST

/* The line of text that p starts within, for a message: "N: TEXT". */
static void line_at(const char *text, const char *p, char *buf, size_t len)
{
	int n = 1;
	const char *start = text;
	for (const char *q = text; q < p; q++)
		if (*q == '\n') {
			n++;
			start = q + 1;
		}
	snprintf(buf, len, "%d: %.*s", n, (int)strcspn(start, "\n"), start);
}

/*
 * The man page, the reference, lists each lab's keys as the lab's choice
 * table makes them (app/labkeys_doc.h): cglab.1.in is what man_lab_keys,
 * which `make update-man` runs, makes of it.  The message names the first
 * line that differs.
 */
START_TEST(man_key_lists_are_the_choice_tables)
{
	char *man = test_read_source("cglab.1.in");
	ck_assert_msg(man != NULL, "cglab.1.in not found (top_srcdir)");
	char err[256];
	char *want = man_lab_keys(man, err, sizeof err);
	ck_assert_msg(want != NULL, "cglab.1.in: %s", err);
	size_t at = 0;
	while (man[at] && man[at] == want[at])
		at++;
	char is[256], should[256];
	line_at(man, man + at, is, sizeof is);
	line_at(want, want + at, should, sizeof should);
	ck_assert_msg(!man[at] && !want[at],
	              "cglab.1.in's lab key lists are not the choice tables (make update-man):\n"
	              "line %s\nshould read\nline %s", is, should);
	free(want);
	free(man);
}
END_TEST

/* replace_once returns text with its first from replaced by to (from must be there). */
static char *replace_once(const char *text, const char *from, const char *to)
{
	const char *at = strstr(text, from);
	ck_assert_msg(at, "'%s' not found", from);
	size_t head = (size_t)(at - text);
	char *out = malloc(strlen(text) - strlen(from) + strlen(to) + 1);
	ck_assert_ptr_nonnull(out);
	memcpy(out, text, head);
	strcpy(out + head, to);
	strcat(out, at + strlen(from));
	return out;
}

/*
 * man_lab_keys writes a lab's list anew: a key changed, a row dropped or
 * one too many in the page all come back as the table has them, the text
 * around them kept; a page without a lab's section is refused.
 */
START_TEST(man_lab_keys_rewrites_the_lists)
{
	char *man = test_read_source("cglab.1.in");
	ck_assert_msg(man != NULL, "cglab.1.in not found (top_srcdir)");
	static const struct {
		const char *from, *to;
	} edits[] = {
		{".TP 14\n.B d\nDDA\n", ".TP 14\n.B x\nDDA\n"},
		{".TP 14\n.B d\nDDA\n", ""},
		{".TP 14\n.B d\nDDA\n", ".TP 14\n.B d\nDDA\n.TP 14\n.B y\nYet another\n"},
		{"\n.SS 8. Animation", "\n.SS 8. Old title"},
	};
	char err[256];
	char *fresh = man_lab_keys(man, err, sizeof err); /* the page as the tables make it */
	ck_assert_msg(fresh != NULL, "cglab.1.in: %s", err);
	for (size_t i = 0; i < sizeof edits / sizeof edits[0]; i++) {
		char *edited = replace_once(fresh, edits[i].from, edits[i].to);
		char *out = man_lab_keys(edited, err, sizeof err);
		ck_assert_msg(out != NULL, "edit %zu: %s", i, err);
		ck_assert_msg(strcmp(out, fresh) == 0, "edit %zu not undone", i);
		free(out);
		free(edited);
	}
	char *none = replace_once(fresh, "\n.SS 3. ", "\n.SS x3. ");
	ck_assert(man_lab_keys(none, err, sizeof err) == NULL);
	ck_assert_str_eq(err, "LABS has 0 sections of lab 3 (circles), not 1");
	free(none);
	free(fresh);
	free(man);
}
END_TEST

/* The closing rule: within POLYEDIT_NEAR of the first or last vertex, once there are three. */
START_TEST(polyedit_closing_rule)
{
	PolyEdit e = {0};
	ck_assert_int_eq(polyedit_click(&e, (Point){100, 100}), POLYEDIT_ADDED);
	ck_assert_int_eq(polyedit_click(&e, (Point){101, 101}), POLYEDIT_ADDED); /* only two: no close */
	ck_assert_int_eq(polyedit_click(&e, (Point){200, 300}), POLYEDIT_ADDED);
	ck_assert(polyedit_closable(&e));
	ck_assert_int_eq(polyedit_click(&e, (Point){100 + POLYEDIT_NEAR + 1, 100}), POLYEDIT_ADDED);
	ck_assert_int_eq(polyedit_click(&e, (Point){100 - POLYEDIT_NEAR, 100 + POLYEDIT_NEAR}),
	                 POLYEDIT_CLOSE); /* the corner of the square about the first vertex */
	ck_assert_int_eq(polyedit_click(&e, (Point){105 + POLYEDIT_NEAR, 100 - POLYEDIT_NEAR}),
	                 POLYEDIT_CLOSE); /* the same about the last: a double click */
	ck_assert_uint_eq(e.n, 4);
	ck_assert(polyedit_undo(&e));
	ck_assert_uint_eq(e.n, 3);
	size_t n;
	Point *v = polyedit_take(&e, &n);
	ck_assert_uint_eq(n, 3);
	ck_assert_int_eq(v[2].x, 200);
	ck_assert_uint_eq(e.n, 0);
	ck_assert(!polyedit_undo(&e));
	free(v);
	/* Coordinates far apart do not overflow the distance. */
	polyedit_click(&e, (Point){-2000000000, 0});
	polyedit_click(&e, (Point){0, 0});
	polyedit_click(&e, (Point){5, 5000});
	ck_assert_int_eq(polyedit_click(&e, (Point){2000000000, 0}), POLYEDIT_ADDED);
	polyedit_free(&e);
}
END_TEST

/* canvas_copy copies a rectangle between canvases of different strides, clipped to both. */
START_TEST(canvas_copy_strides_and_clips)
{
	enum { W = 7, H = 5, STRIDE = 11 };
	uint32_t src_px[H * STRIDE], dst_px[H * 9];
	for (int i = 0; i < H * STRIDE; i++)
		src_px[i] = (uint32_t)(i % STRIDE < W ? 1000 + i : 0xdead);
	for (int i = 0; i < H * 9; i++)
		dst_px[i] = 7;
	Canvas src, dst;
	canvas_wrap(&src, src_px, W, H, STRIDE);
	canvas_wrap(&dst, dst_px, 9, H, 9);
	canvas_set_clip(&dst, (Rect){1, 1, 9, H});
	canvas_copy(&dst, &src, (Rect){-3, -3, 100, 100});
	for (int y = 0; y < H; y++)
		for (int x = 0; x < 9; x++) {
			uint32_t want = x >= 1 && y >= 1 && x < W ? (uint32_t)(1000 + y * STRIDE + x) : 7;
			ck_assert_msg(dst_px[y * 9 + x] == want, "(%d, %d) is %u, expected %u", x, y,
			              dst_px[y * 9 + x], want);
		}
}
END_TEST

/* Appends "click 1 X Y" for vertex k of an n-pointed star of radii r and r/2 about (cx, cy). */
static size_t star_clicks(char *buf, size_t cap, int n, int cx, int cy, int r, Point *out)
{
	size_t len = 0;
	for (int k = 0; k < n; k++) {
		double a = 2 * 3.14159265358979 * k / n, rr = k % 2 ? r / 2.0 : r;
		Point p = {cx + (int)lround(rr * cos(a)), cy - (int)lround(rr * sin(a))};
		out[k] = p;
		len += (size_t)snprintf(buf + len, cap - len, "click 1 %d %d\n", p.x, p.y);
	}
	return len;
}

/*
 * A 300-vertex star is kept whole (it used to close at vertex 256): the
 * scan-line fill of it equals poly_fill of all 300 vertices, outlines drawn
 * after.
 */
START_TEST(fill_takes_a_300_vertex_star)
{
	enum { N = 300 };
	static char script[N * 24 + 256];
	Point v[N];
	size_t len = (size_t)snprintf(script, sizeof script, "key Delete\n");
	len += star_clicks(script + len, sizeof script - len, N, 320, 250, 180, v);
	snprintf(script + len, sizeof script - len, "key Return\nkey s\nclick 1 320 250\nmotion 0 470\n");
	Canvas c, want;
	App *a = lab_run("fill", script, &c);
	ck_assert(canvas_new(&want, LAB_W, LAB_H));
	canvas_clear(&want, THEME_BG);
	poly_fill(&want, v, N, POLY_EVEN_ODD, theme_fill_colours[0]);
	for (int k = 0; k < N; k++)
		line_draw(&want, v[k].x, v[k].y, v[(k + 1) % N].x, v[(k + 1) % N].y, THEME_TEXT);
	Rect box = {120, 60, 520, 440};
	long differ = 0;
	for (int y = box.y0; y < box.y1; y++)
		for (int x = box.x0; x < box.x1; x++)
			differ += c.pixels[y * c.stride + x] != want.pixels[y * want.stride + x];
	ck_assert_msg(differ == 0, "%ld pixels differ from the 300-vertex star", differ);
	canvas_free(&c);
	canvas_free(&want);
	app_free(a);
}
END_TEST

/* The primitives lab keeps 5000 clicked vertices (it used to stop at 4096). */
START_TEST(primitives_keeps_5000_vertices)
{
	enum { N = 5000 };
	static char script[N * 24 + 64];
	size_t len = (size_t)snprintf(script, sizeof script, "key g\n");
	for (int k = 0; k < N; k++)
		len += (size_t)snprintf(script + len, sizeof script - len, "click 1 %d %d\n", 20 + k % 600,
		                        40 + k / 600 * 40);
	Canvas c;
	App *a = lab_run("primitives", script, &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "| 5000 vertices |") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The curves lab's 256 control points are a limit on purpose: the 257th
 * click is refused, in the status line and, replayed, as an error naming
 * the script's line.
 */
START_TEST(curves_refuses_the_257th_point)
{
	enum { N = 257 };
	static char script[N * 24 + 64];
	size_t len = (size_t)snprintf(script, sizeof script, "key b\n");
	for (int k = 0; k < N; k++)
		len += (size_t)snprintf(script + len, sizeof script - len, "click 1 %d %d\n",
		                        20 + k % 40 * 15, 60 + k / 40 * 50);
	App *a = app_new(LAB_W, LAB_H);
	ck_assert(app_open(a, lab_find("curves")));
	Script s;
	char err[256];
	ck_assert(script_parse(script, &s, err, sizeof err));
	ck_assert(!replay_script(a, &s, err, sizeof err));
	ck_assert_str_eq(err, "258: at most 256 control points");
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "at most 256 control points") != NULL, "%s", st);
	script_free(&s);
	app_free(a);
}
END_TEST

/* Two frames are the same, pixel for pixel; on a difference, says where first. */
static void assert_same_frame(const Canvas *a, const Canvas *b, const char *what)
{
	ck_assert_int_eq(a->width, b->width);
	ck_assert_int_eq(a->height, b->height);
	for (int y = 0; y < a->height; y++)
		if (memcmp(a->pixels + y * a->stride, b->pixels + y * b->stride,
		           (size_t)a->width * sizeof *a->pixels) != 0)
			for (int x = 0; x < a->width; x++)
				ck_assert_msg(a->pixels[y * a->stride + x] == b->pixels[y * b->stride + x],
				              "%s: first difference at (%d, %d): %06x, expected %06x", what, x,
				              y, a->pixels[y * a->stride + x], b->pixels[y * b->stride + x]);
}

/*
 * Leaving a lab keeps its work: after F5 (another lab), Home, F3 (itself)
 * and a resize while away, the Lines lab shows its line as it was; Delete
 * still clears.
 */
START_TEST(labs_keep_their_work)
{
	Canvas a, b, c, d;
	const char *work = "click 1 100 100\nclick 1 300 200\n";
	char away[256], here[256], cleared[256];
	snprintf(away, sizeof away, "%skey F5\nkey Home\nkey F3\nkey F3\nresize 500 400\n"
	         "key F4\nresize 640 480\nkey F3\nmotion 5 5\n", work);
	snprintf(here, sizeof here, "%smotion 5 5\n", work);
	snprintf(cleared, sizeof cleared, "%skey F5\nkey F3\nkey Delete\nmotion 5 5\n", work);
	App *x = lab_run("lines", away, &a), *y = lab_run("lines", here, &b);
	App *z = lab_run("lines", cleared, &c), *w = lab_run("lines", "motion 5 5\n", &d);
	assert_same_frame(&a, &b, "after leaving and coming back");
	assert_same_frame(&c, &d, "after Delete");
	canvas_free(&a);
	canvas_free(&b);
	canvas_free(&c);
	canvas_free(&d);
	app_free(x);
	app_free(y);
	app_free(z);
	app_free(w);
}
END_TEST

/*
 * Choosing a type in the gallery, from the menu or by its key, means drawing
 * it: the next click is v0 of that type, not a pick of the cell under it.
 */
START_TEST(primitives_type_chosen_in_gallery_draws_it)
{
	static const char *const scripts[] = {"menu Triangle fan\n", "key 7\n", "key g\nkey g\nkey 7\n"};
	for (size_t i = 0; i < 3; i++) {
		char script[256];
		snprintf(script, sizeof script,
		         "%sclick 1 60 60\nclick 1 300 80\nclick 1 200 300\nclick 1 80 250\n",
		         scripts[i]);
		Canvas c;
		App *a = lab_run("primitives", script, &c);
		char st[256];
		app_status(a, st, sizeof st);
		ck_assert_msg(strstr(st, "GL_TRIANGLE_FAN | 4 vertices |") != NULL, "%s: %s",
		              scripts[i], st);
		canvas_free(&c);
		app_free(a);
	}
}
END_TEST

/*
 * Undo in every lab with work: the frame after an action and BackSpace (or
 * Ctrl+Z) equals the frame before the action, pixel for pixel (a fill's
 * pixels included); Redo (Ctrl+Y, Ctrl+Shift+Z) equals the frame after it.
 */
START_TEST(undo_and_redo_every_lab)
{
	static const struct {
		const char *lab, *before, *action;
	} cases[] = {
		{"fill", "menu House\nkey f\n", "click 1 300 300\n"},
		{"fill", "menu Star\nkey s\nkey a\n", "click 1 320 240\ntick 900\n"},
		{"fill", "key Delete\nclick 1 100 100\nclick 1 300 100\n", "click 1 300 300\n"},
		{"lines", "click 1 10 10\nclick 1 90 90\n", "key p\n"},
		{"lines", "", "click 1 10 10\nclick 1 90 90\n"},
		{"circles", "", "click 1 300 200\nclick 1 350 250\n"},
		{"primitives", "key g\nclick 1 100 100\n", "click 1 300 200\n"},
		{"clipping", "key w\n", "press 1 100 100\nmotion 200 200\nrelease 1 200 200\n"},
		{"clipping", "key g\nclick 1 60 60\nclick 1 300 80\nclick 1 250 300\n", "key Return\n"},
		{"transform", "key x\n", "key t\nkey 4\nkey 0\nkey space\nkey 9\nkey Return\n"},
		{"curves", "click 1 100 400\nclick 1 200 60\n", "click 1 300 400\n"},
		{"curves", "click 1 100 400\nclick 1 200 60\n", "press 1 200 60\nmotion 250 90\nrelease 1 250 90\n"},
	};
	static const char *const undo[] = {"key BackSpace\n", "key ctrl+z\n"};
	static const char *const redo[] = {"key ctrl+y\n", "key ctrl+Z\n"};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
		for (int k = 0; k < 2; k++) {
			char s0[512], s1[512], s2[512], s3[512];
			snprintf(s0, sizeof s0, "%smotion 7 7\n", cases[i].before);
			snprintf(s1, sizeof s1, "%s%s%smotion 7 7\n", cases[i].before, cases[i].action, undo[k]);
			snprintf(s2, sizeof s2, "%s%smotion 7 7\n", cases[i].before, cases[i].action);
			snprintf(s3, sizeof s3, "%s%s%s%smotion 7 7\n", cases[i].before, cases[i].action,
			         undo[k], redo[k]);
			Canvas c0, c1, c2, c3;
			App *a0 = lab_run(cases[i].lab, s0, &c0), *a1 = lab_run(cases[i].lab, s1, &c1);
			App *a2 = lab_run(cases[i].lab, s2, &c2), *a3 = lab_run(cases[i].lab, s3, &c3);
			char what[640];
			snprintf(what, sizeof what, "%s: undo of %s", cases[i].lab, cases[i].action);
			assert_same_frame(&c1, &c0, what);
			snprintf(what, sizeof what, "%s: redo of %s", cases[i].lab, cases[i].action);
			assert_same_frame(&c3, &c2, what);
			canvas_free(&c0);
			canvas_free(&c1);
			canvas_free(&c2);
			canvas_free(&c3);
			app_free(a0);
			app_free(a1);
			app_free(a2);
			app_free(a3);
		}
}
END_TEST

/* Undo with nothing done says so in the status line; a new action forgets the redo. */
START_TEST(undo_limits)
{
	Canvas c;
	App *a = lab_run("lines", "key BackSpace\nmotion 3 3\n", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "nothing to undo") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
	Canvas d, e;
	App *x = lab_run("lines", "click 1 10 10\nclick 1 90 90\nkey BackSpace\nclick 1 50 50\n"
	                          "click 1 60 200\nkey ctrl+y\nmotion 3 3\n", &d);
	App *y = lab_run("lines", "click 1 50 50\nclick 1 60 200\nmotion 3 3\n", &e);
	d.height = e.height = LAB_H - THEME_STATUS_H; /* the status line says why: below */
	assert_same_frame(&d, &e, "redo after a new line");
	app_status(x, st, sizeof st);
	ck_assert_msg(strstr(st, "nothing to redo") != NULL, "%s", st);
	canvas_free(&d);
	canvas_free(&e);
	app_free(x);
	app_free(y);
}
END_TEST

static uint32_t pixel(const Canvas *c, int x, int y)
{
	return c->pixels[y * c->stride + x];
}

/*
 * Scan-line fill fills a polygon, not a seeded region: a click at the
 * star's centre fills the star under its rule (even-odd leaves the centre
 * pentagon, non-zero fills it), where it used to say "no polygon around".
 * The lab canvas is 640 x 464: the preset star has u = 33 about (320, 232).
 */
START_TEST(scanline_fills_the_selected_polygon)
{
	Canvas c, d;
	App *a = lab_run("fill", "menu Star\nkey s\nclick 1 320 232\nmotion 5 470\n", &c);
	App *b = lab_run("fill", "menu Star\nkey s\nkey w\nclick 1 320 232\nmotion 5 470\n", &d);
	uint32_t red = theme_fill_colours[0];
	ck_assert_uint_eq(pixel(&c, 320, 100), red); /* a point of the star */
	ck_assert_uint_eq(pixel(&c, 320, 232), THEME_BG); /* even-odd: the centre stays */
	ck_assert_uint_eq(pixel(&d, 320, 100), red);
	ck_assert_uint_eq(pixel(&d, 320, 232), red); /* non-zero: the centre too */
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "connected") == NULL, "%s", st);
	canvas_free(&c);
	canvas_free(&d);
	app_free(a);
	app_free(b);
}
END_TEST

/*
 * The house's door and window are its inner contours: a scan-line fill of
 * the body leaves them empty under both rules; a click outside every
 * polygon fills the last drawn one (the window).
 */
START_TEST(scanline_fills_holes)
{
	static const char *const rules[] = {"", "key w\n"};
	uint32_t red = theme_fill_colours[0];
	for (int r = 0; r < 2; r++) {
		char script[128];
		snprintf(script, sizeof script, "menu House\nkey s\n%sclick 1 221 331\nmotion 5 470\n",
		         rules[r]);
		Canvas c;
		App *a = lab_run("fill", script, &c);
		ck_assert_msg(pixel(&c, 221, 331) == red, "body, rule %d", r);
		ck_assert_msg(pixel(&c, 320, 315) == THEME_BG, "door, rule %d", r);
		ck_assert_msg(pixel(&c, 402, 248) == THEME_BG, "window, rule %d", r);
		canvas_free(&c);
		app_free(a);
	}
	Canvas c;
	App *a = lab_run("fill", "menu House\nkey s\nclick 1 10 300\nmotion 5 470\n", &c);
	ck_assert_uint_eq(pixel(&c, 402, 248), red);
	ck_assert_uint_eq(pixel(&c, 221, 331), THEME_BG);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The fill animation's speed keys are the animation lab's: at x2 ('+') half
 * the time shows the same frame, '-' halves the speed back, space pauses
 * (time passing changes nothing), '.' shows one more pixel at a time.
 */
START_TEST(fill_animation_speed_keys)
{
	const char *start = "menu Star\nkey a\nkey b\nclick 1 320 232\n";
	char s1[256], s2[256], s3[256], s4[256], s5[256];
	snprintf(s1, sizeof s1, "%stick 600\nmotion 5 470\n", start);
	snprintf(s2, sizeof s2, "%skey plus\ntick 300\nkey minus\nmotion 5 470\n", start);
	snprintf(s3, sizeof s3, "%stick 600\nkey space\ntick 5000\nkey space\nmotion 5 470\n", start);
	snprintf(s4, sizeof s4, "%skey period\nkey period\nkey period\nmotion 5 470\n", start);
	Canvas c1, c2, c3, c4;
	App *a1 = lab_run("fill", s1, &c1), *a2 = lab_run("fill", s2, &c2);
	App *a3 = lab_run("fill", s3, &c3), *a4 = lab_run("fill", s4, &c4);
	assert_same_frame(&c2, &c1, "x2 for half the time");
	assert_same_frame(&c3, &c1, "paused while time passed");
	char st[256];
	app_status(a4, st, sizeof st);
	ck_assert_msg(strstr(st, "| pixel 3 of ") != NULL, "%s", st);
	app_status(a1, st, sizeof st);
	ck_assert_msg(strstr(st, "| pixel ") != NULL && strstr(st, "| pixel 3 of ") == NULL, "%s", st);
	snprintf(s5, sizeof s5, "%skey plus\nkey plus\nmotion 5 470\n", start);
	Canvas c5;
	App *a5 = lab_run("fill", s5, &c5);
	ck_assert(app_animating(a5));
	canvas_free(&c5);
	app_free(a5);
	canvas_free(&c1);
	canvas_free(&c2);
	canvas_free(&c3);
	canvas_free(&c4);
	app_free(a1);
	app_free(a2);
	app_free(a3);
	app_free(a4);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("fittings");
	TCase *t = tcase_create("choices");
	tcase_add_test(t, choice_rows_apply_and_check);
	tcase_add_test(t, choice_keys);
	tcase_add_test(t, man_key_lists_are_the_choice_tables);
	tcase_add_test(t, man_lab_keys_rewrites_the_lists);
	suite_add_tcase(s, t);
	t = tcase_create("polyedit");
	tcase_add_test(t, polyedit_closing_rule);
	tcase_add_test(t, canvas_copy_strides_and_clips);
	suite_add_tcase(s, t);
	t = tcase_create("limits");
	tcase_set_timeout(t, 60);
	tcase_add_test(t, fill_takes_a_300_vertex_star);
	tcase_add_test(t, primitives_keeps_5000_vertices);
	tcase_add_test(t, curves_refuses_the_257th_point);
	suite_add_tcase(s, t);
	t = tcase_create("labs");
	tcase_set_timeout(t, 60);
	tcase_add_test(t, labs_keep_their_work);
	tcase_add_test(t, primitives_type_chosen_in_gallery_draws_it);
	tcase_add_test(t, undo_and_redo_every_lab);
	tcase_add_test(t, undo_limits);
	tcase_add_test(t, scanline_fills_the_selected_polygon);
	tcase_add_test(t, scanline_fills_holes);
	tcase_add_test(t, fill_animation_speed_keys);
	suite_add_tcase(s, t);
	return s;
}
