#ifndef CGLAB_LINE_H
#define CGLAB_LINE_H

/*
 * Bresenham's line (Bresenham 1965), the zero-width line of every other
 * primitive.
 *
 * Pixel rule: both endpoints are lit.  The endpoints are first ordered so
 * that the major axis (x when |dx| >= |dy|, else y) increases; then at each
 * major step i = 0..|d_major| the minor offset is the exact value
 * i*|d_minor|/|d_major| rounded to nearest, with ties (a fraction of exactly
 * one half) rounded away from the start, i.e. a tie steps diagonally.
 * Because the ordering comes first, the same pixels are lit whichever
 * endpoint is given first.  With the X server's line bias of 216 (Xorg's
 * default; `Xvfb -linebias 216`) XDrawLine lights the same pixels.
 *
 * Clipping: only the part of the walk inside the canvas clip rectangle is
 * visited, starting at the exact error term of the first visible step, so a
 * clipped line lights exactly the visible subset of the unclipped line's
 * pixels.  Any int coordinates are safe.
 */

#include "cglab/canvas.h"

/*
 * A line pixel visitor: called for each visible pixel, with i the pixel's
 * distance in major-axis steps from (x0, y0) as given, so i runs 0..n where
 * n = max(|dx|, |dy|) (for dash phases).  Pixels come in walk order, which
 * for Bresenham may run from either end.
 */
typedef void (*LinePlot)(void *ctx, int x, int y, int64_t i);

/* line_steps is n = max(|x1 - x0|, |y1 - y0|): a line has n + 1 pixels. */
int64_t line_steps(int x0, int y0, int x1, int y1);

/* line_draw draws the Bresenham line from (x0,y0) to (x1,y1). */
void line_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color);

/* A line segment, from (x0, y0) to (x1, y1). */
typedef struct {
	int x0, y0, x1, y1;
} LineSegment;

/*
 * line_walk visits the pixels of the same line that lie inside clip, calling
 * plot for each.  Returns the number of pixels visited.
 */
int64_t line_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot, void *ctx);

/*
 * line_draw4 draws the 4-connected Bresenham line: the pixels of line_draw
 * plus, wherever two of them touch only at a corner, the pixel that takes
 * the major-axis step first (for an x-major line between (x, y) and
 * (x + 1, y +- 1), the pixel (x + 1, y)).  Consecutive pixels then share an
 * edge, so an 8-connected seed fill cannot cross the line diagonally.  Like
 * line_draw it lights the same pixels whichever endpoint comes first, and a
 * clipped line lights the visible subset of the unclipped one.
 */
void line_draw4(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color);

/*
 * The DDA (digital differential analyser) line.
 *
 * Pixel rule: from (x0, y0) as given, n = max(|dx|, |dy|) steps of one pixel
 * along the major axis; at step i the minor coordinate is
 *     floor(b0 + i * db / n + 1/2)
 * of the exact rational value, decided in integer arithmetic (line_dda.c), so
 * a value exactly half way is a tie however the slope would round in
 * floating point: (0,0)-(22,15) has y = 7.5 at x = 11 and lights (11, 8).
 * Ties round towards +inf, not away from the start, so unlike Bresenham a
 * DDA line may light different pixels when drawn in the other direction;
 * the two algorithms agree except at ties.  Both endpoints are lit.
 * line_dda_draw and line_dda_walk light the same pixels (tested).
 */
void line_dda_draw(Canvas *c, int x0, int y0, int x1, int y1, uint32_t color);
int64_t line_dda_walk(Rect clip, int x0, int y0, int x1, int y1, LinePlot plot, void *ctx);

typedef enum {
	LINE_BRESENHAM,
	LINE_DDA,
	LINE_DDA_ACCUMULATING, /* the manual's DDA, adding float increments (line_dda_acc.h) */
	LINE_DDA_ACCUMULATING_DOUBLE, /* the same in double (line_dda_acc.h) */
} LineAlgo;

/* line_algo_walk is line_walk, line_dda_walk or an accumulating walk, as algo says. */
int64_t line_algo_walk(LineAlgo algo, Rect clip, int x0, int y0, int x1, int y1, LinePlot plot,
                       void *ctx);

/*
 * Line styles: an on/off mask over the pixel steps and a width.
 *
 * Step i of a line (counted from the polyline's first pixel, see LinePen) is
 * lit when bit (i mod period) of mask is set, bit 0 first.  With width 1 the
 * lit steps are the algorithm's pixels.  With width w >= 2 the line is the
 * X11 wide-line model with butt caps: the pixels whose centres lie inside
 * the rectangle of width w centred on the segment, from one endpoint to the
 * other, under the fill rule of polyfill.h.  The pattern then scales with
 * the pen: each mask bit covers w steps (step i is lit when bit
 * (floor(i / w) mod period) is set), so a dotted wide line is a row of
 * w x w squares and a dashed one of bars w wide, not hatching.  Each run of
 * lit steps a..b is the part of the rectangle between a/n and (b+1)/n of
 * the way along (the last run ending at the far endpoint).  A zero-length
 * wide line is a w x w square.
 */
enum { LINE_MAX_WIDTH = 64 };

typedef struct {
	LineAlgo algo;
	uint32_t mask; /* bit k: step k of each period is lit */
	int period;    /* 1..32 */
	int width;     /* 1..LINE_MAX_WIDTH */
} LineStyle;

/* The syllabus's styles: simple, dotted (1 on, 3 off), dashed (8 on, 4 off). */
static const LineStyle LINE_SIMPLE = {LINE_BRESENHAM, 0x1u, 1, 1};
static const LineStyle LINE_DOTTED = {LINE_BRESENHAM, 0x1u, 4, 1};
static const LineStyle LINE_DASHED = {LINE_BRESENHAM, 0xffu, 12, 1};

/* A pen carries a style and the phase at which the next segment starts. */
typedef struct {
	LineStyle style;
	int64_t phase;
} LinePen;

/* line_style_valid tells whether period, mask and width are in range. */
bool line_style_valid(const LineStyle *s);

/*
 * line_styled draws one segment with the pen and advances its phase by the
 * segment's n, so the next segment of a polyline continues the pattern (the
 * shared vertex has the same phase in both).
 */
void line_styled(Canvas *c, LinePen *pen, int x0, int y0, int x1, int y1, uint32_t color);

#endif
