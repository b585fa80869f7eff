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
#include "cglab/exercise.h"
#include "cglab/trace.h"

typedef struct {
	Trace *t;
	TraceCell *cells; /* room for TRACE_MAX_COLS cells, the caller's */
	bool blank;       /* only each row's first cell (its k), the others blank ... */
	bool given[TRACE_MAX_COLS]; /* ... but these columns (given, not asked), the caller's */
	int decimals; /* > 0: a number's decimals past this many rounded away (the answer key's) */
	/* With blank, row k is printed whole, as given, when given_row(given_ctx, k) says
	 * so (NULL: none is).  A printed cell's text is what given_text writes, where it
	 * returns true (NULL, or false: the trace's own). */
	bool (*given_row)(const void *given_ctx, int64_t k);
	bool (*given_text)(const void *given_ctx, int64_t k, size_t col, char *text, size_t len);
	const void *given_ctx;
} PageTraceSource;

/* Table number table (0 the key itself) of an exercise task's key. */
typedef struct {
	const ExerciseTask *task;
	int table;
} PageTraceTask;

/*
 * page_trace_given makes src (its t set) print what the task gives, as a
 * blank sheet does: its given columns (exercise_col_given), with blank its
 * given rows (exercise_row_given) and its given cells' own words
 * (exercise_given_text).  tt must outlive src's use.
 */
void page_trace_given(PageTraceSource *src, const PageTraceTask *tt);

/*
 * page_trace_row is a PageTable's row: ctx is a PageTraceSource.  A blank
 * cell (PageCell.hand) holds its answer as a hand writes it, decimals to
 * two places, for the table to make room for (page.h), never printed.
 */
bool page_trace_row(void *ctx, int64_t k, PageCell *cells);

/*
 * Copies s to out with each number of more than places decimals rounded to
 * places, trailing zeros dropped ("0.3333333333333333" is 0.3333, "2.50004"
 * 2.5, "-0.00001" 0); a number of fewer decimals, a word, a span "100..298"
 * or a colour 00FF00 is copied as it is.
 */
void page_trace_rounded(const char *s, int places, char *out, size_t size);

#endif
