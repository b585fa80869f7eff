#ifndef CGLAB_TABLEPANEL_H
#define CGLAB_TABLEPANEL_H

/*
 * The trace-table panel every lab shares: a table of an algorithm's steps
 * drawn beside the picture, with the current step's row highlighted.
 *
 * Rows are produced on demand by the source's cell function, only for the
 * rows on screen, so a table of a million rows costs no more to show than
 * one of ten.  Row r is the step that takes the stepper from k = r to
 * k = r + 1 (stepper.h): with k steps done, row k - 1 is the one just taken
 * and is highlighted.
 */

#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"

enum {
	TABLE_MAX_COLS = 12,
	TABLE_CELL_LEN = 512,  /* a cell shows at most TABLE_CELL_LEN - 1 bytes */
	TABLE_MAX_DRAWN = 256, /* rows table_row_at knows the place of: more than any screen has */
};

typedef struct {
	const char *title;           /* shown above the header, e.g. "Bresenham: p0 = 2dy - dx" */
	size_t ncols;                /* 1..TABLE_MAX_COLS */
	const char *const *headers;  /* ncols column names */
	int64_t nrows;
	/* cell writes row's column col (0 <= row < nrows) into buf. */
	void (*cell)(const void *ctx, int64_t row, size_t col, char *buf, size_t len);
	const void *ctx;
	/* notes (may be NULL): lines ('\n' between) shown between the title and the header */
	const char *notes;
} TableSource;

typedef struct {
	int64_t top;     /* the first row shown */
	bool pinned;     /* scrolled by hand: stop following the current row */
	size_t col;      /* the first column shown: the ones before it are scrolled off to the left */
	/* Where the last table_draw put its rows (table_row_at): drawn rows from drawn_top, row
	   drawn_top + i ending ends[i] pixels below the first one's top.  Zero until drawn. */
	int64_t drawn_top;
	int drawn;
	int ends[TABLE_MAX_DRAWN];
} TableView;

/*
 * table_panel is where the panel goes on a canvas of width x height: the
 * left part of the canvas below the caption, leaving the right for the
 * magnifier (zoom.h).
 */
Rect table_panel(int width, int height);

/*
 * table_full is where the table goes when it takes the whole canvas below
 * the caption (T twice): the magnifier and the picture are hidden under it.
 */
Rect table_full(int width, int height);

/* table_height is the height that shows the title, the header and nrows rows (no notes). */
int table_height(int64_t nrows);

/* table_source_height is the height that shows src's title, notes, header and rows, a line each. */
int table_source_height(const TableSource *src);

/* table_rows_visible is how many rows fit in r under the title and header (no notes). */
int table_rows_visible(Rect r);

/*
 * table_draw draws src into r with current (or -1) highlighted.  Unless
 * the view is pinned, it first scrolls so that current is on screen.  Text
 * is never cut at r's edge: a title too wide is shortened after a word; a
 * column that does not fit whole is narrowed to the room left when at
 * least a dozen characters (or, for the first column shown, a few) fit
 * there, and left out when not; a cell wider than its column wraps onto
 * more lines (after a space, a space after ')' first, inside a word only
 * when no space fits), its row as high as its tallest cell.  Only a row
 * taller than all of r is cut.  Columns from view->col on are shown; the
 * header says how many are off to the right ("+N more") and, when the view
 * is scrolled sideways, to the left ("<N"), and table_scroll_cols reaches
 * them all.
 */
void table_draw(Canvas *c, Rect r, const TableSource *src, int64_t current, TableView *view);

/* table_scroll moves the view by delta rows (pinning it); table_follow unpins. */
void table_scroll(TableView *view, const TableSource *src, Rect r, int64_t delta);
/* table_scroll_cols moves the first column shown by delta, within 0 .. ncols - 1. */
void table_scroll_cols(TableView *view, const TableSource *src, int delta);
void table_follow(TableView *view);

/* table_row_at is the row under (x, y) as the view was last drawn in r, or -1. */
int64_t table_row_at(Rect r, const TableView *view, const TableSource *src, int x, int y);

#endif
