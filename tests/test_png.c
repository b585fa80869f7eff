/*
 * PNG output: libpng's own reader is the oracle.  Every picture written is
 * decoded back with libpng and compared with the canvas (and with the PPM
 * of the same frame), its text chunks read back, and two encodings of one
 * frame compared byte for byte.
 */

#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/imgformat.h"
#include "app/snapshot.h"
#include "cglab/ppm.h"
#include "labutil.h"
#include "pngdecode.h"

typedef struct {
	char *data;
	size_t len;
} Buf;

/* Encodes c in fmt into memory. */
static Buf encode(const Canvas *c, ImageFormat fmt, const ImageText *t, size_t n)
{
	Buf b = {0};
	FILE *f = open_memstream(&b.data, &b.len);
	ck_assert_ptr_nonnull(f);
	char err[256] = "";
	ck_assert_msg(image_write(f, fmt, c, t, n, err, sizeof err), "%s", err);
	ck_assert_int_eq(fclose(f), 0);
	return b;
}

/* Decodes a PNG with libpng into a new canvas; texts (if not NULL) gets key=value lines. */
static void decode(const Buf *b, Canvas *out, char *texts, size_t textlen)
{
	png_decode(fmemopen(b->data, b->len, "rb"), "the PNG", DECODE_CRC_DEFAULT, out, texts,
	           textlen);
}

/* Whether the bytes needle[0..n) occur in b. */
static bool contains(const Buf *b, const char *needle, size_t n)
{
	for (size_t i = 0; i + n <= b->len; i++)
		if (memcmp(b->data + i, needle, n) == 0)
			return true;
	return false;
}

/* Reports the first differing pixel of two canvases of the same size. */
static void assert_same_pixels(const Canvas *a, const Canvas *b)
{
	ck_assert_int_eq(a->width, b->width);
	ck_assert_int_eq(a->height, b->height);
	for (int y = 0; y < a->height; y++)
		if (memcmp(a->pixels + y * a->stride, b->pixels + y * b->stride,
		           (size_t)a->width * 4) != 0)
			for (int x = 0; x < a->width; x++)
				ck_assert_msg(a->pixels[y * a->stride + x] == b->pixels[y * b->stride + x],
				              "pixel (%d,%d) is %06x, expected %06x", x, y,
				              b->pixels[y * b->stride + x], a->pixels[y * a->stride + x]);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Every 24-bit value of a pseudo-random canvas survives PNG exactly. */
START_TEST(random_pixels_round_trip)
{
	unsigned long long seed = 0x9e3779b97f4a7c15ULL;
	Canvas c, d;
	canvas_new(&c, 37, 23);
	for (int i = 0; i < 37 * 23; i++)
		c.pixels[i] = (uint32_t)test_rand(&seed) & 0xffffff;
	Buf b = encode(&c, IMAGE_PNG, NULL, 0);
	ck_assert_int_eq(memcmp(b.data, "\x89PNG\r\n\x1a\n", 8), 0);
	decode(&b, &d, NULL, 0);
	assert_same_pixels(&c, &d);
	free(b.data);
	canvas_free(&c);
	canvas_free(&d);
}
END_TEST

/* A view into a wider canvas writes its own pixels (stride honoured), not its neighbours'. */
START_TEST(stride_is_honoured)
{
	Canvas big, view, d;
	canvas_new(&big, 20, 10);
	for (int i = 0; i < 200; i++)
		big.pixels[i] = (uint32_t)i * 0x010101;
	canvas_sub(&big, (Rect){5, 2, 12, 9}, &view);
	Buf b = encode(&view, IMAGE_PNG, NULL, 0);
	decode(&b, &d, NULL, 0);
	assert_same_pixels(&view, &d);
	free(b.data);
	canvas_free(&big);
	canvas_free(&d);
}
END_TEST

/* A lab's frame as PNG decodes to the very pixels of its PPM. */
START_TEST(png_equals_ppm_of_a_lab)
{
	Canvas c, d, p;
	App *a = lab_run("transform", "click 1 100 100\nclick 1 300 120\nclick 1 200 300\nkey r\n", &c);
	Buf png = encode(&c, IMAGE_PNG, NULL, 0);
	Buf ppm = encode(&c, IMAGE_PPM, NULL, 0);
	decode(&png, &d, NULL, 0);
	ck_assert_int_eq(ppm_decode((unsigned char *)ppm.data, ppm.len, &p), PPM_OK);
	assert_same_pixels(&p, &d);
	assert_same_pixels(&c, &d);
	free(png.data);
	free(ppm.data);
	canvas_free(&c);
	canvas_free(&d);
	canvas_free(&p);
	app_free(a);
}
END_TEST

/* Two encodings of the same frame and texts are the same bytes: nothing depends on the clock. */
START_TEST(encoding_is_reproducible)
{
	Canvas c;
	App *a = lab_run("curves", "", &c);
	ImageText t[] = {{"Software", "cglab"}, {"Lab", "curves"}};
	Buf x = encode(&c, IMAGE_PNG, t, 2);
	Buf y = encode(&c, IMAGE_PNG, t, 2);
	ck_assert_uint_eq(x.len, y.len);
	ck_assert_int_eq(memcmp(x.data, y.data, x.len), 0);
	free(x.data);
	free(y.data);
	canvas_free(&c);
	app_free(a);
}
END_TEST

/* The text chunks come back as written, in order, uncompressed (tEXt). */
START_TEST(texts_are_readable)
{
	Canvas c, d;
	canvas_new(&c, 4, 3);
	ImageText t[] = {{"Software", "cglab 9.9"}, {"Lab", "fill"}, {"Script", "click 1 2 3\nkey b\n"}};
	Buf b = encode(&c, IMAGE_PNG, t, 3);
	char texts[512];
	decode(&b, &d, texts, sizeof texts);
	ck_assert_str_eq(texts, "Software=cglab 9.9\nLab=fill\nScript=click 1 2 3\nkey b\n\n");
	ck_assert(contains(&b, "tEXtLab\0fill", 12));
	free(b.data);
	canvas_free(&c);
	canvas_free(&d);
}
END_TEST

/* A stream that cannot be written gives false and a message, not a crash or a print. */
START_TEST(write_error_is_reported)
{
	FILE *f = fopen("/dev/full", "wb");
	if (!f)
		return;
	Canvas c;
	canvas_new(&c, 300, 200);
	char err[256] = "";
	ck_assert(!pngout_write(f, &c, NULL, 0, err, sizeof err));
	ck_assert_msg(strstr(err, "No space") != NULL, "message: %s", err);
	fclose(f);
	canvas_free(&c);
}
END_TEST

/* The format follows the name's extension unless --format overrides it; "-" is PNG. */
START_TEST(format_by_name)
{
	ck_assert_int_eq(image_format_for("a.png", IMAGE_AUTO), IMAGE_PNG);
	ck_assert_int_eq(image_format_for("a.PPM", IMAGE_AUTO), IMAGE_PPM);
	ck_assert_int_eq(image_format_for("dir.ppm/a.pnm", IMAGE_AUTO), IMAGE_PPM);
	ck_assert_int_eq(image_format_for("-", IMAGE_AUTO), IMAGE_PNG);
	ck_assert_int_eq(image_format_for("/dev/stdout", IMAGE_AUTO), IMAGE_PNG);
	ck_assert_int_eq(image_format_for("ppm", IMAGE_AUTO), IMAGE_PNG);
	ck_assert_int_eq(image_format_for("a.png", IMAGE_PPM), IMAGE_PPM);
	ck_assert_int_eq(image_format_for("a.ppm", IMAGE_PNG), IMAGE_PNG);
	ImageFormat f;
	ck_assert(image_format_parse("PNG", &f) && f == IMAGE_PNG);
	ck_assert(image_format_parse("ppm", &f) && f == IMAGE_PPM);
	ck_assert(!image_format_parse("jpeg", &f));
	ck_assert(!image_format_parse("", &f));
}
END_TEST

/* Reads a whole file into a Buf. */
static Buf slurp(const char *path)
{
	Buf b = {0};
	b.data = test_read_file(path, &b.len);
	ck_assert_msg(b.data != NULL, "cannot read %s", path);
	return b;
}

static char workdir[256];

/* Runs the test in a fresh directory under $TMPDIR (the working directory: where pictures go). */
static void enter_workdir(void)
{
	test_enter_workdir(workdir, sizeof workdir, "cglab-snap");
}

static void leave_workdir(void)
{
	if (workdir[0])
		test_remove_tree(workdir);
}

/* Replays script with the fixed clock, then draws the window into c. */
static App *run_with_clock(const char *lab, const char *script, Canvas *c)
{
	App *a = app_new(LAB_W, LAB_H);
	app_open(a, lab_find(lab));
	app_set_clock(a, test_fixed_now, NULL);
	lab_replay(a, script);
	if (c) {
		canvas_new(c, LAB_W, LAB_H);
		app_draw(a, c);
	}
	return a;
}

/* Ctrl+S saves the picture as shown before the key, names it by lab and time, says where. */
START_TEST(ctrl_s_saves_the_picture)
{
	enter_workdir();
	const char *scene = "click 1 100 100\nclick 1 300 200\n";
	char script[256], want_path[512], status[600];
	snprintf(script, sizeof script, "%skey ctrl+s\n", scene);
	Canvas want, got;
	App *plain = lab_run("lines", scene, &want);
	App *a = run_with_clock("lines", script, NULL);
	snprintf(want_path, sizeof want_path, "%s/cglab-lines-2026-12-13-094501.png", workdir);
	app_status(a, status, sizeof status);
	ck_assert_str_eq(status + strlen("Saved "), want_path);
	Buf b = slurp(want_path);
	decode(&b, &got, NULL, 0);
	assert_same_pixels(&want, &got);
	free(b.data);
	canvas_free(&want);
	canvas_free(&got);
	app_free(a);
	app_free(plain);
}
END_TEST

/* Makes name, holding the four bytes "keep", for a save that must not replace it. */
static void make_kept_file(const char *name)
{
	int fd = open(name, O_WRONLY | O_CREAT, 0644);
	ck_assert_int_eq(write(fd, "keep", 4), 4);
	close(fd);
}

/* An existing name is never overwritten: -1, -2 follow; the menu item saves too. */
START_TEST(saving_never_overwrites)
{
	enter_workdir();
	make_kept_file("cglab-home-2026-12-13-094501.png");
	Canvas want;
	App *a = run_with_clock("lines", "key Home\nkey ctrl+s\nmenu Save picture\n", &want);
	char status[512];
	app_status(a, status, sizeof status);
	ck_assert_ptr_nonnull(strstr(status, "cglab-home-2026-12-13-094501-2.png"));
	Buf kept = slurp("cglab-home-2026-12-13-094501.png");
	ck_assert_uint_eq(kept.len, 4);
	ck_assert_int_eq(memcmp(kept.data, "keep", 4), 0);
	struct stat st;
	ck_assert_int_eq(stat("cglab-home-2026-12-13-094501-1.png", &st), 0);
	ck_assert_int_eq(stat("cglab-home-2026-12-13-094501-2.png", &st), 0);
	ck_assert_int_ne(stat("cglab-home-2026-12-13-094501-3.png", &st), 0);
	free(kept.data);
	canvas_free(&want);
	app_free(a);
}
END_TEST

/* $XDG_PICTURES_DIR, when absolute, is where pictures go. */
START_TEST(pictures_dir_from_environment)
{
	enter_workdir();
	ck_assert_int_eq(mkdir("pics", 0755), 0);
	char pics[300], path[400];
	snprintf(pics, sizeof pics, "%s/pics", workdir);
	setenv("XDG_PICTURES_DIR", pics, 1);
	App *a = run_with_clock("fill", "key ctrl+s\n", NULL);
	snprintf(path, sizeof path, "%s/cglab-fill-2026-12-13-094501.png", pics);
	struct stat st;
	ck_assert_int_eq(stat(path, &st), 0);
	setenv("XDG_PICTURES_DIR", "relative/dir", 1);
	char dir[400];
	ck_assert(snapshot_dir(dir, sizeof dir));
	ck_assert_str_eq(dir, workdir);
	unsetenv("XDG_PICTURES_DIR");
	app_free(a);
}
END_TEST

/* Without a clock to name the file by, Ctrl+S and Ctrl+P say so, each in its own words. */
START_TEST(no_clock_is_reported)
{
	enter_workdir();
	char status[512];
	lab_status("lines", "key ctrl+s\n", status, sizeof status);
	ck_assert_msg(strstr(status, "Cannot save: no clock to name the picture by") != NULL, "%s",
	              status);
	lab_status("lines", "key ctrl+p\n", status, sizeof status);
	ck_assert_msg(strstr(status, "Cannot print: no clock to name the page by") != NULL, "%s",
	              status);
}
END_TEST

/* A directory that cannot be written: the status line says so and no file is made. */
START_TEST(unwritable_dir_is_reported)
{
	if (geteuid() == 0)
		return; /* root writes anywhere */
	enter_workdir();
	chmod(workdir, 0555);
	App *a = run_with_clock("lines", "key ctrl+s\n", NULL);
	char status[512];
	app_status(a, status, sizeof status);
	ck_assert_ptr_nonnull(strstr(status, "Cannot save: cannot write"));
	chmod(workdir, 0755);
	app_free(a);
}
END_TEST

/* The notice stays until the next key, press or menu choice, then the lab's status returns. */
START_TEST(notice_lasts_until_input)
{
	enter_workdir();
	App *a = run_with_clock("lines", "key ctrl+s\nmotion 50 50\ntick 10\n", NULL);
	char status[512];
	app_status(a, status, sizeof status);
	ck_assert_ptr_nonnull(strstr(status, "Saved "));
	app_event(a, &(Event){.type = EV_KEY, .key = 'd'});
	app_status(a, status, sizeof status);
	ck_assert_ptr_null(strstr(status, "Saved "));
	app_free(a);
}
END_TEST

/* Counts the lines of a buffer. */
static int count_lines(const Buf *b)
{
	int n = 0;
	for (size_t i = 0; i < b->len; i++)
		n += b->data[i] == '\n';
	return n;
}

/*
 * Ctrl+Shift+S with the trace table shown: the picture, and beside it under
 * the same base name the table as CSV, the very file Ctrl+E exports (one
 * header, then Bresenham's dx = 200 decisions); the status names both.
 */
START_TEST(ctrl_shift_s_saves_the_table_beside)
{
	enter_workdir();
	const char *scene = "click 1 100 100\nclick 1 300 200\nkey T\n";
	char script[256], png[512], csv[512], status[1400], want[1100];
	snprintf(script, sizeof script, "%skey ctrl+e\nkey ctrl+shift+s\n", scene);
	Canvas shown, got;
	App *plain = lab_run("lines", scene, &shown);
	App *a = run_with_clock("lines", script, NULL);
	snprintf(png, sizeof png, "%s/cglab-lines-2026-12-13-094501.png", workdir);
	snprintf(csv, sizeof csv, "%s/cglab-lines-2026-12-13-094501.csv", workdir);
	snprintf(want, sizeof want, "Saved %s and %s", png, csv);
	app_status(a, status, sizeof status);
	ck_assert_str_eq(status, want);
	Buf b = slurp(png);
	decode(&b, &got, NULL, 0);
	assert_same_pixels(&shown, &got);
	Buf table = slurp(csv), exported = slurp("cglab-lines-1.csv");
	ck_assert_uint_eq(table.len, exported.len);
	ck_assert_int_eq(memcmp(table.data, exported.data, table.len), 0);
	ck_assert_int_eq(strncmp(table.data, "k,p,x,y\n", 8), 0);
	ck_assert_int_eq(count_lines(&table), 1 + 200);
	Buf *bufs[] = {&b, &table, &exported};
	for (size_t i = 0; i < 3; i++)
		free(bufs[i]->data);
	Canvas *pictures[] = {&shown, &got};
	for (size_t i = 0; i < 2; i++)
		canvas_free(pictures[i]);
	app_free(a);
	app_free(plain);
}
END_TEST

/*
 * A table name already taken moves both files on to -1 (nothing replaced,
 * the free picture name not used alone); with no table shown Ctrl+Shift+S
 * saves the picture only, and says so.
 */
START_TEST(ctrl_shift_s_never_overwrites)
{
	enter_workdir();
	make_kept_file("cglab-lines-2026-12-13-094501.csv");
	App *a = run_with_clock("lines", "click 1 10 10\nclick 1 50 30\nkey T\nkey ctrl+shift+s\n",
	                        NULL);
	char status[1400];
	app_status(a, status, sizeof status);
	ck_assert_ptr_nonnull(strstr(status, "cglab-lines-2026-12-13-094501-1.png and "));
	ck_assert_ptr_nonnull(strstr(status, "cglab-lines-2026-12-13-094501-1.csv"));
	struct stat st;
	ck_assert_int_ne(stat("cglab-lines-2026-12-13-094501.png", &st), 0);
	ck_assert_int_eq(stat("cglab-lines-2026-12-13-094501-1.csv", &st), 0);
	Buf kept = slurp("cglab-lines-2026-12-13-094501.csv");
	ck_assert_uint_eq(kept.len, 4);
	free(kept.data);
	app_free(a);
	a = run_with_clock("lines", "key ctrl+shift+s\n", NULL);
	app_status(a, status, sizeof status);
	ck_assert_ptr_nonnull(strstr(status, "cglab-lines-2026-12-13-094501.png (no trace table shown"));
	ck_assert_int_ne(stat("cglab-lines-2026-12-13-094501-2.csv", &st), 0);
	app_free(a);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("png");
	TCase *t = tcase_create("png");
	tcase_add_test(t, random_pixels_round_trip);
	tcase_add_test(t, stride_is_honoured);
	tcase_add_test(t, png_equals_ppm_of_a_lab);
	tcase_add_test(t, encoding_is_reproducible);
	tcase_add_test(t, texts_are_readable);
	tcase_add_test(t, write_error_is_reported);
	tcase_add_test(t, format_by_name);
	suite_add_tcase(s, t);
	t = tcase_create("save");
	tcase_add_checked_fixture(t, NULL, leave_workdir);
	tcase_add_test(t, ctrl_s_saves_the_picture);
	tcase_add_test(t, saving_never_overwrites);
	tcase_add_test(t, pictures_dir_from_environment);
	tcase_add_test(t, no_clock_is_reported);
	tcase_add_test(t, unwritable_dir_is_reported);
	tcase_add_test(t, notice_lasts_until_input);
	tcase_add_test(t, ctrl_shift_s_saves_the_table_beside);
	tcase_add_test(t, ctrl_shift_s_never_overwrites);
	suite_add_tcase(s, t);
	return s;
}
