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

void page_trace_rounded(const char *s, int places, char *out, size_t size)
{
	size_t o = 0;
	for (size_t i = 0; s[i] && o + 1 < size;) {
		bool starts = isdigit((unsigned char)s[i]) ||
		              (s[i] == '-' && isdigit((unsigned char)s[i + 1]));
		bool after_word = i > 0 && (isalnum((unsigned char)s[i - 1]) || s[i - 1] == '.');
		size_t n = starts && !after_word ? strspn(s + i + (s[i] == '-'), "0123456789") : 0;
		const char *point = s + i + (s[i] == '-') + n;
		if (!n || *point != '.' || strspn(point + 1, "0123456789") <= (size_t)places) {
			out[o++] = s[i++];
			continue;
		}
		char num[64], *end;
		double v = strtod(s + i, &end); /* an exponent too */
		snprintf(num, sizeof num, "%.*f", places, v);
		size_t len = strlen(num);
		while (len && num[len - 1] == '0')
			num[--len] = 0;
		if (len && num[len - 1] == '.')
			num[--len] = 0;
		o += (size_t)snprintf(out + o, size - o, "%s", strcmp(num, "-0") ? num : "0");
		if (o >= size)
			o = size - 1;
		i = (size_t)(end - s);
	}
	out[o] = 0;
}

static bool task_row_given(const void *ctx, int64_t k)
{
	const PageTraceTask *tt = ctx;
	return exercise_row_given(tt->task->algo, tt->table, k);
}

static bool task_given_text(const void *ctx, int64_t k, size_t col, char *text, size_t len)
{
	const PageTraceTask *tt = ctx;
	return exercise_given_text(tt->task, tt->table, k, col, text, len);
}

void page_trace_given(PageTraceSource *src, const PageTraceTask *tt)
{
	for (size_t j = 0; j < trace_cols(src->t) && j < TRACE_MAX_COLS; j++)
		src->given[j] = exercise_col_given(tt->task->algo, tt->table, j);
	src->given_ctx = tt;
	src->given_row = task_row_given;
	/* The key's cells stay --key's, cell for cell. */
	src->given_text = src->blank ? task_given_text : NULL;
}

bool page_trace_row(void *ctx, int64_t k, PageCell *cells)
{
	PageTraceSource *s = ctx;
	if (!trace_row(s->t, k, s->cells))
		return false;
	bool row_given = s->blank && s->given_row && s->given_row(s->given_ctx, k);
	for (size_t j = 0; j < trace_cols(s->t); j++) {
		cells[j].hand = s->blank && j && !s->given[j] && !row_given;
		bool own = !cells[j].hand && j && s->given_text &&
		           s->given_text(s->given_ctx, k, j, cells[j].text, sizeof cells[j].text);
		if (cells[j].hand)
			hand_form(s->cells[j].text, cells[j].text, sizeof cells[j].text);
		else if (!own && s->decimals > 0)
			page_trace_rounded(s->cells[j].text, s->decimals, cells[j].text, sizeof cells[j].text);
		else if (!own)
			snprintf(cells[j].text, sizeof cells[j].text, "%s", s->cells[j].text);
		cells[j].numeric = s->cells[j].numeric;
	}
	return true;
}
