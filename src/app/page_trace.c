#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/page_trace.h"

/*
 * Copies the answer s to out as a hand writes it: each number's decimals
 * after the second dropped (the marking's precision is 0.01, so
 * "0.6521739130434783" is written 0.65).  Only its length matters: it is
 * measured, never printed.
 */
static void hand_form(const char *s, char *out, size_t size)
{
	size_t o = 0;
	for (size_t i = 0; s[i] && o + 1 < size; i++) {
		out[o++] = s[i];
		bool point = s[i] == '.' && i > 0 && isdigit((unsigned char)s[i - 1]);
		if (point && isdigit((unsigned char)s[i + 1])) {
			size_t d = 0;
			for (i++; isdigit((unsigned char)s[i]); i++)
				if (d++ < 2 && o + 1 < size)
					out[o++] = s[i];
			i--;
		}
	}
	out[o] = 0;
}

bool page_trace_row(void *ctx, int64_t k, PageCell *cells)
{
	PageTraceSource *s = ctx;
	if (!trace_row(s->t, k, s->cells))
		return false;
	for (size_t j = 0; j < trace_cols(s->t); j++) {
		cells[j].hand = s->blank && j && !s->given[j];
		if (cells[j].hand)
			hand_form(s->cells[j].text, cells[j].text, sizeof cells[j].text);
		else if (s->decimals > 0)
			trace_round_reals(s->cells[j].text, s->decimals, cells[j].text, sizeof cells[j].text);
		else
			snprintf(cells[j].text, sizeof cells[j].text, "%s", s->cells[j].text);
		cells[j].numeric = s->cells[j].numeric;
	}
	return true;
}
