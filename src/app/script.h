#ifndef CGLAB_SCRIPT_H
#define CGLAB_SCRIPT_H

/*
 * Event scripts: plain text, one event a line, '#' starts a comment.
 *
 *   click B X Y      press and release button B (1..5) at window pixel (X, Y)
 *   press B X Y      press button B at (X, Y)
 *   release B X Y    release button B at (X, Y)
 *   motion X Y       move the pointer to (X, Y)
 *   key NAME         press a key by its X keysym name (b, Return, Escape, F1,
 *                    plus, space, ...), optionally with ctrl+ / alt+ / shift+
 *                    prefixes (shift+End)
 *   menu LABEL       choose the menu item labelled LABEL (the rest of the line)
 *   tick MS          let MS milliseconds of animation time pass (0..3600000)
 *   resize W H       resize the window to W x H (1..8192)
 *   exercise ALGO N  open the lab of ALGO's exercise tasks on the task of
 *                    seed N (0..2147483647) and start the exercise there,
 *                    as cglab --exercise ALGO --seed N opens the window
 *
 * Coordinates are integers from -1000000000 to 1000000000.  Parsing is all
 * or nothing: a bad line yields an error naming its line number and what was
 * expected, and no events.  A script is text: a NUL byte anywhere is a bad
 * line.  A script read from a file (app/script_file.h) may have at most
 * SCRIPT_MAX_BYTES bytes, and a line at most SCRIPT_MAX_LINE.
 */

#include <stdbool.h>
#include <stddef.h>

#include "labs/lab.h"

typedef enum {
	STEP_EVENT, /* deliver ev */
	STEP_CLICK, /* press then release ev.button at (ev.x, ev.y) */
	STEP_MENU,  /* choose the menu entry labelled label */
	STEP_EXERCISE, /* pose the task of algorithm a (an ExerciseAlgo) and seed b */
	STEP_NONE,  /* a blank or comment line: nothing to do */
} StepKind;

/*
 * One step, packed: a parsed Script holds all of its steps, so a step takes
 * 24 bytes rather than a whole Event; script_event unpacks it.
 */
typedef struct {
	unsigned char kind;   /* a StepKind */
	unsigned char type;   /* the event's EventType (EV_PRESS for a click) */
	unsigned char button; /* press, release, click: 1..5 */
	unsigned char mods;   /* key: MOD_* bits */
	int line;
	int a, b;    /* x y (pointer), width height (resize), ms (tick), key (key), algo seed */
	char *label; /* STEP_MENU only */
} ScriptStep;

typedef struct {
	ScriptStep *steps;
	size_t n, cap;
} Script;

enum { SCRIPT_MAX_BYTES = 64 << 20 }; /* 64 MiB */
/*
 * The longest line of a script read from a file, its newline not counted:
 * a replay holds one line at a time, so this bounds its memory however long
 * the script.  No event needs more than a few dozen bytes.
 */
enum { SCRIPT_MAX_LINE = 4096 };

/* The outcome of parsing or loading; the values are cglab's exit statuses. */
typedef enum {
	SCRIPT_OK = 0,
	SCRIPT_ERR_RUNTIME = 1, /* out of memory, unreadable, over SCRIPT_MAX_BYTES */
	SCRIPT_ERR_BAD = 2,     /* a bad line */
} ScriptStatus;

/*
 * script_parse_buffer parses the len bytes at data (NUL bytes included, so
 * that they are found and refused).  On error it leaves *s empty and writes
 * "LINE: message" into err.
 */
ScriptStatus script_parse_buffer(const char *data, size_t len, Script *s, char *err,
                                 size_t errlen);

/* script_parse parses NUL-terminated text; false on any error, as above. */
bool script_parse(const char *text, Script *s, char *err, size_t errlen);

/*
 * The bytes of a script as they are read, for whoever keeps a copy (the
 * PNG's provenance, the --record file): each line without its newline, in
 * order, before it is parsed.
 */
typedef void (*ScriptLineSink)(void *ctx, const char *line, size_t len);

/* script_event is the event of step st (for a click, its press). */
Event script_event(const ScriptStep *st);

void script_free(Script *s);

/*
 * script_parse_step parses one line (len bytes, without its newline) as line
 * number lineno into *st: a step of kind STEP_NONE for a blank or comment
 * line.  On error it writes the message, without the line number, into err.
 * A menu step owns its label: script_step_free frees it.
 */
ScriptStatus script_parse_step(const char *line, size_t len, int lineno, ScriptStep *st,
                               char *err, size_t errlen);
void script_step_free(ScriptStep *st);

/*
 * script_add_line parses one line as script_parse_step does and appends its
 * step, if any, to s.  On error it leaves s as it was.
 */
ScriptStatus script_add_line(Script *s, const char *line, size_t len, int lineno, char *err,
                             size_t errlen);

#endif
