#ifndef CGLAB_MENU_H
#define CGLAB_MENU_H

/*
 * The popup menu's layout, hit-testing, drawing and pointer tracking: pure
 * functions, so the X frontend only maps a window and forwards events.
 *
 * Tracking follows freeglut: the menu opens on the right-button press; a
 * release over an item after the pointer has moved chooses it
 * (press-drag-release); a release without movement leaves the menu open, and
 * then a click on an item chooses it (click-then-click); a click outside
 * closes it.  Up/Down move the highlight, Enter chooses, Escape closes.
 */

#include <stddef.h>

#include "cglab/canvas.h"

enum { MENU_MAX = 64, MENU_CLICK_SLOP = 4 };

typedef struct {
	const char *label; /* NULL for a separator */
	char accel[24];    /* the item's key, shown right-aligned */
	bool checked;      /* shown with a mark: the current choice */
} MenuEntry;

typedef struct {
	int width, height;
	size_t n;
	int top[MENU_MAX], bottom[MENU_MAX]; /* each entry's rows [top, bottom) */
	int accel_x;                         /* left edge of the accelerator column */
} MenuLayout;

/* menu_layout places n entries (at most MENU_MAX) from the top. */
void menu_layout(const MenuEntry *e, size_t n, MenuLayout *out);

/* menu_hit returns the item under (x, y), or -1 (outside, or a separator). */
int menu_hit(const MenuEntry *e, const MenuLayout *l, int x, int y);

/* menu_draw draws the whole menu into c (at least l->width x l->height). */
void menu_draw(Canvas *c, const MenuEntry *e, const MenuLayout *l, int highlight);

typedef enum {
	MENU_STAYS,  /* still open; redraw if the highlight changed */
	MENU_CHOSEN, /* *chosen is the item; the menu is closed */
	MENU_CLOSED, /* dismissed without a choice */
} MenuOutcome;

typedef struct {
	const MenuEntry *entries;
	const MenuLayout *layout;
	int highlight;
	bool button_down; /* a button is held inside this interaction */
	bool dragged;     /* moved past the slop since the opening press */
	int press_x, press_y;
} MenuTrack;

/* menu_track_open starts tracking; (x, y) is the pointer in menu coordinates. */
void menu_track_open(MenuTrack *t, const MenuEntry *e, const MenuLayout *l, int x, int y);
MenuOutcome menu_track_motion(MenuTrack *t, int x, int y);
MenuOutcome menu_track_press(MenuTrack *t, int x, int y);
MenuOutcome menu_track_release(MenuTrack *t, int x, int y, int *chosen);
MenuOutcome menu_track_key(MenuTrack *t, unsigned key, int *chosen);

#endif
