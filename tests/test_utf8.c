/* UTF-8 decoding, and Latin-1 taken for what is not UTF-8 (utf8.h). */

#include <stdlib.h>
#include <string.h>

#include "cglab/utf8.h"
#include "testutil.h"

/* Well-formed and ill-formed sequences, by RFC 3629's table. */
START_TEST(validity)
{
	static const char *const good[] = {"", "ascii", "caf\xc3\xa9", "\xe2\x98\x83",
	                                   "\xf0\x9f\x98\x80", "\xf4\x8f\xbf\xbf", "\xed\x9f\xbf"};
	static const char *const bad[] = {
		"caf\xe9",         /* Latin-1 */
		"\xc0\xaf",        /* overlong '/' */
		"\xe0\x80\xaf",    /* overlong, three bytes */
		"\xed\xa0\x80",    /* a surrogate */
		"\xf4\x90\x80\x80", /* past U+10FFFF */
		"\xc3",            /* cut short */
		"\x80",            /* a lone continuation */
		"\xf8\x88\x80\x80\x80", /* five bytes */
	};
	for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
		ck_assert_msg(utf8_valid(good[i]), "good %zu refused", i);
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		ck_assert_msg(!utf8_valid(bad[i]), "bad %zu taken", i);
}
END_TEST

/* utf8_next: code points, an ill-formed byte as itself, and the end. */
START_TEST(decoding)
{
	const char *s = "a\xc3\xa9\xe2\x98\x83\xf0\x9f\x98\x80\xe9z";
	static const uint32_t want[] = {'a', 0xe9, 0x2603, 0x1f600, 0xe9, 'z', 0, 0};
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
		ck_assert_uint_eq(utf8_next(&s), want[i]);
	ck_assert_int_eq(*s, 0);
}
END_TEST

/* utf8_or_latin1 keeps UTF-8 and converts Latin-1, byte for code point. */
START_TEST(latin1_fallback)
{
	char *same = utf8_or_latin1("Gr\xc3\xa4" "fik");
	ck_assert_str_eq(same, "Gr\xc3\xa4" "fik");
	char *latin = utf8_or_latin1("Gr\xe4" "fik \xff\xa0");
	ck_assert_str_eq(latin, "Gr\xc3\xa4" "fik \xc3\xbf\xc2\xa0");
	ck_assert(utf8_valid(latin));
	free(same);
	free(latin);
}
END_TEST

/*
 * utf8_count and utf8_prefix against utf8_next walking a copy of the first
 * n bytes, NUL-terminated there (a sequence cut at n is then ill-formed, as
 * both count it): strings of well-formed, cut and stray pieces, every n, k.
 */
START_TEST(count_and_prefix)
{
	static const char *const pieces[] = {"a", " ", "\xc3\xa9", "\xe2\x98\x83", "\xf0\x9f\x98\x80",
	                                     "\xe9", "\x80", "\xc3", "\xe2\x98", "\xc0\xaf", "\xed\xa0\x80"};
	srand(31);
	for (int round = 0; round < 300; round++) {
		char s[64] = "";
		for (int i = 0; i < 8; i++)
			strcat(s, pieces[rand() % (int)(sizeof pieces / sizeof pieces[0])]);
		size_t len = strlen(s);
		for (size_t n = 0; n <= len; n++) {
			char head[64];
			memcpy(head, s, n);
			head[n] = '\0';
			const char *p = head;
			size_t steps = 0;
			for (;;) {
				ck_assert_uint_eq(utf8_prefix(s, n, steps), (size_t)(p - head));
				if (!utf8_next(&p))
					break;
				steps++;
			}
			ck_assert_uint_eq(utf8_count(s, n), steps);
			ck_assert_uint_eq(utf8_prefix(s, n, steps + 5), n);
		}
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("utf8");
	TCase *t = tcase_create("utf8");
	tcase_add_test(t, validity);
	tcase_add_test(t, decoding);
	tcase_add_test(t, latin1_fallback);
	tcase_add_test(t, count_and_prefix);
	suite_add_tcase(s, t);
	return s;
}
