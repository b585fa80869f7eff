#include <stdio.h>
#include <string.h>

#include "app/page_trace.h"

bool page_trace_blank_widths(PageTraceSource *s)
{
	size_t cols = trace_cols(s->t);
	for (size_t j = 0; j < cols; j++)
		s->width[j] = 12;
	for (int64_t k = 0; k < trace_rows(s->t); k++) {
		if (!trace_row(s->t, k, s->cells))
			return false;
		for (size_t j = 0; j < cols; j++) {
			size_t n = 2 * strlen(s->cells[j].text);
			if (n > s->width[j])
				s->width[j] = n;
		}
	}
	return true;
}

bool page_trace_row(void *ctx, int64_t k, PageCell *cells)
{
	PageTraceSource *s = ctx;
	if (!trace_row(s->t, k, s->cells))
		return false;
	for (size_t j = 0; j < trace_cols(s->t); j++) {
		snprintf(cells[j].text, sizeof cells[j].text, "%s", s->cells[j].text);
		if (s->blank && j && !s->given[j]) {
			size_t n = s->width[j] < sizeof cells[j].text ? s->width[j] : sizeof cells[j].text - 1;
			memset(cells[j].text, ' ', n);
			cells[j].text[n] = 0;
		}
		cells[j].numeric = s->cells[j].numeric;
	}
	return true;
}
