#ifndef CGLAB_CORE_FILL_RUN_H
#define CGLAB_CORE_FILL_RUN_H

/*
 * The seed and span steppers' shared fill: core-private (trace_fill.h
 * embeds a FillRun in each stepper, so it includes this header; nothing
 * outside src/core/ calls these functions).
 */

#include <stdbool.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/fill.h"

/*
 * What the seed and the span steppers share: the canvas as it was, the
 * working copy the fill runs on, and the fill itself.  Its region is
 * fill.c's: flood fill takes the pixels of the seed's colour old (none when
 * that is the fill colour already), boundary fill the pixels neither the
 * boundary colour nor the fill colour.
 */
typedef struct {
	Canvas original, work;
	int sx, sy;
	uint32_t color, boundary, old;
	bool boundary_mode;
	Connectivity conn;
} FillRun;

/* fill_run_init copies c for the fill from (x, y); false if memory runs out. */
bool fill_run_init(FillRun *r, const Canvas *c, int x, int y, uint32_t color, bool boundary_mode,
                   uint32_t boundary, Connectivity conn);
void fill_run_free(FillRun *r);
/* fill_run_rewind makes the working copy the canvas as it was again. */
void fill_run_rewind(FillRun *r);
/* fill_run_member tells whether a pixel of colour v belongs to the region. */
bool fill_run_member(const FillRun *r, uint32_t v);

#endif
