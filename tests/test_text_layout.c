/*
 * Text that can be read: every lab's demo and the states a script reaches
 * (each menu choice, work done with the mouse, prompts, stepping with the
 * table and the magnifier, the help overlay, the home screen, each animation
 * scene at several times), at 640x480, 800x600 and 1920x1080 (the scenes
 * also at 320x240), put no text
 * over other text or under a panel, cut none off at the canvas edge, draw
 * nothing over a glyph afterwards, and set every glyph off from what is
 * around it.  The record of where text went is the canvas's text log
 * (cglab/textlog.h).
 */

#include <stdio.h>
#include <stdlib.h>

#include "cglab/textcheck.h"
#include "ui/theme.h"
#include "labutil.h"

/* The least luma difference between a glyph and the pixels around its strokes. */
enum { MIN_CONTRAST = 48 };

static const int sizes[][2] = {{640, 480}, {800, 600}, {1920, 1080}};

/*
 * Mouse work in each lab, in thousandths of the lab's canvas ("@x,y"), so
 * that the same script draws the same picture at every size.
 */
static const struct {
	const char *lab, *work;
} works[] = {
	{"primitives", "click 1 @200,300\nclick 1 @700,250\nclick 1 @600,700\nclick 1 @150,800"},
	{"lines", "click 1 @100,100\nclick 1 @900,850\nclick 1 @950,60\nclick 1 @40,940"},
	{"circles", "click 1 @500,500\nclick 1 @650,500"},
	{"fill", "click 1 @300,500"},
	{"clipping", "press 1 @100,200\nmotion @700,800\nrelease 1 @700,800"},
	{"transform", ""},
	{"curves", "click 1 @100,800\nclick 1 @300,150\nclick 1 @700,150\nclick 1 @900,800"},
	{"anim", "tick 1500"},
};

/* Whole states beyond one menu choice, as (lab, script). */
static const struct {
	const char *lab, *script;
} states[] = {
	{NULL, ""},
	{NULL, "key h"},
	{"lines", "key h"},
	{"lines", "click 1 @500,500\nmotion @800,200"},
	{"lines", "click 1 @20,20\nclick 1 @980,980\nkey Right\nkey T\nkey z"},
	{"lines", "click 1 @980,20\nclick 1 @20,980"},
	{"lines", "click 1 @500,10\nclick 1 @500,990"},
	{"lines", "key p"},
	{"lines", "key c\nclick 1 @100,700\nclick 1 @900,300"},
	{"circles", "click 1 @500,500\nclick 1 @600,500\nkey Right\nkey T\nkey z"},
	{"fill", "key H\nkey f\nclick 1 @500,500"},
	{"fill", "key a\nkey f\nclick 1 @500,600\ntick 300"},
	{"fill", "key s\nclick 1 @500,500\nkey Right\nkey T"},
	{"clipping", "key g\nclick 1 @100,100\nclick 1 @800,150\nclick 1 @500,900\nkey Return"},
	{"clipping", "key n\nkey n"},
	{"transform", "key t"},
	{"transform", "key r"},
	{"transform", "key v"},
	{"transform", "key l"},
	{"transform", "key g\nclick 1 @400,400\nclick 1 @600,400\nclick 1 @500,600"},
	{"transform", "key t\nkey 4\nkey 0\nkey space\nkey 2\nkey 0\nkey Return"},
	{"curves", "key b\nclick 1 @100,800\nclick 1 @500,100\nclick 1 @900,800\nkey c\nkey Right\nkey T"},
	{"primitives", "key g"},
	{"primitives", "key 7\nclick 1 @200,300\nclick 1 @700,250\nclick 1 @600,700\nkey Right\nkey T"},
	{"anim", "key 1\ntick 100\ntick 2000\ntick 30000"},
	{"anim", "key 2\ntick 100"},
	{"anim", "key 2\ntick 4000"},
	{"anim", "key 2\ntick 12000"},
	{"anim", "key 3\ntick 100"},
	{"anim", "key 3\ntick 5000"},
	{"anim", "key 3\ntick 20000"},
	{"anim", "key 4\ntick 300"},
	{"anim", "key 4\ntick 2500"},
	{"anim", "key 5\ntick 1000"},
	{"anim", "key 5\nkey p\ntick 3000"},
	{"anim", "key 5\nkey p\nkey p\ntick 7000"},
	{"anim", "key 5\ntick 500"},
	{"anim", "key 5\nkey p\ntick 500"},
	{"anim", "key 5\nkey p\nkey p\ntick 500"},
	{"anim", "key 5\ntick 2000"},
	{"anim", "key 5\nkey p\ntick 2000"},
	{"anim", "key 5\nkey p\nkey p\ntick 2000"},
	{"anim", "key 5\ntick 4000"},
	{"anim", "key 5\nkey p\ntick 4000"},
	{"anim", "key 5\nkey p\nkey p\ntick 4000"},
	{"anim", "key 5\ntick 6500"},
	{"anim", "key 5\nkey p\ntick 6500"},
	{"anim", "key 5\nkey p\nkey p\ntick 6500"},
	{"anim", "key 5\ntick 9000"},
	{"anim", "key 5\nkey p\ntick 9000"},
	{"anim", "key 5\nkey p\nkey p\ntick 9000"},
	{"anim", "key 2\ntick 1000"},
	{"anim", "key 2\ntick 3000"},
	{"anim", "key 2\ntick 6000"},
	{"anim", "key 2\ntick 8000"},
	{"anim", "key 2\ntick 10000"},
	{"anim", "key 2\ntick 15000"},
	{"anim", "key 2\ntick 30000"},
	{"anim", "key h"},
};

/* Writes script with every "@x,y" turned into canvas pixels of a w x h lab. */
static void place(const char *script, int w, int h, char *out, size_t len)
{
	size_t n = 0;
	out[0] = 0;
	for (const char *p = script; *p && n + 32 < len; p++) {
		int x, y, used;
		if (*p == '@' && sscanf(p + 1, "%d,%d%n", &x, &y, &used) == 2) {
			n += (size_t)snprintf(out + n, len - n, "%d %d", x * (w - 1) / 1000, y * (h - 1) / 1000);
			p += used;
		} else {
			out[n++] = *p;
			out[n] = 0;
		}
	}
}

/*
 * Replays script in lab (NULL: the home screen) at w x h, draws the window
 * with its text recorded, and prints every fault found; returns their number.
 */
static int faults_of(const char *lab, const char *script, int w, int h)
{
	App *a = app_new(w, h);
	ck_assert_ptr_nonnull(a);
	if (lab)
		ck_assert(app_open(a, lab_find(lab)));
	char placed[2048], err[256];
	place(script, w, h - THEME_STATUS_H, placed, sizeof placed);
	Script s;
	ck_assert_msg(script_parse(placed, &s, err, sizeof err), "%s", err);
	ck_assert_msg(replay_script(a, &s, err, sizeof err), "%s: %s", placed, err);
	script_free(&s);
	Canvas c;
	ck_assert(canvas_new(&c, w, h));
	TextLog log = {0};
	textlog_start(&log, &c);
	app_draw(a, &c);
	ck_assert(!log.incomplete);
	int faults = 0;
	char where[2200];
	snprintf(where, sizeof where, "%s %dx%d [%s]", lab ? lab : "home", w, h, placed);
	for (char *q = where; *q; q++)
		if (*q == '\n')
			*q = ';';
#define FAULT(...) (faults++, fprintf(stderr, "%s: ", where), fprintf(stderr, __VA_ARGS__))
	for (size_t i = 0; i < log.n; i++) {
		const TextBox *b = &log.boxes[i];
		if (b->kind != TEXT_INK || !textlog_live(&log, i))
			continue;
		if (b->clipped)
			FAULT("'%s' is cut off at (%d,%d)-(%d,%d)\n", b->text, b->box.x0, b->box.y0, b->box.x1,
			      b->box.y1);
		long lost = textlog_ink_lost(&log, i, &c);
		if (lost)
			FAULT("'%s' at (%d,%d): %ld glyph pixels drawn over\n", b->text, b->x, b->y, lost);
		int contrast = textlog_contrast(&log, i, &c);
		if (contrast < MIN_CONTRAST)
			FAULT("'%s' at (%d,%d) stands out by only %d\n", b->text, b->x, b->y, contrast);
	}
	size_t i, j;
	if (textlog_overlap(&log, &i, &j)) {
		const TextBox *p = &log.boxes[i], *q = &log.boxes[j];
		FAULT("'%s' (%d,%d)-(%d,%d) and '%s' (%d,%d)-(%d,%d) overlap\n",
		      p->text ? p->text : "[panel]", p->box.x0, p->box.y0, p->box.x1, p->box.y1,
		      q->text ? q->text : "[panel]", q->box.x0, q->box.y0, q->box.x1, q->box.y1);
	}
#undef FAULT
	textlog_free(&log);
	canvas_free(&c);
	app_free(a);
	return faults;
}

static const char *work_of(const char *lab)
{
	for (size_t i = 0; i < sizeof works / sizeof works[0]; i++)
		if (!strcmp(works[i].lab, lab))
			return works[i].work;
	return "";
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Every lab's demo, and each of its menu choices alone and followed by mouse work. */
START_TEST(menu_choices_keep_text_apart)
{
	const Lab *lab = lab_at((size_t)_i);
	int faults = 0;
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		int w = sizes[k][0], h = sizes[k][1];
		faults += faults_of(lab->name, "", w, h);
		faults += faults_of(lab->name, work_of(lab->name), w, h);
		for (size_t m = 0; m < lab->menu_len; m++) {
			if (!lab->menu[m].label)
				continue;
			char script[1024];
			snprintf(script, sizeof script, "menu %s", lab->menu[m].label);
			faults += faults_of(lab->name, script, w, h);
			snprintf(script, sizeof script, "menu %s\n%s", lab->menu[m].label, work_of(lab->name));
			faults += faults_of(lab->name, script, w, h);
		}
	}
	ck_assert_msg(faults == 0, "%s: %d text layout faults (listed above)", lab->name, faults);
}
END_TEST

/* The states listed above: work, stepping, prompts, help, the home screen, the scenes. */
START_TEST(states_keep_text_apart)
{
	int faults = 0;
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++)
		for (size_t i = 0; i < sizeof states / sizeof states[0]; i++)
			faults += faults_of(states[i].lab, states[i].script, sizes[k][0], sizes[k][1]);
	ck_assert_msg(faults == 0, "%d text layout faults (listed above)", faults);
}
END_TEST

/*
 * The animation's titles over every scene also on a small screen, where the
 * scenes reach the top left corner (the flag pole, the kaleidoscope's outer
 * ring), and the help overlay over them.
 */
START_TEST(scene_titles_stay_readable_small)
{
	int faults = 0;
	for (size_t i = 0; i < sizeof states / sizeof states[0]; i++)
		if (states[i].lab && !strcmp(states[i].lab, "anim"))
			faults += faults_of("anim", states[i].script, 320, 240);
	ck_assert_msg(faults == 0, "%d text layout faults (listed above)", faults);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("text_layout");
	TCase *t = tcase_create("layout");
	tcase_add_loop_test(t, menu_choices_keep_text_apart, 0, (int)lab_count());
	tcase_add_test(t, states_keep_text_apart);
	tcase_add_test(t, scene_titles_stay_readable_small);
	suite_add_tcase(s, t);
	return s;
}
