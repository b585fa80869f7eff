/*
 * The effects of the Borland calls that the corpus's other suites call
 * without asserting: fillellipse's pixels (tests/bgi/smiley.c) against a
 * midpoint ellipse computed from its decision function (bgioracle.c), and sound's
 * bell (tests/bgi/clock.c) on a terminal and nowhere else.
 */

#include <stdint.h>
#include <string.h>

#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

/* The smiley: three fillellipses, their outlines in the current colour, and an arc of the core's circle. */
START_TEST(test_smiley_fillellipse)
{
	Run r;
	run("smiley", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	oracle_fillellipse(&want, 320, 240, 120, 100, ega[14], ega[14]);
	oracle_fillellipse(&want, 275, 200, 15, 25, ega[0], ega[1]);
	oracle_fillellipse(&want, 365, 200, 15, 25, ega[0], ega[1]);
	oracle_arc(&want, 320, 250, 200, 340, 70, ega[4]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* sound(440) then nosound(): one bell on a terminal's standard error; nothing on a file's. */
START_TEST(test_sound_rings_the_terminal_bell)
{
	Run r;
	run("clock", &(RunOpts){.tty_stderr = true}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.err, "\a");
	run_done(&r);
	run("clock", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.err, "");
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi effects");
	TCase *tc = tcase_create("effects");
	tcase_add_test(tc, test_smiley_fillellipse);
	tcase_add_test(tc, test_sound_rings_the_terminal_bell);
	suite_add_tcase(s, tc);
	return s;
}
