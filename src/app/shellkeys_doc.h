#ifndef CGLAB_SHELLKEYS_DOC_H
#define CGLAB_SHELLKEYS_DOC_H

/*
 * The man page's KEYS IN EVERY LAB, entry by entry in the page's order:
 * tools/man-keys.c writes each as a roff .TP entry, its tag the keys and
 * its text the entry's roff.  An entry documents either a group of rows of
 * shell_keys (shellkeys.h), all the rows with its action, or keys that are
 * no row of that table (the menu's button, the labs' F2 .. F9 in app.c,
 * the stepper's keys in stepping.c), whose tag it spells itself.
 */

#include <stddef.h>

#include "app/shellkeys.h"

typedef struct {
	/*
	 * The tag as a roff line (".B right button") for keys that are no row
	 * of shell_keys; NULL: the tag names the rows with action whose in_man
	 * is set, in the table's order.
	 */
	const char *tag;
	ActionKind action; /* with tag NULL: the rows this entry documents */
	const char *text;  /* the entry's roff, every line ended by a newline */
	/*
	 * NULL, or the rest of the entry's roff, written after text: no string
	 * literal is to be longer than C99's least limit, 4095 characters
	 * (5.2.4.1), and man-keys fails on a text or more that is.
	 */
	const char *more;
} ShellKeyDoc;

enum { SHELL_KEY_DOC_LITERAL_MAX = 4095 };

extern const ShellKeyDoc shell_key_docs[];
extern const size_t shell_key_docs_len;

#endif
