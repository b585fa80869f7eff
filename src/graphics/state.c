/*
 * The device: initgraph, initwindow, closegraph, colours, the viewport, the
 * current position and the settings every drawing call reads.
 */

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/vclock.h"
#include "graphics/xwin.h"


Gfx gfx_state = {
	.result = grOk,
	.colors_lock = PTHREAD_MUTEX_INITIALIZER,
};

/* This file's short name for the state. */
#define state gfx_state

uint32_t gfx_rgb(int k)
{
	/* Colour 0 shows the colour number setbkcolor chose (palette.c has the palette). */
	/* A mode of fewer colours shows a number's low bits, as its bit planes kept them. */
	int n = gfx_color(k) & gfx_mode()->maxcolor;
	int entry = n == 0 ? state.bkcolor : n;
	return state.dac[(unsigned char)state.pal[entry]];
}

void gfx_palette_map(uint32_t map[GFX_COLORS])
{
	for (int k = 0; k < GFX_COLORS; k++)
		map[k] = gfx_rgb(k);
}

void gfx_numbers_to_rgb(const Canvas *src, const uint32_t map[GFX_COLORS], Canvas *dst)
{
	for (int y = 0; y < src->height && y < dst->height; y++) {
		const uint32_t *s = src->pixels + (size_t)y * (size_t)src->stride;
		uint32_t *d = dst->pixels + (size_t)y * (size_t)dst->stride;
		for (int x = 0; x < src->width && x < dst->width; x++)
			d[x] = map[s[x] & (GFX_COLORS - 1)];
	}
}

void gfx_publish_colors(void)
{
	uint32_t map[GFX_COLORS];
	gfx_palette_map(map);
	pthread_mutex_lock(&state.colors_lock);
	memcpy(state.colors, map, sizeof map);
	pthread_mutex_unlock(&state.colors_lock);
}

void gfx_to_rgb(Canvas *dst)
{
	uint32_t map[GFX_COLORS];
	pthread_mutex_lock(&state.colors_lock);
	memcpy(map, state.colors, sizeof map);
	pthread_mutex_unlock(&state.colors_lock);
	gfx_numbers_to_rgb(gfx_visual_page(), map, dst);
}

bool gfx_begin(void)
{
	if (!state.open) {
		state.result = grNoInitGraph;
		return false;
	}
	return true;
}

void gfx_dirtied(void)
{
	atomic_store_explicit(&state.dirty, true, memory_order_relaxed);
	if (state.open && !state.headless)
		xwin_changed();
}

static int saturate(int64_t v)
{
	return v > INT_MAX ? INT_MAX : v < INT_MIN ? INT_MIN : (int)v;
}

int gfx_add(int a, int b)
{
	return saturate((int64_t)a + b);
}

int gfx_x(int x)
{
	return saturate((int64_t)x + state.ox);
}

int gfx_y(int y)
{
	return saturate((int64_t)y + state.oy);
}

/* r, a rectangle on the screen, as a box relative to the viewport's origin. */
static GfxBox box_from_origin(Rect r)
{
	return (GfxBox){(unsigned)(r.x0 - state.ox), (unsigned)(r.y0 - state.oy),
	                (unsigned)(r.x1 - r.x0), (unsigned)(r.y1 - r.y0)};
}

/*
 * Sets the pixel path and the core's clip rectangle from the viewport (the
 * device open) or to nothing at all (closed: putpixel then finds every
 * pixel outside and reports grNoInitGraph).
 */
void gfx_pixel_path(void)
{
	Canvas *c = &state.canvas;
	if (!state.open) {
		state.origin = NULL;
		state.stride = 0;
		state.clip = state.screen = (GfxBox){0, 0, 0, 0};
		return;
	}
	canvas_reset_clip(c);
	if (state.view_clip)
		canvas_set_clip(c, state.view);
	state.stride = c->stride;
	state.origin = c->pixels + (ptrdiff_t)state.oy * c->stride + state.ox;
	state.clip = box_from_origin(c->clip);
	state.screen = box_from_origin((Rect){0, 0, c->width, c->height});
}

void gfx_defaults(void)
{
	/* Borland's default drawing and fill colour is the mode's highest (WHITE with 16). */
	state.color = gfx_mode()->maxcolor;
	state.bkcolor = BLACK;
	state.fillpattern = SOLID_FILL;
	state.fillcolor = gfx_mode()->maxcolor;
	state.linestyle = SOLID_LINE;
	state.upattern = 0xffffu;
	state.thickness = NORM_WIDTH;
	state.cpx = state.cpy = 0;
	state.font = DEFAULT_FONT;
	state.direction = HORIZ_DIR;
	state.charsize = 1;
	state.hjust = LEFT_TEXT;
	state.vjust = TOP_TEXT;
	state.writemode = COPY_PUT;
	state.ox = state.oy = 0;
	state.view = (Rect){0, 0, state.canvas.width, state.canvas.height};
	state.view_clip = true;
	memset(state.userpattern, 0xff, sizeof state.userpattern);
	state.xasp = state.yasp = 10000;
	state.usersize = 1;
	for (int i = 0; i < 4; i++)
		state.user[i] = 1;
	memset(state.arc, 0, sizeof state.arc);
	gfx_palette_defaults();
	gfx_publish_colors();
	if (state.open)
		gfx_pixel_path();
}

void gfx_shutdown(void)
{
	if (!state.open)
		return;
	if (state.headless)
		vclock_finish();
	else if (!xwin_close())
		return;
	state.open = false;
	gfx_pixel_path();
	gfx_pages_free();
	canvas_free(&state.mask);
}

static void at_exit(void)
{
	gfx_shutdown();
}

/*
 * Closes a device whose screen could not be made.  Headless, the last
 * frame shown is written (vclock_finish), or nothing when the out of
 * memory was vclock_resize's: its pictures are gone with the old size.
 */
static int lose_device(int error)
{
	if (state.headless)
		vclock_finish();
	else
		xwin_close();
	state.open = false;
	gfx_pixel_path();
	gfx_pages_free();
	canvas_free(&state.mask);
	state.result = error;
	return -1;
}

int gfx_new_screen(int width, int height)
{
	bool resize = state.pages[0].width != width || state.pages[0].height != height;
	/* A window of the old size goes; gfx_show_screen opens the new one on the cleared canvas. */
	if (!state.headless && resize && !state.window_closed) {
		xwin_close();
		state.window_closed = true;
	}
	if (resize) {
		gfx_pages_free();
		canvas_free(&state.mask);
		if (!canvas_new_window(&state.pages[0], width, height))
			return lose_device(grNoLoadMem);
		gfx_pages_open();
		gfx_pixel_path();
		if (state.headless && !vclock_resize())
			return lose_device(grNoLoadMem);
	}
	return 0;
}

int gfx_show_screen(void)
{
	if (state.headless || !state.window_closed)
		return 0;
	state.window_closed = false;
	char err[256];
	if (!xwin_open(state.pages[0].width, state.pages[0].height, state.title, state.left, state.top,
	               err, sizeof err)) {
		fprintf(stderr, "graphics: %s\n", err);
		return lose_device(grNotDetected);
	}
	return 0;
}

/* Opens the device at width x height; the common part of initgraph and initwindow. */
static int open_device(int width, int height, const char *title, int left, int top)
{
	static bool registered;
	if (state.open)
		gfx_shutdown();
	if (!registered) {
		atexit(at_exit);
		registered = true;
	}
	if (!canvas_new_window(&state.pages[0], width, height)) {
		state.result = grNoLoadMem;
		return -1;
	}
	gfx_pages_open();
	gfx_defaults();
	state.text_mode = false;
	state.window_closed = false;
	snprintf(state.title, sizeof state.title, "%s", title);
	state.left = left;
	state.top = top;
	const char *out = getenv("CGLAB_GRAPHICS_OUTPUT");
	state.headless = out != NULL;
	state.output = out;
	/* Headless the first frame is new to the virtual clock: the flag starts set. */
	atomic_store(&state.dirty, state.headless);
	if (state.headless && !vclock_start()) {
		gfx_pages_free();
		state.result = grError;
		return -1;
	}
	if (!state.headless) {
		char err[256];
		if (!xwin_open(width, height, title, left, top, err, sizeof err)) {
			fprintf(stderr, "graphics: %s\n", err);
			gfx_pages_free();
			state.result = grNotDetected;
			return -1;
		}
	}
	state.open = true;
	gfx_pixel_path();
	state.result = grOk;
	return 0;
}

void initgraph(int *graphdriver, int *graphmode, const char *pathtodriver)
{
	(void)pathtodriver;
	int driver = graphdriver ? *graphdriver : DETECT;
	int mode = graphmode && driver != DETECT ? *graphmode : VGAHI;
	int err = gfx_choose_mode(driver, mode);
	if (err != grOk) {
		/* Borland's way: the error in *graphdriver, and for graphresult. */
		state.result = err;
		if (graphdriver)
			*graphdriver = err;
		return;
	}
	if (graphdriver)
		*graphdriver = state.driver;
	if (graphmode)
		*graphmode = state.graphmode;
	open_device(state.mode->width, state.mode->height, "graphics", 0, 0);
	state.own_w = state.own_h = 0;
}

int initwindow(int width, int height, const char *title, int left, int top)
{
	if (width < 1 || height < 1 || width > 8192 || height > 8192) {
		state.result = grInvalidMode;
		return -1;
	}
	gfx_choose_mode(VGA, VGAHI);
	if (open_device(width, height, title ? title : "graphics", left, top) != 0)
		return -1;
	state.own_w = width;
	state.own_h = height;
	return 0;
}

void closegraph(void)
{
	gfx_shutdown();
}

int graphresult(void)
{
	int r = state.result;
	state.result = grOk;
	return r;
}

const char *grapherrormsg(int errorcode)
{
	switch (errorcode) {
	case grOk: return "No error";
	case grNoInitGraph: return "(BGI) graphics not installed (use initgraph)";
	case grNotDetected: return "Graphics hardware not detected (no X display?)";
	case grInvalidDriver: return "Invalid device driver";
	case grNoLoadMem: return "Not enough memory to load driver";
	case grNoFloodMem: return "Out of memory in flood fill";
	case grInvalidMode: return "Invalid graphics mode for selected driver";
	case grIOerror: return "Graphics I/O error";
	default: return "Graphics error";
	}
}

int getmaxx(void)
{
	return state.open ? state.canvas.width - 1 : GFX_DEFAULT_W - 1;
}

int getmaxy(void)
{
	return state.open ? state.canvas.height - 1 : GFX_DEFAULT_H - 1;
}

int getmaxcolor(void)
{
	return gfx_mode()->maxcolor;
}

void cleardevice(void)
{
	if (!gfx_begin())
		return;
	/*
	 * The whole screen, whatever the viewport clips, and the rows' padding
	 * with it (never shown), so that it is one run of stores.
	 */
	Canvas *c = &state.canvas, all;
	canvas_wrap(&all, c->pixels, c->stride, c->height, c->stride);
	canvas_clear(&all, 0);
	state.cpx = state.cpy = 0;
	gfx_end();
}

void setviewport(int left, int top, int right, int bottom, int clip)
{
	if (!gfx_begin())
		return;
	if (left < 0 || top < 0 || left > right || top > bottom || right >= state.canvas.width ||
	    bottom >= state.canvas.height) {
		state.result = grError;
		return;
	}
	state.view = (Rect){left, top, right + 1, bottom + 1};
	state.view_clip = clip != 0;
	state.ox = left;
	state.oy = top;
	state.cpx = state.cpy = 0;
	gfx_pixel_path();
}

void getviewsettings(struct viewporttype *viewport)
{
	if (!viewport)
		return;
	Rect v = state.open ? state.view : (Rect){0, 0, GFX_DEFAULT_W, GFX_DEFAULT_H};
	*viewport = (struct viewporttype){v.x0, v.y0, v.x1 - 1, v.y1 - 1,
	                                  state.open ? state.view_clip : 1};
}

void clearviewport(void)
{
	if (!gfx_begin())
		return;
	canvas_fill_rect(&state.canvas, state.view, 0);
	state.cpx = state.cpy = 0;
	gfx_end();
}

void setwritemode(int mode)
{
	if (mode != COPY_PUT && mode != XOR_PUT) {
		state.result = grError;
		return;
	}
	state.writemode = mode;
}

void setcolor(int color)
{
	state.color = gfx_color(color);
}

int getcolor(void)
{
	return state.color;
}

void setbkcolor(int color)
{
	/* The palette's entry 0 changes: every background pixel changes with it. */
	if (!gfx_begin()) {
		state.bkcolor = gfx_color(color);
		return;
	}
	state.bkcolor = gfx_color(color);
	gfx_publish_colors();
	gfx_end();
}

int getbkcolor(void)
{
	return state.bkcolor;
}

void moveto(int x, int y)
{
	state.cpx = x;
	state.cpy = y;
}

void moverel(int dx, int dy)
{
	state.cpx = gfx_add(state.cpx, dx);
	state.cpy = gfx_add(state.cpy, dy);
}

int getx(void)
{
	return state.cpx;
}

int gety(void)
{
	return state.cpy;
}

void setlinestyle(int linestyle, unsigned upattern, int thickness)
{
	if (linestyle < SOLID_LINE || linestyle > USERBIT_LINE ||
	    (thickness != NORM_WIDTH && thickness != THICK_WIDTH)) {
		state.result = grError;
		return;
	}
	state.linestyle = linestyle;
	state.upattern = upattern & 0xffffu;
	state.thickness = thickness;
}

/* Borland's 16-bit line patterns, bit 15 the first pixel (Turbo C's, and Free Pascal's Graph's). */
static unsigned bgi_line_bits(void)
{
	switch (state.linestyle) {
	case DOTTED_LINE: return 0xccccu;
	case CENTER_LINE: return 0xfc78u;
	case DASHED_LINE: return 0xf8f8u;
	case USERBIT_LINE: return state.upattern;
	default: return 0xffffu;
	}
}

LinePen gfx_pen(void)
{
	LineStyle s = LINE_SIMPLE;
	unsigned bits = bgi_line_bits();
	if (bits != 0xffffu) {
		/* The core's mask lights step k when bit k is set: Borland's bits reversed. */
		uint32_t mask = 0;
		for (int k = 0; k < 16; k++)
			if (bits & (0x8000u >> k))
				mask |= 1u << k;
		/* A pattern of no bits draws nothing in BGI; the core needs one: the first pixel. */
		s = (LineStyle){LINE_BRESENHAM, mask ? mask : 0x1u, 16, 1};
	}
	/* THICK_WIDTH is three thin lines side by side (lines.c), not a wide pen. */
	return (LinePen){s, 0};
}

void setfillstyle(int pattern, int color)
{
	if (pattern < EMPTY_FILL || pattern > USER_FILL) {
		state.result = grError;
		return;
	}
	state.fillpattern = pattern;
	state.fillcolor = gfx_color(color);
}

void cglab_putpixel_hook(void (*hook)(void *ctx, int x, int y, int color), void *ctx)
{
	state.hook = hook;
	state.hook_ctx = ctx;
}
