/*
 * Animated scenes of a course's labs, each built unchanged and run
 * headless until its key (CGLAB_GRAPHICS_SECONDS of the virtual clock),
 * its picture the last frame, computed here from what the frame must
 * show: an analog clock's dial and hands at the time it printed (a time
 * of the run), a man walking in the rain (the drops from rand's own
 * sequence, the umbrella's fill the core's), and a solar system's planets
 * on their elliptical orbits; a car driven across the screen and a ball
 * bouncing in a box, their last frames.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/line.h"
#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

static int second_of_day(time_t t)
{
	struct tm tm;
	localtime_r(&t, &tm);
	return tm.tm_hour * 3600 + tm.tm_min * 60 + tm.tm_sec;
}

/* A hand as the clock draws it: from the centre to length along degrees clockwise from 12, truncated. */
static void clock_hand(Canvas *c, double degrees, int length, uint32_t colour)
{
	double a = degrees * M_PI / 180;
	line_draw(c, 320, 240, (int)(320 + length * sin(a)), (int)(240 - length * cos(a)), colour);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * The clock's last frame shows the time it printed, which lies between
 * the real time before the run and that after it plus the run's 3 virtual
 * seconds (gettime is the real time at the start and the virtual clock
 * since); the dial the core's circle and twelve ticks, the hands
 * hour (GREEN), minute (YELLOW), second (RED) in that order.
 */
START_TEST(test_analog_clock)
{
	time_t before = time(NULL);
	Run r;
	run("analog", &(RunOpts){.seconds = "3"}, &r);
	time_t after = time(NULL);
	ck_assert(r.have_pic);
	int h, m, s;
	ck_assert_int_eq(sscanf(r.out, "%d:%d:%d", &h, &m, &s), 3);
	int shown = h * 3600 + m * 60 + s, from = second_of_day(before);
	int span = (int)(after - before) + 4;
	ck_assert_msg((shown - from + 86400) % 86400 <= span, "%02d:%02d:%02d is not a time of the run", h, m, s);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, 320, 240, 200, ega[15]);
	for (int i = 0; i < 12; i++) {
		double a = i * 30 * M_PI / 180;
		line_draw(&want, (int)(320 + 180 * sin(a)), (int)(240 - 180 * cos(a)), (int)(320 + 195 * sin(a)),
		          (int)(240 - 195 * cos(a)), ega[15]);
	}
	clock_hand(&want, (h % 12) * 30 + m * 0.5, 100, ega[2]);
	clock_hand(&want, m * 6 + s * 0.1, 150, ega[14]);
	clock_hand(&want, s * 6, 170, ega[4]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * The rain's last frame: 100 ms a frame, so 20 frames in 2 s; drops from
 * rand() from its default seed (random(n) is rand() % n), 300 a frame,
 * the last frame's kept but those under the umbrella; the ground, the man
 * (his legs by the frame's parity) and the umbrella, an arc of the core's
 * circle and its chord, filled RED by the core's boundary fill.
 */
START_TEST(test_man_in_the_rain)
{
	Run r;
	run("rain", &(RunOpts){.seconds = "2"}, &r);
	ck_assert(r.have_pic);
	int frames;
	ck_assert_int_eq(sscanf(r.out, "%d", &frames), 1);
	ck_assert_int_eq(frames, 20);
	int f = frames - 1, x = 5 * f % 540;
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	srand(1);
	for (int k = 0; k < frames; k++)
		for (int i = 0; i < 300; i++) {
			int rx = rand() % 640, ry = rand() % 430;
			if (k == f && !(rx >= x - 10 && rx <= x + 110 && ry + 10 >= 190))
				line_draw(&want, rx, ry, rx + 2, ry + 10, ega[9]);
		}
	uint32_t white = ega[15];
	line_draw(&want, 0, 430, 639, 430, white);
	circle_draw(&want, x + 30, 300, 15, white);
	line_draw(&want, x + 30, 315, x + 30, 380, white);
	line_draw(&want, x + 30, 330, x + 50, 340, white);
	int spread = f % 2 == 0 ? 15 : 5;
	line_draw(&want, x + 30, 380, x + 30 - spread, 430, white);
	line_draw(&want, x + 30, 380, x + 30 + spread, 430, white);
	line_draw(&want, x + 50, 340, x + 50, 250, white);
	oracle_arc(&want, x + 50, 250, 0, 180, 50, white);
	line_draw(&want, x, 250, x + 100, 250, white);
	ck_assert_int_eq(fill_boundary(&want, x + 50, 230, ega[4], white, FILL_4, NULL), FILL_OK);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * The solar system's last frame: 50 ms a frame, 40 frames in 2 s, each
 * planet's angle its start plus its speed a frame; the sun and the
 * planets fillellipses, the orbits midpoint ellipses, drawn in the
 * program's order (sun, then each orbit and its planet).
 */
START_TEST(test_solar_system)
{
	static const int a[4] = {80, 140, 200, 260}, b[4] = {40, 70, 100, 130};
	static const int size[4] = {6, 9, 11, 8}, colour[4] = {7, 11, 9, 12};
	static const int start[4] = {0, 90, 180, 270}, speed[4] = {12, 8, 5, 3};
	Run r;
	run("solar", &(RunOpts){.seconds = "2"}, &r);
	ck_assert(r.have_pic);
	int frames;
	ck_assert_int_eq(sscanf(r.out, "%d", &frames), 1);
	ck_assert_int_eq(frames, 40);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	oracle_fillellipse(&want, 320, 240, 25, 25, ega[14], ega[14]);
	for (int i = 0; i < 4; i++) {
		oracle_ellipse(&want, 320, 240, a[i], b[i], ega[8]);
		int deg = (start[i] + speed[i] * (frames - 1)) % 360;
		int x = (int)(320 + a[i] * cos(deg * M_PI / 180)), y = (int)(240 - b[i] * sin(deg * M_PI / 180));
		oracle_fillellipse(&want, x, y, size[i], size[i], ega[colour[i]], ega[colour[i]]);
	}
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The car's last frame at x = 400: the ground, the body's outline, the wheels filled DARKGRAY up to their WHITE rims. */
START_TEST(test_moving_car)
{
	Run r;
	run("car", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	line_draw(&want, 0, 331, 639, 331, ega[2]);
	static const int body[][2] = {{0, 300}, {200, 300}, {200, 260}, {150, 260}, {120, 220},
	                              {60, 220},  {30, 260},  {0, 260},   {0, 300}};
	for (int i = 0; i < 8; i++)
		line_draw(&want, 400 + body[i][0], body[i][1], 400 + body[i + 1][0], body[i + 1][1], ega[12]);
	circle_draw(&want, 450, 310, 20, ega[15]);
	circle_draw(&want, 550, 310, 20, ega[15]);
	ck_assert_int_eq(fill_boundary(&want, 450, 310, ega[8], ega[15], FILL_4, NULL), FILL_OK);
	ck_assert_int_eq(fill_boundary(&want, 550, 310, ega[8], ega[15], FILL_4, NULL), FILL_OK);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The ball's 150th frame: its centre after 149 moves, reflected at the box's walls as the program reflects it. */
START_TEST(test_bouncing_ball)
{
	int x = 100, y = 100, dx = 6, dy = 4;
	for (int i = 0; i < 149; i++) {
		x += dx;
		y += dy;
		if (x - 20 <= 20 || x + 20 >= 620)
			dx = -dx;
		if (y - 20 <= 20 || y + 20 >= 460)
			dy = -dy;
	}
	ck_assert(dx < 0 || dy < 0); /* it has bounced */
	Run r;
	run("bounce", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	oracle_rectangle(&want, 20, 20, 620, 460, ega[15]);
	circle_draw(&want, x, y, 20, ega[14]);
	ck_assert_int_eq(fill_boundary(&want, x, y, ega[4], ega[14], FILL_4, NULL), FILL_OK);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi scenes");
	TCase *tc = tcase_create("scenes");
	tcase_add_test(tc, test_analog_clock);
	tcase_add_test(tc, test_man_in_the_rain);
	tcase_add_test(tc, test_solar_system);
	tcase_add_test(tc, test_moving_car);
	tcase_add_test(tc, test_bouncing_ball);
	suite_add_tcase(s, tc);
	return s;
}
