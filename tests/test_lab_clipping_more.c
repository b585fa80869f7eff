/*
 * The Clipping lab's viewport (typed, dragged, keeping the aspect ratio),
 * exterior clipping, convex clicked windows and its labels, driven headless.
 *
 * Lab area 640x464: the world panel is 400 wide, its origin (200, 232); the
 * default window is (-100, -80) - (100, 80) in lab units, device pixels
 * x 100..300, y 152..312.  The viewport panel starts at x = 401, the
 * viewport's room (typed coordinates) at (402, 24); the default viewport
 * is (412, 40) - (628, 202), 216 x 162 pixels.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "app/trace_export.h"
#include "cglab/clip.h"
#include "cglab/line.h"
#include "cglab/trace_clip.h"
#include "labs/clipping/clipping.h"
#include "ui/theme.h"
#include "ui/zoom.h"
#include "labutil.h"

enum { WORLD_W = 400, ROOM_X = 402, ROOM_Y = 24, OX = 200, OY = 232, AREA_H = LAB_H - THEME_STATUS_H };
static const Rect WINDOW_PIXELS = {100, 152, 301, 313};

static uint32_t at(const Canvas *c, int x, int y)
{
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

static bool is_line_colour(uint32_t p, int nlines)
{
	for (int i = 0; i < nlines; i++)
		if (p == theme_palette[i])
			return true;
	return false;
}

/* Three Liang-Barsky lines crossing the window, their endpoints (and labels) far outside it. */
static const char LINES[] = "key Delete\nkey 2\nclick 1 20 100\nclick 1 380 330\n"
                            "click 1 150 20\nclick 1 260 440\nclick 1 30 420\nclick 1 390 60\n";

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * The mapping's identity: a viewport typed with the window's own size in
 * pixels (201 x 161) has sx = sy = 1, and shows the window's line pixels
 * exactly, moved by the integral offset from the window's corner to the
 * viewport's.
 */
START_TEST(viewport_identity)
{
	char script[512];
	snprintf(script, sizeof script, "%skey v\nkey 1\nkey 0\nkey space\nkey 4\nkey 0\nkey space\n"
	         "key 2\nkey 0\nkey 1\nkey space\nkey 1\nkey 6\nkey 1\nkey Return\nmotion 630 5", LINES);
	Canvas c;
	App *a = lab_run("clipping", script, &c);
	int dx = ROOM_X + 10 - WINDOW_PIXELS.x0, dy = ROOM_Y + 40 - WINDOW_PIXELS.y0;
	long same = 0;
	for (int y = WINDOW_PIXELS.y0; y < WINDOW_PIXELS.y1; y++)
		for (int x = WINDOW_PIXELS.x0; x < WINDOW_PIXELS.x1; x++) {
			uint32_t w = at(&c, x, y), v = at(&c, x + dx, y + dy);
			bool lw = is_line_colour(w, 3), lv = is_line_colour(v, 3);
			ck_assert_msg(lw == lv && (!lw || w == v), "world (%d,%d) %06x, viewport (%d,%d) %06x", x,
			              y, w, x + dx, y + dy, v);
			same += lw;
		}
	ck_assert_int_gt(same, 300);
	int nx = ROOM_X + 10, ny = ROOM_Y + 40 + 161 + 12; /* the numbers, below the viewport */
	ck_assert(text_shown(&c, nx, ny + FONT_CELL_H, "viewport (10, 40) 201 x 161", THEME_DIM));
	ck_assert(text_shown(&c, nx, ny + 7 * FONT_CELL_H, "sx = 1.0000", THEME_DIM));
	ck_assert(text_shown(&c, nx, ny + 8 * FONT_CELL_H, "sy = 1.0000", THEME_DIM));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * The numbers follow the viewport: sx = (pixels across - 1) / window width,
 * likewise sy; keeping the aspect ratio makes both the smaller.
 */
START_TEST(viewport_numbers_and_aspect)
{
	static const char *const scripts[2] = {"motion 630 5", "key a\nmotion 630 5"};
	double sx = 215.0 / 200, sy = 161.0 / 160;
	for (int k = 0; k < 2; k++) {
		Canvas c;
		App *a = lab_run("clipping", scripts[k], &c);
		char want[32];
		int nx = 412, ny = 40 + 162 + 12;
		snprintf(want, sizeof want, "sx = %.4f", k ? sy : sx);
		ck_assert_msg(text_shown(&c, nx, ny + 7 * FONT_CELL_H, want, THEME_DIM), "%s", want);
		snprintf(want, sizeof want, "sy = %.4f%s", sy, k ? "  (aspect kept)" : "");
		ck_assert_msg(text_shown(&c, nx, ny + 8 * FONT_CELL_H, want, THEME_DIM), "%s", want);
		size_t n;
		const MenuEntry *m = app_menu(a, &n);
		int item = app_menu_find(a, "Keep aspect ratio");
		ck_assert(item >= 0 && m[item].checked == (k == 1));
		canvas_free(&c);
		app_free(a);
	}
}
END_TEST

/*
 * The formula the panel prints gives the pixel drawn.  A triangle inside
 * the window, v0 at device (150, 200), lab (-50, 32).  Worked here by the
 * textbook, from the lab's geometry alone: the default viewport's pixel
 * centres x 412..627 and y 40..201 are, y up from the room's lower-left
 * pixel (402, 462), xvmin = 10, xvmax = 225, yvmin = 261, yvmax = 422; the
 * window is (-100, -80) - (100, 80); so xv = 10 + (-50 + 100) 215 / 200 =
 * 63.75 and yv = 261 + (32 + 80) 161 / 160 = 373.7, the pixel (402 + 64,
 * 462 - 374) = (466, 88): the triangle's corner is drawn there.
 */
START_TEST(viewport_formula_is_the_drawn_pixel)
{
	Canvas c;
	App *a = lab_run("clipping", "key Delete\nkey g\nclick 1 150 200\nclick 1 250 180\n"
	                 "click 1 200 260\nkey Return\nmotion 630 5", &c);
	double xvmin = 10, xvmax = 225, yvmin = 261, yvmax = 422;
	double xw = -50, yw = 32, sx = (xvmax - xvmin) / 200, sy = (yvmax - yvmin) / 160;
	double xv = xvmin + (xw + 100) * sx, yv = yvmin + (yw + 80) * sy;
	int nx = ROOM_X + 10, ny = ROOM_Y + 16 + 162 + 12; /* the numbers, below the viewport */
	ck_assert(text_shown(&c, nx, ny + 3 * FONT_CELL_H, "xvmin = 10, xvmax = 225", THEME_DIM));
	ck_assert(text_shown(&c, nx, ny + 4 * FONT_CELL_H, "yvmin = 261, yvmax = 422", THEME_DIM));
	ck_assert(text_shown(&c, nx, ny + 6 * FONT_CELL_H, "yv = yvmin + (yw - ywmin) * sy", THEME_DIM));
	char want[96];
	snprintf(want, sizeof want, "(%.6g, %.6g) -> (%.6g, %.6g)", xw, yw, xv, yv);
	ck_assert_msg(text_shown(&c, nx, ny + 9 * FONT_CELL_H, want, THEME_DIM), "%s", want);
	int px = ROOM_X + (int)floor(xv + 0.5), py = AREA_H - 2 - (int)floor(yv + 0.5);
	ck_assert_int_eq(px, 466);
	ck_assert_int_eq(py, 88);
	uint32_t edge = theme_palette[3 % THEME_PALETTE_LEN];
	ck_assert_msg(at(&c, px, py) == edge, "(%d, %d) is %06x, not the triangle's corner", px, py,
	              at(&c, px, py));
	/* The corner is the triangle's leftmost point: nothing of it left of that pixel. */
	ck_assert_uint_ne(at(&c, px - 1, py), edge);
	ck_assert_uint_ne(at(&c, px - 1, py + 1), edge);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* Dragging inside the viewport moves it; its corner resizes it; elsewhere in the panel draws a new one. */
START_TEST(viewport_dragged)
{
	static const struct {
		const char *script;
		Rect v;
	} cases[] = {
		{"press 1 500 100\nmotion 510 120\nrelease 1 510 120", {422, 60, 638, 222}},
		{"press 1 627 201\nmotion 600 180\nrelease 1 600 180", {412, 40, 601, 181}},
		{"press 1 420 300\nmotion 500 400\nrelease 1 500 400", {420, 300, 501, 401}},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char script[256];
		snprintf(script, sizeof script, "%s\nmotion 630 5", cases[i].script);
		Canvas c;
		App *a = lab_run("clipping", script, &c);
		Rect v = cases[i].v;
		ck_assert_msg(at(&c, v.x0 - 1, v.y0 - 1) == THEME_ACCENT && at(&c, v.x1, v.y0 - 1) == THEME_ACCENT,
		              "case %zu: no frame at (%d,%d)", i, v.x0 - 1, v.y0 - 1);
		char want[64];
		snprintf(want, sizeof want, "viewport (%d, %d) %d x %d", v.x0 - ROOM_X, v.y0 - ROOM_Y, v.x1 - v.x0,
		         v.y1 - v.y0);
		int th = 10 * FONT_CELL_H; /* the numbers' 10 lines: below the viewport, or above if no room */
		int ny = v.y1 + 12 + th <= AREA_H ? v.y1 + 12 : v.y0 - 12 - th;
		ck_assert_msg(text_shown(&c, v.x0, ny + FONT_CELL_H, want, THEME_DIM), "case %zu: %s", i, want);
		canvas_free(&c);
		app_free(a);
	}
}
END_TEST

/*
 * Undo takes a dragged or typed viewport back (to the picture before the
 * first input: the demo is no action), and a clicked convex window.
 */
START_TEST(viewport_and_window_undone)
{
	static const char *const scripts[] = {
		"press 1 500 100\nmotion 510 120\nrelease 1 510 120\nkey BackSpace\nmotion 630 5",
		"key v\nkey 1\nkey 0\nkey space\nkey 1\nkey 0\nkey space\nkey 5\nkey 0\nkey space\n"
		"key 5\nkey 0\nkey Return\nkey BackSpace\nmotion 630 5",
		/* Undo takes back the closing; Escape drops the vertices left open. */
		"key k\nclick 1 60 300\nclick 1 300 330\nclick 1 200 100\nkey Return\nkey BackSpace\n"
		"key Escape\nkey l\nmotion 630 5",
	};
	Canvas base;
	App *b = lab_run("clipping", "motion 630 5", &base);
	for (size_t i = 0; i < sizeof scripts / sizeof scripts[0]; i++) {
		Canvas c;
		App *a = lab_run("clipping", scripts[i], &c);
		ck_assert_msg(memcmp(c.pixels, base.pixels, (size_t)LAB_W * LAB_H * 4) == 0, "script %zu", i);
		canvas_free(&c);
		app_free(a);
	}
	canvas_free(&base);
	app_free(b);
}
END_TEST

/* A typed viewport outside the panel is refused in the prompt, which stays open; Escape keeps the old one. */
START_TEST(viewport_typed_refused)
{
	Canvas c, d;
	App *a = lab_run("clipping", "key v\nkey 9\nkey 0\nkey 0\nkey space\nkey 0\nkey space\nkey 5\n"
	                             "key 0\nkey space\nkey 5\nkey 0\nkey Return", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "type the viewport") != NULL, "%s", st);
	ck_assert(text_shown(&c, 8, LAB_H - 16 - 2 * FONT_CELL_H - 12 + 7 + FONT_CELL_H,
	                     "whole pixels, at least 8 a side, inside the 237 x 439 room", THEME_ERROR));
	App *b = lab_run("clipping", "key v\nkey 9\nkey Return\nkey Escape\nmotion 630 5", &d);
	ck_assert_uint_eq(at(&d, 411, 39), THEME_ACCENT); /* the default viewport's frame */
	canvas_free(&c);
	canvas_free(&d);
	app_free(a);
	app_free(b);
}
END_TEST

/* The lit pixels of colour col in the world panel, as a 0/1 mask. */
static unsigned char *lit_mask(const Canvas *c, uint32_t col)
{
	unsigned char *m = calloc((size_t)WORLD_W * LAB_H, 1);
	ck_assert_ptr_nonnull(m);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < WORLD_W; x++)
			m[y * WORLD_W + x] = at(c, x, y) == col;
	return m;
}

/*
 * Exterior clipping of a line: its lit pixels and the inside's are
 * disjoint and together are exactly the unclipped line's.
 */
START_TEST(exterior_line_is_whole_minus_inside)
{
	const char *line = "key Delete\nkey 2\nclick 1 20 40\nclick 1 380 400\n";
	static const char *const mode[3] = {"key c\nmotion 630 5", "motion 630 5", "key x\nmotion 630 5"};
	unsigned char *m[3];
	for (int k = 0; k < 3; k++) {
		char script[256];
		snprintf(script, sizeof script, "%s%s", line, mode[k]);
		Canvas c;
		App *a = lab_run("clipping", script, &c);
		m[k] = lit_mask(&c, theme_palette[0]);
		canvas_free(&c);
		app_free(a);
	}
	long inside = 0, outside = 0;
	for (int i = 0; i < WORLD_W * LAB_H; i++) {
		ck_assert_msg(!(m[1][i] && m[2][i]), "(%d,%d) both inside and exterior", i % WORLD_W, i / WORLD_W);
		ck_assert_msg(m[0][i] == (m[1][i] | m[2][i]), "(%d,%d) whole %d, inside %d, exterior %d",
		              i % WORLD_W, i / WORLD_W, m[0][i], m[1][i], m[2][i]);
		inside += m[1][i];
		outside += m[2][i];
	}
	ck_assert(inside > 150 && outside > 100);
	for (int k = 0; k < 3; k++)
		free(m[k]);
}
END_TEST

/*
 * Exterior clipping of a polygon draws the polygon minus the window: its
 * fill lies outside the window only, where the inside clip has none, and
 * the inside clip's fill lies inside only.
 */
START_TEST(exterior_polygon_outside_only)
{
	const char *poly = "key Delete\nkey g\nclick 1 60 100\nclick 1 340 120\nclick 1 200 400\nkey Return\n";
	uint32_t fill = (theme_palette[3] >> 1) & 0x7f7f7f;
	Rect inner = {WINDOW_PIXELS.x0 + 1, WINDOW_PIXELS.y0 + 1, WINDOW_PIXELS.x1 - 1, WINDOW_PIXELS.y1 - 1};
	Rect world = {0, 0, WORLD_W, LAB_H};
	for (int k = 0; k < 2; k++) {
		char script[256];
		snprintf(script, sizeof script, "%s%smotion 630 5", poly, k ? "key x\n" : "");
		Canvas c;
		App *a = lab_run("clipping", script, &c);
		long in = count_color(&c, inner, fill), all = count_color(&c, world, fill);
		if (k) {
			ck_assert_int_eq(in, 0);
			ck_assert_int_gt(all, 5000);
			ck_assert(text_shown(&c, 10, 8, "Cohen-Sutherland, exterior", THEME_ACCENT));
		} else {
			ck_assert_int_gt(in, 5000);
			ck_assert_int_eq(all, count_color(&c, WINDOW_PIXELS, fill));
		}
		canvas_free(&c);
		app_free(a);
	}
}
END_TEST

/* Whether the pixel centre (x, y), lab coordinates, is in the closed triangle (exact integers). */
static bool in_triangle(const long t[3][2], long x, long y)
{
	int pos = 0, neg = 0;
	for (int i = 0; i < 3; i++) {
		const long *a = t[i], *b = t[(i + 1) % 3];
		long cr = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
		pos += cr > 0;
		neg += cr < 0;
	}
	return !(pos && neg);
}

typedef struct {
	unsigned char *want;
	const long (*tri)[2];
} WantCtx;

static void want_pixel(void *ctx, int x, int y, int64_t i)
{
	WantCtx *w = ctx;
	(void)i;
	if (in_triangle(w->tri, x - OX, OY - y))
		w->want[y * WORLD_W + x] = 1;
}

/*
 * A clicked convex window: a triangle becomes the clipper, lines clip by
 * Cyrus-Beck (named in the title even with Cohen-Sutherland chosen), and a
 * line lights exactly the whole line's pixels whose centres lie in the
 * triangle (no outcode labels: those are a rectangle's); the status line
 * says whether the pointer is inside; a polygon steps the 3 edges.
 */
START_TEST(convex_window_clips)
{
	static const long tri[3][2] = {{-150, -100}, {150, -60}, {-20, 170}};
	char script[512];
	snprintf(script, sizeof script, "key Delete\nkey k\nclick 1 %ld %ld\nclick 1 %ld %ld\nclick 1 %ld %ld\n"
	         "key Return\nkey l\nclick 1 10 300\nclick 1 390 150\nmotion 390 314",
	         OX + tri[0][0], OY - tri[0][1], OX + tri[1][0], OY - tri[1][1], OX + tri[2][0],
	         OY - tri[2][1]);
	Canvas c;
	App *a = lab_run("clipping", script, &c);
	ck_assert(text_shown(&c, 10, 8, "Cyrus-Beck, convex window, clipped", THEME_ACCENT));
	ck_assert(text_shown(&c, 10, 8 + FONT_CELL_H, "Cohen-Sutherland needs a rectangle: lines clip by Cyrus-Beck",
	                     THEME_DIM));
	unsigned char *got = lit_mask(&c, theme_palette[0]);
	unsigned char *want = calloc((size_t)WORLD_W * LAB_H, 1);
	WantCtx w = {want, tri};
	line_walk((Rect){0, 0, WORLD_W, LAB_H}, 10, 300, 390, 150, want_pixel, &w);
	long n = 0;
	for (int i = 0; i < WORLD_W * LAB_H; i++) {
		ck_assert_msg(got[i] == want[i], "(%d,%d): lit %d, expected %d", i % WORLD_W, i / WORLD_W, got[i],
		              want[i]);
		n += want[i];
	}
	ck_assert_int_gt(n, 150);
	free(got);
	free(want);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "Cyrus-Beck | (190, -82) outside |") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
	/* Stepping a polygon against it: one step per triangle edge. */
	snprintf(script, sizeof script, "key Delete\nkey k\nclick 1 %ld %ld\nclick 1 %ld %ld\nclick 1 %ld %ld\n"
	         "key Return\nkey g\nclick 1 60 100\nclick 1 340 120\nclick 1 200 400\nkey Return\nkey Right",
	         OX + tri[0][0], OY - tri[0][1], OX + tri[1][0], OY - tri[1][1], OX + tri[2][0],
	         OY - tri[2][1]);
	a = lab_run("clipping", script, &c);
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 1 of 3") != NULL, "%s", st);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* A non-convex clicked window is refused with a message naming the vertex; the window stays. */
START_TEST(concave_window_refused)
{
	Canvas c;
	App *a = lab_run("clipping", "key k\nclick 1 100 100\nclick 1 300 150\nclick 1 100 200\n"
	                             "click 1 160 150\nkey Return\nmotion 630 5", &c);
	ck_assert(text_shown(&c, 10, 8 + FONT_CELL_H,
	                     "not convex at vertex 4 (-40, 82): the window is unchanged",
	                     THEME_ERROR));
	ck_assert_uint_eq(at(&c, WINDOW_PIXELS.x0 - 1, WINDOW_PIXELS.y0 - 1), THEME_ACCENT);
	ck_assert(text_shown(&c, 10, 8, "Cohen-Sutherland, clipped", THEME_ACCENT));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * Where the one-line text is drawn whole in colour at scale 1 (text_shown's
 * rule, without its report) with its first cell's corner in area; false
 * when nowhere.
 */
static bool shown_in(const Canvas *c, Rect area, const char *text, uint32_t color, Point *found)
{
	for (int y = area.y0; y < area.y1; y++)
		for (int x = area.x0; x < area.x1; x++) {
			bool same = true;
			for (int i = 0; text[i] && same; i++)
				for (int gy = 0; gy < FONT_CELL_H && same; gy++)
					for (int gx = 0; gx < FONT_CELL_W && same; gx++) {
						int px = x + i * FONT_CELL_W + gx, py = y + gy;
						bool ink = gx < FONT_GLYPH_W && gy < FONT_GLYPH_H &&
						           font_glyph_ink(text[i], gx, gy);
						same = ink == (canvas_get(c, px, py, ~color) == color);
					}
			if (same) {
				*found = (Point){x, y};
				return true;
			}
		}
	return false;
}

/*
 * Cohen-Sutherland's rings are numbered 1, 2, ... in the order clip_cs
 * computed the intersections (its trace), each number beside its ring.
 */
START_TEST(rings_numbered_in_order)
{
	Canvas c;
	App *a = lab_run("clipping", "key Delete\nclick 1 40 100\nclick 1 380 300\nmotion 630 5", &c);
	ClipCsTrace t;
	PointF p0 = {40 - OX, OY - 100}, p1 = {380 - OX, OY - 300};
	clip_cs((ClipRect){-100, -80, 100, 80}, &p0, &p1, &t);
	ck_assert_int_eq(t.steps, 2);
	for (int k = 0; k < t.steps; k++) {
		Point q = {OX + (int)floor(t.point[k].x + 0.5), OY - (int)floor(t.point[k].y + 0.5)};
		char n[4];
		snprintf(n, sizeof n, "%d", k + 1);
		Point r;
		ck_assert_msg(shown_in(&c, (Rect){q.x - 20, q.y - 20, q.x + 21, q.y + 21}, n, THEME_TEXT, &r),
		              "ring %d at (%d,%d)", k + 1, q.x, q.y);
	}
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* A label box always lies inside its bounds, for anchors anywhere and on every side. */
START_TEST(label_boxes_inside)
{
	unsigned long long seed = 3;
	Rect b = {0, 0, 400, 464};
	for (int i = 0; i < 20000; i++) {
		Point p = {test_range(&seed, -50, 450), test_range(&seed, -50, 520)};
		int w = test_range(&seed, 1, 60), h = test_range(&seed, 1, 30);
		Rect r = clipping_label_box(b, p, test_range(&seed, 0, 8), w, h);
		ck_assert_msg(r.x0 >= b.x0 && r.y0 >= b.y0 && r.x1 <= b.x1 && r.y1 <= b.y1 &&
		              r.x1 - r.x0 == w && r.y1 - r.y0 == h, "anchor (%d,%d) %dx%d", p.x, p.y, w, h);
	}
}
END_TEST

/*
 * Outcode labels at the panel's edges stay whole and inside, below the
 * caption: a line from the world panel's bottom-right pixel to its top-left
 * shows both codes in full, inside, near their corners.
 */
START_TEST(outcode_labels_inside)
{
	Canvas c;
	App *a = lab_run("clipping", "key Delete\nclick 1 399 463\nclick 1 0 0\nmotion 630 5", &c);
	int w = 4 * FONT_CELL_W, h = FONT_CELL_H;
	Point r0, r1;
	ck_assert(shown_in(&c, (Rect){WORLD_W - w - 80, AREA_H - h - 80, WORLD_W - w + 1, AREA_H - h + 1},
	                   "0110", THEME_OUTSIDE, &r0));
	ck_assert(shown_in(&c, (Rect){0, CLIPPING_LABEL_TOP, 80, CLIPPING_LABEL_TOP + 80}, "1001",
	                   THEME_OUTSIDE, &r1));
	canvas_free(&c);
	app_free(a);
}
END_TEST

/*
 * Stepping the demo polygon twice (bottom, then right edge) with the zoom
 * on: the zoom follows the first crossing the right edge x = 100 made (by
 * clip_sh_rect, not a window corner) and marks its pixel with the current
 * step's hollow square.
 */
START_TEST(polygon_step_zoomed)
{
	Canvas c;
	App *a = lab_run("clipping", "key Right\nkey Right\nkey z", &c);
	static const double shape[][2] = {{-0.35, -0.35}, {0.05, -0.42}, {0.0, -0.05},
	                                  {0.33, -0.3}, {0.3, 0.1}, {-0.1, 0.32}};
	PointF poly[6];
	for (int i = 0; i < 6; i++)
		poly[i] = (PointF){round(shape[i][0] * 400), round(shape[i][1] * 400)};
	ClipShResult r;
	ck_assert(clip_sh_rect(poly, 6, (ClipRect){-100, -80, 100, 80}, &r));
	int fx = 0, fy = 0;
	for (size_t i = 0; i < r.count[2] && !fx; i++) {
		PointF q = r.stage[2][i];
		if (fabs(q.x - 100) < 1e-9 && fabs(fabs(q.y) - 80) > 1e-9) {
			fx = OX + (int)floor(q.x + 0.5);
			fy = OY - (int)floor(q.y + 0.5);
		}
	}
	clip_sh_free(&r);
	ck_assert_int_ne(fx, 0);
	char st[256], want[64];
	app_status(a, st, sizeof st);
	snprintf(want, sizeof want, "step 2 of 4 | zoom 12x at (%d, %d)", fx, fy);
	ck_assert_msg(strstr(st, want) != NULL, "%s, not %s", st, want);
	/* The status names the clipper being stepped: the demo's last item is its polygon. */
	ck_assert_msg(strstr(st, "| Sutherland-Hodgman |") != NULL, "%s", st);
	Rect panel = zoom_panel(LAB_W, AREA_H);
	int f = 12, cols = (panel.x1 - panel.x0) / f, rows = (panel.y1 - panel.y0) / f;
	int px = panel.x0 + cols / 2 * f, py = panel.y0 + rows / 2 * f; /* the cell of (fx, fy) */
	ck_assert_uint_eq(at(&c, px, py + f / 2), THEME_CURRENT);
	ck_assert_uint_eq(at(&c, px + f - 2, py + f / 2), THEME_CURRENT);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* The triangle the table tests draw: its clicks in the window, and its vertices in the world (origin (OX, OY), y up). */
#define TRIANGLE_CLICKS "click 1 60 100\nclick 1 340 120\nclick 1 200 400\n"
static const PointF triangle[3] = {{60 - OX, OY - 100}, {340 - OX, OY - 120}, {200 - OX, OY - 400}};

/* What --trace writes of t as CSV with the default limits; the caller frees it. */
static char *written_csv(Trace *t)
{
	FILE *f = tmpfile();
	ck_assert(t && f && trace_write(f, t, TRACE_CSV, &(TraceLimits){TRACE_DEFAULT_MAX_ROWS, NULL, NULL}, NULL) == TRACE_WRITTEN);
	return test_read_stream(f, NULL); /* which closes f */
}

/*
 * Hearn & Baker's order (key 6): the lab's table is --trace's in that order,
 * its rows from the left edge, its title naming the order.
 */
START_TEST(polygon_table_in_chosen_order)
{
	static char got[1 << 16];
	lab_table_csv("clipping", "key Delete\nkey 6\nkey g\n" TRIANGLE_CLICKS "key Return", got, sizeof got);
	Trace *t = trace_sutherland_hodgman_order((ClipRect){-100, -80, 100, 80}, CLIP_SH_LRBT, triangle, 3);
	char *want = written_csv(t);
	ck_assert(want);
	ck_assert_str_eq(got, want);
	ck_assert_msg(strstr(got, "\n1,left x = xmin,") && strstr(got, "\n2,right x = xmax,") &&
	              strstr(got, "\n3,bottom y = ymin,") && strstr(got, "\n4,top y = ymax,"), "%s", got);
	ck_assert_msg(strstr(t->title, "(left, right, bottom, top)"), "%s", t->title);
	trace_free(t);
	free(want);
}
END_TEST

/*
 * A polygon's stepping table is --trace sutherland-hodgman's for the same
 * window and vertices, the same code: the lab's exported CSV equals
 * trace_write of trace_sutherland_hodgman, row for row.
 */
START_TEST(polygon_table_is_the_trace)
{
	static char got[1 << 16];
	lab_table_csv("clipping", "key Delete\nkey g\n" TRIANGLE_CLICKS "key Return", got, sizeof got);
	Trace *t = trace_sutherland_hodgman((ClipRect){-100, -80, 100, 80}, triangle, 3);
	char *want = written_csv(t);
	ck_assert(want);
	ck_assert_str_eq(got, want);
	ck_assert_msg(strstr(got, "\n1,bottom y = ymin,") && strstr(got, "\n4,left x = xmin,"), "%s", got);
	trace_free(t);
	free(want);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_clipping_more");
	TCase *t = tcase_create("viewport");
	tcase_add_test(t, viewport_identity);
	tcase_add_test(t, viewport_formula_is_the_drawn_pixel);
	tcase_add_test(t, viewport_numbers_and_aspect);
	tcase_add_test(t, viewport_dragged);
	tcase_add_test(t, viewport_typed_refused);
	tcase_add_test(t, viewport_and_window_undone);
	suite_add_tcase(s, t);
	t = tcase_create("exterior and convex");
	tcase_add_test(t, exterior_line_is_whole_minus_inside);
	tcase_add_test(t, exterior_polygon_outside_only);
	tcase_add_test(t, convex_window_clips);
	tcase_add_test(t, concave_window_refused);
	tcase_add_test(t, polygon_table_is_the_trace);
	tcase_add_test(t, polygon_table_in_chosen_order);
	tcase_add_test(t, polygon_step_zoomed);
	suite_add_tcase(s, t);
	t = tcase_create("labels");
	tcase_add_test(t, rings_numbered_in_order);
	tcase_add_test(t, label_boxes_inside);
	tcase_add_test(t, outcode_labels_inside);
	suite_add_tcase(s, t);
	return s;
}
