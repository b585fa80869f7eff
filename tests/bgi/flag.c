/* The Indian flag: three bands by bar, the Ashoka Chakra a circle with 24 spokes, and the staff. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

void main()
{
	int gd = DETECT, gm, i;
	float a;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setfillstyle(SOLID_FILL, BROWN);
	bar(90, 80, 100, 460);
	setfillstyle(SOLID_FILL, LIGHTRED);
	bar(100, 80, 400, 140);
	setfillstyle(SOLID_FILL, WHITE);
	bar(100, 140, 400, 200);
	setfillstyle(SOLID_FILL, GREEN);
	bar(100, 200, 400, 260);
	setcolor(BLUE);
	circle(250, 170, 28);
	for (i = 0; i < 24; i++) {
		a = i * 15 * 3.14159 / 180;
		line(250, 170, 250 + 28 * cos(a), 170 - 28 * sin(a));
	}
	getch();
	closegraph();
}
