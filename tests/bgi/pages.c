/* Double buffering as students write it: draw on the hidden page, then show it. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, page = 0, x;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (x = 50; x <= 350; x += 20) {
		setactivepage(page);
		setvisualpage(1 - page);
		cleardevice();
		setcolor(YELLOW);
		circle(x, 200, 30);
		page = 1 - page;
		delay(40);
	}
	/* The active page holds the last circle (x = 350), the visual one the one before. */
	printf("%d %d ", getpixel(380, 200), getpixel(360, 200));
	setvisualpage(5);
	printf("%s\n", grapherrormsg(graphresult()));
	getch();
	closegraph();
}
