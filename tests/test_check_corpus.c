/*
 * fuzz_check's checked-in seeds (fuzz/corpus/check, made by make
 * fuzz-seeds) against the one list of kinds (src/check/kindlist.c): a
 * seed named KIND.FIXTURE-PART has KIND's index in check_kinds as its
 * first byte, and every kind has seeds.  A kind added to the list without
 * seeds, or the list reordered without the seeds made again, fails here.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/kinds.h"
#include "testutil.h"

static int kind_index(const char *name, size_t len)
{
	for (int i = 0; i < check_nkinds; i++)
		if (strlen(check_kinds[i]->name) == len && !strncmp(check_kinds[i]->name, name, len))
			return i;
	return -1;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(seeds_name_their_kind)
{
	const char *top = getenv("top_srcdir");
	char dir[1024], path[1400];
	snprintf(dir, sizeof dir, "%s/fuzz/corpus/check", top ? top : ".");
	DIR *d = opendir(dir);
	ck_assert_msg(d != NULL, "cannot open %s", dir);
	int seeds[64] = {0};
	ck_assert_int_le(check_nkinds, 64);
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		const char *dot = strchr(e->d_name, '.');
		ck_assert_msg(dot != NULL, "%s: a seed is named KIND.FIXTURE-PART", e->d_name);
		int k = kind_index(e->d_name, (size_t)(dot - e->d_name));
		ck_assert_msg(k >= 0, "%s: no kind of that name in check_kinds", e->d_name);
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		FILE *f = fopen(path, "rb");
		ck_assert_msg(f != NULL, "cannot open %s", path);
		int first = fgetc(f);
		fclose(f);
		ck_assert_msg(first == k, "%s: its first byte is %d, %s's index in check_kinds is %d "
		              "(make fuzz-seeds)", e->d_name, first, check_kinds[k]->name, k);
		seeds[k]++;
	}
	closedir(d);
	for (int k = 0; k < check_nkinds; k++)
		ck_assert_msg(seeds[k] > 0, "the kind %s has no seed in %s (a fixture "
		              "tests/check/%s_*.c, then make fuzz-seeds)", check_kinds[k]->name, dir,
		              check_kinds[k]->name);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("check_corpus");
	TCase *t = tcase_create("seeds");
	tcase_add_test(t, seeds_name_their_kind);
	suite_add_tcase(s, t);
	return s;
}
