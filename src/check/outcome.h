#ifndef CGLAB_CHECK_OUTCOME_H
#define CGLAB_CHECK_OUTCOME_H

/*
 * How a case's program ended, as the parent learns it: from the wait
 * status of its process, then in words when it did not run to the end.
 * Pure functions of their arguments, so that they can be fuzzed with the
 * record parser (fuzz/fuzz_check.c).
 */

#include <stdbool.h>
#include <stddef.h>

#include "check/kinds.h"
#include "check/run.h"

/*
 * run_outcome sets r's signal, exit_status and timed_out from the wait
 * status of the process run_case started (bwrap's, or the program's when
 * unsafe); killed says the parent killed it at its deadline.  bwrap exits
 * with its command's status, or 128 + the signal that killed it; a
 * program killed by the parent (its deadline, its cap of plots, garbage on
 * its channel) has not crashed.
 */
void run_outcome(RunResult *r, int status, bool killed, bool unsafe);

/* run_failure says why a case did not run to the end, or "" when it did (the judge decides). */
void run_failure(const CheckKind *kind, const RunResult *r, char *what, size_t len);

#endif
