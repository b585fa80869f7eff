#ifndef CGLAB_CHECK_VERDICT_H
#define CGLAB_CHECK_VERDICT_H

/*
 * From the runs of a file's cases to its verdicts: the judges of the
 * kind, after every case has run.  No I/O and no process: everything the
 * parent concludes from what the children wrote, so that it can be fuzzed
 * (fuzz/fuzz_check.c).
 */

#include "check/kinds.h"
#include "check/report.h"
#include "check/run.h"

/*
 * verdicts judges the kind's n = fr->total cases into fr (its cases
 * allocated, each one's desc and classes set, and the what of each case
 * that did not run to the end).  ran[k] is case k's run when it ran to
 * the end, else NULL.  choose first sees every run and settles st->algo,
 * then each run is judged; fr's passed, status, checked_as, ties,
 * tie_first and note are set.  With shown not NULL, *shown becomes the
 * first failing case's run for --show (kinds.h's show), titled, unless
 * it is already set.
 */
void verdicts(const CheckKind *kind, CheckState *st, const RunResult *const *ran, FileResult *fr,
              StudentRun **shown);

#endif
