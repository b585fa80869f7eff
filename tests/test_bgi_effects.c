/*
 * The effects of the Borland calls that the corpus's other suites call
 * without asserting: fillellipse's pixels (tests/bgi/smiley.c) against a
 * midpoint ellipse computed from its decision function (bgioracle.c), sound's
 * bell (tests/bgi/clock.c) on a terminal and nowhere else and nosound's end
 * of the tone (siren.c), restorecrtmode's text screen until setgraphmode
 * (textgraph.c), and the limits getmaxcolor, getpalettesize, getmaxmode
 * and getcolor against the state they report (sysinfo.c).
 */

#include <stdint.h>
#include <string.h>

#include "cglab/circle.h"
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

/*
 * sound starts the tone with a bell and nosound ends it: the siren's 19
 * rising sound() calls are one tone until its nosound (one bell), then
 * each of three beeps between nosounds its own bell.  The light's last
 * flash is RED.
 */
START_TEST(test_nosound_ends_the_tone)
{
	Run r;
	run("siren", &(RunOpts){.tty_stderr = true}, &r);
	ck_assert_str_eq(r.err, "\a\a\a\a");
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	oracle_fillellipse(&want, 320, 240, 40, 40, ega[4], ega[15]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * restorecrtmode is the text screen until setgraphmode: the program's
 * getch between them reads the terminal (standard input's 'b', not the
 * headless Escape), the getch after setgraphmode the device again
 * (Escape); setgraphmode cleared the yellow circle.
 */
START_TEST(test_restorecrtmode_and_back)
{
	Run r;
	run("textgraph", &(RunOpts){.input = "b"}, &r);
	ck_assert_str_eq(r.out, "Bigger or smaller circle (b/s)? b\n27\n");
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, 320, 240, 150, ega[10]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * The limits are the state's: getmaxcolor + 1 colours, getpalettesize
 * getpalette's size, getmaxmode the driver's highest mode (getmoderange)
 * and the mode DETECT chose, getcolor each setcolor's colour, getmaxcolor
 * the same in every mode up to getmaxmode and the next mode invalid;
 * the picture getmaxcolor + 1 bars, each in its colour.
 */
START_TEST(test_limits_reflect_the_state)
{
	Run r;
	run("sysinfo", &(RunOpts){0}, &r);
	ck_assert_str_eq(r.out, "15 16 16 2 0 2 2\n"
	                        "0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 \n"
	                        "0 640 x 200 VGA 15|0 640 x 350 VGA 15|0 640 x 480 VGA 15|-10\n");
	ck_assert(r.have_pic);
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++)
			ck_assert_uint_eq(canvas_get(&r.pic, x, y, 0), ega[x / 40]);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi effects");
	TCase *tc = tcase_create("effects");
	tcase_add_test(tc, test_smiley_fillellipse);
	tcase_add_test(tc, test_sound_rings_the_terminal_bell);
	tcase_add_test(tc, test_nosound_ends_the_tone);
	tcase_add_test(tc, test_restorecrtmode_and_back);
	tcase_add_test(tc, test_limits_reflect_the_state);
	suite_add_tcase(s, tc);
	return s;
}
