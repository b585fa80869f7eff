#ifndef CGLAB_CHOICE_H
#define CGLAB_CHOICE_H

/*
 * A lab's choices as data, in the manner of an Xt resource list: one table
 * row per menu item gives its label, its key, what it changes in the lab's
 * state and how.  The menu, the accelerators, the check marks, the help
 * overlay and the man page's key lists (written by make update-man:
 * app/labkeys_doc.h) all come from that table, so adding a menu item is
 * adding one row.
 *
 *   RADIO   sets the int field to value; checked while the field holds it.
 *   TOGGLE  flips the bool field; checked while it is true.
 *   ACTION  calls run(self, value); never checked, or, with ACTION_LIT,
 *           checked while the bool field is true.
 *
 * RADIO and TOGGLE rows may name a run function too (the _THEN forms): it
 * is called after the field changed, for what follows from the choice.
 *
 * The tables of different labs, and the groups within one table, look alike
 * row for row: that is the design (one row an item, as in an Xt resource
 * list or dwm's config.h), not repetition to factor out.
 */

#include <stdbool.h>
#include <stddef.h>

typedef enum {
	CHOICE_SEPARATOR, /* a line between groups of items (label NULL) */
	CHOICE_RADIO,
	CHOICE_TOGGLE,
	CHOICE_ACTION,
} ChoiceKind;

/* The field of a row that changes none. */
#define CHOICE_NO_FIELD ((size_t)-1)

typedef struct {
	const char *label; /* NULL: a separator */
	unsigned key, mods; /* keys.h; every item has a key */
	ChoiceKind kind;
	size_t field; /* offsetof the field in the lab's state, or CHOICE_NO_FIELD */
	int value;    /* RADIO: the value stored; ACTION: run's argument */
	void (*run)(void *self, int value);
} Choice;

/* The field's size is checked at compile time: an int for RADIO, a bool for TOGGLE. */
#define CHOICE_FIELD_(T, f, type) \
	(offsetof(T, f) + 0 * sizeof(char[sizeof(((T *)0)->f) == sizeof(type) ? 1 : -1]))

#define RADIO(T, f, v) CHOICE_RADIO, CHOICE_FIELD_(T, f, int), (v), NULL
#define RADIO_THEN(T, f, v, fn) CHOICE_RADIO, CHOICE_FIELD_(T, f, int), (v), (fn)
#define TOGGLE(T, f) CHOICE_TOGGLE, CHOICE_FIELD_(T, f, bool), 0, NULL
#define TOGGLE_THEN(T, f, fn) CHOICE_TOGGLE, CHOICE_FIELD_(T, f, bool), 0, (fn)
#define ACTION(fn, v) CHOICE_ACTION, CHOICE_NO_FIELD, (v), (fn)
#define ACTION_LIT(fn, v, T, f) CHOICE_ACTION, CHOICE_FIELD_(T, f, bool), (v), (fn)
#define SEPARATOR {NULL, 0, 0, CHOICE_SEPARATOR, CHOICE_NO_FIELD, 0, NULL}

/* choice_apply carries out choice c on the lab state self. */
void choice_apply(const Choice *c, void *self);

/* choice_checked tells whether c shows a check mark now. */
bool choice_checked(const Choice *c, const void *self);

/*
 * choice_for_key returns the index of the item whose key is key with the
 * same Ctrl and Alt state (Shift is part of the key: 'H', not 'h'), or -1.
 */
int choice_for_key(const Choice *menu, size_t n, unsigned key, unsigned mods);

#endif
