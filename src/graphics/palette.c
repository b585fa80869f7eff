/*
 * The palette of a VGA in its 16-colour modes: each colour number 0..15
 * names a DAC register (setpalette, setallpalette), and each of the 256
 * DAC registers holds an RGB colour (setrgbpalette).  By default
 * registers 0..63 hold the EGA's 64 colours, whose 6-bit number is
 * rgbRGB (the capitals 2/3 of full intensity, the small letters 1/3), and
 * the colour numbers name the EGA's default registers 0, 1, 2, 3, 4, 5,
 * 20 (brown), 7, 56..63, as Borland's VGA driver set them.
 *
 * A mode of fewer colours has getmaxcolor + 1 palette entries: colour 1
 * of a two-colour mode is white, colours 1..3 of a C0..C3 mode are its
 * CGA palette's (C0 light green, light red, yellow; C1 light cyan, light
 * magenta, white; C2 green, red, brown; C3 cyan, magenta, light grey),
 * and the other four-colour mode (EGA64HI) has the EGA's first four.
 */

#include <string.h>

#include "graphics/gfx.h"
#include "graphics/graphics.h"

/* The mode's default palette, in colors[0..size - 1] (entries beyond it the EGA's). */
static void mode_palette(struct palettetype *p)
{
	gfx_mode_palette(gfx_mode(), p);
}

static int palette_size(void)
{
	return gfx_mode()->maxcolor + 1;
}

/* The EGA's colour c (0..63): rgbRGB. */
static uint32_t ega_rgb(int c)
{
	unsigned r = 0xaau * ((c >> 2) & 1) + 0x55u * ((c >> 5) & 1);
	unsigned g = 0xaau * ((c >> 1) & 1) + 0x55u * ((c >> 4) & 1);
	unsigned b = 0xaau * (c & 1) + 0x55u * ((c >> 3) & 1);
	return rgb(r, g, b);
}

void gfx_palette_defaults(void)
{
	Gfx *g = gfx();
	struct palettetype def;
	mode_palette(&def);
	memcpy(g->pal, def.colors, sizeof g->pal);
	for (int i = 0; i < 256; i++)
		g->dac[i] = i < 64 ? ega_rgb(i) : 0;
}

/* The palette changes what every pixel of its colours shows, at once. */
static void palette_changed(void)
{
	gfx_publish_colors();
	if (gfx_begin())
		gfx_end();
}

void setpalette(int colornum, int color)
{
	if (colornum < 0 || colornum >= palette_size() || color < 0 || color > 63) {
		gfx()->result = grError;
		return;
	}
	gfx()->pal[colornum] = (signed char)color;
	palette_changed();
}

void setallpalette(const struct palettetype *palette)
{
	if (!palette)
		return;
	/* Entries of -1 stay as they are; the size is the mode's, whatever the struct says. */
	for (int i = 0; i < palette_size(); i++)
		if (palette->colors[i] >= 0)
			gfx()->pal[i] = (signed char)(palette->colors[i] & 63);
	palette_changed();
}

void getpalette(struct palettetype *palette)
{
	if (!palette)
		return;
	memset(palette->colors, 0, sizeof palette->colors);
	palette->size = (unsigned char)palette_size();
	memcpy(palette->colors, gfx()->pal, (size_t)palette->size);
}

struct palettetype *getdefaultpalette(void)
{
	static struct palettetype def;
	mode_palette(&def);
	return &def;
}

int getpalettesize(void)
{
	return palette_size();
}

/* Each component's top six bits of its lower byte, as the VGA's DAC takes them, widened to 8. */
static unsigned dac_level(int v)
{
	unsigned six = ((unsigned)v & 0xffu) >> 2;
	return (six << 2) | (six >> 4);
}

void setrgbpalette(int colornum, int red, int green, int blue)
{
	if (colornum < 0 || colornum > 255) {
		gfx()->result = grError;
		return;
	}
	gfx()->dac[colornum] = rgb(dac_level(red), dac_level(green), dac_level(blue));
	palette_changed();
}
