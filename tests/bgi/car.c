/* A car driving across the screen: the body and the wheels redrawn 10 pixels on each frame. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void car(int x)
{
	setcolor(LIGHTRED);
	line(x, 300, x + 200, 300);
	line(x + 200, 300, x + 200, 260);
	line(x + 200, 260, x + 150, 260);
	line(x + 150, 260, x + 120, 220);
	line(x + 120, 220, x + 60, 220);
	line(x + 60, 220, x + 30, 260);
	line(x + 30, 260, x, 260);
	line(x, 260, x, 300);
	setcolor(WHITE);
	circle(x + 50, 310, 20);
	circle(x + 150, 310, 20);
	setfillstyle(SOLID_FILL, DARKGRAY);
	floodfill(x + 50, 310, WHITE);
	floodfill(x + 150, 310, WHITE);
}

void main()
{
	int gd = DETECT, gm, x;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (x = 0; x <= 400; x += 10) {
		cleardevice();
		setcolor(GREEN);
		line(0, 331, 639, 331);
		car(x);
		delay(50);
	}
	getch();
	closegraph();
}
