/* A thick arc and a pie slice with a thick outline, in Turbo C's style. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm;
	struct arccoordstype a;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
	setcolor(YELLOW);
	arc(150, 150, 30, 250, 60);
	setcolor(WHITE);
	setfillstyle(SOLID_FILL, RED);
	pieslice(450, 200, 45, 160, 90);
	getarccoords(&a);
	printf("%d %d %d %d\n", a.xstart, a.ystart, a.xend, a.yend);
	getch();
	closegraph();
}
