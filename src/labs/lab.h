#ifndef CGLAB_LAB_H
#define CGLAB_LAB_H

/*
 * The contract between the application shell and one experiment.
 *
 * A lab is a table of callbacks over an opaque state.  It sees abstract
 * events only, in the coordinates of its own canvas (the window minus the
 * status line; origin top-left, y down), and draws its whole picture on
 * request.  It never sees X, never prints and never exits, so the window and
 * the headless renderer drive it identically.
 *
 * Alike by design: every lab writes its callbacks on its own state, so their
 * openings repeat from lab to lab (create's calloc and view size, destroy's
 * frees, on_key handing keys to an active prompt, captures_keys, refusal,
 * progress, steps_draw, the menu table) with the lab's type and fields in
 * them.  A shared helper would save a line or two each and hide which of
 * the lab's fields a callback reads; duplicate finders report the repeat.
 */

#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "cglab/trace.h"
#include "ui/choice.h"
#include "ui/keys.h"

typedef enum {
	EV_PRESS,   /* button pressed at (x, y) */
	EV_RELEASE, /* button released at (x, y) */
	EV_MOTION,  /* pointer moved to (x, y); button: the lowest one held, or 0 */
	EV_KEY,     /* key (keys.h) with mods, not claimed by the menu or shell */
	EV_MENU,    /* the shell only: id is the index of the chosen entry of app_menu() */
	EV_RESIZE,  /* the canvas is now width x height */
	EV_TICK,    /* ms milliseconds of animation time passed; wall: see below */
} EventType;

typedef struct {
	EventType type;
	int x, y;
	int button; /* 1 left, 2 middle, 3 right, 4/5 wheel */
	unsigned key, mods;
	int id; /* EV_MENU */
	int width, height;
	unsigned ms;
	/* EV_TICK: the local time of day in seconds when a real clock is known
	 * (the window), or -1 (headless: scenes then use their own time). */
	double wall;
} Event;

/* Where an input left the user's work, for Undo (Lab.progress, app/history.h). */
typedef enum {
	LAB_HALFWAY,   /* something is half done: a line's first point, a prompt, a drag */
	LAB_SETTLED,   /* nothing is half done */
	LAB_COMPLETED, /* the input completed an action that Undo takes back */
} LabProgress;

struct ZoomView;     /* zoom.h */
struct StudentRun;   /* runview.h */
struct StepQuestion; /* question.h */
struct ExerciseTask; /* cglab/exercise.h */

/*
 * A lab's stepping interface (optional): the shell's stepper, magnifier and
 * trace table (stepper.h, zoom.h, tablepanel.h) work on the lab's current
 * run, the run of one algorithm the lab can show step by step (the last
 * line drawn, the last circle).  With k of its n steps done, the step just
 * taken is step k - 1, the trace table's row k - 1.
 */
typedef struct {
	/* count is n, the steps of the current run; 0 when there is no run. */
	int64_t (*count)(const void *self);
	/* draw draws the lab's picture with k steps of the run done, 0 <= k <= n. */
	void (*draw)(void *self, Canvas *c, int64_t k);
	/* trace is the run's table (the caller frees it), or NULL (no run, no memory). */
	Trace *(*trace)(const void *self);
	/* focus is the canvas pixel of step k - 1 (the run's start at k = 0). */
	Point (*focus)(const void *self, int64_t k);
	/*
	 * overlay draws over the magnifier v on c the run's ideal geometry and,
	 * for 0 <= k <= n, the marks of step k - 1 (the candidates considered,
	 * the chosen one, the midpoint tested); k = -1: the ideal geometry only.
	 */
	void (*overlay)(const void *self, const struct ZoomView *v, Canvas *c, int64_t k);
	/* what is one line for the help overlay: what one step is in this lab. */
	const char *what;
	/*
	 * question (may be NULL: the lab has no exercise) poses step j of the
	 * run, 0 <= j < n, before it is shown (question.h, the exercise mode of
	 * app/exercise_mode.h); false when step j asks nothing (the DDA's step
	 * 0 plots the start, which the task gives).
	 */
	bool (*question)(const void *self, int64_t j, struct StepQuestion *q);
	/*
	 * no_run (may be NULL) is what the exercise (Alt+e) says while there is
	 * no run, when "draw first" would not help: Primitives steps in its
	 * pipeline view only.
	 */
	const char *no_run;
} LabSteps;

/*
 * LAB_STEPS fills in a LabSteps from a lab file's statics steps_count,
 * steps_draw, steps_trace, steps_focus and steps_overlay, with what; a lab
 * gives it in place: .steps = &(const LabSteps){LAB_STEPS("...")}.
 */
#define LAB_STEPS(what_text)                                                        \
	.count = steps_count, .draw = steps_draw, .trace = steps_trace,                   \
	.focus = steps_focus, .overlay = steps_overlay, .what = (what_text)

typedef struct Lab {
	int number;          /* the experiment's number in the course, 1..8 */
	const char *name;    /* for --lab and --render: "primitives" */
	const char *title;   /* "Primitives" */
	const char *summary; /* one line for the home screen */
	/*
	 * The lab's choices (choice.h): its menu items, their keys and check
	 * marks in one table.  The shell applies a choice to the lab's state;
	 * the lab never sees a menu event.
	 */
	const Choice *menu;
	size_t menu_len;

	/* create returns NULL only when out of memory. */
	void *(*create)(int width, int height);
	void (*destroy)(void *self);
	/*
	 * The input handlers, in the lab canvas's pixels; each returns true when
	 * the picture changed, and any may be NULL (the lab ignores that input).
	 * Only the left button reaches press and release (the right one is the
	 * menu's).  clear is Clear: forget the user's work, show the demo.
	 */
	bool (*press)(void *self, int x, int y);
	bool (*release)(void *self, int x, int y);
	bool (*motion)(void *self, int x, int y);
	bool (*key)(void *self, unsigned key, unsigned mods);
	/*
	 * tick: ms milliseconds of animation time passed.  Ticks add up
	 * exactly: a tick of a ms then one of b ms (wall b's) leave the lab
	 * as one tick of a + b ms (with that wall) does, to the bit, so that
	 * Undo's history keeps a run of ticks as one (app/history.h).  Keep
	 * time in whole numbers (ms, ms times a power-of-two speed), not in
	 * sums of fractions of a second.
	 */
	bool (*tick)(void *self, unsigned ms, double wall);
	bool (*resize)(void *self, int width, int height);
	bool (*clear)(void *self);
	/* animating (may be NULL) tells whether ticks are wanted now. */
	bool (*animating)(const void *self);
	void (*draw)(void *self, Canvas *c);
	/* status writes the lab's part of the status line. */
	void (*status)(const void *self, char *buf, size_t len);
	/*
	 * captures_keys (may be NULL) tells whether the lab wants every key now,
	 * before the shell and the menu accelerators see it (a text prompt).
	 */
	bool (*captures_keys)(const void *self);
	/* help (may be NULL) is extra text for the help overlay. */
	const char *help;
	/*
	 * failure (may be NULL) names work the lab could not finish for lack of
	 * memory since it was created (a fill that stopped part way), or NULL.
	 */
	const char *(*failure)(const void *self);
	/*
	 * refusal (may be NULL) says why the last press was refused: a click
	 * that would add a vertex or an item past a limit the lab keeps on
	 * purpose, or for which memory ran out.  NULL when it was carried out.
	 * The shell shows it in the status line; a script stops there with an
	 * error naming its line.
	 */
	const char *(*refusal)(const void *self);
	/*
	 * progress (may be NULL: the lab has no Undo) tells where the last input
	 * left the user's work: it completed an action Undo takes back (a line
	 * drawn, a vertex added, a fill, a transformation step; the lab forgets
	 * it was told), or nothing is half done, or something is (a line's first
	 * point, an open prompt, a drag).
	 */
	LabProgress (*progress)(void *self);
	/* steps (may be NULL): the lab can be stepped (LabSteps above). */
	const LabSteps *steps;
	/*
	 * show_run (may be NULL) shows a student's run of the lab's algorithm
	 * against the reference (runview.h, cglab --check --show) as the lab's
	 * stepping run, until Clear; false if out of memory.
	 */
	bool (*show_run)(void *self, const struct StudentRun *run);
	/*
	 * shown (may be NULL; with show_run) is the run the lab shows now, or
	 * NULL, and sets *pointer to the pointer's canvas pixel.  While a run
	 * is shown the shell draws and steps runview_lab (runview.h) on it in
	 * the lab's place and writes its status line; the lab still takes the
	 * input (its Clear ends the run).
	 */
	const struct StudentRun *(*shown)(const void *self, Point *pointer);
	/*
	 * poses (with pose) is the set of the exercise tasks the lab poses, a
	 * bit 1u << a for each ExerciseAlgo a (cglab/exercise.h); 0 for none.
	 */
	unsigned poses;
	/*
	 * pose (may be NULL) sets the lab up on task t, one of poses' (cglab
	 * --exercise ALGO --seed N in the window; a script's exercise line):
	 * the user's work is cleared as by Clear, the lab's choices the task
	 * needs are made as its menu makes them (the line algorithm, the
	 * connectivity), and the task's input is drawn as the user would give
	 * it (the line, the window and segment, the control points), so that
	 * the lab's current run is the task's: its trace (LabSteps.trace) has
	 * the rows of exercise_key(t) with the same cells, but where the lab's
	 * own table words a cell otherwise, which the lab's pose comment says.
	 * The task's numbers are the lab's own coordinates (pixels, y down,
	 * or the lab's plane where it has one) and must be shown where the
	 * magnifier can follow the run.  false only when memory ran out (the
	 * lab is then as Clear leaves it).
	 */
	bool (*pose)(void *self, const struct ExerciseTask *t);
} Lab;

/*
 * LAB_CALLBACKS fills in a Lab's table of choices, its help notes and the
 * callbacks every lab has, from a lab file's statics of those names.
 */
#define LAB_CALLBACKS(menu, help)                                                   \
	.menu = (menu), .menu_len = sizeof (menu) / sizeof (menu)[0], .help = (help),     \
	.create = create, .destroy = destroy, .draw = draw, .status = status, .clear = clear

/*
 * LabView is the first member of the state of a lab that works in canvas
 * pixels: the canvas size and the pointer.  lab_view_motion and
 * lab_view_resize, given such a state, follow them: they serve as the lab's
 * motion and resize handlers.
 */
typedef struct {
	int width, height;
	Point pointer;
} LabView;

bool lab_view_motion(void *self, int x, int y);
bool lab_view_resize(void *self, int width, int height);

/* lab_progress is a lab's progress() from its done flag (cleared) and whether it is idle. */
static inline LabProgress lab_progress(bool *done, bool idle)
{
	bool was = *done;
	*done = false;
	return was ? LAB_COMPLETED : idle ? LAB_SETTLED : LAB_HALFWAY;
}

/* lab_event hands ev to lab's handler for it; true when the picture changed. */
bool lab_event(const Lab *lab, void *self, const Event *ev);

/* The labs that exist, in course order. */
extern const Lab lab_primitives;
extern const Lab lab_lines;
extern const Lab lab_circles;
extern const Lab lab_fill;
extern const Lab lab_clipping;
extern const Lab lab_transform;
extern const Lab lab_curves;
extern const Lab lab_anim;

size_t lab_count(void);
const Lab *lab_at(size_t i);
/* lab_find matches a name ("primitives") or a course number ("1"). */
const Lab *lab_find(const char *name);
/* lab_posing is the lab that poses tasks of algorithm algo (an ExerciseAlgo), or NULL. */
const Lab *lab_posing(int algo);

#endif
