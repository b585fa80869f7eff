/* The Animation lab, driven headless by scripts. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ui/theme.h"
#include "labutil.h"

static bool same(const Canvas *a, const Canvas *b)
{
	return memcmp(a->pixels, b->pixels, (size_t)a->width * a->height * 4) == 0;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The same scene time gives the same pixels, however the time was ticked. */
START_TEST(same_time_same_pixels)
{
	for (int scene = 1; scene <= 5; scene++) {
		char one[64], many[256];
		snprintf(one, sizeof one, "key %d\ntick 2500", scene);
		snprintf(many, sizeof many, "key %d\ntick 1000\ntick 700\ntick 300\ntick 500", scene);
		Canvas a, b;
		App *x = lab_run("anim", one, &a);
		App *y = lab_run("anim", many, &b);
		ck_assert_msg(same(&a, &b), "scene %d", scene);
		canvas_free(&a);
		canvas_free(&b);
		app_free(x);
		app_free(y);
	}
}
END_TEST

/* Time changes the picture; pausing stops the change. */
START_TEST(pause_stops_change)
{
	Canvas a, b, p1, p2;
	App *w = lab_run("anim", "key 3\ntick 1000", &a);
	App *x = lab_run("anim", "key 3\ntick 1500", &b);
	App *y = lab_run("anim", "key 3\ntick 1000\nkey space", &p1);
	App *z = lab_run("anim", "key 3\ntick 1000\nkey space\ntick 5000", &p2);
	ck_assert(!same(&a, &b));
	ck_assert(!app_animating(y));
	/* Paused: only the title's "(paused)" differs from the running picture at 1 s. */
	ck_assert(same(&p1, &p2));
	size_t off = (size_t)30 * LAB_W, len = (size_t)LAB_W * (LAB_H - 46) * 4;
	ck_assert_int_eq(memcmp(a.pixels + off, p2.pixels + off, len), 0);
	canvas_free(&a);
	canvas_free(&b);
	canvas_free(&p1);
	canvas_free(&p2);
	app_free(w);
	app_free(x);
	app_free(y);
	app_free(z);
}
END_TEST

/* Speed scales time: at double speed 1 s of ticks is 2 s of scene time. */
START_TEST(speed_scales_time)
{
	Canvas fast, slow;
	App *x = lab_run("anim", "key 4\nkey plus\ntick 1000\nkey minus", &fast);
	App *y = lab_run("anim", "key 4\ntick 2000", &slow);
	ck_assert(same(&fast, &slow));
	canvas_free(&fast);
	canvas_free(&slow);
	app_free(x);
	app_free(y);
}
END_TEST

/* The centroid of the pixels of colour in c (false if there are none). */
static bool centroid(const Canvas *c, uint32_t color, double *cx, double *cy)
{
	double sx = 0, sy = 0;
	long n = 0;
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (c->pixels[y * c->stride + x] == color) {
				sx += x;
				sy += y;
				n++;
			}
	if (n == 0)
		return false;
	*cx = sx / (double)n;
	*cy = sy / (double)n;
	return true;
}

enum { SECOND_HAND = 0xc0392b };

/* The red second hand's centroid after the scene time of script. */
static void second_hand(const char *script, double *x, double *y)
{
	Canvas c;
	App *a = lab_run("anim", script, &c);
	ck_assert_msg(centroid(&c, SECOND_HAND, x, y), "no second hand after '%s'", script);
	canvas_free(&c);
	app_free(a);
}

/*
 * The clock shows the time it is given, 10:10:00 plus scene time headless:
 * at t = 65 s the readout under the title says 10:11:05 and the second hand
 * points 5 s (30 degrees) clockwise from twelve.  The hand's pivot and
 * length come from two other times: at 10:10:00 it points up, at 10:10:15
 * right, so its centroid is the pivot minus (0, L), then plus (L, 0).
 */
START_TEST(clock_shows_time)
{
	Canvas c;
	App *a = lab_run("anim", "key 1\ntick 65000", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "t 65.00 s") != NULL, "%s", st);
	ck_assert(text_shown(&c, 10, 8 + FONT_CELL_H, "10:11:05", THEME_DIM));
	canvas_free(&c);
	app_free(a);
	double ux, uy, rx, ry, x, y;
	second_hand("key 1\ntick 0", &ux, &uy);
	second_hand("key 1\ntick 15000", &rx, &ry);
	second_hand("key 1\ntick 65000", &x, &y);
	double px = ux, py = ry, len = rx - ux;
	ck_assert_msg(len > 5 && fabs((py - uy) - len) < 1, "up (%g,%g), right (%g,%g)", ux, uy, rx, ry);
	double deg = atan2(x - px, py - y) * 180 / M_PI; /* clockwise from twelve, y down */
	ck_assert_msg(fabs(deg - 30) < 2, "the second hand points %g degrees from twelve", deg);
	ck_assert_msg(fabs(hypot(x - px, y - py) - len) < 1, "the hand's centroid is off its length");
}
END_TEST

/* '.' steps exactly one 60 Hz frame, and pauses. */
START_TEST(step_one_frame)
{
	Canvas stepped, ticked;
	App *x = lab_run("anim", "key 5\nkey period\nkey period\nkey period", &stepped);
	App *y = lab_run("anim", "key 5\ntick 50\nkey space", &ticked);
	ck_assert(!app_animating(x));
	ck_assert(same(&stepped, &ticked)); /* 3 x 1/60 s = 50 ms */
	canvas_free(&stepped);
	canvas_free(&ticked);
	app_free(x);
	app_free(y);
}
END_TEST

/*
 * The kaleidoscope has three patterns, each mirror-symmetric about the
 * vertical axis through the centre at t = 0.  Its wedges are 360/n degrees
 * (n = 6, 8, 12 folds), each mirrored about its bisector, so the figure has
 * n mirror axes, one of them vertical; the world is centred on the lab
 * area, so device column x mirrors to column width - x.  The scan-line
 * rule fills ceil(xl) .. ceil(xr) - 1, which is not itself symmetric: where
 * an edge crosses a scan line exactly at a pixel centre (a vertical edge
 * between rounded vertices) the mirror image lands one column over.  So
 * every lit pixel must have its mirror image, in its colour, within one
 * column of width - x, and at least 95% exactly there.  (Without the
 * mirrored copies, over 85% of the pixels have none.)
 */
START_TEST(kaleidoscope_patterns)
{
	Canvas p[3];
	App *a[3];
	a[0] = lab_run("anim", "key 5\nkey space", &p[0]);
	a[1] = lab_run("anim", "key 5\nkey p\nkey space", &p[1]);
	a[2] = lab_run("anim", "key 5\nkey p\nkey p\nkey space", &p[2]);
	ck_assert(!same(&p[0], &p[1]) && !same(&p[1], &p[2]));
	char st[256];
	app_status(a[2], st, sizeof st);
	ck_assert_msg(strncmp(st, "Animation | kaleidoscope", 24) == 0, "%s", st);
	for (int i = 0; i < 3; i++) {
		long lit = 0, exact = 0;
		for (int y = 40; y < 440; y++)
			for (int x = 2; x < LAB_W - 1; x++) {
				const uint32_t *row = p[i].pixels + y * LAB_W;
				uint32_t v = row[x];
				if (v == 0x050505)
					continue;
				lit++;
				exact += row[LAB_W - x] == v;
				if (row[LAB_W - x] != v && row[LAB_W - x - 1] != v && row[LAB_W - x + 1] != v)
					ck_abort_msg("pattern %d: pixel (%d,%d) %06x has no mirror image near (%d,%d)",
					             i, x, y, v, LAB_W - x, y);
			}
		ck_assert_int_gt(lit, 500);
		ck_assert_msg(exact * 100 >= lit * 95, "pattern %d: only %ld of %ld lit pixels mirror exactly",
		              i, exact, lit);
		canvas_free(&p[i]);
		app_free(a[i]);
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_anim");
	TCase *t = tcase_create("anim");
	tcase_add_test(t, same_time_same_pixels);
	tcase_add_test(t, pause_stops_change);
	tcase_add_test(t, speed_scales_time);
	tcase_add_test(t, clock_shows_time);
	tcase_add_test(t, step_one_frame);
	tcase_add_test(t, kaleidoscope_patterns);
	suite_add_tcase(s, t);
	return s;
}
