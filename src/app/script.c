#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "app/number.h"
#include "app/script.h"
#include "cglab/exercise.h"

enum { COORD_LIMIT = 1000000000, MAX_TICK = 3600000, MAX_SIDE = 8192, MAX_WORDS = 8 };

typedef struct {
	char *word[MAX_WORDS];
	int n;
	const char *rest; /* the text after the first word, trimmed (for menu) */
} Words;

static void trim_right(char *s)
{
	size_t n = strlen(s);
	while (n > 0 && isspace((unsigned char)s[n - 1]))
		s[--n] = 0;
}

/*
 * Splits line (modified in place) into words; returns false if too many.  A
 * menu line is split into its first word only: the label is w->rest.
 */
static bool split(char *line, Words *w, char **rest_copy)
{
	w->n = 0;
	w->rest = "";
	char *p = line;
	while (isspace((unsigned char)*p))
		p++;
	*rest_copy = NULL;
	/* The menu label keeps its inner spaces: copy the rest before splitting. */
	char *after = p;
	while (*after && !isspace((unsigned char)*after))
		after++;
	while (isspace((unsigned char)*after))
		after++;
	*rest_copy = strdup(after);
	if (!*rest_copy)
		return false;
	trim_right(*rest_copy);
	w->rest = *rest_copy;
	while (*p) {
		if (w->n == MAX_WORDS)
			return false;
		w->word[w->n++] = p;
		while (*p && !isspace((unsigned char)*p))
			p++;
		if (*p)
			*p++ = 0;
		while (isspace((unsigned char)*p))
			p++;
		if (w->n == 1 && !strcmp(w->word[0], "menu"))
			break; /* its label is the rest, however many words it has */
	}
	return true;
}

static bool push(Script *s, ScriptStep st)
{
	if (s->n == s->cap) {
		size_t cap = s->cap ? s->cap * 2 : 32;
		ScriptStep *n = realloc(s->steps, cap * sizeof *n);
		if (!n)
			return false;
		s->steps = n;
		s->cap = cap;
	}
	s->steps[s->n++] = st;
	return true;
}

/* Parses "ctrl+alt+shift+NAME" into a key and modifiers. */
static bool parse_key(const char *spec, unsigned *key, unsigned *mods)
{
	*mods = 0;
	for (;;) {
		if (strncasecmp(spec, "ctrl+", 5) == 0 && spec[5]) {
			*mods |= MOD_CTRL;
			spec += 5;
		} else if (strncasecmp(spec, "alt+", 4) == 0 && spec[4]) {
			*mods |= MOD_ALT;
			spec += 4;
		} else if (strncasecmp(spec, "shift+", 6) == 0 && spec[6]) {
			*mods |= MOD_SHIFT;
			spec += 6;
		} else {
			break;
		}
	}
	*key = key_from_name(spec);
	return *key != 0;
}

/*
 * Parses one line into *out (of kind STEP_NONE for a line with no event);
 * returns NULL on success or a message, with runtime set when the line is
 * not bad but cannot be had (out of memory).
 */
static const char *parse_line(char *line, int lineno, ScriptStep *out, bool *runtime)
{
	char *hash = strchr(line, '#');
	if (hash)
		*hash = 0;
	Words w;
	char *rest = NULL;
	if (!split(line, &w, &rest)) {
		*runtime = rest == NULL;
		free(rest);
		return *runtime ? "out of memory"
		                      : "too many words; expected a command such as 'click 1 120 80'";
	}
	const char *msg = NULL;
	long v[3];
	ScriptStep st = {.line = lineno};
	const char *cmd = w.n ? w.word[0] : "";
	if (w.n == 0) {
		free(rest);
		*out = (ScriptStep){.kind = STEP_NONE};
		return NULL;
	} else if (!strcmp(cmd, "click") || !strcmp(cmd, "press") || !strcmp(cmd, "release")) {
		if (w.n != 4)
			msg = "expected 'BUTTON X Y' after the command";
		else if (!parse_whole(w.word[1], 1, 5, &v[0]))
			msg = "expected a button number from 1 to 5";
		else if (!parse_whole(w.word[2], -COORD_LIMIT, COORD_LIMIT, &v[1]) ||
		         !parse_whole(w.word[3], -COORD_LIMIT, COORD_LIMIT, &v[2]))
			msg = "expected integer coordinates X Y within +-1000000000";
		else {
			st.kind = !strcmp(cmd, "click") ? STEP_CLICK : STEP_EVENT;
			st.type = !strcmp(cmd, "release") ? EV_RELEASE : EV_PRESS;
			st.button = (unsigned char)v[0];
			st.a = (int)v[1];
			st.b = (int)v[2];
		}
	} else if (!strcmp(cmd, "motion")) {
		if (w.n != 3 || !parse_whole(w.word[1], -COORD_LIMIT, COORD_LIMIT, &v[0]) ||
		    !parse_whole(w.word[2], -COORD_LIMIT, COORD_LIMIT, &v[1]))
			msg = "expected 'motion X Y' with integer coordinates within +-1000000000";
		else
			st.type = EV_MOTION, st.a = (int)v[0], st.b = (int)v[1];
	} else if (!strcmp(cmd, "key")) {
		unsigned key, mods;
		if (w.n != 2 || !parse_key(w.word[1], &key, &mods))
			msg = "expected 'key NAME' with an X keysym name (a, Return, Escape, F1, plus, space)";
		else
			st.type = EV_KEY, st.a = (int)key, st.mods = (unsigned char)mods;
	} else if (!strcmp(cmd, "menu")) {
		if (!*rest)
			msg = "expected 'menu LABEL' with the label of a menu item";
		else {
			st.kind = STEP_MENU;
			st.type = EV_MENU;
			st.label = rest;
			rest = NULL;
		}
	} else if (!strcmp(cmd, "tick")) {
		if (w.n != 2 || !parse_whole(w.word[1], 0, MAX_TICK, &v[0]))
			msg = "expected 'tick MS' with milliseconds from 0 to 3600000";
		else
			st.type = EV_TICK, st.a = (int)v[0];
	} else if (!strcmp(cmd, "resize")) {
		if (w.n != 3 || !parse_whole(w.word[1], 1, MAX_SIDE, &v[0]) ||
		    !parse_whole(w.word[2], 1, MAX_SIDE, &v[1]))
			msg = "expected 'resize W H' with sizes from 1 to 8192";
		else
			st.type = EV_RESIZE, st.a = (int)v[0], st.b = (int)v[1];
	} else if (!strcmp(cmd, "exercise")) {
		ExerciseAlgo algo;
		if (w.n != 3 || !exercise_lookup(w.word[1], &algo) ||
		    !parse_whole(w.word[2], 0, EXERCISE_SEED_MAX, &v[0]))
			msg = "expected 'exercise ALGO N': an algorithm of cglab --exercise help and a "
			      "seed from 0 to 2147483647";
		else
			st.kind = STEP_EXERCISE, st.a = (int)algo, st.b = (int)v[0];
	} else {
		msg = "unknown command; expected click, press, release, motion, key, menu, tick, "
		      "resize or exercise";
	}
	free(rest);
	if (msg)
		free(st.label);
	else
		*out = st;
	return msg;
}

ScriptStatus script_parse_step(const char *line, size_t len, int lineno, ScriptStep *st,
                               char *err, size_t errlen)
{
	*st = (ScriptStep){.kind = STEP_NONE};
	if (len == 0)
		return SCRIPT_OK; /* an empty line (line may be NULL then) */
	if (memchr(line, 0, len)) {
		snprintf(err, errlen, "a NUL byte; a script is text, one event a line");
		return SCRIPT_ERR_BAD;
	}
	char *copy = malloc(len + 1);
	if (!copy) {
		snprintf(err, errlen, "out of memory");
		return SCRIPT_ERR_RUNTIME;
	}
	memcpy(copy, line, len);
	copy[len] = 0;
	bool runtime = false;
	const char *msg = parse_line(copy, lineno, st, &runtime);
	free(copy);
	if (!msg)
		return SCRIPT_OK;
	snprintf(err, errlen, "%s", msg);
	return runtime ? SCRIPT_ERR_RUNTIME : SCRIPT_ERR_BAD;
}

void script_step_free(ScriptStep *st)
{
	free(st->label);
	st->label = NULL;
}

ScriptStatus script_add_line(Script *s, const char *line, size_t len, int lineno, char *err,
                             size_t errlen)
{
	ScriptStep st;
	ScriptStatus status = script_parse_step(line, len, lineno, &st, err, errlen);
	if (status != SCRIPT_OK || st.kind == STEP_NONE)
		return status;
	if (!push(s, st)) {
		script_step_free(&st);
		snprintf(err, errlen, "out of memory");
		return SCRIPT_ERR_RUNTIME;
	}
	return SCRIPT_OK;
}

ScriptStatus script_parse_buffer(const char *data, size_t len, Script *s, char *err,
                                 size_t errlen)
{
	memset(s, 0, sizeof *s);
	int lineno = 0;
	const char *p = data, *end = data + len;
	while (p < end) {
		lineno++;
		const char *eol = memchr(p, '\n', (size_t)(end - p));
		size_t n = eol ? (size_t)(eol - p) : (size_t)(end - p);
		char msg[192];
		ScriptStatus st = script_add_line(s, p, n, lineno, msg, sizeof msg);
		if (st != SCRIPT_OK) {
			snprintf(err, errlen, "%d: %s", lineno, msg);
			script_free(s);
			return st;
		}
		p += n + (eol != NULL);
	}
	return SCRIPT_OK;
}

bool script_parse(const char *text, Script *s, char *err, size_t errlen)
{
	return script_parse_buffer(text, strlen(text), s, err, errlen) == SCRIPT_OK;
}

Event script_event(const ScriptStep *st)
{
	Event ev = {.type = (EventType)st->type};
	switch (ev.type) {
	case EV_PRESS:
	case EV_RELEASE: ev.button = st->button, ev.x = st->a, ev.y = st->b; break;
	case EV_MOTION: ev.x = st->a, ev.y = st->b; break;
	case EV_KEY: ev.key = (unsigned)st->a, ev.mods = st->mods; break;
	case EV_TICK: ev.ms = (unsigned)st->a, ev.wall = -1; break;
	case EV_RESIZE: ev.width = st->a, ev.height = st->b; break;
	case EV_MENU: break;
	}
	return ev;
}

void script_free(Script *s)
{
	for (size_t i = 0; i < s->n; i++)
		script_step_free(&s->steps[i]);
	free(s->steps);
	memset(s, 0, sizeof *s);
}
