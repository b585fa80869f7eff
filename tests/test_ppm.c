#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cglab/ppm.h"
#include "testutil.h"

static char dir[1024];

/* make_dir makes a fresh directory under $TMPDIR (else /tmp) for one test. */
static void make_dir(void)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(dir, sizeof dir, "%s/cglab-ppm-XXXXXX", tmp && *tmp ? tmp : "/tmp");
	ck_assert_ptr_nonnull(mkdtemp(dir));
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Saving then loading gives back every pixel exactly. */
START_TEST(round_trip)
{
	make_dir();
	Canvas c, d;
	canvas_new(&c, 13, 7);
	for (int i = 0; i < 13 * 7; i++)
		c.pixels[i] = (uint32_t)(i * 0x010203 + 0x405060) & 0xffffff;
	char path[1100];
	snprintf(path, sizeof path, "%s/a.ppm", dir);
	ck_assert_int_eq(ppm_save(path, &c), PPM_OK);
	ck_assert_int_eq(ppm_load(path, &d), PPM_OK);
	ck_assert_int_eq(d.width, 13);
	ck_assert_int_eq(d.height, 7);
	ck_assert_int_eq(memcmp(c.pixels, d.pixels, 13 * 7 * 4), 0);
	unlink(path);
	rmdir(dir);
	canvas_free(&c);
	canvas_free(&d);
}
END_TEST

/* The header is the plain P6 form, with RGB bytes after it. */
START_TEST(header_and_bytes)
{
	Canvas c;
	canvas_new(&c, 2, 1);
	c.pixels[0] = 0x010203;
	c.pixels[1] = 0xfffefd;
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	ck_assert_int_eq(ppm_write(f, &c), PPM_OK);
	fclose(f);
	static const char want[] = "P6\n2 1\n255\n\x01\x02\x03\xff\xfe\xfd";
	ck_assert_uint_eq(len, sizeof want - 1);
	ck_assert_int_eq(memcmp(buf, want, len), 0);
	free(buf);
	canvas_free(&c);
}
END_TEST

/* Comments in the header are skipped. */
START_TEST(decode_comments)
{
	static const unsigned char data[] = "P6 # a comment\n1 # width\n1\n255\n\x10\x20\x30";
	Canvas c;
	ck_assert_int_eq(ppm_decode(data, sizeof data - 1, &c), PPM_OK);
	ck_assert_uint_eq(c.pixels[0], 0x102030);
	canvas_free(&c);
}
END_TEST

/* Truncated, wrong magic, wrong maxval and absurd sizes are refused. */
START_TEST(decode_rejects_bad_input)
{
	Canvas c;
	static const struct {
		const char *data;
		PpmStatus want;
	} cases[] = {
		{"P3\n1 1\n255\n000", PPM_ERR_FORMAT},
		{"P6\n2 2\n255\n\x01\x02\x03", PPM_ERR_FORMAT},
		{"P6\n1 1\n65535\n\x01\x02\x03\x04\x05\x06", PPM_ERR_FORMAT},
		{"P6\n0 1\n255\n", PPM_ERR_SIZE},
		{"P6\n99999 1\n255\n", PPM_ERR_SIZE},
		{"P6\n1", PPM_ERR_FORMAT},
		{"", PPM_ERR_FORMAT},
		{"P6\n-1 1\n255\n", PPM_ERR_FORMAT},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		PpmStatus st = ppm_decode((const unsigned char *)cases[i].data, strlen(cases[i].data), &c);
		ck_assert_msg(st == cases[i].want, "case %zu: got %d", i, st);
		ck_assert_ptr_null(c.pixels);
	}
}
END_TEST

/* A failed save (no such directory) leaves no file. */
START_TEST(failed_save_leaves_nothing)
{
	make_dir();
	Canvas c;
	canvas_new(&c, 3, 3);
	char path[1100];
	snprintf(path, sizeof path, "%s/missing/x.ppm", dir);
	ck_assert_int_eq(ppm_save(path, &c), PPM_ERR_IO);
	ck_assert_int_eq(errno, ENOENT);
	ck_assert_int_eq(rmdir(dir), 0); /* the directory was left empty */
	canvas_free(&c);
}
END_TEST

/* Saving over an existing file replaces it whole. */
START_TEST(save_replaces)
{
	make_dir();
	Canvas a, b, r;
	canvas_new(&a, 40, 40);
	canvas_new(&b, 2, 2);
	canvas_clear(&b, 0x123456);
	char path[1100];
	snprintf(path, sizeof path, "%s/x.ppm", dir);
	ck_assert_int_eq(ppm_save(path, &a), PPM_OK);
	ck_assert_int_eq(ppm_save(path, &b), PPM_OK);
	ck_assert_int_eq(ppm_load(path, &r), PPM_OK);
	ck_assert_int_eq(r.width, 2);
	ck_assert_uint_eq(r.pixels[3], 0x123456);
	unlink(path);
	ck_assert_int_eq(rmdir(dir), 0);
	canvas_free(&a);
	canvas_free(&b);
	canvas_free(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("ppm");
	TCase *t = tcase_create("io");
	tcase_add_test(t, round_trip);
	tcase_add_test(t, header_and_bytes);
	tcase_add_test(t, decode_comments);
	tcase_add_test(t, decode_rejects_bad_input);
	tcase_add_test(t, failed_save_leaves_nothing);
	tcase_add_test(t, save_replaces);
	suite_add_tcase(s, t);
	return s;
}
