#include <stdio.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "cglab/utf8.h"
#include "ui/theme.h"
#include "app/helpview.h"

enum {
	PAD_X = 12, PAD_Y = 10, /* the panel's inner margins */
	GAP = 24,               /* between columns */
	MAX_LINES = 400,
	LINE_LEN = 160,
	MAX_COLUMNS = 64,
	MAX_PAGES = 32,
};

typedef struct {
	char text[MAX_LINES][LINE_LEN];
	bool dim[MAX_LINES]; /* a note, not a key */
	int n;
	int body_n;          /* lines [0, body_n) are the body, the rest the notes */
} Lines;

typedef struct {
	int first, count, width; /* lines [first, first + count), widest in pixels */
	bool below;              /* the notes, under the page's other columns after a blank row */
} Column;

typedef struct {
	Column col[MAX_COLUMNS];
	int ncols;
	int first_col[MAX_PAGES + 1]; /* page p holds columns [first_col[p], first_col[p + 1]) */
	int npages;
	int rows;                     /* lines a column holds */
} Flow;

/*
 * Adds one line of text (no newline), wrapped at spaces to max_chars
 * characters (code points), each piece at most LINE_LEN - 1 bytes.
 */
static void add_line(Lines *l, const char *s, size_t len, bool dim, int max_chars)
{
	if (max_chars < 1)
		max_chars = 1;
	do {
		size_t take = len;
		size_t reach = utf8_prefix(s, len, (size_t)max_chars);
		while (reach > LINE_LEN - 1) /* the piece's bytes within a line, backed off a sequence */
			reach = utf8_prefix(s, len, utf8_count(s, reach) - 1);
		if (take > reach) {
			take = reach;
			size_t sp = take;
			while (sp > 0 && s[sp] != ' ')
				sp--;
			if (sp > 0)
				take = sp;
		}
		if (l->n == MAX_LINES)
			return;
		snprintf(l->text[l->n], LINE_LEN, "%.*s", (int)take, s);
		l->dim[l->n++] = dim;
		s += take;
		len -= take;
		while (len > 0 && *s == ' ') { /* the spaces a wrap broke at */
			s++;
			len--;
		}
	} while (len > 0);
}

static void add_text(Lines *l, const char *text, bool dim, int max_chars)
{
	while (*text) {
		size_t len = strcspn(text, "\n");
		add_line(l, text, len, dim, max_chars);
		text += len;
		if (*text == '\n')
			text++;
	}
}

/* The rows of the panel for text: the area less the margins and the page line. */
static int text_rows(int h)
{
	int rows = (h - 2 * PAD_Y) / FONT_CELL_H - 1;
	return rows > 1 ? rows : 1;
}

static int line_width(const Lines *l, int i)
{
	return font_text_width(l->text[i], 1);
}

/*
 * Flows lines [from, to) into columns of at most rows lines, appended to f;
 * a column breaks at a blank line in its last third where there is one.
 */
static void flow_columns(const Lines *l, int from, int to, int rows, Flow *f)
{
	int i = from;
	while (i < to && f->ncols < MAX_COLUMNS) {
		while (i < to && !l->text[i][0]) /* no column starts with a blank line */
			i++;
		if (i == to)
			break;
		int count = to - i < rows ? to - i : rows;
		if (i + count < to)
			for (int k = count - 1; k > rows * 2 / 3; k--)
				if (!l->text[i + k][0]) {
					count = k;
					break;
				}
		Column *c = &f->col[f->ncols++];
		*c = (Column){i, count, 0, false};
		for (int k = i; k < i + count; k++)
			if (line_width(l, k) > c->width)
				c->width = line_width(l, k);
		i += count;
	}
}

/* Packs columns [from, f->ncols) side by side into pages as wide as room. */
static void pack_pages(Flow *f, int from, int room)
{
	for (int c = from; c < f->ncols && f->npages < MAX_PAGES;) {
		f->first_col[f->npages++] = c;
		int used = f->col[c++].width;
		while (c < f->ncols && used + GAP + f->col[c].width <= room)
			used += GAP + f->col[c++].width;
	}
	f->first_col[f->npages] = f->ncols;
}

/* The tallest column of the last page. */
static int last_page_rows(const Flow *f)
{
	int rows = 0;
	for (int k = f->first_col[f->npages - 1]; k < f->ncols; k++)
		rows = f->col[k].count > rows ? f->col[k].count : rows;
	return rows;
}

/*
 * Puts the notes under the last page's columns if they fit there; true if
 * they did.
 */
static bool notes_below(const Lines *l, Flow *f)
{
	int first = l->body_n, count = l->n - l->body_n;
	while (count > 0 && !l->text[first][0]) {
		first++;
		count--;
	}
	if (count == 0)
		return true;
	if (f->npages == 0 || last_page_rows(f) + 1 + count > f->rows || f->ncols == MAX_COLUMNS)
		return false;
	Column *c = &f->col[f->ncols++];
	*c = (Column){first, count, 0, true};
	for (int k = first; k < first + count; k++)
		if (line_width(l, k) > c->width)
			c->width = line_width(l, k);
	f->first_col[f->npages] = f->ncols;
	return true;
}

/*
 * Lays the help out in as few pages as it can: the body in the tallest
 * columns that leave room for the notes beneath them on one page, or, when
 * no height does, in full-height columns over pages with the notes after.
 */
static void flow(const Lines *l, int w, int h, Flow *f)
{
	int rows = text_rows(h), room = w - 2 * PAD_X;
	for (int r = rows; r >= 1; r--) {
		*f = (Flow){.rows = rows};
		flow_columns(l, 0, l->body_n, r, f);
		pack_pages(f, 0, room);
		if (f->npages <= 1 && notes_below(l, f))
			return;
	}
	*f = (Flow){.rows = rows};
	flow_columns(l, 0, l->body_n, rows, f);
	pack_pages(f, 0, room);
	if (!notes_below(l, f)) {
		int from = f->ncols;
		flow_columns(l, l->body_n, l->n, rows, f);
		pack_pages(f, from, room);
	}
	if (f->npages == 0) {
		f->npages = 1;
		f->first_col[0] = f->first_col[1] = 0;
	}
}

static void build(Lines *l, const char *body, const char *notes, int w)
{
	int max_chars = (w - 2 * PAD_X) / FONT_CELL_W;
	l->n = 0;
	add_text(l, body, false, max_chars);
	l->body_n = l->n;
	if (notes && *notes) {
		add_line(l, "", 0, false, max_chars);
		add_text(l, notes, true, max_chars);
	}
}

/* The help in a w x h area; Lines is some 64 KiB, on the caller's stack. */
static void layout(const char *body, const char *notes, int w, int h, Lines *l, Flow *f)
{
	build(l, body, notes, w);
	flow(l, w, h, f);
}

int helpview_pages(const char *body, const char *notes, int w, int h)
{
	Lines l;
	Flow f;
	layout(body, notes, w, h, &l, &f);
	return f.npages;
}

void helpview_draw(Canvas *c, int w, int h, const char *body, const char *notes, int page,
                   TextBoxes *boxes)
{
	Lines l;
	Flow f;
	layout(body, notes, w, h, &l, &f);
	if (page >= f.npages)
		page = f.npages - 1;
	if (page < 0)
		page = 0;
	int from = f.first_col[page], to = f.first_col[page + 1], tw = 0, rows = 0, below = 0;
	for (int k = from; k < to; k++) {
		if (f.col[k].below) {
			below = f.col[k].count + 1;
			tw = f.col[k].width > tw ? f.col[k].width : tw;
			continue;
		}
		tw += (k > from ? GAP : 0) + f.col[k].width;
		rows = f.col[k].count > rows ? f.col[k].count : rows;
	}
	int columns_rows = rows;
	rows += below;
	char footer[96] = "";
	if (f.npages > 1) {
		snprintf(footer, sizeof footer, "%d/%d  PgDn, PgUp: pages; other keys close", page + 1,
		         f.npages);
		int room = w - 2 * PAD_X;
		if (font_text_width(footer, 1) > room)
			snprintf(footer, sizeof footer, "%d/%d PgDn PgUp", page + 1, f.npages);
		if (font_text_width(footer, 1) > tw)
			tw = font_text_width(footer, 1) < room ? font_text_width(footer, 1) : room;
		rows++;
	}
	int th = rows * FONT_CELL_H;
	int x0 = (w - tw) / 2 - PAD_X, y0 = (h - th) / 2 - PAD_Y;
	if (x0 < 0)
		x0 = 0;
	if (y0 < 0)
		y0 = 0;
	Rect panel = {x0, y0, x0 + tw + 2 * PAD_X, y0 + th + 2 * PAD_Y};
	canvas_blend_rect(c, (Rect){0, 0, w, h}, 0, 128);
	textlog_cover(c, (Rect){0, 0, w, h});
	canvas_fill_rect(c, panel, THEME_HELP_BG);
	textlog_panel(c, panel);
	canvas_frame(c, panel, THEME_AXIS);
	int x = x0 + PAD_X;
	for (int k = from; k < to; k++) {
		const Column *col = &f.col[k];
		int cx = col->below ? x0 + PAD_X : x;
		int cy = y0 + PAD_Y + (col->below ? (columns_rows + 1) * FONT_CELL_H : 0);
		for (int r = 0; r < col->count; r++) {
			int i = col->first + r;
			textboxes_draw(boxes, c, cx, cy + r * FONT_CELL_H, l.text[i],
			               l.dim[i] ? THEME_DIM : THEME_TEXT, 1);
		}
		if (!col->below)
			x += col->width + GAP;
	}
	if (footer[0])
		textboxes_draw(boxes, c, x0 + PAD_X, y0 + PAD_Y + (rows - 1) * FONT_CELL_H, footer,
		               THEME_ACCENT, 1);
}
