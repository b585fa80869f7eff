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
 *  - Every page ends in a footer: the document's footer text (page_new)
 *    and "page N of M", laid out when the document is written.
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
 * A table's rows come from its source on demand, in order, once to measure
 * and once to draw: row writes the ncols cells of row k (0 <= k < nrows)
 * and says which are numbers; false if it could not (out of memory).
 */
typedef struct {
	char text[PAGE_CELL_MAX];
	bool numeric;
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

bool page_table(Page *p, const PageTable *t);

/* page_break starts a new page (nothing happens on a page still empty). */
bool page_break(Page *p);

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
