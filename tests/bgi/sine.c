/* The sine and cosine waves over 0..360 degrees with putpixel, and the axes. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

void main()
{
	int gd = DETECT, gm, x;
	float y;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(WHITE);
	line(0, 240, 639, 240);
	line(140, 0, 140, 479);
	for (x = 0; x <= 360; x++) {
		y = 100 * sin(x * 3.14159 / 180);
		putpixel(140 + x, 240 - y, YELLOW);
		y = 100 * cos(x * 3.14159 / 180);
		putpixel(140 + x, 240 - y, LIGHTCYAN);
	}
	getch();
	closegraph();
}
