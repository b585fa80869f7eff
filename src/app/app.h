#ifndef CGLAB_APP_H
#define CGLAB_APP_H

/*
 * The application shell, shared by the X window and the headless renderer:
 * the home screen, the current lab, the status line, the help overlay and
 * the menu's contents (the lab's own items, then switch lab, clear, help and
 * quit).  Pure C; it draws its whole picture into a canvas on request.
 *
 * Shell keys: h or F1 help, Home the home screen, F2..F9 labs 1..8, Delete
 * clear, BackSpace or Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo (history.h),
 * Ctrl+S save the picture (Ctrl+Shift+S with the trace table shown), Ctrl+P
 * print the journal page, Ctrl+T the print theme, Ctrl+Q quit (and q on the
 * home screen; with unsaved work only a second Quit in a row quits); on the home
 * screen, 1..8 or a click open a lab.  Any other key that is a lab menu
 * item's accelerator chooses that item; the rest go to the lab.
 */

#include <stdint.h>
#include <time.h>

#include "cglab/canvas.h"
#include "labs/lab.h"
#include "app/menu.h"
#include "app/recolour.h"

typedef struct App App;

/* app_new starts on the home screen at width x height; NULL if out of memory. */
App *app_new(int width, int height);
void app_free(App *a);

/*
 * The frontend's clock for Ctrl+S: writes the local time now and returns
 * true.  Without one (the default) saving only says it cannot.
 */
typedef bool (*AppClock)(void *ctx, struct tm *now);
void app_set_clock(App *a, AppClock now, void *ctx);

/* app_set_recolour sets the colour map every drawn frame goes through (-fg, -bg). */
void app_set_recolour(App *a, const Recolour *r);

/*
 * app_set_light chooses the print theme (lighttheme.h) or the dark default;
 * the menu's Light theme item toggles it for the rest of the session.
 */
void app_set_light(App *a, bool light);
bool app_light(const App *a);

/*
 * app_set_scale tells the shell the interface scale its picture is shown at
 * (uiscale.h; 1 by default): the picture Ctrl+S saves is the one shown.
 */
void app_set_scale(App *a, int scale);

/*
 * app_set_max_rows bounds the trace tables Ctrl+E and Ctrl+Shift+S write
 * (trace_export.h; TRACE_DEFAULT_MAX_ROWS by default).
 */
void app_set_max_rows(App *a, int64_t max_rows);

/*
 * The frontend's channel for what must not be missed: a file written but
 * cut short at the row limit.  Report gets one line (no "cglab: " and no
 * newline), besides the status line; without one, only the status line.
 */
typedef void (*AppReport)(void *ctx, const char *line);
void app_set_report(App *a, AppReport report, void *ctx);
/* app_report_stderr, the frontends' report: "cglab: LINE" on stderr. */
void app_report_stderr(void *ctx, const char *line);

/*
 * app_open switches to lab (NULL: the home screen); false if out of memory.
 * A lab opened before comes back as it was left: each keeps its state for
 * the life of the App.
 */
bool app_open(App *a, const Lab *lab);
const Lab *app_lab(const App *a);

/*
 * app_show_run opens the lab of a student's run (runview.h) and shows it
 * stepped to its first wrong step, zoomed, with the table; false when that
 * lab cannot show runs or memory ran out.
 */
struct StudentRun;
bool app_show_run(App *a, const struct StudentRun *run);

/*
 * app_pose_exercise opens the lab that poses tasks of algorithm algo (an
 * ExerciseAlgo: lab.h's pose) and poses there the task of seed, through the
 * lab's history (Undo takes it back), then starts the exercise on its run
 * as Alt+e does, the task's statement in the status line and, while the
 * exercise runs on the task, in its panel (cglab --exercise
 * ALGO --seed N in the window; a script's exercise line).  false with the
 * reason in err: no lab poses algo's tasks, or memory ran out.
 */
bool app_pose_exercise(App *a, int algo, int seed, char *err, size_t errlen);

/*
 * app_event feeds one event.  Pointer coordinates are window coordinates.
 * EV_MENU events carry the index of an entry of app_menu, not a lab id.
 */
void app_event(App *a, const Event *ev);

/* The menu for the current screen; entries stay valid until the next event. */
const MenuEntry *app_menu(const App *a, size_t *n);
/* app_menu_find returns the index of the entry labelled label, or -1. */
int app_menu_find(const App *a, const char *label);

/*
 * app_menu_key gives the key that chooses entry index (as a key event would);
 * false for a separator or an index out of range.
 */
bool app_menu_key(const App *a, int index, unsigned *key, unsigned *mods);

/* app_size is the window size the shell draws. */
void app_size(const App *a, int *width, int *height);

bool app_animating(const App *a);
/*
 * app_close is the window manager's close (WM_DELETE_WINDOW): a Quit, by
 * the same rule as Ctrl+Q -- at once without unsaved work, else it asks in
 * the status line, and a second close (or any Quit) as the next input
 * quits.  It is no input event and changes nothing but the status line
 * (over the help overlay the help stays, the question below it, and only a
 * second close quits: a key there closes the help as it always does), so
 * a recording leaves it out and still replays to the same picture.
 */
void app_close(App *a);
bool app_quit_requested(const App *a);
/*
 * app_quit_asked tells whether the question of a Quit that only asked
 * (unsaved work) stands: no key, press or menu choice has answered it yet
 * (ticks, motions and releases do not).  The Quit that asked changed
 * nothing but the status line, and a recording leaves it out as it leaves
 * out the Quit that quits (recorder_drop_quit), but not what comes after.
 */
bool app_quit_asked(const App *a);
/*
 * app_take_refusal says why the lab refused a press since the last call (a
 * vertex past a limit, or no memory for it), or returns NULL.
 */
const char *app_take_refusal(App *a);
/* app_take_dirty tells whether the picture changed since the last call. */
bool app_take_dirty(App *a);
/*
 * app_notice shows text in the status line instead of the status until the
 * next event other than pointer motion or time passing (a frontend's
 * message, such as a resize it could not allocate).
 */
void app_notice(App *a, const char *text);
/* app_status writes the status line's text (without the right-hand hint). */
void app_status(const App *a, char *buf, size_t len);

/*
 * app_failure names the first work since app_new that stopped part way for
 * lack of memory (a lab's fill, a lab that could not be opened), or NULL.
 * The headless renderer exits 1 on it (the window's status line shows the
 * lab's own message).
 */
const char *app_failure(const App *a);

/*
 * app_text_boxes gives where the last app_draw put the home screen's or the
 * help overlay's text (one rectangle a piece, textboxes.h): for tests that
 * no text is cut off or overlaps.  The labs' own text is not among them.
 */
size_t app_text_boxes(const App *a, const Rect **boxes);

/* app_title is the window title for the current screen. */
const char *app_title(const App *a);

/* app_draw draws the whole window (a->width x a->height) into c. */
void app_draw(App *a, Canvas *c);

/*
 * app_journal lays out the journal page of the current lab's run
 * (journal.h): the picture in the print theme, the run's tables (at most
 * JOURNAL_MAX_ROWS rows a table, and no more than the max_rows set), and
 * as its inputs the given text (a script), or with NULL the lab's input
 * this session.  NULL with a one-line reason in err (no lab open, no
 * memory).  page_free the result.
 */
struct Page;

/* app_trace is the current run's trace table (the app's: do not free it), or NULL. */
Trace *app_trace(App *a);

struct Page *app_journal(App *a, const char *inputs, char *err, size_t errlen);

/*
 * app_draw_picture draws what Ctrl+S saves and --render writes: the window
 * without the help overlay.
 */
void app_draw_picture(App *a, Canvas *c);

#endif
