#ifndef CGLAB_VCLOCK_H
#define CGLAB_VCLOCK_H

/*
 * The headless run (CGLAB_GRAPHICS_OUTPUT): a virtual clock, a virtual
 * user at the keyboard, and the frames the program showed.
 *
 * Clock: it starts at 0 when the device opens.  delay(ms) advances it by
 * ms without sleeping, kbhit by 1 ms (a poll costs a little time, so that
 * a loop that only polls ends too), getch to the time of the key it waits
 * for.
 *
 * User: the keys of CGLAB_GRAPHICS_KEYS are typed at once; then Escape is
 * pressed at S seconds, S = CGLAB_GRAPHICS_SECONDS (default 5): kbhit is
 * false before S (while no scripted key waits) and true from S until a
 * getch takes the Escape; a getch before S waits until S.  The program is
 * stopped (its picture written, exit status 0, a line on stderr) when the
 * clock reaches 2 S: by a delay or kbhit that gets there, or by a getch
 * once the Escape has been taken (the next key would come only then).
 *
 * Frames: every delay, getch and kbhit shows the picture, as the window
 * would, except in restorecrtmode's text mode (the screen shows text
 * then: delay only advances the clock) and a blank picture (every pixel
 * colour 0) once a frame was shown,
 * so that `draw; delay; cleardevice; while (!kbhit())` keeps its drawn
 * frames (as CGLAB_GRAPHICS_FRAMES does).  The picture written at the end is the current one, unless it is
 * blank (every pixel colour 0: the program had just cleared it) and a frame
 * was shown: then the last frame shown.  SIGTERM, SIGINT and SIGHUP (while
 * the program keeps their default action) write the last frame shown and
 * end the program with status 128 + the signal.  CGLAB_GRAPHICS_FRAMES=DIR
 * writes every shown frame that differs from the one before as
 * DIR/frame-NNNNNN.png, numbered from 1.  The end (closegraph or exit)
 * shows the picture once more before it is written, as the window
 * presents it.  A PNG output of two or more shown frames is an animated
 * PNG of them (vclock.c), its still image the picture written.
 */

#include <stdbool.h>

/* vclock_start begins a headless run as the device opens; false (and a message) on failure. */
bool vclock_start(void);

/* Time and keys, as described above. */
void vclock_delay(unsigned milliseconds);
int vclock_getch(void);
bool vclock_kbhit(void);

/* vclock_show shows the picture now (restorecrtmode: the screen as the program left it). */
void vclock_show(void);

/* vclock_poll shows the picture and lets a poll's 1 ms pass (kbhit and GetAsyncKeyState). */
void vclock_poll(void);

/* vclock_escape_down tells whether the virtual user holds Escape (from S on). */
bool vclock_escape_down(void);

/*
 * vclock_realtime is the wall clock as the program sees it: headless, the
 * time the device opened plus the virtual clock; otherwise the real time.
 */
struct timespec;
void vclock_realtime(struct timespec *ts);

/*
 * vclock_resize follows setgraphmode's new canvas size: no frame of the
 * old size is shown any more (the picture written is one of the new
 * size), and an animation with frames kept is dropped (an animated PNG has
 * one size; a line on stderr says so).  False (and a message) when out of
 * memory.
 */
bool vclock_resize(void);

/* vclock_finish writes the final picture and ends the run (at closegraph or exit). */
void vclock_finish(void);

#endif
