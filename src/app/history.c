#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/history.h"
#include "cglab/exercise.h"
#include "ui/grow.h"

/* The bound history.h states: an entry is at most 64 bytes (C99 has no _Static_assert). */
typedef char history_entry_fits_in_64_bytes[sizeof(Input) <= 64 ? 1 : -1];

void history_start(History *h, int width, int height, size_t max)
{
	if (max == 0 || max > HISTORY_MAX_ENTRIES)
		max = HISTORY_MAX_ENTRIES;
	*h = (History){.max = max, .width = width, .height = height};
}

void history_free(History *h)
{
	free(h->log);
	free(h->redo);
	*h = (History){0};
}

/* Carries out in on the lab; true when the picture changed. */
static bool apply(const Lab *lab, void *state, const Input *in)
{
	switch (in->kind) {
	case INPUT_EVENT:
		return lab_event(lab, state, &in->ev);
	case INPUT_CHOICE:
		choice_apply(&lab->menu[in->choice], state);
		return true;
	case INPUT_CLEAR:
		return lab->clear(state);
	case INPUT_POSE: {
		ExerciseTask t;
		exercise_generate((ExerciseAlgo)in->choice, (uint64_t)in->ev.id, &t);
		lab->pose(state, &t); /* false: out of memory, and the lab is as Clear leaves it */
		return true;
	}
	}
	return false;
}

/* Where in left the work: Clear and a pose always complete an action, otherwise the lab says. */
static LabProgress progress(const Lab *lab, void *state, const Input *in)
{
	LabProgress p = lab->progress ? lab->progress(state) : LAB_SETTLED;
	return in->kind == INPUT_CLEAR || in->kind == INPUT_POSE ? LAB_COMPLETED : p;
}

/* Input that only follows what was done: motion, time, a release, a resize. */
static bool passive(const Input *in)
{
	return in->kind == INPUT_EVENT && in->ev.type != EV_PRESS && in->ev.type != EV_KEY;
}

/* The inputs an entry stands for. */
static size_t times(const Input *in)
{
	return (size_t)in->repeats + 1;
}

static bool is_tick(const Input *in)
{
	return in->kind == INPUT_EVENT && in->ev.type == EV_TICK;
}

/* How many times a replay feeds the entry in: a run of ticks once, as one tick of their total. */
static size_t feeds(const Input *in)
{
	return is_tick(in) ? 1 : times(in);
}

/* Whether a and b are the same input with the same result (repeats aside). */
static bool same_input(const Input *a, const Input *b)
{
	if (a->kind != b->kind || a->choice != b->choice || a->progress != b->progress)
		return false;
	const Event *x = &a->ev, *y = &b->ev;
	if (a->kind == INPUT_POSE)
		return x->id == y->id;
	return a->kind != INPUT_EVENT ||
	       (x->type == y->type && x->x == y->x && x->y == y->y && x->button == y->button &&
	        x->key == y->key && x->mods == y->mods && x->id == y->id && x->width == y->width &&
	        x->height == y->height && x->ms == y->ms && x->wall == y->wall);
}

/*
 * Whether in, fed right after the entry last, joins it.  Ticks join ticks
 * of any length with the same result, unless they completed an action
 * (each is then one to undo) or their total would not fit; other input
 * joins the same input.  No entry stands for more than 2^32 inputs.
 */
static bool joins(const Input *last, const Input *in)
{
	if (in->repeats >= UINT32_MAX - last->repeats)
		return false;
	if (is_tick(last) && is_tick(in))
		return last->progress == in->progress && in->progress != LAB_COMPLETED &&
		       in->ev.ms <= UINT_MAX - last->ev.ms;
	return same_input(last, in);
}

/* Appends in (an input, or a run of ticks) to the log, joining the last entry when it can. */
static void record(History *h, Input in)
{
	if (h->n > 0 && joins(&h->log[h->n - 1], &in)) {
		Input *last = &h->log[h->n - 1];
		if (is_tick(last)) {
			last->ev.ms += in.ev.ms;
			last->ev.wall = in.ev.wall;
		}
		last->repeats += in.repeats + 1;
		return;
	}
	if (h->n >= h->max) {
		snprintf(h->full, sizeof h->full, "cannot undo: the lab's history is full (%zu entries)",
		         h->max);
		h->lost = h->full;
		return;
	}
	Input *log = lab_grow(h->log, &h->cap, h->n, sizeof *log);
	if (!log) {
		h->lost = "cannot undo: memory ran out for the history";
		return;
	}
	h->log = log;
	h->log[h->n++] = in;
}

/*
 * Feeds in (an input, or an entry of ticks) to the lab and records it
 * (unless the history is lost); true when the picture changed.
 */
static bool feed(History *h, const Lab *lab, void *state, Input in)
{
	bool changed = apply(lab, state, &in);
	in.progress = progress(lab, state, &in);
	h->inputs += times(&in);
	if (!h->lost)
		record(h, in);
	return changed;
}

bool history_feed(History *h, const Lab *lab, void *state, Input in)
{
	in.repeats = 0;
	if (!passive(&in))
		h->nredo = 0; /* something new: what was undone stays undone */
	return feed(h, lab, state, in);
}

/* A fresh lab fed log[0..n), each entry as it stands for its inputs; NULL if out of memory. */
static void *replay(const History *h, const Lab *lab, size_t n)
{
	void *state = lab->create(h->width, h->height);
	for (size_t i = 0; state && i < n; i++)
		for (size_t r = 0; r < feeds(&h->log[i]); r++) {
			apply(lab, state, &h->log[i]);
			progress(lab, state, &h->log[i]); /* the lab forgets what it reported, as then */
		}
	return state;
}

/*
 * The undone input is the entry log[k] that completed the last action, the
 * half-done input before it and everything after it.  When log[k] stands
 * for repeats, only its last one is undone: the one before it completed an
 * action too, so nothing half done precedes the last.  (An entry of ticks
 * that completed an action stands for one tick: joins.)
 */
const char *history_undo(History *h, const Lab *lab, void **state)
{
	if (h->lost)
		return h->lost;
	size_t k = h->n;
	while (k > 0 && h->log[k - 1].progress != LAB_COMPLETED)
		k--;
	if (k == 0)
		return "nothing to undo";
	k--; /* log[k] completed the last action, which began after the last settled point */
	bool split = h->log[k].repeats > 0;
	if (!split)
		while (k > 0 && h->log[k - 1].progress == LAB_HALFWAY)
			k--;
	size_t moved = h->n - k; /* entries; with split, log[k] is moved as one input */
	Input *redo = h->redo;
	size_t cap = h->redo_cap;
	if (h->nredo + moved > cap) {
		cap = h->nredo + moved;
		redo = realloc(h->redo, cap * sizeof *redo);
		if (!redo)
			return "cannot undo: out of memory";
		h->redo = redo;
		h->redo_cap = cap;
	}
	if (split)
		h->log[k].repeats--;
	void *fresh = replay(h, lab, split ? k + 1 : k);
	if (!fresh) {
		if (split)
			h->log[k].repeats++;
		return "cannot undo: out of memory";
	}
	/* The undone input goes before what was undone earlier: it is redone first. */
	memmove(h->redo + moved, h->redo, h->nredo * sizeof *h->redo);
	memcpy(h->redo, h->log + k, moved * sizeof *h->log);
	if (split)
		h->redo[0].repeats = 0;
	h->nredo += moved;
	for (size_t i = 0; i < moved; i++)
		h->inputs -= times(&h->redo[i]);
	h->n = split ? k + 1 : k;
	lab->destroy(*state);
	*state = fresh;
	return NULL;
}

/*
 * Feeds the first input of redo[i] again (an entry of ticks whole, as
 * replay does); true when that was the entry's last.
 */
static bool redo_one(History *h, const Lab *lab, void *state, size_t i)
{
	Input in = h->redo[i];
	if (is_tick(&in)) {
		feed(h, lab, state, in);
		return true;
	}
	in.repeats = 0;
	feed(h, lab, state, in);
	if (h->redo[i].repeats == 0)
		return true;
	h->redo[i].repeats--;
	return false;
}

/* Feeds redo[from..to) again, each entry whole. */
static void redo_whole(History *h, const Lab *lab, void *state, size_t from, size_t to)
{
	for (size_t i = from; i < to; i++)
		while (!redo_one(h, lab, state, i))
			;
}

const char *history_redo(History *h, const Lab *lab, void **state)
{
	if (h->nredo == 0)
		return "nothing to redo";
	size_t upto = 0;
	while (upto < h->nredo && h->redo[upto].progress != LAB_COMPLETED)
		upto++;
	redo_whole(h, lab, *state, 0, upto);
	/* Through one input that completed the action, and what only followed it. */
	if (upto < h->nredo && redo_one(h, lab, *state, upto)) {
		size_t from = ++upto;
		while (upto < h->nredo && passive(&h->redo[upto]))
			upto++;
		redo_whole(h, lab, *state, from, upto);
	}
	memmove(h->redo, h->redo + upto, (h->nredo - upto) * sizeof *h->redo);
	h->nredo -= upto;
	return NULL;
}
