/* A ball bouncing off the four walls of a box, drawn with circle and floodfill, for 150 frames. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void main()
{
	int gd = DETECT, gm, x = 100, y = 100, dx = 6, dy = 4, r = 20, i;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (i = 0; i < 150; i++) {
		cleardevice();
		setcolor(WHITE);
		rectangle(20, 20, 620, 460);
		setcolor(YELLOW);
		circle(x, y, r);
		setfillstyle(SOLID_FILL, RED);
		floodfill(x, y, YELLOW);
		delay(20);
		x += dx;
		y += dy;
		if (x - r <= 20 || x + r >= 620)
			dx = -dx;
		if (y - r <= 20 || y + r >= 460)
			dy = -dy;
	}
	getch();
	closegraph();
}
