#ifndef CGLAB_GFX_H
#define CGLAB_GFX_H

/*
 * The graphics library's one state (BGI keeps a single graphics device per
 * program, so there is exactly one), shared by its files.
 *
 * The canvas holds colour numbers 0..15, not RGB: colour 0 is whatever
 * setbkcolor chose, so a palette maps numbers to RGB only when the picture
 * is shown or written, as the EGA/VGA palette did.
 *
 * Threads.  The program's thread owns the canvas: every drawing call writes
 * it with plain stores and takes no lock.  In a window a second thread
 * (xwin.c) reads events and presents: it converts the canvas to RGB into
 * its own backbuffer and sends that to the X server.  Two kinds of present:
 *   - complete: the program asked (delay, getch, kbhit, closegraph) and
 *     waits under xwin.c's mutex until it is done, so it draws nothing
 *     meanwhile and the mutex hands its stores over: the frame is whole;
 *   - periodic: at most every 16 ms after a change, while the program may
 *     still be drawing.  Its reads race the program's stores, like the X
 *     server's reads of an MIT-SHM image race its client: each aligned
 *     32-bit pixel is seen old or new, never torn, so the picture may be
 *     partly drawn (as BGI's screen was) but never garbage.
 * `dirty` is how the two meet.  A drawing call that finds it false sets it
 * and wakes the window thread (at most once a frame); a present clears it
 * before reading the canvas, so a store made after that read began sets it
 * again and is shown a frame later (test_xgraphics makes that store, every
 * run, from xwin_after_read_hook).  A store made just before the clear
 * may still sit in its core's store buffer while the present reads that
 * pixel; xwin.c therefore follows every periodic present that cleared a
 * set flag with one more present a frame later, and a complete present is
 * made at the next wait.  Headless, the virtual clock (vclock.c) clears it
 * on the program's own thread when it keeps a shown frame, and setting it
 * again wakes nothing.
 *
 * Everything else of the state is the program's thread's alone, the
 * colours included: the mode, the palette, the background and the DAC
 * are written by initgraph, setgraphmode, setpalette, setbkcolor, ...
 * with plain stores, and no other thread reads them.  What the window
 * thread (and the headless signal thread) needs of them is `colors`, the
 * RGB of each colour number, which the program's thread computes and
 * publishes under `colors_lock` whenever one of the four changes
 * (gfx_publish_colors, before it marks the canvas dirty), and gfx_to_rgb
 * copies under the same lock: a present shows the colours of one moment,
 * and the lock hands them over whole.  (ThreadSanitizer, run by
 * tools/tsan-window.sh on the stress of tests/graphics_win.c's palettes,
 * reported these reads racing setgraphmode's and setpalette's writes
 * before; it reports only the canvas's deliberate race now.)
 *
 * The viewport (setviewport): drawing coordinates are relative to its
 * origin (ox, oy), and with clipping on only its rectangle is written.  The
 * core draws in device coordinates into `canvas`, whose clip rectangle is
 * the viewport (clipping on) or the whole screen; `pix` is the same clip
 * seen from the origin, for putpixel and getpixel.
 *
 * Pages (setactivepage, setvisualpage; pages.c): pages[0] and pages[1]
 * own the pixels (page 1 allocated when first named); `canvas` is the
 * active page's, which every drawing call writes, and the visual page is
 * the one shown and written (gfx_to_rgb, gfx_visual_page).
 */

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/line.h"
#include "graphics/modetable.h"

enum { GFX_COLORS = 16, GFX_DEFAULT_W = 640, GFX_DEFAULT_H = 480 };

/*
 * A rectangle relative to the viewport's origin, tested with one unsigned
 * comparison per axis: (x, y) lies inside when (unsigned)x - x0 < w and
 * (unsigned)y - y0 < h.  Unsigned subtraction wraps, so every int x is
 * safe: with |x0| and w at most 8192, no x outside [x0, x0 + w) wraps into
 * [0, w).  w = h = 0 holds nothing (the device is closed).
 */
typedef struct {
	unsigned x0, y0, w, h;
} GfxBox;

/* GfxMode, a mode of a Borland driver, is modetable.h's. */

typedef struct {
	/* The pixel path, read by every putpixel and getpixel: first, together. */
	uint32_t *origin;    /* the canvas pixel at the viewport's origin */
	ptrdiff_t stride;    /* of canvas, in pixels */
	GfxBox clip;         /* where putpixel writes: the viewport, or the screen */
	GfxBox screen;       /* where getpixel reads: the screen */
	atomic_bool dirty;   /* drawn since the window thread last cleared it */
	void (*hook)(void *ctx, int x, int y, int color);
	void *hook_ctx;

	bool open;           /* between initgraph/initwindow and closegraph */
	bool headless;       /* CGLAB_GRAPHICS_OUTPUT was set */
	bool text_mode;      /* restorecrtmode until setgraphmode: keys come from the terminal */
	bool window_closed;  /* restorecrtmode closed the window; setgraphmode opens one */
	char title[128];     /* the window's title and place, for setgraphmode's window */
	int left, top;
	int own_w, own_h;    /* initwindow's size, its mode VGAHI's from then on; 0 after initgraph */
	const char *output;  /* where the headless picture goes ("" or NULL: nowhere) */
	Canvas canvas;       /* the active page (colour numbers); clip = the viewport or the screen */
	Canvas pages[2];     /* own the pixels; page 1 empty until first named */
	int active;          /* setactivepage's page */
	atomic_int visual;   /* setvisualpage's page: read by the window thread */
	int ox, oy;          /* the viewport's origin on the screen */
	Rect view;           /* the viewport's rectangle (half-open) on the screen */
	bool view_clip;      /* clipping to the viewport is on */
	int writemode;       /* COPY_PUT or XOR_PUT, for lines (setwritemode) */
	Canvas mask;         /* XOR_PUT's scratch (lines.c): all zero between figures */
	int result;          /* graphresult */
	int color, bkcolor, fillpattern, fillcolor;
	int linestyle, thickness;
	unsigned upattern;
	int cpx, cpy;        /* the current position */
	int font, direction, charsize, hjust, vjust;
	unsigned char userpattern[8]; /* setfillpattern's 8x8 mask, row 0 first, bit 7 leftmost */
	int usersize;        /* setusercharsize as an integer scale, for the bitmap font */
	int user[4];         /* setusercharsize's multx, divx, multy, divy, for stroked fonts */
	int xasp, yasp;      /* setaspectratio */
	int driver;          /* initgraph's driver (VGA for initwindow and DETECT); 0 before */
	int graphmode;       /* getgraphmode */
	const GfxMode *mode; /* the driver's mode graphmode; NULL before initgraph */
	int arc[6];          /* getarccoords: x, y, xstart, ystart, xend, yend */
	signed char pal[GFX_COLORS]; /* the palette: a DAC register for each colour number */
	uint32_t dac[256];   /* the DAC registers, RGB */
	pthread_mutex_t colors_lock; /* guards colors */
	uint32_t colors[GFX_COLORS]; /* gfx_rgb of each number, published for the other threads */
} Gfx;

/*
 * The state itself; only this library's files see it (nothing but BGI
 * names is exported).  Hidden, so that the pixel path reaches it relative
 * to the program counter rather than through the global offset table.
 */
#if defined(__GNUC__)
#define GFX_HIDDEN __attribute__((visibility("hidden")))
#else
#define GFX_HIDDEN
#endif
extern GFX_HIDDEN Gfx gfx_state;

/* gfx returns the state. */
static inline Gfx *gfx(void)
{
	return &gfx_state;
}

/*
 * gfx_begin tells whether drawing may go ahead (the device is open;
 * otherwise graphresult becomes grNoInitGraph).  gfx_end marks the canvas
 * changed, which costs a load while it already is.
 */
bool gfx_begin(void);
void gfx_dirtied(void);
static inline void gfx_end(void)
{
	if (!atomic_load_explicit(&gfx_state.dirty, memory_order_relaxed))
		gfx_dirtied();
}

/*
 * gfx_defaults resets every setting to its default (graphdefaults): the
 * viewport, the current position, the colours, the palette, the line,
 * fill and text settings and the write mode.
 */
void gfx_defaults(void);

/*
 * gfx_new_screen and gfx_show_screen are setgraphmode's screen (state.c),
 * in two steps so that a new window never presents the canvas before it
 * is cleared.  gfx_new_screen makes the canvas width x height (when it is
 * not): headless, the picture of that size (vclock_resize); in a window,
 * a window of the old size is closed.  The caller then clears the canvas
 * and restores the defaults, and gfx_show_screen opens a window of the
 * canvas's size when there is none (the size changed or restorecrtmode
 * closed it); headless it does nothing.  Each is 0, or -1 with
 * graphresult's error and the device closed.
 */
int gfx_new_screen(int width, int height);
int gfx_show_screen(void);

/* gfx_mode is the current mode (VGAHI before initgraph). */
const GfxMode *gfx_mode(void);

/*
 * gfx_choose_mode makes driver's mode the current one (DETECT: VGA's
 * VGAHI) and returns grOk, or returns grInvalidDriver, grInvalidMode or,
 * for a 256-colour mode, grNotDetected, the state unchanged.
 */
int gfx_choose_mode(int driver, int mode);

/* gfx_palette_defaults resets the palette and the DAC to the mode's (palette.c). */
void gfx_palette_defaults(void);

/*
 * Patterned fills (fillstyle.c).  gfx_fill_value is the value a fill
 * writes: colour 0 for EMPTY_FILL, the fill colour for SOLID_FILL, and
 * otherwise GFX_FILL_MARK, which gfx_fill_finish then replaces, in box
 * (screen coordinates, clipped here), by the pattern: the fill colour where
 * the pattern's bit for (x & 7, y & 7) of the screen is 1, colour 0 where
 * it is 0, as Borland's fills did.
 */
enum { GFX_FILL_MARK = 0x100 };
uint32_t gfx_fill_value(void);
void gfx_fill_finish(Rect box);

/*
 * gfx_rgb is colour number k (0..15) in RGB, colour 0 being the background
 * (the program's thread only: it reads the mode, palette, background and DAC).
 */
uint32_t gfx_rgb(int k);

/*
 * gfx_publish_colors makes the colours of the moment the ones other
 * threads see (Threads above): every change of the mode, the palette, the
 * background or the DAC calls it before it marks the canvas changed.
 */
void gfx_publish_colors(void);

/* gfx_color maps any colour number into 0..15, as BGI does (modulo 16). */
static inline int gfx_color(int k) { return k & (GFX_COLORS - 1); }

/*
 * gfx_to_rgb converts the whole visual page into dst (same size) in the
 * published colours.  It only reads the canvas and takes the colours
 * under their lock, so the window thread may call it while the program
 * draws (see Threads above).
 */
void gfx_to_rgb(Canvas *dst);

/* gfx_palette_map is the RGB of every colour number under the palette of the moment (the program's thread). */
void gfx_palette_map(uint32_t map[GFX_COLORS]);

/* gfx_numbers_to_rgb converts a canvas of colour numbers into dst through map. */
void gfx_numbers_to_rgb(const Canvas *src, const uint32_t map[GFX_COLORS], Canvas *dst);

/*
 * gfx_x and gfx_y turn viewport coordinates into screen coordinates,
 * saturated to int (a coordinate beyond INT_MAX is off every screen).
 */
int gfx_x(int x);
int gfx_y(int y);

/* gfx_add is a + b saturated to int: linerel's and moverel's position never wraps. */
int gfx_add(int a, int b);

/* gfx_pen is the current line style as a core pen at phase 0, one pixel wide. */
LinePen gfx_pen(void);

/*
 * A figure: segments in screen coordinates drawn in the current colour and
 * line style, the pattern running on from one to the next, and with
 * use_writemode in the write mode (lines.c says how XOR_PUT is exact).
 * gfx_figure_end shows it and marks the canvas changed.
 */
typedef struct {
	LinePen pen;
	bool thick; /* THICK_WIDTH: each segment three times, side by side */
	bool xor;   /* collected in the mask, xored at the end */
	bool skip;  /* no memory for the mask: nothing is drawn */
	Rect box;   /* the mask pixels set so far lie in it */
} GfxFigure;
void gfx_figure_begin(GfxFigure *f, bool use_writemode);
void gfx_figure_segment(GfxFigure *f, int x0, int y0, int x1, int y1);
void gfx_figure_end(GfxFigure *f);

/* gfx_pixel_path sets the pixel path and the core's clip from the active page and the viewport. */
void gfx_pixel_path(void);

/* gfx_visual_page is the page shown (colour numbers). */
const Canvas *gfx_visual_page(void);

/* gfx_pages_open makes the active and visual page 0 of pages[0]; gfx_pages_free frees both. */
void gfx_pages_open(void);
void gfx_pages_free(void);

/* gfx_shutdown ends the device: the window goes, a headless picture is written. */
void gfx_shutdown(void);

#endif
