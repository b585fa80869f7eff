/*
 * Drivers and modes as Borland's BGI names them.  cglab has one device,
 * the window (or the headless picture) opened by initgraph or initwindow;
 * initgraph gives it the size of the mode asked for (DETECT: the VGA's
 * VGAHI), and the mode fixes the colours: getmaxcolor, getpalettesize and
 * the default palette follow it, as the sizes and colours of Turbo C's
 * table of modes (graphics.h's graphics_modes) give them.  The mode calls
 * keep Borland's contracts (ranges, names, errors), and setgraphmode
 * clears the screen and restores the defaults, as BGI did.
 */

#include <stddef.h>

#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/xwin.h"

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

/* Each driver: its BGI file's name (getdrivername), its lowest mode's number and its modes. */
static const struct {
	const char *file;
	int lo, count;
	const GfxMode *modes;
} drivers[] = {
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

/* find_mode is the driver's mode, or NULL when there is no such driver or mode. */
static const GfxMode *find_mode(int driver, int mode)
{
	if (driver < CGA || driver > PC3270)
		return NULL;
	int i = mode - drivers[driver].lo;
	if (mode < drivers[driver].lo || i >= drivers[driver].count)
		return NULL;
	return &drivers[driver].modes[i];
}

const GfxMode *gfx_mode(void)
{
	const GfxMode *m = gfx()->mode;
	return m ? m : &vga_modes[VGAHI];
}

int gfx_choose_mode(int driver, int mode)
{
	if (driver == DETECT) {
		driver = VGA;
		mode = VGAHI;
	}
	const GfxMode *m = find_mode(driver, mode);
	if (!m)
		return driver >= CGA && driver <= PC3270 ? grInvalidMode : grInvalidDriver;
	/* The canvas holds 16 colour numbers: no 256-colour adapter is there to detect. */
	if (m->maxcolor > 15)
		return grNotDetected;
	Gfx *g = gfx();
	g->driver = driver;
	g->graphmode = mode;
	g->mode = m;
	return grOk;
}

void detectgraph(int *graphdriver, int *graphmode)
{
	if (graphdriver)
		*graphdriver = VGA;
	if (graphmode)
		*graphmode = VGAHI;
}

const char *getdrivername(void)
{
	int d = gfx()->driver;
	return d >= CGA && d <= PC3270 ? drivers[d].file : drivers[VGA].file;
}

const char *getmodename(int mode_number)
{
	const GfxMode *m = find_mode(gfx()->driver ? gfx()->driver : VGA, mode_number);
	return m ? m->name : "Invalid mode";
}

int getgraphmode(void)
{
	Gfx *g = gfx();
	if (!g->open) {
		g->result = grNoInitGraph;
		return grNoInitGraph;
	}
	return g->graphmode;
}

int getmaxmode(void)
{
	int d = gfx()->driver ? gfx()->driver : VGA;
	return drivers[d].lo + drivers[d].count - 1;
}

void getmoderange(int graphdriver, int *lomode, int *himode)
{
	int lo = -1, h = -1;
	if (graphdriver == CURRENT_DRIVER)
		graphdriver = gfx()->driver;
	if (graphdriver == DETECT)
		graphdriver = VGA;
	if (graphdriver >= CGA && graphdriver <= PC3270) {
		lo = drivers[graphdriver].lo;
		h = lo + drivers[graphdriver].count - 1;
	} else {
		gfx()->result = grInvalidDriver;
	}
	if (lomode)
		*lomode = lo;
	if (himode)
		*himode = h;
}

void setgraphmode(int mode)
{
	Gfx *g = gfx();
	if (!gfx_begin())
		return;
	const GfxMode *m = find_mode(g->driver, mode);
	if (!m) {
		g->result = grInvalidMode;
		return;
	}
	g->text_mode = false;
	g->graphmode = mode;
	g->mode = m;
	gfx_defaults();
	cleardevice();
}

void restorecrtmode(void)
{
	/*
	 * Back to the text screen, which is the terminal, there all along
	 * (conio.h writes to it in either mode): until setgraphmode, getch
	 * and kbhit read the terminal's keys, not the window's or the
	 * headless clock's.  The window stays, shown as it was.
	 */
	Gfx *g = gfx();
	if (!g->open)
		return;
	if (!g->headless)
		xwin_flush();
	g->text_mode = true;
}

void graphdefaults(void)
{
	if (!gfx()->open)
		return;
	gfx_defaults();
	if (gfx_begin())
		gfx_end();
}

void setaspectratio(int xasp, int yasp)
{
	Gfx *g = gfx();
	if (xasp <= 0 || yasp <= 0) {
		g->result = grError;
		return;
	}
	g->xasp = xasp;
	g->yasp = yasp;
}

void getaspectratio(int *xasp, int *yasp)
{
	Gfx *g = gfx();
	if (xasp)
		*xasp = g->xasp ? g->xasp : 10000;
	if (yasp)
		*yasp = g->yasp ? g->yasp : 10000;
}

void getlinesettings(struct linesettingstype *lineinfo)
{
	Gfx *g = gfx();
	if (!lineinfo)
		return;
	lineinfo->linestyle = g->linestyle;
	lineinfo->upattern = g->upattern;
	lineinfo->thickness = g->thickness;
}

void gettextsettings(struct textsettingstype *texttypeinfo)
{
	Gfx *g = gfx();
	if (!texttypeinfo)
		return;
	texttypeinfo->font = g->font;
	texttypeinfo->direction = g->direction;
	texttypeinfo->charsize = g->charsize;
	texttypeinfo->horiz = g->hjust;
	texttypeinfo->vert = g->vjust;
}
