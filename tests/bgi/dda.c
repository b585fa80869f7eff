/* The DDA line as a first lab writes it: float increments, round(), endpoints read with scanf until -1. */
#include <stdio.h>
#include <conio.h>
#include <math.h>
#include <graphics.h>

void dda(int x1, int y1, int x2, int y2, int color)
{
	float x, y, xinc, yinc, dx, dy;
	int k, steps;
	dx = x2 - x1;
	dy = y2 - y1;
	if (fabs(dx) > fabs(dy))
		steps = fabs(dx);
	else
		steps = fabs(dy);
	xinc = dx / steps;
	yinc = dy / steps;
	x = x1;
	y = y1;
	for (k = 0; k <= steps; k++) {
		putpixel(round(x), round(y), color);
		x = x + xinc;
		y = y + yinc;
	}
}

void main()
{
	int gd = DETECT, gm, x1, y1, x2, y2, color = 1;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Enter x1 y1 x2 y2 (-1 to end): ");
	while (scanf("%d", &x1) == 1 && x1 >= 0) {
		scanf("%d %d %d", &y1, &x2, &y2);
		dda(x1, y1, x2, y2, color);
		color = color % 15 + 1;
		printf("Enter x1 y1 x2 y2 (-1 to end): ");
	}
	getch();
	closegraph();
}
