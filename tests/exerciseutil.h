#ifndef CGLAB_TEST_EXERCISEUTIL_H
#define CGLAB_TEST_EXERCISEUTIL_H

/*
 * Helpers for the exercise mode's suites (test_lab_exercise and
 * test_lab_exercise_typed): a lab replayed in exercise mode, its answers
 * given by the script, and the marks looked at: the status line's score,
 * the table's "yours" column and the panel's lines.  A case keeps its own
 * script and expected answers; exercise_expect does the run, the checks and
 * the freeing that every case would write out again.
 */

#include <stdio.h>
#include <string.h>

#include "ui/keys.h"
#include "ui/theme.h"
#include "labutil.h"

/*
 * Appends to script the keys that type text, then Return (a "\n" in text
 * is Return too): a student's typed answers.
 */
static inline void exercise_type(char *script, size_t len, const char *text)
{
	for (const char *p = text;; p++) {
		char name[32];
		unsigned key = !*p || *p == '\n' ? KEY_RETURN : (unsigned char)*p;
		ck_assert(key_name(key, name, sizeof name));
		size_t n = strlen(script);
		ck_assert(n + strlen(name) + 6 < len);
		snprintf(script + n, len - n, "key %s\n", name);
		if (!*p)
			return;
	}
}

/* The status line has want in it. */
static inline void status_has(App *a, const char *want)
{
	char st[512];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, want) != NULL, "status '%s' lacks '%s'", st, want);
}

/* Row k's last column ("yours") of the table the app shows is want. */
static inline void yours_is(App *a, int64_t k, const char *want)
{
	Trace *t = app_trace(a);
	ck_assert_ptr_nonnull(t);
	size_t n = trace_cols(t);
	ck_assert_str_eq(trace_header(t, n - 1), "yours");
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(t, k, cells));
	ck_assert_msg(!strcmp(cells[n - 1].text, want), "row %lld: '%s', expected '%s'",
	              (long long)k, cells[n - 1].text, want);
}

/*
 * The exercise panel's line i of lines, drawn at the bottom of the lab's
 * canvas (8 from its edges, 4 inside, a line every FONT_CELL_H + 2), is
 * text in color.
 */
static inline bool panel_line(const Canvas *c, int lines, int i, const char *text, uint32_t color)
{
	int lab_h = c->height - THEME_STATUS_H, line_h = FONT_CELL_H + 2;
	int y0 = lab_h - 8 - lines * line_h - 8;
	return text_shown(c, 12, y0 + 4 + i * line_h, text, color);
}

/*
 * Some line of the panel (of one to eight lines: a posed task's statement,
 * up to four, above the question's) starts with text in color.
 */
static inline bool panel_has(const Canvas *c, const char *text, uint32_t color)
{
	for (int lines = 1; lines <= 8; lines++)
		for (int i = 0; i < lines; i++)
			if (panel_line(c, lines, i, text, color))
				return true;
	return false;
}

enum { EXPECT_MAX = 6 };

/*
 * What a case expects after its script: parts of the status line, rows of
 * the "yours" column, lines of the panel anywhere in it (panel_has), and
 * lines of the panel at their place (panel_line: line `line` of `lines`).
 * Each list ends at its first NULL text.
 */
typedef struct {
	const char *status[EXPECT_MAX];
	struct {
		int64_t row;
		const char *text;
	} yours[EXPECT_MAX];
	struct {
		const char *text;
		uint32_t color;
	} panel[EXPECT_MAX];
	struct {
		const char *text;
		uint32_t color;
		int lines, line;
	} panel_at[EXPECT_MAX];
} ExerciseWant;

/* Checks want against the app a and its frame c. */
static inline void exercise_check(App *a, const Canvas *c, const ExerciseWant *want)
{
	for (int i = 0; i < EXPECT_MAX && want->status[i]; i++)
		status_has(a, want->status[i]);
	for (int i = 0; i < EXPECT_MAX && want->yours[i].text; i++)
		yours_is(a, want->yours[i].row, want->yours[i].text);
	for (int i = 0; i < EXPECT_MAX && want->panel[i].text; i++)
		ck_assert_msg(panel_has(c, want->panel[i].text, want->panel[i].color),
		              "the panel lacks '%s' in %06x", want->panel[i].text,
		              want->panel[i].color);
	for (int i = 0; i < EXPECT_MAX && want->panel_at[i].text; i++)
		ck_assert_msg(panel_line(c, want->panel_at[i].lines, want->panel_at[i].line,
		                         want->panel_at[i].text, want->panel_at[i].color),
		              "the panel's line %d of %d is not '%s' in %06x",
		              want->panel_at[i].line, want->panel_at[i].lines,
		              want->panel_at[i].text, want->panel_at[i].color);
}

/* Replays script in lab (answers and all) and checks want, then frees the run. */
static inline void exercise_expect(const char *lab, const char *script, const ExerciseWant *want)
{
	Canvas c;
	App *a = lab_run(lab, script, &c);
	exercise_check(a, &c, want);
	canvas_free(&c);
	app_free(a);
}

/* Frees a run of lab_run: its app and its frame. */
static inline void lab_run_free(App *a, Canvas *c)
{
	canvas_free(c);
	app_free(a);
}

#endif
