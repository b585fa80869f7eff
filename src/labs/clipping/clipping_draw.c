/*
 * The Clipping lab's pictures: the world panel with its window, the items
 * clipped (inside, or exterior: outside), and the viewport panel with the
 * window's inside mapped onto the viewport and the mapping's numbers.
 *
 * A clipped line lights the whole line's own pixels, those whose centres
 * lie in the window (exterior: those that do not), so clipping never moves
 * a pixel and the inside and the exterior make up the whole line exactly.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/circle.h"
#include "cglab/clip.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "ui/caption.h"
#include "labs/clipping/clipping.h"
#include "ui/label.h"
#include "ui/theme.h"

/* A line walk's keeper: plots the pixels whose centres are in the window (or not). */
typedef struct {
	Canvas *c;
	const Clipping *s;
	Mat3 to_lab;   /* canvas pixel centre to lab coordinates */
	bool inside;   /* keep the pixels inside (else those outside) */
	uint32_t color;
} Keeper;

static void keep_pixel(void *ctx, int x, int y, int64_t i)
{
	Keeper *k = ctx;
	(void)i;
	PointF q = xf_apply(k->to_lab, (PointF){x, y});
	if (clipping_in_window(k->s, q) == k->inside)
		canvas_put(k->c, x, y, k->color);
}

/* Draws the pixels of the line a-b (canvas pixels) that k keeps. */
static void draw_kept(Keeper *k, Point a, Point b)
{
	line_walk(k->c->clip, a.x, a.y, b.x, b.y, keep_pixel, k);
}

/* The world panel's canvas pixel to lab coordinates: x - ox, oy - y. */
static Mat3 world_to_lab(const Clipping *s)
{
	return xf_mul(xf_scale(1, -1), xf_translate(-s->plane.ox, -s->plane.oy));
}

static Rect world_bounds(const Clipping *s)
{
	return (Rect){0, 0, s->world_w, s->height};
}

/* Where the world's labels may go: below the caption. */
static Rect label_bounds(const Clipping *s)
{
	return (Rect){0, CLIPPING_LABEL_TOP, s->world_w, s->height};
}

/*
 * The world's labels, placed clear of the plane's own text and of each
 * other (label.h), beside the segment they label the end of, outlined.
 */
static void outcode_label(Labels *spots, Canvas *c, Point d, Point other, unsigned code)
{
	char text[5];
	clip_outcode_string(code, text);
	Point at = labels_place(spots, d, other, text);
	font_draw_outlined(c, at.x, at.y, text, code ? THEME_OUTSIDE : THEME_INSIDE, THEME_BG, 1);
}

/* The window: a frame round its pixels, or a convex polygon's edges; the resize handle. */
static void draw_window(const Clipping *s, Canvas *w)
{
	if (s->win_rect) {
		Point a = clipping_dev(s, (PointF){s->win.xmin, s->win.ymax});
		Point b = clipping_dev(s, (PointF){s->win.xmax, s->win.ymin});
		canvas_frame(w, (Rect){a.x - 1, a.y - 1, b.x + 2, b.y + 2}, THEME_ACCENT);
		if (s->tool == TOOL_WINDOW)
			canvas_fill_rect(w, (Rect){b.x - 2, b.y - 2, b.x + 4, b.y + 4}, THEME_ACCENT);
		return;
	}
	for (size_t k = 0; k < s->win_n; k++) {
		Point a = clipping_dev(s, s->win_poly[k]);
		Point b = clipping_dev(s, s->win_poly[(k + 1) % s->win_n]);
		line_draw(w, a.x, a.y, b.x, b.y, THEME_ACCENT);
	}
}

/* Maps n lab points to canvas pixels in place. */
static void to_device(const Clipping *s, PointF *v, size_t n)
{
	for (size_t k = 0; k < n; k++) {
		Point d = clipping_dev(s, v[k]);
		v[k] = (PointF){d.x, d.y};
	}
}

static void outline(Canvas *w, const PointF *v, size_t n, uint32_t col, bool dots)
{
	for (size_t k = 0; k < n; k++) {
		PointF a = v[k], b = v[(k + 1) % n];
		line_draw(w, (int)a.x, (int)a.y, (int)b.x, (int)b.y, col);
		if (dots)
			canvas_fill_rect(w, (Rect){(int)a.x - 1, (int)a.y - 1, (int)a.x + 2, (int)a.y + 2},
			                 THEME_TEXT);
	}
}

/* The window's edge k, the one the next Sutherland-Hodgman stage clips against, in red. */
static void mark_edge(const Clipping *s, Canvas *w, size_t k)
{
	Point a = clipping_dev(s, s->win_poly[k]), b = clipping_dev(s, s->win_poly[(k + 1) % s->win_n]);
	for (int d = -1; d <= 1; d++)
		if (abs(b.x - a.x) >= abs(b.y - a.y))
			line_draw(w, a.x, a.y + d, b.x, b.y + d, THEME_MARK_RED);
		else
			line_draw(w, a.x + d, a.y, b.x + d, b.y, THEME_MARK_RED);
}

static uint32_t fill_colour(uint32_t col)
{
	return (col >> 1) & 0x7f7f7f;
}

/*
 * A polygon clipped: inside, Sutherland-Hodgman's result filled and
 * outlined; exterior, the polygon minus the window (clip_sh_exterior's
 * pieces) filled and the polygon's own edges outside the window bright.
 */
static void draw_clipped_poly(const Clipping *s, Canvas *w, const Poly *p, uint32_t col,
                              long stage)
{
	if (!s->exterior || stage >= 0) {
		ClipShResult r;
		if (!clipping_sh(s, p->v, p->n, &r))
			return;
		size_t k = stage >= 0 && (size_t)stage < r.nstages ? (size_t)stage : r.nstages;
		size_t m = r.count[k];
		PointF *dv = r.stage[k];
		to_device(s, dv, m);
		if (k == r.nstages)
			poly_fill_f(w, dv, m, POLY_EVEN_ODD, fill_colour(col));
		else
			mark_edge(s, w, r.edge[k]);
		outline(w, dv, m, col, true);
		clip_sh_free(&r);
		return;
	}
	PointF *piece[CLIP_SH_MAX_STAGES];
	size_t count[CLIP_SH_MAX_STAGES];
	if (!clip_sh_exterior(p->v, p->n, s->win_poly, s->win_n, piece, count))
		return;
	for (size_t k = 0; k < s->win_n; k++) {
		to_device(s, piece[k], count[k]);
		if (count[k] >= 3)
			poly_fill_f(w, piece[k], count[k], POLY_EVEN_ODD, fill_colour(col));
	}
	clip_pieces_free(piece, s->win_n);
	Keeper keep = {w, s, world_to_lab(s), false, col};
	for (size_t k = 0; k < p->n; k++)
		draw_kept(&keep, clipping_dev(s, p->v[k]), clipping_dev(s, p->v[(k + 1) % p->n]));
}

/*
 * Cohen-Sutherland's intersections, ringed (spots NULL) or numbered in the
 * order clip_cs computed them (its trace's order), each number inside the
 * panel, clear of the other labels (spots); only the first shown of them
 * (-1: all), those that many steps have found.
 */
static void number_rings(const Clipping *s, Canvas *w, const ClipCsTrace *t, Labels *spots,
                         long shown)
{
	for (int k = 0; k < t->steps && (shown < 0 || k < shown); k++) {
		Point q = clipping_dev(s, t->point[k]);
		if (!spots) {
			circle_draw(w, q.x, q.y, 3, THEME_TEXT);
			continue;
		}
		char n[4];
		snprintf(n, sizeof n, "%d", k + 1);
		Point at = labels_place(spots, q, q, n);
		font_draw_outlined(w, at.x, at.y, n, THEME_TEXT, THEME_BG, 1);
	}
}

/*
 * A line: drawn (spots NULL), or, once every item is drawn, its text
 * (spots: where labels may go): the rings' numbers and the outcodes.
 * While it is stepped with steps done (-1: not stepped, or done), it shows
 * only what they computed: not its clipped pixels, the crossings they found
 * and, under Cohen-Sutherland, its outcodes once the first step has.
 */
static void draw_line_item(const Clipping *s, Canvas *w, const Line *l, uint32_t col,
                           Labels *spots, long steps)
{
	Point da = clipping_dev(s, l->a), db = clipping_dev(s, l->b);
	bool cs = clipping_line_clipper(s) == CLIP_COHEN_SUTHERLAND;
	if (!spots)
		line_draw(w, da.x, da.y, db.x, db.y, s->clip_on ? THEME_AXIS : col);
	if (s->clip_on) {
		Keeper keep = {w, s, world_to_lab(s), !s->exterior, col};
		if (!spots && steps < 0)
			draw_kept(&keep, da, db);
		if (cs) {
			ClipCsTrace t;
			PointF a = l->a, b = l->b;
			clip_cs(s->win, &a, &b, &t);
			number_rings(s, w, &t, spots, steps);
		}
	}
	if (cs && steps == 0)
		return; /* the outcodes are step 0's to compute */
	if (s->win_rect && spots) { /* outcodes are a rectangle's regions */
		outcode_label(spots, w, da, db, clip_outcode(s->win, l->a));
		outcode_label(spots, w, db, da, clip_outcode(s->win, l->b));
	}
}

/* The caption: what clips, and how; while stepping a polygon, the stage shown. */
static void caption(const Clipping *s, Canvas *w, long sh_stage)
{
	char title[128], hint[128];
	LineClipper lc = clipping_line_clipper(s);
	snprintf(title, sizeof title, "%s%s%s",
	         sh_stage >= 0 ? "Sutherland-Hodgman" : clipping_clipper_names[lc],
	         s->win_rect ? "" : ", convex window",
	         !s->clip_on ? ", not clipped" : s->exterior ? ", exterior" : ", clipped");
	if (sh_stage >= 0 && (size_t)sh_stage < s->win_n)
		snprintf(hint, sizeof hint, "Sutherland-Hodgman: after %ld of %zu edges (next in red)",
		         sh_stage, s->win_n);
	else if (sh_stage >= 0)
		snprintf(hint, sizeof hint, "Sutherland-Hodgman: the result, after all %zu edges", s->win_n);
	else if (s->win_rect && s->sh_order != CLIP_SH_BRTL && s->npolys)
		snprintf(hint, sizeof hint, "Polygons clip by the edges %s.",
		         clip_sh_orders[s->sh_order].names);
	else if (!s->win_rect && s->clipper != CLIP_CYRUS_BECK)
		snprintf(hint, sizeof hint, "%s needs a rectangle: lines clip by Cyrus-Beck",
		         clipping_clipper_names[s->clipper]);
	else if (s->clip_on && s->exterior)
		snprintf(hint, sizeof hint, "Exterior: lines outside; polygons minus the window");
	else
		snprintf(hint, sizeof hint, "Outcodes are TBRL: top, bottom, right, left.");
	caption_draw(w, title, hint, s->refused ? s->refused : s->message);
}

/* Whether the lab's last item, the one stepped, is of kind k. */
static bool last_is(const Clipping *s, ItemKind k)
{
	return s->nitems && s->order[s->nitems - 1] == k;
}

/* The steps shown of line i: step for the last line while it is stepped, else -1 (all). */
static long item_steps(const Clipping *s, size_t i, long step)
{
	return last_is(s, ITEM_LINE) && i + 1 == s->nlines ? step : -1;
}

void clipping_draw_world(Clipping *s, Canvas *c, long step)
{
	long sh_stage = last_is(s, ITEM_POLY) ? step : -1;
	Canvas w;
	canvas_sub(c, world_bounds(s), &w);
	plane_draw(&w, &s->plane);
	draw_window(s, &w);
	for (size_t i = 0; i < s->npolys; i++) {
		const Poly *p = &s->polys[i];
		uint32_t col = theme_palette[(i + 3) % THEME_PALETTE_LEN];
		PointF *dv = malloc(p->n * sizeof *dv);
		if (dv) {
			memcpy(dv, p->v, p->n * sizeof *dv);
			to_device(s, dv, p->n);
			outline(&w, dv, p->n, s->clip_on ? THEME_AXIS : col, false);
			free(dv);
		}
		bool last = last_is(s, ITEM_POLY) && i + 1 == s->npolys;
		if (s->clip_on || (last && sh_stage >= 0))
			draw_clipped_poly(s, &w, p, col, last ? sh_stage : -1);
	}
	for (size_t i = 0; i < s->nlines; i++)
		draw_line_item(s, &w, &s->lines[i], theme_palette[i % THEME_PALETTE_LEN], NULL,
		               item_steps(s, i, step));
	Point a = clipping_dev(s, s->start);
	Point b = plane_to_device(&s->plane, s->pointer.x, s->pointer.y);
	if (s->entry == ENTRY_LINE)
		line_draw(&w, a.x, a.y, b.x, b.y, THEME_PREVIEW);
	polyedit_draw(&s->current, &w, &s->plane, s->pointer, true, s->entry == ENTRY_CONVEX);
	/* The labels after every line, clear of the plane's text and the caption. */
	Labels spots;
	labels_start(&spots, label_bounds(s));
	plane_take_labels(&s->plane, &spots);
	for (size_t i = 0; i < s->nlines; i++)
		draw_line_item(s, &w, &s->lines[i], 0, &spots, item_steps(s, i, step));
	if (s->entry == ENTRY_LINE && s->win_rect)
		outcode_label(&spots, &w, a, b, clip_outcode(s->win, s->start));
	caption(s, &w, sh_stage);
}

/*
 * A window point to show the formula on: the first polygon's first vertex
 * after clipping (but not the last polygon's while it is stepped: hide),
 * else the first line end inside the window; false if none.
 */
static bool formula_sample(const Clipping *s, PointF *w, bool hide)
{
	size_t np = hide && last_is(s, ITEM_POLY) ? s->npolys - 1 : s->npolys;
	for (size_t i = 0; i < np; i++) {
		ClipShResult r;
		if (!clipping_sh(s, s->polys[i].v, s->polys[i].n, &r))
			continue;
		bool some = r.count[r.nstages] > 0;
		if (some)
			*w = r.stage[r.nstages][0];
		clip_sh_free(&r);
		if (some)
			return true;
	}
	for (size_t i = 0; i < s->nlines; i++)
		for (int e = 0; e < 2; e++)
			if (clipping_in_window(s, e ? s->lines[i].b : s->lines[i].a)) {
				*w = e ? s->lines[i].b : s->lines[i].a;
				return true;
			}
	return false;
}

/*
 * The mapping's numbers below the viewport, or above it when they do not
 * fit: the formula in the panel's frame (pixels, y up from the room's
 * lower-left) with the numbers it computes with, and a window point worked
 * through it, drawn where the formula puts it.
 */
static void draw_numbers(const Clipping *s, Canvas *c, Mat3 m, ClipRect t, bool hide)
{
	Rect p = clipping_viewport_panel(s), room = clipping_viewport_room(s), v = s->vp;
	char text[640];
	int n = snprintf(text, sizeof text,
	                 "window %s(%g, %g) - (%g, %g)\n"
	                 "viewport (%d, %d) %d x %d\n"
	                 "the same, y up from the lower left:\n"
	                 "xvmin = %.6g, xvmax = %.6g\n"
	                 "yvmin = %.6g, yvmax = %.6g\n"
	                 "xv = xvmin + (xw - xwmin) * sx\n"
	                 "yv = yvmin + (yw - ywmin) * sy\n"
	                 "sx = %.4f\nsy = %.4f%s",
	                 s->win_rect ? "" : "box ", s->win.xmin, s->win.ymin, s->win.xmax, s->win.ymax,
	                 v.x0 - room.x0, v.y0 - room.y0, v.x1 - v.x0, v.y1 - v.y0, t.xmin, t.xmax, t.ymin,
	                 t.ymax, m.m[0][0], m.m[1][1], s->keep_aspect ? "  (aspect kept)" : "");
	PointF w;
	if (n > 0 && (size_t)n < sizeof text) {
		PointF q = formula_sample(s, &w, hide) ? xf_apply(m, w) : (PointF){NAN, NAN};
		if (isnan(q.x))
			snprintf(text + n, sizeof text - (size_t)n, "\n(no point in the window to map)");
		else
			snprintf(text + n, sizeof text - (size_t)n, "\n(%.6g, %.6g) -> (%.6g, %.6g)", w.x, w.y,
			         q.x, q.y);
	}
	int tw = font_text_width(text, 1), th = font_text_height(text, 1);
	int y = v.y1 + 12;
	if (y + th > p.y1)
		y = v.y0 - 12 - th >= p.y0 + 20 ? v.y0 - 12 - th : p.y1 - th;
	Rect r = clipping_label_box(p, (Point){v.x0, y}, 0, tw, th);
	font_draw(c, r.x0, r.y0, text, THEME_DIM, 1);
}

void clipping_draw_viewport(Clipping *s, Canvas *c, bool hide)
{
	size_t np = hide && last_is(s, ITEM_POLY) ? s->npolys - 1 : s->npolys;
	size_t nl = hide && last_is(s, ITEM_LINE) ? s->nlines - 1 : s->nlines;
	Rect p = clipping_viewport_panel(s), v = s->vp;
	canvas_fill_rect(c, (Rect){p.x0 - 1, 0, p.x1, p.y1}, THEME_HELP_BG);
	canvas_fill_rect(c, (Rect){p.x0 - 1, 0, p.x0, p.y1}, THEME_AXIS);
	font_draw(c, p.x0 + 11, THEME_CAPTION_Y, "Viewport", THEME_ACCENT, 1);
	ClipRect t;
	Mat3 m = clipping_mapping(s, &t);
	draw_numbers(s, c, m, t, hide);
	canvas_fill_rect(c, v, THEME_BG);
	canvas_frame(c, (Rect){v.x0 - 1, v.y0 - 1, v.x1 + 1, v.y1 + 1}, THEME_ACCENT);
	canvas_fill_rect(c, (Rect){v.x1 - 2, v.y1 - 2, v.x1 + 2, v.y1 + 2}, THEME_ACCENT);
	if (s->keep_aspect) {
		Point lo = clipping_panel_pixel(s, (PointF){t.xmin, t.ymin});
		Point hi = clipping_panel_pixel(s, (PointF){t.xmax, t.ymax});
		canvas_frame(c, (Rect){lo.x, hi.y, hi.x + 1, lo.y + 1}, THEME_DIM);
	}
	Canvas inside = *c;
	canvas_set_clip(&inside, v);
	for (size_t i = 0; i < np; i++) {
		ClipShResult r;
		if (!clipping_sh(s, s->polys[i].v, s->polys[i].n, &r))
			continue;
		size_t n = r.count[r.nstages];
		PointF *d = r.stage[r.nstages]; /* mapped to viewport pixels in place */
		for (size_t k = 0; k < n; k++) {
			Point q = clipping_panel_pixel(s, xf_apply(m, d[k]));
			d[k] = (PointF){q.x, q.y};
		}
		uint32_t col = theme_palette[(i + 3) % THEME_PALETTE_LEN];
		poly_fill_f(&inside, d, n, POLY_EVEN_ODD, fill_colour(col));
		outline(&inside, d, n, col, false);
		clip_sh_free(&r);
	}
	if (!s->win_rect) /* the convex window's edges, mapped */
		for (size_t k = 0; k < s->win_n; k++) {
			Point a = clipping_panel_pixel(s, xf_apply(m, s->win_poly[k]));
			Point b = clipping_panel_pixel(s, xf_apply(m, s->win_poly[(k + 1) % s->win_n]));
			line_draw(&inside, a.x, a.y, b.x, b.y, THEME_DIM);
		}
	/* Lines: the whole line mapped, its pixels kept whose centres map back into the window. */
	Mat3 back, to_device = xf_mul(clipping_panel_to_device(s), m);
	if (!xf_inverse(to_device, &back))
		return;
	for (size_t i = 0; i < nl; i++) {
		Keeper keep = {&inside, s, back, true, theme_palette[i % THEME_PALETTE_LEN]};
		draw_kept(&keep, clipping_panel_pixel(s, xf_apply(m, s->lines[i].a)),
		          clipping_panel_pixel(s, xf_apply(m, s->lines[i].b)));
	}
}
