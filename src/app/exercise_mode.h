#ifndef CGLAB_EXERCISE_MODE_H
#define CGLAB_EXERCISE_MODE_H

/*
 * The exercise mode of a lab that steps (predict, then reveal): before
 * each step of the current run is shown, the student answers its question
 * (question.h), cglab marks the answer and then shows the step.  This is
 * the marking and its record; stepping.c drives it from the keys and the
 * magnifier and reveals the steps.
 *
 * An answer is a pixel (a candidate's key, 1 or 2, or a click in the
 * magnifier) and, optionally typed before it, the step's decision
 * parameter (p_k, d_k) as an integer, or the DDA's unrounded minor
 * coordinate as a decimal (question.h).  It is right when the pixel is
 * the one the step plots (either at a tie) and a typed value is the
 * step's: an integer equal, a DDA value within the step's precision.  A wrong first answer gets one hint, the trace notes' line of
 * the step's rule, and the same step is asked again; a second wrong answer
 * is marked wrong and the step shown.  The score counts the steps asked:
 * "7 of 10 right, 2 after a hint" (the 7 include the 2).
 *
 * A step that asks typed cells (question.h: an outcode, a span, a
 * matrix) asks them in turn: each is typed and marked as a pixel is (one
 * hint, then the answer shown), and counts once in the score; the step is
 * shown after its last cell.  Its record is the texts typed and how many
 * were right: wrong when any was.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/trace.h"
#include "ui/question.h"

/*
 * A step's answer is one cell of the table's column "yours"
 * (TRACE_CELL_MAX bytes, NUL included): its record of texts, then its
 * mark, at most EXERCISE_MARK_MAX bytes (" wrong (8 of 8 right)", " right
 * after a hint").  EXERCISE_ANSWER_MAX, the record, is the rest, and a
 * typed answer may be as long (EXERCISE_TYPED_MAX below), so one cell's
 * answer reaches the column and its export whole.  Texts of several cells
 * longer together end the record in "...".  A key's cell longer than that
 * (a list of 40 vertices and more) is typed without its brackets and
 * commas, a third shorter: they are only separators.
 */
enum { EXERCISE_MARK_MAX = 32, EXERCISE_ANSWER_MAX = TRACE_CELL_MAX - EXERCISE_MARK_MAX };

typedef enum {
	ANSWER_OPEN,       /* not answered yet */
	ANSWER_GIVEN,      /* the step asks nothing (a start the task gives) */
	ANSWER_RIGHT,
	ANSWER_RIGHT_TIE,  /* right: the other pixel of a tie */
	ANSWER_RIGHT_HINT, /* right at the second try, after the hint */
	ANSWER_WRONG,
} AnswerMark;

typedef struct {
	AnswerMark mark;
	Point chosen;  /* the pixel answered last, in the table's coordinates */
	bool typed;    /* an integer value was typed with it ... */
	int64_t value; /* ... this one */
	int cells, cells_right;   /* typed cells: marked, right */
	char text[EXERCISE_ANSWER_MAX]; /* the texts typed, " | " between; a pixel's: the DDA value */
} StepAnswer;

/*
 * EXERCISE_TYPED_MAX bounds the text typed into the panel, for both of its
 * uses: a pixel question's value (p_k after p, the DDA's after v) and a typed cell's answer,
 * which may be nearly as long as a cell of the table (a Sutherland-Hodgman
 * output list, a scan line's spans): as long as the record of texts holds.
 */
enum { EXERCISE_TYPED_MAX = EXERCISE_ANSWER_MAX, EXERCISE_SAID_MAX = 256, EXERCISE_TASK_MAX = 1024 };

typedef struct {
	bool on;
	int64_t n;                    /* the run's steps */
	char run[TRACE_TITLE_MAX];    /* the run's title: another run starts again */
	char notes[TRACE_NOTES_MAX];  /* its notes: other notes, another task of the same steps */
	StepAnswer *answers;          /* the first cap of the n steps' (the others are open): */
	int64_t cap;                  /* grown as the steps are answered, not n at once */
	/*
	 * The question asked now and its step, as exmode_ask last saw them;
	 * the cell asked and the hints belong to it, and go with it: when the
	 * question changes, its step is asked again from the first cell.
	 */
	bool has_question;
	int64_t question_step;
	StepQuestion question;
	bool hinted;                  /* the question (typed: the cell) asked now has had its hint */
	int cell;                     /* a typed question: the cell asked now, < its ncells */
	bool step_hinted, step_wrong; /* a typed question: a cell of it had a hint, was wrong */
	bool typing;                  /* a pixel question's value is being typed (after p or v) */
	char typed[EXERCISE_TYPED_MAX]; /* the text typed so far, of the value or of the cell */
	int asked, right, after_hint; /* steps marked, right (after a hint included), after a hint */
	char said[EXERCISE_SAID_MAX]; /* the last verdict and the step shown */
	char hint[EXERCISE_SAID_MAX]; /* the hint of the step asked now, or "" */
	/*
	 * The statement of the task posed on this run (app_pose_exercise), or
	 * "": the panel shows it above the question.  It goes with the run: a
	 * new run or another task on the same steps (exmode_new_task) has none.
	 */
	char task[EXERCISE_TASK_MAX];
} ExerciseMode;

/*
 * exmode_start begins an exercise on a run of n steps titled run, with
 * the trace notes notes; false if out of memory.
 */
bool exmode_start(ExerciseMode *e, const char *run, const char *notes, int64_t n);

/*
 * exmode_new_task tells e that the run was changed into another task of
 * the same title and steps, whose trace notes are notes (the clip window
 * retyped under the same line): the steps answered stay answered and in
 * the score, and the question asked is asked afresh, from its first
 * cell, without its hint, even where the new task's step asks exactly
 * the same cells (a student expects a new task's question to start
 * fresh, not half answered for another window).  Notes equal to e's are
 * the same task: nothing changes.
 */
void exmode_new_task(ExerciseMode *e, const char *notes);
/* exmode_stop ends it (the record goes with it). */
void exmode_stop(ExerciseMode *e);

/* exmode_give records step j as one the task gives. */
void exmode_give(ExerciseMode *e, int64_t j);

/*
 * exmode_ask tells e that step j asks q now (its typed cells' texts filled
 * in from the run's tables).  The same step asking the same question
 * (question_same) goes on where it is; any other question starts at its
 * first cell, its hints, the text typed so far and the step's record of
 * texts dropped (cells marked before stay in the score: they were asked).  The stepper calls it
 * wherever it poses a question; the calls below make it too.
 */
void exmode_ask(ExerciseMode *e, int64_t j, const StepQuestion *q);

/* exmode_cell is the cell of q asked now (its first if q is not the question asked); NULL: q asks none. */
const QuestionCell *exmode_cell(const ExerciseMode *e, int64_t j, const StepQuestion *q);

/*
 * exmode_answer marks the answer pixel (canvas pixels) to step j's
 * question q, with the value typed so far if any; notes are the run's
 * trace notes, where the hint comes from.  true when the step is to be
 * shown now (right, or wrong after the hint).
 */
bool exmode_answer(ExerciseMode *e, int64_t j, const StepQuestion *q, Point pixel,
                   const char *notes);

/*
 * exmode_key edits the typed value of the pixel question q: its key
 * (question_value_key: p, or v for the DDA's value) starts it, digits and
 * a leading - go in (and one . for the DDA's value), BackSpace takes one
 * back, Return keeps it for the pixel answer, Escape drops it.  true when
 * it used the key.
 */
bool exmode_key(ExerciseMode *e, const StepQuestion *q, unsigned key, unsigned mods);

/*
 * exmode_answer_text marks the text typed so far as the answer to the cell
 * asked now (exmode_cell) of step j's typed question q, right when it is
 * the cell's text.  true when the step is to be shown now (its last cell
 * marked).
 */
bool exmode_answer_text(ExerciseMode *e, int64_t j, const StepQuestion *q, const char *notes);

/*
 * exmode_text_matches tells whether typed is right for expected (brackets
 * and commas aside), as exactly four bits where outcode is true.
 */
bool exmode_text_matches(const char *expected, const char *typed, bool outcode);

typedef enum { EXKEY_NONE, EXKEY_USED, EXKEY_SUBMIT } ExKey;

/*
 * exmode_text_key edits the text of a typed cell: printable characters go
 * in, BackSpace takes one back, Escape clears it; Return submits it
 * (EXKEY_SUBMIT).  EXKEY_NONE: the key is not the text's (Escape on an
 * empty text, a key with Ctrl or Alt).
 */
ExKey exmode_text_key(ExerciseMode *e, unsigned key, unsigned mods);

/* exmode_score writes "3 of 5 right, 1 after a hint". */
void exmode_score(const ExerciseMode *e, char *buf, size_t len);

/*
 * exmode_prompt writes the panel's lines for step j of n asking q (NULL:
 * the run is done), '\n' between them: the question, how to answer, the
 * last verdict, the hint.
 */
void exmode_prompt(const ExerciseMode *e, int64_t j, const StepQuestion *q, char *buf,
                   size_t len);

/*
 * exmode_table is base with one more column, "yours": each row's answer
 * and its mark ("(21, 11) wrong", "given").  It owns base and reads e's
 * record as it is when a row is asked; NULL when memory runs out (base is
 * freed).
 */
Trace *exmode_table(const ExerciseMode *e, Trace *base);

#endif
