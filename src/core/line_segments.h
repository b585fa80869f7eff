#ifndef CGLAB_CORE_LINE_SEGMENTS_H
#define CGLAB_CORE_LINE_SEGMENTS_H

/*
 * Many lines drawn at once, cache-friendly: core-private (no part of
 * cglab draws through it today; the line tests prove it exact and
 * bench/bench_lines.c measures it against line_draw, BENCHMARKS.md).
 */

#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/line.h"

/*
 * line_draw_segments draws n segments in one colour: exactly the pixels of
 * line_draw on each (in one colour the order they are drawn in cannot
 * show), the counterpart of XDrawSegments.  Steep segments (|dy| > |dx|)
 * of at least LINE_BAND_ROWS * 2 rows with both ends inside the clip are
 * drawn a band of LINE_BAND_ROWS rows at a time, all of them through one
 * band before the next, so that their stores stay in the cache; the others
 * by line_draw, as are all of them when memory for the bands runs out.
 */
enum { LINE_BAND_ROWS = 8 };
void line_draw_segments(Canvas *c, const LineSegment *segs, size_t n, uint32_t color);

#endif
