#ifndef CGLAB_STEPPING_H
#define CGLAB_STEPPING_H

/*
 * The shell's step-through fittings, the same in every lab: one magnifier
 * (zoom.h), one stepper (stepper.h) and one trace-table panel
 * (tablepanel.h) over the lab's current run (LabSteps in lab.h).
 *
 * Keys (stepping_keys lists them for the help overlay), tried after the
 * lab's own accelerators, so no lab key changes meaning (z, T and Ctrl+E,
 * which toggle the fittings, are the shell's: shellkeys.c; T twice shows
 * the table over the whole canvas with the run's notes, a third time hides
 * it):
 *   Ctrl+Left and Ctrl+Right (or the wheel sideways over the table) scroll
 *   its columns,
 *   Right starts stepping at step 1 (and then takes the next step), Left
 *   the previous one, Shift+Home first, Shift+End last, space play or
 *   pause, Page Up / Page Down faster / slower, Escape stops stepping;
 *   while zoomed: the wheel and [ ] the factor, Shift+arrows and a
 *   middle-button drag pan, and a click centres it where it was.  Over
 *   the table, a click jumps to the step of that row (or says why not) and
 *   the wheel scrolls.  A run with further tables (the
 *   vertices after a composite transformation, the Bernstein basis) shows
 *   them below the table of its steps.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "labs/lab.h"
#include "app/exercise_mode.h"
#include "app/stepper.h"
#include "ui/tablepanel.h"
#include "ui/zoom.h"

typedef struct {
	Zoom zoom;
	Stepper stepper;
	TableView view;
	bool table;              /* the table panel is shown */
	bool full;               /* with table: over the whole canvas, with the run's notes */
	uint32_t *scratch;       /* the magnifier's copy of its region */
	size_t scratch_len;
	Canvas picture;          /* the lab's picture without text, for the magnifier */
	Trace *trace;            /* the current run's table, built when first shown */
	bool stale;              /* the run may have changed since trace was built */
	const char *headers[TRACE_MAX_COLS];
	TraceCell *cells;        /* one row of trace, cached for the table's cells */
	const Trace *shown;      /* the table being drawn: trace or one after it (next) */
	const Trace *cached_in;  /* the table of the row in cells */
	int64_t cached;          /* the row in cells, or -1 */
	char title[TRACE_TITLE_MAX];
	ExerciseMode exercise;   /* predict, then reveal (exercise_mode.h) */
	char said[96];           /* what the last press on a panel did or why nothing: the status line's */
} Stepping;

void stepping_init(Stepping *s);
void stepping_free(Stepping *s);

/* stepping_reset forgets the run (another lab was opened); zoom and table stay. */
void stepping_reset(Stepping *s);

/*
 * stepping_changed follows the lab's run after an event that may have
 * changed it: the stepper keeps its place, clamped to the new length, and
 * stops when the run is gone.
 */
void stepping_changed(Stepping *s, const Lab *lab, void *state);

/*
 * stepping_open_at shows the lab's run at step k with the magnifier (on
 * the step) and the table: the view `cglab --check --show` opens.
 */
void stepping_open_at(Stepping *s, const Lab *lab, void *state, int64_t k);

/* The actions behind the menu items and keys. */
void stepping_toggle_zoom(Stepping *s, int x, int y);
void stepping_toggle_table(Stepping *s);

/*
 * The exercise mode (exercise_mode.h) on the current run, for a lab whose
 * steps pose questions (LabSteps.question): stepping_toggle_exercise
 * starts it at the run's first step, with the magnifier on and an answers
 * column in the table, or ends it; NULL, or why it could not start.
 * While a step is asked, stepping_exercise_key takes its answer keys (1,
 * 2, p and the typed value, Escape to leave) before the shell and the lab
 * see them, and the stepper's keys, which would show the step unanswered;
 * a left click in the magnifier answers with that pixel.  A new run (the
 * student draws again) starts the exercise again on it.
 */
const char *stepping_toggle_exercise(Stepping *s, const Lab *lab, void *state);
/* stepping_start_exercise starts it, or starts it again, on the current run. */
const char *stepping_start_exercise(Stepping *s, const Lab *lab, void *state);
/*
 * stepping_exercise_task gives the exercise on the current run the posed
 * task's statement (ExerciseMode.task), which its panel shows above the
 * question, wrapped to the canvas, while the exercise stays on that run.
 */
void stepping_exercise_task(Stepping *s, const char *statement);
bool stepping_exercise_key(Stepping *s, const Lab *lab, void *state, unsigned key,
                           unsigned mods);

/*
 * stepping_key handles a key not claimed by the lab's accelerators; true
 * when it used it.
 */
bool stepping_key(Stepping *s, const Lab *lab, void *state, unsigned key, unsigned mods);

/*
 * stepping_pointer handles a press, release or motion over the fittings;
 * true if used.  A left click on the table shows its row's step, or says in
 * the status line why it cannot (no run, no row there); one on the
 * magnifier centres it on the picture's pixel under the click (it stops
 * following the steps) and says which.
 */
bool stepping_pointer(Stepping *s, const Lab *lab, void *state, const Event *ev, int width,
                      int height);

/* stepping_tick plays the stepper; true when the picture changed. */
bool stepping_tick(Stepping *s, unsigned ms);
bool stepping_animating(const Stepping *s);

/* stepping_draw draws the lab's picture (at the current step) and the fittings. */
void stepping_draw(Stepping *s, const Lab *lab, void *state, Canvas *c);

/*
 * stepping_status appends, in the exercise, " | exercise: 3 of 5 right, 1
 * after a hint", then " | step k of n", the zoom, and what the last click
 * on a panel did to the status text.
 */
void stepping_status(const Stepping *s, char *buf, size_t len);

/* stepping_keys writes the help overlay's lines for the keys above. */
void stepping_keys(const Lab *lab, char *buf, size_t len);

/*
 * stepping_trace is the current run's table (owned by s), building it if
 * needed, or NULL when the lab has no run.
 */
Trace *stepping_trace(Stepping *s, const Lab *lab, void *state);

#endif
