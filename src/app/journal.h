#ifndef CGLAB_JOURNAL_H
#define CGLAB_JOURNAL_H

/*
 * The lab journal: one experiment's record on printable pages (page.h),
 * what a student hands in.  In order:
 *   the experiment's number and title, its aim (the lab's summary);
 *   the run: the lab's choices in force, the picture's size and the date;
 *   the picture in the print theme, the status line as its caption;
 *   the run's trace title and notes (the rules and start values, as
 *   `cglab --trace` prints them), then every table of the run whole, in
 *   the textbook's columns, continued over pages (cut at max_rows, the
 *   table's last line then saying so);
 *   the inputs that made the run (the script, or the session's input).
 * Ctrl+P in the window and `cglab --render LAB --journal FILE` make it
 * (app.h: app_journal).
 */

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "app/history.h"
#include "app/page.h"
#include "labs/lab.h"

typedef struct {
	const Lab *lab;
	const Canvas *picture;        /* in the print theme */
	const char *caption;          /* the status line, or NULL */
	const char *choices;          /* the checked menu items, ", " between, or NULL */
	Trace *trace;                 /* the run's tables, or NULL (nothing to step) */
	int64_t max_rows;             /* of each table, >= 1 */
	const char *inputs;           /* lines, or NULL */
	const char *when;             /* the date and time, or NULL */
} JournalRun;

/* The rows of one table a journal prints at most (about a hundred pages). */
#define JOURNAL_MAX_ROWS INT64_C(5000)

/*
 * journal_page lays out r's pages; NULL with a one-line reason in err when
 * memory runs out.
 */
Page *journal_page(const JournalRun *r, char *err, size_t errlen);

/*
 * journal_save writes p as PDF to "DIR/cglab-LAB-YYYY-MM-DD-HHMMSS-journal.pdf"
 * (with "-N" before "-journal" for the first N that is free: an existing
 * file is never replaced), the name in path; false with a one-line reason
 * in err, no file left.
 */
bool journal_save(Page *p, const char *dir, const char *lab, const struct tm *when, char *path,
                  size_t pathlen, char *err, size_t errlen);

/*
 * journal_inputs writes the input of history h (as the lab received it:
 * lab-canvas pixels) as lines a person reads: "click (x, y)", "press",
 * "drag to", "release", "key NAME", "choose LABEL", "clear",
 * "exercise ALGO, seed N"; an input
 * repeated at once is one line ending in "(N times)".  A drag's
 * motions are one line; the pointer's other motions are left out.  Text
 * that does not fit ends in a line saying how many inputs were left out.
 */
void journal_inputs(const History *h, const Lab *lab, char *out, size_t len);

#endif
