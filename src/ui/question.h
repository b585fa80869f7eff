#ifndef CGLAB_QUESTION_H
#define CGLAB_QUESTION_H

/*
 * One step's question in the exercise mode (app/exercise_mode.h), as a lab
 * that steps poses it (LabSteps.question in lab.h): which of two candidate
 * pixels the step plots, and, where the step decides by a parameter, its
 * value (Bresenham's p_k, the circles' p_k or d_k), or the DDA's unrounded
 * minor coordinate, typed first after the key question_value_key names.
 *
 * The candidates come in a fixed order that does not give the answer away:
 * first the one that keeps the minor coordinate (a line's "x + 1, same y",
 * a circle's E), then the one that steps it too (the diagonal, SE).  A tie
 * (the ideal geometry exactly half way: Bresenham's p_k = 0, the exact
 * DDA's .5) accepts either.  The hint is a line of the run's trace notes,
 * the one that starts with rule: the step's rule as `cglab --trace` states
 * it.
 *
 * A step whose answer is no pixel (an outcode, a span, a matrix, a list of
 * vertices) asks typed cells instead (ncells > 0): each in turn, the text
 * the student types against the text of a cell of the run's tables, the
 * way the answer tables of `cglab --exercise --answers` are marked
 * (exercise_cell_matches: words as words, numbers within the step's
 * precision), brackets and commas aside.  A cell is named by its table
 * (0 the run's table, 1 the one after it ...), row and columns (the texts
 * of count columns from col, joined by ", "), or given as text (col < 0:
 * the lab words it, "clip" for Cohen-Sutherland's continue).
 *
 * A question asked is the same question while question_same says so: the
 * same cells with the same answers, or the same pixels and value.  While
 * it is, a typed step goes on from the cell it is at; any other is asked
 * from its first cell (exercise_mode.h).
 */

#include <stdbool.h>
#include <stdint.h>

#include "cglab/geom.h"

/* QUESTION_TEXT_MAX holds a trace cell's text (TRACE_CELL_MAX, cglab/trace.h). */
enum { QUESTION_NAME_MAX = 32, QUESTION_CELLS_MAX = 8, QUESTION_LABEL_MAX = 64,
       QUESTION_TEXT_MAX = 512, QUESTION_REAL_MAX = 48, QUESTION_STEP_MAX = 48 };

/* The part of a cell's text that is asked. */
typedef enum {
	QUESTION_WHOLE,
	QUESTION_FIRST_WORD,   /* "left" of "left x = 10" */
	QUESTION_AFTER_EQUALS, /* "(10, 12.5)" of "p0 = (10, 12.5)" */
} QuestionPart;

typedef struct {
	char label[QUESTION_LABEL_MAX]; /* what to type: "code0, the outcode of p0 (TBRL)" */
	int table;                      /* the cell: table (0 the run's), */
	int64_t row;                    /* its row, */
	int col, count;                 /* columns col .. col + count - 1; col < 0: text */
	QuestionPart part;              /* col >= 0: the part of their text asked */
	char text[QUESTION_TEXT_MAX];   /* the answer: col < 0, the lab's; else the stepper
	                                   reads it from the cell when it asks (stepping.c) */
	const char *rule;               /* the trace notes' line of its rule starts so */
	bool outcode;                   /* right only as the key's four bits (exercise_outcode_matches) */
	/*
	 * A canvas pixel, its two columns x and y in canvas coordinates: a
	 * click in the magnifier answers it too, as "x, y" typed.
	 */
	bool point;
	/*
	 * A list of canvas points (a de Casteljau level): a click in the
	 * magnifier, or on the canvas outside it, adds the pixel under it to
	 * the text typed as "(x, y)", ", " after any text before; Return marks
	 * the list.  A pixel is whole: a point between pixels is typed.
	 */
	bool points;
	/*
	 * A de Casteljau level after the control polygon, at t: also right as
	 * the level worked from the level before (exercise_level_worked), the
	 * student's answer to the step before, or where that is no such level
	 * the key's, before: the text of the cell a row up, as text is read.
	 */
	bool level;
	double t;
	char before[QUESTION_TEXT_MAX];
} QuestionCell;

typedef struct StepQuestion {
	/*
	 * The step as the run's table names it, its first column's header and
	 * cell ("k = 0", Cohen-Sutherland's "iter = 1"), which the stepper
	 * reads when it asks; "" unnamed (the panel then counts it from 1).
	 */
	char step[QUESTION_STEP_MAX];
	Point pixel[2];                      /* the candidates in canvas pixels */
	Point table[2];                      /* the same in the trace table's coordinates */
	char name[2][QUESTION_NAME_MAX];     /* what each is: "x + 1, same y", "E" */
	int right;                           /* the candidate the step plots: 0 or 1 */
	bool tie;                            /* either candidate is right */
	bool has_value;                      /* the step decides by a parameter ... */
	int64_t value;                       /* ... of this value, */
	const char *value_name;              /* called this ("p_k", "d_k"; the DDA's "y_k") */
	/*
	 * Or the DDA's step: the minor coordinate it rounds, unrounded (has_real),
	 * the text of column real_col of the step's row of the run's table, which
	 * the stepper reads into real_text when it asks (the exact DDA's value
	 * exact to 12 places, the accumulating DDA's sum as it holds it).  A value
	 * typed is right within the step's precision, as --answers marks the
	 * column (exercise_cell_matches: a whole number exactly, else within
	 * EXERCISE_TOLERANCE).
	 */
	bool has_real;
	int real_col;
	char real_text[QUESTION_REAL_MAX];
	const char *rule;                    /* the trace notes' line of the rule starts so */
	int ncells;                          /* > 0: typed cells are asked, not a pixel */
	QuestionCell cell[QUESTION_CELLS_MAX];
} StepQuestion;

/* question_cell adds a typed cell to q (no more past QUESTION_CELLS_MAX); its label from fmt. */
QuestionCell *question_cell(StepQuestion *q, int table, int64_t row, int col, int count,
                            const char *rule, const char *fmt, ...)
	__attribute__((format(printf, 7, 8)));

/*
 * question_value_key is the key that starts typing q's value first: p for
 * a decision parameter (has_value), v for the DDA's minor value (has_real,
 * a key the lines lab leaves free), 0 when q has neither.
 */
unsigned question_value_key(const StepQuestion *q);

/* question_same tells whether a and b ask the same: every field a question's answer depends on. */
bool question_same(const StepQuestion *a, const StepQuestion *b);

#endif
