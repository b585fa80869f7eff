#include <stdlib.h>
#include <string.h>

#include "app/script.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Every command of the format parses to the event it names. */
START_TEST(good_lines)
{
	Script s;
	char err[256];
	const char *text =
		"# a comment line\n"
		"click 1 120 80        # button x y\n"
		"press 3 -5 7\n"
		"motion 200 150\n"
		"release 1 200 150\n"
		"key b\n"
		"key Return\n"
		"key ctrl+q\n"
		"menu Boundary fill   # trailing comment\n"
		"tick 500\n"
		"\n"
		"   \t\n"
		"resize 640 480";
	ck_assert_msg(script_parse(text, &s, err, sizeof err), "%s", err);
	ck_assert_uint_eq(s.n, 10);
	ck_assert_int_eq(s.steps[0].kind, STEP_CLICK);
	ck_assert_int_eq(script_event(&s.steps[0]).button, 1);
	ck_assert_int_eq(script_event(&s.steps[0]).x, 120);
	ck_assert_int_eq(script_event(&s.steps[0]).y, 80);
	ck_assert_int_eq(s.steps[0].line, 2);
	ck_assert_int_eq(script_event(&s.steps[1]).type, EV_PRESS);
	ck_assert_int_eq(script_event(&s.steps[1]).x, -5);
	ck_assert_int_eq(script_event(&s.steps[2]).type, EV_MOTION);
	ck_assert_int_eq(script_event(&s.steps[3]).type, EV_RELEASE);
	ck_assert_uint_eq(script_event(&s.steps[4]).key, 'b');
	ck_assert_uint_eq(script_event(&s.steps[5]).key, KEY_RETURN);
	ck_assert_uint_eq(script_event(&s.steps[6]).key, 'q');
	ck_assert_uint_eq(script_event(&s.steps[6]).mods, MOD_CTRL);
	ck_assert_int_eq(s.steps[7].kind, STEP_MENU);
	ck_assert_str_eq(s.steps[7].label, "Boundary fill");
	ck_assert_uint_eq(script_event(&s.steps[8]).ms, 500);
	ck_assert_int_eq(script_event(&s.steps[9]).width, 640);
	ck_assert_int_eq(s.steps[9].line, 13);
	script_free(&s);
}
END_TEST

/*
 * A menu label has as many words as it has: "Edges left, right, bottom, top
 * (Hearn & Baker)" is eight, which the other commands' word limit refused.
 */
START_TEST(long_menu_labels)
{
	Script s;
	char err[256];
	const char *text = "menu Edges left, right, bottom, top (Hearn & Baker)\n"
	                   "menu a b c d e f g h i j k l m n o p q r s t u v w x y z\n";
	ck_assert_msg(script_parse(text, &s, err, sizeof err), "%s", err);
	ck_assert_uint_eq(s.n, 2);
	ck_assert_str_eq(s.steps[0].label, "Edges left, right, bottom, top (Hearn & Baker)");
	ck_assert_str_eq(s.steps[1].label, "a b c d e f g h i j k l m n o p q r s t u v w x y z");
	script_free(&s);
	ck_assert(!script_parse("key a b c d e f g h i", &s, err, sizeof err));
	ck_assert_ptr_nonnull(strstr(err, "1: too many words"));
}
END_TEST

/* Each bad line is refused with its line number and what was expected. */
START_TEST(bad_lines)
{
	static const struct {
		const char *text;
		const char *want; /* the start of the message */
	} cases[] = {
		{"click 1 2", "1: expected 'BUTTON X Y'"},
		{"\nclick 9 1 1", "2: expected a button number"},
		{"click 1 x 2", "1: expected integer coordinates"},
		{"click 1 2000000000 2", "1: expected integer coordinates"},
		{"motion 1", "1: expected 'motion X Y'"},
		{"motion 1 2 3", "1: expected 'motion X Y'"},
		{"key", "1: expected 'key NAME'"},
		{"key NoSuchKey", "1: expected 'key NAME'"},
		{"menu", "1: expected 'menu LABEL'"},
		{"menu   # only a comment", "1: expected 'menu LABEL'"},
		{"tick -1", "1: expected 'tick MS'"},
		{"tick 10ms", "1: expected 'tick MS'"},
		{"tick 3600001", "1: expected 'tick MS'"},
		{"resize 0 10", "1: expected 'resize W H'"},
		{"jump 1 2", "1: unknown command"},
		{"click 1 1 1\n\n\nfrobnicate", "4: unknown command"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		Script s;
		char err[256] = "";
		ck_assert_msg(!script_parse(cases[i].text, &s, err, sizeof err), "case %zu parsed", i);
		ck_assert_msg(strncmp(err, cases[i].want, strlen(cases[i].want)) == 0,
		              "case %zu: '%s', want '%s...'", i, err, cases[i].want);
		ck_assert_uint_eq(s.n, 0); /* nothing half-parsed is kept */
		ck_assert_ptr_null(s.steps);
	}
}
END_TEST

/* A NUL byte anywhere is a bad line naming its number, and nothing is kept. */
START_TEST(nul_bytes_refused)
{
	static const struct {
		const char *data;
		size_t len;
		const char *want;
	} cases[] = {
		{"click 1 10 10\n\0click 1 x y\n", 27, "2: a NUL byte"},
		{"\0click 1 10 10\n", 15, "1: a NUL byte"},
		{"click 1 10 10\0", 14, "1: a NUL byte"},
		{"# comment\0\n", 11, "1: a NUL byte"},
		{"key a\n\n\n\0", 9, "4: a NUL byte"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		Script s;
		char err[256] = "";
		ck_assert_int_eq(script_parse_buffer(cases[i].data, cases[i].len, &s, err, sizeof err),
		                 SCRIPT_ERR_BAD);
		ck_assert_msg(strncmp(err, cases[i].want, strlen(cases[i].want)) == 0,
		              "case %zu: '%s', want '%s...'", i, err, cases[i].want);
		ck_assert_uint_eq(s.n, 0);
	}
	/* The same bytes without the NUL parse: it is the NUL that is refused. */
	Script s;
	char err[256];
	ck_assert_int_eq(script_parse_buffer("click 1 10 10\nclick 1 2 3\n", 26, &s, err, sizeof err),
	                 SCRIPT_OK);
	ck_assert_uint_eq(s.n, 2);
	script_free(&s);
}
END_TEST

/* Keysym names: letters, named keys and F keys; nonsense is unknown. */
START_TEST(key_names)
{
	ck_assert_uint_eq(key_from_name("a"), 'a');
	ck_assert_uint_eq(key_from_name("plus"), '+');
	ck_assert_uint_eq(key_from_name("space"), ' ');
	ck_assert_uint_eq(key_from_name("Escape"), KEY_ESCAPE);
	ck_assert_uint_eq(key_from_name("F1"), KEY_F1);
	ck_assert_uint_eq(key_from_name("F12"), KEY_F12);
	ck_assert_uint_eq(key_from_name("F13"), 0);
	ck_assert_uint_eq(key_from_name("F0"), 0);
	ck_assert_uint_eq(key_from_name("F01"), 0);
	ck_assert_uint_eq(key_from_name("escape"), 0);
	ck_assert_uint_eq(key_from_name(""), 0);
}
END_TEST

/* Accelerator labels read as a person would type them. */
START_TEST(key_labels)
{
	char b[32];
	key_label('q', MOD_CTRL, b, sizeof b);
	ck_assert_str_eq(b, "Ctrl+q");
	key_label(KEY_F(5), 0, b, sizeof b);
	ck_assert_str_eq(b, "F5");
	key_label(KEY_RETURN, 0, b, sizeof b);
	ck_assert_str_eq(b, "Enter");
	key_label('+', 0, b, sizeof b);
	ck_assert_str_eq(b, "+");
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("script");
	TCase *t = tcase_create("parse");
	tcase_add_test(t, good_lines);
	tcase_add_test(t, long_menu_labels);
	tcase_add_test(t, bad_lines);
	tcase_add_test(t, nul_bytes_refused);
	tcase_add_test(t, key_names);
	tcase_add_test(t, key_labels);
	suite_add_tcase(s, t);
	return s;
}
