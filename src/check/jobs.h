#ifndef CGLAB_CHECK_JOBS_H
#define CGLAB_CHECK_JOBS_H

/*
 * Checking files in parallel (-j N): each file in a process of its own,
 * at most N at once, its report written to files in the run's directory
 * and copied to stdout and stderr in the files' order, so the output is
 * the same for any N.  On a terminal a progress line on stderr counts the
 * files done.  A file's process dies with cglab's (SIGKILL, its death
 * signal), and its sandboxes with it.
 */

#include <stdio.h>

/* One file's work: writes its report to out and err, returns its exit status (0, 1, 2). */
typedef int (*JobFn)(void *ctx, int index, FILE *out, FILE *err);

/*
 * A file whose process ended without its report (killed, or its report
 * could not be written) or with one that is not cglab's (over 256 KiB, or
 * holding a control byte other than tab and newline, which the report
 * never writes: a program run with --unsafe wrote into it): writes a
 * report of status 2 saying why.
 */
typedef void (*JobLostFn)(void *ctx, int index, FILE *out, FILE *err, const char *why);

/*
 * jobs_run runs fn for index 0 .. n - 1 (in processes when jobs > 1, in
 * order in this one otherwise) and returns the largest status; between
 * files' output it calls sep(ctx, index) when sep is not NULL (json's
 * commas).  scratch is a directory for the reports.  Every file is
 * reported: one whose process was lost (lost's why) with status 2.  The
 * caller must not have SIGCHLD ignored (its children would not be waited
 * for).
 */
int jobs_run(int n, int jobs, const char *scratch, JobFn fn, JobLostFn lost,
             void (*sep)(void *ctx, int index), void *ctx);

/* jobs_default is the number of processors online (at least 1). */
int jobs_default(void);

#endif
