/*
 * conio.h, dos.h, windows.h and Turbo C's random of the program a student's
 * file is linked into under `cglab --check` (with recordlib.c, whose
 * graphics.h it completes), so that a Turbo C submission whose main
 * clears the screen, prints, seeds random numbers and waits for a key
 * links and runs as it does against the real library.  The program's
 * standard streams are /dev/null in the sandbox: text output is written
 * there (the cursor and the attribute tracked, so wherex, wherey and
 * gettextinfo answer as cglab-graphics(3) says), keys read Escape (27,
 * or what ungetch pushed back), cgets an empty line, and the clock calls
 * return at once (delay, sleep) or tell the real time (gettime, getdate).
 * Compiled in the sandbox from this source followed by the graphics
 * library's own src/graphics/random.c (Turbo C's random and randomize,
 * one definition for both libraries); it uses only the installed headers
 * and the C library.
 */

#include <conio.h>
#include <dos.h>
#include <graphics.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <windows.h>

#undef random
#undef sleep
#undef getdate

enum { KEY_ESCAPE = 27, COLS = 80, ROWS = 25, NORMAL_ATTR = LIGHTGRAY };

static int pushed_back = -1;
static int win_left = 1, win_top = 1, win_right = COLS, win_bottom = ROWS;
static int cur_x = 1, cur_y = 1, attr = NORMAL_ATTR, mode = C80;

int getch(void)
{
	int ch = pushed_back >= 0 ? pushed_back : KEY_ESCAPE;
	pushed_back = -1;
	return ch;
}
int getche(void) { return getch(); }
int kbhit(void) { return pushed_back >= 0; }
int ungetch(int ch)
{
	if (pushed_back >= 0 || ch < 0)
		return EOF;
	return pushed_back = ch & 0xff;
}

void window(int left, int top, int right, int bottom)
{
	if (left < 1 || top < 1 || right > COLS || bottom > ROWS || left > right || top > bottom)
		return;
	win_left = left;
	win_top = top;
	win_right = right;
	win_bottom = bottom;
	cur_x = cur_y = 1;
}
void clrscr(void) { cur_x = cur_y = 1; }
void clreol(void) {}
void gotoxy(int x, int y)
{
	if (x >= 1 && y >= 1 && x <= win_right - win_left + 1 && y <= win_bottom - win_top + 1) {
		cur_x = x;
		cur_y = y;
	}
}
int wherex(void) { return cur_x; }
int wherey(void) { return cur_y; }
void delline(void) {}
void insline(void) {}
void textmode(int newmode)
{
	mode = newmode == LASTMODE ? mode : newmode;
	window(1, 1, COLS, ROWS);
	attr = NORMAL_ATTR;
}
void gettextinfo(struct text_info *r)
{
	if (!r)
		return;
	*r = (struct text_info){(unsigned char)win_left, (unsigned char)win_top,
	                        (unsigned char)win_right, (unsigned char)win_bottom,
	                        (unsigned char)attr, NORMAL_ATTR, (unsigned char)mode, ROWS, COLS,
	                        (unsigned char)cur_x, (unsigned char)cur_y};
}
void textcolor(int c) { attr = (attr & 0x70) | (c & 0x8f); }
void textbackground(int c) { attr = (attr & 0x8f) | ((c & 7) << 4); }
void textattr(int a) { attr = a & 0xff; }
void highvideo(void) { attr |= 8; }
void lowvideo(void) { attr &= ~8; }
void normvideo(void) { attr = NORMAL_ATTR; }

/* The cursor moves as on the screen: right, then to the next line, which scrolls at the bottom. */
int putch(int c)
{
	int w = win_right - win_left + 1, h = win_bottom - win_top + 1;
	if (c == '\n')
		cur_y++;
	else if (c == '\r')
		cur_x = 1;
	else if (++cur_x > w) {
		cur_x = 1;
		cur_y++;
	}
	if (cur_y > h)
		cur_y = h;
	putchar(c);
	return c & 0xff;
}
int cputs(const char *str)
{
	int last = 0;
	for (; str && *str; str++)
		last = putch((unsigned char)*str);
	return last;
}
int cprintf(const char *format, ...)
{
	char buf[1024];
	va_list ap;
	va_start(ap, format);
	int n = vsnprintf(buf, sizeof buf, format, ap);
	va_end(ap);
	cputs(buf);
	return n;
}
char *cgets(char *str)
{
	if (str[0] != 0)
		str[2] = 0;
	str[1] = 0;
	return str + 2;
}

void delay(unsigned ms) { (void)ms; }
unsigned int cglab_sleep(unsigned int seconds)
{
	(void)seconds;
	return 0;
}
void sound(unsigned frequency) { (void)frequency; }
void nosound(void) {}
void gettime(struct time *t)
{
	struct timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	struct tm tm;
	localtime_r(&ts.tv_sec, &tm);
	*t = (struct time){(unsigned char)tm.tm_min, (unsigned char)tm.tm_hour,
	                   (unsigned char)(ts.tv_nsec / 10000000), (unsigned char)tm.tm_sec};
}
void cglab_getdate(struct date *d)
{
	time_t now = time(NULL);
	struct tm tm;
	localtime_r(&now, &tm);
	*d = (struct date){tm.tm_year + 1900, (char)tm.tm_mday, (char)(tm.tm_mon + 1)};
}

void Sleep(DWORD ms) { (void)ms; }
SHORT GetAsyncKeyState(int key)
{
	(void)key;
	return 0;
}
