#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/trace_fill.h"
#include "core/trace_fmt.h"

bool seed_trace_init(SeedTrace *t, const Canvas *c, int x, int y, uint32_t color,
                     bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order)
{
	memset(t, 0, sizeof *t);
	t->order = order;
	return fill_run_init(&t->run, c, x, y, color, boundary_mode, boundary, conn);
}

void seed_trace_free(SeedTrace *t)
{
	fill_run_free(&t->run);
	free(t->frame);
	t->frame = NULL;
}

void seed_trace_rewind(SeedTrace *t)
{
	fill_run_rewind(&t->run);
	t->depth = 0;
	t->set = 0;
	t->failed = false;
}

static bool inside(const SeedTrace *t, int x, int y)
{
	const Canvas *w = &t->run.work;
	return rect_contains(w->clip, x, y) &&
	       fill_run_member(&t->run, w->pixels[(size_t)y * (size_t)w->stride + (size_t)x]);
}

static bool enter(SeedTrace *t, int x, int y, SeedStep *out)
{
	/* Grown by hand as core/fill.c's reserve grows its stack (see there). */
	if (t->depth == t->cap) {
		size_t cap = t->cap ? 2 * t->cap : 1024;
		SeedFrame *f = realloc(t->frame, cap * sizeof *f);
		if (!f) {
			t->failed = true;
			return false;
		}
		t->frame = f;
		t->cap = cap;
	}
	t->run.work.pixels[(size_t)y * (size_t)t->run.work.stride + (size_t)x] = t->run.color;
	int64_t parent = t->depth > 0 ? t->frame[t->depth - 1].k : -1;
	t->frame[t->depth++] = (SeedFrame){x, y, 0, t->set};
	*out = (SeedStep){t->set++, {x, y}, t->depth, parent};
	return true;
}

bool seed_trace_next(SeedTrace *t, SeedStep *out)
{
	if (t->failed)
		return false;
	if (t->set == 0)
		return inside(t, t->run.sx, t->run.sy) && enter(t, t->run.sx, t->run.sy, out);
	while (t->depth > 0) {
		SeedFrame *top = &t->frame[t->depth - 1];
		if (top->next == (int)t->run.conn) {
			t->depth--; /* all neighbours tried: return */
			continue;
		}
		int k = top->next++;
		int nx = top->x + fill_orders[t->order].dx[k], ny = top->y + fill_orders[t->order].dy[k];
		if (inside(t, nx, ny))
			return enter(t, nx, ny, out);
	}
	return false;
}

size_t seed_trace_stack(const SeedTrace *t, Point *out, size_t cap)
{
	for (size_t i = 0; i < cap && i < t->depth; i++)
		out[i] = (Point){t->frame[t->depth - 1 - i].x, t->frame[t->depth - 1 - i].y};
	return t->depth;
}

/* A visit without a parent: the seed. */
static const uint32_t NO_PARENT = UINT32_MAX;

bool seed_record(SeedRecord *r, const Canvas *c, int x, int y, uint32_t color,
                 bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order)
{
	return seed_record_at_most(r, c, x, y, color, boundary_mode, boundary, conn, order,
	                           INT64_MAX);
}

/* Records as trace_span.c's span_record does, alike on purpose: the two
 * tracers and their steps differ in type, so one function would take its tracer
 * through callbacks and casts. */
bool seed_record_at_most(SeedRecord *r, const Canvas *c, int x, int y, uint32_t color,
                         bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order,
                         int64_t max)
{
	*r = (SeedRecord){.x = x, .y = y, .color = color, .boundary = boundary,
	                  .boundary_mode = boundary_mode, .conn = conn, .order = order};
	SeedTrace t;
	if (!seed_trace_init(&t, c, x, y, color, boundary_mode, boundary, conn, order))
		return false;
	r->old = t.run.old;
	size_t cap = 0;
	SeedStep st;
	bool ok = true;
	while (ok && seed_trace_next(&t, &st)) {
		if (r->n == max) {
			r->more = true;
			break;
		}
		if ((size_t)r->n == cap) {
			size_t more = cap ? 2 * cap : 1024;
			SeedVisit *v = realloc(r->visit, more * sizeof *v);
			ok = v != NULL;
			if (!ok)
				break;
			r->visit = v;
			cap = more;
		}
		r->visit[r->n++] = (SeedVisit){st.pixel.x, st.pixel.y, (uint32_t)st.depth,
		                               st.parent < 0 ? NO_PARENT : (uint32_t)st.parent};
	}
	ok = ok && !t.failed;
	seed_trace_free(&t);
	if (!ok)
		seed_record_free(r);
	return ok;
}

void seed_record_free(SeedRecord *r)
{
	free(r->visit);
	r->visit = NULL;
	r->n = 0;
}

bool seed_record_copy(SeedRecord *dst, const SeedRecord *src)
{
	*dst = *src;
	size_t bytes = (size_t)src->n * sizeof *src->visit;
	dst->visit = malloc(bytes ? bytes : 1);
	if (!dst->visit) {
		dst->n = 0;
		return false;
	}
	memcpy(dst->visit, src->visit, bytes);
	return true;
}

size_t seed_record_stack(const SeedRecord *r, int64_t k, Point *out, size_t cap)
{
	uint32_t at = (uint32_t)k;
	for (size_t i = 0; i < cap && at != NO_PARENT; i++, at = r->visit[at].parent)
		out[i] = (Point){r->visit[at].x, r->visit[at].y};
	return r->visit[k].depth;
}

enum { STACK_SHOWN = 4 };

static void seed_destroy(void *state)
{
	seed_record_free(state);
	free(state);
}

static const char *const seed_headers[] = {"order", "x", "y", "depth", "stack (top first)"};

static bool seed_row(Trace *tr, int64_t k, TraceCell *cells)
{
	const SeedRecord *r = tr->state;
	cell_int(&cells[0], k);
	cell_int(&cells[1], r->visit[k].x);
	cell_int(&cells[2], r->visit[k].y);
	cell_int(&cells[3], r->visit[k].depth);
	Point top[STACK_SHOWN];
	size_t depth = seed_record_stack(r, k, top, STACK_SHOWN), len = 0;
	for (size_t i = 0; i < depth && i < STACK_SHOWN; i++)
		len += (size_t)snprintf(cells[4].text + len, sizeof cells[4].text - len, "%s(%d, %d)",
		                        i ? " " : "", top[i].x, top[i].y);
	if (depth > STACK_SHOWN)
		snprintf(cells[4].text + len, sizeof cells[4].text - len, " +%zu more",
		         depth - STACK_SHOWN);
	return true;
}

static const TraceOps seed_ops = {5, seed_headers, seed_row, seed_destroy};

size_t trace_seed_stack(const Trace *t, int64_t k, Point *out, size_t cap)
{
	return seed_record_stack(t->state, k, out, cap);
}

Trace *trace_seed_fill(const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                       uint32_t boundary, Connectivity conn, FillOrder order, int64_t max_rows)
{
	SeedRecord *r = malloc(sizeof *r);
	if (!r ||
	    !seed_record_at_most(r, c, x, y, color, boundary_mode, boundary, conn, order, max_rows)) {
		free(r);
		return NULL;
	}
	return trace_seed_record(r);
}

Trace *trace_seed_record(SeedRecord *r)
{
	const SeedRecord f = *r; /* the fill's arguments, for the title */
	Trace *t = trace_new(&seed_ops, r, f.n);
	if (!t)
		return NULL;
	t->more = f.more;
	const FillOrderInfo *o = &fill_orders[f.order];
	char order[40] = "";
	if (f.order != FILL_ORDER_FLOOD)
		snprintf(order, sizeof order, ", %s order", o->word);
	snprintf(t->title, sizeof t->title, "%s fill, %d-connected%s, seed (%d, %d), fill #%06x",
	         f.boundary_mode ? "Boundary" : "Flood", (int)f.conn, order, f.x, f.y,
	         (unsigned)f.color);
	if (f.boundary_mode)
		trace_note(t, "region: pixels neither the boundary #%06x nor the fill colour",
		           (unsigned)f.boundary);
	else
		trace_note(t, "region: pixels of the seed's colour #%06x", (unsigned)f.old);
	bool eight = f.conn == FILL_8;
	trace_note(t, "fill(x, y): set it, then fill %s%s%s (device y down)", o->names4,
	           eight ? ", " : "", eight ? o->names8 : "");
	trace_note(t, "neighbour order %s: the manual's %s", o->word, eight ? o->source8 : o->source4);
	trace_note(t, "depth: the frames on the stack once the pixel is set; %s%lld pixels in all",
	           f.more ? "more than " : "", (long long)f.n);
	return t;
}
