#ifndef CGLAB_XRESOURCES_H
#define CGLAB_XRESOURCES_H

/*
 * The X resource database as Xt builds it, for the few resources cglab has
 * (app/resources.h): the server's RESOURCE_MANAGER property (what xrdb
 * loads), or ~/.Xdefaults when the property is absent, then each -xrm line
 * over it; -fg, -bg and the long options win over both.
 */

#include <stdint.h>
#include <X11/Xlib.h>
#include <X11/Xresource.h>

#include "app/options.h"
#include "app/recolour.h"

/*
 * xresources_apply fills o from the database where the command line left a
 * value unset, with one line on stderr for each bad value.  The strings put
 * into o live in the returned database: XrmDestroyDatabase it after use.
 */
XrmDatabase xresources_apply(Display *dpy, Options *o);

/*
 * xresources_colours turns o's foreground and background (X colour names or
 * specifications, parsed by the server's colour database) into a colour
 * map for the shell; an unknown colour is one warning and the default.
 */
void xresources_colours(Display *dpy, const Options *o, Recolour *out);

#endif
