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
	bool hand[PAGE_MAX_COLS];    /* some cell of the column is blank for a hand */
	size_t hand_lines;           /* the lines of handwriting a data row holds; 0: no blank cell */
	double lh; /* a line of a cell */
} TableLayout;

static bool get_row(TableLayout *L, int64_t k)
{
	for (size_t j = 0; j < L->t->ncols; j++)
		L->cells[j].hand = false;
	if (!L->t->row(L->t->ctx, k, L->cells))
		return page_fail(L->p, "out of memory for row %lld of a table", (long long)k + 1);
	for (size_t j = 0; j < L->t->ncols; j++)
		L->cells[j].text[PAGE_CELL_MAX - 1] = 0;
	return true;
}

/* The widest word of s in cr's font, or by hand when cr is NULL (what a column
 * cannot be narrower than without breaking it). */
static double widest_word(cairo_t *cr, const char *s)
{
	double most = 0;
	size_t n = strlen(s);
	for (size_t i = 0; i < n;) {
		size_t end = page_next_break(s, i, n, false), shown = end;
		while (shown > i && s[shown - 1] == ' ')
			shown--;
		double w = cr ? page_text_width(cr, s + i, shown - i) : page_hand_width(s + i, shown - i);
		if (w > most)
			most = w;
		i = end;
	}
	return most;
}

/* The lines of s in a column w wide: printed in cr's current font, or by hand (cr NULL). */
static size_t cell_lines(cairo_t *cr, const char *s, double w)
{
	Span one;
	size_t n = strlen(s);
	return n ? page_wrap(cr, s, n, w - 2 * CELL_PAD, &one, 1) : 0;
}

/* The most lines a cell of column j takes w wide: its blank cells' by hand, the others printed. */
static bool column_lines(TableLayout *L, size_t j, double w, size_t *most)
{
	*most = 0;
	page_use_font(L->p->cr, FONT_CELL);
	for (int64_t k = 0; k < L->t->nrows; k++) {
		if (!get_row(L, k))
			return false;
		const PageCell *c = &L->cells[j];
		size_t n = cell_lines(c->hand ? NULL : L->p->cr, c->text, w);
		if (n > *most)
			*most = n;
	}
	return true;
}

/* The printed lines a row of hand_lines lines of handwriting holds (at least one). */
static size_t printed_lines(const TableLayout *L, size_t hand_lines)
{
	double n = ((double)hand_lines * PAGE_WRITING_PT - 2 * CELL_PAD) / L->lh;
	return n < 1 ? 1 : (size_t)n;
}

/*
 * The narrowest width from least to natural in which column j's cells take
 * at most lines lines (natural: one line of each), to a tenth of a point.
 */
static bool narrowest(TableLayout *L, size_t j, size_t lines, double least, double natural,
                      double *w)
{
	size_t n;
	if (!column_lines(L, j, least, &n))
		return false;
	if (n <= lines) {
		*w = least;
		return true;
	}
	double lo = least, hi = natural; /* too narrow at lo, wide enough at hi */
	while (hi - lo > 0.1) {
		double mid = (lo + hi) / 2;
		if (!column_lines(L, j, mid, &n))
			return false;
		*(n <= lines ? &hi : &lo) = mid;
	}
	*w = hi;
	return true;
}

enum { HAND_LINES_MAX = 12 }; /* a blank row's lines of handwriting at most */

/*
 * A table with blank cells: the fewest lines of handwriting a row needs
 * so that every column fits side by side, each blank column in the
 * narrowest width that writes its every answer in that many lines (never
 * breaking a piece of one between its characters), each printed column in
 * the narrowest that prints its cells in the row's height.  One line: the
 * columns as when all fit (their natural widths and some slack); more:
 * the room left is shared by the blank columns, for the hand.  When even
 * HAND_LINES_MAX lines do not fit, each column its least width.
 */
static bool fit_hand(TableLayout *L, const double *natural, const double *least)
{
	size_t n = L->t->ncols;
	double room_w = RIGHT - LEFT;
	for (size_t lines = 1; lines <= HAND_LINES_MAX; lines++) {
		double sum = 0, w[PAGE_MAX_COLS];
		size_t hands = 0;
		for (size_t j = 0; j < n; j++) {
			size_t target = L->hand[j] ? lines : printed_lines(L, lines);
			if (!narrowest(L, j, target, least[j], natural[j], &w[j]))
				return false;
			sum += w[j];
			hands += L->hand[j];
		}
		if (sum > room_w)
			continue;
		/* Rows of several lines: the room left widens the printed columns first, towards
		 * a line for each cell, so a given "(255, 0, 0)" is not wrapped to make room. */
		double left = room_w - sum, need = 0;
		for (size_t j = 0; j < n && lines > 1; j++)
			need += L->hand[j] ? 0 : natural[j] - w[j];
		for (size_t j = 0; j < n && need > 0; j++)
			if (!L->hand[j]) {
				double grow = (natural[j] - w[j]) * (left < need ? left / need : 1);
				w[j] += grow;
				sum += grow;
			}
		double slack = (room_w - sum) / (double)(lines == 1 ? n : hands);
		if (lines == 1 && slack > COL_SLACK)
			slack = COL_SLACK;
		for (size_t j = 0; j < n; j++)
			L->width[j] = w[j] + (lines == 1 || L->hand[j] ? slack : 0);
		L->hand_lines = lines;
		return true;
	}
	for (size_t j = 0; j < n; j++)
		L->width[j] = least[j];
	L->hand_lines = HAND_LINES_MAX;
	return true;
}

/*
 * Column widths: each column's natural width is its widest cell's (header
 * included) on one line, a blank cell's its answer written by hand (and
 * PAGE_HAND_LEAST_PT at least).  A table with blank cells is fitted for the
 * hand (fit_hand).  Else, when they all fit, each gets an equal share of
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
	double natural[PAGE_MAX_COLS], least[PAGE_MAX_COLS], word[PAGE_MAX_COLS];
	page_use_font(cr, FONT_HEAD);
	for (size_t j = 0; j < n; j++) {
		natural[j] = page_text_width(cr, t->headers[j], strlen(t->headers[j]));
		least[j] = widest_word(cr, t->headers[j]);
	}
	page_use_font(cr, FONT_CELL);
	for (size_t j = 0; j < n; j++) {
		word[j] = 0;
		L->numeric[j] = t->nrows > 0;
		L->hand[j] = false;
	}
	L->hand_lines = 0;
	for (int64_t k = 0; k < t->nrows; k++) {
		if (!get_row(L, k))
			return false;
		for (size_t j = 0; j < n; j++) {
			const PageCell *c = &L->cells[j];
			L->numeric[j] = L->numeric[j] && c->numeric;
			double w = c->hand ? page_hand_width(c->text, strlen(c->text))
			                   : page_text_width(cr, c->text, strlen(c->text));
			if (c->hand) {
				L->hand[j] = true;
				L->hand_lines = 1;
				if (w < PAGE_HAND_LEAST_PT)
					w = PAGE_HAND_LEAST_PT;
			}
			/* A word is never broken where a hand writes (fit_hand): its widest one. */
			double unit = c->hand ? widest_word(NULL, c->text) : widest_word(cr, c->text);
			if (c->hand && unit < PAGE_HAND_LEAST_PT)
				unit = PAGE_HAND_LEAST_PT;
			if (unit > word[j])
				word[j] = unit;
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
	if (L->hand_lines) {
		for (size_t j = 0; j < n; j++)
			if (word[j] + 2 * CELL_PAD > least[j])
				least[j] = word[j] + 2 * CELL_PAD;
		return fit_hand(L, natural, least);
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
		size_t n = cells && cells[j].hand ? 0 : strlen(s);
		r->lines[j] = n ? page_wrap(cr, s, n, L->width[j] - 2 * CELL_PAD, r->spans[j], CELL_LINES_MAX) : 0;
		if (r->lines[j] > CELL_LINES_MAX)
			r->lines[j] = CELL_LINES_MAX;
		if (r->lines[j] > most)
			most = r->lines[j];
	}
	r->height = (double)most * L->lh + 2 * CELL_PAD;
	if (cells && r->height < L->t->row_height)
		r->height = L->t->row_height; /* a data row, not the header */
	if (cells && r->height < (double)L->hand_lines * PAGE_WRITING_PT)
		r->height = (double)L->hand_lines * PAGE_WRITING_PT;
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
	if (L->hand_lines) { /* light rules between the columns, to write between */
		cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
		cairo_set_line_width(cr, 0.4);
		x = LEFT;
		for (size_t j = 0; j + 1 < L->t->ncols; j++) {
			x += L->width[j];
			cairo_move_to(cr, x, y);
			cairo_line_to(cr, x, y + r->height);
		}
		cairo_stroke(cr);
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
	if (t->nrows > 0 && first < (double)L->hand_lines * PAGE_WRITING_PT)
		first = (double)L->hand_lines * PAGE_WRITING_PT;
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

/* Lays t out, then draws it when draw is set, else gives its widths and hand lines. */
static bool table(Page *p, const PageTable *t, bool draw, double *widths, size_t *hand_lines)
{
	if (p->error[0])
		return false;
	if (t->ncols < 1 || t->ncols > PAGE_MAX_COLS)
		return page_fail(p, "a table of %zu columns (1 to %d)", t->ncols, PAGE_MAX_COLS);
	TableLayout L = {.p = p, .t = t, .lh = page_line_height(FONT_CELL)};
	L.cells = calloc(t->ncols, sizeof *L.cells);
	if (!L.cells)
		return page_fail(p, "out of memory");
	bool ok = measure(&L) && (!draw || table_rows(&L));
	if (ok && !draw) {
		memcpy(widths, L.width, t->ncols * sizeof *widths);
		*hand_lines = L.hand_lines;
	}
	free(L.cells);
	return ok;
}

bool page_table(Page *p, const PageTable *t)
{
	return table(p, t, true, NULL, NULL);
}

bool page_table_layout(Page *p, const PageTable *t, double *widths, size_t *hand_lines)
{
	return table(p, t, false, widths, hand_lines);
}

size_t page_hand_lines(const char *s, double width)
{
	if (widest_word(NULL, s) > width - 2 * CELL_PAD)
		return 0;
	return cell_lines(NULL, s, width);
}

