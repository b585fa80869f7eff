/*
 * Time, keys and the mouse.  In a window they come from xwin.c's queues;
 * headless, from the virtual clock and user of vclock.c (the mouse never
 * clicks); with no device open, getch and kbhit read the terminal
 * (term.c) and delay sleeps; in restorecrtmode's text mode getch and
 * kbhit read the terminal while delay keeps the device's clock.
 */

#include <errno.h>
#include <time.h>

#include "graphics/conio.h"
#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/term.h"
#include "graphics/vclock.h"
#include "graphics/xwin.h"

/* The code ungetch pushed back, or -1. */
static int pushed_back = -1;

static bool windowed(void)
{
	return gfx()->open && !gfx()->headless;
}

static bool headless(void)
{
	return gfx()->open && gfx()->headless;
}

/* Keys come from the terminal: no device open, or restorecrtmode's text mode. */
static bool keys_from_terminal(void)
{
	return !gfx()->open || gfx()->text_mode;
}

static void sleep_ms(unsigned milliseconds)
{
	struct timespec ts = {(time_t)(milliseconds / 1000), (long)(milliseconds % 1000) * 1000000L};
	while (nanosleep(&ts, &ts) != 0 && errno == EINTR)
		;
}

void delay(unsigned milliseconds)
{
	if (headless()) {
		vclock_delay(milliseconds);
		return;
	}
	if (windowed())
		xwin_flush();
	sleep_ms(milliseconds);
}

int getch(void)
{
	if (pushed_back >= 0) {
		int c = pushed_back;
		pushed_back = -1;
		return c;
	}
	if (keys_from_terminal())
		return term_getch();
	if (headless())
		return vclock_getch();
	xwin_flush();
	return xwin_key(true);
}

int ungetch(int ch)
{
	if (pushed_back >= 0 || ch < 0)
		return EOF;
	pushed_back = ch & 0xff;
	return pushed_back;
}

int kbhit(void)
{
	if (pushed_back >= 0)
		return 1;
	if (keys_from_terminal())
		return term_kbhit();
	if (headless())
		return vclock_kbhit();
	xwin_flush();
	return xwin_key_ready();
}

int ismouseclick(int kind)
{
	int x, y;
	return windowed() && xwin_mouse(kind, false, &x, &y);
}

void getmouseclick(int kind, int *x, int *y)
{
	int px = -1, py = -1;
	if (!windowed() || !xwin_mouse(kind, true, &px, &py))
		px = py = -1;
	if (x)
		*x = px;
	if (y)
		*y = py;
}

void clearmouseclick(int kind)
{
	if (windowed())
		xwin_mouse_clear(kind);
}

int mousex(void)
{
	int x = -1, y = -1;
	if (windowed())
		xwin_pointer(&x, &y);
	return x;
}

int mousey(void)
{
	int x = -1, y = -1;
	if (windowed())
		xwin_pointer(&x, &y);
	return y;
}
