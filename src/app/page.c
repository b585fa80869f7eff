/*
 * Printable pages with cairo.  Each page is drawn into a cairo recording
 * surface as the blocks come; writing replays the recordings into a PDF
 * surface (text stays text: pdftotext reads it back) or an image surface,
 * adding each page's footer then, when the number of pages is known.
 */

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>

#include "app/page_impl.h"

bool page_fail(Page *p, const char *fmt, ...)
{
	if (!p->error[0]) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(p->error, sizeof p->error, fmt, ap);
		va_end(ap);
	}
	return false;
}

/* The cairo context's state after a block: a failure there is the document's. */
bool page_check(Page *p)
{
	cairo_status_t st = cairo_status(p->cr);
	return st == CAIRO_STATUS_SUCCESS || page_fail(p, "cairo: %s", cairo_status_to_string(st));
}

/* Text metrics the same whatever surface replays them: no hinting. */
static void set_font_options(cairo_t *cr)
{
	cairo_font_options_t *fo = cairo_font_options_create();
	cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
	cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
	cairo_set_font_options(cr, fo);
	cairo_font_options_destroy(fo);
}

bool page_add_page(Page *p)
{
	if (p->npages == p->cap) {
		int cap = p->cap ? 2 * p->cap : 8;
		cairo_surface_t **t = realloc(p->pages, (size_t)cap * sizeof *t);
		if (t)
			p->pages = t;
		int *sec = t ? realloc(p->section, (size_t)cap * sizeof *sec) : NULL;
		if (!sec)
			return page_fail(p, "out of memory");
		p->section = sec;
		p->cap = cap;
	}
	cairo_rectangle_t extents = {0, 0, PAGE_WIDTH_PT, PAGE_HEIGHT_PT};
	cairo_surface_t *s = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &extents);
	cairo_t *cr = cairo_create(s);
	if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
		cairo_destroy(cr);
		cairo_surface_destroy(s);
		return page_fail(p, "out of memory");
	}
	if (p->cr)
		cairo_destroy(p->cr);
	p->section[p->npages] = p->nsections - 1; /* the section begun last, or none */
	p->pages[p->npages++] = s;
	p->cr = cr;
	set_font_options(cr);
	p->y = TOP;
	p->empty = true;
	return true;
}

Page *page_new(const char *title, const char *author, const char *footer)
{
	Page *p = calloc(1, sizeof *p);
	if (!p)
		return NULL;
	snprintf(p->title, sizeof p->title, "%s", title ? title : "");
	snprintf(p->author, sizeof p->author, "%s", author ? author : "");
	snprintf(p->footer, sizeof p->footer, "%s", footer ? footer : "");
	if (!page_add_page(p)) {
		page_free(p);
		return NULL;
	}
	return p;
}

void page_free(Page *p)
{
	if (!p)
		return;
	if (p->cr)
		cairo_destroy(p->cr);
	for (int i = 0; i < p->npages; i++)
		cairo_surface_destroy(p->pages[i]);
	free(p->pages);
	free(p->section);
	free(p->sections);
	free(p);
}

const char *page_error(const Page *p)
{
	return p->error;
}

int page_count(const Page *p)
{
	return p->npages;
}

bool page_break(Page *p)
{
	if (p->error[0])
		return false;
	return p->empty || page_add_page(p);
}

bool page_section(Page *p, const char *left, const char *right)
{
	if (p->error[0])
		return false;
	if (p->nsections == p->sections_cap) {
		int cap = p->sections_cap ? 2 * p->sections_cap : 8;
		PageSection *t = realloc(p->sections, (size_t)cap * sizeof *t);
		if (!t)
			return page_fail(p, "out of memory");
		p->sections = t;
		p->sections_cap = cap;
	}
	PageSection *sec = &p->sections[p->nsections++];
	snprintf(sec->left, sizeof sec->left, "%s", left ? left : "");
	snprintf(sec->right, sizeof sec->right, "%s", right ? right : "");
	if (!p->empty)
		return page_add_page(p);
	p->section[p->npages - 1] = p->nsections - 1;
	return true;
}

/* Makes room for h points: a new page unless they fit or the page is empty. */
bool page_room(Page *p, double h)
{
	if (p->y + h <= BOTTOM || p->empty)
		return true;
	return page_add_page(p);
}

/* ---- Text: fonts, measuring, wrapping ---- */

void page_use_font(cairo_t *cr, Font f)
{
	cairo_select_font_face(cr, f.family, f.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
	                       f.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, f.size);
}

double page_line_height(Font f)
{
	return f.size * LEADING;
}

/* The advance of s[0..len) in cr's font (a longer line is measured by its first MEASURE_MAX - 1 bytes). */
double page_text_width(cairo_t *cr, const char *s, size_t len)
{
	char buf[MEASURE_MAX];
	if (len >= sizeof buf)
		len = sizeof buf - 1;
	memcpy(buf, s, len);
	buf[len] = 0;
	cairo_text_extents_t e;
	cairo_text_extents(cr, buf, &e);
	return e.x_advance;
}

/* Draws s[0..len) with its baseline at (x, y). */
void page_show_text(cairo_t *cr, double x, double y, const char *s, size_t len)
{
	char buf[MEASURE_MAX];
	if (len >= sizeof buf)
		len = sizeof buf - 1;
	memcpy(buf, s, len);
	buf[len] = 0;
	cairo_move_to(cr, x, y);
	cairo_show_text(cr, buf);
}

double page_hand_width(const char *s, size_t len)
{
	double w = 0;
	for (size_t i = 0; i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c >= 0x80 && c < 0xC0)
			continue; /* inside a UTF-8 character: counted at its first byte */
		if (strchr(" .,;:()[]'", c) && c)
			w += PAGE_HAND_NARROW_PT;
		else if (c >= 'a' && c <= 'z')
			w += PAGE_HAND_LETTER_PT;
		else
			w += PAGE_HAND_DIGIT_PT;
	}
	return w;
}

/* The width of s[0..len): in cr's font, or written by hand when cr is NULL. */
static double width_of(cairo_t *cr, const char *s, size_t len)
{
	return cr ? page_text_width(cr, s, len) : page_hand_width(s, len);
}

/* The bytes of the UTF-8 character at s (1 at a stray continuation byte). */
static size_t utf8_len(const char *s, size_t left)
{
	unsigned char c = (unsigned char)s[0];
	size_t n = c < 0xC0 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
	return n < left ? n : left;
}

/*
 * The end of the next unit of s[from..n): up to and including the next
 * break, a space, or a ',' or ';' not followed by a space.  With outer
 * set, only breaks outside parentheses count, so that "(100, 450)" stays
 * whole when the line allows.
 */
size_t page_next_break(const char *s, size_t from, size_t n, bool outer)
{
	int depth = 0;
	for (size_t i = from; i < n; i++) {
		char c = s[i];
		if (c == '(' || c == '[')
			depth++;
		else if ((c == ')' || c == ']') && depth > 0)
			depth--;
		bool brk = c == ' ' || ((c == ',' || c == ';') && i + 1 < n && s[i + 1] != ' ');
		if (brk && (!outer || depth == 0))
			return i + 1;
	}
	return n;
}

/* The longest prefix of the units of s[from..n) that fits in width, or from. */
static size_t fit_units(cairo_t *cr, const char *s, size_t from, size_t n, double width, bool outer)
{
	size_t end = from;
	while (end < n) {
		size_t next = page_next_break(s, end, n, outer);
		size_t shown = next;
		while (shown > from && s[shown - 1] == ' ')
			shown--; /* a trailing space takes no room */
		if (width_of(cr, s + from, shown - from) > width)
			break;
		end = next;
	}
	return end;
}

/*
 * wrap breaks the line s[0..n) (no '\n') into lines at most width wide in
 * cr's font, writing at most max of them to out; returns how many there
 * are (a count over max means they were not all stored); cr NULL: as
 * written by hand (page_hand_width).  Each line is
 * the most units that fit (breaks outside parentheses first, then inside,
 * then between characters); leading spaces of a continued line are dropped.
 */
size_t page_wrap(cairo_t *cr, const char *s, size_t n, double width, Span *out, size_t max)
{
	size_t lines = 0, pos = 0;
	do {
		size_t end = fit_units(cr, s, pos, n, width, true);
		if (end == pos)
			end = fit_units(cr, s, pos, n, width, false);
		if (end == pos) { /* one unit too wide: as many characters as fit, at least one */
			end = pos + utf8_len(s + pos, n - pos);
			while (end < n) {
				size_t next = end + utf8_len(s + end, n - end);
				if (width_of(cr, s + pos, next - pos) > width)
					break;
				end = next;
			}
		}
		size_t len = end - pos;
		while (len > 0 && s[pos + len - 1] == ' ')
			len--;
		if (lines < max)
			out[lines] = (Span){pos, len};
		lines++;
		pos = end;
		while (pos < n && s[pos] == ' ')
			pos++;
	} while (pos < n);
	return lines;
}

/* The next line of text from *pos, and its length; false at the end. */
static bool next_line(const char *text, size_t *pos, size_t *len)
{
	if (!text[*pos] && *pos > 0)
		return false;
	const char *nl = strchr(text + *pos, '\n');
	*len = nl ? (size_t)(nl - (text + *pos)) : strlen(text + *pos);
	return true;
}

/*
 * Flows text (lines split at '\n', each wrapped to width) from x in font,
 * a line at a time, breaking pages between lines.
 */
bool page_flow_text(Page *p, const char *text, Font font, double x, double width)
{
	double lh = page_line_height(font);
	Span spans[64];
	size_t pos = 0, len;
	while (next_line(text, &pos, &len)) {
		page_use_font(p->cr, font);
		const char *line = text + pos;
		size_t total = len ? page_wrap(p->cr, line, len, width, spans, 64) : 1;
		if (!len)
			spans[0] = (Span){0, 0};
		for (size_t i = 0; i < total && i < 64; i++) {
			if (!page_room(p, lh))
				return false;
			page_use_font(p->cr, font);
			cairo_set_source_rgb(p->cr, 0, 0, 0);
			page_show_text(p->cr, x, p->y + font.size, line + spans[i].start, spans[i].len);
			p->y += lh;
			p->empty = false;
		}
		pos += len;
		if (text[pos] == '\n')
			pos++;
		else
			break;
	}
	return page_check(p);
}

bool page_heading(Page *p, int level, const char *text)
{
	if (p->error[0])
		return false;
	Font f = {PAGE_SANS, level <= 1 ? H1_PT : H2_PT, true, false};
	/* A heading keeps a line of what follows with it. */
	if (!page_room(p, 2 * page_line_height(f) + page_line_height(FONT_BODY)))
		return false;
	if (!p->empty)
		p->y += level <= 1 ? 0 : 4;
	if (!page_flow_text(p, text, f, LEFT, RIGHT - LEFT))
		return false;
	if (level <= 1) { /* a rule under the title */
		cairo_set_source_rgb(p->cr, 0.3, 0.3, 0.3);
		cairo_set_line_width(p->cr, 0.8);
		cairo_move_to(p->cr, LEFT, p->y + 2);
		cairo_line_to(p->cr, RIGHT, p->y + 2);
		cairo_stroke(p->cr);
		p->y += 4;
	}
	p->y += BLOCK_GAP / 2;
	return page_check(p);
}

/* A block of text across the column in font, then the gap below a block. */
static bool flow_block(Page *p, const char *text, Font font)
{
	if (p->error[0])
		return false;
	if (!page_flow_text(p, text, font, LEFT, RIGHT - LEFT))
		return false;
	p->y += BLOCK_GAP;
	return true;
}

bool page_paragraph(Page *p, const char *text)
{
	return flow_block(p, text, FONT_BODY);
}

bool page_preformatted(Page *p, const char *text)
{
	return flow_block(p, text, FONT_PRE);
}

bool page_fields(Page *p, const PageField *fields, size_t n)
{
	if (p->error[0])
		return false;
	double label_w = 0;
	page_use_font(p->cr, FONT_BOLD);
	for (size_t i = 0; i < n; i++) {
		double w = page_text_width(p->cr, fields[i].label, strlen(fields[i].label));
		if (w > label_w)
			label_w = w;
	}
	double max_label = (RIGHT - LEFT) / 3;
	if (label_w > max_label)
		label_w = max_label;
	double vx = LEFT + label_w + FIELD_GAP, lh = page_line_height(FONT_BODY);
	for (size_t i = 0; i < n; i++) {
		const char *label = fields[i].label;
		Span spans[8];
		page_use_font(p->cr, FONT_BOLD);
		size_t label_lines = *label ? page_wrap(p->cr, label, strlen(label), label_w, spans, 8) : 1;
		/* The label whole on the page, then the value beside it from its first line. */
		if (!page_room(p, (double)label_lines * lh))
			return false;
		double y = p->y;
		if (!page_flow_text(p, label, FONT_BOLD, LEFT, label_w))
			return false;
		double below_label = p->y;
		int page = p->npages;
		p->y = y;
		if (!page_flow_text(p, fields[i].value ? fields[i].value : "", FONT_BODY, vx, RIGHT - vx))
			return false;
		if (p->npages == page && p->y < below_label)
			p->y = below_label;
	}
	p->y += BLOCK_GAP;
	return true;
}

/* ---- The figure ---- */

/* A cairo image of the canvas's pixels (the same 0x00RRGGBB words cairo's RGB24 holds). */
static cairo_surface_t *canvas_image(const Canvas *c)
{
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, c->width, c->height);
	if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
		return s;
	cairo_surface_flush(s);
	unsigned char *data = cairo_image_surface_get_data(s);
	int stride = cairo_image_surface_get_stride(s);
	for (int y = 0; y < c->height; y++)
		memcpy(data + (size_t)y * (size_t)stride, c->pixels + (size_t)y * (size_t)c->stride,
		       (size_t)c->width * sizeof c->pixels[0]);
	cairo_surface_mark_dirty(s);
	return s;
}

bool page_figure(Page *p, const Canvas *c, double max_height, const char *caption)
{
	if (p->error[0])
		return false;
	if (c->width <= 0 || c->height <= 0)
		return page_fail(p, "an empty figure");
	if (max_height <= 0)
		max_height = (BOTTOM - TOP) / 3;
	double body = RIGHT - LEFT;
	double scale = body / c->width;
	if (c->height * scale > max_height)
		scale = max_height / c->height;
	double w = c->width * scale, h = c->height * scale;
	double caption_h = caption ? 4 + page_line_height(FONT_CAPTION) * 2 : 0;
	if (!page_room(p, h + caption_h))
		return false;
	cairo_surface_t *img = canvas_image(c);
	if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
		cairo_surface_destroy(img);
		return page_fail(p, "out of memory for a %dx%d figure", c->width, c->height);
	}
	cairo_t *cr = p->cr;
	double x = LEFT + (body - w) / 2, y = p->y;
	cairo_save(cr);
	cairo_translate(cr, x, y);
	cairo_scale(cr, scale, scale);
	cairo_set_source_surface(cr, img, 0, 0);
	cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
	cairo_rectangle(cr, 0, 0, c->width, c->height);
	cairo_fill(cr);
	cairo_restore(cr);
	cairo_surface_destroy(img);
	cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
	cairo_set_line_width(cr, 0.5);
	cairo_rectangle(cr, x, y, w, h);
	cairo_stroke(cr);
	p->y += h + 4;
	p->empty = false;
	if (caption && !page_flow_text(p, caption, FONT_CAPTION, x, w))
		return false;
	p->y += BLOCK_GAP;
	return page_check(p);
}

/* ---- The grid of pixels ---- */

/* Shows the number n centred on (x, baseline). */
static void show_centred(cairo_t *cr, double x, double baseline, int n)
{
	char num[16];
	int len = snprintf(num, sizeof num, "%d", n);
	page_show_text(cr, x - page_text_width(cr, num, (size_t)len) / 2, baseline, num, (size_t)len);
}

bool page_grid(Page *p, const Canvas *c, double cell, int mark_x, int mark_y,
               const char *caption)
{
	if (p->error[0])
		return false;
	if (c->width <= 0 || c->height <= 0 || cell <= 0)
		return page_fail(p, "an empty grid");
	cairo_t *cr = p->cr;
	page_use_font(cr, FONT_CELL);
	char widest[16];
	int len = snprintf(widest, sizeof widest, "%d", c->height - 1);
	double label_w = page_text_width(cr, widest, (size_t)len) + 2 * CELL_PAD;
	double label_h = page_line_height(FONT_CELL);
	double w = c->width * cell, h = c->height * cell;
	double caption_h = caption ? 4 + page_line_height(FONT_CAPTION) * 2 : 0;
	if (!page_room(p, label_h + h + caption_h))
		return false;
	double x = LEFT + (RIGHT - LEFT - w - label_w) / 2 + label_w, y = p->y + label_h;
	cairo_set_source_rgb(cr, 0, 0, 0);
	for (int i = 0; i < c->width; i++)
		show_centred(cr, x + (i + 0.5) * cell, y - CELL_PAD - 1, i);
	for (int j = 0; j < c->height; j++)
		show_centred(cr, x - label_w / 2, y + (j + 0.5) * cell + TABLE_PT / 3, j);
	for (int j = 0; j < c->height; j++)
		for (int i = 0; i < c->width; i++) {
			uint32_t v = canvas_get(c, i, j, 0);
			cairo_set_source_rgb(cr, (v >> 16 & 0xff) / 255.0, (v >> 8 & 0xff) / 255.0,
			                     (v & 0xff) / 255.0);
			cairo_rectangle(cr, x + i * cell, y + j * cell, cell, cell);
			cairo_fill(cr);
		}
	cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
	cairo_set_line_width(cr, 0.5);
	for (int i = 0; i <= c->width; i++) {
		cairo_move_to(cr, x + i * cell, y);
		cairo_line_to(cr, x + i * cell, y + h);
	}
	for (int j = 0; j <= c->height; j++) {
		cairo_move_to(cr, x, y + j * cell);
		cairo_line_to(cr, x + w, y + j * cell);
	}
	cairo_stroke(cr);
	if (mark_x >= 0 && mark_x < c->width && mark_y >= 0 && mark_y < c->height) {
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_set_line_width(cr, 1.2);
		cairo_new_path(cr);
		cairo_arc(cr, x + (mark_x + 0.5) * cell, y + (mark_y + 0.5) * cell, cell * 0.32, 0,
		          2 * 3.14159265358979);
		cairo_stroke(cr);
		cairo_arc(cr, x + (mark_x + 0.5) * cell, y + (mark_y + 0.5) * cell, cell * 0.1, 0,
		          2 * 3.14159265358979);
		cairo_fill(cr);
	}
	p->y = y + h + 4;
	p->empty = false;
	if (caption && !page_flow_text(p, caption, FONT_CAPTION, x - label_w, w + label_w))
		return false;
	p->y += BLOCK_GAP;
	return page_check(p);
}

/* ---- Writing ---- */

/* Replays page i onto cr (in points) and draws its footer. */
static void replay(Page *p, cairo_t *cr, int i)
{
	cairo_set_source_surface(cr, p->pages[i], 0, 0);
	cairo_paint(cr);
	set_font_options(cr);
	double y = PAGE_HEIGHT_PT - PAGE_MARGIN_PT;
	cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
	cairo_set_line_width(cr, 0.5);
	cairo_move_to(cr, LEFT, y - FOOTER_PT - 2);
	cairo_line_to(cr, RIGHT, y - FOOTER_PT - 2);
	cairo_stroke(cr);
	page_use_font(cr, FONT_FOOTER);
	cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
	page_show_text(cr, LEFT, y, p->footer, strlen(p->footer));
	char num[64];
	snprintf(num, sizeof num, "page %d of %d", i + 1, p->npages);
	page_show_text(cr, RIGHT - page_text_width(cr, num, strlen(num)), y, num, strlen(num));
	/* A section of more than one page: whose each page is, at its top. */
	int sec = p->section[i], first = i, last = i;
	while (sec >= 0 && first > 0 && p->section[first - 1] == sec)
		first--;
	while (sec >= 0 && last + 1 < p->npages && p->section[last + 1] == sec)
		last++;
	if (sec < 0 || first == last)
		return;
	const PageSection *s = &p->sections[sec];
	char right[sizeof s->right + 64];
	snprintf(right, sizeof right, "%s%spage %d of %d", s->right, s->right[0] ? ", " : "",
	         i - first + 1, last - first + 1);
	page_use_font(cr, FONT_HEAD_LINE);
	cairo_set_source_rgb(cr, 0, 0, 0);
	if (i > first) /* the first page's own heading says it */
		page_show_text(cr, LEFT, TOP - HEAD_GAP, s->left, strlen(s->left));
	page_show_text(cr, RIGHT - page_text_width(cr, right, strlen(right)), TOP - HEAD_GAP, right,
	               strlen(right));
}

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int len)
{
	FILE *f = closure;
	return fwrite(data, 1, len, f) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

bool page_write_pdf(Page *p, FILE *f)
{
	if (p->error[0])
		return false;
	cairo_surface_t *s = cairo_pdf_surface_create_for_stream(write_stream, f, PAGE_WIDTH_PT,
	                                                         PAGE_HEIGHT_PT);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, p->title);
	if (p->author[0])
		cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_AUTHOR, p->author);
	cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, p->footer);
	cairo_t *cr = cairo_create(s);
	for (int i = 0; i < p->npages && cairo_status(cr) == CAIRO_STATUS_SUCCESS; i++) {
		replay(p, cr, i);
		cairo_show_page(cr);
	}
	cairo_status_t st = cairo_status(cr);
	cairo_destroy(cr);
	cairo_surface_finish(s);
	if (st == CAIRO_STATUS_SUCCESS)
		st = cairo_surface_status(s);
	cairo_surface_destroy(s);
	if (st == CAIRO_STATUS_SUCCESS && (fflush(f) != 0 || ferror(f)))
		st = CAIRO_STATUS_WRITE_ERROR;
	if (st != CAIRO_STATUS_SUCCESS)
		return page_fail(p, "%s", st == CAIRO_STATUS_WRITE_ERROR ? "write error" : cairo_status_to_string(st));
	return true;
}

bool page_raster(Page *p, int first, int count, double dpi, Canvas *out)
{
	if (p->error[0])
		return false;
	if (count == 0)
		count = p->npages - first;
	if (first < 0 || count < 1 || first + count > p->npages || dpi <= 0 || dpi > 600)
		return page_fail(p, "pages %d..%d of %d at %g dpi", first + 1, first + count, p->npages, dpi);
	double k = dpi / 72.0;
	int pw = (int)(PAGE_WIDTH_PT * k + 0.5), ph = (int)(PAGE_HEIGHT_PT * k + 0.5);
	int gap = (int)(12 * k + 0.5);
	int64_t total = (int64_t)ph * count + (int64_t)gap * (count - 1);
	if (total > 32767)
		return page_fail(p, "%d pages at %g dpi make too tall a picture", count, dpi);
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pw, (int)total);
	cairo_t *cr = cairo_create(s);
	cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
	cairo_paint(cr);
	for (int i = 0; i < count; i++) {
		cairo_save(cr);
		cairo_translate(cr, 0, (double)i * (ph + gap));
		cairo_rectangle(cr, 0, 0, pw, ph);
		cairo_clip(cr);
		cairo_set_source_rgb(cr, 1, 1, 1);
		cairo_paint(cr);
		cairo_scale(cr, k, k);
		replay(p, cr, first + i);
		cairo_restore(cr);
	}
	cairo_status_t st = cairo_status(cr);
	cairo_destroy(cr);
	cairo_surface_flush(s);
	bool ok = st == CAIRO_STATUS_SUCCESS && cairo_surface_status(s) == CAIRO_STATUS_SUCCESS;
	if (ok && !canvas_new(out, pw, (int)total))
		ok = false;
	if (ok) {
		const unsigned char *data = cairo_image_surface_get_data(s);
		int stride = cairo_image_surface_get_stride(s);
		for (int y = 0; y < (int)total; y++) {
			const uint32_t *src = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
			uint32_t *dst = out->pixels + (size_t)y * (size_t)out->stride;
			for (int x = 0; x < pw; x++)
				dst[x] = src[x] & 0xFFFFFFu;
		}
	}
	cairo_surface_destroy(s);
	return ok || page_fail(p, "out of memory for a %dx%lld picture", pw, (long long)total);
}
