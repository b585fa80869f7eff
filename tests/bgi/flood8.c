/* Flood fill, 8-connected and recursive: the old colour replaced inside a rectangle split by a line. */
#include <graphics.h>
#include <conio.h>

void floodfill8(int x, int y, int newcolor, int oldcolor)
{
	if (getpixel(x, y) == oldcolor) {
		putpixel(x, y, newcolor);
		floodfill8(x + 1, y, newcolor, oldcolor);
		floodfill8(x - 1, y, newcolor, oldcolor);
		floodfill8(x, y + 1, newcolor, oldcolor);
		floodfill8(x, y - 1, newcolor, oldcolor);
		floodfill8(x + 1, y + 1, newcolor, oldcolor);
		floodfill8(x - 1, y - 1, newcolor, oldcolor);
		floodfill8(x + 1, y - 1, newcolor, oldcolor);
		floodfill8(x - 1, y + 1, newcolor, oldcolor);
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(WHITE);
	rectangle(200, 200, 270, 250);
	line(200, 200, 270, 250);
	floodfill8(260, 210, BLUE, BLACK);
	getch();
	closegraph();
}
