#ifndef CGLAB_FILL_H
#define CGLAB_FILL_H

/*
 * Seed fills: flood fill and boundary fill, 4- or 8-connected.
 *
 * Flood fill recolours the connected region of pixels that have the seed's
 * colour.  Boundary fill recolours the connected region of pixels that are
 * neither the boundary colour nor already the fill colour.  Connectivity 4
 * joins a pixel to its edge neighbours, 8 also to its corner neighbours, so
 * an 8-connected fill leaks through a one-pixel diagonal gap that stops a
 * 4-connected one.  Only pixels inside the canvas clip rectangle are read or
 * written; a seed outside it fills nothing.
 *
 * The fast fills are span fills after Heckbert ("A Seed Fill Algorithm",
 * Graphics Gems, 1990) and Fishkin: a stack of filled segments, each
 * exploring the next scan line over its own extent (widened by one pixel on
 * each side for 8-connectivity) and pushing back only where the new segment
 * leaks past its parent, so each pixel is read about once.  The stack is a
 * growable array on the heap: no recursion on the C stack, no fixed limit;
 * if memory runs out the fill stops and says so.
 *
 * The teaching fills visit pixels in the textbook recursive order,
 * fill(x, y) then its neighbours in the order chosen (fill_order.h: the
 * manual's FloodFill4, right, left, down, up, or its boundaryFill4/8,
 * right, down, left, up), from an explicit stack of frames, reporting each
 * pixel and the stack depth at which it is set.  They reach the same final
 * image in every order; the order in which they set the pixels differs.
 */

#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/fill_order.h"

typedef enum {
	FILL_4 = 4,
	FILL_8 = 8,
} Connectivity;

typedef enum {
	FILL_OK = 0,
	FILL_ERR_NOMEM, /* the stack could not grow; the region is partly filled */
} FillStatus;

typedef struct {
	size_t pixels;    /* pixels recoloured */
	size_t reads;     /* pixel reads (the fast fills) */
	size_t max_depth; /* the largest stack depth reached */
} FillStats;

/* A teaching fill's visitor: pixel (x, y) was just set at stack depth depth. */
typedef void (*FillVisit)(void *ctx, int x, int y, size_t depth);

FillStatus fill_flood(Canvas *c, int x, int y, uint32_t color, Connectivity conn,
                      FillStats *stats);
FillStatus fill_boundary(Canvas *c, int x, int y, uint32_t color, uint32_t boundary,
                         Connectivity conn, FillStats *stats);

FillStatus fill_flood_teaching(Canvas *c, int x, int y, uint32_t color, Connectivity conn,
                               FillOrder order, FillVisit visit, void *ctx, FillStats *stats);
FillStatus fill_boundary_teaching(Canvas *c, int x, int y, uint32_t color, uint32_t boundary,
                                  Connectivity conn, FillOrder order, FillVisit visit,
                                  void *ctx, FillStats *stats);

#endif
