#ifndef CGLAB_XWIN_H
#define CGLAB_XWIN_H

/*
 * The graphics library's window: one X window showing the canvas, run by a
 * thread of its own so that the picture is repainted (Expose), presented
 * (at most every 16 ms after a change) and closed (WM_DELETE_WINDOW ends
 * the program with status 0) even while the program blocks in scanf or
 * computes.  Only that thread talks to the X server between xwin_open and
 * xwin_close.  Keys and mouse clicks queue up for getch and the mouse calls.
 */

#include <stdbool.h>
#include <stddef.h>

struct _XDisplay; /* Xlib's Display, for the test hook below */

/* xwin_open maps a width x height window and starts the thread; false with err on failure. */
bool xwin_open(int width, int height, const char *title, int left, int top, char *err,
               size_t errlen);

/*
 * For tests/graphics_win.c only: when not NULL, the window's thread calls
 * it in every present right after the present has read the canvas, with
 * complete true when the program waits for that present.  A drawing call
 * made there is one that raced the read; gfx.h, Threads, says why it is
 * shown all the same.
 */
extern void (*xwin_after_read_hook)(bool complete);

/*
 * For tests/graphics_win.c only: when not NULL, the window's thread calls
 * it each time it has drained the connection's events and is about to
 * sleep, with its connection (Xlib's Display), its window and the sleep's
 * timeout in ms (-1: until an event or a wake-up).  An event the hook makes
 * arrive there is one that came between the drain and the sleep.
 */
extern void (*xwin_before_sleep_hook)(struct _XDisplay *dpy, unsigned long win, int timeout);

/* xwin_changed tells the thread the canvas changed (call after gfx_end's unlock). */
void xwin_changed(void);

/* xwin_flush presents any change now and returns once it has been sent. */
void xwin_flush(void);

/*
 * xwin_key takes the next code from the key queue (special keys are two
 * codes: 0, then the KEY_ number); with wait it blocks for one, without it
 * returns -1 when the queue is empty.
 */
int xwin_key(bool wait);

/* xwin_key_ready tells whether a key is queued. */
bool xwin_key_ready(void);

/*
 * xwin_vkey tells whether the key of Windows virtual-key code vk is held
 * down, and in pressed whether it was pressed since the last call for it.
 */
bool xwin_vkey(int vk, bool *pressed);

/* xwin_mouse looks at (take: removes) the oldest click of kind; false if none. */
bool xwin_mouse(int kind, bool take, int *x, int *y);
void xwin_mouse_clear(int kind);

/* xwin_pointer is the pointer's last position in the window. */
void xwin_pointer(int *x, int *y);

/*
 * xwin_close presents the last picture, stops the thread and closes the
 * window.  Called on the window's own thread (the program is exiting
 * because the window was closed) it does nothing and returns false, and
 * the caller must leave the canvas alone: the program's thread may still
 * be drawing.
 */
bool xwin_close(void);

#endif
