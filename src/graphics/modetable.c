/*
 * Borland's drivers and modes (modetable.h): the sizes and colours of
 * Turbo C's table of modes (graphics.h's graphics_modes), the names after
 * Free Pascal's Graph unit, which follows Borland's (cglab-graphics(3)
 * says which names no reference gave).  Also compiled into --check's
 * record library: it includes only graphics.h and its own header, which
 * the build replaces there (modetable.h).
 */

#include <stddef.h>
#include <string.h>

#include "graphics/graphics.h"
#include "graphics/modetable.h"

/* The EGA colour numbers of colours 1..3 in the four-colour modes C0..C3 (palettes 0..3). */
#define C0 {LIGHTGREEN, LIGHTRED, YELLOW}
#define C1 {LIGHTCYAN, LIGHTMAGENTA, WHITE}
#define C2 {GREEN, RED, BROWN}
#define C3 {CYAN, MAGENTA, LIGHTGRAY}

static const GfxMode cga_modes[] = {
	{"320 x 200 CGA C0", 320, 200, 3, C0}, {"320 x 200 CGA C1", 320, 200, 3, C1},
	{"320 x 200 CGA C2", 320, 200, 3, C2}, {"320 x 200 CGA C3", 320, 200, 3, C3},
	{"640 x 200 CGA", 640, 200, 1, {0}},
};
static const GfxMode mcga_modes[] = {
	{"320 x 200 MCGA C0", 320, 200, 3, C0}, {"320 x 200 MCGA C1", 320, 200, 3, C1},
	{"320 x 200 MCGA C2", 320, 200, 3, C2}, {"320 x 200 MCGA C3", 320, 200, 3, C3},
	{"640 x 200 MCGA", 640, 200, 1, {0}},   {"640 x 480 MCGA", 640, 480, 1, {0}},
};
static const GfxMode ega_modes[] = {
	{"640 x 200 EGA", 640, 200, 15, {0}}, {"640 x 350 EGA", 640, 350, 15, {0}},
};
static const GfxMode ega64_modes[] = {
	{"640 x 200 EGA64", 640, 200, 15, {0}}, {"640 x 350 EGA64", 640, 350, 3, {0}},
};
static const GfxMode egamono_modes[] = {{"640 x 350 EGAMONO", 640, 350, 1, {0}}};
static const GfxMode ibm8514_modes[] = {
	{"640 x 480 IBM8514", 640, 480, 255, {0}}, {"1024 x 768 IBM8514", 1024, 768, 255, {0}},
};
static const GfxMode herc_modes[] = {{"720 x 348 HERCULES", 720, 348, 1, {0}}};
static const GfxMode att_modes[] = {
	{"320 x 200 ATT C0", 320, 200, 3, C0}, {"320 x 200 ATT C1", 320, 200, 3, C1},
	{"320 x 200 ATT C2", 320, 200, 3, C2}, {"320 x 200 ATT C3", 320, 200, 3, C3},
	{"640 x 200 ATT", 640, 200, 1, {0}},   {"640 x 400 ATT", 640, 400, 1, {0}},
};
static const GfxMode vga_modes[] = {
	{"640 x 200 VGA", 640, 200, 15, {0}},
	{"640 x 350 VGA", 640, 350, 15, {0}},
	{"640 x 480 VGA", 640, 480, 15, {0}},
};
static const GfxMode pc3270_modes[] = {{"720 x 350 PC3270", 720, 350, 1, {0}}};

static const GfxDriver drivers[] = {
#define MODES(lo, m) lo, (int)(sizeof m / sizeof m[0]), m
	[CGA] = {"CGA", MODES(0, cga_modes)},
	[MCGA] = {"CGA", MODES(0, mcga_modes)},
	[EGA] = {"EGAVGA", MODES(0, ega_modes)},
	[EGA64] = {"EGAVGA", MODES(0, ega64_modes)},
	[EGAMONO] = {"EGAVGA", MODES(EGAMONOHI, egamono_modes)},
	[IBM8514] = {"IBM8514", MODES(0, ibm8514_modes)},
	[HERCMONO] = {"HERC", MODES(0, herc_modes)},
	[ATT400] = {"ATT", MODES(0, att_modes)},
	[VGA] = {"EGAVGA", MODES(0, vga_modes)},
	[PC3270] = {"PC3270", MODES(0, pc3270_modes)},
#undef MODES
};

const GfxDriver *gfx_find_driver(int driver)
{
	return driver >= CGA && driver <= PC3270 ? &drivers[driver] : NULL;
}

const GfxMode *gfx_find_mode(int driver, int mode)
{
	const GfxDriver *d = gfx_find_driver(driver);
	if (!d || mode < d->lo || mode - d->lo >= d->count)
		return NULL;
	return &d->modes[mode - d->lo];
}

int gfx_pick_mode(int *driver, int *mode, const GfxMode **m)
{
	if (*driver == DETECT) {
		*driver = VGA;
		*mode = VGAHI;
	}
	const GfxMode *found = gfx_find_mode(*driver, *mode);
	if (!found)
		return gfx_find_driver(*driver) ? grInvalidMode : grInvalidDriver;
	/* The canvas holds 16 colour numbers: no 256-colour adapter is there to detect. */
	if (found->maxcolor > MAXCOLORS)
		return grNotDetected;
	*m = found;
	return grOk;
}

void gfx_graphmode_size(int driver, int mode, const GfxMode *m, int own_w, int own_h, int *w, int *h)
{
	int own = own_w > 0 && driver == VGA && mode == VGAHI;
	*w = own ? own_w : m->width;
	*h = own ? own_h : m->height;
}

/* The EGA's default palette registers of colour numbers 0..15, as Borland's VGA driver set them. */
static const signed char ega_pal[MAXCOLORS + 1] = {0,  1,  2,  3,  4,  5,  20, 7,
                                                   56, 57, 58, 59, 60, 61, 62, 63};

void gfx_mode_palette(const GfxMode *m, struct palettetype *p)
{
	memcpy(p->colors, ega_pal, sizeof ega_pal);
	p->size = (unsigned char)(m->maxcolor + 1);
	if (m->maxcolor == 1)
		p->colors[1] = ega_pal[WHITE];
	for (int i = 0; i < 3 && m->cga[0]; i++)
		p->colors[i + 1] = ega_pal[m->cga[i]];
}
