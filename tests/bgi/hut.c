/* A hut: lines and rectangles, each part filled with floodfill in its colour. */
#include <graphics.h>
#include <conio.h>

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(WHITE);
	rectangle(150, 180, 250, 300);
	rectangle(250, 180, 420, 300);
	rectangle(180, 250, 220, 300);
	rectangle(290, 210, 380, 250);
	line(200, 100, 150, 180);
	line(200, 100, 250, 180);
	line(200, 100, 370, 100);
	line(370, 100, 420, 180);
	setfillstyle(SOLID_FILL, BROWN);
	floodfill(152, 182, WHITE);
	floodfill(252, 182, WHITE);
	setfillstyle(SOLID_FILL, LIGHTBLUE);
	floodfill(182, 252, WHITE);
	floodfill(292, 212, WHITE);
	setfillstyle(SOLID_FILL, LIGHTRED);
	floodfill(200, 150, WHITE);
	setfillstyle(SOLID_FILL, RED);
	floodfill(300, 150, WHITE);
	getch();
	closegraph();
}
