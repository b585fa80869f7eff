/*
 * libFuzzer target: graphics.h calls, headless.  The input's bytes are
 * decoded into a device (initgraph, or initwindow of a size where the
 * screen's edges are near everything) and then a sequence of up to
 * MAX_CALLS calls of graphics.h with their arguments, the whole device
 * closed at the end.  Every argument that is an int comes from value():
 * one byte picks one of the values where arithmetic breaks (0, +-1, the
 * ints' ends, GFX_MAX_RADIUS and past it, 2^15, 2^16, +-10^9, 360 and its
 * multiples, the window's sides), a number near the window, or, with byte
 * RAW, the next four bytes as an int (little-endian), so that a seed can
 * name any value.
 *
 * The decoding, byte by byte (a seed is written from it):
 *   byte 0         the device: DEVICES[byte % N]
 *   then per call  one byte, CALLS[byte % N], then its arguments in order;
 *                  an int is value(), a string is a length byte (% 24) and
 *                  that many bytes, a list of points a count byte (% 17)
 *                  and that many pairs of values, an image a width byte and
 *                  a height byte (each % 33 + 1) and its pixels.
 * The input ends the calls when it is used up.  Built with
 * -DFUZZ_GRAPHICS_PRINT, the program prints the calls an input makes as C
 * (fuzz_graphics_print FILE...), to turn a crash into a test.
 */

#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "graphics/graphics.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

enum {
	MAX_CALLS = 64,    /* calls an input makes at most */
	MAX_STRING = 24,   /* a text's bytes at most */
	MAX_POINTS = 16,   /* a polygon's points at most */
	MAX_SIDE = 33,     /* an image's side given by the input at most */
	MAX_IMAGE = 1 << 20, /* getimage's bytes at most (imagesize beyond it is only asked) */
	RAW = 255,         /* value(): the next four bytes are the int */
};

/* The input as a stream of bytes; zero once used up. */
typedef struct {
	const unsigned char *p, *end;
} Bytes;

static unsigned next(Bytes *b)
{
	return b->p < b->end ? *b->p++ : 0;
}

static bool used_up(const Bytes *b)
{
	return b->p >= b->end;
}

static const int edges[] = {
	0, 1, -1, 2, INT_MAX, INT_MIN, INT_MAX - 1, INT_MIN + 1, 16384, 16385, -16385,
	32767, 32768, -32768, 65535, 65536, 1000000000, -1000000000, 359, 360, -360, 720,
	639, 640, 479, 480, 15, 16, 255, 256, 63, 64,
};
enum { EDGES = sizeof edges / sizeof edges[0] };

/* An int argument: edges[byte], byte - EDGES - 16 (near the window), or RAW and four bytes. */
static int value(Bytes *b)
{
	unsigned k = next(b);
	if (k < EDGES)
		return edges[k];
	if (k == RAW) {
		unsigned v = next(b);
		v |= next(b) << 8;
		v |= next(b) << 16;
		v |= next(b) << 24;
		return (int)v; /* two's complement: the conversion is the identity */
	}
	return (int)k - EDGES - 16;
}

#ifdef FUZZ_GRAPHICS_PRINT
#define PRINT(...) printf(__VA_ARGS__)
#else
#define PRINT(...) ((void)0)
#endif

/* An int argument, printed as C (INT_MIN has no literal of its own). */
static int arg(Bytes *b, const char *sep)
{
	int v = value(b);
	if (v == INT_MIN)
		PRINT("INT_MIN%s", sep);
	else if (v == INT_MAX)
		PRINT("INT_MAX%s", sep);
	else
		PRINT("%d%s", v, sep);
	return v;
}

/* A string of up to MAX_STRING bytes, any but NUL. */
static void text(Bytes *b, char *s)
{
	unsigned n = next(b) % MAX_STRING;
	PRINT("\"");
	for (unsigned i = 0; i < n; i++) {
		unsigned c = next(b);
		s[i] = (char)(c ? c : 'A');
		PRINT("\\x%02x", (unsigned char)s[i]);
	}
	s[n] = '\0';
	PRINT("\"");
}

/* A polygon's points: a count and that many pairs; returns the count. */
static int points(Bytes *b, int *xy)
{
	int n = (int)(next(b) % (MAX_POINTS + 1));
	PRINT("%d, (int[]){", n);
	for (int i = 0; i < 2 * n; i++)
		xy[i] = arg(b, i + 1 < 2 * n ? ", " : "");
	PRINT("}");
	return n;
}

/* The calls: each decodes its arguments, prints itself, and makes the call. */
typedef void (*Call)(Bytes *b);

#define INTS1(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ");\n"); name(a); }
#define INTS2(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ", "), c = arg(b, ");\n"); name(a, c); }
#define INTS3(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ", "), c = arg(b, ", "), d = arg(b, ");\n"); name(a, c, d); }
#define INTS4(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ", "), c = arg(b, ", "), d = arg(b, ", "), e = arg(b, ");\n"); \
	name(a, c, d, e); }
#define INTS5(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ", "), c = arg(b, ", "), d = arg(b, ", "), e = arg(b, ", "), \
	    f = arg(b, ");\n"); name(a, c, d, e, f); }
#define INTS6(name) static void call_##name(Bytes *b) { PRINT(#name "("); \
	int a = arg(b, ", "), c = arg(b, ", "), d = arg(b, ", "), e = arg(b, ", "), \
	    f = arg(b, ", "), g = arg(b, ");\n"); name(a, c, d, e, f, g); }

INTS3(putpixel)
INTS2(moveto)
INTS2(moverel)
INTS4(line)
INTS2(lineto)
INTS2(linerel)
INTS4(rectangle)
INTS3(circle)
INTS5(arc)
INTS6(ellipse)
INTS4(fillellipse)
INTS5(pieslice)
INTS6(sector)
INTS4(bar)
INTS6(bar3d)
INTS3(floodfill)
INTS5(setviewport)
INTS1(setcolor)
INTS1(setbkcolor)
INTS2(setfillstyle)
INTS1(setwritemode)
INTS3(settextstyle)
INTS2(settextjustify)
INTS4(setusercharsize)
INTS2(setaspectratio)
INTS1(setactivepage)
INTS1(setvisualpage)
INTS2(setpalette)
INTS4(setrgbpalette)

static void call_getpixel(Bytes *b)
{
	PRINT("getpixel(");
	int x = arg(b, ", "), y = arg(b, ");\n");
	(void)getpixel(x, y);
}

static void call_setlinestyle(Bytes *b)
{
	PRINT("setlinestyle(");
	int style = arg(b, ", "), pattern = arg(b, ", "), thickness = arg(b, ");\n");
	setlinestyle(style, (unsigned)pattern, thickness);
}

static void call_drawpoly(Bytes *b)
{
	int xy[2 * MAX_POINTS];
	PRINT("drawpoly(");
	int n = points(b, xy);
	PRINT(");\n");
	drawpoly(n, xy);
}

static void call_fillpoly(Bytes *b)
{
	int xy[2 * MAX_POINTS];
	PRINT("fillpoly(");
	int n = points(b, xy);
	PRINT(");\n");
	fillpoly(n, xy);
}

static void call_outtextxy(Bytes *b)
{
	char s[MAX_STRING + 1];
	PRINT("outtextxy(");
	int x = arg(b, ", "), y = arg(b, ", ");
	text(b, s);
	PRINT(");\n");
	outtextxy(x, y, s);
}

static void call_outtext(Bytes *b)
{
	char s[MAX_STRING + 1];
	PRINT("outtext(");
	text(b, s);
	PRINT(");\n");
	outtext(s);
	PRINT("textwidth and textheight of it\n");
	(void)textwidth(s);
	(void)textheight(s);
}

static void call_setfillpattern(Bytes *b)
{
	char pattern[8];
	PRINT("setfillpattern((char[]){");
	for (int i = 0; i < 8; i++) {
		pattern[i] = (char)next(b);
		PRINT("%d, ", pattern[i]);
	}
	PRINT("}, ");
	int color = arg(b, ");\n");
	setfillpattern(pattern, color);
}

/* getimage of a rectangle (when its image takes at most MAX_IMAGE bytes), put back somewhere. */
static void call_getimage(Bytes *b)
{
	PRINT("getimage(");
	int l = arg(b, ", "), t = arg(b, ", "), r = arg(b, ", "), bo = arg(b, "); putimage(");
	int x = arg(b, ", "), y = arg(b, ", image, "), op = arg(b, ");\n");
	unsigned size = imagesize(l, t, r, bo);
	if (size == 0 || size > MAX_IMAGE)
		return;
	void *image = malloc(size);
	if (!image)
		return;
	getimage(l, t, r, bo, image);
	putimage(x, y, image, op);
	free(image);
}

/* putimage of an image the input gives: its sides, then its pixels. */
static void call_putimage(Bytes *b)
{
	unsigned w = next(b) % MAX_SIDE + 1, h = next(b) % MAX_SIDE + 1;
	unsigned char image[4 + MAX_SIDE * MAX_SIDE];
	unsigned short side[2] = {(unsigned short)(w - 1), (unsigned short)(h - 1)};
	memcpy(image, side, sizeof side);
	for (unsigned i = 0; i < w * h; i++)
		image[4 + i] = (unsigned char)next(b);
	PRINT("putimage(");
	int x = arg(b, ", "), y = arg(b, ", ");
	PRINT("a %ux%u image, ", w, h);
	int op = arg(b, ");\n");
	putimage(x, y, image, op);
}

static void call_setallpalette(Bytes *b)
{
	struct palettetype p = {16, {0}};
	PRINT("setallpalette(");
	for (int i = 0; i < 16; i++) {
		p.colors[i] = (signed char)next(b);
		PRINT("%d%s", p.colors[i], i < 15 ? ", " : ");\n");
	}
	setallpalette(&p);
}

/* The calls without arguments, and those that only read the state. */
static void call_reads(Bytes *b)
{
	struct arccoordstype arc;
	struct viewporttype view;
	struct linesettingstype line_info;
	struct fillsettingstype fill_info;
	struct textsettingstype text_info;
	struct palettetype palette;
	char pattern[8];
	int xasp, yasp;
	switch (next(b) % 8) {
	case 0: PRINT("cleardevice();\n"); cleardevice(); break;
	case 1: PRINT("clearviewport();\n"); clearviewport(); break;
	case 2: PRINT("graphdefaults();\n"); graphdefaults(); break;
	case 3: PRINT("delay(16);\n"); delay(16); break;
	case 4: PRINT("kbhit();\n"); (void)kbhit(); break;
	default:
		PRINT("the get... calls\n");
		getarccoords(&arc);
		getviewsettings(&view);
		getlinesettings(&line_info);
		getfillsettings(&fill_info);
		gettextsettings(&text_info);
		getpalette(&palette);
		getfillpattern(pattern);
		getaspectratio(&xasp, &yasp);
		(void)getx();
		(void)gety();
		(void)getcolor();
		(void)getbkcolor();
		(void)getmaxx();
		(void)getmaxy();
		(void)graphresult();
		break;
	}
}

/* In this order for good: a seed's byte names a call by its place here (add new ones at the end). */
static const Call calls[] = {
	call_putpixel, call_getpixel, call_moveto, call_moverel, call_line, call_lineto,
	call_linerel, call_rectangle, call_drawpoly, call_circle, call_arc, call_ellipse,
	call_fillellipse, call_pieslice, call_sector, call_bar, call_bar3d, call_fillpoly,
	call_floodfill, call_setviewport, call_setcolor, call_setbkcolor, call_setfillstyle,
	call_setfillpattern, call_setlinestyle, call_setwritemode, call_settextstyle,
	call_settextjustify, call_setusercharsize, call_outtextxy, call_outtext,
	call_getimage, call_putimage, call_setaspectratio, call_setactivepage,
	call_setvisualpage, call_setpalette, call_setrgbpalette, call_setallpalette,
	call_reads,
};
enum { CALLS = sizeof calls / sizeof calls[0] };

/* The devices: initgraph's 640x480 (size 0 here), or initwindow's sizes. */
static const int devices[][2] = {
	{0, 0}, {1, 1}, {2, 3}, {16, 16}, {64, 48}, {200, 150}, {8192, 1}, {1, 8192},
};
enum { DEVICES = sizeof devices / sizeof devices[0] };

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	/* Headless, writing nothing, the virtual user pressing Escape only after 10^9 s. */
	if (setenv("CGLAB_GRAPHICS_OUTPUT", "", 1) != 0 ||
	    setenv("CGLAB_GRAPHICS_SECONDS", "1e9", 1) != 0)
		abort();
	unsetenv("CGLAB_GRAPHICS_KEYS");
	unsetenv("CGLAB_GRAPHICS_FRAMES");
	return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	Bytes b = {data, data + size};
	const int *device = devices[next(&b) % DEVICES];
	if (device[0] == 0) {
		int driver = DETECT, mode = 0;
		PRINT("initgraph(&driver, &mode, \"\");\n");
		initgraph(&driver, &mode, "");
	} else {
		PRINT("initwindow(%d, %d, \"\", 0, 0);\n", device[0], device[1]);
		if (initwindow(device[0], device[1], "", 0, 0) != 0)
			abort(); /* the device's sizes are valid: opening it must work */
	}
	for (int i = 0; i < MAX_CALLS && !used_up(&b); i++)
		calls[next(&b) % CALLS](&b);
	PRINT("closegraph();\n");
	closegraph();
	return 0;
}

#ifdef FUZZ_GRAPHICS_PRINT
/* Prints each file's calls as C. */
int main(int argc, char **argv)
{
	LLVMFuzzerInitialize(&argc, &argv);
	for (int i = 1; i < argc; i++) {
		FILE *f = fopen(argv[i], "rb");
		if (!f) {
			perror(argv[i]);
			return 1;
		}
		static unsigned char data[1 << 16];
		size_t n = fread(data, 1, sizeof data, f);
		fclose(f);
		printf("/* %s */\n", argv[i]);
		LLVMFuzzerTestOneInput(data, n);
	}
	return 0;
}
#endif
