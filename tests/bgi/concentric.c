/* Concentric circles, one every 20 pixels in the next colour, a delay between them. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void main()
{
	int gd = DETECT, gm, r, c = 1;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (r = 10; r <= 230; r += 20) {
		setcolor(c);
		circle(getmaxx() / 2, getmaxy() / 2, r);
		c = c % 15 + 1;
		delay(200);
	}
	getch();
	closegraph();
}
