#ifndef CGLAB_PAGE_TRACE_H
#define CGLAB_PAGE_TRACE_H

/*
 * A trace table (cglab/trace.h) as a printable page's table source
 * (page.h): the journal prints a run's table with it, an exercise sheet a
 * task's table, whole for the key or blank for a student to fill.
 */

#include <stdbool.h>
#include <stdint.h>

#include "app/page.h"
#include "cglab/trace.h"

typedef struct {
	Trace *t;
	TraceCell *cells; /* room for TRACE_MAX_COLS cells, the caller's */
	bool blank;       /* only each row's first cell (its k), the others blank ... */
	bool given[TRACE_MAX_COLS]; /* ... but these columns (given, not asked), the caller's */
	/* A blank column's width in spaces, the same in every row so that a blank
	 * cell tells nothing of its own answer: page_trace_blank_widths sets it. */
	size_t width[TRACE_MAX_COLS];
} PageTraceSource;

/*
 * For a blank table: each column as wide as its longest answer written by
 * hand (two spaces a character, a space being about half a digit wide; 12
 * at least), read from every row of s->t.  False if memory ran out.
 */
bool page_trace_blank_widths(PageTraceSource *s);

/* page_trace_row is a PageTable's row: ctx is a PageTraceSource. */
bool page_trace_row(void *ctx, int64_t k, PageCell *cells);

#endif
