#ifndef CGLAB_PAGE_IMPL_H
#define CGLAB_PAGE_IMPL_H

/*
 * Inside the printable pages (page.h): the document's state and the text
 * helpers that page.c (blocks, writing) and page_table.c (tables) share.
 * Only those two files include it.
 */

#include <cairo.h>

#include "app/page.h"

/* The type: sizes in points, leading as a multiple of the size. */
#define PAGE_SANS "sans-serif"
#define PAGE_MONO "monospace"
#define BODY_PT 10.0
#define H1_PT 17.0
#define H2_PT 12.0
#define MONO_PT 8.5
#define TABLE_PT 8.0
#define CAPTION_PT 9.0
#define FOOTER_PT 8.0
#define LEADING 1.25
#define CELL_PAD 2.0    /* inside a table cell, each side */
#define COL_SLACK 14.0  /* room a column gets beyond its widest cell, at most */
#define BLOCK_GAP 6.0   /* below a block */
#define FIELD_GAP 8.0   /* between a field's label and its value */
#define FOOTER_GAP 18.0 /* the body ends this far above the bottom margin's top */
#define HEAD_GAP 14.0   /* a section's line has its baseline this far above the body */

/* The body: inside the margins, above the footer. */
#define LEFT PAGE_MARGIN_PT
#define RIGHT (PAGE_WIDTH_PT - PAGE_MARGIN_PT)
#define TOP PAGE_MARGIN_PT
#define BOTTOM (PAGE_HEIGHT_PT - PAGE_MARGIN_PT - FOOTER_GAP)

enum { MEASURE_MAX = 4096 }; /* bytes of one line measured: no line is longer */

/* A run of pages that says whose they are at their top (page_section). */
typedef struct {
	char left[128], right[128];
} PageSection;

struct Page {
	cairo_surface_t **pages; /* one recording a page */
	int *section;            /* each page's section (an index of sections), -1 none */
	int npages, cap;
	PageSection *sections;
	int nsections, sections_cap;
	cairo_t *cr;             /* drawing on pages[npages - 1] */
	double y;                /* where the next block starts */
	bool empty;              /* nothing is on the current page yet */
	char title[256], author[256], footer[256];
	char error[256];
};

typedef struct {
	const char *family;
	double size;
	bool bold, italic;
} Font;

#define FONT_BODY ((Font){PAGE_SANS, BODY_PT, false, false})
#define FONT_BOLD ((Font){PAGE_SANS, BODY_PT, true, false})
#define FONT_PRE ((Font){PAGE_MONO, MONO_PT, false, false})
#define FONT_CELL ((Font){PAGE_SANS, TABLE_PT, false, false})
#define FONT_HEAD ((Font){PAGE_SANS, TABLE_PT, true, false})
#define FONT_CAPTION ((Font){PAGE_SANS, CAPTION_PT, false, true})
#define FONT_FOOTER ((Font){PAGE_SANS, FOOTER_PT, false, false})
#define FONT_HEAD_LINE ((Font){PAGE_SANS, BODY_PT, false, false})

/* page_fail records the document's first failure (printf-style); returns false. */
bool page_fail(Page *p, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

/* page_check turns a failure of the cairo context into the document's; false then. */
bool page_check(Page *p);

/* page_add_page starts a new page; page_room starts one unless h points fit (or the page is empty). */
bool page_add_page(Page *p);
bool page_room(Page *p, double h);

void page_use_font(cairo_t *cr, Font f);
double page_line_height(Font f);
/* page_text_width is the advance of s[0..len) in cr's font. */
double page_text_width(cairo_t *cr, const char *s, size_t len);
/* page_show_text draws s[0..len) with its baseline at (x, y). */
void page_show_text(cairo_t *cr, double x, double y, const char *s, size_t len);

/*
 * page_next_break is the end of the next unit of s[from..n): up to and
 * including the next break, a space, or a ',' or ';' not followed by a
 * space; with outer, only breaks outside parentheses count.
 */
size_t page_next_break(const char *s, size_t from, size_t n, bool outer);

typedef struct {
	size_t start, len;
} Span;

/*
 * page_wrap breaks the line s[0..n) (no '\n') into lines at most width wide
 * in cr's font (cr NULL: written by hand, page_hand_width), storing at
 * most max of them in out; returns how many there are.  Each line is the most units that fit (breaks outside parentheses
 * first, then inside, then between characters).
 */
size_t page_wrap(cairo_t *cr, const char *s, size_t n, double width, Span *out, size_t max);

/*
 * page_flow_text flows text (lines split at '\n', each wrapped to width)
 * from x in font, a line at a time, breaking pages between lines.
 */
bool page_flow_text(Page *p, const char *text, Font font, double x, double width);

#endif
