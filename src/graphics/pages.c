/*
 * Two pages, as students use them for double buffering: drawing goes to
 * the active page (setactivepage), the window shows and the headless run
 * writes the visual page (setvisualpage), and the two are chosen apart.
 * As in Borland's, a page keeps its pixels while the other is active or
 * shown, cleardevice and clearviewport clear the active page only, and the
 * settings (colours, viewport, current position) belong to the device, not
 * to a page.  Every mode has two pages here (Turbo C's VGAHI had one).
 *
 * Page 1 starts blank, allocated when a program first names it.  The
 * window thread reads the visual page: setvisualpage stores the number
 * (release) after the page exists, and the thread loads it (acquire) in
 * gfx_to_rgb, so it never sees a page being allocated.
 */

#include "graphics/gfx.h"
#include "graphics/graphics.h"

enum { GFX_PAGES = 2 };

void gfx_pages_open(void)
{
	Gfx *g = gfx();
	g->canvas = g->pages[0];
	g->active = 0;
	atomic_store_explicit(&g->visual, 0, memory_order_release);
}

void gfx_pages_free(void)
{
	Gfx *g = gfx();
	for (int p = 0; p < GFX_PAGES; p++)
		canvas_free(&g->pages[p]);
	g->canvas = g->pages[0];
	g->active = 0;
	atomic_store_explicit(&g->visual, 0, memory_order_release);
}

const Canvas *gfx_visual_page(void)
{
	Gfx *g = gfx();
	return &g->pages[atomic_load_explicit(&g->visual, memory_order_acquire)];
}

/*
 * Whether page exists after the call: a number other than 0 and 1 is
 * grError, and page 1 is allocated (blank) the first time it is named.
 */
static bool page_ready(int page)
{
	Gfx *g = gfx();
	if (!gfx_begin())
		return false;
	if (page < 0 || page >= GFX_PAGES) {
		g->result = grError;
		return false;
	}
	if (!g->pages[page].pixels &&
	    !canvas_new_window(&g->pages[page], g->pages[0].width, g->pages[0].height)) {
		g->result = grNoLoadMem;
		return false;
	}
	return true;
}

void setactivepage(int page)
{
	Gfx *g = gfx();
	if (!page_ready(page))
		return;
	g->active = page;
	g->canvas = g->pages[page];
	gfx_pixel_path();
}

void setvisualpage(int page)
{
	Gfx *g = gfx();
	if (!page_ready(page))
		return;
	atomic_store_explicit(&g->visual, page, memory_order_release);
	gfx_end();
}
