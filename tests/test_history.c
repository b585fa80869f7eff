/*
 * Undo's history (src/app/history.c) on a lab whose state is a tally of its
 * input, so that what an Undo or Redo left is known exactly: the same
 * input fed again at once is one entry of the log, Undo takes back one of
 * its repeats, Redo feeds it again, a run of the window's ticks is one
 * entry, and the log is bounded.  Then the window's ticks through the App
 * (as the window feeds them) in the Transformations lab, where Undo must
 * leave the animation where the ticks left it.
 */

#include <stdlib.h>
#include <string.h>

#include "app/history.h"
#include "app/journal.h"
#include "labutil.h"

/*
 * The tally lab: 'k' completes an action (one more mark), 's' is a setting
 * (settled), 'h' starts something half done, which the next 'k' completes.
 * Each key is also folded into a hash of the whole sequence, in order.
 */
typedef struct {
	int marks, settings;
	unsigned long hash;
	bool half, done;
	unsigned long long ms; /* the ticks' time, in all */
	double wall;           /* the last tick's */
} Tally;

static void *tally_create(int w, int h)
{
	(void)w;
	(void)h;
	return calloc(1, sizeof(Tally));
}

static void tally_destroy(void *self) { free(self); }

static bool tally_key(void *self, unsigned key, unsigned mods)
{
	Tally *t = self;
	(void)mods;
	t->hash = t->hash * 131 + key;
	if (key == 'k') {
		t->marks++;
		t->half = false;
		t->done = true;
	} else if (key == 's') {
		t->settings++;
	} else if (key == 'h') {
		t->half = true;
	}
	return true;
}

static bool tally_tick(void *self, unsigned ms, double wall)
{
	Tally *t = self;
	t->ms += ms;
	t->wall = wall;
	return true;
}

static bool tally_clear(void *self)
{
	Tally *t = self;
	t->marks = 0;
	return true;
}

static LabProgress tally_progress(void *self)
{
	Tally *t = self;
	return lab_progress(&t->done, !t->half);
}

static const Lab tally_lab = {
	.name = "tally",
	.create = tally_create,
	.destroy = tally_destroy,
	.key = tally_key,
	.tick = tally_tick,
	.clear = tally_clear,
	.progress = tally_progress,
};

typedef struct {
	History h;
	void *state;
} Run;

static void run_start(Run *r)
{
	history_start(&r->h, 64, 48, 0);
	r->state = tally_create(64, 48);
	ck_assert_ptr_nonnull(r->state);
}

static void run_free(Run *r)
{
	tally_destroy(r->state);
	history_free(&r->h);
}

/* Feeds each key of keys, times times over. */
static void feed(Run *r, const char *keys, int times)
{
	for (int i = 0; i < times; i++)
		for (const char *k = keys; *k; k++)
			history_feed(&r->h, &tally_lab, r->state,
			             (Input){.kind = INPUT_EVENT, .ev = {.type = EV_KEY, .key = (unsigned char)*k}});
}

/* The tally a fresh lab has after keys, times times over: the oracle. */
static Tally tally_of(const char *keys, int times)
{
	Run r;
	run_start(&r);
	for (int i = 0; i < times; i++)
		for (const char *k = keys; *k; k++)
			tally_key(r.state, (unsigned char)*k, 0);
	Tally t = *(Tally *)r.state;
	run_free(&r);
	return t;
}

static void assert_tally(const Run *r, Tally want)
{
	const Tally *t = r->state;
	ck_assert_int_eq(t->marks, want.marks);
	ck_assert_int_eq(t->settings, want.settings);
	ck_assert_uint_eq(t->hash, want.hash);
	ck_assert_uint_eq(t->ms, want.ms);
	ck_assert(t->wall == want.wall);
}

/*
 * The ticks of the window (src/x11/loop.c) at 60 Hz: the whole
 * milliseconds since the animation started, less those sent, so 16, 17,
 * 17 in turn; each with the time of day it was sent at, from 10:00.
 */
typedef struct {
	unsigned long long ms;
	int sent;
} Clock;

static Event window_tick(Clock *c)
{
	unsigned long long now = (unsigned long long)++c->sent * 1000 / 60;
	Event ev = {.type = EV_TICK, .ms = (unsigned)(now - c->ms), .wall = 36000 + now / 1000.0};
	c->ms = now;
	return ev;
}

/* Feeds n window ticks; the tally gets them too when oracle is not NULL. */
static void feed_ticks(Run *r, Clock *c, int n, Tally *oracle)
{
	for (int i = 0; i < n; i++) {
		Event ev = window_tick(c);
		if (oracle)
			tally_tick(oracle, ev.ms, ev.wall);
		history_feed(&r->h, &tally_lab, r->state, (Input){.kind = INPUT_EVENT, .ev = ev});
	}
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* 100000 marks in a row are one entry; Undo takes back one mark at a time, Redo gives it back. */
START_TEST(repeats_are_one_entry)
{
	Run r;
	run_start(&r);
	feed(&r, "k", 100000);
	ck_assert_uint_eq(r.h.n, 1);
	ck_assert_uint_eq(r.h.inputs, 100000);
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, tally_of("k", 99999));
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, tally_of("k", 99998));
	ck_assert_uint_eq(r.h.inputs, 99998);
	ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, tally_of("k", 99999));
	ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, tally_of("k", 100000));
	ck_assert_str_eq(history_redo(&r.h, &tally_lab, &r.state), "nothing to redo");
	ck_assert_uint_eq(r.h.n, 1);
	run_free(&r);
}
END_TEST

/*
 * Settings repeated before and after marks, and a half-done 'h' before the
 * last mark: each Undo goes back to the settled point before the last
 * mark, as without repeats.
 */
START_TEST(undo_through_repeats)
{
	Run r;
	run_start(&r);
	feed(&r, "s", 3);
	feed(&r, "k", 2);
	feed(&r, "s", 4);
	feed(&r, "h", 2);
	feed(&r, "k", 1);
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	/* The 'h's and the mark go; the settings after the second mark stay. */
	Tally want = tally_of("sss", 1);
	tally_key(&want, 'k', 0);
	tally_key(&want, 'k', 0);
	for (int i = 0; i < 4; i++)
		tally_key(&want, 's', 0);
	assert_tally(&r, want);
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	want = tally_of("sss", 1);
	tally_key(&want, 'k', 0);
	assert_tally(&r, want);
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, tally_of("sss", 1));
	ck_assert_str_eq(history_undo(&r.h, &tally_lab, &r.state), "nothing to undo");
	/* Redo all three marks: the settings and the half-done keys come back in order. */
	for (int i = 0; i < 3; i++)
		ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state));
	want = tally_of("sss", 1);
	const char *rest = "kkssss" "hhk";
	for (const char *k = rest; *k; k++)
		tally_key(&want, (unsigned char)*k, 0);
	assert_tally(&r, want);
	run_free(&r);
}
END_TEST

/*
 * A log of max entries takes no more: Undo then says the history is full,
 * and the journal's inputs end with that.
 */
START_TEST(log_is_bounded)
{
	Run r;
	run_start(&r);
	history_free(&r.h);
	history_start(&r.h, 64, 48, 4);
	feed(&r, "ks", 2); /* four entries: k s k s */
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state)); /* k s, to redo: k s */
	ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state)); /* k s k */
	feed(&r, "s", 1);
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_ptr_null(r.h.lost);
	feed(&r, "k", 1); /* a fifth entry */
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_str_eq(history_undo(&r.h, &tally_lab, &r.state),
	                 "cannot undo: the lab's history is full (4 entries)");
	assert_tally(&r, tally_of("ksksk", 1));
	ck_assert_uint_eq(r.h.inputs, 5);
	char out[256];
	journal_inputs(&r.h, &tally_lab, out, sizeof out);
	ck_assert_str_eq(out, "key k\nkey s\nkey k\nkey s\nthe input after this is not kept "
	                      "(cannot undo: the lab's history is full (4 entries))\n");
	run_free(&r);
}
END_TEST

/*
 * A mark, an hour of the window's ticks (216000 of them, 16 or 17 ms, each
 * with its time of day), a mark and a minute more are four entries.  Undo
 * takes back the second mark and keeps the hour: its entry, replayed as
 * one tick, leaves the tally its time and the last time of day.  Redo
 * gives back the mark and the minute after it whole.
 */
START_TEST(window_ticks_are_one_entry)
{
	Run r;
	run_start(&r);
	Clock c = {0};
	Tally hour = tally_of("k", 1);
	feed(&r, "k", 1);
	feed_ticks(&r, &c, 216000, &hour);
	ck_assert_uint_eq(hour.ms, 3600000);
	Tally all = hour;
	tally_key(&all, 'k', 0);
	feed(&r, "k", 1);
	feed_ticks(&r, &c, 3600, &all);
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_uint_eq(r.h.inputs, 2 + 216000 + 3600);
	assert_tally(&r, all);
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, hour);
	ck_assert_uint_eq(r.h.inputs, 1 + 216000);
	ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state));
	assert_tally(&r, all);
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_uint_eq(r.h.inputs, 2 + 216000 + 3600);
	char out[256];
	journal_inputs(&r.h, &tally_lab, out, sizeof out);
	ck_assert_str_eq(out, "key k\n3600000 ms of animation time\nkey k\n60000 ms of animation time\n");
	run_free(&r);
}
END_TEST

/* The keys of an animated translation in the Transformations lab (test_lab_transform). */
static const char animated_step[] = "key a\nkey t\nkey 2\nkey 0\nkey 0\nkey space\nkey 0\nkey Return\n";

/* Feeds app n window ticks, through app_event as the window does. */
static void app_ticks(App *a, Clock *c, int n)
{
	for (int i = 0; i < n; i++) {
		Event ev = window_tick(c);
		app_event(a, &ev);
	}
}

/*
 * Through the App as the window feeds it: an animated translation, its
 * 800 ms in 48 window ticks, then a second translation, undone.  With a
 * cap of 24 entries (CGLAB_HISTORY_MAX) the 48 ticks fit only as one.
 * Undo leaves the lab as the ticks left it, its animation over: 48 steps
 * of 16/800 and 17/800 sum to 0.9999999999999999, so a lab adding
 * fractions would still be animating live and not after the replay.
 */
START_TEST(undo_replays_window_ticks)
{
	setenv("CGLAB_HISTORY_MAX", "24", 1);
	App *live = app_new(LAB_W, LAB_H), *undone = app_new(LAB_W, LAB_H);
	unsetenv("CGLAB_HISTORY_MAX");
	ck_assert_ptr_nonnull(live);
	ck_assert_ptr_nonnull(undone);
	App *apps[2] = {live, undone};
	for (int i = 0; i < 2; i++) {
		ck_assert(app_open(apps[i], lab_find("transform")));
		lab_replay(apps[i], animated_step);
		Clock c = {0};
		app_ticks(apps[i], &c, 48);
		ck_assert_uint_eq(c.ms, 800);
	}
	lab_replay(undone, "key t\nkey 5\nkey 0\nkey space\nkey 0\nkey Return\nkey ctrl+z\n");
	char st[256];
	app_status(undone, st, sizeof st);
	ck_assert_msg(!strstr(st, "cannot undo"), "%s", st);
	ck_assert(!app_animating(live));
	ck_assert(!app_animating(undone));
	Canvas a, b;
	ck_assert(canvas_new(&a, LAB_W, LAB_H));
	ck_assert(canvas_new(&b, LAB_W, LAB_H));
	app_draw(live, &a);
	app_draw(undone, &b);
	ck_assert_int_eq(memcmp(a.pixels, b.pixels, (size_t)LAB_W * LAB_H * 4), 0);
	canvas_free(&a);
	canvas_free(&b);
	app_free(live);
	app_free(undone);
}
END_TEST

/* Two lines in the Lines lab, and a third. */
static const char two_lines[] = "click 1 100 100\nclick 1 500 300\nclick 1 200 400\nclick 1 600 100\n";
static const char third_line[] = "click 1 100 300\nclick 1 300 500\n";

/*
 * Through the App with CGLAB_HISTORY_MAX=4: two lines fill the Lines lab's
 * history; Undo says so, naming the cap, and takes nothing back; a third
 * line is drawn as without the Undo (tests/test_undo_full.sh does the same
 * through cglab).
 */
START_TEST(app_undo_says_full)
{
	setenv("CGLAB_HISTORY_MAX", "4", 1);
	App *a = app_new(LAB_W, LAB_H);
	unsetenv("CGLAB_HISTORY_MAX");
	ck_assert_ptr_nonnull(a);
	ck_assert(app_open(a, lab_find("lines")));
	lab_replay(a, two_lines);
	lab_replay(a, "key ctrl+z\n");
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "cannot undo: the lab's history is full (4 entries)"), "%s", st);
	lab_replay(a, third_line);
	char script[256];
	snprintf(script, sizeof script, "%s%s", two_lines, third_line);
	Canvas got, want;
	ck_assert(canvas_new(&got, LAB_W, LAB_H));
	app_draw(a, &got);
	App *b = lab_run("lines", script, &want);
	ck_assert_int_eq(memcmp(got.pixels, want.pixels, (size_t)LAB_W * LAB_H * 4), 0);
	canvas_free(&got);
	canvas_free(&want);
	app_free(a);
	app_free(b);
}
END_TEST

/* The journal lists an entry of repeats once, with how many. */
START_TEST(journal_counts_repeats)
{
	Run r;
	run_start(&r);
	feed(&r, "k", 1000);
	feed(&r, "s", 1);
	char out[256];
	journal_inputs(&r.h, &tally_lab, out, sizeof out);
	ck_assert_str_eq(out, "key k (1000 times)\nkey s\n");
	run_free(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("history");
	TCase *tc = tcase_create("core");
	tcase_add_test(tc, repeats_are_one_entry);
	tcase_add_test(tc, undo_through_repeats);
	tcase_add_test(tc, log_is_bounded);
	tcase_add_test(tc, journal_counts_repeats);
	tcase_add_test(tc, window_ticks_are_one_entry);
	tcase_add_test(tc, undo_replays_window_ticks);
	tcase_add_test(tc, app_undo_says_full);
	suite_add_tcase(s, tc);
	return s;
}
