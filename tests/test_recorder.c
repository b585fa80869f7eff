/*
 * The recorder: which events become which script lines, and that a recorded
 * session, parsed and replayed into a fresh shell, draws the same picture
 * as the shell that lived it.
 */

#include <stdlib.h>
#include <string.h>

#include "app/recorder.h"
#include "labutil.h"

/* A shell and its recorder: every event is recorded, then given to the shell. */
typedef struct {
	App *app;
	Recorder rec;
	char text[8192];
	size_t len;
} Session;

static void append(Session *s, const char *lines)
{
	size_t n = strlen(lines);
	ck_assert(s->len + n < sizeof s->text);
	memcpy(s->text + s->len, lines, n + 1);
	s->len += n;
}

static void session_start(Session *s, const char *lab)
{
	s->app = app_new(LAB_W, LAB_H);
	if (lab)
		app_open(s->app, lab_find(lab));
	s->len = 0;
	s->text[0] = 0;
	char lines[1024];
	recorder_start(&s->rec, s->app, lines, sizeof lines);
	append(s, lines);
}

/* As the window does (x11/loop.c): a Quit that quits or only asked leaves its own line out. */
static void feed(Session *s, Event ev)
{
	char lines[1024];
	size_t own;
	recorder_event(&s->rec, s->app, &ev, lines, sizeof lines, &own);
	app_event(s->app, &ev);
	recorder_drop_quit(&s->rec, s->app, lines, own);
	append(s, lines);
}

/* The window manager's close, which the window gives the shell unrecorded. */
static void wm_close(Session *s)
{
	app_close(s->app);
}

static void session_finish(Session *s)
{
	char lines[1024];
	recorder_finish(&s->rec, lines, sizeof lines);
	append(s, lines);
}

/* The lines after the two comment lines of the header. */
static const char *body(const Session *s)
{
	const char *p = strchr(s->text, '\n');
	return strchr(p + 1, '\n') + 1;
}

/* Plain motions collapse to the last before the next event; drags keep every motion. */
START_TEST(motions_kept_and_dropped)
{
	Session s;
	session_start(&s, "curves");
	feed(&s, (Event){.type = EV_MOTION, .x = 1, .y = 2});
	feed(&s, (Event){.type = EV_MOTION, .x = 3, .y = 4});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 3, .y = 4});
	feed(&s, (Event){.type = EV_MOTION, .x = 5, .y = 6, .button = 1});
	feed(&s, (Event){.type = EV_MOTION, .x = 7, .y = 8, .button = 1});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 7, .y = 8});
	feed(&s, (Event){.type = EV_MOTION, .x = 9, .y = 9});
	feed(&s, (Event){.type = EV_MOTION, .x = 10, .y = 10});
	feed(&s, (Event){.type = EV_TICK, .ms = 16, .wall = 3600});
	feed(&s, (Event){.type = EV_MOTION, .x = 11, .y = 12});
	feed(&s, (Event){.type = EV_RESIZE, .width = 300, .height = 200});
	session_finish(&s);
	ck_assert_str_eq(body(&s), "resize 640 480\nkey F8\n"
	                           "motion 3 4\npress 1 3 4\nmotion 5 6\nmotion 7 8\nrelease 1 7 8\n"
	                           "motion 10 10\ntick 16\nmotion 11 12\nresize 300 200\n");
	app_free(s.app);
}
END_TEST

/* Keys by keysym name with modifiers; nameless keys dropped; menus by label, or key when the label repeats. */
START_TEST(keys_and_menus)
{
	Session s;
	session_start(&s, "primitives");
	feed(&s, (Event){.type = EV_KEY, .key = '+'});
	feed(&s, (Event){.type = EV_KEY, .key = 'x', .mods = MOD_CTRL | MOD_ALT});
	feed(&s, (Event){.type = EV_KEY, .key = KEY_RETURN});
	feed(&s, (Event){.type = EV_KEY, .key = 0xffe3}); /* Control_L alone */
	feed(&s, (Event){.type = EV_MENU, .id = app_menu_find(s.app, "Quad strip")});
	/* "Lines" is both a primitive type and, later in the menu, the Lines lab. */
	size_t n;
	const MenuEntry *e = app_menu(s.app, &n);
	int lab_entry = -1;
	for (size_t i = 0; i < n; i++)
		if (e[i].label && !strcmp(e[i].label, "Lines"))
			lab_entry = (int)i;
	ck_assert_int_ne(lab_entry, app_menu_find(s.app, "Lines"));
	feed(&s, (Event){.type = EV_MENU, .id = lab_entry});
	session_finish(&s);
	ck_assert_str_eq(body(&s), "resize 640 480\nkey F2\nkey plus\nkey ctrl+alt+x\nkey Return\n"
	                           "menu Quad strip\nkey F3\n");
	ck_assert_ptr_eq(app_lab(s.app), &lab_lines);
	app_free(s.app);
}
END_TEST

/* A recorded session starting on the home screen replays, in any lab, to the same picture. */
START_TEST(recorded_session_replays)
{
	Session s;
	session_start(&s, NULL);
	feed(&s, (Event){.type = EV_MOTION, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_MOTION, .x = 200, .y = 200});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 200, .y = 200});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 200, .y = 200});
	feed(&s, (Event){.type = EV_KEY, .key = 'd'});
	feed(&s, (Event){.type = EV_MOTION, .x = 300, .y = 100});
	feed(&s, (Event){.type = EV_MOTION, .x = 350, .y = 120});
	session_finish(&s);
	Canvas lived, replayed;
	ck_assert(canvas_new(&lived, LAB_W, LAB_H));
	app_draw(s.app, &lived);
	App *b = lab_run("fill", s.text, &replayed);
	ck_assert_int_eq(memcmp(lived.pixels, replayed.pixels, (size_t)LAB_W * LAB_H * 4), 0);
	canvas_free(&lived);
	canvas_free(&replayed);
	app_free(b);
	app_free(s.app);
}
END_TEST

/*
 * The session lived and its recording replayed draw the same window, the
 * help overlay with them, at the end.
 */
static void replays_as_lived(Session *s, const char *lab)
{
	session_finish(s);
	Canvas lived, replayed;
	ck_assert(canvas_new(&lived, LAB_W, LAB_H));
	app_draw(s->app, &lived);
	App *b = lab_run(lab, s->text, &replayed);
	size_t n = (size_t)LAB_W * LAB_H, i = 0;
	while (i < n && lived.pixels[i] == replayed.pixels[i])
		i++;
	ck_assert_msg(i == n, "the replay of\n%s\ndiffers from the window first at (%zu, %zu)",
	              s->text, i % LAB_W, i / LAB_W);
	canvas_free(&lived);
	canvas_free(&replayed);
	app_free(b);
	app_free(s->app);
}

/*
 * A close that asks and a Ctrl+Q that asks are left out of the recording,
 * and the replay still draws what the window drew: over the help overlay
 * (h, a close that asks, then a click, which closes the help in both and
 * reaches no lab), and without it (a close, then a click that draws).
 */
START_TEST(unrecorded_close_replays)
{
	Session s;
	session_start(&s, "lines");
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 300, .y = 200});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 300, .y = 200});
	feed(&s, (Event){.type = EV_KEY, .key = 'h'});
	wm_close(&s);
	ck_assert(app_quit_asked(s.app));
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 200, .y = 300});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 200, .y = 300});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 400, .y = 100});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 400, .y = 100});
	ck_assert(!app_quit_requested(s.app));
	replays_as_lived(&s, "lines");

	session_start(&s, "lines");
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 100, .y = 140});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 250, .y = 60});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 250, .y = 60});
	feed(&s, (Event){.type = EV_KEY, .key = 'q', .mods = MOD_CTRL});
	ck_assert(app_quit_asked(s.app));
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 300, .y = 200});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 300, .y = 200});
	wm_close(&s);
	feed(&s, (Event){.type = EV_KEY, .key = 'h'});
	replays_as_lived(&s, "lines");
	ck_assert_msg(!strstr(body(&s), "ctrl+q"), "the Ctrl+Q that asked is recorded:\n%s", s.text);
}
END_TEST

/* The keys of an animated translation in the Transformations lab (test_lab_transform). */
static const Event animated_step[] = {
	{.type = EV_KEY, .key = 'a'}, {.type = EV_KEY, .key = 't'}, {.type = EV_KEY, .key = '2'},
	{.type = EV_KEY, .key = '0'}, {.type = EV_KEY, .key = '0'}, {.type = EV_KEY, .key = ' '},
	{.type = EV_KEY, .key = '0'}, {.type = EV_KEY, .key = KEY_RETURN},
};

/*
 * While the question a close asked stands, the window goes on living:
 * the ticks of an animation, and a drag's motions and release, neither
 * answer it nor are left out with it.  An animated translation (800 ms)
 * closed 160 ms in, then 60 ticks and a click, replays to the animation's
 * end; a press in Curves, a close, then the drag and its release, replays
 * to the point moved, and the click after it adds a point (not the one a
 * drag never released would move there).
 */
START_TEST(question_keeps_ticks_and_drags)
{
	Session s;
	session_start(&s, "transform");
	for (size_t i = 0; i < sizeof animated_step / sizeof *animated_step; i++)
		feed(&s, animated_step[i]);
	for (int i = 0; i < 10; i++)
		feed(&s, (Event){.type = EV_TICK, .ms = 16});
	ck_assert(app_animating(s.app));
	wm_close(&s);
	ck_assert(app_quit_asked(s.app));
	for (int i = 0; i < 60; i++)
		feed(&s, (Event){.type = EV_TICK, .ms = 16});
	ck_assert(!app_animating(s.app));
	ck_assert(app_quit_asked(s.app));
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 500, .y = 100});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 500, .y = 100});
	replays_as_lived(&s, "transform");

	session_start(&s, "curves");
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 100, .y = 300});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 100, .y = 300});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 300, .y = 300});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 300, .y = 300});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 200, .y = 100});
	wm_close(&s);
	ck_assert(app_quit_asked(s.app));
	feed(&s, (Event){.type = EV_MOTION, .x = 250, .y = 150, .button = 1});
	feed(&s, (Event){.type = EV_MOTION, .x = 320, .y = 120, .button = 1});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 320, .y = 120});
	ck_assert(app_quit_asked(s.app));
	feed(&s, (Event){.type = EV_MOTION, .x = 400, .y = 400});
	feed(&s, (Event){.type = EV_PRESS, .button = 1, .x = 400, .y = 400});
	feed(&s, (Event){.type = EV_RELEASE, .button = 1, .x = 400, .y = 400});
	ck_assert(!app_quit_asked(s.app));
	replays_as_lived(&s, "curves");
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("recorder");
	TCase *t = tcase_create("recorder");
	tcase_add_test(t, motions_kept_and_dropped);
	tcase_add_test(t, keys_and_menus);
	tcase_add_test(t, recorded_session_replays);
	tcase_add_test(t, unrecorded_close_replays);
	tcase_add_test(t, question_keeps_ticks_and_drags);
	suite_add_tcase(s, t);
	return s;
}
