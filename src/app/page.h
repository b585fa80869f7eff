#ifndef CGLAB_PAGE_H
#define CGLAB_PAGE_H

/*
 * Printable pages: a document of A4 portrait pages that a caller fills
 * top to bottom with blocks (headings, paragraphs, preformatted lines,
 * label-value fields, a figure, tables), then writes as PDF or rasterizes.
 * The lab journal (journal.h) and the exercise sheets are made with it.
 *
 * Layout, the whole contract:
 *  - Blocks flow down the page inside the margins; a block that does not
 *    fit in what is left of the page starts the next page (page_break
 *    starts one on purpose).  Only a table, a paragraph and preformatted
 *    text are split over pages: a table between rows, its header repeated
 *    under a "(continued)" line; text between lines.
 *  - Text is UTF-8, drawn in the system's sans-serif and monospace fonts
 *    (fontconfig), wrapped at spaces and after ',' and ';' (a word wider
 *    than the room is broken between characters); '\n' ends a line.
 *  - A table fills the width between the margins: its columns get the
 *    width their widest cell needs when all fit, else the narrow ones keep
 *    theirs and the wide ones share the rest, their cells wrapped.  A row
 *    is never split over pages.  Numeric cells are right-aligned.
 *  - A table with cells left blank for a hand (PageCell.hand) is laid out
 *    for handwriting instead: each blank column has room for its longest
 *    answer as a hand writes it (page_hand_width), on as few lines as the
 *    width allows, every data row as high as the tallest needs (so neither
 *    a cell's width nor its row's height tells its answer), and light rules
 *    between the columns.
 *  - Every page ends in a footer: the document's footer text (page_new)
 *    and "page N of M", laid out when the document is written; a page of
 *    a section of several pages (page_section) begins with its line.
 * Nothing is printed and nothing exits: failures are a false return with a
 * one-line reason (page_error).  After a failure the document takes no
 * more blocks and writes nothing.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "cglab/canvas.h"

typedef struct Page Page;

/* A4 in points (1/72 inch), and the margin on every side. */
#define PAGE_WIDTH_PT 595.276
#define PAGE_HEIGHT_PT 841.89
#define PAGE_MARGIN_PT 48.0

enum {
	PAGE_CELL_MAX = 1024, /* bytes of one table cell, NUL included */
	PAGE_MAX_COLS = 16,
};

/*
 * page_new starts an empty document.  title and author go into the PDF's
 * metadata (author may be NULL); footer (may be NULL) is printed at the
 * bottom left of every page.  NULL only when memory runs out.
 */
Page *page_new(const char *title, const char *author, const char *footer);
void page_free(Page *p);

/* page_error is the reason of the first failure, or "" while there is none. */
const char *page_error(const Page *p);

/* page_count is the number of pages begun so far (at least 1). */
int page_count(const Page *p);

/* The blocks.  Each returns false on failure (page_error says why). */

/* page_heading: a title line (level 1, large) or a section heading (level 2). */
bool page_heading(Page *p, int level, const char *text);

/* page_paragraph: text in the body font, wrapped to the page's width. */
bool page_paragraph(Page *p, const char *text);

/* page_preformatted: lines in the monospace font, wrapped only where too wide. */
bool page_preformatted(Page *p, const char *text);

/* One line of a label-value list: "label" in bold, then its value wrapped beside it. */
typedef struct {
	const char *label;
	const char *value;
} PageField;

bool page_fields(Page *p, const PageField *fields, size_t n);

/*
 * page_figure draws the canvas c as a picture as wide as the page's body
 * (or narrower, to be at most max_height points high; 0: a third of the
 * page), centred, pixels kept square and sharp, in a thin frame, with the
 * caption (may be NULL) below it.
 */
bool page_figure(Page *p, const Canvas *c, double max_height, const char *caption);

/*
 * page_grid draws the canvas c as a grid of pixels, each a square cell
 * points wide in its colour, centred, with grey grid lines, each column's
 * x above it and each row's y at its left (y down, as the canvas has it),
 * and the pixel (mark_x, mark_y) ringed (none when it is outside c), the
 * caption (may be NULL) below: a picture a student reads pixels off.
 */
bool page_grid(Page *p, const Canvas *c, double cell, int mark_x, int mark_y,
               const char *caption);

/*
 * A table's rows come from its source on demand, as often and in whatever
 * order the layout needs (to measure, then to draw): row writes the ncols
 * cells of row k (0 <= k < nrows) and says which are numbers and which are
 * left blank for a hand; false if it could not (out of memory).
 */
typedef struct {
	char text[PAGE_CELL_MAX];
	bool numeric;
	bool hand; /* blank on the page, for a hand to write text in: text is only measured */
} PageCell;

typedef struct {
	const char *title;           /* a caption above the table (may be NULL) */
	size_t ncols;                /* 1..PAGE_MAX_COLS */
	const char *const *headers;  /* ncols column names */
	int64_t nrows;
	bool (*row)(void *ctx, int64_t k, PageCell *cells);
	void *ctx;
	const char *last_note;       /* a line under the table (a cut table says so), or NULL */
	double row_height;           /* a row's least height in points (0: its lines'), e.g.
	                                PAGE_WRITING_PT for rows a hand fills in */
} PageTable;

/* A ruled line of an exercise book, 8 mm: room to write a row's cells by hand. */
#define PAGE_WRITING_PT 22.68

/*
 * Handwriting's widths, a character at a time, for the blank cells of an
 * exercise sheet (a student writes in them with a pen, not in the sheet's
 * 8 pt type).  Derivation:
 *  - A digit: squared school paper gives each digit a 5 mm square, and a
 *    hand writing on the sheet's 8 mm lines (PAGE_WRITING_PT) writes
 *    digits about 4 to 5 mm apart.  4 mm is the most the page allows: the
 *    widest table, Cohen-Sutherland's nine columns, must hold side by side
 *    each column's widest piece that cannot be broken over lines, measured
 *    over every task of seeds 1-60 ("(10.77," in p0 and the new endpoint,
 *    "(25.92," in p1, "1001" in each of the codes, "bottom", "continue"):
 *    156 mm of handwriting at 4 mm a digit, 174 mm with the iter column and
 *    the cells' padding, of the 176 mm between the margins; at 4.5 mm a
 *    digit (and the rest in proportion) it is 194 mm.
 *  - Letters are written joined, about three quarters of a digit: 3 mm
 *    ("continue" 24 mm).  Capitals, signs (- + =) and other characters are
 *    a digit's 4 mm.
 *  - Space and the narrow marks . , ; : ( ) [ ] ' take 2 mm, half a digit.
 * Decimals are written to two places (the marking's precision, 0.01): the
 * source gives the answer in that form.
 */
#define PAGE_MM_PT (72.0 / 25.4)
#define PAGE_HAND_DIGIT_PT (4.0 * PAGE_MM_PT)
#define PAGE_HAND_LETTER_PT (3.0 * PAGE_MM_PT)
#define PAGE_HAND_NARROW_PT (2.0 * PAGE_MM_PT)
/* A blank column is at least four digits wide: -123 or 1001 fits, whatever its answers. */
#define PAGE_HAND_LEAST_PT (4 * PAGE_HAND_DIGIT_PT)

/* page_hand_width is s[0..len) written by hand, in points (the widths above). */
double page_hand_width(const char *s, size_t len);

/*
 * page_hand_lines is the number of lines s takes written by hand in a
 * column width points wide (its cell's padding inside), broken where a
 * table cell's text is (at spaces, after ',' and ';'); 0 when a piece of it
 * between such breaks is wider than the column.
 */
size_t page_hand_lines(const char *s, double width);

bool page_table(Page *p, const PageTable *t);

/*
 * page_table_layout is the layout page_table gives t, drawing nothing:
 * each column's width in points (widths[0..t->ncols)) and the lines of
 * handwriting each data row has room for (0 for a table with no blank
 * cell).  False on failure (page_error says why).
 */
bool page_table_layout(Page *p, const PageTable *t, double *widths, size_t *hand_lines);

/* page_break starts a new page (nothing happens on a page still empty). */
bool page_break(Page *p);

/*
 * page_section starts a new page as page_break does, and a section there:
 * the pages from it to the next section's first.  Each page of a section
 * of more than one page says whose it is in a line at its top: "right,
 * page i of n" at the right (i and n its number in the section and their
 * count, laid out when the document is written), and after the first
 * page, whose own heading says it, left at the left; a section of one
 * page says nothing there.  left and right may be NULL.
 */
bool page_section(Page *p, const char *left, const char *right);

/*
 * page_write_pdf writes the document to f as PDF, one PDF page a page;
 * false with the reason in page_error when f fails or memory runs out.
 * The document may be written again, or in the other form.
 */
bool page_write_pdf(Page *p, FILE *f);

/*
 * page_raster draws count pages from page first (0-based; count 0: to the
 * last) at dpi dots per inch, one below the other with a grey gap between,
 * into out, which it allocates (canvas_free it); false on failure (pages
 * out of range, no memory), out untouched.
 */
bool page_raster(Page *p, int first, int count, double dpi, Canvas *out);

#endif
