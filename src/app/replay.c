#include <stdio.h>

#include "app/replay.h"

typedef struct {
	App *app;
	int x, y;
	bool known;   /* the pointer position has been set */
	int buttons;  /* bit b-1 set while button b is held */
} Pointer;

static int lowest_button(int mask)
{
	for (int b = 1; b <= 5; b++)
		if (mask & (1 << (b - 1)))
			return b;
	return 0;
}

static void travel(Pointer *p, int x, int y)
{
	if (p->known && p->x == x && p->y == y)
		return;
	p->x = x;
	p->y = y;
	p->known = true;
	app_event(p->app, &(Event){.type = EV_MOTION, .x = x, .y = y,
	                           .button = lowest_button(p->buttons)});
}

static void button(Pointer *p, EventType type, int b, int x, int y)
{
	travel(p, x, y);
	if (type == EV_PRESS)
		p->buttons |= 1 << (b - 1);
	else
		p->buttons &= ~(1 << (b - 1));
	app_event(p->app, &(Event){.type = type, .x = x, .y = y, .button = b});
}

/* Carries out one step; false (the message, without the line, in err) if it cannot be. */
static bool replay_step(void *ctx, const ScriptStep *st, char *err, size_t errlen)
{
	Pointer *p = ctx;
	App *a = p->app;
	const Event e = script_event(st), *ev = &e;
	switch (st->kind) {
	case STEP_CLICK:
		button(p, EV_PRESS, ev->button, ev->x, ev->y);
		button(p, EV_RELEASE, ev->button, ev->x, ev->y);
		break;
	case STEP_MENU: {
		int idx = app_menu_find(a, st->label);
		if (idx < 0) {
			snprintf(err, errlen, "no menu item '%s' here (see the menu or --help)", st->label);
			return false;
		}
		app_event(a, &(Event){.type = EV_MENU, .id = idx});
		break;
	}
	case STEP_EXERCISE:
		if (!app_pose_exercise(a, st->a, st->b, err, errlen))
			return false;
		break;
	case STEP_EVENT:
		if (ev->type == EV_PRESS || ev->type == EV_RELEASE)
			button(p, ev->type, ev->button, ev->x, ev->y);
		else if (ev->type == EV_MOTION)
			travel(p, ev->x, ev->y);
		else
			app_event(a, ev);
		break;
	case STEP_NONE:
		break;
	}
	const char *why = app_take_refusal(a);
	if (why) {
		snprintf(err, errlen, "%s", why);
		return false;
	}
	return true;
}

bool replay_script(App *a, const Script *s, char *err, size_t errlen)
{
	Pointer p = {.app = a};
	char msg[256];
	for (size_t i = 0; i < s->n; i++)
		if (!replay_step(&p, &s->steps[i], msg, sizeof msg)) {
			snprintf(err, errlen, "%d: %s", s->steps[i].line, msg);
			return false;
		}
	return true;
}

ScriptStatus replay_script_file(App *a, ScriptFile *sf, char *err, size_t errlen)
{
	Pointer p = {.app = a};
	return script_file_replay(sf, replay_step, &p, err, errlen);
}
