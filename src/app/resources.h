#ifndef CGLAB_RESOURCES_H
#define CGLAB_RESOURCES_H

/*
 * X resources, as Xt programs read them: NAME.RESOURCE (class
 * Cglab.Resource), where NAME is -name, else $RESOURCE_NAME, else "cglab".
 *
 *   cglab.lab         the lab to start in (a name or number; --lab wins)
 *   cglab.fps         animation frames a second, 1..240 (--fps wins)
 *   cglab.theme       the colour theme: dark or light (--theme wins)
 *   cglab.foreground  the shell's ink (-fg wins): an X colour name
 *   cglab.background  the canvas background (-bg wins)
 *   cglab.scale       the interface scale, 1..8 (-scale wins); without it,
 *                     Xft.dpi (the desktop's font resolution) chooses it
 *                     (uiscale.h: 192 dpi gives 2)
 *
 * The database lookup is the frontend's (Xrm); this part is pure: it
 * validates each value, lets the command line win, and reports an unknown
 * or malformed value once, keeping the default.
 */

#include "app/options.h"

/* Reads one resource ("lab") from the database; NULL if it is not set. */
typedef const char *(*ResourceLookup)(void *ctx, const char *resource, const char *class_);

/* Receives one warning line (without "cglab: " and the newline). */
typedef void (*ResourceWarn)(void *ctx, const char *message);

/* resource_name is the NAME above for o. */
const char *resource_name(const Options *o);

/*
 * resources_apply fills o's lab, fps, theme (or reverseVideo), foreground,
 * background, title and iconic from the resources where the command line did
 * not set them.  A string it sets points into the lookup's database, which
 * must outlive o.
 */
void resources_apply(Options *o, ResourceLookup lookup, void *lookup_ctx, ResourceWarn warn,
                     void *warn_ctx);

/*
 * resources_apply_scale sets o's scale where -scale did not: from the
 * cglab.scale resource, else from xft_dpi (the Xft.dpi resource, or NULL),
 * else 1.  A bad value of either is one warning, then the next source.
 */
void resources_apply_scale(Options *o, ResourceLookup lookup, void *lookup_ctx,
                           const char *xft_dpi, ResourceWarn warn, void *warn_ctx);

#endif
