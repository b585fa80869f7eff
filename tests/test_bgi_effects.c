/*
 * The effects of the Borland calls that the corpus's other suites call
 * without asserting: fillellipse's pixels (tests/bgi/smiley.c) against a
 * midpoint ellipse computed from its decision function (bgioracle.c), sound's
 * bell (tests/bgi/clock.c) on a terminal and nowhere else and nosound's end
 * of the tone (siren.c), restorecrtmode's text screen until setgraphmode
 * (textgraph.c), and the limits getmaxcolor, getpalettesize, getmaxmode
 * and getcolor against the state they report (sysinfo.c), and in every
 * driver's every mode against Borland's table (drivers.c).
 */

#include <stdint.h>
#include <string.h>

#include "cglab/circle.h"
#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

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
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++)
			canvas_put(&want, x, y, ega[x / 40]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * Turbo C's table of modes (its graphics.h and reference guide): each
 * driver (CGA 1, MCGA 2, EGA 3, EGA64 4, EGAMONO 5, IBM8514 6, HERCMONO 7,
 * ATT400 8, VGA 9, PC3270 10) with its modes' numbers, sizes and colours,
 * and its BGI file.  The palette size is the number of colours, as the
 * EGA's 16.  The mode names: the CGA's, EGA's, EGA64's, VGA's and MCGAHI's,
 * and HERCMONOHI's "720 x 348 HERCULES", as Free Pascal's Graph unit (which
 * keeps Borland's names) and another BGI library name them; the MCGA's
 * four-colour modes (Graph calls them "CGA C0"..) and the ATT's, EGAMONO's
 * and PC3270's are in Borland's pattern, not found in a reference.
 */
static const struct {
	int driver, mode, width, height, colors;
	const char *file; /* NULL: a 256-colour mode */
	const char *name;
} borland_modes[] = {
	{1, 0, 320, 200, 4, "CGA", "320 x 200 CGA C0"},      {1, 1, 320, 200, 4, "CGA", "320 x 200 CGA C1"},
	{1, 2, 320, 200, 4, "CGA", "320 x 200 CGA C2"},      {1, 3, 320, 200, 4, "CGA", "320 x 200 CGA C3"},
	{1, 4, 640, 200, 2, "CGA", "640 x 200 CGA"},         {2, 0, 320, 200, 4, "CGA", "320 x 200 MCGA C0"},
	{2, 1, 320, 200, 4, "CGA", "320 x 200 MCGA C1"},     {2, 2, 320, 200, 4, "CGA", "320 x 200 MCGA C2"},
	{2, 3, 320, 200, 4, "CGA", "320 x 200 MCGA C3"},     {2, 4, 640, 200, 2, "CGA", "640 x 200 MCGA"},
	{2, 5, 640, 480, 2, "CGA", "640 x 480 MCGA"},        {3, 0, 640, 200, 16, "EGAVGA", "640 x 200 EGA"},
	{3, 1, 640, 350, 16, "EGAVGA", "640 x 350 EGA"},     {4, 0, 640, 200, 16, "EGAVGA", "640 x 200 EGA64"},
	{4, 1, 640, 350, 4, "EGAVGA", "640 x 350 EGA64"},    {5, 3, 640, 350, 2, "EGAVGA", "640 x 350 EGAMONO"},
	{6, 0, 640, 480, 256, NULL, NULL},                   {6, 1, 1024, 768, 256, NULL, NULL},
	{7, 0, 720, 348, 2, "HERC", "720 x 348 HERCULES"},   {8, 0, 320, 200, 4, "ATT", "320 x 200 ATT C0"},
	{8, 1, 320, 200, 4, "ATT", "320 x 200 ATT C1"},      {8, 2, 320, 200, 4, "ATT", "320 x 200 ATT C2"},
	{8, 3, 320, 200, 4, "ATT", "320 x 200 ATT C3"},      {8, 4, 640, 200, 2, "ATT", "640 x 200 ATT"},
	{8, 5, 640, 400, 2, "ATT", "640 x 400 ATT"},         {9, 0, 640, 200, 16, "EGAVGA", "640 x 200 VGA"},
	{9, 1, 640, 350, 16, "EGAVGA", "640 x 350 VGA"},     {9, 2, 640, 480, 16, "EGAVGA", "640 x 480 VGA"},
	{10, 0, 720, 350, 2, "PC3270", "720 x 350 PC3270"},
};
enum { NOT_DETECTED = -2, INVALID_DRIVER = -4, INVALID_MODE = -10 }; /* Borland's grNotDetected, ... */

/* The driver's last mode in the table. */
static int last_mode(int driver)
{
	int last = -1;
	for (size_t i = 0; i < sizeof borland_modes / sizeof borland_modes[0]; i++)
		if (borland_modes[i].driver == driver)
			last = borland_modes[i].mode;
	return last;
}

/*
 * initgraph in each driver's every mode: the size, getmaxcolor and
 * getpalettesize of Borland's table, getmaxmode the driver's last mode,
 * getdrivername its BGI file and getmodename the mode's name; the 256-colour IBM 8514 is not detected (*graphdriver and
 * graphresult grNotDetected), a mode past a driver's range is
 * grInvalidMode and a driver past PC3270 grInvalidDriver.  After
 * initwindow(300, 200), setgraphmode(getgraphmode()) keeps the window's
 * size (its mode, VGAHI, is 640 x 480 elsewhere).  The picture is
 * CGAC1's bars of colours 0..3 and 6, shown in palette 1 (black, light
 * cyan, light magenta, white), 6 as 6 & 3.
 */
START_TEST(test_every_driver_and_mode)
{
	Run r;
	run("drivers", &(RunOpts){0}, &r);
	/* drivers.c's main is void, so its exit status is undefined (as
	 * cglab-graphics(3) says; it is not 0 in the sanitizer build): that
	 * it ran to its end is its whole output and its picture. */
	const char *got = r.out;
	for (size_t i = 0; i < sizeof borland_modes / sizeof borland_modes[0]; i++) {
		char want[160];
		int d = borland_modes[i].driver, m = borland_modes[i].mode;
		int w = borland_modes[i].width, h = borland_modes[i].height, k = borland_modes[i].colors;
		if (borland_modes[i].file)
			snprintf(want, sizeof want, "%d %d: %d %d %d %d %d %s %s\n", d, m, w - 1, h - 1, k - 1, k,
			         last_mode(d), borland_modes[i].file, borland_modes[i].name);
		else
			snprintf(want, sizeof want, "%d %d: %d %d\n", d, m, NOT_DETECTED, NOT_DETECTED);
		ck_assert_msg(strncmp(got, want, strlen(want)) == 0, "got \"%.60s\", want \"%s\"", got, want);
		got = strchr(got, '\n');
		ck_assert_ptr_nonnull(got);
		got++;
	}
	char tail[64];
	snprintf(tail, sizeof tail, "%d %d\n%d %d\n", INVALID_MODE, INVALID_DRIVER, 300 - 1, 200 - 1);
	ck_assert_str_eq(got, tail);

	ck_assert(r.have_pic);
	const uint32_t shown[5] = {ega[0], ega[11], ega[13], ega[15], ega[13]};
	Canvas want;
	ck_assert(canvas_new(&want, 320, 200));
	for (int y = 0; y < 200; y++)
		for (int x = 0; x < 320; x++)
			canvas_put(&want, x, y, shown[x / 64]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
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
	tcase_add_test(tc, test_every_driver_and_mode);
	suite_add_tcase(s, tc);
	return s;
}
