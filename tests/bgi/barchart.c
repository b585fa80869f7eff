/* A bar chart of marks as 3-D bars: axes, one bar3d a subject in its own colour. */
#include <graphics.h>
#include <conio.h>

void main()
{
	int gd = DETECT, gm, i;
	int marks[5] = {65, 80, 45, 90, 70};
	int colours[5] = {RED, GREEN, BLUE, MAGENTA, CYAN};
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(WHITE);
	line(50, 420, 600, 420);
	line(50, 420, 50, 50);
	for (i = 0; i < 5; i++) {
		setfillstyle(SOLID_FILL, colours[i]);
		bar3d(80 + i * 100, 420 - marks[i] * 4, 130 + i * 100, 420, 15, 1);
	}
	getch();
	closegraph();
}
