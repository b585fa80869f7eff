/* The Olympic rings: five circles in their colours, two rows. */
#include <graphics.h>
#include <conio.h>

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(BLUE);
	circle(200, 200, 50);
	setcolor(WHITE);
	circle(310, 200, 50);
	setcolor(RED);
	circle(420, 200, 50);
	setcolor(YELLOW);
	circle(255, 250, 50);
	setcolor(GREEN);
	circle(365, 250, 50);
	getch();
	closegraph();
}
