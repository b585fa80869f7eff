/* The Sierpinski triangle: each triangle's three corner triangles, recursively, to the depth read with scanf. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

void triangle(int x1, int y1, int x2, int y2, int x3, int y3)
{
	line(x1, y1, x2, y2);
	line(x2, y2, x3, y3);
	line(x3, y3, x1, y1);
}

void sierpinski(int x1, int y1, int x2, int y2, int x3, int y3, int depth)
{
	if (depth == 0) {
		triangle(x1, y1, x2, y2, x3, y3);
		return;
	}
	sierpinski(x1, y1, (x1 + x2) / 2, (y1 + y2) / 2, (x1 + x3) / 2, (y1 + y3) / 2, depth - 1);
	sierpinski((x1 + x2) / 2, (y1 + y2) / 2, x2, y2, (x2 + x3) / 2, (y2 + y3) / 2, depth - 1);
	sierpinski((x1 + x3) / 2, (y1 + y3) / 2, (x2 + x3) / 2, (y2 + y3) / 2, x3, y3, depth - 1);
}

void main()
{
	int gd = DETECT, gm, depth;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Depth: ");
	scanf("%d", &depth);
	setcolor(LIGHTMAGENTA);
	sierpinski(320, 20, 40, 460, 600, 460, depth);
	getch();
	closegraph();
}
