/*
 * The lab-program corpus (tests/bgi/), each program run headless as a
 * student's would be: its picture against the core's rasterizers or an
 * independent computation, its output against the values the documented
 * rules give (the headless clock of vclock.h, conio's ANSI sequences, the C
 * library's generators).
 */

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <math.h>

#include "cglab/circle.h"
#include "cglab/fill.h"
#include "cglab/font.h"
#include "cglab/polyfill.h"
#include "cglab/line.h"
#include "cglab/ppm.h"
#include "graphics/graphics.h" /* the constants only: nothing of the library is linked */
#undef random /* glibc's, for the oracle of randoms.c */
#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The Hershey fonts read again, independently of the library: glyph ch of
 * NAME.jhf is line ch - 31 (one record a line in Debian's files), its count
 * in columns 6-8, then its pairs, each coordinate a character minus 'R'.
 */
typedef struct {
	int left, right;        /* the edges */
	int top, bottom;        /* the least and greatest y of its points */
	int min_x, max_x;       /* the least and greatest x */
} JhfGlyph;

static JhfGlyph jhf_glyph(const char *name, int ch)
{
	char path[512], line[4096];
	snprintf(path, sizeof path, "%s/%s.jhf", HERSHEY_FONTS_DIR, name);
	FILE *f = fopen(path, "r");
	ck_assert_msg(f != NULL, "%s", path);
	for (int i = 32; i <= ch; i++)
		ck_assert_ptr_nonnull(fgets(line, sizeof line, f));
	fclose(f);
	int count = atoi((char[4]){line[5], line[6], line[7], 0});
	ck_assert_int_ge((int)strlen(line), 8 + 2 * count);
	JhfGlyph g = {line[8] - 'R', line[9] - 'R', 1000, -1000, 1000, -1000};
	for (int i = 1; i < count; i++) {
		char x = line[8 + 2 * i], y = line[9 + 2 * i];
		if (x == ' ' && y == 'R')
			continue;
		g.min_x = x - 'R' < g.min_x ? x - 'R' : g.min_x;
		g.max_x = x - 'R' > g.max_x ? x - 'R' : g.max_x;
		g.top = y - 'R' < g.top ? y - 'R' : g.top;
		g.bottom = y - 'R' > g.bottom ? y - 'R' : g.bottom;
	}
	return g;
}

/* round(v * n / d), halves up: the documented rounding of a stroked font's sizes. */
static int rounded(int v, int n, int d)
{
	int t = 2 * v * n + d;
	return t >= 0 ? t / (2 * d) : -((-t + 2 * d - 1) / (2 * d));
}

/* The columns s's ink covers (half-open, from the text's left edge) at n/d across. */
static void jhf_ink_columns(const char *name, const char *s, int n, int d, int *x0, int *x1)
{
	int origin = 0;
	*x0 = INT_MAX;
	*x1 = INT_MIN;
	for (; *s; s++) {
		JhfGlyph g = jhf_glyph(name, (unsigned char)*s);
		int lo = origin + rounded(g.min_x - g.left, n, d), hi = origin + rounded(g.max_x - g.left, n, d) + 1;
		*x0 = lo < *x0 ? lo : *x0;
		*x1 = hi > *x1 ? hi : *x1;
		origin += rounded(g.right - g.left, n, d);
	}
}

/* The width of s in the stroked font NAME at the scale n/d across: its glyphs' advances, each rounded. */
static int jhf_width(const char *name, const char *s, int n, int d)
{
	int w = 0;
	for (; *s; s++) {
		JhfGlyph g = jhf_glyph(name, (unsigned char)*s);
		w += rounded(g.right - g.left, n, d);
	}
	return w;
}

/* The number of loop turns a program polling once and delaying d ms a turn makes before its poll is true at S ms. */
static int turns_before_key(int poll_ms, int d, int s_ms)
{
	int t = 0, turns = 0;
	for (;;) {
		t += poll_ms;
		if (t >= s_ms)
			return turns;
		turns++;
		t += d;
	}
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* while (!kbhit()) with cleardevice frames: it ends at S by itself, and its picture is the last frame. */
START_TEST(test_ball_runs_until_the_virtual_key)
{
	Run r;
	run("ball", &(RunOpts){.seconds = "1"}, &r);
	/* void main: the exit status is whatever was left in the register. */
	int frames, x;
	ck_assert_int_eq(sscanf(r.out, "%d %d", &frames, &x), 2);
	ck_assert_int_eq(frames, turns_before_key(1, 40, 1000));
	/* The ball bounces between 40 and 600 by 7 a frame: its last place, independently. */
	int want_x = 40, dx = 7;
	for (int i = 1; i < frames; i++) {
		want_x += dx;
		if (want_x > 600 || want_x < 40)
			dx = -dx;
	}
	ck_assert_int_eq(x, want_x);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, x, 240, 30, ega[14]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The expected car of tests/bgi/endless.c at i, in white. */
static void draw_car(Canvas *c, int i)
{
	canvas_clear(c, 0);
	line_draw(c, i, 300, i + 100, 300, ega[15]);
	line_draw(c, i + 100, 300, i + 100, 340, ega[15]);
	line_draw(c, i + 100, 340, i, 340, ega[15]);
	line_draw(c, i, 340, i, 300, ega[15]);
	circle_draw(c, i + 25, 350, 10, ega[15]);
	circle_draw(c, i + 75, 350, 10, ega[15]);
}

/* The i of the last and the second-to-last lines the program printed. */
static void last_two(const char *out, int *last, int *before)
{
	*last = *before = -1;
	for (const char *p = out; *p;) {
		*before = *last;
		*last = atoi(p);
		p = strchr(p, '\n');
		if (!p)
			break;
		p++;
	}
}

/* An endless while (1) is stopped at twice S, status 0, its last frame written (not a cleared buffer). */
START_TEST(test_endless_program_is_stopped_at_the_bound)
{
	Run r;
	run("endless", &(RunOpts){.seconds = "0.5"}, &r);
	ck_assert_int_eq(r.status, 0);
	int last, before;
	last_two(r.out, &last, &before);
	/* 1000 ms of delay(25): the 40th delay reaches the bound, after frame i = 3 * 39. */
	ck_assert_int_eq(last, 117);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	draw_car(&want, last);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* SIGTERM writes the last frame shown (a whole car), then the signal ends the program. */
START_TEST(test_sigterm_writes_the_last_frame)
{
	Run r;
	run("endless", &(RunOpts){.seconds = "100000", .kill_after = 3}, &r);
	ck_assert_int_eq(r.status, 128 + SIGTERM);
	ck_assert(r.have_pic);
	int last, before;
	last_two(r.out, &last, &before);
	ck_assert_int_ge(before, 0);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	draw_car(&want, last);
	bool ok = same(&r.pic, &want, false);
	if (!ok) {
		/* Stopped between drawing a frame and showing it: the one before. */
		draw_car(&want, before);
		ok = same(&r.pic, &want, true);
	}
	ck_assert(ok);
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* A program that clears the screen after showing each frame leaves its last frame, not a blank. */
START_TEST(test_last_frame_not_the_cleared_buffer)
{
	Run r;
	run("flipbook", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, 320, 240, 100, ega[5]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* CGLAB_GRAPHICS_FRAMES: one PNG a shown frame, numbered from 1, as many as the frames shown. */
START_TEST(test_frames_are_written)
{
	Run r;
	run("ball", &(RunOpts){.seconds = "0.2", .frames = true}, &r);
	int frames, x;
	ck_assert_int_eq(sscanf(r.out, "%d %d", &frames, &x), 2);
	/* Every frame moves the ball, so every one differs from the one before; the first
	 * kbhit shows the empty screen. */
	for (int i = 1; i <= frames + 1; i++)
		ck_assert_msg(frame_written(r.dir, i), "frame %d missing", i);
	ck_assert(!frame_written(r.dir, frames + 2));
	run_done(&r);
}
END_TEST

/* conio on the terminal: the ANSI sequences for the window, cursor and colours; keys from stdin. */
START_TEST(test_conio_menu)
{
	Run r;
	run("menu", &(RunOpts){.input = "2hello\n"}, &r);
	ck_assert_int_eq(r.status, 0);
	/* SGR: CGA yellow (14) is bright ANSI yellow (93), CGA blue (1) ANSI blue (44). */
	const char *want = "\033[0;37;40m\033[2J\033[1;1H"
	                   "\033[3;10H\033[0;93;44mMENU 1"
	                   "\033[5;1H\033[0;37;40m1. Line\r\033[1G\n\033[1G2. Circle"
	                   "|16 3|hello"
	                   "\033[10;5H*|2 hello 5 2 1|\n";
	ck_assert_str_eq(r.out, want);
	ck_assert(!r.have_pic);
	run_done(&r);
}
END_TEST

/* scanf of coordinates, then Bresenham's line and a pixel: the core's pixels. */
START_TEST(test_line_from_scanf)
{
	Run r;
	run("lineinput", &(RunOpts){.input = "10 20 300 150\n"}, &r);
	/* void main: the exit status is whatever was left in the register (not asserted). */
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	line_draw(&want, 10, 20, 300, 150, ega[15]);
	canvas_put(&want, 10, 25, ega[12]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* WinBGIm in C++: initwindow(w, h), GetAsyncKeyState's Escape at S, random(n) from rand(). */
START_TEST(test_winbgim_cxx)
{
	Run r;
	run("winbgim", &(RunOpts){.seconds = "1"}, &r);
	ck_assert_int_eq(r.status, 0);
	int steps = atoi(r.out);
	ck_assert_int_eq(steps, turns_before_key(1, 20, 1000));
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 320, 240));
	srand(11);
	for (int i = 0; i < steps; i++) {
		int x = rand() % 320, y = rand() % 240, c = 1 + rand() % 15;
		canvas_put(&want, x, y, ega[c]);
	}
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* Whether the local time of day s (seconds since midnight), or with s < 0 the date y-m-d, is that of a moment in [t0, t1]. */
static bool local_moment_in(time_t t0, time_t t1, int s, int y, int m, int d)
{
	for (time_t t = t0; t <= t1; t++) {
		struct tm tm;
		localtime_r(&t, &tm);
		if (s >= 0 ? tm.tm_hour * 3600 + tm.tm_min * 60 + tm.tm_sec == s
		           : tm.tm_year + 1900 == y && tm.tm_mon + 1 == m && tm.tm_mday == d)
			return true;
	}
	return false;
}

/*
 * dos.h: gettime follows the headless clock (delay 1.5 s and sleep 2 s are
 * 3.5 s of it) from the real time at the start; getdate is the date then.
 */
START_TEST(test_dos_time)
{
	time_t before = time(NULL);
	Run r;
	run("clock", &(RunOpts){0}, &r);
	time_t after = time(NULL);
	ck_assert_int_eq(r.status, 0);
	int h0, m0, s0, c0, h1, m1, s1, c1, year, month, day;
	ck_assert_int_eq(sscanf(r.out, "%d:%d:%d.%d %d:%d:%d.%d %d-%d-%d", &h0, &m0, &s0, &c0, &h1,
	                        &m1, &s1, &c1, &year, &month, &day),
	                 11);
	int t0 = h0 * 3600 + m0 * 60 + s0, t1 = h1 * 3600 + m1 * 60 + s1;
	int elapsed = ((t1 * 100 + c1) - (t0 * 100 + c0) + 8640000) % 8640000;
	ck_assert_int_eq(elapsed, 350);
	ck_assert_msg(local_moment_in(before, after, t0, 0, 0, 0), "start: %s", r.out);
	/* getdate at 3.5 s of the clock: the date of a moment up to 4 s after the run's real ones. */
	ck_assert_msg(local_moment_in(before, after + 4, -1, year, month, day), "date: %s", r.out);
	run_done(&r);
}
END_TEST

/*
 * random(n) is rand() % n and random() is glibc's, in one program; after
 * randomize(), random(n) draws from srand(time(NULL)): a second of the run.
 */
START_TEST(test_random_both_meanings)
{
	time_t before = time(NULL);
	Run r;
	run("randoms", &(RunOpts){0}, &r);
	time_t after = time(NULL);
	ck_assert_int_eq(r.status, 0);
	char want[512];
	int n = 0;
	srand(5);
	for (int i = 0; i < 5; i++)
		n += snprintf(want + n, sizeof want - (size_t)n, "%d ", rand() % 100);
	srandom(9);
	for (int i = 0; i < 3; i++)
		n += snprintf(want + n, sizeof want - (size_t)n, "%ld ", random());
	ck_assert_msg(strncmp(r.out, want, (size_t)n) == 0, "output %s, expected %s...", r.out, want);
	bool seeded = false;
	for (time_t t = before; t <= after && !seeded; t++) {
		char tail[128];
		int k = 0;
		srand((unsigned)t);
		for (int i = 0; i < 3; i++)
			k += snprintf(tail + k, sizeof tail - (size_t)k, "%d ", rand() % 32768);
		snprintf(tail + k, sizeof tail - (size_t)k, "1\n");
		seeded = strcmp(r.out + n, tail) == 0;
	}
	ck_assert_msg(seeded, "after randomize: %s", r.out + n);
	run_done(&r);
}
END_TEST


enum { MARK = 0x1000 };

/* Every MARK pixel of c (colour numbers) becomes the mask's colour or colour 0, tiled on the screen. */
static void apply_mask(Canvas *c, const unsigned char *mask, int color)
{
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			uint32_t *p = &c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
			if (*p == MARK)
				*p = (mask[y & 7] >> (7 - (x & 7))) & 1 ? (uint32_t)color : 0;
		}
}

static void to_rgb(Canvas *c)
{
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			uint32_t *p = &c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
			*p = ega[*p & 15];
		}
}

/* Every fill style, a user pattern, a patterned polygon and flood fill: the masks tiled on the screen, the shapes the core's. */
START_TEST(test_fill_patterns)
{
	Run r;
	run("patterns", &(RunOpts){0}, &r);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int k = 0; k < 12; k++) {
		canvas_fill_rect(&want, (Rect){10 + 40 * k, 13, 44 + 40 * k, 201}, MARK);
		apply_mask(&want, bgi_masks[k], 1 + k);
	}
	static const unsigned char checks[8] = {0x55, 0xaa, 0x55, 0xaa, 0x0f, 0xf0, 0x0f, 0xf0};
	canvas_fill_rect(&want, (Rect){10, 250, 110, 290}, MARK);
	apply_mask(&want, checks, 12);
	Point tri[] = {{500, 300}, {620, 300}, {560, 400}, {500, 300}};
	ck_assert(poly_fill(&want, tri, 4, POLY_EVEN_ODD, MARK));
	apply_mask(&want, bgi_masks[8], 2);
	for (int i = 0; i < 4; i++)
		line_draw(&want, tri[i].x, tri[i].y, tri[(i + 1) % 4].x, tri[(i + 1) % 4].y, 14);
	circle_draw(&want, 300, 380, 50, 14);
	ck_assert_int_eq(fill_boundary(&want, 300, 380, MARK, 14, FILL_4, NULL), FILL_OK);
	apply_mask(&want, bgi_masks[9], 3);
	to_rgb(&want);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* pieslice and bar3d: the slice's pixel centres inside the circle and on its angles, the core's circle and lines. */
START_TEST(test_pieslice_and_bar3d)
{
	Run r;
	run("piechart", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	/* The arc's ends: (200 + 80 cos 120, 200 - 80 sin 120), rounded. */
	ck_assert_str_eq(r.out, "200 200 280 200 160 131\n");
	ck_assert(r.have_pic);
	Canvas want, ring;
	ck_assert(canvas_new(&want, 640, 480));
	ck_assert(canvas_new(&ring, 640, 480));
	for (int dy = -80; dy <= 80; dy++) {
		int w = (int)floor(80 * sqrt(1.0 - dy * dy / 6400.0) + 1e-9);
		for (int dx = -w; dx <= w; dx++)
			if ((dx == 0 && dy == 0) || direction_on_arc(dx, dy, 0, 120))
				canvas_put(&want, 200 + dx, 200 + dy, 4);
	}
	circle_draw(&ring, 200, 200, 80, 1);
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++)
			if (ring.pixels[(size_t)y * (size_t)ring.stride + (size_t)x] &&
			    direction_on_arc(x - 200, y - 200, 0, 120))
				canvas_put(&want, x, y, 15);
	line_draw(&want, 200, 200, 280, 200, 15);
	line_draw(&want, 200, 200, 160, 131, 15);
	/* bar3d: the bar, its outline, the top (TOP_ON) and the side, 45 degrees deep. */
	static const int bars[2][6] = {{400, 150, 450, 400, 20, 1}, {480, 250, 530, 400, 15, 0}};
	for (int i = 0; i < 2; i++) {
		const int *b = bars[i];
		int l = b[0], t = b[1], rr = b[2], bt = b[3], d = b[4];
		canvas_fill_rect(&want, (Rect){l, t, rr + 1, bt + 1}, 2);
		line_draw(&want, l, t, rr, t, 15);
		line_draw(&want, rr, t, rr, bt, 15);
		line_draw(&want, rr, bt, l, bt, 15);
		line_draw(&want, l, bt, l, t, 15);
		if (b[5]) {
			line_draw(&want, l, t, l + d, t - d, 15);
			line_draw(&want, l + d, t - d, rr + d, t - d, 15);
			line_draw(&want, rr + d, t - d, rr, t, 15);
		}
		line_draw(&want, rr + d, t - d, rr + d, bt - d, 15);
		line_draw(&want, rr + d, bt - d, rr, bt, 15);
	}
	to_rgb(&want);
	/* The sector (an ellipse 100 x 60 from 150 to 300 degrees) is compared by samples. */
	Rect sector_box = {100, 140, 301, 261};
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++) {
			if (rect_contains(sector_box, x, y) &&
			    !(hypot(x - 200, y - 200) <= 79 && direction_on_arc(x - 200, y - 200, 0, 120)))
				continue;
			uint32_t g = r.pic.pixels[(size_t)y * (size_t)r.pic.stride + (size_t)x];
			uint32_t w = want.pixels[(size_t)y * (size_t)want.stride + (size_t)x];
			ck_assert_msg(g == w, "pixel (%d,%d) is %06x, expected %06x", x, y, g, w);
		}
	ck_assert_uint_eq(r.pic.pixels[230 * r.pic.stride + 150], ega[1]); /* 217 degrees, inside */
	ck_assert_uint_eq(r.pic.pixels[150 * r.pic.stride + 290], 0);      /* 30 degrees, outside the ellipse's slice */
	canvas_free(&ring);
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* getimage and putimage with all five operations: each pixel the operation on the two colour numbers. */
START_TEST(test_images_every_operation)
{
	Run r;
	run("images", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	/* imagesize: the header's two words, then a byte a pixel of the 30 x 20, either corner first. */
	ck_assert_str_eq(r.out, "604 604\n");
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	for (int y = 0; y < 480; y++)
		for (int x = 0; x < 640; x++)
			want.pixels[(size_t)y * (size_t)want.stride + (size_t)x] = (uint32_t)((3 * x + y) % 16);
	unsigned sprite[20][30];
	for (int y = 0; y < 20; y++)
		for (int x = 0; x < 30; x++) {
			sprite[y][x] = (unsigned)((x * y + 1) % 16);
			canvas_put(&want, 5 + x, 5 + y, sprite[y][x]);
		}
	for (int op = 0; op <= 5; op++) {
		int x0 = op < 5 ? 100 + 50 * op : 625, y0 = op < 5 ? 100 : 470;
		for (int y = 0; y < 20; y++)
			for (int x = 0; x < 30; x++) {
				uint32_t d = canvas_get(&want, x0 + x, y0 + y, 0), s = sprite[y][x];
				uint32_t v = op == 1 ? d ^ s : op == 2 ? d | s : op == 3 ? d & s : op == 4 ? 15 - s : s;
				canvas_put(&want, x0 + x, y0 + y, v);
			}
	}
	to_rgb(&want);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* The EGA's colour c (rgbRGB), independently of the library. */
static uint32_t ega64(int c)
{
	int r = ((c >> 2) & 1) * 2 + ((c >> 5) & 1), g = ((c >> 1) & 1) * 2 + ((c >> 4) & 1);
	int b = (c & 1) * 2 + ((c >> 3) & 1);
	return (uint32_t)(r * 0x55) << 16 | (uint32_t)(g * 0x55) << 8 | (uint32_t)(b * 0x55);
}

/* The palette: each colour's bar shows its DAC register's colour; setbkcolor shows colour 0 as BLUE. */
START_TEST(test_palette)
{
	Run r;
	run("palette", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.out, "16 0 1 9 3 36 5 20 7 56 57 58 59 60 61 62 63 15 16\n");
	ck_assert(r.have_pic);
	static const int regs[16] = {1, 1, 9, 3, 36, 5, 20, 7, 56, 57, 58, 59, 60, 61, 62, 63};
	for (int i = 0; i < 16; i++) {
		/* DAC 56 was set to (255, 128, 0): the top six bits of each, widened. */
		uint32_t want = regs[i] == 56 ? 0xff8200 : ega64(regs[i]);
		ck_assert_msg(r.pic.pixels[240 * r.pic.stride + 40 * i + 20] == want,
		              "colour %d shows %06x, expected %06x", i,
		              r.pic.pixels[240 * r.pic.stride + 40 * i + 20], want);
	}
	run_done(&r);
}
END_TEST

/* Drivers, modes, the settings read back, graphdefaults, setgraphmode and the aspect ratio, in C++. */
START_TEST(test_modes_and_settings)
{
	Run r;
	run("modes", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	/* BOLD_FONT is Times bold: "ab" at setusercharsize's 5/2 across. */
	char want_out[200];
	snprintf(want_out, sizeof want_out,
	         "9 2 EGAVGA|640 x 480 VGA|2 0 4 -1 -1 -4 -10 2 3 3 7 1 5 1 3 0 %d 15 639 0 10000 "
	         "10000\n1\n",
	         jhf_width("timesrb", "ab", 5, 2));
	ck_assert_str_eq(r.out, want_out);
	ck_assert(r.have_pic);
	/*
	 * setgraphmode cleared the screen and made it VGAMED's 640x350: the
	 * circle of radius 20, and an aspect-ratio 1:2 ellipse; restorecrtmode
	 * showed it as the program left it.
	 */
	ck_assert_int_eq(r.pic.width, 640);
	ck_assert_int_eq(r.pic.height, 350);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 350));
	circle_draw(&want, 100, 100, 20, ega[15]);
	Rect ell = {279, 219, 362, 262};
	for (int y = 0; y < 350; y++)
		for (int x = 0; x < 640; x++)
			if (!rect_contains(ell, x, y))
				ck_assert_uint_eq(r.pic.pixels[(size_t)y * (size_t)r.pic.stride + (size_t)x],
				                  want.pixels[(size_t)y * (size_t)want.stride + (size_t)x]);
	ck_assert_uint_eq(r.pic.pixels[220 * r.pic.stride + 320], ega[15]); /* y radius 40 / 2 */
	ck_assert_uint_eq(r.pic.pixels[240 * r.pic.stride + 360], ega[15]);
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* setlinestyle: pixel x of a line from x = 0 is lit when bit 15 - (x mod 16) of the style's mask is. */
START_TEST(test_line_styles)
{
	Run r;
	run("styles", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert(r.have_pic);
	static const unsigned masks[5] = {0xffff, 0xcccc, 0xfc78, 0xf8f8, 0x8421};
	for (int s = 0; s < 5; s++)
		for (int x = 0; x < 100; x++) {
			bool lit = (masks[s] >> (15 - x % 16)) & 1;
			ck_assert_msg(r.pic.pixels[(size_t)(10 + 10 * s) * (size_t)r.pic.stride + (size_t)x] ==
			                  (lit ? ega[15] : 0),
			              "style %d, pixel %d", s, x);
		}
	run_done(&r);
}
END_TEST

/* The Hershey file of each font name, as the man page maps them (NULL: the bitmap font). */
static const char *const jhf_of[11] = {NULL,      "rowmant", "rowmans", "futural",
                                       "gothiceng", "scripts", "rowmans", "scriptc",
                                       "rowmand", "futuram", "timesrb"};

/* The font's highest and lowest points over all its glyphs, and a printable glyph reaching each. */
static void jhf_extremes(const char *name, int *top, int *bottom, char *top_ch, char *bottom_ch)
{
	*top = 1000;
	*bottom = -1000;
	for (int ch = 32; ch < 128; ch++) {
		JhfGlyph g = jhf_glyph(name, ch);
		bool printable = ch > 32 && ch < 127;
		if (g.top < *top || (printable && g.top == *top && !*top_ch)) {
			*top = g.top;
			*top_ch = printable ? (char)ch : 0;
		}
		if (g.bottom > *bottom || (printable && g.bottom == *bottom && !*bottom_ch)) {
			*bottom = g.bottom;
			*bottom_ch = printable ? (char)ch : 0;
		}
	}
}

typedef struct {
	int font, dir, size, mx, dx, my, dy, hj, vj, x, y, piecewise;
	const char *text;
} TextRun;

/*
 * Runs tests/bgi/fonts with t; *w and *h are its textwidth and textheight,
 * *cp_x (unless NULL) getx after drawing, and graphresult its result.
 */
static int run_text_cp(const TextRun *t, const char *fonts, Run *r, int *w, int *h, int *cp_x)
{
	char in[256];
	snprintf(in, sizeof in, "%d %d %d %d %d %d %d %d %d %d %d %d %s\n", t->font, t->dir, t->size,
	         t->mx, t->dx, t->my, t->dy, t->hj, t->vj, t->x, t->y, t->piecewise, t->text);
	run("fonts", &(RunOpts){.input = in, .fonts = fonts}, r);
	ck_assert(r->have_pic);
	int result, x;
	ck_assert_msg(sscanf(r->out, "%d %d %d %d", &result, w, h, &x) == 4, "output '%s'", r->out);
	if (cp_x)
		*cp_x = x;
	return result;
}

static int run_text(const TextRun *t, const char *fonts, Run *r, int *w, int *h)
{
	return run_text_cp(t, fonts, r, w, h, NULL);
}

/* The ink's bounding box (half-open), every ink pixel LIGHTGREEN; the number of ink pixels. */
static int ink_box(const Canvas *c, Rect *box)
{
	*box = (Rect){INT_MAX, INT_MAX, INT_MIN, INT_MIN};
	int n = 0;
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			uint32_t p = c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
			if (!p)
				continue;
			ck_assert_uint_eq(p, ega[10]);
			n++;
			box->x0 = x < box->x0 ? x : box->x0;
			box->y0 = y < box->y0 ? y : box->y0;
			box->x1 = x + 1 > box->x1 ? x + 1 : box->x1;
			box->y1 = y + 1 > box->y1 ? y + 1 : box->y1;
		}
	return n;
}

/*
 * Every stroked font, at Borland's sizes and the user's: textwidth is the
 * sum of the glyphs' advances read from the font file, each rounded at the
 * size's factor, textheight the font's whole height at it plus one; a
 * string holding the font's highest and lowest glyphs fills that height
 * from y, and its ink spans, across, the glyphs' own points placed at
 * their rounded advances from x.  Drawn a character at a time by outtext,
 * the picture is the same and the CP ends textwidth from x: the width
 * drawn is textwidth's.
 */
START_TEST(test_stroked_fonts_measure_their_ink)
{
	static const int factor[11][2] = {{0, 0}, {3, 5}, {2, 3}, {3, 4}, {1, 1}, {4, 3},
	                                  {5, 3}, {2, 1}, {5, 2}, {3, 1}, {4, 1}};
	/* Font, charsize, and for USER_CHAR_SIZE setusercharsize's ratios (1 otherwise). */
	static const int cases[][6] = {
		{TRIPLEX_FONT, 4, 1, 1, 1, 1},      {SMALL_FONT, 4, 1, 1, 1, 1},
		{SANS_SERIF_FONT, 4, 1, 1, 1, 1},   {GOTHIC_FONT, 4, 1, 1, 1, 1},
		{SCRIPT_FONT, 4, 1, 1, 1, 1},       {SIMPLEX_FONT, 4, 1, 1, 1, 1},
		{TRIPLEX_SCR_FONT, 4, 1, 1, 1, 1},  {COMPLEX_FONT, 4, 1, 1, 1, 1},
		{EUROPEAN_FONT, 4, 1, 1, 1, 1},     {BOLD_FONT, 4, 1, 1, 1, 1},
		{TRIPLEX_FONT, 1, 1, 1, 1, 1},      {GOTHIC_FONT, 10, 1, 1, 1, 1},
		{SMALL_FONT, 7, 1, 1, 1, 1},        {SCRIPT_FONT, 8, 1, 1, 1, 1},
		{SANS_SERIF_FONT, USER_CHAR_SIZE, 3, 2, 1, 2},
		{BOLD_FONT, USER_CHAR_SIZE, 2, 3, 7, 4},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const int *c = cases[i];
		const char *name = jhf_of[c[0]];
		int top, bottom;
		char tc = 0, bc = 0;
		jhf_extremes(name, &top, &bottom, &tc, &bc);
		ck_assert(tc && bc);
		char text[8] = {'H', tc, bc, 'g', 0};
		int xn = c[2], xd = c[3], yn = c[4], yd = c[5];
		if (c[1] != USER_CHAR_SIZE) {
			xn = yn = factor[c[1]][0];
			xd = yd = factor[c[1]][1];
		}
		if (c[0] == SMALL_FONT) {
			xd *= 3;
			yd *= 3;
		}
		Run r;
		int w, h;
		TextRun t = {c[0], HORIZ_DIR, c[1], c[2], c[3], c[4], c[5], LEFT_TEXT, TOP_TEXT, 20, 40, 0,
		             text};
		ck_assert_int_eq(run_text(&t, NULL, &r, &w, &h), grOk);
		ck_assert_int_eq(w, jhf_width(name, text, xn, xd));
		ck_assert_int_eq(h, rounded(bottom - top, yn, yd) + 1);
		Rect ink;
		ck_assert_int_gt(ink_box(&r.pic, &ink), 0);
		/* Across, the glyphs' own extents (scripts join past their edges). */
		int x0, x1;
		jhf_ink_columns(name, text, xn, xd, &x0, &x1);
		ck_assert_msg(ink.x0 == 20 + x0 && ink.x1 == 20 + x1, "font %d: ink x %d..%d, glyphs %d..%d",
		              c[0], ink.x0, ink.x1, 20 + x0, 20 + x1);
		ck_assert_msg(ink.y0 == 40 && ink.y1 == 40 + h, "font %d: ink y %d..%d, box 40..%d", c[0],
		              ink.y0, ink.y1, 40 + h);
		/* Drawn a character at a time with outtext: the same picture, and the CP moved by textwidth. */
		Run each;
		int cp_x;
		t.piecewise = 1;
		ck_assert_int_eq(run_text_cp(&t, NULL, &each, &w, &h, &cp_x), grOk);
		ck_assert_msg(same(&each.pic, &r.pic, true), "font %d a character at a time", c[0]);
		ck_assert_int_eq(cp_x, 20 + w);
		run_done(&each);
		run_done(&r);
	}
}
END_TEST

/* Whether two runs' pictures are the same. */
static void assert_same_runs(const Run *a, const Run *b, const char *what)
{
	ck_assert_msg(same(&a->pic, &b->pic, true), "%s", what);
}

/*
 * settextjustify moves the box by its whole or half size, outtext a
 * character at a time continues the text exactly (textwidth is the
 * advance), and VERT_DIR is the horizontal text turned a quarter turn
 * anticlockwise, read from the bottom up: the bitmap font and two stroked.
 */
START_TEST(test_text_justified_continued_and_turned)
{
	static const int fonts[] = {DEFAULT_FONT, TRIPLEX_FONT, SCRIPT_FONT};
	for (size_t i = 0; i < sizeof fonts / sizeof fonts[0]; i++) {
		TextRun t = {fonts[i], HORIZ_DIR, 2, 1, 1, 1, 1, LEFT_TEXT, TOP_TEXT, 100, 120, 0, "Lab#7"};
		Run base, other;
		int w, h, w2, h2;
		ck_assert_int_eq(run_text(&t, NULL, &base, &w, &h), grOk);
		Rect ink;
		int count = ink_box(&base.pic, &ink);
		ck_assert_int_gt(count, 0);

		TextRun right = t;
		right.hj = RIGHT_TEXT, right.vj = BOTTOM_TEXT, right.x = 100 + w, right.y = 120 + h;
		run_text(&right, NULL, &other, &w2, &h2);
		assert_same_runs(&base, &other, "right and bottom");
		run_done(&other);

		TextRun centre = t;
		centre.hj = CENTER_TEXT, centre.vj = CENTER_TEXT;
		centre.x = 100 + w / 2, centre.y = 120 + h / 2;
		run_text(&centre, NULL, &other, &w2, &h2);
		assert_same_runs(&base, &other, "centred");
		run_done(&other);

		TextRun piecewise = t;
		piecewise.piecewise = 1;
		run_text(&piecewise, NULL, &other, &w2, &h2);
		assert_same_runs(&base, &other, "a character at a time");
		run_done(&other);

		/* Turned: the box is h wide and w high at (100, 120); (u, v) goes to (v, w - 1 - u). */
		TextRun vert = t;
		vert.dir = VERT_DIR;
		run_text(&vert, NULL, &other, &w2, &h2);
		ck_assert_int_eq(w2, w);
		ck_assert_int_eq(h2, h);
		Rect vink;
		ck_assert_int_eq(ink_box(&other.pic, &vink), count);
		for (int v = 0; v < h; v++)
			for (int u = 0; u < w; u++)
				ck_assert_msg(base.pic.pixels[(size_t)(120 + v) * (size_t)base.pic.stride +
				                              (size_t)(100 + u)] ==
				                  other.pic.pixels[(size_t)(120 + w - 1 - u) *
				                                       (size_t)other.pic.stride +
				                                   (size_t)(100 + v)],
				              "font %d, text pixel (%d,%d) turned", fonts[i], u, v);
		run_done(&other);
		run_done(&base);
	}
}
END_TEST

/*
 * UTF-8 text, and a Latin-1 source's bytes: in the bitmap font each code
 * point is a cell (textwidth("\xc3\xa9t\xce\xb1") is three cells) lit as
 * font_glyph_ink says (its non-ASCII glyphs are checked against the X
 * server's fonts by test_xglyphs), and "\xe9t" in Latin-1 is the same
 * picture as its UTF-8; in a stroked font Greek letters are Hershey's Greek
 * (greekc beside Roman triplex, its 'a', 'b', 'x' alpha, beta, omega), read
 * from the font file here, and a Latin-1 letter is '?'.
 */
START_TEST(test_text_utf8_and_latin1)
{
	TextRun t = {DEFAULT_FONT, HORIZ_DIR, 2, 1, 1, 1, 1, LEFT_TEXT, TOP_TEXT, 30, 50, 0,
	             "\xc3\xa9t\xce\xb1"};
	static const uint32_t cps[] = {0xe9, 't', 0x3b1};
	Run utf8;
	int w, h;
	ck_assert_int_eq(run_text(&t, NULL, &utf8, &w, &h), grOk);
	ck_assert_int_eq(w, 3 * 6 * 2);
	ck_assert_int_eq(h, 11 * 2);
	for (int y = 0; y < utf8.pic.height; y++)
		for (int x = 0; x < utf8.pic.width; x++) {
			int u = (x - 30) / 2, v = (y - 50) / 2, cell = u / 6;
			bool ink = x >= 30 && y >= 50 && cell < 3 && font_glyph_ink(cps[cell], u % 6, v);
			ck_assert_msg(utf8.pic.pixels[(size_t)y * (size_t)utf8.pic.stride + (size_t)x] ==
			                  (ink ? ega[10] : 0u),
			              "pixel (%d, %d)", x, y);
		}
	TextRun l1 = t, u8 = t;
	l1.text = "\xe9t";
	u8.text = "\xc3\xa9t";
	Run a, b;
	run_text(&l1, NULL, &a, &w, &h);
	ck_assert_int_eq(w, 2 * 6 * 2);
	run_text(&u8, NULL, &b, &w, &h);
	assert_same_runs(&a, &b, "Latin-1 and UTF-8");
	run_done(&a);
	run_done(&b);
	run_done(&utf8);

	TextRun greek = {TRIPLEX_FONT, HORIZ_DIR, 4, 1, 1, 1, 1, LEFT_TEXT, TOP_TEXT, 20, 40, 0,
	                 "\xce\xb1\xce\xb2\xcf\x89"};
	run_text(&greek, NULL, &a, &w, &h);
	ck_assert_int_eq(w, jhf_width("greekc", "abx", 1, 1));
	Rect ink;
	ck_assert_int_gt(ink_box(&a.pic, &ink), 0);
	int x0, x1;
	jhf_ink_columns("greekc", "abx", 1, 1, &x0, &x1);
	ck_assert_msg(ink.x0 == 20 + x0 && ink.x1 == 20 + x1, "Greek ink x %d..%d, glyphs %d..%d",
	              ink.x0, ink.x1, 20 + x0, 20 + x1);
	run_done(&a);
	TextRun accent = greek;
	accent.text = "\xe9";
	run_text(&accent, NULL, &a, &w, &h);
	ck_assert_int_eq(w, jhf_width("rowmant", "?", 1, 1));
	run_done(&a);
}
END_TEST

/*
 * A stroked font that cannot be read: graphresult is grFontNotFound, the
 * bitmap font draws at the size asked (6x11 a unit), and stderr names the
 * file, with the line and what was expected when it is malformed.
 */
START_TEST(test_missing_and_malformed_fonts)
{
	TextRun t = {TRIPLEX_FONT, HORIZ_DIR, 4, 1, 1, 1, 1, LEFT_TEXT, TOP_TEXT, 10, 10, 0, "Abc"};
	Run r;
	int w, h;
	ck_assert_int_eq(run_text(&t, "/nonexistent-fonts", &r, &w, &h), grFontNotFound);
	ck_assert_int_eq(w, 3 * 6 * 4);
	ck_assert_int_eq(h, 11 * 4);
	ck_assert_msg(strstr(r.err, "/nonexistent-fonts/rowmant.jhf") != NULL, "stderr: %s", r.err);
	run_done(&r);

	/* Two good records, then a count that is no number. */
	char dir[256], path[300], src[512], line[4096];
	snprintf(dir, sizeof dir, "%s/jhf-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	ck_assert_ptr_nonnull(mkdtemp(dir));
	snprintf(path, sizeof path, "%s/rowmant.jhf", dir);
	snprintf(src, sizeof src, "%s/rowmant.jhf", HERSHEY_FONTS_DIR);
	FILE *in = fopen(src, "r"), *out = fopen(path, "w");
	ck_assert(in && out);
	for (int i = 0; i < 2; i++) {
		ck_assert_ptr_nonnull(fgets(line, sizeof line, in));
		fputs(line, out);
	}
	fputs("  502 x9I[RFJ[ RRFZ[ RMTWT\n", out);
	fclose(in);
	ck_assert_int_eq(fclose(out), 0);
	ck_assert_int_eq(run_text(&t, dir, &r, &w, &h), grFontNotFound);
	char want[400];
	snprintf(want, sizeof want, "%s, line 3: expected a count of coordinate pairs in columns 6-8",
	         path);
	ck_assert_msg(strstr(r.err, want) != NULL, "stderr: %s", r.err);
	run_done(&r);
	ck_assert_int_eq(unlink(path), 0);
	ck_assert_int_eq(rmdir(dir), 0);
}
END_TEST

/*
 * setactivepage and setvisualpage: the picture is the visual page (the
 * circle drawn the turn before the last), getpixel reads the active one
 * (the last circle), and a third page is grError.
 */
START_TEST(test_two_pages)
{
	Run r;
	run("pages", &(RunOpts){0}, &r);
	ck_assert_str_eq(r.out, "14 0 Graphics error\n");
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, 330, 200, 30, ega[14]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/* THICK_WIDTH by Borland's definition (test_thick_line); thick circles are radii r - 1, r, r + 1. */
START_TEST(test_thick_lines)
{
	Run r;
	run("thick", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	uint32_t white = ega[15];
	static const int lines[][4] = {{20, 20, 200, 60},   {60, 240, 20, 80},   {250, 20, 400, 20},
	                               {450, 150, 450, 30}, {300, 100, 350, 150}};
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++)
		test_thick_line(&want, lines[i][0], lines[i][1], lines[i][2], lines[i][3], 0xffffu, 0,
		                white);
	/* DASHED_LINE (0xF8F8 from bit 15, the core's bit order 0x1F1F), the phase going round. */
	static const int corners[5][2] = {{100, 300}, {263, 300}, {263, 417}, {100, 417}, {100, 300}};
	int64_t phase = 0;
	for (int i = 0; i < 4; i++) {
		const int *a = corners[i], *b = corners[i + 1];
		test_thick_line(&want, a[0], a[1], b[0], b[1], 0x1f1fu, phase, white);
		phase += abs(b[0] - a[0]) > abs(b[1] - a[1]) ? abs(b[0] - a[0]) : abs(b[1] - a[1]);
	}
	for (int rad = 59; rad <= 61; rad++)
		circle_draw(&want, 480, 350, rad, white);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * getfillpattern returns setfillpattern's mask, getdefaultpalette Borland's
 * EGA defaults (colour 6 is register 20, 15 is 63), headless there is no
 * mouse (no click, the pointer at -1), and clearviewport clears only the
 * viewport to colour 0 and moves the CP to its origin, from which moverel
 * goes on.
 */
START_TEST(test_leftover_calls)
{
	Run r;
	run("leftovers", &(RunOpts){0}, &r);
	ck_assert_int_eq(r.status, 0);
	ck_assert_str_eq(r.out, "8142241818244281 16 1 20 63 0 -1 -1 30 15\n");
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	canvas_clear(&want, ega[1]);
	canvas_fill_rect(&want, (Rect){100, 100, 200, 150}, 0);
	canvas_put(&want, 130, 115, ega[15]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

/*
 * conio's remaining calls on the terminal, by ECMA-48: textmode(C40) clears
 * (CSI 2J) a 40-column screen, clreol writes blanks to the window's edge
 * (40 - 7 + 1 from column 7) and puts the cursor back, highvideo is the
 * bright colour (SGR 97), lowvideo and normvideo light grey again,
 * insline and delline are CSI L and CSI M inside the window's scrolling
 * region, getche echoes its key, ungetch's key comes back first, and
 * gettextinfo reports the mode, the screen and the cursor.
 */
START_TEST(test_conio_text_screen)
{
	Run r;
	run("textscreen", &(RunOpts){.input = "q"}, &r);
	ck_assert_int_eq(r.status, 0);
	char want[400];
	snprintf(want, sizeof want,
	         "\033[0;37;40m\033[2J\033[1;1H\033[2;3HName%34s\033[2;7H"
	         "\033[0;97;40mA\033[0;37;40mb\033[4;1H"
	         "\033[1;25r\033[4;1H\033[L\033[r\033[4;1H"
	         "\033[1;25r\033[4;1H\033[M\033[r\033[4;1H"
	         "q|qz 40 25 2 4 1|\n",
	         "");
	ck_assert_str_eq(r.out, want);
	run_done(&r);
}
END_TEST

/*
 * A loop that clears the screen after its delay and before its kbhit
 * shows a blank frame at every poll: the picture is still the last drawn
 * one, the circle at the x of the last turn.
 */
START_TEST(test_blank_poll_keeps_the_last_frame)
{
	Run r;
	run("walker", &(RunOpts){.seconds = "1"}, &r);
	int frames, x;
	ck_assert_int_eq(sscanf(r.out, "%d %d", &frames, &x), 2);
	ck_assert_int_eq(frames, turns_before_key(1, 20, 1000));
	ck_assert_int_eq(x, 20 + 2 * (frames - 1));
	ck_assert(r.have_pic);
	Canvas want;
	ck_assert(canvas_new(&want, 640, 480));
	circle_draw(&want, x, 300, 10, ega[15]);
	ck_assert(same(&r.pic, &want, true));
	canvas_free(&want);
	run_done(&r);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("bgi");
	TCase *clock = tcase_create("headless clock");
	tcase_add_test(clock, test_ball_runs_until_the_virtual_key);
	tcase_add_test(clock, test_endless_program_is_stopped_at_the_bound);
	tcase_add_test(clock, test_sigterm_writes_the_last_frame);
	tcase_add_test(clock, test_frames_are_written);
	tcase_add_test(clock, test_last_frame_not_the_cleared_buffer);
	tcase_add_test(clock, test_blank_poll_keeps_the_last_frame);
	tcase_add_test(clock, test_dos_time);
	suite_add_tcase(s, clock);
	TCase *habits = tcase_create("lab program habits");
	tcase_add_test(habits, test_conio_menu);
	tcase_add_test(habits, test_line_from_scanf);
	tcase_add_test(habits, test_winbgim_cxx);
	tcase_add_test(habits, test_random_both_meanings);
	suite_add_tcase(s, habits);
	TCase *borland = tcase_create("borland calls");
	tcase_add_test(borland, test_fill_patterns);
	tcase_add_test(borland, test_pieslice_and_bar3d);
	tcase_add_test(borland, test_images_every_operation);
	tcase_add_test(borland, test_palette);
	tcase_add_test(borland, test_modes_and_settings);
	tcase_add_test(borland, test_line_styles);
	tcase_add_test(borland, test_thick_lines);
	tcase_add_test(borland, test_two_pages);
	tcase_add_test(borland, test_stroked_fonts_measure_their_ink);
	tcase_add_test(borland, test_text_justified_continued_and_turned);
	tcase_add_test(borland, test_text_utf8_and_latin1);
	tcase_add_test(borland, test_missing_and_malformed_fonts);
	tcase_add_test(borland, test_leftover_calls);
	tcase_add_test(borland, test_conio_text_screen);
	suite_add_tcase(s, borland);
	return s;
}
