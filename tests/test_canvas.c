#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include "config.h"
#include "cglab/canvas.h"
#include "testutil.h"

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A new canvas is black, with the clip rectangle covering it. */
START_TEST(new_is_black_and_unclipped)
{
	Canvas c;
	ck_assert(canvas_new(&c, 7, 5));
	for (int i = 0; i < 35; i++)
		ck_assert_uint_eq(c.pixels[i], 0);
	ck_assert_int_eq(c.clip.x0, 0);
	ck_assert_int_eq(c.clip.x1, 7);
	ck_assert_int_eq(c.clip.y1, 5);
	canvas_free(&c);
}
END_TEST

/* Bad sizes are refused and leave a zeroed canvas that canvas_free accepts. */
START_TEST(bad_sizes_refused)
{
	Canvas c;
	ck_assert(!canvas_new(&c, 0, 5));
	ck_assert(!canvas_new(&c, 5, -1));
	ck_assert(!canvas_new(&c, 40000, 1));
	ck_assert_ptr_null(c.pixels);
	canvas_free(&c);
}
END_TEST

/* Rectangles are half-open: [1,4) x [1,3) lights 3x2 pixels. */
START_TEST(fill_rect_half_open)
{
	Canvas c;
	canvas_new(&c, 5, 4);
	canvas_fill_rect(&c, (Rect){1, 1, 4, 3}, 1);
	static const char *const want[] = {".....", ".###.", ".###.", "....."};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/*
 * A span lights exactly [x0, x1) of its row, for every start alignment and
 * every length up to well past the vector fills' thresholds, heads and
 * tails (and, in the baseline build of this suite, without AVX2).
 */
START_TEST(span_every_alignment_and_length)
{
	enum { W = 400, H = 3, BG = 0x111111, INK = 0xabcdef };
	for (int window = 0; window < 2; window++) {
		Canvas c;
		ck_assert(window ? canvas_new_window(&c, W, H) : canvas_new(&c, W, H));
		for (int x0 = 0; x0 < 40; x0++)
			for (int n = 0; n <= 300; n++) {
				canvas_clear(&c, BG);
				canvas_span(&c, 1, x0, x0 + n, INK);
				int bad = -1;
				for (int y = 0; y < H && bad < 0; y++)
					for (int x = 0; x < W; x++) {
						bool in = y == 1 && x >= x0 && x < x0 + n;
						if (c.pixels[y * c.stride + x] != (in ? (uint32_t)INK : (uint32_t)BG))
							bad = y * W + x;
					}
				ck_assert_msg(bad < 0, "span [%d, %d): pixel (%d, %d)", x0, x0 + n, bad % W,
				              bad / W);
			}
		canvas_free(&c);
	}
}
END_TEST

/* The window canvas's rows: whole cache lines, an odd number, at most 32 pixels of pad. */
START_TEST(window_stride_is_an_odd_number_of_lines)
{
	for (int w = 1; w <= 32768; w++) {
		int s = canvas_window_stride(w);
		if (s < w || s % 16 != 0 || (s / 16) % 2 != 1 || s - w >= 32)
			ck_abort_msg("width %d: stride %d", w, s);
	}
	ck_assert_int_eq(canvas_window_stride(1920), 1936);
	ck_assert_int_eq(canvas_window_stride(640), 656);
	ck_assert_int_eq(canvas_window_stride(800), 816);
	Canvas c;
	ck_assert(canvas_new_window(&c, 1920, 2));
	ck_assert_int_eq(c.stride, 1936);
	ck_assert_int_eq(c.width, 1920);
	canvas_free(&c);
	ck_assert(!canvas_new_window(&c, 0, 2));
	ck_assert_ptr_null(c.pixels);
}
END_TEST

/* Writes far outside the canvas, at INT_MIN/INT_MAX, are dropped safely. */
START_TEST(huge_coordinates_are_clipped)
{
	Canvas c;
	canvas_new(&c, 4, 4);
	canvas_put(&c, INT_MIN, INT_MAX, 1);
	canvas_span(&c, 2, INT_MIN, INT_MAX, 2);
	canvas_fill_rect(&c, (Rect){INT_MIN, INT_MIN, INT_MAX, 1}, 3);
	canvas_span(&c, INT_MAX, 0, 4, 4);
	static const char *const row0[] = {"3333", "....", "2222", "...."};
	uint32_t legend[256] = {0};
	legend['2'] = 2;
	legend['3'] = 3;
	Canvas want;
	canvas_new(&want, 4, 4);
	canvas_from_grid(&want, row0, legend);
	for (int i = 0; i < 16; i++)
		ck_assert_uint_eq(c.pixels[i], want.pixels[i]);
	canvas_free(&want);
	canvas_free(&c);
}
END_TEST

/* The clip rectangle limits every write, and is kept inside the canvas. */
START_TEST(clip_rect_limits_writes)
{
	Canvas c;
	canvas_new(&c, 6, 3);
	canvas_set_clip(&c, (Rect){2, -5, 100, 2});
	ck_assert_int_eq(c.clip.x1, 6);
	ck_assert_int_eq(c.clip.y0, 0);
	canvas_clear(&c, 1);
	canvas_put(&c, 0, 0, 1);
	static const char *const want[] = {"..####", "..####", "......"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* A sub-canvas shares pixels, with its origin at the rectangle's corner. */
START_TEST(sub_canvas_views_pixels)
{
	Canvas c, s;
	canvas_new(&c, 5, 5);
	canvas_sub(&c, (Rect){1, 2, 4, 10}, &s);
	ck_assert_int_eq(s.width, 3);
	ck_assert_int_eq(s.height, 3);
	canvas_put(&s, 0, 0, 9);
	canvas_put(&s, 3, 0, 9); /* outside the view: dropped */
	ck_assert_uint_eq(c.pixels[2 * 5 + 1], 9);
	ck_assert_uint_eq(c.pixels[2 * 5 + 4], 0);
	canvas_free(&c);
}
END_TEST

/* A one-pixel frame outlines the rectangle from the inside. */
START_TEST(frame_outlines)
{
	Canvas c;
	canvas_new(&c, 5, 4);
	canvas_frame(&c, (Rect){0, 0, 5, 4}, 1);
	static const char *const want[] = {"#####", "#...#", "#...#", "#####"};
	ck_assert(canvas_matches_grid(&c, want, 1));
	canvas_free(&c);
}
END_TEST

/* Blending at alpha 128 halves each channel towards the colour. */
START_TEST(blend_halves)
{
	Canvas c;
	canvas_new(&c, 1, 1);
	c.pixels[0] = 0xc86420;
	canvas_blend_rect(&c, (Rect){0, 0, 1, 1}, 0, 128);
	ck_assert_uint_eq(c.pixels[0], 0x643210);
	canvas_free(&c);
}
END_TEST

#ifdef CGLAB_SANITIZERS
/*
 * The sanitizer build's safety net, proved on every run: make check sets
 * ASAN_OPTIONS and UBSAN_OPTIONS to exit with status 86 on any report
 * (tests/Makefile.inc), a status no tested path expects, so a memory error
 * or undefined behaviour in any test or in cglab run by a test fails it.
 * A child process plants the fault; its report goes to /dev/null.
 */
static volatile int plant_index; /* volatile: the compiler cannot see the fault coming */

static int planted_status(void (*fault)(void))
{
	fflush(NULL);
	pid_t pid = fork();
	ck_assert_int_ge(pid, 0);
	if (pid == 0) {
		int devnull = open("/dev/null", O_WRONLY);
		if (devnull >= 0)
			dup2(devnull, 2);
		fault();
		_exit(0);
	}
	int status;
	ck_assert_int_eq(waitpid(pid, &status, 0), pid);
	ck_assert_msg(WIFEXITED(status), "the planted fault ended by a signal, not an exit status");
	return WEXITSTATUS(status);
}

static void read_past_canvas(void)
{
	Canvas c;
	canvas_new(&c, 4, 4);
	plant_index = 16;
	volatile uint32_t v = c.pixels[plant_index]; /* one past the last pixel */
	(void)v;
	canvas_free(&c);
}

static void overflow_int(void)
{
	plant_index = INT_MAX;
	volatile int v = plant_index + 1; /* signed overflow */
	(void)v;
}

/* A read one pixel past a canvas exits with status 86 under ASan. */
START_TEST(asan_reports_planted_read)
{
	ck_assert_int_eq(planted_status(read_past_canvas), 86);
}
END_TEST

/* A signed overflow exits with status 86 under UBSan. */
START_TEST(ubsan_reports_planted_overflow)
{
	ck_assert_int_eq(planted_status(overflow_int), 86);
}
END_TEST
#endif

Suite *make_suite(void)
{
	Suite *s = suite_create("canvas");
	TCase *t = tcase_create("writes");
	tcase_add_test(t, new_is_black_and_unclipped);
	tcase_add_test(t, bad_sizes_refused);
	tcase_add_test(t, fill_rect_half_open);
	tcase_add_test(t, span_every_alignment_and_length);
	tcase_add_test(t, window_stride_is_an_odd_number_of_lines);
	tcase_add_test(t, huge_coordinates_are_clipped);
	tcase_add_test(t, clip_rect_limits_writes);
	tcase_add_test(t, sub_canvas_views_pixels);
	tcase_add_test(t, frame_outlines);
	tcase_add_test(t, blend_halves);
	suite_add_tcase(s, t);
#ifdef CGLAB_SANITIZERS
	t = tcase_create("sanitizers");
	tcase_add_test(t, asan_reports_planted_read);
	tcase_add_test(t, ubsan_reports_planted_overflow);
	suite_add_tcase(s, t);
#endif
	return s;
}
