#include <stdlib.h>
#include <string.h>

#include "labs/fill/lastfill.h"
#include "ui/theme.h"

enum { STACK_MARKED = 4 }; /* the frames marked over the magnifier, the pixel's own first */

void last_fill_init(LastFill *r)
{
	memset(r, 0, sizeof *r);
}

void last_fill_free(LastFill *r)
{
	canvas_free(&r->before);
	canvas_free(&r->shown);
	seed_record_free(&r->seed);
	span_record_free(&r->span);
	scan_trace_free(&r->scan);
	free(r->pts);
	free(r->counts);
	free(r->active);
	free(r->spans);
	last_fill_init(r);
}

/* Keeps before twice: as it was, and as shown at step 0. */
static bool keep_pictures(LastFill *r, const Canvas *before)
{
	if (!canvas_new(&r->before, before->width, before->height) ||
	    !canvas_new(&r->shown, before->width, before->height))
		return false;
	canvas_copy(&r->before, before, r->before.clip);
	canvas_copy(&r->shown, before, r->shown.clip);
	r->at = 0;
	return true;
}

bool last_fill_seed(LastFill *r, const Canvas *before, int x, int y, uint32_t color,
                    bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order,
                    bool teaching)
{
	last_fill_free(r);
	*r = (LastFill){.kind = teaching ? LAST_SEED : LAST_SPAN, .x = x, .y = y, .color = color,
	                .boundary = boundary, .boundary_mode = boundary_mode, .conn = conn};
	bool ok = keep_pictures(r, before) &&
	          (teaching ? seed_record(&r->seed, before, x, y, color, boundary_mode, boundary, conn,
	                                  order)
	                    : span_record(&r->span, before, x, y, color, boundary_mode, boundary, conn));
	if (!ok)
		last_fill_free(r);
	return ok;
}

bool last_fill_scan(LastFill *r, const Canvas *before, const Point *pts, const size_t *counts,
                    size_t ncontours, FillRule rule, uint32_t color)
{
	last_fill_free(r);
	r->kind = LAST_SCAN;
	r->color = color;
	size_t n = 0;
	for (size_t c = 0; c < ncontours; c++)
		n += counts[c];
	r->pts = malloc((n ? n : 1) * sizeof *r->pts);
	r->counts = malloc((ncontours ? ncontours : 1) * sizeof *r->counts);
	r->active = malloc((n ? n : 1) * sizeof *r->active);
	r->spans = malloc((n / 2 + 1) * sizeof *r->spans);
	bool ok = r->pts && r->counts && r->active && r->spans && keep_pictures(r, before) &&
	          scan_trace_init_contours(&r->scan, pts, counts, ncontours, rule);
	if (ok) {
		scan_trace_limit_rows(&r->scan, 0, before->height); /* the lines that can be drawn */
		memcpy(r->pts, pts, n * sizeof *pts);
		memcpy(r->counts, counts, ncontours * sizeof *counts);
		r->ncontours = ncontours;
	} else {
		last_fill_free(r);
	}
	return ok;
}

int64_t last_fill_steps(const LastFill *r)
{
	switch (r->kind) {
	case LAST_SEED:
		return r->seed.n;
	case LAST_SPAN:
		return r->span.n;
	case LAST_SCAN:
		return r->scan.rows;
	default:
		return 0;
	}
}

static int clamp_x(const Canvas *c, int64_t x)
{
	return x < -1 ? -1 : x > c->width + 1 ? c->width + 1 : (int)x;
}

/* Scan line k's spans into r->spans; their number. */
static size_t scan_spans(const LastFill *r, int64_t k)
{
	size_t ns;
	scan_trace_line(&r->scan, k, r->active, r->spans, &ns);
	return ns;
}

/* Does step k (forward) or undoes it (restoring its pixels from before). */
static void step(LastFill *r, int64_t k, bool forward)
{
	Canvas *c = &r->shown;
	const Canvas *b = &r->before;
	if (r->kind == LAST_SEED) {
		const SeedVisit *v = &r->seed.visit[k];
		canvas_put(c, v->x, v->y, forward ? r->color : canvas_get(b, v->x, v->y, 0));
	} else if (r->kind == LAST_SPAN) {
		const SpanStep *s = &r->span.step[k];
		if (s->op != SPAN_FILL)
			return;
		if (forward)
			canvas_span(c, s->seg.y, s->seg.lo, s->seg.hi + 1, r->color);
		else
			canvas_copy(c, b, (Rect){s->seg.lo, s->seg.y, s->seg.hi + 1, s->seg.y + 1});
	} else if (r->kind == LAST_SCAN) {
		int y = (int)(r->scan.y0 + k);
		if (!forward) {
			canvas_copy(c, b, (Rect){0, y, c->width, y + 1});
			return;
		}
		size_t ns = scan_spans(r, k);
		for (size_t i = 0; i < ns; i++)
			canvas_span(c, y, clamp_x(c, r->spans[i].x0), clamp_x(c, r->spans[i].x1), r->color);
	}
}

const Canvas *last_fill_at(LastFill *r, int64_t k)
{
	for (; r->at < k; r->at++)
		step(r, r->at, true);
	for (; r->at > k; r->at--)
		step(r, r->at - 1, false);
	return &r->shown;
}

Trace *last_fill_trace(const LastFill *r)
{
	switch (r->kind) {
	case LAST_SEED: {
		/* The table of the recorded fill, as trace_seed_fill makes it, without filling again. */
		SeedRecord *copy = malloc(sizeof *copy);
		if (!copy || !seed_record_copy(copy, &r->seed)) {
			free(copy);
			return NULL;
		}
		return trace_seed_record(copy);
	}
	case LAST_SPAN:
		return trace_span_fill(&r->before, r->x, r->y, r->color, r->boundary_mode, r->boundary,
		                       r->conn);
	case LAST_SCAN: {
		Trace *t = trace_scanline_contours(r->pts, r->counts, r->ncontours, r->scan.rule);
		if (t)
			trace_scanline_limit_rows(t, 0, r->before.height);
		return t;
	}
	default:
		return NULL;
	}
}

Point last_fill_focus(const LastFill *r, int64_t k)
{
	if (r->kind == LAST_SCAN) {
		int y = (int)(r->scan.y0 + (k > 0 ? k - 1 : 0));
		size_t ns = k > 0 ? scan_spans(r, k - 1) : 0;
		return (Point){ns ? clamp_x(&r->shown, r->spans[0].x0) : r->pts[0].x, y};
	}
	if (k <= 0)
		return (Point){r->x, r->y};
	if (r->kind == LAST_SEED)
		return (Point){r->seed.visit[k - 1].x, r->seed.visit[k - 1].y};
	const SpanSegment *s = &r->span.step[k - 1].seg;
	return (Point){s->lo, s->y};
}

/* Marks pixels lo..hi of row y, only those the view can show. */
static void mark_run(const ZoomView *v, Canvas *c, int y, int64_t lo, int64_t hi, ZoomMark kind,
                     uint32_t color)
{
	int cols, rows;
	zoom_cells(v, &cols, &rows);
	if (lo < v->left - 1)
		lo = v->left - 1;
	if (hi > (int64_t)v->left + cols)
		hi = (int64_t)v->left + cols;
	for (int64_t x = lo; x <= hi; x++)
		zoom_mark(v, c, (int)x, y, kind, color);
}

void last_fill_marks(const LastFill *r, const ZoomView *v, Canvas *c, int64_t k)
{
	if (k <= 0 || k > last_fill_steps(r))
		return;
	if (r->kind == LAST_SEED) {
		Point stack[STACK_MARKED];
		size_t depth = seed_record_stack(&r->seed, k - 1, stack, STACK_MARKED);
		for (size_t i = 1; i < depth && i < STACK_MARKED; i++)
			zoom_mark(v, c, stack[i].x, stack[i].y, ZOOM_CURRENT, THEME_CURRENT);
		zoom_mark(v, c, stack[0].x, stack[0].y, ZOOM_CHOSEN, THEME_CHOSEN);
	} else if (r->kind == LAST_SPAN) {
		const SpanStep *s = &r->span.step[k - 1];
		bool fill = s->op == SPAN_FILL;
		mark_run(v, c, s->seg.y, s->seg.lo, s->seg.hi, fill ? ZOOM_CHOSEN : ZOOM_CURRENT,
		         fill ? THEME_CHOSEN : THEME_CURRENT);
	} else if (r->kind == LAST_SCAN) {
		int y = (int)(r->scan.y0 + k - 1);
		size_t ns, na = scan_trace_line(&r->scan, k - 1, r->active, r->spans, &ns);
		for (size_t i = 0; i < ns; i++)
			mark_run(v, c, y, r->spans[i].x0, r->spans[i].x1 - 1, ZOOM_CHOSEN, THEME_CHOSEN);
		for (size_t i = 0; i < na; i++)
			zoom_midpoint(v, c, (PointF){r->active[i].x, y}, THEME_MIDPOINT);
	}
}
