/*
 * A graphics.h program for tests/test_xgraphics.c.  It draws one scene and
 * then, by its argument:
 *   keys    prints each getch code on a line until 'q', then the first left
 *           click ("click X Y"), then reads a number from stdin with scanf
 *           and exits with it (stdin belongs to the program, not the window);
 *   scanf   blocks in scanf (closing the window must still end it, status 0);
 *   getch   blocks in getch (likewise);
 *   nowait  never waits: closegraph, then exits with status 0;
 *   frames  draws FRAMES frames with putpixel, each in FRAME_PASSES passes
 *           over the whole window (so that the periodic presents of the
 *           window's thread read it while it changes), pass k in colour
 *           (x + 3y + k) mod 16; after each frame delay(0), then prints
 *           "frame N" and waits for a line on stdin; then draws one more
 *           frame the same way with no wait at all, prints "drawn" and
 *           blocks in fgets until stdin closes;
 *   mouse   polls ismouseclick(WM_LBUTTONDOWN) with delay(10) until a click
 *           is queued, prints "click 1 X Y" (ismouseclick, mousex, mousey),
 *           clears the queue with clearmouseclick and prints "cleared N X Y"
 *           (ismouseclick and getmouseclick after it), then polls until the
 *           pointer leaves X and prints "moved X Y"; then exits 0;
 *   pages   draws on page 1 (a green bar from (10, 10) to (309, 189) on
 *           black) while page 0, the scene, stays visual, delay(0), prints
 *           "hidden" and waits for a line on stdin; then setvisualpage(1),
 *           prints "shown" and blocks in fgets until stdin closes;
 *   late    makes the window's thread, in the first complete present once
 *           it has read the canvas, draw one more pixel (LATE_X, LATE_Y) in
 *           LIGHTMAGENTA: a store that raced the present's read.  Then
 *           delay(0) once more, prints "shown" and waits for stdin to close.
 *   asleep  blocks in fgets; the first time after that the window's thread
 *           is about to sleep until an event, another connection destroys
 *           the window and the thread goes on only once the DestroyNotify
 *           is waiting on its socket: an event that came between the drain
 *           of the queue and the sleep.  The program must end, status 0
 *           (5 if stdin closed first).
 *   palettes changes the mode (setgraphmode of its own mode, which clears the
 *           screen and restores the palette), the background, the palette
 *           and the DAC PALETTE_ROUNDS times with no wait, so that the
 *           window's periodic presents convert the canvas while they
 *           change; then, each time with no wait, prints a line and waits
 *           for one on stdin after each of: setgraphmode and the scene
 *           again ("mode"), setpalette(YELLOW, 36) ("palette"),
 *           setrgbpalette(36, 0x40, 0x80, 0xc0) ("dac") and
 *           setbkcolor(BLUE) ("background"); then blocks in fgets until
 *           stdin closes.  Under ThreadSanitizer the rounds are where the
 *           window thread's reads meet the program's writes.
 *   crtmode restorecrtmode, prints "text" and waits for a line on stdin;
 *           then setgraphmode(VGALO), the scene again, prints "graphics",
 *           waits for a line and exits 0 (an empty stdin goes straight
 *           through: the headless picture is VGALO's 640x200 scene).
 */

#include <graphics.h>
#include <poll.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <X11/Xlib.h>

#include "xwin.h"

static void scene(void)
{
	setcolor(YELLOW);
	line(0, 0, 319, 199);
	circle(160, 100, 60);
	setfillstyle(SOLID_FILL, LIGHTBLUE);
	floodfill(160, 60, YELLOW);
	setcolor(WHITE);
	rectangle(5, 5, 100, 40);
	outtextxy(12, 15, "graphics.h");
	setfillstyle(SOLID_FILL, RED);
	fillellipse(260, 160, 40, 20);
}

enum { FRAMES = 6, FRAME_PASSES = 300 };

static void frame(int f)
{
	for (int pass = 0; pass < FRAME_PASSES; pass++) {
		int k = f * FRAME_PASSES + pass;
		for (int y = 0; y <= getmaxy(); y++)
			for (int x = 0; x <= getmaxx(); x++)
				putpixel(x, y, (x + 3 * y + k) % 16);
	}
}

static void frames(void)
{
	char line[64];
	for (int f = 0; f < FRAMES; f++) {
		frame(f);
		delay(0);
		printf("frame %d\n", f);
		fflush(stdout);
		if (!fgets(line, sizeof line, stdin))
			return;
	}
	frame(FRAMES);
	printf("drawn\n");
	fflush(stdout);
	while (fgets(line, sizeof line, stdin))
		;
}

enum { LATE_X = 300, LATE_Y = 190 };

static void draw_late_pixel(bool complete)
{
	static bool drawn;
	if (complete && !drawn) {
		drawn = true;
		putpixel(LATE_X, LATE_Y, LIGHTMAGENTA);
	}
}

static void mouse(void)
{
	while (!ismouseclick(WM_LBUTTONDOWN))
		delay(10);
	int x = mousex(), y = mousey();
	printf("click %d %d %d\n", ismouseclick(WM_LBUTTONDOWN), x, y);
	clearmouseclick(WM_LBUTTONDOWN);
	int cx, cy;
	int still = ismouseclick(WM_LBUTTONDOWN);
	getmouseclick(WM_LBUTTONDOWN, &cx, &cy);
	printf("cleared %d %d %d\n", still, cx, cy);
	fflush(stdout);
	while (mousex() == x)
		delay(10);
	printf("moved %d %d\n", mousex(), mousey());
	fflush(stdout);
}

enum { PALETTE_ROUNDS = 4000 };

/* Prints what and waits for a line on stdin; false when stdin closed. */
static bool told(const char *what)
{
	char line[64];
	printf("%s\n", what);
	fflush(stdout);
	return fgets(line, sizeof line, stdin) != NULL;
}

static void palettes(void)
{
	for (int i = 0; i < PALETTE_ROUNDS; i++) {
		if (i % 200 == 0)
			setgraphmode(getgraphmode());
		setbkcolor(i % 16);
		setpalette(1 + i % 15, i % 64);
		setrgbpalette(i % 64, i % 256, 255 - i % 256, i % 128);
	}
	setgraphmode(getgraphmode());
	scene();
	if (!told("mode"))
		return;
	setpalette(YELLOW, 36);
	if (!told("palette"))
		return;
	setrgbpalette(36, 0x40, 0x80, 0xc0);
	if (!told("dac"))
		return;
	setbkcolor(BLUE);
	char line[64];
	printf("background\n");
	fflush(stdout);
	while (fgets(line, sizeof line, stdin))
		;
}

static void pages(void)
{
	char line[64];
	setactivepage(1);
	cleardevice();
	setfillstyle(SOLID_FILL, GREEN);
	bar(10, 10, 309, 189);
	delay(0);
	printf("hidden\n");
	fflush(stdout);
	if (!fgets(line, sizeof line, stdin))
		return;
	setvisualpage(1);
	printf("shown\n");
	fflush(stdout);
	while (fgets(line, sizeof line, stdin))
		;
}

static void late(void)
{
	xwin_after_read_hook = draw_late_pixel;
	delay(0);
	delay(0);
	printf("shown\n");
	fflush(stdout);
	char line[64];
	while (fgets(line, sizeof line, stdin))
		;
}

static atomic_bool asleep_armed;

static void destroy_before_sleep(Display *dpy, Window win, int timeout)
{
	static bool done;
	if (done || timeout >= 0 || !atomic_load(&asleep_armed))
		return;
	done = true;
	Display *other = XOpenDisplay(DisplayString(dpy));
	if (!other)
		return;
	XDestroyWindow(other, win);
	XSync(other, False);
	XCloseDisplay(other);
	struct pollfd fd = {ConnectionNumber(dpy), POLLIN, 0};
	poll(&fd, 1, 5000);
}

int main(int argc, char **argv)
{
	const char *mode = argc > 1 ? argv[1] : "nowait";
	initwindow(320, 200, "graphics test", 0, 0);
	if (graphresult() != grOk)
		return 2;
	scene();
	/* The modes below are written alike on purpose: each its own drawing, then closegraph. */
	if (strcmp(mode, "keys") == 0) {
		int c;
		while ((c = getch()) != 'q') {
			printf("%d\n", c);
			fflush(stdout);
		}
		int x, y;
		getmouseclick(WM_LBUTTONDOWN, &x, &y);
		printf("click %d %d\n", x, y);
		fflush(stdout);
		int status = 1;
		if (scanf("%d", &status) != 1)
			status = 1;
		closegraph();
		return status;
	}
	if (strcmp(mode, "scanf") == 0) {
		int n;
		int got = scanf("%d", &n);
		closegraph();
		return got == 1 ? 3 : 4;
	}
	if (strcmp(mode, "frames") == 0) {
		frames();
		closegraph();
		return 0;
	}
	if (strcmp(mode, "mouse") == 0 || strcmp(mode, "pages") == 0) {
		(strcmp(mode, "mouse") == 0 ? mouse : pages)();
		closegraph();
		return 0;
	}
	if (strcmp(mode, "palettes") == 0) {
		palettes();
		closegraph();
		return 0;
	}
	if (strcmp(mode, "crtmode") == 0) {
		restorecrtmode();
		told("text");
		setgraphmode(VGALO);
		scene();
		told("graphics");
		closegraph();
		return 0;
	}
	if (strcmp(mode, "late") == 0) {
		late();
		closegraph();
		return 0;
	}
	if (strcmp(mode, "asleep") == 0) {
		/* Armed, then a drawing call wakes the thread: it sleeps again armed. */
		xwin_before_sleep_hook = destroy_before_sleep;
		atomic_store(&asleep_armed, true);
		putpixel(0, 0, getpixel(0, 0));
		char line[64];
		while (fgets(line, sizeof line, stdin))
			;
		return 5;
	}
	if (strcmp(mode, "getch") == 0) {
		for (;;)
			getch();
	}
	closegraph();
	return 0;
}
