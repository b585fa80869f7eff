/*
 * The XDG user directories (userdirs.h) as xdg-user-dirs writes them and
 * the shell reads them, and Ctrl+S's directory: $XDG_PICTURES_DIR, else
 * user-dirs.dirs, else the working directory.
 */

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/snapshot.h"
#include "app/userdirs.h"
#include "testutil.h"

static const char *find(const char *text, const char *key)
{
	static char out[512];
	return userdirs_parse(text, key, "/home/ann", out, sizeof out) ? out : NULL;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The forms the desktop writes, and the lines that are no value. */
START_TEST(parses_as_the_shell_would)
{
	static const struct {
		const char *text, *want;
	} cases[] = {
		{"XDG_PICTURES_DIR=\"$HOME/Pictures\"\n", "/home/ann/Pictures"},
		{"# comment\nXDG_DESKTOP_DIR=\"$HOME/Desktop\"\nXDG_PICTURES_DIR=\"$HOME/Bilder\"",
		 "/home/ann/Bilder"},
		{"XDG_PICTURES_DIR=\"/srv/lab/pics\"\n", "/srv/lab/pics"},
		{"XDG_PICTURES_DIR=\"$HOME/\"\n", "/home/ann"},
		{"XDG_PICTURES_DIR=\"$HOME\"\n", "/home/ann"},
		{"  XDG_PICTURES_DIR=\"$HOME/My \\\"Pics\\\"\"\n", "/home/ann/My \"Pics\""},
		{"XDG_PICTURES_DIR=\"$HOME/Fotos\"\nXDG_PICTURES_DIR=\"$HOME/Later\"\n",
		 "/home/ann/Later"},
		{"XDG_PICTURES_DIR=\"$HOME/Caf\xc3\xa9\"\n", "/home/ann/Caf\xc3\xa9"},
		{"XDG_PICTURES_DIR=\"$HOMEWORK/x\"\n", NULL},
		{"XDG_PICTURES_DIR=\"relative\"\n", NULL},
		{"XDG_PICTURES_DIR=$HOME/unquoted\n", NULL},
		{"XDG_PICTURES_DIR=\"$HOME/unterminated\n", NULL},
		{"XDG_PICTURES_DIRS=\"$HOME/x\"\n", NULL},
		{"#XDG_PICTURES_DIR=\"$HOME/x\"\n", NULL},
		{"", NULL},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const char *got = find(cases[i].text, "XDG_PICTURES_DIR");
		if (!cases[i].want)
			ck_assert_msg(!got, "case %zu: '%s' taken", i, got);
		else
			ck_assert_msg(got && !strcmp(got, cases[i].want), "case %zu: '%s', want '%s'", i,
			              got ? got : "(none)", cases[i].want);
	}
	char small[8];
	ck_assert(!userdirs_parse("XDG_PICTURES_DIR=\"/a/long/path\"", "XDG_PICTURES_DIR", "/h",
	                          small, sizeof small));
}
END_TEST

/* snapshot_dir: the variable, then the file (when its directory exists), then the working directory. */
START_TEST(pictures_dir_order)
{
	const char *tmp = getenv("TMPDIR");
	char home[300], config[400], pics[400], file[440], cwd[400], dir[400];
	snprintf(home, sizeof home, "%s/cglab-userdirs-XXXXXX", tmp && *tmp ? tmp : "/tmp");
	ck_assert_ptr_nonnull(mkdtemp(home));
	snprintf(config, sizeof config, "%s/config", home);
	snprintf(pics, sizeof pics, "%s/Pictures", home);
	ck_assert_int_eq(mkdir(config, 0755), 0);
	snprintf(file, sizeof file, "%s/user-dirs.dirs", config);
	FILE *f = fopen(file, "w");
	ck_assert_ptr_nonnull(f);
	fprintf(f, "XDG_PICTURES_DIR=\"$HOME/Pictures\"\n");
	fclose(f);
	setenv("HOME", home, 1);
	setenv("XDG_CONFIG_HOME", config, 1);
	unsetenv("XDG_PICTURES_DIR");
	ck_assert_ptr_nonnull(getcwd(cwd, sizeof cwd));
	/* The file names a directory that does not exist yet: the working directory. */
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, cwd);
	ck_assert_int_eq(mkdir(pics, 0755), 0);
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, pics);
	/* Exported, the variable wins; empty or relative, it is not there. */
	setenv("XDG_PICTURES_DIR", config, 1);
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, config);
	setenv("XDG_PICTURES_DIR", "", 1);
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, pics);
	/* Without XDG_CONFIG_HOME the file is ~/.config/user-dirs.dirs. */
	unsetenv("XDG_CONFIG_HOME");
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, cwd);
	unsetenv("XDG_PICTURES_DIR");
	rmdir(pics);
	unlink(file);
	rmdir(config);
	rmdir(home);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("userdirs");
	TCase *t = tcase_create("userdirs");
	tcase_add_test(t, parses_as_the_shell_would);
	tcase_add_test(t, pictures_dir_order);
	suite_add_tcase(s, t);
	return s;
}
