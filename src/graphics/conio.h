#ifndef CGLAB_CONIO_H
#define CGLAB_CONIO_H

/*
 * conio.h for X11 terminals: Turbo C's console calls on the terminal's
 * ANSI escape sequences, for lab programs that include <conio.h> beside
 * <graphics.h> or on their own.  Installed in cglab's own include
 * directory, which only `pkg-config --cflags cglab-graphics` adds, so it
 * shadows no system header.  See cglab-graphics(3).
 *
 * Keys: while a graphics window is open (initgraph, initwindow), getch,
 * getche and kbhit read the window's keys, as graphics.h's do; otherwise
 * they read the terminal, one key at a time without waiting for Enter when
 * standard input is a terminal.
 *
 * Output (cputs, cprintf, putch, clrscr, gotoxy, ...) always goes to
 * standard output as text and ANSI sequences; the cursor position that
 * wherex and wherey report is the one this library tracks, 1-based and
 * relative to the text window (window), 80x25 by default as on a PC.
 */

#include <stdio.h>

#include "bgicolors.h" /* the sixteen colours, shared with graphics.h */

#ifdef __cplusplus
extern "C" {
#endif

/* textcolor(c + BLINK) blinks. */
enum { BLINK = 128 };

/* textmode's modes; all are 80x25 but BW40 and C40 (40x25) and C4350 (80x50). */
enum text_modes { LASTMODE = -1, BW40 = 0, C40 = 1, BW80 = 2, C80 = 3, MONO = 7, C4350 = 64 };

/* gettextinfo's answer. */
struct text_info {
	unsigned char winleft, wintop, winright, winbottom;
	unsigned char attribute, normattr;
	unsigned char currmode;
	unsigned char screenheight, screenwidth;
	unsigned char curx, cury;
};

/* The keyboard (the graphics window's while one is open, else the terminal's). */
int getch(void);
int getche(void);
int kbhit(void);
int ungetch(int ch);

/* The text window and the cursor, 1-based. */
void clrscr(void);
void clreol(void);
void gotoxy(int x, int y);
int wherex(void);
int wherey(void);
void delline(void);
void insline(void);
void window(int left, int top, int right, int bottom);
void textmode(int newmode);
void gettextinfo(struct text_info *r);

/* Colours and attributes: the foreground in bits 0-3 (+ BLINK), the background in bits 4-6. */
void textcolor(int newcolor);
void textbackground(int newcolor);
void textattr(int newattr);
void highvideo(void);
void lowvideo(void);
void normvideo(void);

/* Output at the cursor in the current attribute; '\n' moves down a line, '\r' to column 1. */
int putch(int c);
int cputs(const char *str);
int cprintf(const char *format, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 1, 2)))
#endif
	;

/*
 * cgets reads a line: str[0] - 1 is the most characters to read, str[1] gets
 * how many were read, the characters (NUL-terminated) start at str + 2,
 * which is returned.
 */
char *cgets(char *str);

#ifdef __cplusplus
}
#endif

#endif
