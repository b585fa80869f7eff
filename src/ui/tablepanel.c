#include <stdio.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "ui/label.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"

enum { PAD = 4, ROW_H = FONT_CELL_H + 2, COL_GAP = 2 * FONT_CELL_W, NOTE_LINE = 512 };

Rect table_panel(int width, int height)
{
	const int margin = 8, top = 40;
	int right = width / 2 - margin;
	if (right < margin + 16 * FONT_CELL_W)
		right = width - margin;
	return (Rect){margin, top, right, height - margin};
}

Rect table_full(int width, int height)
{
	const int margin = 8, top = 40;
	return (Rect){margin, top, width - margin, height - margin};
}

/* The lines of src's notes. */
static int note_lines(const TableSource *src)
{
	if (!src || !src->notes || !src->notes[0])
		return 0;
	int n = 1;
	for (const char *c = src->notes; *c; c++)
		n += *c == '\n' && c[1];
	return n;
}

/* The title line, the notes and the header line come before the first row. */
static int rows_top(Rect r, const TableSource *src)
{
	return r.y0 + PAD + (2 + note_lines(src)) * ROW_H;
}

static int rows_visible(Rect r, const TableSource *src)
{
	int h = r.y1 - PAD - rows_top(r, src);
	return h > 0 ? h / ROW_H : 0;
}

int table_height(int64_t nrows)
{
	int64_t most = 1 << 20; /* more than any screen: no overflow below */
	return PAD + 2 * ROW_H + (int)(nrows < most ? nrows : most) * ROW_H + PAD;
}

int table_rows_visible(Rect r)
{
	return rows_visible(r, NULL);
}

static void clamp_top(TableView *view, const TableSource *src, Rect r)
{
	int64_t max_top = src->nrows - rows_visible(r, src);
	if (view->top > max_top)
		view->top = max_top;
	if (view->top < 0)
		view->top = 0;
}

/*
 * How many of the ncols columns of the given widths are shown between x0
 * and right: those that fit whole, then the next one narrowed to the room
 * left (its texts shortened, label.h) if a few characters fit there, its
 * width then set to that room.
 */
static size_t fit_columns(int *width, size_t ncols, int x0, int right)
{
	size_t fit = 0;
	int x = x0;
	for (; fit < ncols && x + width[fit] <= right; fit++)
		x += width[fit] + COL_GAP;
	if (fit < ncols && right - x >= 4 * FONT_CELL_W)
		width[fit++] = right - x;
	return fit;
}

/* The notes under the title, a line each, shortened after a word when too wide. */
static void draw_notes(Canvas *c, Rect r, const TableSource *src)
{
	int n = note_lines(src);
	const char *line = n ? src->notes : NULL;
	for (int i = 0; i < n; i++) {
		const char *nl = strchr(line, '\n');
		size_t len = nl ? (size_t)(nl - line) : strlen(line);
		char text[NOTE_LINE], fitted[NOTE_LINE];
		snprintf(text, sizeof text, "%.*s", (int)len, line);
		label_fit(fitted, sizeof fitted, text, r.x1 - r.x0 - 2 * PAD);
		font_draw(c, r.x0 + PAD, r.y0 + PAD + (1 + i) * ROW_H, fitted, THEME_DIM, 1);
		line = nl ? nl + 1 : line + len;
	}
}

void table_draw(Canvas *c, Rect r, const TableSource *src, int64_t current, TableView *view)
{
	int visible = rows_visible(r, src);
	if (!view->pinned && current >= 0 && visible > 0 &&
	    (current < view->top || current >= view->top + visible))
		view->top = current - visible / 2; /* bring it to the middle */
	clamp_top(view, src, r);

	Rect saved = c->clip;
	canvas_set_clip(c, rect_intersect(saved, r));
	canvas_fill_rect(c, r, THEME_TABLE_BG);
	/* An overlay the user opened over the picture: what it hides is out of play. */
	textlog_cover(c, r);
	textlog_panel(c, r);
	char title[160];
	label_fit(title, sizeof title, src->title ? src->title : "", r.x1 - r.x0 - 2 * PAD);
	font_draw(c, r.x0 + PAD, r.y0 + PAD, title, THEME_TEXT, 1);
	draw_notes(c, r, src);

	/* Column widths: the header's or the widest cell on screen, from the view's first column. */
	size_t total = src->ncols > TABLE_MAX_COLS ? TABLE_MAX_COLS : src->ncols;
	if (view->col >= total)
		view->col = total > 0 ? total - 1 : 0;
	const size_t first = view->col;
	size_t ncols = total - first;
	const char *const *headers = src->headers + first;
	int width[TABLE_MAX_COLS];
	char cell[TABLE_CELL_LEN];
	for (size_t j = 0; j < ncols; j++)
		width[j] = font_text_width(headers[j], 1);
	int64_t end = view->top + visible < src->nrows ? view->top + visible : src->nrows;
	for (int64_t row = view->top; row < end; row++)
		for (size_t j = 0; j < ncols; j++) {
			src->cell(src->ctx, row, first + j, cell, sizeof cell);
			int w = font_text_width(cell, 1);
			if (w > width[j])
				width[j] = w;
		}
	/*
	 * When some columns do not fit, the header ends in a marker that says
	 * how many are left out (the export, Ctrl+E, has them all), and the
	 * columns fit in the room left of it.  Its width allows for the most
	 * there can be, so the count is known only after the columns are fitted.
	 */
	char left[16] = "";
	if (first > 0)
		snprintf(left, sizeof left, "<%zu", first);
	const int x0 = r.x0 + PAD + (first > 0 ? font_text_width(left, 1) + COL_GAP : 0),
	          right = r.x1 - PAD;
	size_t fit = fit_columns(width, ncols, x0, right);
	char more[32] = "";
	int more_x = right;
	if (first + fit < src->ncols) {
		snprintf(more, sizeof more, "+%zu more", src->ncols);
		more_x = right - font_text_width(more, 1);
		fit = fit_columns(width, ncols, x0, more_x - COL_GAP);
		snprintf(more, sizeof more, "+%zu more", src->ncols - first - fit);
		more_x = right - font_text_width(more, 1);
	}
	ncols = fit;

	int hy = rows_top(r, src) - ROW_H;
	canvas_fill_rect(c, (Rect){r.x0, hy - 1, r.x1, hy + ROW_H - 1}, THEME_TABLE_HEAD);
	char fitted[TABLE_CELL_LEN];
	int x = x0;
	for (size_t j = 0; j < ncols; x += width[j] + COL_GAP, j++) {
		label_fit(fitted, sizeof fitted, headers[j], width[j]);
		font_draw(c, x, hy, fitted, THEME_DIM, 1);
	}
	if (left[0])
		font_draw(c, r.x0 + PAD, hy, left, THEME_DIM, 1);
	if (more[0])
		font_draw(c, more_x, hy, more, THEME_DIM, 1);
	for (int64_t row = view->top; row < end; row++) {
		int y = rows_top(r, src) + (int)(row - view->top) * ROW_H;
		if (row == current)
			canvas_fill_rect(c, (Rect){r.x0, y - 1, r.x1, y + ROW_H - 1}, THEME_TABLE_ROW_HI);
		x = x0;
		for (size_t j = 0; j < ncols; j++) {
			src->cell(src->ctx, row, first + j, cell, sizeof cell);
			label_fit(fitted, sizeof fitted, cell, width[j]);
			font_draw(c, x, y, fitted, THEME_TEXT, 1);
			x += width[j] + COL_GAP;
		}
	}
	c->clip = saved;
}

void table_scroll(TableView *view, const TableSource *src, Rect r, int64_t delta)
{
	view->top += delta;
	view->pinned = true;
	clamp_top(view, src, r);
}

void table_scroll_cols(TableView *view, const TableSource *src, int delta)
{
	size_t n = src->ncols > TABLE_MAX_COLS ? TABLE_MAX_COLS : src->ncols;
	int64_t col = (int64_t)view->col + delta;
	if (col > (int64_t)n - 1)
		col = (int64_t)n - 1;
	view->col = col > 0 ? (size_t)col : 0;
}

void table_follow(TableView *view)
{
	view->pinned = false;
}

int64_t table_row_at(Rect r, const TableView *view, const TableSource *src, int x, int y)
{
	int top = rows_top(r, src);
	if (x < r.x0 || x >= r.x1 || y < top || y >= r.y1 - PAD)
		return -1;
	int64_t row = view->top + (y - top) / ROW_H;
	return row < src->nrows && (y - top) / ROW_H < rows_visible(r, src) ? row : -1;
}
