#ifndef CGLAB_BGIRUN_H
#define CGLAB_BGIRUN_H

/*
 * Running a program of the lab-program corpus (tests/bgi/) headless, as a
 * student's would run: in a child with its own standard input, output and
 * error, CGLAB_GRAPHICS_OUTPUT set and no display, and its picture, output
 * and exit status read back.  Shared by the corpus's suites.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"

/* The EGA/VGA default palette, BGI colour numbers 0..15 (the IBM EGA's 64-colour rule). */
extern const uint32_t ega[16];

typedef struct {
	const char *input;   /* standard input, or NULL for an empty one */
	const char *seconds; /* CGLAB_GRAPHICS_SECONDS, or NULL */
	const char *keys;    /* CGLAB_GRAPHICS_KEYS, or NULL */
	bool frames;         /* CGLAB_GRAPHICS_FRAMES into dir/frames */
	int kill_after;      /* > 0: SIGTERM once this many frames were written */
	const char *fonts;   /* CGLAB_GRAPHICS_FONTS, or NULL */
	bool png;            /* the picture written as dir/pic.png, not dir/pic.ppm (not loaded) */
	bool tty_stderr;     /* standard error a terminal (a pseudo-terminal's slave), read into err */
} RunOpts;

typedef struct {
	char dir[256];
	int status;       /* the exit status, or 128 + the signal */
	char out[8192];   /* standard output */
	char err[8192];   /* standard error */
	Canvas pic;       /* the picture written, if have_pic */
	bool have_pic;
} Run;

/* run runs tests/bgi/name headless with opts; the child's files live in r->dir until run_done. */
void run(const char *name, const RunOpts *opts, Run *r);

/* run_done removes the run's files. */
void run_done(Run *r);

/* frame_written tells whether CGLAB_GRAPHICS_FRAMES's frame n is in dir/frames. */
bool frame_written(const char *dir, int n);

/* same compares whole pictures and, if report, names the first differing pixel. */
bool same(const Canvas *got, const Canvas *want, bool report);

/*
 * direction_on_arc: whether the direction of (dx, dy) (y down), in degrees
 * anticlockwise from 3 o'clock in [0, 360), lies on the arc from st
 * anticlockwise to end (end - st up to 360).
 */
bool direction_on_arc(int dx, int dy, int st, int end);

#endif
