/* Boundary fill, 4-connected and recursive, reading the screen with getpixel: a rectangle and a circle. */
#include <graphics.h>
#include <conio.h>

void boundaryfill(int x, int y, int fill, int boundary)
{
	int current = getpixel(x, y);
	if (current != boundary && current != fill) {
		putpixel(x, y, fill);
		boundaryfill(x + 1, y, fill, boundary);
		boundaryfill(x - 1, y, fill, boundary);
		boundaryfill(x, y + 1, fill, boundary);
		boundaryfill(x, y - 1, fill, boundary);
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(WHITE);
	rectangle(100, 100, 160, 150);
	boundaryfill(130, 125, YELLOW, WHITE);
	setcolor(LIGHTRED);
	circle(400, 200, 30);
	boundaryfill(400, 200, LIGHTGREEN, LIGHTRED);
	getch();
	closegraph();
}
