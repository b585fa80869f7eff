#ifndef CGLAB_TRACE_H
#define CGLAB_TRACE_H

/*
 * Trace tables: every decision of one run of an algorithm, as the textbook
 * (Hearn & Baker, Computer Graphics, C Version) tabulates it.
 *
 * A Trace is a table: column headers and a function producing row k's
 * cells.  Rows are generated on demand from the algorithm's own rules, not
 * kept as text, so a table of a million rows costs the memory of one run:
 * families whose state at step k has a closed form (lines, circles) compute
 * row k directly; the others (accumulating DDA, seed fills) resume their
 * stepper, and restart it when asked for an earlier row, so reading the
 * rows in order costs one run.  Each family also has a typed step API
 * (trace_line.h, trace_circle.h, ...) for a stepper that needs the numbers:
 * the chosen pixel, the candidates, the midpoint tested.
 *
 * A Trace can be followed by another (next): the transformation trace is a
 * table of matrices and then a table of vertices, the Bezier trace the
 * de Casteljau levels and then the Bernstein basis.
 *
 * Cells are short text (numbers already formatted: integers exactly, reals
 * as the shortest decimal that reads back as the same double); the frontend
 * lays them out (app/trace_export.h writes text, CSV and Markdown).
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum {
	TRACE_CELL_MAX = 512, /* bytes of one cell, NUL included; longer lists end in "..." */
	TRACE_MAX_COLS = 12,
	TRACE_TITLE_MAX = 256,
	TRACE_NOTES_MAX = 1024,
};

typedef struct {
	char text[TRACE_CELL_MAX];
	bool numeric; /* a number: right-aligned in text layouts */
} TraceCell;

typedef struct Trace Trace;

/* What a family supplies: its columns and row generator. */
typedef struct {
	size_t ncols;
	const char *const *headers;
	/* row writes the ncols cells of row k, 0 <= k < nrows; false if memory ran out. */
	bool (*row)(Trace *t, int64_t k, TraceCell *cells);
	/* destroy frees the family's state (may be NULL). */
	void (*destroy)(void *state);
} TraceOps;

struct Trace {
	const TraceOps *ops;
	void *state;                  /* the family's */
	int64_t nrows;
	char title[TRACE_TITLE_MAX];  /* one line: what was run */
	char notes[TRACE_NOTES_MAX];  /* lines ('\n' between) stating rules and start values */
	Trace *next;                  /* a further table of the same run, or NULL */
	bool more;                    /* the run goes on past nrows: its builder stopped at a limit */
};

/*
 * trace_new allocates a trace of family ops with state, which it owns: state
 * is destroyed with the trace, or at once if the trace cannot be allocated.
 */
Trace *trace_new(const TraceOps *ops, void *state, int64_t nrows);

size_t trace_cols(const Trace *t);
const char *trace_header(const Trace *t, size_t col);
int64_t trace_rows(const Trace *t);

/*
 * trace_row writes row k's cells (trace_cols of them) into cells; false when
 * k is out of range or memory ran out.
 */
bool trace_row(Trace *t, int64_t k, TraceCell *cells);

/* trace_free frees t and the tables after it. */
void trace_free(Trace *t);

/* trace_note appends a line (printf-style) to t's notes, silently truncated. */
void trace_note(Trace *t, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

/*
 * The constructors, one per algorithm, declared in the family headers:
 * trace_line.h, trace_circle.h, trace_fill.h, trace_clip.h, trace_scan.h,
 * trace_xform.h, trace_curve.h.  Each returns NULL only when memory runs
 * out; any input is accepted (validating a user's arguments is the
 * frontend's job).
 */

#endif
