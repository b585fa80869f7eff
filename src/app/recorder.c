#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "app/recorder.h"

/* Appends printf-formatted text to out[*used..len). */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static void put(char *out, size_t len, size_t *used, const char *fmt, ...);

static void put(char *out, size_t len, size_t *used, const char *fmt, ...)
{
	if (*used >= len)
		return;
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(out + *used, len - *used, fmt, ap);
	va_end(ap);
	if (n > 0)
		*used = *used + (size_t)n < len ? *used + (size_t)n : len;
}

static void put_key(char *out, size_t len, size_t *used, unsigned key, unsigned mods)
{
	char name[32];
	if (!key_name(key, name, sizeof name))
		return;
	put(out, len, used, "key %s%s%s\n", mods & MOD_CTRL ? "ctrl+" : "",
	    mods & MOD_ALT ? "alt+" : "", name);
}

void recorder_start(Recorder *r, const App *app, char *out, size_t len)
{
	memset(r, 0, sizeof *r);
	size_t used = 0;
	int w, h;
	app_size(app, &w, &h);
	const Lab *lab = app_lab(app);
	out[0] = 0;
	put(out, len, &used,
	    "# A cglab session, recorded with --record.  Replay it with\n"
	    "#   cglab --render %s --script FILE -o out.png\n",
	    lab ? lab->name : "LAB");
	put(out, len, &used, "resize %d %d\n", w, h);
	if (lab)
		put_key(out, len, &used, KEY_F(lab->number + 1), 0);
	else
		put_key(out, len, &used, KEY_HOME, 0);
}

static void flush_motion(Recorder *r, char *out, size_t len, size_t *used)
{
	if (r->pending)
		put(out, len, used, "motion %d %d\n", r->px, r->py);
	r->pending = false;
}

/* Writes a menu choice by its label, or by its key when an earlier entry has the same label. */
static void put_menu(const App *app, int id, char *out, size_t len, size_t *used)
{
	size_t n;
	const MenuEntry *e = app_menu(app, &n);
	if (id < 0 || (size_t)id >= n || !e[id].label)
		return;
	unsigned key, mods;
	if (app_menu_find(app, e[id].label) == id)
		put(out, len, used, "menu %s\n", e[id].label);
	else if (app_menu_key(app, id, &key, &mods))
		put_key(out, len, used, key, mods);
}

void recorder_event(Recorder *r, const App *app, const Event *ev, char *out, size_t len,
                    size_t *own)
{
	size_t used = 0;
	out[0] = 0;
	*own = 0;
	r->asked = app_quit_asked(app);
	if (ev->type == EV_MOTION && r->buttons == 0) {
		r->pending = true;
		r->px = ev->x;
		r->py = ev->y;
		return;
	}
	flush_motion(r, out, len, &used);
	*own = used;
	switch (ev->type) {
	case EV_MOTION:
		put(out, len, &used, "motion %d %d\n", ev->x, ev->y);
		break;
	case EV_PRESS:
	case EV_RELEASE:
		if (ev->button < 1 || ev->button > 5)
			break;
		if (ev->type == EV_PRESS)
			r->buttons |= 1 << (ev->button - 1);
		else
			r->buttons &= ~(1 << (ev->button - 1));
		put(out, len, &used, "%s %d %d %d\n", ev->type == EV_PRESS ? "press" : "release",
		    ev->button, ev->x, ev->y);
		break;
	case EV_KEY:
		put_key(out, len, &used, ev->key, ev->mods);
		break;
	case EV_MENU:
		put_menu(app, ev->id, out, len, &used);
		break;
	case EV_RESIZE:
		put(out, len, &used, "resize %d %d\n", ev->width, ev->height);
		break;
	case EV_TICK:
		put(out, len, &used, "tick %u\n", ev->ms);
		break;
	}
}

void recorder_drop_quit(const Recorder *r, const App *app, char *out, size_t own)
{
	if (app_quit_requested(app) || (app_quit_asked(app) && !r->asked))
		out[own] = 0;
}

void recorder_finish(Recorder *r, char *out, size_t len)
{
	size_t used = 0;
	out[0] = 0;
	flush_motion(r, out, len, &used);
}
