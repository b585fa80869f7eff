#ifndef CGLAB_TRACE_FILL_H
#define CGLAB_TRACE_FILL_H

/*
 * Step recorder of the teaching seed fills (fill.h): flood fill and
 * boundary fill in the textbook recursive order, fill(x, y) = set the
 * pixel, then fill each neighbour in turn in the order chosen
 * (fill_order.h: FloodFill4's right, left, down, up, or boundaryFill4's
 * right, down, left, up; for 8-connectivity then the diagonals), kept on
 * an explicit stack of frames as fill_flood_teaching does.  One
 * step is one pixel set: its order (0 first), the pixel, the stack depth at
 * which it was set, and the stack's top frames.
 *
 * The stepper owns a copy of the canvas as it was and a working copy it
 * fills (FillRun), so the caller's canvas is never touched.  Steps come in
 * order; seed_record keeps them all, for the tables and for stepping back.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/fill.h"
#include "cglab/geom.h"
#include "cglab/trace.h"
#include "core/fill_run.h"

typedef struct {
	int x, y, next; /* a pixel and the next neighbour to try */
	int64_t k;      /* the step that set the pixel */
} SeedFrame;

typedef struct {
	FillRun run;
	FillOrder order;    /* the order in which a frame tries its neighbours */
	SeedFrame *frame;
	size_t depth, cap;
	int64_t set;        /* pixels set so far */
	bool failed;        /* the stack could not grow */
} SeedTrace;

typedef struct {
	int64_t k;
	Point pixel;
	size_t depth;
	int64_t parent;     /* the step that set the pixel below on the stack, or -1 */
} SeedStep;

/*
 * seed_trace_init copies c and prepares the fill from (x, y): a flood fill
 * of the seed's colour, or (boundary_mode) a boundary fill up to pixels of
 * colour boundary, trying neighbours in order.  False if memory runs out.
 */
bool seed_trace_init(SeedTrace *t, const Canvas *c, int x, int y, uint32_t color,
                     bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order);
void seed_trace_free(SeedTrace *t);

/* seed_trace_rewind goes back to the canvas as it was. */
void seed_trace_rewind(SeedTrace *t);

/* seed_trace_next sets the next pixel; false when the fill is complete (or t->failed). */
bool seed_trace_next(SeedTrace *t, SeedStep *out);

/* seed_trace_stack writes the stack's frames top first, at most cap; returns the depth. */
size_t seed_trace_stack(const SeedTrace *t, Point *out, size_t cap);

/*
 * A seed fill's steps, recorded for any order of reading: step k set pixel
 * (x, y) at stack depth depth, on top of the frame of step parent (or
 * UINT32_MAX for the seed).  The frames on the stack once a pixel is set
 * are the steps on its chain of parents, since a frame is pushed over the
 * one whose neighbour it is; so the stack of any step is read back from the
 * record.  16 bytes a pixel.
 */
typedef struct {
	int32_t x, y;
	uint32_t depth, parent;
} SeedVisit;

typedef struct {
	SeedVisit *visit;   /* visit[k] for k < n, on the heap */
	int64_t n;
	uint32_t old;       /* the seed's colour before the fill */
	/* The fill recorded: seed_record's arguments. */
	int x, y;
	uint32_t color, boundary;
	bool boundary_mode;
	Connectivity conn;
	FillOrder order;
	bool more;          /* seed_record_at_most stopped with pixels still to set */
} SeedRecord;

/* seed_record runs the fill to the end and records it; false if memory runs out. */
bool seed_record(SeedRecord *r, const Canvas *c, int x, int y, uint32_t color,
                 bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order);
/*
 * seed_record_at_most records the first max steps only (so the memory is
 * 16 bytes a step and the stack of those steps, whatever the picture), and
 * sets r->more when the fill would go on.
 */
bool seed_record_at_most(SeedRecord *r, const Canvas *c, int x, int y, uint32_t color,
                         bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order,
                         int64_t max);
void seed_record_free(SeedRecord *r);
/* seed_record_copy makes dst a copy of src; false if memory runs out. */
bool seed_record_copy(SeedRecord *dst, const SeedRecord *src);

/* seed_record_stack writes step k's stack top first, at most cap frames; returns the depth. */
size_t seed_record_stack(const SeedRecord *r, int64_t k, Point *out, size_t cap);

/*
 * The table "order,x,y,depth,stack (top first)" of the first max_rows steps
 * (the trace's more is set when the fill goes on); its title names the
 * neighbour order when it is not the first (FILL_ORDER_FLOOD), a note
 * always does.
 */
Trace *trace_seed_fill(const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                       uint32_t boundary, Connectivity conn, FillOrder order, int64_t max_rows);
/*
 * trace_seed_record is the same table of a fill already recorded; it takes
 * r (on the heap), which is freed with the trace, or at once if there is
 * no memory for the trace.
 */
Trace *trace_seed_record(SeedRecord *r);
/*
 * trace_seed_stack writes row k's whole stack, top first, at most cap
 * frames, of t, a table of trace_seed_fill or trace_seed_record (whose
 * stack cell shows the top four frames and "+N more"); returns the depth.
 */
size_t trace_seed_stack(const Trace *t, int64_t k, Point *out, size_t cap);

/*
 * Step recorder of the span fills (fill_flood, fill_boundary: Heckbert's
 * seed fill, fill.h).  A segment asks for line y to be explored over
 * [lo, hi], reached from the run [plo, phi] of line y - dy.  Each step is
 * one stack operation or one run filled, in the span fill's order:
 *     push   a segment (clipped to the canvas clip; empty ones are not pushed)
 *     pop    the segment on top, which is then explored:
 *     fill   each run [a, b] of region pixels found in it, followed by the
 *            pushes of line y + dy over [a - e, b + e] and of the leaks
 *            back onto line y - dy beyond the parent (e = 1 for
 *            8-connectivity, 0 for 4).
 * The first step pushes the seed's line.  depth is the stack's size after
 * the step.  Like the seed stepper it works on its own copy of the canvas
 * (FillRun), and span_record keeps its steps.
 */
typedef enum {
	SPAN_PUSH,
	SPAN_POP,
	SPAN_FILL,
} SpanOp;

typedef struct {
	int y, lo, hi, plo, phi, dy;
} SpanSegment;

typedef struct {
	int64_t k;
	SpanOp op;
	SpanSegment seg;    /* push and pop: the segment; fill: y, lo = a, hi = b */
	size_t depth;
} SpanStep;

typedef struct {
	FillRun run;
	SpanSegment *stack;
	size_t depth, cap, max_depth;
	SpanStep *queue;    /* the steps of the segment being explored */
	size_t queued, next, qcap;
	int64_t done;       /* steps returned so far */
	bool failed;
} SpanTrace;

bool span_trace_init(SpanTrace *t, const Canvas *c, int x, int y, uint32_t color,
                     bool boundary_mode, uint32_t boundary, Connectivity conn);
void span_trace_free(SpanTrace *t);
void span_trace_rewind(SpanTrace *t);
/* span_trace_next returns the next step; false when the fill is complete (or t->failed). */
bool span_trace_next(SpanTrace *t, SpanStep *out);

/* A span fill's steps, all of them, recorded as span_trace_next gives them. */
typedef struct {
	SpanStep *step;     /* step[k] for k < n, on the heap */
	int64_t n;
} SpanRecord;

/* span_record runs the fill to the end and records it; false if memory runs out. */
bool span_record(SpanRecord *r, const Canvas *c, int x, int y, uint32_t color,
                 bool boundary_mode, uint32_t boundary, Connectivity conn);
void span_record_free(SpanRecord *r);

/* The table "step,op,y,x0,x1,dir,depth". */
Trace *trace_span_fill(const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                       uint32_t boundary, Connectivity conn);

#endif
