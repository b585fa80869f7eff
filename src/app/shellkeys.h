#ifndef CGLAB_SHELLKEYS_H
#define CGLAB_SHELLKEYS_H

/*
 * The shell's keys and global menu entries, written once: the table drives
 * the menu's global part and its accelerator labels (app.c: build_menu),
 * which key does what (shell_key_find), through the menu the help overlay,
 * and with shellkeys_doc.h the man page's KEYS IN EVERY LAB, which
 * tools/man-keys.c writes from the two tables at build time.
 * Each lab's own keys are its Choice table (choice.h); the stepper's keys,
 * which act on a run, are stepping.c's.
 */

#include <stdbool.h>
#include <stddef.h>

typedef enum {
	ACT_LAB_ITEM, /* arg: the index of the lab's choice (lab.h, choice.h) */
	ACT_HOME,
	ACT_OPEN_LAB, /* arg: index into the lab registry */
	ACT_CLEAR,
	ACT_SAVE,
	ACT_SAVE_TABLE, /* the picture, and the trace table shown beside it */
	ACT_LIGHT,
	ACT_UNDO,
	ACT_REDO,
	ACT_HELP,
	ACT_QUIT,
	ACT_ZOOM,
	ACT_TABLE,
	ACT_EXPORT,
	ACT_JOURNAL,
	ACT_EXERCISE, /* predict, then reveal, on the current run (stepping.h) */
} ActionKind;

/* Where a row applies. */
typedef enum {
	KEYS_ANYWHERE,
	KEYS_HOME_SCREEN,  /* the home screen only (no lab open) */
	KEYS_IN_LAB,       /* a lab is open */
	KEYS_WITH_HISTORY, /* a lab with undo and redo is open (lab.h: progress) */
} KeysWhere;

/* When a row is tried against a key: before the lab's own keys, or after them. */
typedef enum {
	KEYS_BEFORE_LAB,
	KEYS_AFTER_LAB,
} KeysOrder;

typedef struct {
	/*
	 * The menu entry's label, which the row's key is shown beside; NULL: one
	 * more key for the action of the labelled row above it, not in the menu.
	 */
	const char *label;
	unsigned key;
	unsigned mods; /* the modifiers that must be held, of those in care */
	unsigned care; /* the modifiers that matter: a key matches when (its mods & care) == mods */
	ActionKind action;
	KeysWhere where;
	KeysOrder order;
	/*
	 * Whether the man page names this key in the tag of its action's entry
	 * (shellkeys_doc.h); false for the case variants and for keys the
	 * entry's text tells of (Ctrl+S, the home screen's q).
	 */
	bool in_man;
} ShellKey;

/* The rows, the labelled ones in the order of the menu's global part. */
extern const ShellKey shell_keys[];
extern const size_t shell_keys_len;

/* shell_key_applies tells whether row applies with or without a lab open, with or without history. */
bool shell_key_applies(const ShellKey *row, bool lab_open, bool history);

/*
 * shell_key_find returns the first row tried in order that applies and that
 * key with mods matches, or NULL.
 */
const ShellKey *shell_key_find(KeysOrder order, unsigned key, unsigned mods, bool lab_open,
                               bool history);

#endif
