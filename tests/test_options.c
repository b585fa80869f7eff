#include <stdarg.h>
#include <string.h>

#include "app/number.h"
#include "app/options.h"
#include "testutil.h"

static bool parse(Options *o, char *err, const char *a0, ...)
{
	static char *argv[16] = {"cglab"}; /* o->argv points here: it must outlive the call */
	int argc = 1;
	va_list ap;
	va_start(ap, a0);
	for (const char *a = a0; a && argc < 15; a = va_arg(ap, const char *))
		argv[argc++] = (char *)a;
	va_end(ap);
	return options_parse(argc, argv, o, err, 256);
}

/* No options: a window on $DISPLAY at the default size, the home screen. */
START_TEST(defaults)
{
	Options o;
	char err[256];
	ck_assert(parse(&o, err, NULL));
	ck_assert_int_eq(o.mode, MODE_WINDOW);
	ck_assert_ptr_null(o.display);
	ck_assert_ptr_null(o.lab);
	ck_assert(!o.geometry.has_size);
}
END_TEST

/* The window options are taken as X programs take them. */
START_TEST(window_options)
{
	Options o;
	char err[256];
	ck_assert(parse(&o, err, "-display", ":3", "-geometry", "640x480+10-20", "--lab", "lines",
	                "--no-shm", NULL));
	ck_assert_str_eq(o.display, ":3");
	ck_assert(o.geometry.has_size && o.geometry.has_pos);
	ck_assert_int_eq(o.geometry.width, 640);
	ck_assert_int_eq(o.geometry.y, 20);
	ck_assert(o.geometry.y_negative && !o.geometry.x_negative);
	ck_assert_str_eq(o.lab, "lines");
	ck_assert(o.no_shm);
}
END_TEST

/* --render takes a lab, a size, a script and an output. */
START_TEST(render_options)
{
	Options o;
	char err[256];
	ck_assert(parse(&o, err, "--render", "primitives", "--size", "320x200", "--script", "s.txt",
	                "-o", "out.ppm", NULL));
	ck_assert_int_eq(o.mode, MODE_RENDER);
	ck_assert_str_eq(o.lab, "primitives");
	ck_assert_int_eq(o.width, 320);
	ck_assert_int_eq(o.height, 200);
	ck_assert_str_eq(o.script, "s.txt");
	ck_assert_str_eq(o.output, "out.ppm");
}
END_TEST

/* Geometry strings: every X form, and the malformed ones refused. */
START_TEST(geometries)
{
	Geometry g;
	ck_assert(parse_geometry("800x600", &g) && g.has_size && !g.has_pos);
	ck_assert(parse_geometry("+5+6", &g) && !g.has_size && g.has_pos && g.x == 5 && g.y == 6);
	ck_assert(parse_geometry("1x1-0-0", &g) && g.x_negative && g.y_negative);
	static const char *const bad[] = {"", "800", "800x", "x600", "0x10", "10x0", "9000x10",
	                                  "10x10+5", "10x10+5+", "10x10+a+b", "-5x10", "10x10+1+2z",
	                                  "10X10junk"};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		ck_assert_msg(!parse_geometry(bad[i], &g), "'%s' accepted", bad[i]);
}
END_TEST

/* Bad usage is a one-line message naming the problem. */
START_TEST(bad_usage)
{
	Options o;
	char err[256];
	ck_assert(!parse(&o, err, "--frobnicate", NULL));
	ck_assert_ptr_nonnull(strstr(err, "unknown option '--frobnicate'"));
	ck_assert(!parse(&o, err, "-geometry", NULL));
	ck_assert_ptr_nonnull(strstr(err, "needs a value"));
	ck_assert(!parse(&o, err, "-geometry", "big", NULL));
	ck_assert_ptr_nonnull(strstr(err, "bad geometry 'big'"));
	ck_assert(!parse(&o, err, "--render", "lines", NULL));
	ck_assert_ptr_nonnull(strstr(err, "-o OUT.ppm"));
	ck_assert(!parse(&o, err, "--render", "lines", "--size", "10x", "-o", "x", NULL));
	ck_assert_ptr_nonnull(strstr(err, "bad size '10x'"));
	ck_assert(!parse(&o, err, "--render", "lines", "-o", "x", "--no-shm", NULL));
	ck_assert(!parse(&o, err, "--size", "10x10", NULL));
	ck_assert(!strchr(err, '\n'));
	ck_assert(!parse(&o, err, "--render", "lines", "-o", "", NULL));
	ck_assert_ptr_nonnull(strstr(err, "'-o' needs a value, not an empty one"));
	ck_assert(!parse(&o, err, "--script", "", NULL));
}
END_TEST

/* --help and --version win over everything after them. */
START_TEST(help_and_version)
{
	Options o;
	char err[256];
	ck_assert(parse(&o, err, "--help", "--bogus", NULL));
	ck_assert_int_eq(o.mode, MODE_HELP);
	ck_assert(parse(&o, err, "--version", NULL));
	ck_assert_int_eq(o.mode, MODE_VERSION);
	ck_assert(parse(&o, err, "--list", NULL));
	ck_assert_int_eq(o.mode, MODE_LIST);
}
END_TEST

/* Options that contradict each other are refused, each with one line naming both. */
START_TEST(contradictions)
{
	static const struct {
		const char *argv[8];
		const char *want;
	} cases[] = {
		{{"--render", "lines", "-o", "x.ppm", "--list"}, "'--list' and '--render' contradict"},
		{{"--list", "--lab", "lines"}, "'--list' and '--lab' contradict"},
		{{"--list", "--script", "s.txt"}, "'--list' and '--script' contradict"},
		{{"--list", "-geometry", "10x10"}, "'--list' and '-geometry' contradict"},
		{{"--lab", "lines", "--render", "anim", "-o", "x.ppm"},
		 "'--render' and '--lab' contradict"},
		{{"--render", "anim", "-o", "x.ppm", "-display", ":1"}, "'--render' and '-display'"},
		{{"--render", "anim", "-o", "x.ppm", "-g", "10x10"}, "'--render' and '-g' contradict"},
		{{"--render", "anim", "-o", "x.ppm", "--no-shm"}, "'--render' and '--no-shm'"},
		{{"--render", "anim", "-o", "x.ppm", "--frame-log", "l"}, "'--render' and '--frame-log'"},
		{{"--render", "anim", "-o", "x.ppm", "--fps", "5"}, "--fps goes with --frames"},
		{{"--frames", "3", "-o", "f%d.ppm"}, "go with --render"},
		{{"-o", "x.ppm"}, "go with --render"},
		{{"--lab", "lines", "--lab", "fill"}, "'--lab' is given twice"},
		{{"--render", "lines", "--render", "fill", "-o", "x"}, "'--render' is given twice"},
		{{"--render", "lines", "-o", "a", "--output", "b"}, "'--output' is given twice"},
		{{"-d", ":1", "-display", ":2"}, "'-display' is given twice"},
		{{"--fps", "5", "--fps", "6"}, "'--fps' is given twice"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		char *argv[10] = {"cglab"};
		int argc = 1;
		for (const char *const *a = cases[i].argv; *a; a++)
			argv[argc++] = (char *)*a;
		Options o;
		char err[256] = "";
		ck_assert_msg(!options_parse(argc, argv, &o, err, sizeof err), "case %zu accepted", i);
		ck_assert_msg(strstr(err, cases[i].want), "case %zu: '%s', want '%s'", i, err,
		              cases[i].want);
		ck_assert_msg(!strchr(err, '\n'), "case %zu: more than one line", i);
	}
	/* The same options without the contradiction are taken. */
	Options o;
	char err[256];
	ck_assert_msg(parse(&o, err, "--render", "anim", "--frames", "2", "--fps", "5", "-o",
	                    "f%d.ppm", NULL), "%s", err);
	ck_assert_msg(parse(&o, err, "--lab", "lines", "--fps", "30", "--script", "s", NULL), "%s",
	              err);
	ck_assert_msg(parse(&o, err, "--render", "anim", "--frames", "2", "-o", "-", NULL), "%s", err);
}
END_TEST

/* Numbers are digits only: no white space and no '+', as one parser reads them everywhere. */
START_TEST(strict_numbers)
{
	static const char *const bad[] = {" 5", "+5", "5 ", "\t5", "0x5", "5.0", "", "-", "1e2",
	                                  "--5", "+-5"};
	Options o;
	char err[256];
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		ck_assert_msg(!parse(&o, err, "--fps", bad[i], NULL), "--fps '%s' accepted", bad[i]);
		ck_assert_msg(!parse(&o, err, "--render", "anim", "-o", "f%d", "--frames", bad[i], NULL),
		              "--frames '%s' accepted", bad[i]);
	}
	ck_assert(parse(&o, err, "--fps", "07", NULL));
	ck_assert_int_eq(o.fps, 7);
	long v;
	ck_assert(parse_whole("-12", -20, 20, &v) && v == -12);
	ck_assert(!parse_whole(" -12", -20, 20, &v));
	ck_assert(!parse_whole("+12", -20, 20, &v));
	Geometry g;
	ck_assert(!parse_geometry("+5x10", &g));
	ck_assert(!parse_geometry("10x+10", &g));
	ck_assert(!parse_geometry("10x 10", &g));
	ck_assert(!parse_geometry("10x10++5+5", &g));
	ck_assert(!parse_geometry("10x10+5+ 5", &g));
	int w, h;
	ck_assert(!parse_size(" 10x10", &w, &h));
}
END_TEST

/*
 * The X options as Xt programs take them: =WxH, -title, -iconic, -rv and +rv,
 * abbreviated one-dash names while unambiguous, and the command line kept
 * for WM_COMMAND.
 */
START_TEST(x_conventions)
{
	Options o;
	char err[256];
	ck_assert_msg(parse(&o, err, "-geom", "=300x200-4-5", "-disp", ":3", "-ti", "T", "-ic",
	                    NULL), "%s", err);
	ck_assert(o.geometry.has_size && o.geometry.width == 300 && o.geometry.height == 200);
	ck_assert(o.geometry.has_pos && o.geometry.x_negative && o.geometry.y_negative);
	ck_assert(o.geometry.x == 4 && o.geometry.y == 5);
	ck_assert_str_eq(o.display, ":3");
	ck_assert_str_eq(o.title, "T");
	ck_assert(o.iconic);
	ck_assert_int_eq(o.argc, 8);
	ck_assert_str_eq(o.argv[0], "cglab");
	ck_assert_str_eq(o.argv[7], "-ic");
	ck_assert(parse(&o, err, "-rv", NULL) && o.light && o.theme_given);
	ck_assert(parse(&o, err, "-reverse", NULL) && o.light);
	ck_assert(parse(&o, err, "+rv", NULL) && !o.light && o.theme_given);
	ck_assert(parse(&o, err, "=+1+2", NULL) == false); /* a geometry is no option */
	ck_assert(!parse(&o, err, "-rv", "--theme", "dark", NULL));
	ck_assert_ptr_nonnull(strstr(err, "both choose the theme"));
	ck_assert(!parse(&o, err, "-rv", "+rv", NULL));
	ck_assert_ptr_nonnull(strstr(err, "given twice"));
	/* -fore is -foreground; -f is -fg or -foreground, the same option; -xy is nothing. */
	ck_assert(parse(&o, err, "-fore", "red", NULL) && !strcmp(o.foreground, "red"));
	ck_assert(parse(&o, err, "-f", "red", NULL) && !strcmp(o.foreground, "red"));
	ck_assert(!parse(&o, err, "-xy", NULL));
	ck_assert_ptr_nonnull(strstr(err, "unknown option '-xy'"));
	/* Ambiguous: -re is -reverse or -render?  -render has two dashes: only -reverse. */
	ck_assert(parse(&o, err, "-re", NULL) && o.light);
	/* Two dashes are never abbreviated. */
	ck_assert(!parse(&o, err, "--geom", "10x10", NULL));
	ck_assert(!parse(&o, err, "--render", "lines", "-o", "x.png", "-title", "T", NULL));
	ck_assert(!parse(&o, err, "--render", "lines", "-o", "x.png", "-iconic", NULL));
	Geometry g;
	ck_assert(parse_geometry("=10x20", &g) && g.has_size && !g.has_pos);
	ck_assert(!parse_geometry("=", &g));
	ck_assert(!parse_geometry("==10x20", &g));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("options");
	TCase *t = tcase_create("parse");
	tcase_add_test(t, defaults);
	tcase_add_test(t, window_options);
	tcase_add_test(t, render_options);
	tcase_add_test(t, geometries);
	tcase_add_test(t, bad_usage);
	tcase_add_test(t, help_and_version);
	tcase_add_test(t, contradictions);
	tcase_add_test(t, strict_numbers);
	tcase_add_test(t, x_conventions);
	suite_add_tcase(s, t);
	return s;
}
