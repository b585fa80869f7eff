#include <stdarg.h>
#include <stdio.h>

#include "ui/question.h"

QuestionCell *question_cell(StepQuestion *q, int table, int64_t row, int col, int count,
                            const char *rule, const char *fmt, ...)
{
	if (q->ncells >= QUESTION_CELLS_MAX)
		return NULL;
	QuestionCell *c = &q->cell[q->ncells++];
	*c = (QuestionCell){.table = table, .row = row, .col = col, .count = count, .rule = rule};
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(c->label, sizeof c->label, fmt, ap);
	va_end(ap);
	return c;
}
