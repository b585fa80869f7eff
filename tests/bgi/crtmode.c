/*
 * Leaving graphics for the text screen a while and coming back in another
 * mode: restorecrtmode, a delay, setgraphmode(VGALO).  With a key waiting
 * (CGLAB_GRAPHICS_KEYS) the green circle then moves right once: a second
 * frame of the new size.
 */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdio.h>

void main()
{
	int gd = VGA, gm = VGAHI;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(YELLOW);
	circle(320, 240, 100);
	delay(100);
	restorecrtmode();
	/* Drawn while the text screen shows: never seen. */
	setfillstyle(SOLID_FILL, LIGHTRED);
	bar(0, 0, 99, 99);
	delay(100);
	setgraphmode(VGALO);
	printf("%d %d\n", getmaxx(), getmaxy());
	setcolor(LIGHTGREEN);
	circle(320, 100, 50);
	delay(100);
	if (kbhit()) {
		getch();
		cleardevice();
		circle(400, 100, 50);
		delay(100);
	}
	closegraph();
}
