#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xresource.h>
#include <X11/Xutil.h>

#include "app/resources.h"
#include "ui/theme.h"
#include "x11/xresources.h"

typedef struct {
	XrmDatabase db;
	const char *name;
} Lookup;

static const char *lookup(void *ctx, const char *resource, const char *class_)
{
	Lookup *l = ctx;
	char name[300], cls[300];
	snprintf(name, sizeof name, "%s.%s", l->name, resource);
	snprintf(cls, sizeof cls, "Cglab.%s", class_);
	char *type = NULL;
	XrmValue v;
	if (!l->db || !XrmGetResource(l->db, name, cls, &type, &v) || !v.addr)
		return NULL;
	return v.addr;
}

static void warn(void *ctx, const char *message)
{
	(void)ctx;
	fprintf(stderr, "cglab: %s\n", message);
}

/* The database: RESOURCE_MANAGER, or ~/.Xdefaults without it, then the -xrm lines. */
static XrmDatabase load(Display *dpy, const Options *o)
{
	XrmInitialize();
	XrmDatabase db = NULL;
	const char *rm = XResourceManagerString(dpy);
	if (rm) {
		db = XrmGetStringDatabase(rm);
	} else {
		const char *home = getenv("HOME");
		char path[4096];
		if (home && snprintf(path, sizeof path, "%s/.Xdefaults", home) < (int)sizeof path)
			db = XrmGetFileDatabase(path);
	}
	for (int i = 0; i < o->nxrm; i++)
		XrmPutLineResource(&db, o->xrm[i]);
	return db;
}

XrmDatabase xresources_apply(Display *dpy, Options *o)
{
	XrmDatabase db = load(dpy, o);
	Lookup l = {.db = db, .name = resource_name(o)};
	resources_apply(o, lookup, &l, warn, NULL);
	char *type = NULL;
	XrmValue dpi;
	const char *xft_dpi = NULL;
	if (db && XrmGetResource(db, "Xft.dpi", "Xft.Dpi", &type, &dpi) && dpi.addr)
		xft_dpi = dpi.addr;
	resources_apply_scale(o, lookup, &l, xft_dpi, warn, NULL);
	return db;
}

/* Parses a colour name with the server's database into 0x00RRGGBB. */
static bool parse_colour(Display *dpy, const char *spec, const char *what, uint32_t *out)
{
	XColor c;
	if (!XParseColor(dpy, DefaultColormap(dpy, DefaultScreen(dpy)), spec, &c)) {
		fprintf(stderr, "cglab: unknown %s colour '%s'; using the default\n", what, spec);
		return false;
	}
	*out = (uint32_t)(c.red >> 8) << 16 | (uint32_t)(c.green >> 8) << 8 | (uint32_t)(c.blue >> 8);
	return true;
}

void xresources_colours(Display *dpy, const Options *o, Recolour *out)
{
	memset(out, 0, sizeof *out);
	uint32_t c;
	if (o->background && parse_colour(dpy, o->background, "background", &c))
		recolour_add(out, THEME_BG, c);
	if (o->foreground && parse_colour(dpy, o->foreground, "foreground", &c)) {
		recolour_add(out, THEME_TEXT, c);
		recolour_add(out, THEME_STATUS_FG, c);
	}
}
