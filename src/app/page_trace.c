#include <stdio.h>

#include "app/page_trace.h"

bool page_trace_row(void *ctx, int64_t k, PageCell *cells)
{
	PageTraceSource *s = ctx;
	if (!trace_row(s->t, k, s->cells))
		return false;
	for (size_t j = 0; j < trace_cols(s->t); j++) {
		/* A blank cell is a dozen spaces wide, room for a hand's writing. */
		snprintf(cells[j].text, sizeof cells[j].text, "%s",
		         s->blank && j ? "            " : s->cells[j].text);
		cells[j].numeric = s->cells[j].numeric;
	}
	return true;
}
