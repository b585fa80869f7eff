/* Thick lines every way (reversed endpoints too), a thick dashed rectangle and a thick circle. */
#include <graphics.h>

int main(void)
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "");
	setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
	setcolor(WHITE);
	line(20, 20, 200, 60);   /* x-major */
	line(60, 240, 20, 80);   /* y-major, reversed */
	line(250, 20, 400, 20);  /* horizontal */
	line(450, 150, 450, 30); /* vertical, reversed */
	line(300, 100, 350, 150); /* the diagonal: x-major */
	setlinestyle(DASHED_LINE, 0, THICK_WIDTH);
	rectangle(100, 300, 263, 417);
	setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
	circle(480, 350, 60);
	closegraph();
	return 0;
}
