#ifndef CGLAB_GRAPHICS_H
#define CGLAB_GRAPHICS_H

/*
 * graphics.h for X11: the Borland Graphics Interface (Turbo C) subset that
 * lab programs use, plus WinBGIm's initwindow and mouse calls, drawn by
 * cglab's own rasterizers into a client-side backbuffer shown in an X
 * window.  Build a program with
 *     cc prog.c $(pkg-config --cflags --libs cglab-graphics) -o prog
 * and see cglab-graphics(3) for every function and where it differs from
 * Turbo C.
 *
 * Coordinates: pixels, origin at the top-left corner, y down; getmaxx() and
 * getmaxy() are the largest x and y (width - 1, height - 1).  Colours are
 * the sixteen BGI colour numbers 0..15; colour 0 is the background, shown
 * in the colour set by setbkcolor.
 *
 * The picture is shown without any explicit flush: at delay, getch and
 * kbhit, and otherwise at most 16 ms after a drawing call.  Keys are read
 * from the graphics window, so the terminal's stdin stays free for scanf.
 * Closing the window ends the program with exit status 0.
 *
 * With CGLAB_GRAPHICS_OUTPUT=FILE in the environment no display is used:
 * the final picture is written to FILE (binary PPM) at closegraph or at
 * exit, delay returns at once, and getch returns the characters of
 * CGLAB_GRAPHICS_KEYS and then Escape (27).  An empty FILE writes nothing.
 *
 * As Turbo C's headers did, this one brings in <stdio.h>, <stdlib.h>,
 * <math.h> and <string.h>, and Turbo C's random(n) and randomize().
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bgicolors.h" /* the sixteen colours, shared with conio.h */


#ifdef __cplusplus
extern "C" {
#endif


/*
 * Borland's drivers and their modes: initgraph opens the device at the
 * mode's size, and the mode's colours are getmaxcolor + 1 (modes.c).
 */
enum graphics_drivers {
	DETECT, CGA, MCGA, EGA, EGA64, EGAMONO, IBM8514, HERCMONO, ATT400, VGA, PC3270,
	CURRENT_DRIVER = -128
};
enum graphics_modes {
	CGAC0 = 0, CGAC1, CGAC2, CGAC3, CGAHI,
	MCGAC0 = 0, MCGAC1, MCGAC2, MCGAC3, MCGAMED, MCGAHI,
	EGALO = 0, EGAHI,
	EGA64LO = 0, EGA64HI,
	EGAMONOHI = 3,
	HERCMONOHI = 0,
	ATT400C0 = 0, ATT400C1, ATT400C2, ATT400C3, ATT400MED, ATT400HI,
	VGALO = 0, VGAMED, VGAHI,
	PC3270HI = 0,
	IBM8514LO = 0, IBM8514HI
};
/* The colours 1..3 of the four-colour modes C0..C3 (palettes 0 to 3). */
enum CGA_COLORS {
	CGA_LIGHTGREEN = 1, CGA_LIGHTRED = 2, CGA_YELLOW = 3,
	CGA_LIGHTCYAN = 1, CGA_LIGHTMAGENTA = 2, CGA_WHITE = 3,
	CGA_GREEN = 1, CGA_RED = 2, CGA_BROWN = 3,
	CGA_CYAN = 1, CGA_MAGENTA = 2, CGA_LIGHTGRAY = 3
};

enum graphics_errors {
	grOk = 0, grNoInitGraph = -1, grNotDetected = -2, grFileNotFound = -3,
	grInvalidDriver = -4, grNoLoadMem = -5, grNoScanMem = -6, grNoFloodMem = -7,
	grFontNotFound = -8, grNoFontMem = -9, grInvalidMode = -10, grError = -11,
	grIOerror = -12, grInvalidFont = -13, grInvalidFontNum = -14, grInvalidVersion = -18
};

/* Write modes: setwritemode takes COPY_PUT and XOR_PUT (for lines). */
enum putimage_ops { COPY_PUT, XOR_PUT, OR_PUT, AND_PUT, NOT_PUT };

/* A viewport's corners (inclusive, on the screen) and whether it clips. */
struct viewporttype {
	int left, top, right, bottom;
	int clip;
};

enum line_styles { SOLID_LINE, DOTTED_LINE, CENTER_LINE, DASHED_LINE, USERBIT_LINE };
enum line_widths { NORM_WIDTH = 1, THICK_WIDTH = 3 };

enum fill_patterns {
	EMPTY_FILL, SOLID_FILL, LINE_FILL, LTSLASH_FILL, SLASH_FILL, BKSLASH_FILL,
	LTBKSLASH_FILL, HATCH_FILL, XHATCH_FILL, INTERLEAVE_FILL, WIDE_DOT_FILL,
	CLOSE_DOT_FILL, USER_FILL
};

enum font_names {
	DEFAULT_FONT, TRIPLEX_FONT, SMALL_FONT, SANS_SERIF_FONT, GOTHIC_FONT, SCRIPT_FONT,
	SIMPLEX_FONT, TRIPLEX_SCR_FONT, COMPLEX_FONT, EUROPEAN_FONT, BOLD_FONT
};
enum { USER_CHAR_SIZE = 0, MAXCOLORS = 15, CLIP_ON = 1, CLIP_OFF = 0, TOP_ON = 1, TOP_OFF = 0 };

/* What the get...settings calls report. */
struct linesettingstype {
	int linestyle;
	unsigned upattern;
	int thickness;
};
struct fillsettingstype {
	int pattern;
	int color;
};
struct textsettingstype {
	int font, direction, charsize;
	int horiz, vert;
};
/* The last arc's centre and end points (viewport coordinates). */
struct arccoordstype {
	int x, y;
	int xstart, ystart, xend, yend;
};
/* The palette: the DAC register (EGA colour 0..63 by default) of each colour number. */
struct palettetype {
	unsigned char size;
	signed char colors[MAXCOLORS + 1];
};
enum text_directions { HORIZ_DIR, VERT_DIR };
enum text_just { LEFT_TEXT = 0, CENTER_TEXT = 1, RIGHT_TEXT = 2, BOTTOM_TEXT = 0, TOP_TEXT = 2 };

/* Second codes of getch for special keys (the first code is 0), as in WinBGIm. */
enum special_keys {
	KEY_F1 = 59, KEY_F2, KEY_F3, KEY_F4, KEY_F5, KEY_F6, KEY_F7, KEY_F8, KEY_F9,
	KEY_HOME = 71, KEY_UP = 72, KEY_PGUP = 73, KEY_LEFT = 75, KEY_CENTER = 76,
	KEY_RIGHT = 77, KEY_END = 79, KEY_DOWN = 80, KEY_PGDN = 81, KEY_INSERT = 82,
	KEY_DELETE = 83
};

/* Mouse event kinds, with WinBGIm's (Windows') numbers. */
enum mouse_events {
	WM_MOUSEMOVE = 0x0200, WM_LBUTTONDOWN = 0x0201, WM_LBUTTONUP = 0x0202,
	WM_LBUTTONDBLCLK = 0x0203, WM_RBUTTONDOWN = 0x0204, WM_RBUTTONUP = 0x0205,
	WM_RBUTTONDBLCLK = 0x0206, WM_MBUTTONDOWN = 0x0207, WM_MBUTTONUP = 0x0208,
	WM_MBUTTONDBLCLK = 0x0209
};

/* Starting and ending; WinBGIm's initwindow has its default arguments in C++. */
void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver);
#ifdef __cplusplus
int initwindow(int width, int height, const char *title = "Windows BGI", int left = 0,
               int top = 0);
#else
int initwindow(int width, int height, const char *title, int left, int top);
#endif
void closegraph(void);
int graphresult(void);
const char *grapherrormsg(int errorcode);
void detectgraph(int *graphdriver, int *graphmode);
const char *getdrivername(void);
const char *getmodename(int mode_number);
int getgraphmode(void);
void setgraphmode(int mode);
int getmaxmode(void);
void getmoderange(int graphdriver, int *lomode, int *himode);
void restorecrtmode(void);
void graphdefaults(void);

/* The device. */
int getmaxx(void);
int getmaxy(void);
int getmaxcolor(void);
void cleardevice(void);

/* Two pages (0 and 1): drawing goes to the active one, the visual one is shown. */
void setactivepage(int page);
void setvisualpage(int page);

/*
 * The viewport: every drawing call's coordinates are relative to its
 * top-left corner and, with clip non-zero, only its pixels are written.
 */
void setviewport(int left, int top, int right, int bottom, int clip);
void getviewsettings(struct viewporttype *viewport);
void clearviewport(void);

/* Colours. */
void setcolor(int color);
int getcolor(void);
void setbkcolor(int color);
int getbkcolor(void);

/* The palette (VGA: sixteen entries naming 256 DAC registers). */
void setpalette(int colornum, int color);
void setallpalette(const struct palettetype *palette);
void getpalette(struct palettetype *palette);
struct palettetype *getdefaultpalette(void);
int getpalettesize(void);
void setrgbpalette(int colornum, int red, int green, int blue);

/* Pixels. */
void putpixel(int x, int y, int color);
unsigned getpixel(int x, int y);

/* The current position. */
void moveto(int x, int y);
void moverel(int dx, int dy);
int getx(void);
int gety(void);

/* Lines and outlines, in the current colour and line style. */
void line(int x1, int y1, int x2, int y2);
void lineto(int x, int y);
void linerel(int dx, int dy);
void rectangle(int left, int top, int right, int bottom);
void drawpoly(int numpoints, const int *polypoints);
void setlinestyle(int linestyle, unsigned upattern, int thickness);
void getlinesettings(struct linesettingstype *lineinfo);
/* COPY_PUT draws lines over what is there, XOR_PUT exclusive-ors their colour into it. */
void setwritemode(int mode);

/* Circles, arcs and ellipses; angles in degrees, anticlockwise from 3 o'clock. */
void circle(int x, int y, int radius);
void arc(int x, int y, int stangle, int endangle, int radius);
void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius);
void fillellipse(int x, int y, int xradius, int yradius);
void pieslice(int x, int y, int stangle, int endangle, int radius);
void sector(int x, int y, int stangle, int endangle, int xradius, int yradius);
void getarccoords(struct arccoordstype *arccoords);
void setaspectratio(int xasp, int yasp);
void getaspectratio(int *xasp, int *yasp);

/* Filled shapes, in the fill colour and pattern. */
void setfillstyle(int pattern, int color);
void bar(int left, int top, int right, int bottom);
void fillpoly(int numpoints, const int *polypoints);
void floodfill(int x, int y, int border);
void bar3d(int left, int top, int right, int bottom, int depth, int topflag);
void setfillpattern(const char *upattern, int color);
void getfillpattern(char *pattern);
void getfillsettings(struct fillsettingstype *fillinfo);

/* Images: imagesize bytes hold the rectangle's pixels; putimage's op is one of putimage_ops. */
unsigned imagesize(int left, int top, int right, int bottom);
void getimage(int left, int top, int right, int bottom, void *bitmap);
void putimage(int left, int top, const void *bitmap, int op);

/* Text. */
void outtext(const char *textstring);
void outtextxy(int x, int y, const char *textstring);
void settextstyle(int font, int direction, int charsize);
void settextjustify(int horiz, int vert);
int textheight(const char *textstring);
int textwidth(const char *textstring);
void gettextsettings(struct textsettingstype *texttypeinfo);
void setusercharsize(int multx, int divx, int multy, int divy);

/* Time and the keyboard. */
void delay(unsigned milliseconds);
int getch(void);
int kbhit(void);

/* The mouse (WinBGIm). */
int ismouseclick(int kind);
void getmouseclick(int kind, int *x, int *y);
void clearmouseclick(int kind);
int mousex(void);
int mousey(void);

/*
 * Turbo C's random(num) is a number in 0..num-1 from rand() (so srand and
 * randomize seed it), and randomize() seeds rand() from the time.  glibc
 * declares random(void), so random is a macro that tells the two apart by
 * its argument: random(n) with n > 0 is Turbo C's, random() (the argument
 * is then 0, and so is random(0)) is glibc's.  Declared after <stdlib.h>,
 * whose own declaration of random it leaves alone.
 */
long cglab_random(long num);
#define random(...) cglab_random(__VA_ARGS__ + 0)
void randomize(void);

/*
 * cglab's one extension, used by `cglab --check`: hook, when not NULL, is
 * called with ctx for every putpixel call the program makes (before the
 * pixel is drawn); the library's own primitives do not call it.
 */
void cglab_putpixel_hook(void (*hook)(void *ctx, int x, int y, int color), void *ctx);

#ifdef __cplusplus
}

/* WinBGIm's initwindow also takes a double-buffering and a close flag, accepted and ignored. */
static inline int initwindow(int width, int height, const char *title, int left, int top,
                             bool dbflag, bool closeflag = true)
{
	(void)dbflag;
	(void)closeflag;
	return initwindow(width, height, title, left, top);
}
#endif

#endif
