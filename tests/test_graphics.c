/*
 * graphics.h: the examples (experiments 2-4, written as students write
 * them, with putpixel and getpixel) run headless and must light exactly
 * the pixels of the core's own rasterizers, which the labs draw with; and
 * the library's BGI semantics that those programs rely on.
 */

#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/font.h"
#include "cglab/line.h"
#include "cglab/ppm.h"
#include "testutil.h"

enum { W = 640, H = 480 };

/* BGI's palette entries the examples use. */
enum {
	C_WHITE = 0xffffff, C_YELLOW = 0xffff55, C_LIGHTCYAN = 0x55ffff, C_LIGHTGREEN = 0x55ff55,
	C_LIGHTBLUE = 0x5555ff, C_LIGHTMAGENTA = 0xff55ff, C_RED = 0xaa0000,
};

/*
 * Runs program (a path) headless with CGLAB_GRAPHICS_OUTPUT and the given
 * keys, and loads the picture it wrote.  Returns the exit status, or -1.
 */
static int run_headless(const char *program, const char *keys, Canvas *out)
{
	char dir[] = "/tmp/cglab-graphics-XXXXXX";
	ck_assert_ptr_nonnull(mkdtemp(dir));
	char ppm[sizeof dir + 16];
	snprintf(ppm, sizeof ppm, "%s/out.ppm", dir);
	pid_t pid = fork();
	ck_assert_int_ge(pid, 0);
	if (pid == 0) {
		setenv("CGLAB_GRAPHICS_OUTPUT", ppm, 1);
		if (keys)
			setenv("CGLAB_GRAPHICS_KEYS", keys, 1);
		unsetenv("DISPLAY");
		execl(program, program, (char *)NULL);
		_exit(127);
	}
	int status;
	ck_assert_int_eq(waitpid(pid, &status, 0), pid);
	PpmStatus s = ppm_load(ppm, out);
	unlink(ppm);
	rmdir(dir);
	if (s != PPM_OK) {
		fprintf(stderr, "%s wrote no picture: %s\n", program, ppm_strerror(s));
		return -1;
	}
	return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void example_path(char *buf, size_t len, const char *name)
{
	snprintf(buf, len, "%s/examples/%s", getenv("top_builddir") ? getenv("top_builddir") : ".",
	         name);
}

/* Compares whole pictures and names the first differing pixel. */
static void assert_same(const Canvas *got, const Canvas *want)
{
	ck_assert_int_eq(got->width, want->width);
	ck_assert_int_eq(got->height, want->height);
	for (int y = 0; y < want->height; y++) {
		const uint32_t *g = got->pixels + (size_t)y * (size_t)got->stride;
		const uint32_t *w = want->pixels + (size_t)y * (size_t)want->stride;
		if (memcmp(g, w, (size_t)want->width * sizeof *w) == 0)
			continue;
		int x = 0;
		while (g[x] == w[x])
			x++;
		ck_abort_msg("pixel (%d,%d) is %06x, the core draws %06x", x, y, g[x], w[x]);
	}
}

/* Lines of the Cartesian plane whose origin is the screen pixel (cx, cy), y up. */
typedef struct {
	Canvas *c;
	int cx, cy;
	uint32_t color;
} PlanePlot;

static void plane_plot(void *ctx, int x, int y, int64_t i)
{
	(void)i;
	PlanePlot *p = ctx;
	canvas_put(p->c, p->cx + x, p->cy - y, p->color);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The lines example is the core's DDA and Bresenham lines, every slope and both axes. */
START_TEST(test_example_lines)
{
	static const int lines[][4] = {
		{0, 0, 200, 70},   {0, 0, 70, 200},    {0, 0, -200, 90},  {0, 0, -60, 210},
		{0, 0, -190, -80}, {0, 0, -50, -200},  {0, 0, 210, -60},  {0, 0, 90, -190},
		{-300, 0, 300, 0}, {0, -230, 0, 230},  {20, 20, 140, 140}, {-30, 30, -150, 150},
		{150, 10, 300, 17}, {-300, -20, -150, -29}, {100, -200, 101, -20}, {250, 200, 250, 200},
	};
	Canvas want, got;
	ck_assert(canvas_new(&want, W, H));
	Rect all = {INT_MIN, INT_MIN, INT_MAX, INT_MAX};
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
		const int *l = lines[i];
		PlanePlot p = {&want, (W - 1) / 2, (H - 1) / 2, i % 2 == 0 ? C_YELLOW : C_LIGHTCYAN};
		if (i % 2 == 0)
			line_dda_walk(all, l[0], l[1], l[2], l[3], plane_plot, &p);
		else
			line_walk(all, l[0], l[1], l[2], l[3], plane_plot, &p);
	}
	font_draw(&want, 10, 10, "DDA: yellow   Bresenham: cyan", C_WHITE, 1);
	char path[1024];
	example_path(path, sizeof path, "lines");
	ck_assert_int_eq(run_headless(path, NULL, &got), 0);
	assert_same(&got, &want);
	canvas_free(&want);
	canvas_free(&got);
}
END_TEST

/* The circles example is the core's midpoint circle, radii 0 and 1 included. */
START_TEST(test_example_circles)
{
	Canvas want, got;
	ck_assert(canvas_new(&want, W, H));
	int xc = (W - 1) / 2, yc = (H - 1) / 2;
	for (int r = 20; r <= 100; r += 20)
		circle_draw(&want, xc, yc, r, C_LIGHTGREEN);
	int d = 160, r = 60;
	circle_draw(&want, xc + d, yc - d / 2 - 20, r, C_YELLOW);
	circle_draw(&want, xc - d, yc - d / 2 - 20, r, C_YELLOW);
	circle_draw(&want, xc - d, yc + d / 2 + 20, r, C_YELLOW);
	circle_draw(&want, xc + d, yc + d / 2 + 20, r, C_YELLOW);
	circle_draw(&want, xc, yc, 0, C_WHITE);
	circle_draw(&want, xc, yc, 1, C_WHITE);
	char path[1024];
	example_path(path, sizeof path, "circles");
	ck_assert_int_eq(run_headless(path, NULL, &got), 0);
	assert_same(&got, &want);
	canvas_free(&want);
	canvas_free(&got);
}
END_TEST

static void polyline(Canvas *c, const int *xy, int n, uint32_t color)
{
	for (int i = 1; i < n; i++)
		line_draw(c, xy[2 * i - 2], xy[2 * i - 1], xy[2 * i], xy[2 * i + 1], color);
}

/* The fill example's own boundary and flood fills equal the core's 4-connected fills. */
START_TEST(test_example_fill)
{
	static const int house[] = {100, 400, 300, 400, 300, 250, 100, 250, 100, 400};
	static const int roof[] = {90, 250, 200, 150, 310, 250, 90, 250};
	static const int door[] = {170, 320, 230, 320, 230, 400, 170, 400, 170, 320};
	static const int star[] = {480, 120, 505, 200, 590, 200, 520, 250, 545, 330,
	                           480, 280, 415, 330, 440, 250, 370, 200, 455, 200, 480, 120};
	Canvas want, got;
	ck_assert(canvas_new(&want, W, H));
	polyline(&want, house, 5, C_WHITE);
	polyline(&want, roof, 4, C_WHITE);
	polyline(&want, door, 5, C_WHITE);
	polyline(&want, star, 11, C_LIGHTMAGENTA);
	ck_assert_int_eq(fill_boundary(&want, 130, 300, C_LIGHTBLUE, C_WHITE, FILL_4, NULL), FILL_OK);
	ck_assert_int_eq(fill_flood(&want, 480, 240, C_YELLOW, FILL_4, NULL), FILL_OK);
	ck_assert_int_eq(fill_boundary(&want, 200, 200, C_RED, C_WHITE, FILL_4, NULL), FILL_OK);
	char path[1024];
	example_path(path, sizeof path, "fill");
	ck_assert_int_eq(run_headless(path, NULL, &got), 0);
	assert_same(&got, &want);
	canvas_free(&want);
	canvas_free(&got);
}
END_TEST

/* The BGI semantics program (tests/graphics_bgi.c) draws what BGI's rules say. */
START_TEST(test_bgi_semantics)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/tests/graphics_bgi",
	         getenv("top_builddir") ? getenv("top_builddir") : ".");
	Canvas got;
	/* The program checks its own reads (getpixel, getch, getmaxx) and exits 0 if all agree. */
	ck_assert_int_eq(run_headless(path, "ab", &got), 0);
	ck_assert_int_eq(got.width, 200);
	ck_assert_int_eq(got.height, 100);
	/* setbkcolor(BLUE) after drawing: the background is blue everywhere, as the palette did. */
	ck_assert_uint_eq(canvas_get(&got, 199, 99, 1), 0x0000aa);
	/* bar(10, 10, 19, 14) includes both corners: 10 x 5 red pixels, nothing beyond. */
	ck_assert_uint_eq(canvas_get(&got, 10, 10, 1), 0xaa0000);
	ck_assert_uint_eq(canvas_get(&got, 19, 14, 1), 0xaa0000);
	ck_assert_uint_eq(canvas_get(&got, 20, 14, 1), 0x0000aa);
	ck_assert_uint_eq(canvas_get(&got, 19, 15, 1), 0x0000aa);
	/* rectangle(30, 10, 40, 20) outlines both corners, the inside stays background. */
	ck_assert_uint_eq(canvas_get(&got, 30, 10, 1), 0xffffff);
	ck_assert_uint_eq(canvas_get(&got, 40, 20, 1), 0xffffff);
	ck_assert_uint_eq(canvas_get(&got, 35, 15, 1), 0x0000aa);
	canvas_free(&got);
}
END_TEST

/* BGI's sixteen colours (the EGA/VGA palette), for pictures drawn in colour numbers. */
static const uint32_t ega[16] = {
	0x000000, 0x0000aa, 0x00aa00, 0x00aaaa, 0xaa0000, 0xaa00aa, 0xaa5500, 0xaaaaaa,
	0x555555, 0x5555ff, 0x55ff55, 0x55ffff, 0xff5555, 0xff55ff, 0xffff55, 0xffffff,
};

static int view_shade(int x, int y) { return ((x + 20) * 7 + (y + 20) * 3) % 15 + 1; }

/*
 * Exclusive-ors color into c at every pixel that any of the n segments
 * (a figure: one line, rectangle or polyline call) lights inside clip,
 * once: the segments are drawn by the core into a mask first.
 */
static void xor_figure(Canvas *c, Rect clip, uint32_t color, const LineSegment *segs, int n,
                       LineStyle style)
{
	Canvas mask;
	ck_assert(canvas_new(&mask, c->width, c->height));
	canvas_set_clip(&mask, clip);
	LinePen pen = {style, 0};
	for (int i = 0; i < n; i++)
		line_styled(&mask, &pen, segs[i].x0, segs[i].y0, segs[i].x1, segs[i].y1, 1u);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (canvas_get(&mask, x, y, 0))
				c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] ^= color;
	canvas_free(&mask);
}

/* xor_figure's one thick line, by Borland's definition (test_thick_line). */
static void xor_thick_line(Canvas *c, Rect clip, uint32_t color, LineSegment s, uint32_t bits)
{
	Canvas mask;
	ck_assert(canvas_new(&mask, c->width, c->height));
	canvas_set_clip(&mask, clip);
	test_thick_line(&mask, s.x0, s.y0, s.x1, s.y1, bits, 0, 1u);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (canvas_get(&mask, x, y, 0))
				c->pixels[(size_t)y * (size_t)c->stride + (size_t)x] ^= color;
	canvas_free(&mask);
}

/*
 * Viewports and XOR_PUT (tests/graphics_view.c) on the pixel path and in
 * lines equal the core drawing the same into a canvas clipped to the
 * viewport: putpixel clipped or not, relative coordinates, XOR lines,
 * rectangles and polylines inverting each pixel once, styles and thick
 * lines included, putpixel copying whatever the write mode.
 */
START_TEST(test_viewport_and_xor)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/tests/graphics_view",
	         getenv("top_builddir") ? getenv("top_builddir") : ".");
	Canvas got, want;
	ck_assert_int_eq(run_headless(path, NULL, &got), 0);
	ck_assert(canvas_new(&want, W, H)); /* colour numbers until the end */
	/* A clipping viewport at (100, 20), 200x140: the square beyond it is cut. */
	canvas_set_clip(&want, (Rect){100, 20, 300, 160});
	for (int y = -20; y < 160; y++)
		for (int x = -20; x < 220; x++)
			canvas_put(&want, 100 + x, 20 + y, (uint32_t)view_shade(x, y));
	line_draw(&want, 90, 90, 310, 120, 15);
	/* Not clipping, at (360, 40): all of it. */
	canvas_reset_clip(&want);
	for (int y = -20; y < 160; y++)
		for (int x = -20; x < 220; x++)
			canvas_put(&want, 360 + x, 40 + y, (uint32_t)view_shade(x, y));
	circle_draw(&want, 460, 110, 90, 0);
	/* The lower half, a viewport at (0, 240): the pattern, then XOR figures. */
	for (int y = 0; y < 240; y++)
		for (int x = 0; x < W; x++)
			canvas_put(&want, x, 240 + y, (uint32_t)((x / 8 + y / 8) % 16));
	Rect half = {0, 240, W, H};
	for (int i = 0, x = -100; x < 800; x += 37, i++) {
		LineSegment fan = {320, 360, x, 240 + (i % 2 ? -50 : 300)};
		xor_figure(&want, half, 14, &fan, 1, LINE_SIMPLE);
	}
	LineSegment rect[] = {{600, 440, 700, 440}, {700, 440, 700, 500}, {700, 500, 600, 500},
	                      {600, 500, 600, 440}};
	xor_figure(&want, half, 11, rect, 4, LINE_SIMPLE);
	int star[] = {50, 10, 80, 120, 5, 40, 95, 40, 20, 120, 50, 10};
	LineSegment poly[5];
	for (int i = 0; i < 5; i++)
		poly[i] = (LineSegment){star[2 * i], 240 + star[2 * i + 1], star[2 * i + 2],
		                        240 + star[2 * i + 3]};
	xor_figure(&want, half, 11, poly, 5, LINE_SIMPLE);
	LineSegment to = {10, 470, 300, 420}, rel = {300, 420, 250, 475};
	xor_figure(&want, half, 11, &to, 1, LINE_SIMPLE);
	xor_figure(&want, half, 11, &rel, 1, LINE_SIMPLE);
	/* Borland's DASHED_LINE, 0xF8F8 from bit 15: five on, three off (the core's mask bit 0 first). */
	xor_thick_line(&want, half, 11, (LineSegment){400, 260, 620, 330}, 0x1f1fu);
	canvas_put(&want, 630, 470, 4);
	canvas_set_clip(&want, half);
	line_draw(&want, 0, 479, 639, 440, 12);
	canvas_reset_clip(&want);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			want.pixels[(size_t)y * (size_t)want.stride + (size_t)x] =
			        ega[want.pixels[(size_t)y * (size_t)want.stride + (size_t)x] & 15];
	assert_same(&got, &want);
	canvas_free(&want);
	canvas_free(&got);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("graphics");
	TCase *tc = tcase_create("examples");
	tcase_set_timeout(tc, 60);
	tcase_add_test(tc, test_example_lines);
	tcase_add_test(tc, test_example_circles);
	tcase_add_test(tc, test_example_fill);
	tcase_add_test(tc, test_bgi_semantics);
	tcase_add_test(tc, test_viewport_and_xor);
	suite_add_tcase(s, tc);
	return s;
}
