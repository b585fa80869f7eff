#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "labs/lab.h"
#include "app/number.h"
#include "app/resources.h"
#include "app/uiscale.h"

const char *resource_name(const Options *o)
{
	if (o->name && *o->name)
		return o->name;
	const char *env = getenv("RESOURCE_NAME");
	return env && *env ? env : "cglab";
}

static void warnf(ResourceWarn warn, void *ctx, const Options *o, const char *resource,
                  const char *value, const char *expected, const char *fallback)
{
	char msg[512];
	snprintf(msg, sizeof msg, "resource %s.%s: bad value '%s' (expected %s); using %s",
	         resource_name(o), resource, value, expected, fallback);
	warn(ctx, msg);
}

/*
 * A Boolean resource as Xt's String-to-Boolean converter reads it: true,
 * yes, on or 1; false, no, off or 0; in any case.  Anything else is refused
 * and leaves *out as it was.
 */
static bool parse_boolean(const char *v, bool *out)
{
	static const char *const words[][2] = {{"true", "false"}, {"yes", "no"}, {"on", "off"}, {"1", "0"}};
	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		for (int no = 0; no < 2; no++)
			if (!strcasecmp(v, words[i][no])) {
				*out = !no;
				return true;
			}
	return false;
}

#define BOOLEAN_WORDS "true or false (yes, no, on, off, 1, 0)"

void resources_apply(Options *o, ResourceLookup lookup, void *lookup_ctx, ResourceWarn warn,
                     void *warn_ctx)
{
	const char *v;
	if (!o->lab && (v = lookup(lookup_ctx, "lab", "Lab")) != NULL) {
		if (lab_find(v))
			o->lab = v;
		else
			warnf(warn, warn_ctx, o, "lab", v, "a lab as cglab --list names it, or its number",
			      "the home screen");
	}
	if (!o->fps_given && (v = lookup(lookup_ctx, "fps", "Fps")) != NULL) {
		long fps;
		if (parse_whole(v, 1, MAX_FPS, &fps))
			o->fps = (int)fps;
		else
			warnf(warn, warn_ctx, o, "fps", v, "a whole number from 1 to 240", "60");
	}
	if (!o->theme_given && (v = lookup(lookup_ctx, "theme", "Theme")) != NULL) {
		if (!strcmp(v, "dark") || !strcmp(v, "light"))
			o->light = !strcmp(v, "light");
		else
			warnf(warn, warn_ctx, o, "theme", v, "dark or light", "dark");
	} else if (!o->theme_given && (v = lookup(lookup_ctx, "reverseVideo", "ReverseVideo")) != NULL) {
		/* Xt's reverseVideo, as -rv: the light theme; theme, when set too, wins. */
		if (!parse_boolean(v, &o->light))
			warnf(warn, warn_ctx, o, "reverseVideo", v, BOOLEAN_WORDS, "false");
	}
	if (!o->title)
		o->title = lookup(lookup_ctx, "title", "Title");
	if (!o->iconic && (v = lookup(lookup_ctx, "iconic", "Iconic")) != NULL &&
	    !parse_boolean(v, &o->iconic))
		warnf(warn, warn_ctx, o, "iconic", v, BOOLEAN_WORDS, "false");
	if (!o->foreground)
		o->foreground = lookup(lookup_ctx, "foreground", "Foreground");
	if (!o->background)
		o->background = lookup(lookup_ctx, "background", "Background");
}

void resources_apply_scale(Options *o, ResourceLookup lookup, void *lookup_ctx,
                           const char *xft_dpi, ResourceWarn warn, void *warn_ctx)
{
	if (o->scale_given)
		return;
	const char *v = lookup(lookup_ctx, "scale", "Scale");
	long scale;
	if (v && parse_whole(v, 1, MAX_SCALE, &scale)) {
		o->scale = (int)scale;
		o->scale_given = true;
		return;
	}
	if (v)
		warnf(warn, warn_ctx, o, "scale", v, "a whole number from 1 to 8",
		      xft_dpi ? "the scale of Xft.dpi" : "1");
	int s = 1;
	if (xft_dpi && !uiscale_from_dpi(xft_dpi, &s)) {
		char msg[512];
		snprintf(msg, sizeof msg,
		         "resource Xft.dpi: bad value '%s' (expected a positive number); using scale 1",
		         xft_dpi);
		warn(warn_ctx, msg);
		s = 1;
	}
	o->scale = s;
}
