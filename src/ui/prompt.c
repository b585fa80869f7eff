#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/textlog.h"
#include "ui/keys.h"
#include "ui/prompt.h"
#include "ui/theme.h"

void prompt_open(Prompt *p, const char *question, int want, int tag)
{
	memset(p, 0, sizeof *p);
	p->active = true;
	snprintf(p->question, sizeof p->question, "%s", question);
	p->want = want;
	p->tag = tag;
}

bool prompt_parse(const char *text, int want, double *values, int max, int *count, char *err,
                  size_t errlen)
{
	int n = 0;
	const char *s = text;
	for (;;) {
		while (*s == ' ' || *s == ',' || *s == '\t')
			s++;
		if (!*s)
			break;
		char *end;
		errno = 0;
		double v = strtod(s, &end);
		/* strtod also takes "inf", "nan" and hex: only plain decimals are numbers here. */
		bool plain = isdigit((unsigned char)*s) || ((*s == '-' || *s == '+' || *s == '.') &&
		                                             (isdigit((unsigned char)s[1]) || s[1] == '.'));
		for (const char *q = s; plain && q < end; q++)
			plain = strchr("0123456789+-.eE", *q) != NULL;
		if (end == s || !plain || (*end && *end != ' ' && *end != ',' && *end != '\t')) {
			const char *w = s;
			size_t len = 0;
			while (w[len] && w[len] != ' ' && w[len] != ',' && len < 20)
				len++;
			snprintf(err, errlen, "'%.*s' is not a number", (int)len, w);
			return false;
		}
		if (errno == ERANGE || !isfinite(v) || fabs(v) > 1e9) {
			snprintf(err, errlen, "%.*s is out of range (at most 1e9)", (int)(end - s), s);
			return false;
		}
		if (n == max) {
			snprintf(err, errlen, "too many numbers (at most %d)", max);
			return false;
		}
		values[n++] = v;
		s = end;
	}
	if (want > 0 && n != want) {
		snprintf(err, errlen, "expected %d number%s, got %d", want, want == 1 ? "" : "s", n);
		return false;
	}
	if (want == 0 && (n < 6 || n % 2)) {
		snprintf(err, errlen, "expected x y pairs for at least 3 vertices, got %d number%s", n,
		         n == 1 ? "" : "s");
		return false;
	}
	*count = n;
	return true;
}

void prompt_refuse(Prompt *p, const char *error)
{
	p->active = true;
	snprintf(p->error, sizeof p->error, "%s", error);
}

PromptState prompt_key(Prompt *p, unsigned key)
{
	if (!p->active)
		return PROMPT_CANCELLED;
	if (key == KEY_ESCAPE) {
		p->active = false;
		return PROMPT_CANCELLED;
	}
	if (key == KEY_RETURN || key == KEY_KP_ENTER) {
		p->text[p->len] = 0;
		if (p->want == PROMPT_TEXT) {
			p->active = false;
			return PROMPT_ACCEPTED;
		}
		if (prompt_parse(p->text, p->want, p->values, PROMPT_MAX_VALUES, &p->count, p->error,
		                 sizeof p->error)) {
			p->active = false;
			return PROMPT_ACCEPTED;
		}
		return PROMPT_EDITING;
	}
	if (key == KEY_BACKSPACE) {
		if (p->len > 0)
			p->text[--p->len] = 0;
		p->error[0] = 0;
		return PROMPT_EDITING;
	}
	if (key >= 0x20 && key < 0x7f && p->len + 1 < PROMPT_MAX_TEXT) {
		p->text[p->len++] = (char)key;
		p->text[p->len] = 0;
		p->error[0] = 0;
	}
	return PROMPT_EDITING;
}

PromptState prompt_answer(Prompt *p, unsigned key, PromptApply apply, void *self)
{
	PromptState st = prompt_key(p, key);
	if (st != PROMPT_ACCEPTED)
		return st;
	if (apply(self, p))
		return PROMPT_ACCEPTED;
	p->active = true; /* apply wrote why into p->error */
	return PROMPT_EDITING;
}

/* The name of value i in the space-separated list names, into buf. */
static void value_name(const char *names, int i, char *buf, size_t len)
{
	const char *w = names;
	for (; i > 0 && w; i--) {
		w = strchr(w, ' ');
		w = w ? w + 1 : NULL;
	}
	size_t n = w ? strcspn(w, " ") : 0;
	snprintf(buf, len, "%.*s", (int)n, w ? w : "");
}

bool prompt_whole(Prompt *p, int first, int n, int lo, int hi, const char *names, int *out)
{
	for (int i = 0; i < n; i++) {
		double v = p->values[first + i];
		char name[24];
		value_name(names, i, name, sizeof name);
		if (v != floor(v) || v < lo || v > hi) {
			snprintf(p->error, sizeof p->error, "%s = %g: expected a whole number from %d to %d",
			         name, v, lo, hi);
			return false;
		}
		out[i] = (int)v;
	}
	return true;
}

void prompt_draw(const Prompt *p, Canvas *c)
{
	if (!p->active)
		return;
	int h = 2 * FONT_CELL_H + 12, y0 = c->height - h;
	canvas_fill_rect(c, (Rect){0, y0, c->width, c->height}, THEME_HELP_BG);
	/* A modal bar over the bottom of the picture (it takes every key while open). */
	textlog_cover(c, (Rect){0, y0, c->width, c->height});
	textlog_panel(c, (Rect){0, y0, c->width, c->height});
	canvas_fill_rect(c, (Rect){0, y0, c->width, y0 + 1}, THEME_ACCENT);
	char line[PROMPT_MAX_TEXT + 128];
	snprintf(line, sizeof line, "%s %s_", p->question, p->text);
	font_draw(c, 8, y0 + 5, line, THEME_TEXT, 1);
	font_draw(c, 8, y0 + 7 + FONT_CELL_H,
	          p->error[0] ? p->error : "Enter applies, Escape cancels.",
	          p->error[0] ? THEME_ERROR : THEME_DIM, 1);
}
