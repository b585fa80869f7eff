/*
 * Headless animations as animated PNGs: a corpus program's PNG output read
 * back chunk by chunk (the APNG 1.0 layout: acTL before the image data,
 * each frame an fcTL and an fdAT, one sequence across both), every chunk's
 * CRC checked by libpng as it reads the file, the still image decoded by
 * libpng, and each frame's data decoded by libpng as a PNG of its own; the
 * frames against the core's circles, against the numbered frames of
 * CGLAB_GRAPHICS_FRAMES of the same run, and their delays against the
 * headless clock's rules (vclock.h).
 */

#include <stdlib.h>
#include <string.h>

#include "cglab/circle.h"
#include "bgioracle.h"
#include "bgirun.h"
#include "pngdecode.h"
#include "testutil.h"

typedef struct {
	unsigned seq, width, height, x, y, delay_num, delay_den, dispose, blend;
	const unsigned char *data; /* the frame's zlib stream (its fdAT after the sequence number) */
	size_t len;
} Frame;

typedef struct {
	unsigned char *file;
	size_t len;
	const unsigned char *ihdr; /* the whole IHDR chunk, length to CRC */
	unsigned num_frames, num_plays;
	bool animated;             /* an acTL came before the image data */
	Frame frames[256];
	size_t count;
} Apng;

static unsigned get32(const unsigned char *p)
{
	return (unsigned)p[0] << 24 | (unsigned)p[1] << 16 | (unsigned)p[2] << 8 | p[3];
}

static unsigned get16(const unsigned char *p)
{
	return (unsigned)p[0] << 8 | p[1];
}

/*
 * Reads path's chunks into a, asserting the APNG order: IHDR first, acTL
 * (if any) before the first IDAT, every IDAT before the first fcTL, each
 * fcTL followed by one fdAT, sequence numbers 0, 1, 2, ... across them.
 */
static void read_apng(const char *path, Apng *a)
{
	memset(a, 0, sizeof *a);
	a->file = (unsigned char *)test_read_file(path, &a->len);
	ck_assert_msg(a->file != NULL, "%s not written", path);
	static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
	ck_assert(a->len > 8 && memcmp(a->file, signature, 8) == 0);
	bool seen_idat = false, want_fdat = false;
	unsigned seq = 0;
	for (size_t at = 8; at < a->len;) {
		ck_assert(a->len - at >= 12);
		size_t n = get32(a->file + at);
		ck_assert(n <= a->len - at - 12);
		const char *type = (const char *)a->file + at + 4;
		const unsigned char *d = a->file + at + 8;
		if (at == 8) {
			ck_assert(memcmp(type, "IHDR", 4) == 0);
			a->ihdr = a->file + at;
		}
		ck_assert_msg(!want_fdat || memcmp(type, "fdAT", 4) == 0, "an fcTL without its fdAT");
		if (memcmp(type, "acTL", 4) == 0) {
			ck_assert_msg(!seen_idat, "acTL after the image data");
			ck_assert_int_eq(n, 8);
			a->animated = true;
			a->num_frames = get32(d);
			a->num_plays = get32(d + 4);
		} else if (memcmp(type, "IDAT", 4) == 0) {
			ck_assert_msg(a->count == 0, "image data after a frame");
			seen_idat = true;
		} else if (memcmp(type, "fcTL", 4) == 0) {
			ck_assert_int_eq(n, 26);
			ck_assert(a->animated && seen_idat);
			ck_assert_uint_lt(a->count, sizeof a->frames / sizeof a->frames[0]);
			Frame *f = &a->frames[a->count++];
			*f = (Frame){get32(d), get32(d + 4), get32(d + 8), get32(d + 12), get32(d + 16),
			             get16(d + 20), get16(d + 22), d[24], d[25], NULL, 0};
			ck_assert_uint_eq(f->seq, seq++);
			want_fdat = true;
		} else if (memcmp(type, "fdAT", 4) == 0) {
			ck_assert(want_fdat);
			ck_assert_uint_eq(get32(d), seq++);
			a->frames[a->count - 1].data = d + 4;
			a->frames[a->count - 1].len = n - 4;
			want_fdat = false;
		}
		at += 12 + n;
	}
	ck_assert(!want_fdat);
}

static void put32(unsigned char *p, size_t v)
{
	p[0] = (unsigned char)(v >> 24);
	p[1] = (unsigned char)(v >> 16);
	p[2] = (unsigned char)(v >> 8);
	p[3] = (unsigned char)v;
}

/* Frame i as a PNG of its own: the signature, the file's IHDR, its data as one IDAT, IEND. */
static void decode_frame(const Apng *a, size_t i, Canvas *out)
{
	const Frame *f = &a->frames[i];
	size_t n = 8 + 25 + 12 + f->len + 12;
	unsigned char *png = malloc(n), *p = png;
	ck_assert_ptr_nonnull(png);
	memcpy(p, a->file, 8);
	memcpy(p + 8, a->ihdr, 25);
	p += 33;
	put32(p, f->len);
	memcpy(p + 4, "IDAT", 4);
	memcpy(p + 8, f->data, f->len);
	put32(p + 8 + f->len, 0);
	p += 12 + f->len;
	put32(p, 0);
	memcpy(p + 4, "IEND", 4);
	put32(p + 8, 0);
	png_decode(fmemopen(png, n, "rb"), "a frame", DECODE_CRC_NONE, out, NULL, 0);
	free(png);
}

/* The still image: the whole file through libpng, every CRC checked. */
static void decode_still(const Apng *a, Canvas *out)
{
	png_decode(fmemopen(a->file, a->len, "rb"), "the APNG", DECODE_CRC_ALL, out, NULL, 0);
}

/* Every frame covers the whole image, replaces it (blend source) and stays (dispose none). */
static void assert_whole_frames(const Apng *a)
{
	for (size_t i = 0; i < a->count; i++) {
		const Frame *f = &a->frames[i];
		ck_assert_uint_eq(f->width, get32(a->ihdr + 8));
		ck_assert_uint_eq(f->height, get32(a->ihdr + 12));
		ck_assert_uint_eq(f->x, 0);
		ck_assert_uint_eq(f->y, 0);
		ck_assert_uint_eq(f->dispose, 0);
		ck_assert_uint_eq(f->blend, 0);
	}
}

static void apng_free(Apng *a)
{
	free(a->file);
}

/* A test's end: the still image is want (the last frame); frees want, a and r. */
static void expect_still_and_finish(Run *r, Apng *a, Canvas *want)
{
	Canvas got;
	decode_still(a, &got);
	ck_assert(same(&got, want, true));
	canvas_free(&got);
	canvas_free(want);
	apng_free(a);
	run_done(r);
}

static void pic_path(const Run *r, char *path, size_t n)
{
	snprintf(path, n, "%s/pic.png", r->dir);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * flipbook.c draws five circles, each shown by a 100 ms delay and then
 * cleared: the animation is the five circles (the blank screens between
 * them never replace a frame), 100 ms each, the last until closegraph at
 * 500 ms, and the still image is the last circle.
 */
START_TEST(test_flipbook_animates)
{
	Run r;
	run("flipbook", &(RunOpts){.png = true}, &r);
	ck_assert_int_eq(r.status, 0);
	char path[512];
	pic_path(&r, path, sizeof path);
	Apng a;
	read_apng(path, &a);
	ck_assert(a.animated);
	ck_assert_uint_eq(a.num_frames, 5);
	ck_assert_uint_eq(a.count, 5);
	ck_assert_uint_eq(a.num_plays, 1);
	assert_whole_frames(&a);
	Canvas want, got;
	ck_assert(canvas_new(&want, 640, 480));
	for (int i = 1; i <= 5; i++) {
		const Frame *f = &a.frames[i - 1];
		ck_assert_msg(f->delay_num == 100 && f->delay_den == 1000, "frame %d lasts %u/%u s", i,
		              f->delay_num, f->delay_den);
		canvas_clear(&want, 0);
		circle_draw(&want, 320, 240, 20 * i, ega[i]);
		decode_frame(&a, (size_t)i - 1, &got);
		ck_assert_msg(same(&got, &want, true), "frame %d", i);
		canvas_free(&got);
	}
	expect_still_and_finish(&r, &a, &want);
}
END_TEST

/* A numbered frame of CGLAB_GRAPHICS_FRAMES, decoded. */
static void decode_numbered(const Run *r, int n, Canvas *out)
{
	char path[512];
	snprintf(path, sizeof path, "%s/frames/frame-%06d.png", r->dir, n);
	png_decode(fopen(path, "rb"), path, DECODE_CRC_ALL, out, NULL, 0);
}

/*
 * ball.c's while (!kbhit()) loop: its frames are the numbered frames of
 * the same run, one for one; the first (the empty screen at the first
 * kbhit, at 0 ms) lasts 1 ms (that poll's cost), each ball 40 ms of delay
 * plus the next poll's 1 ms, the last one too, since the poll that finds
 * the key at 300 ms ends the run; the still image is the last ball.
 */
START_TEST(test_kbhit_loop_animates_as_its_frames)
{
	Run r;
	run("ball", &(RunOpts){.seconds = "0.3", .frames = true, .png = true}, &r);
	int balls, x;
	ck_assert_int_eq(sscanf(r.out, "%d %d", &balls, &x), 2);
	char path[512];
	pic_path(&r, path, sizeof path);
	Apng a;
	read_apng(path, &a);
	ck_assert(a.animated);
	ck_assert_uint_eq(a.count, (size_t)balls + 1);
	ck_assert_uint_eq(a.num_frames, a.count);
	ck_assert(!frame_written(r.dir, balls + 2));
	assert_whole_frames(&a);
	Canvas got, want;
	for (size_t i = 0; i < a.count; i++) {
		const Frame *f = &a.frames[i];
		unsigned ms = i == 0 ? 1 : 41;
		ck_assert_msg(f->delay_num == ms && f->delay_den == 1000, "frame %zu lasts %u/%u s", i + 1,
		              f->delay_num, f->delay_den);
		decode_frame(&a, i, &got);
		decode_numbered(&r, (int)i + 1, &want);
		ck_assert_msg(same(&got, &want, true), "frame %zu", i + 1);
		canvas_free(&want);
		canvas_free(&got);
	}
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, x, 240, 30, ega[14]);
	expect_still_and_finish(&r, &a, &want);
}
END_TEST

/*
 * fanspin.c's fan, turned 15 degrees a frame (modulo 90) until the key at
 * 0.3 s: its numbered frames are the empty screen of the first kbhit, then
 * one a delay, frame k + 2 the three blades (each 40 degrees, 120 apart,
 * of radius 100 about (319, 239), LIGHTGREEN, LIGHTCYAN, LIGHTRED, white edges) at 15k
 * degrees, as the pieslice oracle draws them; the cleared screen before
 * each poll is never a frame.
 */
START_TEST(test_fan_of_pieslices_turns)
{
	Run r;
	run("fanspin", &(RunOpts){.seconds = "0.3", .frames = true, .png = true}, &r);
	int frames;
	ck_assert_int_eq(sscanf(r.out, "%d", &frames), 1);
	ck_assert_int_ge(frames, 3);
	ck_assert(frame_written(r.dir, frames + 1));
	ck_assert(!frame_written(r.dir, frames + 2));
	Canvas got, want;
	decode_numbered(&r, 1, &got);
	ck_assert(canvas_new(&want, 640, 480));
	ck_assert(same(&got, &want, true));
	canvas_free(&got);
	for (int k = 0; k < frames; k++) {
		canvas_clear(&want, 0);
		int angle = 15 * k % 90;
		for (int blade = 0; blade < 3; blade++)
			oracle_pieslice(&want, 319, 239, angle + blade * 120, angle + blade * 120 + 40, 100,
			                bgi_masks[1], ega[10 + blade], ega[15]);
		decode_numbered(&r, k + 2, &got);
		ck_assert_msg(same(&got, &want, true), "frame %d (the fan at %d degrees)", k + 2, angle);
		canvas_free(&got);
	}
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* A program that shows one picture (lineinput.c waits once, at getch) writes a plain PNG. */
START_TEST(test_one_frame_is_a_plain_png)
{
	Run r;
	run("lineinput", &(RunOpts){.input = "10 20 300 150\n", .png = true}, &r);
	char path[512];
	pic_path(&r, path, sizeof path);
	Apng a;
	read_apng(path, &a);
	ck_assert(!a.animated);
	ck_assert_uint_eq(a.count, 0);
	Canvas got;
	decode_still(&a, &got);
	ck_assert_uint_eq(got.pixels[20 * 640 + 10], ega[15]);
	ck_assert_uint_eq(got.pixels[25 * 640 + 10], ega[12]);
	canvas_free(&got);
	apng_free(&a);
	run_done(&r);
}
END_TEST

/*
 * crtmode.c draws a yellow circle (640x480, delay), goes to the text
 * screen (restorecrtmode), draws a bar there and delays, then comes back
 * in VGALO (setgraphmode) and draws a green circle (delay).  The text
 * screen shows no frame: the numbered frames are the two circles only,
 * the bar in neither; setgraphmode gave the screen VGALO's 640x200
 * (getmaxx, getmaxy, the second frame's size), so the picture written is
 * a plain PNG of the green circle (an animated PNG has one size), and
 * nothing is said of an animation: one frame of the old size was none.
 */
START_TEST(test_text_screen_shows_no_frame)
{
	Run r;
	run("crtmode", &(RunOpts){.frames = true, .png = true}, &r);
	ck_assert_str_eq(r.out, "639 199\n");
	Canvas got, want;
	decode_numbered(&r, 1, &got);
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, 320, 240, 100, ega[14]);
	ck_assert_msg(same(&got, &want, true), "frame 1");
	canvas_free(&got);
	canvas_free(&want);
	decode_numbered(&r, 2, &got);
	ck_assert(canvas_new(&want, 640, 200));
	circle_draw(&want, 320, 100, 50, ega[10]);
	ck_assert_msg(same(&got, &want, true), "frame 2");
	canvas_free(&got);
	ck_assert(!frame_written(r.dir, 3));
	ck_assert_msg(!strstr(r.err, "animation"), "standard error: %s", r.err);
	char path[512];
	pic_path(&r, path, sizeof path);
	Apng a;
	read_apng(path, &a);
	ck_assert(!a.animated);
	expect_still_and_finish(&r, &a, &want);
}
END_TEST

/*
 * With a key waiting, crtmode.c's green circle moves right once after
 * setgraphmode(VGALO): the single 640x480 frame before is dropped and the
 * animation starts again at 640x200, so the picture written is an
 * animated PNG of the two green circles.
 */
START_TEST(test_animation_starts_again_at_the_new_size)
{
	Run r;
	run("crtmode", &(RunOpts){.png = true, .keys = "m"}, &r);
	ck_assert_str_eq(r.out, "639 199\n");
	ck_assert_msg(!strstr(r.err, "animation"), "standard error: %s", r.err);
	char path[512];
	pic_path(&r, path, sizeof path);
	Apng a;
	read_apng(path, &a);
	ck_assert(a.animated);
	ck_assert_uint_eq(a.count, 2);
	assert_whole_frames(&a);
	Canvas want, got;
	ck_assert(canvas_new(&want, 640, 200));
	for (int i = 0; i < 2; i++) {
		canvas_clear(&want, 0);
		circle_draw(&want, 320 + 80 * i, 100, 50, ega[10]);
		decode_frame(&a, (size_t)i, &got);
		ck_assert_msg(same(&got, &want, true), "frame %d", i + 1);
		canvas_free(&got);
	}
	expect_still_and_finish(&r, &a, &want);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi animations");
	TCase *t = tcase_create("animated PNG");
	tcase_add_test(t, test_flipbook_animates);
	tcase_add_test(t, test_kbhit_loop_animates_as_its_frames);
	tcase_add_test(t, test_fan_of_pieslices_turns);
	tcase_add_test(t, test_one_frame_is_a_plain_png);
	tcase_add_test(t, test_text_screen_shows_no_frame);
	tcase_add_test(t, test_animation_starts_again_at_the_new_size);
	suite_add_tcase(s, t);
	return s;
}
