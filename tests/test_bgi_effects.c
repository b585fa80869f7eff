/*
 * The effects of the Borland calls that the corpus's other suites call
 * without asserting: fillellipse's pixels (tests/bgi/smiley.c) against a
 * midpoint ellipse computed here from its decision function, and sound's
 * bell (tests/bgi/clock.c) on a terminal and nowhere else.
 */

#include <stdint.h>
#include <string.h>

#include "cglab/circle.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The midpoint ellipse's first quadrant, each step decided by the curve's
 * function at the midpoint, evaluated whole (not by increments), times 4:
 * in region 1 (while b^2 x < a^2 y) x steps and y drops when
 * 4 f(x + 1, y - 1/2) = 4b^2 (x + 1)^2 + a^2 (2y - 1)^2 - 4a^2 b^2 >= 0; in
 * region 2 y steps and x grows when 4 f(x + 1/2, y - 1) <= 0.  plot gets
 * the four mirror images of each point.
 */
static void midpoint_ellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t color)
{
	int64_t a2 = (int64_t)a * a, b2 = (int64_t)b * b, x = 0, y = b;
	for (;;) {
		canvas_put(c, cx + (int)x, cy + (int)y, color);
		canvas_put(c, cx - (int)x, cy + (int)y, color);
		canvas_put(c, cx + (int)x, cy - (int)y, color);
		canvas_put(c, cx - (int)x, cy - (int)y, color);
		if (b2 * x < a2 * y) {
			int64_t f = 4 * b2 * (x + 1) * (x + 1) + a2 * (2 * y - 1) * (2 * y - 1) - 4 * a2 * b2;
			x++;
			if (f >= 0)
				y--;
		} else {
			if (y == 0)
				break;
			int64_t f = b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
			y--;
			if (f <= 0)
				x++;
		}
	}
}

/* fillellipse: the pixel centres inside x^2/a^2 + y^2/b^2 <= 1 in the fill, then the outline in the colour. */
static void filled_ellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t fill, uint32_t line)
{
	for (int dy = -b; dy <= b; dy++)
		for (int dx = -a; dx <= a; dx++)
			if ((int64_t)dx * dx * b * b + (int64_t)dy * dy * a * a <= (int64_t)a * a * b * b)
				canvas_put(c, cx + dx, cy + dy, fill);
	midpoint_ellipse(c, cx, cy, a, b, line);
}

/* The smiley: three fillellipses, their outlines in the current colour, and an arc of the core's circle. */
START_TEST(test_smiley_fillellipse)
{
	Run r;
	run("smiley", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want, ring;
	ck_assert(canvas_new(&want, 640, 480));
	ck_assert(canvas_new(&ring, 640, 480));
	filled_ellipse(&want, 320, 240, 120, 100, ega[14], ega[14]);
	filled_ellipse(&want, 275, 200, 15, 25, ega[0], ega[1]);
	filled_ellipse(&want, 365, 200, 15, 25, ega[0], ega[1]);
	circle_draw(&ring, 320, 250, 70, 1);
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++)
			if (canvas_get(&ring, x, y, 0) && direction_on_arc(x - 320, y - 250, 200, 340))
				canvas_put(&want, x, y, ega[4]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&ring);
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* sound(440) then nosound(): one bell on a terminal's standard error; nothing on a file's. */
START_TEST(test_sound_rings_the_terminal_bell)
{
	Run r;
	run("clock", &(RunOpts){.tty_stderr = true}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.err, "\a");
	run_done(&r);
	run("clock", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.err, "");
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi effects");
	TCase *tc = tcase_create("effects");
	tcase_add_test(tc, test_smiley_fillellipse);
	tcase_add_test(tc, test_sound_rings_the_terminal_bell);
	suite_add_tcase(s, tc);
	return s;
}
