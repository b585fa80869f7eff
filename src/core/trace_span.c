#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/trace_fill.h"
#include "core/trace_fmt.h"

bool span_trace_init(SpanTrace *t, const Canvas *c, int x, int y, uint32_t color,
                     bool boundary_mode, uint32_t boundary, Connectivity conn)
{
	memset(t, 0, sizeof *t);
	return fill_run_init(&t->run, c, x, y, color, boundary_mode, boundary, conn);
}

void span_trace_free(SpanTrace *t)
{
	fill_run_free(&t->run);
	free(t->stack);
	free(t->queue);
	t->stack = NULL;
	t->queue = NULL;
}

void span_trace_rewind(SpanTrace *t)
{
	fill_run_rewind(&t->run);
	t->depth = t->max_depth = 0;
	t->queued = t->next = 0;
	t->done = 0;
	t->failed = false;
}

static bool member(const SpanTrace *t, uint32_t v)
{
	return fill_run_member(&t->run, v);
}

static void queue(SpanTrace *t, SpanOp op, SpanSegment seg)
{
	if (t->failed)
		return;
	/* Grown as push grows the stack, by hand: core has no grow helper (ui/grow.h
	 * is the labs'), and the two arrays differ in type and first size. */
	if (t->queued == t->qcap) {
		size_t cap = t->qcap ? 2 * t->qcap : 64;
		SpanStep *q = realloc(t->queue, cap * sizeof *q);
		if (!q) {
			t->failed = true;
			return;
		}
		t->queue = q;
		t->qcap = cap;
	}
	t->queue[t->queued++] = (SpanStep){0, op, seg, t->depth};
}

/* fill.c's push: clipped to the canvas clip, empty segments dropped. */
static void push(SpanTrace *t, SpanSegment seg)
{
	const Rect *clip = &t->run.work.clip;
	if (seg.y < clip->y0 || seg.y >= clip->y1 || t->failed)
		return;
	if (seg.lo < clip->x0)
		seg.lo = clip->x0;
	if (seg.hi >= clip->x1)
		seg.hi = clip->x1 - 1;
	if (seg.lo > seg.hi)
		return;
	/* Grown as queue grows the steps, by hand (see there). */
	if (t->depth == t->cap) {
		size_t cap = t->cap ? 2 * t->cap : 256;
		SpanSegment *s = realloc(t->stack, cap * sizeof *s);
		if (!s) {
			t->failed = true;
			return;
		}
		t->stack = s;
		t->cap = cap;
	}
	t->stack[t->depth++] = seg;
	if (t->depth > t->max_depth)
		t->max_depth = t->depth;
	queue(t, SPAN_PUSH, seg);
}

/* Pops and explores one segment as fill.c's span_fill does, queueing its steps. */
static void explore(SpanTrace *t)
{
	Canvas *work = &t->run.work;
	Rect clip = work->clip;
	int e = t->run.conn == FILL_8 ? 1 : 0;
	SpanSegment s = t->stack[--t->depth];
	queue(t, SPAN_POP, s);
	const uint32_t *row = work->pixels + (size_t)s.y * (size_t)work->stride;
	int xx = s.lo;
	while (xx <= s.hi) {
		while (xx <= s.hi && !member(t, row[xx]))
			xx++;
		if (xx > s.hi)
			break;
		int a = xx, b = xx;
		if (a == s.lo)
			while (a > clip.x0 && member(t, row[a - 1]))
				a--;
		while (b + 1 < clip.x1 && member(t, row[b + 1]))
			b++;
		canvas_span(work, s.y, a, b + 1, t->run.color);
		queue(t, SPAN_FILL, (SpanSegment){s.y, a, b, a, b, s.dy});
		push(t, (SpanSegment){s.y + s.dy, a - e, b + e, a, b, s.dy});
		if (a - e <= s.plo - 1)
			push(t, (SpanSegment){s.y - s.dy, a - e, s.plo - 1, a, b, -s.dy});
		if (s.phi + 1 <= b + e)
			push(t, (SpanSegment){s.y - s.dy, s.phi + 1, b + e, a, b, -s.dy});
		xx = b + 2;
		s.lo = xx;
	}
}

bool span_trace_next(SpanTrace *t, SpanStep *out)
{
	if (t->failed)
		return false;
	if (t->next == t->queued) {
		t->queued = t->next = 0;
		if (t->done == 0) {
			const FillRun *r = &t->run;
			bool seed = rect_contains(r->work.clip, r->sx, r->sy) &&
			            member(t, r->work.pixels[(size_t)r->sy * (size_t)r->work.stride + (size_t)r->sx]);
			if (seed)
				push(t, (SpanSegment){r->sy, r->sx, r->sx, r->sx + 1, r->sx, 1});
		} else if (t->depth > 0) {
			explore(t);
		}
		if (t->failed || t->queued == 0)
			return false;
	}
	*out = t->queue[t->next++];
	out->k = t->done++;
	return true;
}

/* Records as trace_fill.c's seed_record_at_most does, on purpose (see there). */
bool span_record(SpanRecord *r, const Canvas *c, int x, int y, uint32_t color,
                 bool boundary_mode, uint32_t boundary, Connectivity conn)
{
	memset(r, 0, sizeof *r);
	SpanTrace t;
	if (!span_trace_init(&t, c, x, y, color, boundary_mode, boundary, conn))
		return false;
	size_t cap = 0;
	SpanStep st;
	bool ok = true;
	while (ok && span_trace_next(&t, &st)) {
		if ((size_t)r->n == cap) {
			size_t more = cap ? 2 * cap : 256;
			SpanStep *v = realloc(r->step, more * sizeof *v);
			ok = v != NULL;
			if (!ok)
				break;
			r->step = v;
			cap = more;
		}
		r->step[r->n++] = st;
	}
	ok = ok && !t.failed;
	span_trace_free(&t);
	if (!ok)
		span_record_free(r);
	return ok;
}

void span_record_free(SpanRecord *r)
{
	free(r->step);
	r->step = NULL;
	r->n = 0;
}

static void span_destroy(void *state)
{
	span_record_free(state);
	free(state);
}

static const char *const span_headers[] = {"step", "op", "y", "x0", "x1", "dir", "depth"};
static const char *const op_names[] = {"push", "pop", "fill"};

static bool span_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const SpanStep *st = &((const SpanRecord *)tr->state)->step[k];
	cell_int(&cells[0], st->k);
	cell_text(&cells[1], "%s", op_names[st->op]);
	cell_int(&cells[2], st->seg.y);
	cell_int(&cells[3], st->seg.lo);
	cell_int(&cells[4], st->seg.hi);
	if (st->op == SPAN_FILL)
		cell_text(&cells[5], "-");
	else
		cell_text(&cells[5], "%s", st->seg.dy > 0 ? "down" : "up");
	cell_int(&cells[6], (int64_t)st->depth);
	return true;
}

static const TraceOps span_ops = {7, span_headers, span_row, span_destroy};

Trace *trace_span_fill(const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                       uint32_t boundary, Connectivity conn)
{
	SpanRecord *r = malloc(sizeof *r);
	if (!r || !span_record(r, c, x, y, color, boundary_mode, boundary, conn)) {
		free(r);
		return NULL;
	}
	Trace *t = trace_new(&span_ops, r, r->n);
	if (!t)
		return NULL;
	snprintf(t->title, sizeof t->title, "%s span fill, %d-connected, seed (%d, %d), fill #%06x",
	         boundary_mode ? "Boundary" : "Flood", (int)conn, x, y, (unsigned)color);
	trace_note(t, "push/pop: explore line y over x0..x1, reached going dir; fill: the run x0..x1 "
	           "of line y");
	trace_note(t, "after a fill: push line y + dir over the run%s, and the leaks past the parent "
	           "on line y - dir", conn == FILL_8 ? " widened by one" : "");
	return t;
}
