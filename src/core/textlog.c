#include <stdlib.h>
#include <string.h>

#include "cglab/textlog.h"

/* The logs attached now, most recent first: usually none, in a test one. */
static TextLog *attached;

static void detach(const TextLog *log)
{
	for (TextLog **p = &attached; *p; p = &(*p)->next)
		if (*p == log) {
			*p = log->next;
			return;
		}
}

/* The log attached to the memory c's pixels lie in, or NULL (at once when none is attached). */
static TextLog *log_of(const Canvas *c)
{
	for (TextLog *log = attached; log; log = log->next)
		if (c->pixels >= log->base && c->pixels < log->base + (size_t)log->stride * (size_t)log->rows)
			return log;
	return NULL;
}

void textlog_start(TextLog *log, const Canvas *c)
{
	textlog_free(log);
	for (TextLog *old; (old = log_of(c));)
		detach(old);
	log->base = c->pixels;
	log->stride = c->stride;
	log->rows = c->height;
	log->next = attached;
	attached = log;
}

void textlog_free(TextLog *log)
{
	detach(log);
	for (size_t i = 0; i < log->n; i++)
		free(log->boxes[i].text);
	free(log->boxes);
	*log = (TextLog){0};
}

/* The offset of view c's origin in log's coordinates (views share the stride). */
static void origin(const TextLog *log, const Canvas *c, int *dx, int *dy)
{
	ptrdiff_t off = c->pixels - log->base;
	*dx = (int)(off % log->stride);
	*dy = (int)(off / log->stride);
}

static Rect moved(Rect r, int dx, int dy)
{
	return (Rect){r.x0 + dx, r.y0 + dy, r.x1 + dx, r.y1 + dy};
}

static bool inside(Rect inner, Rect outer)
{
	return inner.x0 >= outer.x0 && inner.y0 >= outer.y0 && inner.x1 <= outer.x1 &&
	       inner.y1 <= outer.y1;
}

static bool meet(Rect a, Rect b)
{
	return !rect_empty(rect_intersect(a, b));
}

/* Whether a and b are the same string or panel drawn at the same place. */
static bool same(const TextBox *a, const TextBox *b)
{
	return a->kind == b->kind && !memcmp(&a->box, &b->box, sizeof a->box) && a->x == b->x &&
	       a->y == b->y && a->scale == b->scale && a->color == b->color &&
	       (a->text == b->text || (a->text && b->text && !strcmp(a->text, b->text)));
}

/* Appends b, drawn on c, to log unless the same box is there already (drawn again on top). */
static void add(TextLog *log, const Canvas *c, TextBox b)
{
	int dx, dy;
	origin(log, c, &dx, &dy);
	b.clipped = !inside(b.box, c->clip);
	b.box = moved(b.box, dx, dy);
	b.x += dx;
	b.y += dy;
	for (size_t i = 0; i < log->n; i++)
		if (same(&log->boxes[i], &b) && textlog_live(log, i)) {
			free(b.text);
			return;
		}
	if (log->n == log->cap) {
		size_t cap = log->cap ? 2 * log->cap : 64;
		TextBox *grown = realloc(log->boxes, cap * sizeof *grown);
		if (!grown) {
			free(b.text);
			log->incomplete = true;
			return;
		}
		log->boxes = grown;
		log->cap = cap;
	}
	log->boxes[log->n++] = b;
}

bool textlog_recording(const Canvas *c)
{
	return log_of(c) != NULL;
}

void textlog_line(const Canvas *c, Rect box, int x, int y, const char *s, size_t n,
                  uint32_t color, int scale)
{
	TextLog *log = log_of(c);
	if (!log)
		return;
	char *copy = malloc(n + 1);
	if (!copy) {
		log->incomplete = true;
		return;
	}
	memcpy(copy, s, n);
	copy[n] = 0;
	add(log, c, (TextBox){TEXT_INK, box, false, x, y, scale, color, log->scenery, copy});
}

void textlog_panel(const Canvas *c, Rect r)
{
	TextLog *log = log_of(c);
	if (log)
		add(log, c, (TextBox){.kind = TEXT_PANEL, .box = r});
}

void textlog_cover(const Canvas *c, Rect r)
{
	TextLog *log = log_of(c);
	if (log)
		add(log, c, (TextBox){.kind = TEXT_COVER, .box = r});
}

void textlog_scenery(const Canvas *c, bool on)
{
	TextLog *log = log_of(c);
	if (log)
		log->scenery = on;
}

bool textlog_live(const TextLog *log, size_t i)
{
	if (log->boxes[i].kind == TEXT_COVER)
		return false;
	for (size_t k = i + 1; k < log->n; k++)
		if (log->boxes[k].kind == TEXT_COVER && meet(log->boxes[k].box, log->boxes[i].box))
			return false;
	return true;
}

bool textlog_overlap(const TextLog *log, size_t *i, size_t *j)
{
	for (size_t b = 1; b < log->n; b++) {
		if (!textlog_live(log, b))
			continue;
		const TextBox *later = &log->boxes[b];
		for (size_t a = 0; a < b; a++) {
			const TextBox *earlier = &log->boxes[a];
			if (!textlog_live(log, a) || !meet(earlier->box, later->box))
				continue;
			if (earlier->kind == TEXT_PANEL && later->kind != TEXT_COVER &&
			    inside(later->box, earlier->box))
				continue; /* the panel's own text (or outlined text, a panel itself) */
			*i = a;
			*j = b;
			return true;
		}
	}
	return false;
}
