#ifndef CGLAB_LASTFILL_H
#define CGLAB_LASTFILL_H

/*
 * The Fill lab's run, for stepping (lab.h's LabSteps): its last fill, kept
 * with the picture as the fill found it.  A step is what the textbook calls
 * one: for a teaching seed fill one pixel set (trace_fill.h's seed record),
 * for a fast span fill one span pushed, popped or filled (its span record),
 * for a scan-line fill one scan line (trace_scan.h).  The picture at any
 * step is kept up to date incrementally from the record, forward by doing
 * steps and backward by restoring their pixels from the picture before,
 * so a step costs what it changes, not the whole fill.  The table comes
 * from the same code as `cglab --trace`: for a seed fill the table of the
 * record already made (trace_seed_record), else the trace run on the
 * picture before.
 */

#include <stdbool.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/fill.h"
#include "cglab/polyfill.h"
#include "cglab/trace.h"
#include "cglab/trace_fill.h"
#include "cglab/trace_scan.h"
#include "ui/zoom.h"

typedef enum { LAST_NONE, LAST_SEED, LAST_SPAN, LAST_SCAN } LastKind;

typedef struct {
	LastKind kind;
	Canvas before, shown;   /* the picture before the fill; it with `at` steps done */
	int64_t at;
	int x, y;               /* the seed */
	uint32_t color, boundary;
	bool boundary_mode;
	Connectivity conn;
	SeedRecord seed;        /* LAST_SEED */
	SpanRecord span;        /* LAST_SPAN */
	ScanTrace scan;         /* LAST_SCAN, with its contours and room for one line */
	Point *pts;
	size_t *counts, ncontours;
	ScanCrossing *active;
	ScanSpan *spans;
} LastFill;

void last_fill_init(LastFill *r);
/* last_fill_free forgets the run: there is none until the next fill. */
void last_fill_free(LastFill *r);

/*
 * last_fill_seed keeps the seed fill from (x, y) of before: a teaching
 * fill (pixel steps, its neighbours tried in order) or a fast one (span
 * steps, which have their own order).  False, with no run, if memory runs
 * out.
 */
bool last_fill_seed(LastFill *r, const Canvas *before, int x, int y, uint32_t color,
                    bool boundary_mode, uint32_t boundary, Connectivity conn, FillOrder order,
                    bool teaching);

/* last_fill_scan keeps the scan-line fill of the contours (poly_fill_contours' arguments). */
bool last_fill_scan(LastFill *r, const Canvas *before, const Point *pts, const size_t *counts,
                    size_t ncontours, FillRule rule, uint32_t color);

/* last_fill_steps is the run's number of steps (0: no run). */
int64_t last_fill_steps(const LastFill *r);

/* last_fill_at is the picture with k steps of the run done, 0 <= k <= steps. */
const Canvas *last_fill_at(LastFill *r, int64_t k);

/* last_fill_trace is the run's table (the caller frees it), or NULL. */
Trace *last_fill_trace(const LastFill *r);

/* last_fill_focus is the pixel of step k - 1 (the seed, or the top scan line, at k = 0). */
Point last_fill_focus(const LastFill *r, int64_t k);

/*
 * last_fill_marks marks step k - 1 over the magnifier: a seed fill's pixel
 * set (filled square) and the frames under it on the stack (thick hollow
 * squares); a span fill's run filled (filled squares) or the segment pushed
 * or popped (thick hollow squares); a scan line's spans filled (filled
 * squares) and its intersections (crosses).
 */
void last_fill_marks(const LastFill *r, const ZoomView *v, Canvas *c, int64_t k);

#endif
