/*
 * Undo's history (src/app/history.c) on a lab whose state is a tally of its
 * input, so that what an Undo or Redo left is known exactly: the same
 * input fed again at once is one entry of the log, Undo takes back one of
 * its repeats, Redo feeds it again, and the log is bounded.
 */

#include <stdlib.h>
#include <string.h>

#include "app/history.h"
#include "app/journal.h"
#include "testutil.h"

/*
 * The tally lab: 'k' completes an action (one more mark), 's' is a setting
 * (settled), 'h' starts something half done, which the next 'k' completes.
 * Each key is also folded into a hash of the whole sequence, in order.
 */
typedef struct {
	int marks, settings;
	unsigned long hash;
	bool half, done;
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
	.clear = tally_clear,
	.progress = tally_progress,
};

typedef struct {
	History h;
	void *state;
} Run;

static void run_start(Run *r)
{
	history_start(&r->h, 64, 48);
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
}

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

/* A log of max entries takes no more: Undo then says the history is full. */
START_TEST(log_is_bounded)
{
	Run r;
	run_start(&r);
	r.h.max = 4;
	feed(&r, "ks", 2); /* four entries: k s k s */
	ck_assert_ptr_null(history_undo(&r.h, &tally_lab, &r.state)); /* k s, to redo: k s */
	ck_assert_ptr_null(history_redo(&r.h, &tally_lab, &r.state)); /* k s k */
	feed(&r, "s", 1);
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_ptr_null(r.h.lost);
	feed(&r, "k", 1); /* a fifth entry */
	ck_assert_uint_eq(r.h.n, 4);
	ck_assert_str_eq(history_undo(&r.h, &tally_lab, &r.state),
	                 "cannot undo: the lab's history is full (2^20 entries)");
	assert_tally(&r, tally_of("ksksk", 1));
	ck_assert_uint_eq(r.h.inputs, 5);
	run_free(&r);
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
	suite_add_tcase(s, tc);
	return s;
}
