/*
 * Printable pages: tables (page.h: page_table), laid out in columns that
 * fill the body's width, continued over pages with their header repeated.
 */

#include <stdlib.h>
#include <string.h>

#include "app/page_impl.h"

typedef struct {
	Page *p;
	const PageTable *t;
	PageCell *cells;
	double width[PAGE_MAX_COLS];
	bool numeric[PAGE_MAX_COLS]; /* every cell of the column is a number: its header goes right */
	double lh; /* a line of a cell */
} TableLayout;

static bool get_row(TableLayout *L, int64_t k)
{
	if (!L->t->row(L->t->ctx, k, L->cells))
		return page_fail(L->p, "out of memory for row %lld of a table", (long long)k + 1);
	for (size_t j = 0; j < L->t->ncols; j++)
		L->cells[j].text[PAGE_CELL_MAX - 1] = 0;
	return true;
}

/* The widest word of s (what a column cannot be narrower than without breaking it). */
static double widest_word(cairo_t *cr, const char *s)
{
	double most = 0;
	size_t n = strlen(s);
	for (size_t i = 0; i < n;) {
		size_t end = page_next_break(s, i, n, false), shown = end;
		while (shown > i && s[shown - 1] == ' ')
			shown--;
		double w = page_text_width(cr, s + i, shown - i);
		if (w > most)
			most = w;
		i = end;
	}
	return most;
}

/*
 * Column widths: each column's natural width is its widest cell's (header
 * included) on one line.  When they all fit, each gets an equal share of
 * the room left, up to COL_SLACK (a table of a few narrow columns stays
 * narrow, its numbers near their headers).  Else the columns narrower than an equal share keep their
 * width, again and again as the share grows, and the rest split what is
 * left in proportion to their natural widths, never below their header's
 * widest word.
 */
static bool measure(TableLayout *L)
{
	const PageTable *t = L->t;
	cairo_t *cr = L->p->cr;
	size_t n = t->ncols;
	double natural[PAGE_MAX_COLS], least[PAGE_MAX_COLS];
	page_use_font(cr, FONT_HEAD);
	for (size_t j = 0; j < n; j++) {
		natural[j] = page_text_width(cr, t->headers[j], strlen(t->headers[j]));
		least[j] = widest_word(cr, t->headers[j]);
	}
	page_use_font(cr, FONT_CELL);
	for (size_t j = 0; j < n; j++)
		L->numeric[j] = t->nrows > 0;
	for (int64_t k = 0; k < t->nrows; k++) {
		if (!get_row(L, k))
			return false;
		for (size_t j = 0; j < n; j++) {
			L->numeric[j] = L->numeric[j] && L->cells[j].numeric;
			double w = page_text_width(cr, L->cells[j].text, strlen(L->cells[j].text));
			if (w > natural[j])
				natural[j] = w;
		}
	}
	double room_w = RIGHT - LEFT, sum = 0;
	for (size_t j = 0; j < n; j++) {
		natural[j] += 2 * CELL_PAD;
		least[j] += 2 * CELL_PAD;
		sum += natural[j];
	}
	if (sum <= room_w) {
		double slack = (room_w - sum) / (double)n;
		for (size_t j = 0; j < n; j++)
			L->width[j] = natural[j] + (slack < COL_SLACK ? slack : COL_SLACK);
		return true;
	}
	bool fixed[PAGE_MAX_COLS] = {false};
	double left = room_w;
	size_t open = n;
	for (bool changed = true; changed && open > 0;) {
		changed = false;
		double share = left / (double)open;
		for (size_t j = 0; j < n; j++)
			if (!fixed[j] && natural[j] <= share) {
				fixed[j] = true;
				L->width[j] = natural[j];
				left -= natural[j];
				open--;
				changed = true;
			}
	}
	double open_sum = 0;
	for (size_t j = 0; j < n; j++)
		if (!fixed[j])
			open_sum += natural[j];
	for (size_t j = 0; j < n; j++)
		if (!fixed[j]) {
			double w = left * natural[j] / open_sum;
			L->width[j] = w > least[j] ? w : least[j];
		}
	return true;
}

enum { CELL_LINES_MAX = 48 };

/* The lines of every cell of a row and the row's height. */
typedef struct {
	Span spans[PAGE_MAX_COLS][CELL_LINES_MAX];
	size_t lines[PAGE_MAX_COLS];
	double height;
} RowLines;

static void lay_row(TableLayout *L, const PageCell *cells, const char *const *texts, Font f,
                    RowLines *r)
{
	cairo_t *cr = L->p->cr;
	page_use_font(cr, f);
	size_t most = 1;
	for (size_t j = 0; j < L->t->ncols; j++) {
		const char *s = cells ? cells[j].text : texts[j];
		size_t n = strlen(s);
		r->lines[j] = n ? page_wrap(cr, s, n, L->width[j] - 2 * CELL_PAD, r->spans[j], CELL_LINES_MAX) : 0;
		if (r->lines[j] > CELL_LINES_MAX)
			r->lines[j] = CELL_LINES_MAX;
		if (r->lines[j] > most)
			most = r->lines[j];
	}
	r->height = (double)most * L->lh + 2 * CELL_PAD;
	if (cells && r->height < L->t->row_height)
		r->height = L->t->row_height; /* a data row, not the header */
}

/* The table's width: its columns'. */
static double table_width(const TableLayout *L)
{
	double w = 0;
	for (size_t j = 0; j < L->t->ncols; j++)
		w += L->width[j];
	return w;
}

static void draw_row(TableLayout *L, const PageCell *cells, const char *const *texts, Font f,
                     const RowLines *r, double shade)
{
	cairo_t *cr = L->p->cr;
	double y = L->p->y;
	if (shade < 1) {
		cairo_set_source_rgb(cr, shade, shade, shade);
		cairo_rectangle(cr, LEFT, y, table_width(L), r->height);
		cairo_fill(cr);
	}
	page_use_font(cr, f);
	cairo_set_source_rgb(cr, 0, 0, 0);
	double x = LEFT;
	for (size_t j = 0; j < L->t->ncols; j++) {
		const char *s = cells ? cells[j].text : texts[j];
		bool right = cells ? cells[j].numeric : L->numeric[j];
		for (size_t i = 0; i < r->lines[j]; i++) {
			const Span *sp = &r->spans[j][i];
			double tx = x + CELL_PAD;
			if (right)
				tx = x + L->width[j] - CELL_PAD - page_text_width(cr, s + sp->start, sp->len);
			page_show_text(cr, tx, y + CELL_PAD + (double)i * L->lh + f.size, s + sp->start, sp->len);
		}
		x += L->width[j];
	}
	L->p->y += r->height;
	L->p->empty = false;
}

static void rule(TableLayout *L, double width)
{
	Page *p = L->p;
	cairo_set_source_rgb(p->cr, 0.2, 0.2, 0.2);
	cairo_set_line_width(p->cr, width);
	cairo_move_to(p->cr, LEFT, p->y);
	cairo_line_to(p->cr, LEFT + table_width(L), p->y);
	cairo_stroke(p->cr);
}

/* The caption (with "(continued)" after the first page) and the header row. */
static void draw_header(TableLayout *L, const RowLines *head, bool continued)
{
	Page *p = L->p;
	if (L->t->title || continued) {
		char caption[400];
		snprintf(caption, sizeof caption, "%s%s", L->t->title ? L->t->title : "",
		         continued ? " (continued)" : "");
		page_flow_text(p, caption, FONT_BOLD, LEFT, RIGHT - LEFT);
		p->y += 2;
	}
	rule(L, 0.8);
	draw_row(L, NULL, L->t->headers, FONT_HEAD, head, 0.88);
	rule(L, 0.5);
}

static bool table_rows(TableLayout *L)
{
	Page *p = L->p;
	const PageTable *t = L->t;
	RowLines *head = malloc(sizeof *head), *row = malloc(sizeof *row);
	bool ok = head && row;
	if (!ok) {
		page_fail(p, "out of memory");
		goto out;
	}
	lay_row(L, NULL, t->headers, FONT_HEAD, head);
	double caption_h = t->title ? page_line_height(FONT_BOLD) + 2 : 0;
	/* The caption, the header and the first row together. */
	double first = t->nrows > 0 ? L->lh + 2 * CELL_PAD : 0;
	if (t->nrows > 0 && first < t->row_height)
		first = t->row_height;
	if (!(ok = page_room(p, caption_h + head->height + first)))
		goto out;
	draw_header(L, head, false);
	for (int64_t k = 0; k < t->nrows && ok; k++) {
		if (!(ok = get_row(L, k)))
			break;
		lay_row(L, L->cells, NULL, FONT_CELL, row);
		if (p->y + row->height > BOTTOM) {
			rule(L, 0.8);
			if (!(ok = page_add_page(p)))
				break;
			draw_header(L, head, true);
		}
		draw_row(L, L->cells, NULL, FONT_CELL, row, k % 2 ? 0.95 : 1);
	}
	if (ok) {
		rule(L, 0.8);
		p->y += 2;
		if (t->last_note)
			ok = page_flow_text(p, t->last_note, FONT_CAPTION, LEFT, RIGHT - LEFT);
		p->y += BLOCK_GAP;
	}
out:
	free(head);
	free(row);
	return ok && page_check(p);
}

bool page_table(Page *p, const PageTable *t)
{
	if (p->error[0])
		return false;
	if (t->ncols < 1 || t->ncols > PAGE_MAX_COLS)
		return page_fail(p, "a table of %zu columns (1 to %d)", t->ncols, PAGE_MAX_COLS);
	TableLayout L = {.p = p, .t = t, .lh = page_line_height(FONT_CELL)};
	L.cells = calloc(t->ncols, sizeof *L.cells);
	if (!L.cells)
		return page_fail(p, "out of memory");
	bool ok = measure(&L) && table_rows(&L);
	free(L.cells);
	return ok;
}

