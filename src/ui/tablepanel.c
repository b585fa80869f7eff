#include <stdio.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "cglab/utf8.h"
#include "ui/label.h"
#include "ui/tablepanel.h"
#include "ui/theme.h"

enum {
	PAD = 4,
	ROW_H = FONT_CELL_H + 2,
	COL_GAP = 2 * FONT_CELL_W,
	NOTE_LINE = 512,
	WRAP_MIN = 12 * FONT_CELL_W, /* the least a column after the first is narrowed to */
	MAX_LINES = TABLE_CELL_LEN,  /* a cell's lines: one character each at most */
};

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

int table_source_height(const TableSource *src)
{
	return table_height(src->nrows) + note_lines(src) * ROW_H;
}

int table_rows_visible(Rect r)
{
	return rows_visible(r, NULL);
}

/* The first row shown is one of the rows; table_draw keeps the end of the table from rising above r's foot. */
static void clamp_top(TableView *view, const TableSource *src)
{
	if (view->top > src->nrows - 1)
		view->top = src->nrows - 1;
	if (view->top < 0)
		view->top = 0;
}

/*
 * How many of the ncols columns of the given widths are shown between x0
 * and right: those that fit whole, then the next one narrowed to the room
 * left (its cells wrapped) if WRAP_MIN fits there, or a few characters for
 * the first column, its width then set to that room.  *narrowed says
 * whether one was.
 */
static size_t fit_columns(int *width, size_t ncols, int x0, int right, bool *narrowed)
{
	size_t fit = 0;
	int x = x0;
	for (; fit < ncols && x + width[fit] <= right; fit++)
		x += width[fit] + COL_GAP;
	*narrowed = fit < ncols && right - x >= (fit == 0 ? 4 * FONT_CELL_W : WRAP_MIN);
	if (*narrowed)
		width[fit++] = right - x;
	return fit;
}

/*
 * The lines text wraps onto, room characters (code points) wide: line k is
 * len[k] bytes from text + start[k].  A line ends at the last space within reach that
 * follows a ')', a ';' or a '|' (so that a point "(x, y)" is not parted),
 * else at the last space, else after room characters; the spaces at a
 * break are dropped.  At most most lines: the last one then holds the rest.
 */
static int wrap(const char *text, size_t room, size_t *start, size_t *len, int most)
{
	size_t n = strlen(text), pos = 0;
	room = room > 0 ? room : 1;
	int k = 0;
	while (k < most) {
		start[k] = pos;
		if (utf8_count(text + pos, n - pos) <= room || k == most - 1) {
			len[k++] = n - pos;
			break;
		}
		size_t reach = utf8_prefix(text + pos, n - pos, room); /* room characters' bytes */
		size_t soft = 0, best = 0;
		for (size_t i = pos + 1; i <= pos + reach; i++)
			if (text[i] == ' ') {
				soft = i;
				char before = text[i - 1];
				if (before == ')' || before == ';' || before == '|' ||
				    (before == ',' && i >= pos + 2 && text[i - 2] == ')'))
					best = i;
			}
		size_t cut = best ? best : soft ? soft : pos + reach;
		len[k++] = cut - pos;
		for (pos = cut; text[pos] == ' '; pos++)
			;
		if (!text[pos])
			break;
	}
	return k;
}

/* The cells of row in the ncols columns from first. */
static void row_cells(const TableSource *src, int64_t row, size_t first, size_t ncols,
                      char cells[][TABLE_CELL_LEN])
{
	for (size_t j = 0; j < ncols; j++)
		src->cell(src->ctx, row, first + j, cells[j], TABLE_CELL_LEN);
}

/* The lines of the row's tallest cell in columns this wide, at most most. */
static int row_lines(char cells[][TABLE_CELL_LEN], const int *width, size_t ncols, int most)
{
	size_t start[MAX_LINES], len[MAX_LINES];
	int lines = 1;
	for (size_t j = 0; j < ncols; j++) {
		int k = wrap(cells[j], (size_t)width[j] / FONT_CELL_W, start, len,
		             most < MAX_LINES ? most : MAX_LINES);
		lines = k > lines ? k : lines;
	}
	return lines;
}

/* The columns shown and their widths: what the rows are laid out in. */
typedef struct {
	size_t first, ncols;
	int width[TABLE_MAX_COLS];
	int x0;
} Columns;

/* How many rows from top fit in lines lines (the first always, cut if it must be). */
static int64_t rows_fitting(const TableSource *src, const Columns *k, int64_t top, int lines)
{
	char cells[TABLE_MAX_COLS][TABLE_CELL_LEN];
	int64_t n = 0;
	for (int64_t row = top; row < src->nrows && lines > 0; row++, n++) {
		row_cells(src, row, k->first, k->ncols, cells);
		int h = row_lines(cells, k->width, k->ncols, lines + 1);
		if (h > lines && n > 0)
			break;
		lines -= h;
	}
	return n;
}

/*
 * With rows wrapped, fewer fit than rows_visible says: the top row that
 * shows the table's last row at r's foot, and a top that shows current.
 */
static void place_wrapped(TableView *view, const TableSource *src, const Columns *k, int lines,
                          int64_t current)
{
	char cells[TABLE_MAX_COLS][TABLE_CELL_LEN];
	int64_t last_top = src->nrows;
	for (int used = 0; last_top > 0; last_top--) {
		row_cells(src, last_top - 1, k->first, k->ncols, cells);
		used += row_lines(cells, k->width, k->ncols, lines + 1);
		if (used > lines)
			break;
	}
	if (last_top == src->nrows)
		last_top = src->nrows - 1; /* the last row alone is taller than r */
	if (view->top > last_top)
		view->top = last_top;
	if (view->pinned || current < 0)
		return;
	int64_t n = rows_fitting(src, k, view->top, lines);
	if (current >= view->top && current < view->top + n)
		return;
	view->top = current - n / 2 > 0 ? current - n / 2 : 0;
	n = rows_fitting(src, k, view->top, lines);
	if (current < view->top || current >= view->top + n)
		view->top = current;
}

/* Draws the rows from view->top in k's columns, down to r's foot, noting where each went. */
static void draw_rows(Canvas *c, Rect r, const TableSource *src, const Columns *k, int64_t current,
                      TableView *view)
{
	char cells[TABLE_MAX_COLS][TABLE_CELL_LEN], line[TABLE_CELL_LEN], fitted[TABLE_CELL_LEN];
	size_t start[MAX_LINES], len[MAX_LINES];
	const int top = rows_top(r, src), foot = r.y1 - PAD;
	int y = top;
	view->drawn_top = view->top;
	view->drawn = 0;
	for (int64_t row = view->top; row < src->nrows && y + ROW_H <= foot; row++) {
		int room = (foot - y) / ROW_H;
		row_cells(src, row, k->first, k->ncols, cells);
		int lines = row_lines(cells, k->width, k->ncols, room + 1);
		if (lines > room) {
			if (row > view->top)
				break;
			lines = room; /* taller than r: cut, its last line shortened */
		}
		if (row == current)
			canvas_fill_rect(c, (Rect){r.x0, y - 1, r.x1, y + lines * ROW_H - 1},
			                 THEME_TABLE_ROW_HI);
		int x = k->x0;
		for (size_t j = 0; j < k->ncols; x += k->width[j] + COL_GAP, j++) {
			int n = wrap(cells[j], (size_t)k->width[j] / FONT_CELL_W, start, len,
			             lines < MAX_LINES ? lines : MAX_LINES);
			for (int i = 0; i < n; i++) {
				snprintf(line, sizeof line, "%.*s", (int)len[i], cells[j] + start[i]);
				label_fit(fitted, sizeof fitted, line, k->width[j]);
				font_draw(c, x, y + i * ROW_H, fitted, THEME_TEXT, 1);
			}
		}
		y += lines * ROW_H;
		if (view->drawn < TABLE_MAX_DRAWN)
			view->ends[view->drawn++] = y - top;
	}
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
	clamp_top(view, src);
	/* As many rows as fit from the top asked for: lines of one row each, until rows wrap. */
	int64_t asked = view->top;
	if (view->top > src->nrows - visible)
		view->top = src->nrows - visible > 0 ? src->nrows - visible : 0;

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
	Columns k = {.first = view->col, .ncols = total - view->col};
	const char *const *headers = src->headers + k.first;
	char cell[TABLE_CELL_LEN];
	for (size_t j = 0; j < k.ncols; j++)
		k.width[j] = font_text_width(headers[j], 1);
	int64_t end = view->top + visible < src->nrows ? view->top + visible : src->nrows;
	for (int64_t row = view->top; row < end; row++)
		for (size_t j = 0; j < k.ncols; j++) {
			src->cell(src->ctx, row, k.first + j, cell, sizeof cell);
			int w = font_text_width(cell, 1);
			if (w > k.width[j])
				k.width[j] = w;
		}
	/*
	 * When some columns do not fit, the header ends in a marker that says
	 * how many are left out (the export, Ctrl+E, has them all), and the
	 * columns fit in the room left of it.  Its width allows for the most
	 * there can be, so the count is known only after the columns are fitted.
	 */
	char left[16] = "";
	if (k.first > 0)
		snprintf(left, sizeof left, "<%zu", k.first);
	k.x0 = r.x0 + PAD + (k.first > 0 ? font_text_width(left, 1) + COL_GAP : 0);
	const int right = r.x1 - PAD;
	bool narrowed;
	int full[TABLE_MAX_COLS];
	memcpy(full, k.width, sizeof full);
	size_t fit = fit_columns(k.width, k.ncols, k.x0, right, &narrowed);
	char more[32] = "";
	int more_x = right;
	if (k.first + fit < src->ncols) {
		snprintf(more, sizeof more, "+%zu more", src->ncols);
		more_x = right - font_text_width(more, 1);
		memcpy(k.width, full, sizeof full);
		fit = fit_columns(k.width, k.ncols, k.x0, more_x - COL_GAP, &narrowed);
		snprintf(more, sizeof more, "+%zu more", src->ncols - k.first - fit);
		more_x = right - font_text_width(more, 1);
	}
	k.ncols = fit;
	/* A narrowed column wraps its cells: rows then take more than a line. */
	if (narrowed && visible > 0) {
		view->top = asked;
		place_wrapped(view, src, &k, visible, current);
	}

	int hy = rows_top(r, src) - ROW_H;
	canvas_fill_rect(c, (Rect){r.x0, hy - 1, r.x1, hy + ROW_H - 1}, THEME_TABLE_HEAD);
	char fitted[TABLE_CELL_LEN];
	int x = k.x0;
	for (size_t j = 0; j < k.ncols; x += k.width[j] + COL_GAP, j++) {
		label_fit(fitted, sizeof fitted, headers[j], k.width[j]);
		font_draw(c, x, hy, fitted, THEME_DIM, 1);
	}
	if (left[0])
		font_draw(c, r.x0 + PAD, hy, left, THEME_DIM, 1);
	if (more[0])
		font_draw(c, more_x, hy, more, THEME_DIM, 1);
	draw_rows(c, r, src, &k, current, view);
	c->clip = saved;
}

void table_scroll(TableView *view, const TableSource *src, Rect r, int64_t delta)
{
	(void)r;
	view->top += delta;
	view->pinned = true;
	clamp_top(view, src);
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
	if (view->drawn > 0 && view->drawn_top == view->top) {
		for (int i = 0; i < view->drawn; i++)
			if (y - top < view->ends[i])
				return view->top + i;
		return -1;
	}
	int64_t row = view->top + (y - top) / ROW_H;
	return row < src->nrows && (y - top) / ROW_H < rows_visible(r, src) ? row : -1;
}
