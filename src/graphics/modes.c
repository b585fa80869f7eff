/*
 * Drivers and modes as Borland's BGI names them (their table is
 * modetable.c's).  cglab has one device,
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
#include "graphics/vclock.h"
#include "graphics/xwin.h"

const GfxMode *gfx_mode(void)
{
	const GfxMode *m = gfx()->mode;
	return m ? m : gfx_find_mode(VGA, VGAHI);
}

int gfx_choose_mode(int driver, int mode)
{
	const GfxMode *m;
	int err = gfx_pick_mode(&driver, &mode, &m);
	if (err != grOk)
		return err;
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
	const GfxDriver *d = gfx_find_driver(gfx()->driver);
	return (d ? d : gfx_find_driver(VGA))->file;
}

const char *getmodename(int mode_number)
{
	const GfxMode *m = gfx_find_mode(gfx()->driver ? gfx()->driver : VGA, mode_number);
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
	const GfxDriver *d = gfx_find_driver(gfx()->driver ? gfx()->driver : VGA);
	return d->lo + d->count - 1;
}

void getmoderange(int graphdriver, int *lomode, int *himode)
{
	int lo = -1, h = -1;
	if (graphdriver == CURRENT_DRIVER)
		graphdriver = gfx()->driver;
	if (graphdriver == DETECT)
		graphdriver = VGA;
	const GfxDriver *d = gfx_find_driver(graphdriver);
	if (d) {
		lo = d->lo;
		h = lo + d->count - 1;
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
	const GfxMode *m = gfx_find_mode(g->driver, mode);
	if (!m) {
		g->result = grInvalidMode;
		return;
	}
	int w, h;
	gfx_graphmode_size(g->driver, mode, m, g->own_w, g->own_h, &w, &h);
	if (gfx_new_screen(w, h) != 0)
		return;
	g->text_mode = false;
	g->graphmode = mode;
	g->mode = m;
	gfx_defaults();
	cleardevice();
	/* Only now a window opens: it never presents what was drawn on the text screen. */
	gfx_show_screen();
}

void restorecrtmode(void)
{
	/*
	 * Back to the text screen, which is the terminal, there all along
	 * (conio.h writes to it in either mode): until setgraphmode, getch
	 * and kbhit read the terminal's keys, not the window's or the
	 * headless clock's.  The window closes, as the graphics screen went
	 * away (its last picture presented first); headless, the picture is
	 * shown as a frame now and not again until setgraphmode (no delay
	 * makes it one, vclock.h).  The canvas stays, drawn on unseen; setgraphmode
	 * shows it again (cleared) in a new window.
	 */
	Gfx *g = gfx();
	if (!g->open || g->text_mode)
		return;
	if (g->headless)
		vclock_show();
	else if (xwin_close())
		g->window_closed = true;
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

/* This and gettextsettings are alike in shape to fillstyle.c's
 * getfillsettings, on purpose: each of BGI's get*settings copies the state
 * into its own struct. */
void getlinesettings(struct linesettingstype *lineinfo)
{
	Gfx *g = gfx();
	if (!lineinfo)
		return;
	lineinfo->linestyle = g->linestyle;
	lineinfo->upattern = g->upattern;
	lineinfo->thickness = g->thickness;
}

/* Alike in shape to getlinesettings, on purpose (see there). */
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
