#include <string.h>

#include "cglab/clip.h"
#include "cglab/font.h"
#include "cglab/utf8.h"
#include "ui/label.h"

enum { GAP = 4 }; /* pixels between a point and its label */

void labels_start(Labels *l, Rect bounds)
{
	l->bounds = bounds;
	l->n = 0;
}

void labels_take(Labels *l, Rect r)
{
	if (l->n < LABEL_MAX_TAKEN)
		l->taken[l->n++] = r;
}

static bool meet(Rect a, Rect b)
{
	return !rect_empty(rect_intersect(a, b));
}

static bool inside(Rect r, Rect outer)
{
	return r.x0 >= outer.x0 && r.y0 >= outer.y0 && r.x1 <= outer.x1 && r.y1 <= outer.y1;
}

/* Whether the segment a..b passes within a pixel of r (Liang-Barsky against r grown by one). */
static bool crosses(Rect r, Point a, Point b)
{
	double t0, t1;
	return clip_lb((ClipRect){r.x0 - 1, r.y0 - 1, r.x1, r.y1}, (PointF){a.x, a.y},
	               (PointF){b.x, b.y}, &t0, &t1);
}

static Rect box_at(int x, int y, int w, int h)
{
	return (Rect){x, y, x + w, y + h};
}

Point labels_place(Labels *l, Point anchor, Point other, const char *text)
{
	/* The glyphs' box with a pixel around it for an outline (font_draw_outlined). */
	int w = font_text_width(text, 1) - (FONT_CELL_W - FONT_GLYPH_W) + 2;
	int h = FONT_GLYPH_H + 2, ax = anchor.x, ay = anchor.y;
	/* The eight places, each with the direction (dx, dy) in which it lies from the anchor. */
	const struct {
		int x, y, dx, dy;
	} places[8] = {
		{ax + GAP, ay - GAP - h, 1, -1},      {ax + GAP, ay + GAP, 1, 1},
		{ax - GAP - w, ay - GAP - h, -1, -1}, {ax - GAP - w, ay + GAP, -1, 1},
		{ax + GAP + 1, ay - h / 2, 1, 0},     {ax - GAP - 1 - w, ay - h / 2, -1, 0},
		{ax - w / 2, ay - GAP - 1 - h, 0, -1}, {ax - w / 2, ay + GAP + 1, 0, 1},
	};
	/*
	 * Facing away from the segment first: the largest dot product with
	 * anchor - other; for a lone point the order above (above right first).
	 */
	int order[8];
	int64_t score[8];
	for (int i = 0; i < 8; i++) {
		score[i] = (int64_t)places[i].dx * (ax - other.x) + (int64_t)places[i].dy * (ay - other.y);
		order[i] = i;
		for (int j = i; j > 0 && score[order[j]] > score[order[j - 1]]; j--) {
			int t = order[j];
			order[j] = order[j - 1];
			order[j - 1] = t;
		}
	}
	/*
	 * The eight places, then the same directions farther out (up to a few
	 * lines away); first clear of the segment, then across it if need be.
	 */
	Rect chosen = {0, 0, 0, 0};
	bool found = false;
	for (int pass = 0; pass < 2 && !found; pass++)
		for (int far = 0; far < 6 && !found; far++)
			for (int k = 0; k < 8 && !found; k++) {
				int i = order[k];
				Rect r = box_at(places[i].x + places[i].dx * far * h,
				                places[i].y + places[i].dy * far * h, w, h);
				if (!inside(r, l->bounds) || (pass == 0 && crosses(r, anchor, other)))
					continue;
				bool free = true;
				for (size_t t = 0; t < l->n && free; t++)
					free = !meet(r, l->taken[t]);
				if (free) {
					chosen = r;
					found = true;
				}
			}
	if (!found) {
		/* Only inside the canvas: the first place, pushed in from the edges. */
		chosen = box_at(places[order[0]].x, places[order[0]].y, w, h);
		int sx = chosen.x1 > l->bounds.x1 ? l->bounds.x1 - chosen.x1 : 0;
		int sy = chosen.y1 > l->bounds.y1 ? l->bounds.y1 - chosen.y1 : 0;
		chosen = box_at(chosen.x0 + sx, chosen.y0 + sy, w, h);
		if (chosen.x0 < l->bounds.x0)
			chosen = box_at(l->bounds.x0, chosen.y0, w, h);
		if (chosen.y0 < l->bounds.y0)
			chosen = box_at(chosen.x0, l->bounds.y0, w, h);
	}
	labels_take(l, chosen);
	return (Point){chosen.x0 + 1, chosen.y0 + 1};
}

bool label_fit(char *out, size_t len, const char *s, int width)
{
	if (len == 0)
		return false;
	size_t n = strlen(s);
	size_t room = width > 0 ? (size_t)width / FONT_CELL_W : 0; /* characters that fit */
	if (utf8_count(s, n) <= room && n < len) {
		memcpy(out, s, n + 1);
		return false;
	}
	/* keep is in bytes: the characters that fit before "...", and out's room. */
	size_t keep = utf8_prefix(s, n, room >= 3 ? room - 3 : 0);
	if (keep + 4 > len) /* out's room, backed off a sequence's continuation bytes */
		for (keep = len > 4 ? len - 4 : 0; keep > 0 && ((unsigned char)s[keep] & 0xc0) == 0x80;)
			keep--;
	size_t cut = keep;
	while (cut > 0 && s[cut] != ' ')
		cut--;
	if (cut == 0)
		cut = keep; /* no whole word fits: cut inside the first */
	while (cut > 0 && (s[cut - 1] == ' ' || s[cut - 1] == ',' || s[cut - 1] == '|'))
		cut--;
	memcpy(out, s, cut);
	memcpy(out + cut, "...", 4);
	return true;
}
