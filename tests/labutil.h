#ifndef CGLAB_TEST_LABUTIL_H
#define CGLAB_TEST_LABUTIL_H

/* Helpers for the lab suites: replay a script headless and look at the frame. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/replay.h"
#include "cglab/font.h"
#include "testutil.h"

enum { LAB_W = 640, LAB_H = 480 };

/* lab_replay replays script on a; the test fails on a script that does not parse or replay. */
static inline void lab_replay(App *a, const char *script)
{
	Script s;
	char err[256];
	ck_assert_msg(script_parse(script, &s, err, sizeof err), "%s", err);
	ck_assert_msg(replay_script(a, &s, err, sizeof err), "%s", err);
	script_free(&s);
}

/* Replays script in lab (NULL: the home screen) at w x h and draws the frame into c. */
static inline App *lab_run_size(const char *lab, const char *script, int w, int h, Canvas *c)
{
	App *a = app_new(w, h);
	ck_assert_ptr_nonnull(a);
	if (lab)
		ck_assert(app_open(a, lab_find(lab)));
	lab_replay(a, script);
	app_size(a, &w, &h);
	ck_assert(canvas_new(c, w, h));
	app_draw(a, c);
	return a;
}

/* lab_run_size at LAB_W x LAB_H. */
static inline App *lab_run(const char *lab, const char *script, Canvas *c)
{
	return lab_run_size(lab, script, LAB_W, LAB_H, c);
}

/* lab_status writes the status line's text after replaying script in lab. */
static inline void lab_status(const char *lab, const char *script, char *buf, size_t len)
{
	Canvas c;
	App *a = lab_run(lab, script, &c);
	app_status(a, buf, len);
	canvas_free(&c);
	app_free(a);
}

/* lab_runs_free frees n runs of lab_run: their apps and frames. */
static inline void lab_runs_free(App *const *apps, Canvas *const *frames, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		canvas_free(frames[i]);
		app_free(apps[i]);
	}
}

/*
 * lab_type_text appends to script (of size bytes) the key lines that type
 * text into a prompt, one key a character (space, minus and period by their
 * key names), then Return.
 */
static inline void lab_type_text(char *script, size_t size, const char *text)
{
	size_t len = strlen(script);
	for (const char *c = text; *c && len < size; c++) {
		const char *name = *c == ' ' ? "space" : *c == '-' ? "minus" : *c == '.' ? "period" : NULL;
		len += (size_t)snprintf(script + len, size - len, "key %s%.*s\n", name ? name : "",
		                        name ? 0 : 1, c);
	}
	if (len < size)
		snprintf(script + len, size - len, "key Return\n");
}

/* Counts the pixels of colour in the rectangle r. */
static inline long count_color(const Canvas *c, Rect r, uint32_t color)
{
	long n = 0;
	r = rect_intersect(r, (Rect){0, 0, c->width, c->height});
	for (int y = r.y0; y < r.y1; y++)
		for (int x = r.x0; x < r.x1; x++)
			n += c->pixels[y * c->stride + x] == color;
	return n;
}

/*
 * text_shown tells whether the one-line text is drawn in colour, at scale 1,
 * with its first cell's top-left corner at (x, y): in every character cell
 * the glyph's ink (font_glyph_ink) is colour and no other pixel is.  On a
 * mismatch it names the first pixel that differs on stderr.
 */
static inline bool text_shown(const Canvas *c, int x, int y, const char *text, uint32_t color)
{
	for (int i = 0; text[i]; i++)
		for (int gy = 0; gy < FONT_CELL_H; gy++)
			for (int gx = 0; gx < FONT_CELL_W; gx++) {
				int px = x + i * FONT_CELL_W + gx, py = y + gy;
				bool ink = gx < FONT_GLYPH_W && gy < FONT_GLYPH_H && font_glyph_ink(text[i], gx, gy);
				bool lit = canvas_get(c, px, py, ~color) == color;
				if (ink != lit) {
					fprintf(stderr, "'%s' at (%d,%d): pixel (%d,%d) of '%c' is %06x, expected %s%06x\n",
					        text, x, y, px, py, text[i], canvas_get(c, px, py, 0), ink ? "" : "not ",
					        color);
					return false;
				}
			}
	return true;
}

/*
 * lab_table_csv replays script in lab, then Ctrl+E, and reads the CSV the
 * window exported (written in $TMPDIR, then removed) into buf.
 */
static inline void lab_table_csv(const char *lab, const char *script, char *buf, size_t len)
{
	char cwd[4096], full[4096], path[128];
	const char *tmp = getenv("TMPDIR");
	ck_assert(tmp && getcwd(cwd, sizeof cwd) && chdir(tmp) == 0);
	snprintf(full, sizeof full, "%s\nkey ctrl+e", script);
	Canvas c;
	App *a = lab_run(lab, full, &c);
	canvas_free(&c);
	app_free(a);
	snprintf(path, sizeof path, "cglab-%s-1.csv", lab);
	FILE *f = fopen(path, "rb");
	ck_assert_msg(f != NULL, "%s was not written", path);
	size_t n = fread(buf, 1, len - 1, f);
	buf[n] = 0;
	fclose(f);
	ck_assert(remove(path) == 0);
	ck_assert(chdir(cwd) == 0);
}

/* trace_csv reads the output of `cglab --trace ARGS --format csv` into buf. */
static inline void trace_csv(const char *args, char *buf, size_t len)
{
	const char *cglab = getenv("CGLAB");
	char cmd[4096];
	snprintf(cmd, sizeof cmd, "'%s' --trace %s --format csv", cglab ? cglab : "./cglab", args);
	FILE *p = popen(cmd, "r");
	ck_assert_ptr_nonnull(p);
	size_t n = fread(buf, 1, len - 1, p);
	buf[n] = 0;
	ck_assert_msg(pclose(p) == 0, "%s failed", cmd);
}

#endif
