#ifndef CGLAB_CHECK_RECORDS_H
#define CGLAB_CHECK_RECORDS_H

/*
 * The parser of the records a case's program writes to cglab (driver.c's
 * protocol), one per line:
 *   P x y color      a putpixel call (ints)
 *   R v1 ... vn      the numbers a computing kind returned (1 to 8 doubles)
 *   E depth [frame]  the student's function returned (depth: bytes of
 *                    stack; frame: bytes of one call of a recursion)
 *   X depth [frame]  the program is being killed by a crash signal
 * A pure function of the bytes: no I/O, no allocation but the plot list,
 * so that it can be fuzzed.  Anything else -- an unknown or malformed
 * line, a line over RECORD_LINE_MAX bytes, a second R, anything after E
 * or X, an unfinished last line -- marks the run garbled: the program
 * wrote on cglab's channel itself, and the case fails.
 */

#include <stdbool.h>
#include <stddef.h>

#include "check/run.h"

enum { RECORD_LINE_MAX = 512 };

typedef struct {
	char line[RECORD_LINE_MAX];
	size_t len;
	bool overlong;   /* the current line passed RECORD_LINE_MAX */
	bool ended;      /* E or X seen */
	size_t max_plots;
} RecordParser;

void record_parser_init(RecordParser *p, size_t max_plots);

/*
 * record_feed parses n more bytes into r.  Returns false once more than
 * max_plots plots came (r->truncated): the caller stops the program.
 */
bool record_feed(RecordParser *p, RunResult *r, const char *bytes, size_t n);

/* record_finish ends the stream: an unfinished last line garbles the run. */
void record_finish(RecordParser *p, RunResult *r);

/* run_result_free frees the plots the parser gathered and clears r. */
void run_result_free(RunResult *r);

#endif
