#include <string.h>

#include "labs/lab.h"

static const Lab *const registry[] = {
	&lab_primitives,
	&lab_lines,
	&lab_circles,
	&lab_fill,
	&lab_clipping,
	&lab_transform,
	&lab_curves,
	&lab_anim,
};

size_t lab_count(void)
{
	return sizeof registry / sizeof registry[0];
}

const Lab *lab_at(size_t i)
{
	return i < lab_count() ? registry[i] : NULL;
}

const Lab *lab_find(const char *name)
{
	for (size_t i = 0; i < lab_count(); i++) {
		char num[4] = {(char)('0' + registry[i]->number), 0};
		if (strcmp(name, registry[i]->name) == 0 || strcmp(name, num) == 0)
			return registry[i];
	}
	return NULL;
}

const Lab *lab_posing(int algo)
{
	for (size_t i = 0; i < lab_count(); i++)
		if (algo >= 0 && algo < 32 && registry[i]->pose && (registry[i]->poses >> algo & 1u))
			return registry[i];
	return NULL;
}

bool lab_event(const Lab *l, void *self, const Event *ev)
{
	switch (ev->type) {
	case EV_PRESS: return ev->button == 1 && l->press && l->press(self, ev->x, ev->y);
	case EV_RELEASE: return ev->button == 1 && l->release && l->release(self, ev->x, ev->y);
	case EV_MOTION: return l->motion && l->motion(self, ev->x, ev->y);
	case EV_KEY: return l->key && l->key(self, ev->key, ev->mods);
	case EV_TICK: return l->tick && l->tick(self, ev->ms, ev->wall);
	case EV_RESIZE: return l->resize && l->resize(self, ev->width, ev->height);
	case EV_MENU: break; /* the shell's: choices reach labs through their table */
	}
	return false;
}

bool lab_view_motion(void *self, int x, int y)
{
	LabView *v = self;
	v->pointer = (Point){x, y};
	return true;
}

bool lab_view_resize(void *self, int width, int height)
{
	LabView *v = self;
	v->width = width;
	v->height = height;
	return true;
}
