#ifndef CGLAB_RECORDER_H
#define CGLAB_RECORDER_H

/*
 * --record: the window's input as an event script (script.h) that
 * `cglab --render LAB --script FILE` replays to the same pixels.  Pure: each
 * event becomes zero or more text lines; the frontend writes them out.
 *
 * What is kept, and why that is enough for the same pixels:
 *  - presses, releases, keys, menu choices, resizes and animation ticks, in
 *    the order the shell received them;
 *  - every motion while a button is held (drags);
 *  - of the plain motions (no button held), only the last one before any
 *    other event, and the last one of the session: the labs keep only the
 *    pointer's latest position (rubber bands, the status line's coordinates,
 *    the home screen's highlight), so the motions in between change nothing
 *    that is drawn later.
 * Limits: the window's real time of day (the Animation lab's clock) is not
 * recorded, so the replay's clock shows scene time from 10:10:00; keys
 * without a keysym name in the script language are dropped (no lab reacts to
 * them); Shift is not recorded (keys carry their shifted symbol, and nothing
 * reacts to Shift alone); a menu entry whose label an earlier entry also has
 * (a lab's item named like a lab) is recorded by its key.
 */

#include <stdbool.h>
#include <stddef.h>

#include "app/app.h"

typedef struct {
	bool pending; /* a plain motion not yet written */
	int px, py;
	int buttons;  /* bit b-1 set while button b is held */
	bool asked;   /* app_quit_asked as the event being recorded came */
} Recorder;

/*
 * recorder_start writes the script's first lines for a session starting in
 * app: a comment saying how to replay it, the window's size, and the key
 * that opens the starting screen (Home, or the lab's F key), so that the
 * script replays the same whatever lab --render opens first.
 */
void recorder_start(Recorder *r, const App *app, char *out, size_t len);

/*
 * recorder_event writes the lines for ev, which the shell app is about to
 * receive (EV_MENU's index is resolved against app's current menu): first
 * the held-back motion if ev ends its wait, then ev's own line from
 * out[*own] on (a frontend that drops ev writes only out[0..*own)).  out
 * gets "" for a held-back or dropped event.
 */
void recorder_event(Recorder *r, const App *app, const Event *ev, char *out, size_t len,
                    size_t *own);

/*
 * recorder_drop_quit, once app has received the event recorder_event wrote
 * into out, cuts that event's own line (out[own] on) if it is the Quit that
 * quits (the replay in the window would close it) or a Quit that only
 * asked, the question not standing before it (it changed nothing but the
 * status line).  Every other event is kept, those that come while the
 * question stands too: ticks, motions and releases do not answer it, and
 * they change what is drawn (an animation goes on, a drag moves a point).
 */
void recorder_drop_quit(const Recorder *r, const App *app, char *out, size_t own);

/* recorder_finish writes what is held back (the last plain motion). */
void recorder_finish(Recorder *r, char *out, size_t len);

#endif
