#ifndef CGLAB_FILL_ORDER_H
#define CGLAB_FILL_ORDER_H

/*
 * The orders in which the teaching seed fills (fill.h, trace_fill.h) try a
 * pixel's neighbours: one table for every fill that recurses.  Each order
 * lists eight neighbours (x + dx[k], y + dy[k]) in device coordinates
 * (y down, as the manual's putpixel and cglab's canvas have it); a
 * 4-connected fill tries the first four, an 8-connected one all eight, so
 * the first four are always the edge neighbours.
 *
 *   FILL_ORDER_FLOOD (cglab's first order): the manual's FloodFill4,
 *     right, left, down, up: (x+1, y), (x-1, y), (x, y+1), (x, y-1).  The
 *     manual has no 8-connected flood fill; for 8 cglab then tries the
 *     diagonals right-down, left-down, right-up, left-up.
 *   FILL_ORDER_BOUNDARY: the manual's boundaryFill4, right, down, left, up:
 *     (x+1, y), (x, y+1), (x-1, y), (x, y-1); for 8 its boundaryFill8,
 *     which makes those four calls, then (x-1, y-1), (x-1, y+1),
 *     (x-1, y+1) again, (x+1, y-1), (x+1, y+1).  The repeated call is
 *     left out, which changes nothing: when the first call on (x-1, y+1)
 *     returns, that pixel is the boundary or the fill colour (it was, or
 *     the call set it), so the second call sets no pixel and returns.  The
 *     eight distinct calls in the manual's order are its order.
 */

#include <stdbool.h>

typedef enum {
	FILL_ORDER_FLOOD,
	FILL_ORDER_BOUNDARY,
	FILL_ORDERS,
} FillOrder;

typedef struct {
	const char *word;   /* for cglab --trace: "manual-boundary" */
	const char *source4, *source8; /* the manual's listing for 4 and for 8: "boundaryFill4" */
	const char *order8; /* the 8-connected order in a sentence: "boundaryFill8 order" */
	const char *names4; /* the edge neighbours: "right, down, left, up" */
	const char *names8; /* the diagonals after them: "left-up, left-down, right-up, right-down" */
	int dx[8], dy[8];
} FillOrderInfo;

extern const FillOrderInfo fill_orders[FILL_ORDERS];

/* fill_order_lookup finds the order named word (its .word); false if none is. */
bool fill_order_lookup(const char *word, FillOrder *out);

#endif
