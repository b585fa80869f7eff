/*
 * Drivers and modes as Borland's BGI names them.  cglab has one device,
 * the window (or the headless picture) opened by initgraph or initwindow,
 * so every driver is reported as the VGA and every mode as VGAHI; the
 * mode calls keep Borland's contracts (ranges, names, errors) and
 * setgraphmode clears the screen and restores the defaults, as BGI did.
 */

#include "graphics/gfx.h"
#include "graphics/graphics.h"
#include "graphics/xwin.h"

void detectgraph(int *graphdriver, int *graphmode)
{
	if (graphdriver)
		*graphdriver = VGA;
	if (graphmode)
		*graphmode = VGAHI;
}

const char *getdrivername(void)
{
	return "EGAVGA";
}

const char *getmodename(int mode_number)
{
	switch (mode_number) {
	case VGALO: return "640 x 200 VGA";
	case VGAMED: return "640 x 350 VGA";
	case VGAHI: return "640 x 480 VGA";
	default: return "Invalid mode";
	}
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
	return VGAHI;
}

void getmoderange(int graphdriver, int *lomode, int *himode)
{
	/* Borland's modes of each driver (graphics.h's graphics_modes of Turbo C 3.0). */
	static const signed char hi[] = {[CGA] = 4, [MCGA] = 5, [EGA] = 1, [EGA64] = 1,
	                                 [EGAMONO] = 3, [IBM8514] = 1, [HERCMONO] = 0,
	                                 [ATT400] = 5, [VGA] = 2, [PC3270] = 0};
	int lo = -1, h = -1;
	if (graphdriver == DETECT || graphdriver == -128 /* CURRENT_DRIVER */)
		graphdriver = VGA;
	if (graphdriver >= CGA && graphdriver <= PC3270) {
		lo = graphdriver == EGAMONO ? 3 : 0;
		h = hi[graphdriver];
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
	if (mode < VGALO || mode > VGAHI) {
		g->result = grInvalidMode;
		return;
	}
	if (!gfx_begin())
		return;
	g->text_mode = false;
	g->graphmode = mode;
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
