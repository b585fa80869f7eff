#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "check/records.h"

void record_parser_init(RecordParser *p, size_t max_plots)
{
	memset(p, 0, sizeof *p);
	p->max_plots = max_plots;
}

/* One blank-separated integer of int range at *s; advances *s past it. */
static bool read_int(const char **s, long lo, long hi, long *v)
{
	if (**s != ' ')
		return false;
	(*s)++;
	if (**s != '-' && (**s < '0' || **s > '9'))
		return false;
	char *end;
	errno = 0;
	long x = strtol(*s, &end, 10);
	if (errno || end == *s || x < lo || x > hi)
		return false;
	*s = end;
	*v = x;
	return true;
}

static bool read_double(const char **s, double *v)
{
	if (**s != ' ')
		return false;
	(*s)++;
	if (**s == ' ' || **s == 0)
		return false;
	char *end;
	*v = strtod(*s, &end);
	if (end == *s)
		return false;
	*s = end;
	return true;
}

static bool add_plot(RunResult *r, Plot p, size_t max_plots)
{
	if (r->n >= max_plots) {
		r->truncated = true;
		return false;
	}
	if (r->n == r->cap) {
		size_t cap = r->cap ? 2 * r->cap : 1024;
		if (cap > max_plots)
			cap = max_plots;
		/* Grown by hand as core/fill.c grows its stack: capped at max_plots, and
		 * a failure is a truncated record, not a refusal (ui/grow.h is the labs'). */
		Plot *np = realloc(r->plots, cap * sizeof *np);
		if (!np) {
			r->truncated = true;
			return false;
		}
		r->plots = np;
		r->cap = cap;
	}
	r->plots[r->n++] = p;
	return true;
}

/* One complete line (without its newline); false when the cap is reached. */
static bool parse_line(RecordParser *p, RunResult *r, const char *s)
{
	long x, y, c, depth, frame = 0;
	if (p->ended || p->overlong || !s[0]) {
		r->garbled = true;
		return true;
	}
	char tag = s[0];
	const char *rest = s + 1;
	switch (tag) {
	case 'P':
		if (read_int(&rest, INT_MIN, INT_MAX, &x) && read_int(&rest, INT_MIN, INT_MAX, &y) &&
		    read_int(&rest, INT_MIN, INT_MAX, &c) && !*rest)
			return add_plot(r, (Plot){(int)x, (int)y, (int)c}, p->max_plots);
		break;
	case 'R':
		if (r->nvalues)
			break;
		for (int i = 0; i < 8 && *rest; i++) {
			if (!read_double(&rest, &r->value[i])) {
				r->nvalues = 0;
				r->garbled = true;
				return true;
			}
			r->nvalues = i + 1;
		}
		if (r->nvalues && !*rest)
			return true;
		r->nvalues = 0;
		break;
	case 'E':
	case 'X':
		if (read_int(&rest, 0, LONG_MAX, &depth) &&
		    (!*rest || read_int(&rest, 0, LONG_MAX, &frame)) && !*rest) {
			r->depth = depth;
			r->frame = frame;
			r->returned = tag == 'E';
			p->ended = true;
			return true;
		}
		break;
	}
	r->garbled = true;
	return true;
}

bool record_feed(RecordParser *p, RunResult *r, const char *bytes, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		char ch = bytes[i];
		if (ch != '\n') {
			if (ch == 0)
				p->overlong = true; /* a NUL cannot be part of a record */
			if (p->len + 1 < sizeof p->line)
				p->line[p->len++] = ch;
			else
				p->overlong = true;
			continue;
		}
		p->line[p->len] = 0;
		bool more = parse_line(p, r, p->line);
		p->len = 0;
		p->overlong = false;
		if (!more)
			return false;
	}
	return true;
}

void record_finish(RecordParser *p, RunResult *r)
{
	if (p->len > 0 || p->overlong)
		r->garbled = true;
	p->len = 0;
}

void run_result_free(RunResult *r)
{
	free(r->plots);
	memset(r, 0, sizeof *r);
}
