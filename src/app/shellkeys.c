#include "app/shellkeys.h"
#include "ui/keys.h"

enum { C = MOD_CTRL, A = MOD_ALT, S = MOD_SHIFT };

/*
 * A letter typed with Shift arrives as its capital keysym or as the small
 * letter with the Shift bit, so a shifted letter has a row for each.
 */
const ShellKey shell_keys[] = {
	{"Home screen", KEY_HOME, 0, S, ACT_HOME, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true}, /* Shift+Home: the first step */
	/* the labs come here in the menu, F2 .. F9 (app.c) */
	{"Clear", KEY_DELETE, 0, 0, ACT_CLEAR, KEYS_IN_LAB, KEYS_BEFORE_LAB, true},
	{"Zoom", 'z', 0, C | A, ACT_ZOOM, KEYS_IN_LAB, KEYS_AFTER_LAB, true},
	{"Trace table", 'T', 0, C | A, ACT_TABLE, KEYS_IN_LAB, KEYS_AFTER_LAB, true},
	/*
	 * Alt+e, before the lab's keys, which no lab takes: the exercise in every
	 * lab, and the key the menu and the help show for it.  e alone comes
	 * after the lab's keys: the transformations' e (rotate clockwise) keeps
	 * its meaning there, and e starts the exercise everywhere else.
	 */
	{"Exercise", 'e', A, C | A, ACT_EXERCISE, KEYS_IN_LAB, KEYS_BEFORE_LAB, true},
	{NULL, 'e', 0, C | A, ACT_EXERCISE, KEYS_IN_LAB, KEYS_AFTER_LAB, true},
	{"Export trace table", 'e', C, C, ACT_EXPORT, KEYS_IN_LAB, KEYS_AFTER_LAB, false},
	{NULL, 'E', C, C, ACT_EXPORT, KEYS_IN_LAB, KEYS_AFTER_LAB, true},
	{"Save picture", 's', C, C | A | S, ACT_SAVE, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true},
	{"Print journal page", 'p', C, C | A, ACT_JOURNAL, KEYS_IN_LAB, KEYS_BEFORE_LAB, true},
	{"Save picture and table", 'S', C, C | A, ACT_SAVE_TABLE, KEYS_IN_LAB, KEYS_BEFORE_LAB, false},
	{NULL, 's', C | S, C | A | S, ACT_SAVE_TABLE, KEYS_IN_LAB, KEYS_BEFORE_LAB, true},
	/* The home screen has no table: there Ctrl+Shift+s saves the picture. */
	{NULL, 'S', C, C | A, ACT_SAVE, KEYS_HOME_SCREEN, KEYS_BEFORE_LAB, false},
	{NULL, 's', C | S, C | A | S, ACT_SAVE, KEYS_HOME_SCREEN, KEYS_BEFORE_LAB, false},
	{"Light theme", 't', C, C | A, ACT_LIGHT, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true},
	{"Undo", KEY_BACKSPACE, 0, 0, ACT_UNDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, true},
	{NULL, 'z', C, C | S, ACT_UNDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, true},
	{"Redo", 'y', C, C, ACT_REDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, true},
	{NULL, 'Y', C, C, ACT_REDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, false},
	{NULL, 'Z', C, C, ACT_REDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, false},
	{NULL, 'z', C | S, C | S, ACT_REDO, KEYS_WITH_HISTORY, KEYS_BEFORE_LAB, true},
	{"Help", 'h', 0, C | A, ACT_HELP, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true},
	{NULL, KEY_F1, 0, 0, ACT_HELP, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true},
	{"Quit", 'q', C, C, ACT_QUIT, KEYS_ANYWHERE, KEYS_BEFORE_LAB, true},
	{NULL, 'Q', C, C, ACT_QUIT, KEYS_ANYWHERE, KEYS_BEFORE_LAB, false},
	/* Not Escape: Home then Escape must never quit. */
	{NULL, 'q', 0, 0, ACT_QUIT, KEYS_HOME_SCREEN, KEYS_BEFORE_LAB, false},
};
const size_t shell_keys_len = sizeof shell_keys / sizeof shell_keys[0];

bool shell_key_applies(const ShellKey *row, bool lab_open, bool history)
{
	switch (row->where) {
	case KEYS_ANYWHERE:
		return true;
	case KEYS_HOME_SCREEN:
		return !lab_open;
	case KEYS_IN_LAB:
		return lab_open;
	case KEYS_WITH_HISTORY:
		return lab_open && history;
	}
	return false;
}

const ShellKey *shell_key_find(KeysOrder order, unsigned key, unsigned mods, bool lab_open,
                               bool history)
{
	for (size_t i = 0; i < shell_keys_len; i++) {
		const ShellKey *row = &shell_keys[i];
		if (row->order == order && row->key == key && (mods & row->care) == row->mods &&
		    shell_key_applies(row, lab_open, history))
			return row;
	}
	return NULL;
}
