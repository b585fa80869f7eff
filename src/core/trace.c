#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/trace.h"
#include "core/trace_fmt.h"

Trace *trace_new(const TraceOps *ops, void *state, int64_t nrows)
{
	Trace *t = calloc(1, sizeof *t);
	if (!t) {
		if (ops->destroy)
			ops->destroy(state);
		return NULL;
	}
	t->ops = ops;
	t->state = state;
	t->nrows = nrows;
	return t;
}

size_t trace_cols(const Trace *t)
{
	return t->ops->ncols;
}

const char *trace_header(const Trace *t, size_t col)
{
	return col < t->ops->ncols ? t->ops->headers[col] : "";
}

int64_t trace_rows(const Trace *t)
{
	return t->nrows;
}

bool trace_row(Trace *t, int64_t k, TraceCell *cells)
{
	if (k < 0 || k >= t->nrows)
		return false;
	for (size_t i = 0; i < t->ops->ncols; i++) {
		cells[i].text[0] = 0;
		cells[i].numeric = false;
	}
	return t->ops->row(t, k, cells);
}

void trace_free(Trace *t)
{
	while (t) {
		Trace *next = t->next;
		if (t->ops->destroy)
			t->ops->destroy(t->state);
		free(t);
		t = next;
	}
}

void trace_note(Trace *t, const char *fmt, ...)
{
	size_t len = strlen(t->notes);
	if (len && len + 1 < sizeof t->notes)
		t->notes[len++] = '\n', t->notes[len] = 0;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(t->notes + len, sizeof t->notes - len, fmt, ap);
	va_end(ap);
}

void real_text(char *buf, size_t len, double v)
{
	if (v == 0)
		v = 0; /* -0 reads as 0 */
	for (int digits = 15; digits <= 17; digits++) {
		snprintf(buf, len, "%.*g", digits, v);
		if (strtod(buf, NULL) == v)
			return;
	}
}

void cell_int(TraceCell *c, int64_t v)
{
	snprintf(c->text, sizeof c->text, "%lld", (long long)v);
	c->numeric = true;
}

void cell_real(TraceCell *c, double v)
{
	real_text(c->text, sizeof c->text, v);
	c->numeric = true;
}

void cell_text(TraceCell *c, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(c->text, sizeof c->text, fmt, ap);
	va_end(ap);
	c->numeric = false;
}

void point_text(char *buf, size_t len, PointF p)
{
	char x[40], y[40];
	real_text(x, sizeof x, p.x);
	real_text(y, sizeof y, p.y);
	snprintf(buf, len, "(%s, %s)", x, y);
}

void cell_point(TraceCell *c, PointF p)
{
	point_text(c->text, sizeof c->text, p);
	c->numeric = false;
}

void cell_points(TraceCell *c, const PointF *p, size_t n)
{
	size_t len = 0;
	c->text[0] = 0;
	c->numeric = false;
	for (size_t i = 0; i < n; i++) {
		char x[40], y[40], one[96];
		real_text(x, sizeof x, p[i].x);
		real_text(y, sizeof y, p[i].y);
		int w = snprintf(one, sizeof one, "%s(%s, %s)", i ? " " : "", x, y);
		/* Room for this point and a closing "... (N in all)". */
		if (len + (size_t)w + 32 >= sizeof c->text) {
			snprintf(c->text + len, sizeof c->text - len, " ... (%zu in all)", n);
			return;
		}
		memcpy(c->text + len, one, (size_t)w + 1);
		len += (size_t)w;
	}
}
