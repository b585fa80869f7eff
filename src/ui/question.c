#include <stdarg.h>
#include <stdio.h>
#include <string.h>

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

static bool cell_same(const QuestionCell *a, const QuestionCell *b)
{
	return !strcmp(a->label, b->label) && !strcmp(a->text, b->text) && a->outcode == b->outcode &&
	       a->point == b->point && a->points == b->points &&
	       a->table == b->table && a->row == b->row && a->col == b->col && a->count == b->count &&
	       a->part == b->part && a->level == b->level &&
	       (!a->level || (a->t == b->t && !strcmp(a->before, b->before)));
}

bool question_same(const StepQuestion *a, const StepQuestion *b)
{
	if (a->ncells != b->ncells)
		return false;
	for (int i = 0; i < a->ncells; i++)
		if (!cell_same(&a->cell[i], &b->cell[i]))
			return false;
	if (a->ncells)
		return true;
	for (int i = 0; i < 2; i++)
		if (a->pixel[i].x != b->pixel[i].x || a->pixel[i].y != b->pixel[i].y ||
		    a->table[i].x != b->table[i].x || a->table[i].y != b->table[i].y)
			return false;
	return a->right == b->right && a->tie == b->tie && a->has_value == b->has_value &&
	       (!a->has_value || a->value == b->value) && a->has_real == b->has_real &&
	       (!a->has_real || (a->real_col == b->real_col && !strcmp(a->real_text, b->real_text)));
}

unsigned question_value_key(const StepQuestion *q)
{
	return q->has_value ? 'p' : q->has_real ? 'v' : 0;
}
