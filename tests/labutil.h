#ifndef CGLAB_TEST_LABUTIL_H
#define CGLAB_TEST_LABUTIL_H

/* Helpers for the lab suites: replay a script headless and look at the frame. */

#include <string.h>

#include "app/replay.h"
#include "testutil.h"

enum { LAB_W = 640, LAB_H = 480 };

/* Replays script in lab (NULL: the home screen) and draws the frame into c. */
static inline App *lab_run(const char *lab, const char *script, Canvas *c)
{
	App *a = app_new(LAB_W, LAB_H);
	ck_assert_ptr_nonnull(a);
	if (lab)
		ck_assert(app_open(a, lab_find(lab)));
	Script s;
	char err[256];
	ck_assert_msg(script_parse(script, &s, err, sizeof err), "%s", err);
	ck_assert_msg(replay_script(a, &s, err, sizeof err), "%s", err);
	script_free(&s);
	int w, h;
	app_size(a, &w, &h);
	ck_assert(canvas_new(c, w, h));
	app_draw(a, c);
	return a;
}

/* Counts the pixels of colour in the rectangle r. */
static inline long count_color(const Canvas *c, Rect r, uint32_t color)
{
	long n = 0;
	r = rect_intersect(r, (Rect){0, 0, c->width, c->height});
	for (int y = r.y0; y < r.y1; y++)
		for (int x = r.x0; x < r.x1; x++)
			n += c->pixels[y * c->stride + x] == color;
	return n;
}

#endif
