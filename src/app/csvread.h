#ifndef CGLAB_CSVREAD_H
#define CGLAB_CSVREAD_H

/*
 * Reading one CSV line (RFC 4180, as trace_export.h writes it and as
 * spreadsheets save it): cells separated by commas, a cell in double
 * quotes may hold commas, a doubled quote is one quote.  A trailing CR
 * (a file saved on Windows) is dropped.  Quoted cells spanning lines are
 * not read: an answer table has none.
 */

#include <stdbool.h>
#include <stddef.h>

/*
 * csv_split splits line (no newline; modified in place) into its cells:
 * cells[i] for i < max point into line, *n is the count (which may be
 * more than max).  false with why when a quote is not closed or is
 * followed by something other than a comma.
 */
bool csv_split(char *line, char **cells, size_t max, size_t *n, char *why, size_t len);

/* csv_trim removes the blanks around a cell, in place; the cell's new start. */
char *csv_trim(char *cell);

#endif
