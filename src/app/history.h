#ifndef CGLAB_HISTORY_H
#define CGLAB_HISTORY_H

/*
 * A lab's history, for Undo and Redo.
 *
 * A lab is a deterministic function of its input (that is what makes
 * headless replay exact), so its history is that input: every event, choice
 * and Clear fed to it since it was created, each with the progress the lab
 * reported after it (lab.h): completed an action, settled, or halfway.
 *
 * Undo takes back the last completed action: it creates the lab afresh and
 * replays the input up to the last settled point before that action began,
 * so a fill is undone to exactly the pixels before it, settings chosen
 * before the action stay, and half-done input after it goes too.  Redo
 * feeds the undone input again through the next completed action and what
 * passively followed it (motion, time).  A new press, key or choice forgets
 * what could be redone.
 *
 * The log is bounded.  An input fed again at once (the same key, choice or
 * tick, with the same result) is counted in the entry of the first.  A run
 * of ticks is one entry whatever their lengths (the window's alternate 16
 * and 17 ms, each with the time of day): its ms is their total and its
 * wall the last one, which a replay feeds as one tick, leaving the lab as
 * the run did (a lab's ticks add up exactly: lab.h).  The log holds at most
 * HISTORY_MAX_ENTRIES entries of at most 64 bytes (history.c checks the
 * size when it compiles), so 64 MiB.  Past h->max entries, or when memory
 * runs out, the history is lost and Undo says so.  (Dropping the oldest
 * entries instead would need the lab as it was after them, and a lab
 * cannot be copied: Undo rebuilds it from its creation.)
 */
#define HISTORY_MAX_ENTRIES ((size_t)1 << 20)

#include <stdint.h>

#include "labs/lab.h"

/*
 * INPUT_POSE poses an exercise task (lab.h: pose): the task of algorithm
 * choice (an ExerciseAlgo) and seed ev.id, drawn again by exercise_generate
 * when it is replayed (a task is a function of its seed).
 */
typedef enum { INPUT_EVENT, INPUT_CHOICE, INPUT_CLEAR, INPUT_POSE } InputKind;

/* An input, or in a log an entry: its fields in the order that packs them in 64 bytes. */
typedef struct {
	InputKind kind;
	uint32_t repeats;     /* in a log: the inputs it stands for, less one (see above) */
	Event ev;             /* INPUT_EVENT; INPUT_POSE: ev.id is the seed */
	int choice;           /* INPUT_CHOICE: the index in the lab's table; INPUT_POSE: the algorithm */
	LabProgress progress; /* as the lab reported it after this input */
} Input;

typedef struct {
	Input *log, *redo; /* redo: undone input, the next to redo first */
	size_t n, cap, nredo, redo_cap; /* entries */
	size_t inputs;     /* the inputs fed, each repeat counted, less those undone */
	size_t max;        /* entries the log may hold: HISTORY_MAX_ENTRIES, or fewer */
	int width, height; /* the lab's size when it was created */
	const char *lost;  /* why nothing can be undone (past max, out of memory), or NULL */
	char full[80];     /* lost's text when the log is full, which names max */
} History;

/*
 * history_start begins the history of a lab created at width x height,
 * holding at most max entries (0 or more than HISTORY_MAX_ENTRIES: that).
 */
void history_start(History *h, int width, int height, size_t max);
void history_free(History *h);

/* history_feed applies in to the lab and records it; true when the picture changed. */
bool history_feed(History *h, const Lab *lab, void *state, Input in);

/*
 * history_undo and history_redo replace *state with the lab as it was one
 * action earlier (or later).  They return NULL on success, or why nothing
 * happened ("nothing to undo", or no memory: the lab is left as it was).
 */
const char *history_undo(History *h, const Lab *lab, void **state);
const char *history_redo(History *h, const Lab *lab, void **state);

#endif
