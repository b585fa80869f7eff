/*
 * The Fill lab in a real window under a private Xvfb: a leaked fill with its
 * message, and a stepped fill with the zoom (its factor changed by the
 * wheel) and the trace table, show exactly the headless render of the same
 * input.  Skips (exit 77) where no Xvfb is installed.
 */

#include "xrun.h"

/* The window is 640x480: the house's roof rises to (320, 67) above the seeds. */
static const char *const leaked = "key H\nkey b\nkey 8\nclick 1 320 150\nmotion 30 450\n";

static const char *const stepped =
	"key H\nkey o\nkey b\nkey 8\nclick 1 320 100\n"
	"key z\nkey T\nkey Right\nkey Right\nkey Right\nkey Right\nkey Left\n"
	"click 4 500 200\nmotion 30 450\n";

static void window_shows(const char *script)
{
	Run r = {0};
	run_start(&r, "fill", NULL);
	inject(&r, "fill", script);
	long d = shows_render(&r, "fill", script, 30000);
	ck_assert_msg(d == 0, "%ld pixels differ from the headless render of:\n%s", d, script);
	run_close(&r);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The leak's message and the framed swatch, in the window. */
START_TEST(leak_message_in_window)
{
	window_shows(leaked);
}
END_TEST

/* Stepping keys, the zoom's wheel and the table panel, in the window. */
START_TEST(stepped_fill_in_window)
{
	window_shows(stepped);
}
END_TEST

Suite *make_suite(void)
{
	xrun_skip_without_xvfb();
	Suite *s = suite_create("xfill");
	TCase *t = xrun_case("depth24", xrun_start_24);
	tcase_add_test(t, leak_message_in_window);
	tcase_add_test(t, stepped_fill_in_window);
	suite_add_tcase(s, t);
	return s;
}
