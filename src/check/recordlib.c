/*
 * The graphics.h a student's program is linked with under `cglab --check`,
 * in place of libcglab-graphics: nothing of cglab's core is in the child,
 * so no reference line, circle or fill is there to be found and called.
 * cglab writes this source into the run's directory and compiles it in
 * the sandbox with driver.c; it uses only graphics.h and the C library.
 *
 * The canvas is a plain array of colour numbers: putpixel stores (and,
 * with the hook set, first reports to driver.c), getpixel reads back, so
 * the fills see their own pixels.  The BGI's own drawing primitives (line,
 * circle, bar, floodfill, text...) draw nothing here: a checked function
 * plots with putpixel.  Starting, colours, the current position and the
 * sizes behave as in cglab-graphics(3); the mouse reports no click.
 * conio.h, dos.h, windows.h and random are recordcon.c's.
 *
 * The drivers and modes (sizes, colours, names, default palettes) are
 * the library's own table: the build puts src/graphics/modetable.h in
 * place of its #include below and src/graphics/modetable.c after this
 * file (src/graphics/Makefile.inc), so the embedded source has no copy
 * of its own to drift.
 */

#include <graphics.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "graphics/modetable.h"

enum { DEFAULT_W = 640, DEFAULT_H = 480, MAX_SIDE = 4096 };

static unsigned *pixels;
static int width = DEFAULT_W, height = DEFAULT_H;
static int color = WHITE, bkcolor = BLACK, cur_x, cur_y, result = grOk;
static void (*putpixel_hook)(void *ctx, int x, int y, int color);
static void *hook_ctx;
static struct viewporttype viewport = {0, 0, DEFAULT_W - 1, DEFAULT_H - 1, 1};
/* What the set... calls set, for the get... calls (they draw nothing). */
static struct linesettingstype lines = {SOLID_LINE, 0xffff, NORM_WIDTH};
static struct fillsettingstype fills = {SOLID_FILL, WHITE};
static struct textsettingstype text = {DEFAULT_FONT, HORIZ_DIR, 1, LEFT_TEXT, TOP_TEXT};
static char fill_pattern[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
static int xaspect = 10000, yaspect = 10000;
/* The driver and mode initgraph chose (initwindow and the driver's canvas: VGA's VGAHI). */
static int driver = VGA, mode = VGAHI;
/* initwindow's size, which setgraphmode keeps for its mode (gfx_graphmode_size); 0 after initgraph. */
static int own_w, own_h;
static const GfxMode *mode_info;
static struct palettetype palette; /* size 0: the mode's default, not yet set */

/* current_mode is the mode's entry in the table (VGAHI's before any initgraph). */
static const GfxMode *current_mode(void)
{
	return mode_info ? mode_info : gfx_find_mode(VGA, VGAHI);
}

/* choose_mode makes the table's m the current mode, with its default palette and colours. */
static void choose_mode(int d, int m, const GfxMode *info)
{
	driver = d;
	mode = m;
	mode_info = info;
	gfx_mode_palette(info, &palette);
}

/* open_canvas replaces the canvas by a cleared one of w x h: 0, or -1 and graphresult's error. */
static int open_canvas(int w, int h)
{
	if (w < 1 || h < 1 || w > MAX_SIDE || h > MAX_SIDE) {
		result = grError;
		return -1;
	}
	unsigned *p = calloc((size_t)w * (size_t)h, sizeof *p);
	if (!p) {
		result = grNoLoadMem;
		return -1;
	}
	free(pixels);
	pixels = p;
	width = w;
	height = h;
	result = grOk;
	return 0;
}

void cglab_putpixel_hook(void (*hook)(void *ctx, int x, int y, int color), void *ctx)
{
	putpixel_hook = hook;
	hook_ctx = ctx;
}

int initwindow(int w, int h, const char *title, int left, int top)
{
	(void)title;
	(void)left;
	(void)top;
	int err = open_canvas(w, h);
	if (err == 0) {
		choose_mode(VGA, VGAHI, gfx_find_mode(VGA, VGAHI));
		own_w = w;
		own_h = h;
		graphdefaults();
	}
	return err;
}

/* As the library's: the mode asked for (DETECT: VGAHI), or Borland's error in *graphdriver. */
void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver)
{
	(void)pathtodriver;
	int d = graphdriver ? *graphdriver : DETECT;
	int m = graphmode && d != DETECT ? *graphmode : VGAHI;
	const GfxMode *info;
	int err = gfx_pick_mode(&d, &m, &info);
	if (err != grOk) {
		result = err;
		if (graphdriver)
			*graphdriver = err;
		return;
	}
	if (graphdriver)
		*graphdriver = d;
	if (graphmode)
		*graphmode = m;
	if (open_canvas(info->width, info->height) == 0) {
		choose_mode(d, m, info);
		own_w = own_h = 0;
		graphdefaults();
	}
}

void closegraph(void) {}
int graphresult(void)
{
	int r = result;
	result = grOk;
	return r;
}
const char *grapherrormsg(int errorcode)
{
	return errorcode == grOk ? "No error" : "Graphics error";
}

int getmaxx(void) { return width - 1; }
int getmaxy(void) { return height - 1; }
int getmaxcolor(void) { return current_mode()->maxcolor; }
void cleardevice(void)
{
	if (pixels)
		memset(pixels, 0, (size_t)width * (size_t)height * sizeof *pixels);
	cur_x = cur_y = 0;
}

/* The viewport is kept and reported; putpixel's coordinates stay the screen's here. */
void setviewport(int l, int t, int r, int b, int clip)
{
	viewport = (struct viewporttype){l, t, r, b, clip};
}
void getviewsettings(struct viewporttype *v)
{
	if (v)
		*v = viewport;
}
void clearviewport(void) { cleardevice(); }
void setwritemode(int mode) { (void)mode; }

void setcolor(int c) { color = c; }
int getcolor(void) { return color; }
void setbkcolor(int c) { bkcolor = c; }
int getbkcolor(void) { return bkcolor; }

void putpixel(int x, int y, int c)
{
	if (putpixel_hook)
		putpixel_hook(hook_ctx, x, y, c);
	if (pixels && x >= 0 && y >= 0 && x < width && y < height)
		pixels[(size_t)y * (size_t)width + (size_t)x] = (unsigned)c;
}

unsigned getpixel(int x, int y)
{
	if (!pixels || x < 0 || y < 0 || x >= width || y >= height)
		return 0;
	return pixels[(size_t)y * (size_t)width + (size_t)x];
}

void moveto(int x, int y) { cur_x = x; cur_y = y; }
void moverel(int dx, int dy) { cur_x += dx; cur_y += dy; }
int getx(void) { return cur_x; }
int gety(void) { return cur_y; }

/* The primitives draw nothing (see above); the current position still moves. */
void line(int x1, int y1, int x2, int y2) { (void)x1; (void)y1; (void)x2; (void)y2; }
void lineto(int x, int y) { moveto(x, y); }
void linerel(int dx, int dy) { moverel(dx, dy); }
void rectangle(int l, int t, int r, int b) { (void)l; (void)t; (void)r; (void)b; }
void drawpoly(int n, const int *p) { (void)n; (void)p; }
void setlinestyle(int s, unsigned u, int t) { lines = (struct linesettingstype){s, u, t}; }
void circle(int x, int y, int r) { (void)x; (void)y; (void)r; }
void arc(int x, int y, int s, int e, int r) { (void)x; (void)y; (void)s; (void)e; (void)r; }
void ellipse(int x, int y, int s, int e, int rx, int ry)
{
	(void)x; (void)y; (void)s; (void)e; (void)rx; (void)ry;
}
void fillellipse(int x, int y, int rx, int ry) { (void)x; (void)y; (void)rx; (void)ry; }
void setfillstyle(int pattern, int c) { fills = (struct fillsettingstype){pattern, c}; }
void bar(int l, int t, int r, int b) { (void)l; (void)t; (void)r; (void)b; }
void fillpoly(int n, const int *p) { (void)n; (void)p; }
void floodfill(int x, int y, int border) { (void)x; (void)y; (void)border; }
void outtext(const char *s) { (void)s; }
void outtextxy(int x, int y, const char *s) { (void)x; (void)y; (void)s; }
void settextstyle(int f, int d, int s)
{
	text.font = f;
	text.direction = d;
	text.charsize = s;
}
void settextjustify(int h, int v)
{
	text.horiz = h;
	text.vert = v;
}
int textheight(const char *s) { (void)s; return 8; }
int textwidth(const char *s) { return 8 * (int)strlen(s); }

int ismouseclick(int kind) { (void)kind; return 0; }
void getmouseclick(int kind, int *x, int *y)
{
	(void)kind;
	if (x)
		*x = -1;
	if (y)
		*y = -1;
}
void clearmouseclick(int kind) { (void)kind; }
int mousex(void) { return 0; }
int mousey(void) { return 0; }

/* The rest of graphics.h: the shapes draw nothing, the settings are kept and reported. */
void bar3d(int l, int t, int r, int b, int depth, int top)
{
	(void)l; (void)t; (void)r; (void)b; (void)depth; (void)top;
}
void pieslice(int x, int y, int s, int e, int r) { (void)x; (void)y; (void)s; (void)e; (void)r; }
void sector(int x, int y, int s, int e, int rx, int ry)
{
	(void)x; (void)y; (void)s; (void)e; (void)rx; (void)ry;
}
void getarccoords(struct arccoordstype *a)
{
	if (a)
		*a = (struct arccoordstype){0, 0, 0, 0, 0, 0};
}
void setaspectratio(int x, int y) { xaspect = x; yaspect = y; }
void getaspectratio(int *x, int *y)
{
	if (x)
		*x = xaspect;
	if (y)
		*y = yaspect;
}
void getlinesettings(struct linesettingstype *l)
{
	if (l)
		*l = lines;
}
void getfillsettings(struct fillsettingstype *f)
{
	if (f)
		*f = fills;
}
void setfillpattern(const char *p, int c)
{
	if (p)
		memcpy(fill_pattern, p, sizeof fill_pattern);
	fills = (struct fillsettingstype){USER_FILL, c};
}
void getfillpattern(char *p)
{
	if (p)
		memcpy(p, fill_pattern, sizeof fill_pattern);
}
void gettextsettings(struct textsettingstype *t)
{
	if (t)
		*t = text;
}
void setusercharsize(int mx, int dx, int my, int dy) { (void)mx; (void)dx; (void)my; (void)dy; }
void graphdefaults(void)
{
	lines = (struct linesettingstype){SOLID_LINE, 0xffff, NORM_WIDTH};
	fills = (struct fillsettingstype){SOLID_FILL, current_mode()->maxcolor};
	text = (struct textsettingstype){DEFAULT_FONT, HORIZ_DIR, 1, LEFT_TEXT, TOP_TEXT};
	color = current_mode()->maxcolor;
	bkcolor = BLACK;
	cur_x = cur_y = 0;
	viewport = (struct viewporttype){0, 0, width - 1, height - 1, 1};
}

void detectgraph(int *driver, int *m)
{
	if (driver)
		*driver = VGA;
	if (m)
		*m = VGAHI;
}
int getgraphmode(void) { return mode; }
/* A mode of the driver, on a cleared canvas of its size (gfx_graphmode_size's), with the defaults; else grInvalidMode. */
void setgraphmode(int m)
{
	const GfxMode *info = gfx_find_mode(driver, m);
	if (!info) {
		result = grInvalidMode;
		return;
	}
	int w, h;
	gfx_graphmode_size(driver, m, info, own_w, own_h, &w, &h);
	if (open_canvas(w, h) == 0) {
		choose_mode(driver, m, info);
		graphdefaults();
	}
}
void restorecrtmode(void) {}
int getmaxmode(void)
{
	const GfxDriver *d = gfx_find_driver(driver);
	return d->lo + d->count - 1;
}
const char *getdrivername(void) { return gfx_find_driver(driver)->file; }
const char *getmodename(int m)
{
	const GfxMode *info = gfx_find_mode(driver, m);
	return info ? info->name : "Invalid mode";
}
void getmoderange(int graphdriver, int *lo, int *hi)
{
	if (graphdriver == CURRENT_DRIVER)
		graphdriver = driver;
	if (graphdriver == DETECT)
		graphdriver = VGA;
	const GfxDriver *d = gfx_find_driver(graphdriver);
	if (!d)
		result = grInvalidDriver;
	if (lo)
		*lo = d ? d->lo : -1;
	if (hi)
		*hi = d ? d->lo + d->count - 1 : -1;
}
void setactivepage(int page) { (void)page; }
void setvisualpage(int page) { (void)page; }

/* the_palette is the palette, the mode's default until a set...palette call. */
static struct palettetype *the_palette(void)
{
	if (!palette.size)
		gfx_mode_palette(current_mode(), &palette);
	return &palette;
}
void setpalette(int n, int c)
{
	if (n >= 0 && n <= MAXCOLORS)
		the_palette()->colors[n] = (signed char)c;
}
void setallpalette(const struct palettetype *p)
{
	for (int i = 0; p && i <= MAXCOLORS && i < p->size; i++)
		if (p->colors[i] >= 0)
			the_palette()->colors[i] = p->colors[i];
}
void getpalette(struct palettetype *p)
{
	if (p)
		*p = *the_palette();
}
struct palettetype *getdefaultpalette(void)
{
	static struct palettetype def;
	gfx_mode_palette(current_mode(), &def);
	return &def;
}
int getpalettesize(void) { return current_mode()->maxcolor + 1; }
void setrgbpalette(int n, int r, int g, int b) { (void)n; (void)r; (void)g; (void)b; }

/*
 * Images in cglab-graphics(3)'s layout: two 16-bit words, width - 1 and
 * height - 1, then a byte a pixel.  getimage reads the canvas (pixels
 * outside it as 0); putimage, a drawing, draws nothing.
 */
unsigned imagesize(int l, int t, int r, int b)
{
	long long w = (long long)(r > l ? r - l : l - r) + 1, h = (long long)(b > t ? b - t : t - b) + 1;
	if (w > 65536 || h > 65536 || w * h > (long long)UINT_MAX - 4)
		return 0;
	return (unsigned)(4 + w * h);
}
void getimage(int l, int t, int r, int b, void *bitmap)
{
	unsigned char *p = bitmap;
	if (!p || imagesize(l, t, r, b) == 0)
		return;
	int x0 = l < r ? l : r, y0 = t < b ? t : b, w = abs(r - l) + 1, h = abs(b - t) + 1;
	uint16_t side[2] = {(uint16_t)(w - 1), (uint16_t)(h - 1)};
	memcpy(p, side, sizeof side);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			p[4 + (size_t)y * (size_t)w + (size_t)x] = (unsigned char)getpixel(x0 + x, y0 + y);
}
void putimage(int l, int t, const void *bitmap, int op) { (void)l; (void)t; (void)bitmap; (void)op; }
