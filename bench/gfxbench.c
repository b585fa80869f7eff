/*
 * gfxbench: a graphics.h program timing what students' programs do, one
 * round of each pattern, printed as "pattern ns-a-call" lines for cgbench's
 * graphics section (bench_graphics.c), which runs it again and again, in a
 * window and headless, beside the same program linked with an older
 * library, and takes medians.
 *
 * Times are the CPU time of the program's thread (CLOCK_THREAD_CPUTIME_ID),
 * not the wall clock: on a shared machine the wall clock counts the other
 * processes' turns too.  A frame is timed both ways, since it waits for the
 * window thread's present: "frame" is the whole process's CPU time (both
 * threads; the X server's share not counted), "frame-wall" the wall clock.
 *
 * Built like a student's program, against graphics.h alone.  The limit the
 * pixel calls are compared with is the plain loop a compiler makes of the
 * same work on an array of its own: one volatile 32-bit store (load) a
 * pixel, so that it is neither vectorised nor merged.  The last line is
 * the process's peak resident memory.
 *
 * The same source builds against SDL_bgi's graphics.h, the peer students
 * would otherwise use (`make bench GFXBENCH_PEER_CFLAGS=... GFXBENCH_PEER_LIBS=...`):
 * the two differences are under SDL_BGI_VERSION below.
 */

#include <graphics.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#ifdef SDL_BGI_VERSION
/*
 * SDL_bgi: its initwindow takes the size alone, and its fast mode (the
 * default of initwindow, made sure of by sdlbgifast) draws without showing
 * until refresh(), which its delay does not call; so a frame is shown by
 * an explicit refresh after delay(0), as cglab's delay(0) shows it.
 */
#define OPEN_WINDOW() (initwindow(W, H) < 0 ? -1 : (sdlbgifast(), 0))
#define SHOW_FRAME() refresh()
#else
#define OPEN_WINDOW() initwindow(W, H, "gfxbench", 0, 0)
#define SHOW_FRAME() ((void)0)
#endif

enum { W = 640, H = 480, PASSES = 20, LINES = 100000, CIRCLES = 20000, FLOODS = 50,
       CLEARS = 300, FRAMES = 300, FRAME_CIRCLES = 50 };

static double clock_ns(clockid_t clock)
{
	struct timespec ts;
	clock_gettime(clock, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double now_ns(void) { return clock_ns(CLOCK_MONOTONIC); }

/* xorshift32: the same random figures for every library. */
static uint32_t seed = 2463534242u;
static int rnd(int n)
{
	seed ^= seed << 13;
	seed ^= seed >> 17;
	seed ^= seed << 5;
	return (int)(seed % (uint32_t)n);
}

static volatile uint32_t plain[W * H];
static volatile unsigned sink;

static void store_loop(void)
{
	for (int k = 0; k < PASSES; k++)
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
				plain[y * W + x] = (uint32_t)(x + y + k) & 15u;
}

static void load_loop(void)
{
	unsigned sum = 0;
	for (int k = 0; k < PASSES; k++)
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
				sum += plain[y * W + x];
	sink = sum;
}

static void putpixels(void)
{
	for (int k = 0; k < PASSES; k++)
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
				putpixel(x, y, (x + y + k) & 15);
}

static void getpixels(void)
{
	unsigned sum = 0;
	for (int k = 0; k < PASSES; k++)
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
				sum += getpixel(x, y);
	sink = sum;
}

static void lines(void)
{
	seed = 2463534242u;
	for (int i = 0; i < LINES; i++) {
		setcolor(1 + i % 15);
		line(rnd(W), rnd(H), rnd(W), rnd(H));
	}
}

static void circles(void)
{
	seed = 88172645u;
	for (int i = 0; i < CIRCLES; i++) {
		setcolor(1 + i % 15);
		circle(rnd(W), rnd(H), 2 + rnd(100));
	}
}

/* Each fill covers the whole screen: the colour alternates, the border colour is never there. */
static void floods(void)
{
	cleardevice();
	for (int i = 0; i < FLOODS; i++) {
		setfillstyle(SOLID_FILL, i % 2 ? BLUE : GREEN);
		floodfill(W / 2, H / 2, WHITE);
	}
}

static void clears(void)
{
	for (int i = 0; i < CLEARS; i++)
		cleardevice();
}

/* An animation's frame: clear, 50 filled circles, show it (delay(0) presents in a window). */
static void frames(void)
{
	seed = 521288629u;
	for (int i = 0; i < FRAMES; i++) {
		cleardevice();
		for (int k = 0; k < FRAME_CIRCLES; k++) {
			setfillstyle(SOLID_FILL, 1 + k % 15);
			int r = 10 + rnd(30);
			fillellipse(rnd(W), rnd(H), r, r);
		}
		delay(0);
		SHOW_FRAME();
	}
}

static void timed(const char *name, void (*work)(void), double calls)
{
	work(); /* warm-up: caches, page faults, the branch predictors */
	double t0 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
	work();
	printf("%s %.4f\n", name, (clock_ns(CLOCK_THREAD_CPUTIME_ID) - t0) / calls);
	fflush(stdout);
}

/* A frame: the process's CPU time and the wall clock of the same round. */
static void timed_frames(void)
{
	frames();
	double c0 = clock_ns(CLOCK_PROCESS_CPUTIME_ID), t0 = now_ns();
	frames();
	double c1 = clock_ns(CLOCK_PROCESS_CPUTIME_ID), t1 = now_ns();
	printf("frame %.4f\nframe-wall %.4f\n", (c1 - c0) / FRAMES, (t1 - t0) / FRAMES);
	fflush(stdout);
}

int main(void)
{
	if (OPEN_WINDOW() != 0 || graphresult() != grOk) {
		fprintf(stderr, "gfxbench: no graphics device\n");
		return 1;
	}
	double pixels = (double)PASSES * W * H;
	timed("store-loop", store_loop, pixels);
	timed("putpixel", putpixels, pixels);
	timed("load-loop", load_loop, pixels);
	timed("getpixel", getpixels, pixels);
	timed("line", lines, LINES);
	timed("circle", circles, CIRCLES);
	timed("floodfill", floods, FLOODS);
	timed("cleardevice", clears, CLEARS);
	timed_frames();
	/* The CPU the whole process (the window's thread included) uses while the program waits. */
	double c0 = clock_ns(CLOCK_PROCESS_CPUTIME_ID), t0 = now_ns();
	delay(300);
	double wall = now_ns() - t0;
	if (wall >= 250e6) /* headless, delay may not sleep at all */
		printf("delay-cpu-percent %.4f\n",
		       100.0 * (clock_ns(CLOCK_PROCESS_CPUTIME_ID) - c0) / wall);
	struct rusage usage;
	if (getrusage(RUSAGE_SELF, &usage) == 0)
		printf("max-rss-kib %ld\n", usage.ru_maxrss);
	closegraph();
	return 0;
}
