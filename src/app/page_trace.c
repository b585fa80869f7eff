#include <stdio.h>
#include <string.h>

#include "app/page_trace.h"

bool page_trace_row(void *ctx, int64_t k, PageCell *cells)
{
	PageTraceSource *s = ctx;
	if (!trace_row(s->t, k, s->cells))
		return false;
	for (size_t j = 0; j < trace_cols(s->t); j++) {
		snprintf(cells[j].text, sizeof cells[j].text, "%s", s->cells[j].text);
		if (s->blank && j) {
			/* Room for a hand's writing: two spaces a character of the answer (a
			 * space is about half a digit wide), a dozen at least. */
			size_t n = 2 * strlen(s->cells[j].text);
			n = n < 12 ? 12 : n < sizeof cells[j].text ? n : sizeof cells[j].text - 1;
			memset(cells[j].text, ' ', n);
			cells[j].text[n] = 0;
		}
		cells[j].numeric = s->cells[j].numeric;
	}
	return true;
}
