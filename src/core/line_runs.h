/*
 * Run-slice in fixed-width stores: x-major lines whose runs are 2 to 32
 * pixels long, each run written by two to eight overlapping vector stores.
 * Internal to the core (line.c).
 */
#ifndef CGLAB_CORE_LINE_RUNS_H
#define CGLAB_CORE_LINE_RUNS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/*
 * Whether line_runs takes the x-major line of major length n and minor
 * length m: runs of 2 to 32 pixels (1 <= m, 2 m <= n < 32 m), and at least
 * LINE_RUNS_MIN_MAJOR steps, below which setting up its two walkers (four
 * divisions) cost more than it saved on the benchmark's short lines.
 */
enum { LINE_RUNS_MIN_MAJOR = 64 };

static inline bool line_runs_fit(int n, int m)
{
	return n >= LINE_RUNS_MIN_MAJOR && m >= 1 && 2 * m <= n && n < 32 * m;
}

/*
 * Lights the n + 1 pixels of the x-major line that starts at p, of major
 * length n and minor length m with line_runs_fit(n, m), in the walk's rule
 * (line.c): pixel i at minor offset floor((2 m i + n) / 2n), rows
 * minor_step apart.  Requires n <= 32767 and every pixel of the line inside
 * the canvas; writes no other pixel.
 */
void line_runs(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color);

#endif
