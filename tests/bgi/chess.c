/* A chessboard: eight rows of eight squares by bar, alternating colours, and its border. */
#include <graphics.h>
#include <conio.h>

void main()
{
	int gd = DETECT, gm, i, j, x, y;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (i = 0; i < 8; i++)
		for (j = 0; j < 8; j++) {
			x = 160 + j * 40;
			y = 80 + i * 40;
			setfillstyle(SOLID_FILL, (i + j) % 2 == 0 ? WHITE : BROWN);
			bar(x, y, x + 40, y + 40);
		}
	setcolor(YELLOW);
	rectangle(159, 79, 481, 401);
	getch();
	closegraph();
}
