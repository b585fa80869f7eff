#ifndef CGLAB_QUESTION_H
#define CGLAB_QUESTION_H

/*
 * One step's question in the exercise mode (app/exercise_mode.h), as a lab
 * that steps poses it (LabSteps.question in lab.h): which of two candidate
 * pixels the step plots, and, where the step decides by a parameter, its
 * value (Bresenham's p_k, the circles' p_k or d_k).
 *
 * The candidates come in a fixed order that does not give the answer away:
 * first the one that keeps the minor coordinate (a line's "x + 1, same y",
 * a circle's E), then the one that steps it too (the diagonal, SE).  A tie
 * (the ideal geometry exactly half way: Bresenham's p_k = 0, the exact
 * DDA's .5) accepts either.  The hint is a line of the run's trace notes,
 * the one that starts with rule: the step's rule as `cglab --trace` states
 * it.
 */

#include <stdbool.h>
#include <stdint.h>

#include "cglab/geom.h"

enum { QUESTION_NAME_MAX = 32 };

typedef struct StepQuestion {
	Point pixel[2];                      /* the candidates in canvas pixels */
	Point table[2];                      /* the same in the trace table's coordinates */
	char name[2][QUESTION_NAME_MAX];     /* what each is: "x + 1, same y", "E" */
	int right;                           /* the candidate the step plots: 0 or 1 */
	bool tie;                            /* either candidate is right */
	bool has_value;                      /* the step decides by a parameter ... */
	int64_t value;                       /* ... of this value, */
	const char *value_name;              /* called this ("p_k", "d_k") */
	const char *rule;                    /* the trace notes' line of the rule starts so */
} StepQuestion;

#endif
