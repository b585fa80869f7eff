#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/exercise_mode.h"
#include "app/shellkeys.h"
#include "cglab/exercise.h"
#include "ui/keys.h"

/*
 * The answer of step j, for writing: the array grows (doubling, never past
 * n) to hold it, the new answers open.  A run may have billions of steps
 * (a line between far coordinates) of which a student answers a few, so
 * the array holds only those reached.  NULL if memory runs out.
 */
static StepAnswer *answer_slot(ExerciseMode *e, int64_t j)
{
	if (j < e->cap)
		return &e->answers[j];
	int64_t cap = e->cap ? e->cap : e->n < 64 ? e->n : 64;
	while (cap <= j)
		cap = cap > e->n / 2 ? e->n : 2 * cap;
	if ((uint64_t)cap > SIZE_MAX / sizeof *e->answers)
		return NULL;
	StepAnswer *grown = realloc(e->answers, (size_t)cap * sizeof *grown);
	if (!grown)
		return NULL;
	memset(grown + e->cap, 0, (size_t)(cap - e->cap) * sizeof *grown); /* ANSWER_OPEN */
	e->answers = grown;
	e->cap = cap;
	return &e->answers[j];
}

bool exmode_start(ExerciseMode *e, const char *run, const char *notes, int64_t n)
{
	exmode_stop(e);
	if (n <= 0)
		return false;
	e->n = n;
	if (!answer_slot(e, 0)) {
		exmode_stop(e);
		return false;
	}
	e->on = true;
	snprintf(e->run, sizeof e->run, "%s", run);
	snprintf(e->notes, sizeof e->notes, "%s", notes);
	return true;
}

void exmode_new_task(ExerciseMode *e, const char *notes)
{
	if (!e->on || !strcmp(e->notes, notes))
		return;
	snprintf(e->notes, sizeof e->notes, "%s", notes);
	/* No question asked: exmode_ask then starts the next one as a new question. */
	e->has_question = false;
	e->task[0] = 0; /* the statement was the other task's */
}

void exmode_stop(ExerciseMode *e)
{
	free(e->answers);
	*e = (ExerciseMode){0};
}

void exmode_give(ExerciseMode *e, int64_t j)
{
	StepAnswer *a = e->on && j >= 0 && j < e->n ? answer_slot(e, j) : NULL;
	if (a)
		a->mark = ANSWER_GIVEN;
}

/* The value typed, if a whole integer was. */
static bool typed_value(const ExerciseMode *e, int64_t *v)
{
	if (!e->typed[0])
		return false;
	char *end;
	errno = 0;
	long long x = strtoll(e->typed, &end, 10);
	if (*end || errno)
		return false;
	*v = x;
	return true;
}

/* The line of notes starting with rule, into buf (empty when there is none). */
static void rule_line(const char *notes, const char *rule, char *buf, size_t len)
{
	buf[0] = 0;
	size_t n = rule ? strlen(rule) : 0;
	for (const char *line = notes; n && line && *line;) {
		const char *end = strchr(line, '\n');
		size_t l = end ? (size_t)(end - line) : strlen(line);
		if (l >= n && !strncmp(line, rule, n)) {
			snprintf(buf, len, "%.*s", (int)l, line);
			return;
		}
		line = end ? end + 1 : NULL;
	}
}

/*
 * The pixel answered in the table's coordinates: a candidate's own, else
 * the first candidate's moved by as much, y flipped (the planes of the
 * labs that step have y up: question.h).
 */
static Point table_point(const StepQuestion *q, Point pixel)
{
	for (int i = 0; i < 2; i++)
		if (pixel.x == q->pixel[i].x && pixel.y == q->pixel[i].y)
			return q->table[i];
	return (Point){q->table[0].x + (pixel.x - q->pixel[0].x),
	               q->table[0].y - (pixel.y - q->pixel[0].y)};
}

/* "(24, 12), p_k = -4" or "(24, 12), y_k = 11.6": what step j does. */
static void step_text(const StepQuestion *q, char *buf, size_t len)
{
	Point p = q->table[q->right];
	if (q->has_value)
		snprintf(buf, len, "(%d, %d), %s = %lld", p.x, p.y, q->value_name, (long long)q->value);
	else if (q->has_real)
		snprintf(buf, len, "(%d, %d), %s = %s", p.x, p.y, q->value_name, q->real_text);
	else
		snprintf(buf, len, "(%d, %d)", p.x, p.y);
}

/*
 * Step j as the panel names it: as the run's table does (q->step, "k = 0"),
 * or, unnamed, counted from 1 ("step 1", of_n: "step 1 of 30").
 */
static void step_name(const ExerciseMode *e, int64_t j, const StepQuestion *q, bool of_n,
                      char *buf, size_t len)
{
	if (q->step[0])
		snprintf(buf, len, "%s", q->step);
	else if (of_n)
		snprintf(buf, len, "step %lld of %lld", (long long)j + 1, (long long)e->n);
	else
		snprintf(buf, len, "step %lld", (long long)j + 1);
}

void exmode_ask(ExerciseMode *e, int64_t j, const StepQuestion *q)
{
	if (e->has_question && e->question_step == j && question_same(&e->question, q))
		return;
	e->has_question = true;
	e->question_step = j;
	e->question = *q;
	e->cell = 0;
	e->hinted = e->step_hinted = e->step_wrong = false;
	e->hint[0] = 0;
	e->typing = false; /* half an answer to the old question is no answer to the new */
	e->typed[0] = 0;
	StepAnswer *a = j >= 0 && j < e->cap ? &e->answers[j] : NULL;
	if (a && a->mark == ANSWER_OPEN) /* texts typed to another question */
		*a = (StepAnswer){.mark = ANSWER_OPEN};
}

const QuestionCell *exmode_cell(const ExerciseMode *e, int64_t j, const StepQuestion *q)
{
	if (q->ncells <= 0)
		return NULL;
	bool asked = e->has_question && e->question_step == j && question_same(&e->question, q);
	return &q->cell[asked ? e->cell : 0];
}

/* The step's question is answered: the next is asked from its start. */
static void question_done(ExerciseMode *e)
{
	e->has_question = false;
	e->cell = 0;
	e->hinted = e->step_hinted = e->step_wrong = false;
	e->hint[0] = 0;
}

bool exmode_answer(ExerciseMode *e, int64_t j, const StepQuestion *q, Point pixel,
                   const char *notes)
{
	StepAnswer *a = e->on && j >= 0 && j < e->n ? answer_slot(e, j) : NULL;
	if (!a || a->mark != ANSWER_OPEN)
		return false;
	exmode_ask(e, j, q);
	a->chosen = table_point(q, pixel);
	int64_t v = 0;
	a->typed = q->has_value && typed_value(e, &v);
	a->value = v;
	/* The DDA's value is kept as typed ("11.6"): a pixel answer has no cells. */
	snprintf(a->text, sizeof a->text, "%s", q->has_real ? e->typed : "");
	bool is_right = pixel.x == q->pixel[q->right].x && pixel.y == q->pixel[q->right].y;
	bool is_other = q->tie && pixel.x == q->pixel[1 - q->right].x &&
	                pixel.y == q->pixel[1 - q->right].y;
	/* Typed text that is no number of the step (a lone -) is a wrong value. */
	bool value_ok = !e->typed[0] || (a->typed && v == q->value) ||
	                (q->has_real && exmode_text_matches(q->real_text, e->typed, false));
	bool right = (is_right || is_other) && value_ok;
	e->typed[0] = 0;
	e->typing = false;
	char step[96];
	step_text(q, step, sizeof step);
	if (!right && !e->hinted) {
		e->hinted = true;
		rule_line(notes, q->rule, e->hint, sizeof e->hint);
		snprintf(e->said, sizeof e->said, "Not (%d, %d)%s: try again with the hint.", a->chosen.x,
		         a->chosen.y, value_ok ? "" : " with that value");
		return false;
	}
	a->mark = !right ? ANSWER_WRONG : e->hinted ? ANSWER_RIGHT_HINT
	                 : is_other && !is_right ? ANSWER_RIGHT_TIE : ANSWER_RIGHT;
	e->asked++;
	e->right += right;
	e->after_hint += a->mark == ANSWER_RIGHT_HINT;
	static const char *const verdict[] = {
		[ANSWER_RIGHT] = "Right", [ANSWER_RIGHT_TIE] = "Right (a tie: either pixel)",
		[ANSWER_RIGHT_HINT] = "Right after the hint", [ANSWER_WRONG] = "Wrong",
	};
	char name[QUESTION_STEP_MAX + 32];
	step_name(e, j, q, false, name, sizeof name);
	snprintf(e->said, sizeof e->said, "%s: %s plots %s.", verdict[a->mark], name, step);
	question_done(e);
	return true;
}

/* The text with brackets, commas and semicolons as spaces: "(3, 4)" reads as "3 4". */
static void loosen(const char *text, char *buf, size_t len)
{
	snprintf(buf, len, "%s", text);
	for (char *p = buf; *p; p++)
		if (strchr("(),;[]", *p))
			*p = ' ';
}

bool exmode_text_matches(const char *expected, const char *typed, bool outcode)
{
	TraceCell key;
	char answer[EXERCISE_TYPED_MAX];
	if (outcode) {
		snprintf(key.text, sizeof key.text, "%s", expected);
		return exercise_outcode_matches(&key, typed);
	}
	loosen(expected, key.text, sizeof key.text);
	loosen(typed, answer, sizeof answer);
	return exercise_cell_matches(&key, answer);
}

/*
 * Whether typed is a de Casteljau level worked from the level before
 * (exercise_level_worked, the rule --answers marks by): the student's
 * answer to step j - 1 when it is one cell of one point more than typed
 * needs, else the key's level before (c->before), every text read with
 * its brackets and commas as blanks.
 */
static bool level_worked(const ExerciseMode *e, int64_t j, const QuestionCell *c,
                         const char *typed)
{
	PointF key[EXERCISE_LEVEL_MAX + 1], yours[EXERCISE_LEVEL_MAX + 1];
	char text[QUESTION_TEXT_MAX];
	loosen(c->before, text, sizeof text);
	int n = exercise_read_points(text, true, key, EXERCISE_LEVEL_MAX + 1);
	if (n < 2)
		return false;
	const PointF *before = key;
	const StepAnswer *a = j > 0 && j - 1 < e->cap ? &e->answers[j - 1] : NULL;
	if (a && a->cells == 1) {
		loosen(a->text, text, sizeof text);
		if (exercise_read_points(text, true, yours, n) == n)
			before = yours;
	}
	loosen(typed, text, sizeof text);
	return exercise_level_worked(before, (size_t)n, c->t, text, true, NULL);
}

/* Appends typed to the step's record of texts, " | " between; a record cut ends in "...". */
static void record_text(StepAnswer *a, const char *typed)
{
	size_t n = strlen(a->text), room = sizeof a->text - n;
	int need = snprintf(a->text + n, room, "%s%s", n ? " | " : "", typed[0] ? typed : "-");
	if (need < 0 || (size_t)need >= room)
		memcpy(a->text + sizeof a->text - sizeof "...", "...", sizeof "...");
}

bool exmode_answer_text(ExerciseMode *e, int64_t j, const StepQuestion *q, const char *notes)
{
	StepAnswer *a = e->on && j >= 0 && j < e->n ? answer_slot(e, j) : NULL;
	if (!a || a->mark != ANSWER_OPEN || q->ncells <= 0)
		return false;
	exmode_ask(e, j, q);
	const QuestionCell *c = &q->cell[e->cell];
	const char *expected = c->text;
	if (!e->typed[0]) { /* Return on nothing typed: no answer, no hint spent */
		snprintf(e->said, sizeof e->said, "No answer typed: type %s, then Return.", c->label);
		return false;
	}
	char typed[EXERCISE_TYPED_MAX];
	snprintf(typed, sizeof typed, "%s", e->typed);
	e->typed[0] = 0;
	bool right = typed[0] && (exmode_text_matches(expected, typed, c->outcode) ||
	                          (c->level && level_worked(e, j, c, typed)));
	if (!right && !e->hinted) {
		e->hinted = true;
		rule_line(notes, c->rule, e->hint, sizeof e->hint);
		/* A long answer is cut to what the panel's line can show. */
		snprintf(e->said, sizeof e->said, "Not %.200s: try again with the hint.", typed);
		return false;
	}
	record_text(a, typed);
	a->cells++;
	a->cells_right += right;
	e->asked++;
	e->right += right;
	e->after_hint += right && e->hinted;
	e->step_hinted |= e->hinted;
	e->step_wrong |= !right;
	snprintf(e->said, sizeof e->said, "%s: %s is %s.",
	         !right ? "Wrong" : e->hinted ? "Right after the hint" : "Right", c->label, expected);
	e->hinted = false;
	e->hint[0] = 0;
	if (++e->cell < q->ncells)
		return false;
	a->mark = e->step_wrong ? ANSWER_WRONG : e->step_hinted ? ANSWER_RIGHT_HINT : ANSWER_RIGHT;
	question_done(e);
	return true;
}

ExKey exmode_text_key(ExerciseMode *e, unsigned key, unsigned mods)
{
	if (mods & (MOD_CTRL | MOD_ALT))
		return EXKEY_NONE;
	size_t n = strlen(e->typed);
	if (key == KEY_RETURN || key == KEY_KP_ENTER)
		return EXKEY_SUBMIT;
	if (key == KEY_ESCAPE) {
		if (!n)
			return EXKEY_NONE;
		e->typed[0] = 0;
	} else if (key == KEY_BACKSPACE) {
		if (n)
			e->typed[n - 1] = 0;
	} else if (key >= ' ' && key <= '~' && n + 1 < sizeof e->typed) {
		e->typed[n] = (char)key;
		e->typed[n + 1] = 0;
	}
	return EXKEY_USED; /* every other key is taken and ignored */
}

bool exmode_key(ExerciseMode *e, const StepQuestion *q, unsigned key, unsigned mods)
{
	if (mods & (MOD_CTRL | MOD_ALT))
		return false;
	if (!e->typing) {
		if (!key || key != question_value_key(q))
			return false;
		e->typing = true;
		e->typed[0] = 0;
		return true;
	}
	size_t n = strlen(e->typed);
	if (key == KEY_RETURN || key == KEY_KP_ENTER) {
		e->typing = false;
	} else if (key == KEY_ESCAPE) {
		e->typing = false;
		e->typed[0] = 0;
	} else if (key == KEY_BACKSPACE) {
		if (n)
			e->typed[n - 1] = 0;
	} else if (((key >= '0' && key <= '9') || (key == '-' && n == 0) ||
	            (key == '.' && q->has_real && !strchr(e->typed, '.'))) &&
	           n + 1 < sizeof e->typed) {
		e->typed[n] = (char)key;
		e->typed[n + 1] = 0;
	}
	return true; /* while typing, every other key is taken and ignored */
}

void exmode_score(const ExerciseMode *e, char *buf, size_t len)
{
	snprintf(buf, len, "%d of %d right, %d after a hint", e->right, e->asked, e->after_hint);
}

/*
 * The exercise's key in every lab, as the shell's table binds it: its menu
 * row's (Alt+e), not the plain e, which some labs take (Transformations:
 * rotate clockwise).
 */
static void exercise_key_label(char *buf, size_t len)
{
	snprintf(buf, len, "Alt+e");
	for (size_t i = 0; i < shell_keys_len; i++)
		if (shell_keys[i].action == ACT_EXERCISE && shell_keys[i].label) {
			key_label(shell_keys[i].key, shell_keys[i].mods, buf, len);
			return;
		}
}

void exmode_prompt(const ExerciseMode *e, int64_t j, const StepQuestion *q, char *buf,
                   size_t len)
{
	char score[96], name[QUESTION_STEP_MAX + 32];
	exmode_score(e, score, sizeof score);
	if (q)
		step_name(e, j, q, true, name, sizeof name);
	size_t used;
	if (!q) {
		char key[32];
		exercise_key_label(key, sizeof key);
		used = (size_t)snprintf(buf, len, "Exercise done: %s.\n%s or Escape: leave the exercise",
		                        score, key);
	} else if (q->ncells > 0) {
		used = (size_t)snprintf(buf, len, "Exercise, %s: %s?\n> %s_   (Return: mark it)"
		                        " | %s", name, exmode_cell(e, j, q)->label, e->typed, score);
	} else {
		used = (size_t)snprintf(buf, len,
		                        "Exercise, %s: which pixel next?  1: %s (%d, %d)"
		                        "  2: %s (%d, %d)\n",
		                        name, q->name[0], q->table[0].x,
		                        q->table[0].y, q->name[1], q->table[1].x, q->table[1].y);
		if (used < len && e->typing)
			used += (size_t)snprintf(buf + used, len - used,
			                         "%s = %s_   (Return: keep it, then 1, 2 or a click)",
			                         q->value_name ? q->value_name : "value", e->typed);
		else if (used < len && e->typed[0])
			used += (size_t)snprintf(buf + used, len - used, "%s = %s; now 1, 2 or a click in the zoom",
			                         q->value_name ? q->value_name : "value", e->typed);
		else if (used < len && question_value_key(q))
			used += (size_t)snprintf(buf + used, len - used,
			                         "1, 2 or a click in the zoom; %c: type %s first",
			                         (char)question_value_key(q), q->value_name);
		else if (used < len)
			used += (size_t)snprintf(buf + used, len - used, "1, 2 or a click in the zoom");
		if (used < len)
			used += (size_t)snprintf(buf + used, len - used, " | %s", score);
	}
	if (used < len && e->said[0])
		used += (size_t)snprintf(buf + used, len - used, "\n%s", e->said);
	if (used < len && e->hint[0])
		snprintf(buf + used, len - used, "\nHint: %s", e->hint);
}

/* The answers column over a run's table. */
typedef struct {
	TraceOps ops; /* the base's columns and one more: they live with the state */
	Trace *base;
	const ExerciseMode *e;
	const char *headers[TRACE_MAX_COLS];
} Answered;

/*
 * The longest mark after a record of texts fits the room the column leaves
 * it (C99 has no _Static_assert: the array's size is -1 when it does not).
 */
typedef char exercise_mark_fits_after_its_record
	[QUESTION_CELLS_MAX < 10 && sizeof " wrong (9 of 9 right)" <= EXERCISE_MARK_MAX &&
	 sizeof " right after a hint" <= EXERCISE_MARK_MAX ? 1 : -1];

static bool answered_row(Trace *t, int64_t k, TraceCell *cells)
{
	Answered *w = t->state;
	size_t n = trace_cols(w->base);
	if (!trace_row(w->base, k, cells))
		return false;
	TraceCell *c = &cells[n];
	const ExerciseMode *e = w->e;
	if (!e->on || k >= e->cap)
		return true; /* past the answers held: open */
	const StepAnswer *a = &e->answers[k];
	static const char *const word[] = {
		[ANSWER_RIGHT] = "right", [ANSWER_RIGHT_TIE] = "right (tie)",
		[ANSWER_RIGHT_HINT] = "right after a hint", [ANSWER_WRONG] = "wrong",
	};
	if (a->mark == ANSWER_GIVEN)
		snprintf(c->text, sizeof c->text, "given");
	else if (a->mark == ANSWER_WRONG && a->cells)
		snprintf(c->text, sizeof c->text, "%s wrong (%d of %d right)", a->text, a->cells_right,
		         a->cells);
	else if (a->mark != ANSWER_OPEN && a->cells)
		snprintf(c->text, sizeof c->text, "%s %s", a->text, word[a->mark]);
	else if (a->mark != ANSWER_OPEN && a->typed)
		snprintf(c->text, sizeof c->text, "(%d, %d) %lld %s", a->chosen.x, a->chosen.y,
		         (long long)a->value, word[a->mark]);
	else if (a->mark != ANSWER_OPEN && a->text[0]) /* the DDA's value typed */
		snprintf(c->text, sizeof c->text, "(%d, %d) %s %s", a->chosen.x, a->chosen.y, a->text,
		         word[a->mark]);
	else if (a->mark != ANSWER_OPEN)
		snprintf(c->text, sizeof c->text, "(%d, %d) %s", a->chosen.x, a->chosen.y, word[a->mark]);
	return true;
}

static void answered_free(void *state)
{
	Answered *w = state;
	trace_free(w->base);
	free(w);
}

Trace *exmode_table(const ExerciseMode *e, Trace *base)
{
	size_t n = trace_cols(base);
	Answered *w = n < TRACE_MAX_COLS ? malloc(sizeof *w) : NULL;
	if (!w) {
		trace_free(base);
		return NULL;
	}
	w->base = base;
	w->e = e;
	for (size_t i = 0; i < n; i++)
		w->headers[i] = trace_header(base, i);
	w->headers[n] = "yours";
	w->ops = (TraceOps){n + 1, w->headers, answered_row, answered_free};
	Trace *t = trace_new(&w->ops, w, trace_rows(base)); /* frees w if it fails */
	if (!t)
		return NULL;
	snprintf(t->title, sizeof t->title, "%s", base->title);
	snprintf(t->notes, sizeof t->notes, "%s", base->notes);
	t->more = base->more;
	t->next = base->next; /* the tables after it stay after it */
	base->next = NULL;
	return t;
}
