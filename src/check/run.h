#ifndef CGLAB_CHECK_RUN_H
#define CGLAB_CHECK_RUN_H

/*
 * Running a student's program for one case in the sandbox (sandbox.h):
 * the program, statically linked, is the only file of its read-only root
 * besides the case's own files, in a 4 MiB tmpfs that is its working
 * directory and vanishes with it; limits on CPU time, address space and
 * file size, no core dump; stdin, stdout and stderr on /dev/null; its
 * records (records.h) read through a pipe on its fd 3 within a wall-clock
 * limit, after which its namespace is killed.  The stack is RUN_STACK_BYTES.
 */

#include <stdbool.h>
#include <stddef.h>

/*
 * A case's wall clock (cglab's), and its CPU limit (RLIMIT_CPU), the
 * kernel's backstop should that clock fail: a second above it, since a
 * single-threaded program's CPU time never passes its wall time, so that
 * an endless loop is always ended by the clock, with one message, and the
 * two never race.  The stack a case runs with (RLIMIT_STACK), whatever the
 * teacher's shell has: Linux's default.
 */
enum { RUN_TIMEOUT_S = 5, RUN_CPU_S = RUN_TIMEOUT_S + 1, RUN_STACK_BYTES = 8 << 20 };

typedef struct {
	int x, y, color;
} Plot;

typedef struct {
	Plot *plots;      /* the putpixel calls in order */
	size_t n, cap;
	double value[8];  /* the numbers a computing kind returned ("R") */
	int nvalues;
	bool returned;    /* the student's function returned ("E") */
	long depth;       /* the deepest stack seen at a putpixel, bytes */
	long frame;       /* the commonest step down between putpixels (a call), or 0 */
	int signal;       /* the signal that killed it (crash), or 0 */
	int exit_status;  /* when it exited: its status */
	bool timed_out;   /* no result within RUN_TIMEOUT_S (or RUN_CPU_S of CPU) */
	bool cpu_limit;   /* timed out by RLIMIT_CPU (SIGXCPU), not by the wall clock */
	bool truncated;   /* more than the cap of plots: stopped and killed */
	bool garbled;     /* it wrote something that is not driver.c's record */
} RunResult;

typedef struct {
	const char *program;  /* the compiled program, a host path */
	const char *dir;      /* the case's files (what prepare wrote) */
	const char *scratch;  /* cglab's scratch directory, above both */
	size_t max_plots;     /* more plots stop the program */
	bool unsafe;          /* --unsafe: no sandbox */
} RunJob;

/*
 * run_case runs job's program with argv (argv[0] included, NULL-terminated)
 * on the case.  Returns false with a message in err only when the child
 * could not be started or could not be watched (a poll that failed: an
 * internal error, the program killed at once).
 */
bool run_case(const RunJob *job, char *const *argv, RunResult *r, char *err, size_t errlen);

#endif
