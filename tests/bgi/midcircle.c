/* The midpoint circle algorithm as the lab writes it: centre and radius read with scanf, eight points a step. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

void plot8(int xc, int yc, int x, int y, int color)
{
	putpixel(xc + x, yc + y, color);
	putpixel(xc - x, yc + y, color);
	putpixel(xc + x, yc - y, color);
	putpixel(xc - x, yc - y, color);
	putpixel(xc + y, yc + x, color);
	putpixel(xc - y, yc + x, color);
	putpixel(xc + y, yc - x, color);
	putpixel(xc - y, yc - x, color);
}

void midpoint_circle(int xc, int yc, int r, int color)
{
	int x = 0, y = r, p = 1 - r;
	while (x <= y) {
		plot8(xc, yc, x, y, color);
		x++;
		if (p < 0) {
			p = p + 2 * x + 1;
		} else {
			y--;
			p = p + 2 * (x - y) + 1;
		}
	}
}

void main()
{
	int gd = DETECT, gm, xc, yc, r, color = 1;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Enter the centre and the radius (0 0 -1 to stop): ");
	while (scanf("%d %d %d", &xc, &yc, &r) == 3 && r >= 0) {
		midpoint_circle(xc, yc, r, color);
		color = color % 15 + 1;
	}
	getch();
	closegraph();
}
