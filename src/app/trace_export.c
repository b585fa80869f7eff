#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "app/trace_export.h"

const char trace_max_rows_expected[] = "expected a whole number of rows from 1 to 10^12";

bool trace_max_rows_parse(const char *s, int64_t *out)
{
	if (*s < '0' || *s > '9')
		return false;
	char *end;
	errno = 0;
	long long v = strtoll(s, &end, 10);
	if (errno || *end || v < 1 || v > TRACE_MAX_MAX_ROWS)
		return false;
	*out = v;
	return true;
}

TraceLimits trace_limits_default(void)
{
	return (TraceLimits){TRACE_DEFAULT_MAX_ROWS, NULL, NULL};
}

void trace_cut_message(const TraceCut *cut, int64_t max_rows, char *out, size_t len)
{
	if (cut->rows > max_rows)
		snprintf(out, len, "cut at %" PRId64 " of %" PRId64 " rows (--max-rows N changes the limit)",
		         max_rows, cut->rows);
	else
		snprintf(out, len, "cut at %" PRId64 " rows, the run goes on (--max-rows N changes the limit)",
		         cut->rows);
}

bool trace_format_parse(const char *s, TraceFormat *out)
{
	static const struct {
		const char *name;
		TraceFormat format;
	} names[] = {{"text", TRACE_TEXT}, {"csv", TRACE_CSV}, {"md", TRACE_MD}};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (!strcmp(s, names[i].name)) {
			*out = names[i].format;
			return true;
		}
	return false;
}

static void csv_cell(FILE *f, const char *s)
{
	if (!strpbrk(s, ",\"\n\r") && s[0] != ' ') {
		fputs(s, f);
		return;
	}
	fputc('"', f);
	for (; *s; s++) {
		if (*s == '"')
			fputc('"', f);
		fputc(*s, f);
	}
	fputc('"', f);
}

static void md_cell(FILE *f, const char *s)
{
	for (; *s; s++) {
		if (*s == '|')
			fputc('\\', f);
		fputc(*s, f);
	}
}

/* Writes the notes' lines, each after prefix. */
static void notes(FILE *f, const char *text, const char *prefix)
{
	while (*text) {
		const char *end = strchr(text, '\n');
		size_t len = end ? (size_t)(end - text) : strlen(text);
		fprintf(f, "%s%.*s\n", prefix, (int)len, text);
		text += len + (end != NULL);
	}
}

/* One trace_write: the stream, the limits, and how far it has got. */
typedef struct {
	FILE *f;
	TraceFormat format;
	const TraceLimits *lim;
	TraceCell *cells;
	int64_t done, total; /* rows written and to write, over all the tables */
	TraceWriteStatus status;
	int error;           /* errno when the stream failed */
	TraceCut cut;
} Writer;

enum { PROGRESS_EVERY = 1 << 16 };

/* The rows of t that are written. */
static int64_t shown_rows(const Writer *w, const Trace *t)
{
	return trace_rows(t) < w->lim->max_rows ? trace_rows(t) : w->lim->max_rows;
}

static bool is_cut(const Writer *w, const Trace *t)
{
	return trace_rows(t) > w->lim->max_rows || t->more;
}

/* Makes row k of t in w->cells; false (status set) when memory ran out. */
static bool make_row(Writer *w, Trace *t, int64_t k)
{
	if (trace_row(t, k, w->cells))
		return true;
	w->status = TRACE_NO_MEMORY;
	return false;
}

/* Counts a row written; false (status set) once the stream has failed. */
static bool row_done(Writer *w)
{
	w->done++;
	if (w->lim->progress && w->done % PROGRESS_EVERY == 0)
		w->lim->progress(w->lim->progress_ctx, w->done, w->total);
	if (!ferror(w->f))
		return true;
	w->status = TRACE_WRITE_FAILED;
	w->error = errno;
	return false;
}

/* The message of the row that ends a cut table; notes the first cut. */
static void cut_text(Writer *w, const Trace *t, char *out, size_t len)
{
	TraceCut cut = {trace_rows(t), t->more};
	if (w->status == TRACE_WRITTEN) {
		w->status = TRACE_CUT;
		w->cut = cut;
	}
	trace_cut_message(&cut, w->lim->max_rows, out, len);
}

/*
 * The rows of t that are shown, each made into w->cells and written by row
 * (one line in the format; ctx its state), then, when the table was cut,
 * the message saying so, written by cut.  Stops at a row that cannot be
 * made or written (w->status says which).
 */
typedef void RowWriter(Writer *w, size_t n, void *ctx);
typedef void CutWriter(Writer *w, size_t n, const char *msg, void *ctx);

static void write_rows(Writer *w, Trace *t, RowWriter *row, CutWriter *cut, void *ctx)
{
	size_t n = trace_cols(t);
	for (int64_t k = 0; k < shown_rows(w, t); k++) {
		if (!make_row(w, t, k))
			return;
		row(w, n, ctx);
		if (!row_done(w))
			return;
	}
	if (is_cut(w, t)) {
		char msg[160];
		cut_text(w, t, msg, sizeof msg);
		cut(w, n, msg, ctx);
	}
}

/* The texts of a table's line: the row made in w->cells, or the header. */
static void row_texts(const Writer *w, size_t n, const char **text)
{
	for (size_t i = 0; i < n; i++)
		text[i] = w->cells[i].text;
}

static void header_texts(Trace *t, size_t n, const char **text)
{
	for (size_t i = 0; i < n; i++)
		text[i] = trace_header(t, i);
}

/*
 * A RowWriter for the formats whose rows are lines like their header's (CSV,
 * Markdown): ctx is a LineOf, the format's writer of one line of n texts.
 */
typedef void LineFn(FILE *f, size_t n, const char *const *text);
typedef struct {
	LineFn *line;
} LineOf;

static void line_row(Writer *w, size_t n, void *ctx)
{
	const LineOf *of = ctx;
	const char *text[TRACE_MAX_COLS];
	row_texts(w, n, text);
	of->line(w->f, n, text);
}

/* One CSV line of n texts: the header and every row. */
static void csv_line(FILE *f, size_t n, const char *const *text)
{
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputc(',', f);
		csv_cell(f, text[i]);
	}
	fputc('\n', f);
}

static void csv_cut(Writer *w, size_t n, const char *msg, void *ctx)
{
	(void)ctx;
	csv_cell(w->f, msg);
	for (size_t i = 1; i < n; i++)
		fputc(',', w->f);
	fputc('\n', w->f);
}

static void write_csv(Writer *w, Trace *t)
{
	size_t n = trace_cols(t);
	const char *text[TRACE_MAX_COLS];
	header_texts(t, n, text);
	csv_line(w->f, n, text);
	write_rows(w, t, line_row, csv_cut, &(LineOf){csv_line});
}

/* Which columns hold numbers (aligned right), judged by the first row. */
static bool column_kinds(Writer *w, Trace *t, bool *numeric)
{
	size_t n = trace_cols(t);
	for (size_t i = 0; i < n; i++)
		numeric[i] = false;
	if (shown_rows(w, t) == 0)
		return true;
	if (!make_row(w, t, 0))
		return false;
	for (size_t i = 0; i < n; i++)
		numeric[i] = w->cells[i].numeric;
	return true;
}

/* One Markdown table line of n texts: the header and every row. */
static void md_line(FILE *f, size_t n, const char *const *text)
{
	fputc('|', f);
	for (size_t i = 0; i < n; i++) {
		fputc(' ', f);
		md_cell(f, text[i]);
		fputs(" |", f);
	}
	fputc('\n', f);
}

static void md_cut(Writer *w, size_t n, const char *msg, void *ctx)
{
	(void)ctx;
	fputs("| ", w->f);
	md_cell(w->f, msg);
	fputs(" |", w->f);
	for (size_t i = 1; i < n; i++)
		fputs(" |", w->f);
	fputc('\n', w->f);
}

static void write_md(Writer *w, Trace *t)
{
	FILE *f = w->f;
	size_t n = trace_cols(t);
	fprintf(f, "**%s**\n\n", t->title);
	if (t->notes[0]) {
		notes(f, t->notes, "- ");
		fputc('\n', f);
	}
	bool numeric[TRACE_MAX_COLS];
	if (!column_kinds(w, t, numeric))
		return;
	const char *text[TRACE_MAX_COLS];
	header_texts(t, n, text);
	md_line(f, n, text);
	fputc('|', f);
	for (size_t i = 0; i < n; i++)
		fputs(numeric[i] ? "---:|" : "---|", f);
	fputc('\n', f);
	write_rows(w, t, line_row, md_cut, &(LineOf){md_line});
}

/* One aligned text cell: numbers to the right, the last text column unpadded. */
static void text_cell(FILE *f, size_t i, size_t n, size_t width, bool numeric, const char *s)
{
	const char *sep = i ? "  " : "";
	if (numeric)
		fprintf(f, "%s%*s", sep, (int)width, s);
	else if (i + 1 < n)
		fprintf(f, "%s%-*s", sep, (int)width, s);
	else
		fprintf(f, "%s%s", sep, s);
}

/* Widens width[] to the cells of w->cells. */
static void widen(const Writer *w, size_t n, size_t *width)
{
	for (size_t i = 0; i < n; i++) {
		size_t len = strlen(w->cells[i].text);
		if (len > width[i])
			width[i] = len;
	}
}

/* A text row; ctx is the column widths, widened by a row wider than the sample. */
static void text_row(Writer *w, size_t n, void *ctx)
{
	size_t *width = ctx;
	widen(w, n, width);
	for (size_t i = 0; i < n; i++)
		text_cell(w->f, i, n, width[i], w->cells[i].numeric, w->cells[i].text);
	fputc('\n', w->f);
}

static void text_cut(Writer *w, size_t n, const char *msg, void *ctx)
{
	(void)n, (void)ctx;
	fprintf(w->f, "(%s)\n", msg);
}

/*
 * Text: the header and the first TRACE_WIDTH_SAMPLE rows set the column
 * widths, then the rows are written as they are made.
 */
static void write_text(Writer *w, Trace *t)
{
	FILE *f = w->f;
	size_t n = trace_cols(t), width[TRACE_MAX_COLS];
	for (size_t i = 0; i < n; i++)
		width[i] = strlen(trace_header(t, i));
	int64_t rows = shown_rows(w, t);
	for (int64_t k = 0; k < rows && k < TRACE_WIDTH_SAMPLE; k++) {
		if (!make_row(w, t, k))
			return;
		widen(w, n, width);
	}
	fprintf(f, "%s\n", t->title);
	notes(f, t->notes, "  ");
	fputc('\n', f);
	bool numeric[TRACE_MAX_COLS];
	if (!column_kinds(w, t, numeric))
		return;
	for (size_t i = 0; i < n; i++)
		text_cell(f, i, n, width[i], numeric[i], trace_header(t, i));
	fputc('\n', f);
	for (size_t i = 0; i < n; i++) {
		fputs(i ? "  " : "", f);
		for (size_t j = 0; j < width[i]; j++)
			fputc('-', f);
	}
	fputc('\n', f);
	write_rows(w, t, text_row, text_cut, width);
}

TraceWriteStatus trace_write(FILE *f, Trace *t, TraceFormat format, const TraceLimits *lim,
                             TraceCut *cut)
{
	Writer w = {f, format, lim, malloc(TRACE_MAX_COLS * sizeof *w.cells), 0, 0, TRACE_WRITTEN,
	            0, {0, false}};
	if (!w.cells)
		return TRACE_NO_MEMORY;
	for (Trace *part = t; part; part = part->next)
		w.total += shown_rows(&w, part);
	for (Trace *part = t; part; part = part->next) {
		if (part != t)
			fputc('\n', f);
		if (format == TRACE_CSV)
			write_csv(&w, part);
		else if (format == TRACE_MD)
			write_md(&w, part);
		else
			write_text(&w, part);
		if (w.status != TRACE_WRITTEN && w.status != TRACE_CUT)
			break;
	}
	free(w.cells);
	if (lim->progress)
		lim->progress(lim->progress_ctx, w.done, w.total);
	if (ferror(f) && w.status != TRACE_NO_MEMORY && w.status != TRACE_WRITE_FAILED) {
		w.status = TRACE_WRITE_FAILED;
		w.error = errno;
	}
	if (cut && w.status == TRACE_CUT)
		*cut = w.cut;
	if (w.status == TRACE_WRITE_FAILED)
		errno = w.error ? w.error : EIO;
	return w.status;
}
