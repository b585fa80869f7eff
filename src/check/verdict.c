#include <stdio.h>

#include "check/verdict.h"

void verdicts(const CheckKind *kind, CheckState *st, const RunResult *const *ran, FileResult *fr,
              StudentRun **shown)
{
	int n = fr->total;
	if (kind->choose)
		kind->choose(ran, n, st);
	for (int k = 0; k < n; k++) {
		CaseResult *cr = &fr->cases[k];
		cr->judged = ran[k] != NULL;
		if (ran[k]) {
			st->fault = NULL;
			cr->pass = kind->judge(k, ran[k], st, cr->what, sizeof cr->what);
			cr->fault = cr->pass ? NULL : st->fault;
		}
		fr->passed += cr->pass;
		if (!cr->pass && shown && !*shown && ran[k] && kind->show &&
		    (*shown = kind->show(k, ran[k], st))) {
			snprintf((*shown)->title, sizeof (*shown)->title, "case %d of %d: %s", k + 1, n,
			         cr->desc);
			snprintf((*shown)->verdict, sizeof (*shown)->verdict, "%s", cr->what);
		}
	}
	fr->checked_as = kind->algo_name ? kind->algo_name(st) : NULL;
	fr->ties = st->ties;
	snprintf(fr->tie_first, sizeof fr->tie_first, "%s", st->tie_first);
	snprintf(fr->note, sizeof fr->note, "%s", st->note);
	fr->status = fr->passed == n ? 0 : 1;
}
