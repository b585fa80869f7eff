/* A smiley in Turbo C: a filled yellow face, two filled eyes and a red smile. */
#include <graphics.h>
#include <conio.h>

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(YELLOW);
	setfillstyle(SOLID_FILL, YELLOW);
	fillellipse(320, 240, 120, 100);
	setcolor(BLUE);
	setfillstyle(SOLID_FILL, BLACK);
	fillellipse(275, 200, 15, 25);
	fillellipse(365, 200, 15, 25);
	setcolor(RED);
	arc(320, 250, 200, 340, 70);
	getch();
	closegraph();
}
