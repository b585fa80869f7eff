#ifndef CGLAB_GRAPHICS_MODETABLE_H
#define CGLAB_GRAPHICS_MODETABLE_H

/*
 * Borland's drivers and their modes: the one table of them (modetable.c),
 * read by the library (modes.c, palette.c) and by --check's record library
 * (src/check/recordlib.c).  The build copies this header and modetable.c
 * into the record library's embedded source (src/graphics/Makefile.inc),
 * which is compiled in the sandbox with graphics.h and nothing else of
 * cglab's: so this header includes nothing, and modetable.c needs only
 * graphics.h's names and the C library.
 */

/*
 * A mode of a Borland driver: getmodename's name, the device's size, the
 * highest colour number, and for a four-colour mode C0..C3 the EGA
 * colours that its colours 1..3 show by default (else zeros).
 */
typedef struct {
	const char *name;
	short width, height;
	unsigned char maxcolor;
	signed char cga[3];
} GfxMode;

/* A driver: its BGI file's name (getdrivername), its lowest mode's number and its modes. */
typedef struct {
	const char *file;
	int lo, count;
	const GfxMode *modes;
} GfxDriver;

/* gfx_find_driver is the driver's entry, or NULL when there is no such driver (DETECT is none). */
const GfxDriver *gfx_find_driver(int driver);

/* gfx_find_mode is the driver's mode, or NULL when there is no such driver or mode. */
const GfxMode *gfx_find_mode(int driver, int mode);

/*
 * gfx_pick_mode is the mode initgraph(driver, mode) opens: DETECT is
 * VGA's VGAHI (driver and mode set to them); grOk and the mode in *m, or
 * Borland's error (grInvalidDriver, grInvalidMode, grNotDetected for a
 * 256-colour mode: the canvas holds 16 colour numbers) and *m untouched.
 */
int gfx_pick_mode(int *driver, int *mode, const GfxMode **m);

/*
 * gfx_graphmode_size writes the size setgraphmode(mode) opens in driver,
 * whose entry is m: the mode's own size, except that after initwindow
 * (own_w x own_h its size; 0 x 0 after initgraph) VGA's VGAHI, which is
 * initwindow's mode, keeps initwindow's size.  The library and --check's
 * record library both ask it, so setgraphmode opens the same size in both.
 */
void gfx_graphmode_size(int driver, int mode, const GfxMode *m, int own_w, int own_h, int *w, int *h);

/*
 * gfx_mode_palette writes the mode's default palette (cglab-graphics(3),
 * palette.c): size maxcolor + 1, every colour's entry the EGA's default
 * register, colour 1 white in a two-colour mode, colours 1..3 the CGA
 * palette's in C0..C3.
 */
struct palettetype; /* graphics.h's */
void gfx_mode_palette(const GfxMode *m, struct palettetype *p);

#endif
