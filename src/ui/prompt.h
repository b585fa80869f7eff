#ifndef CGLAB_PROMPT_H
#define CGLAB_PROMPT_H

/*
 * An in-window prompt for numbers: the lab shows a question, the user types,
 * Enter accepts, Escape cancels, BackSpace edits.  Parsing is strict: the
 * answer must be exactly the expected count of decimal numbers separated by
 * spaces or commas (a count of 0 means "an even count, at least 6": vertex
 * lists), and anything else is refused with a message saying why.  A
 * prompt for a command (want PROMPT_TEXT) accepts any text; its caller
 * parses it and, if it is wrong, reopens the prompt with prompt_refuse.
 */

#include <stdbool.h>
#include <stddef.h>

#include "cglab/canvas.h"

enum { PROMPT_MAX_TEXT = 256, PROMPT_MAX_VALUES = 128, PROMPT_TEXT = -1, PROMPT_ANY = -2 };

/*
 * How far a typed coordinate may be from the origin: past every window's
 * edge, and near enough that a typed line or circle is walked at once.
 */
enum { PROMPT_COORD_MAX = 100000 };

typedef enum {
	PROMPT_EDITING,  /* still typing */
	PROMPT_ACCEPTED, /* Enter with a valid answer: values are ready */
	PROMPT_CANCELLED,
} PromptState;

typedef struct {
	bool active;
	char question[96];
	int want;  /* numbers expected; 0: a vertex list; PROMPT_ANY: any count (the
	            * caller checks it); PROMPT_TEXT: a command */
	int tag;   /* the caller's meaning of the answer */
	char text[PROMPT_MAX_TEXT];
	size_t len;
	char error[96];
	double values[PROMPT_MAX_VALUES];
	int count;
} Prompt;

/* prompt_open starts asking question for want numbers. */
void prompt_open(Prompt *p, const char *question, int want, int tag);

/* prompt_key feeds a key (keys.h); returns the new state. */
PromptState prompt_key(Prompt *p, unsigned key);

/* prompt_refuse reopens an accepted prompt with its text kept and error shown. */
void prompt_refuse(Prompt *p, const char *error);

/*
 * prompt_parse parses text into at most max values; want as above.  On
 * failure writes a message naming the problem.
 */
bool prompt_parse(const char *text, int want, double *values, int max, int *count, char *err,
                  size_t errlen);

/*
 * PromptApply carries out an accepted answer (p->values[0 .. p->count - 1],
 * meant as p->tag says).  It returns true when it did; false when it refuses
 * the answer, having written why into p->error and changed nothing: the
 * prompt then stays open with the text kept and the message shown.
 */
typedef bool (*PromptApply)(void *self, Prompt *p);

/*
 * prompt_answer feeds key to the open prompt p, and an answer that parses,
 * on Enter, to apply(self, p).  It returns the prompt's state after the key:
 * PROMPT_EDITING while it stays open (typing, or an answer refused by the
 * parser or by apply), PROMPT_ACCEPTED when apply took the answer.
 */
PromptState prompt_answer(Prompt *p, unsigned key, PromptApply apply, void *self);

/*
 * prompt_whole checks that values first .. first + n - 1 of p's answer are
 * whole numbers from lo to hi, the way clicks give them, and stores them in
 * out; else it writes into p->error which one is not, naming what ("x2").
 * names is a space-separated list of the n values' names.
 */
bool prompt_whole(Prompt *p, int first, int n, int lo, int hi, const char *names, int *out);

/* prompt_draw draws the prompt as a bar across the bottom of c. */
void prompt_draw(const Prompt *p, Canvas *c);

#endif
