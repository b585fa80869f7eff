/* The midpoint ellipse algorithm as Hearn and Baker give it, float decision parameters, the radii read with scanf. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

void plot4(int xc, int yc, int x, int y, int color)
{
	putpixel(xc + x, yc + y, color);
	putpixel(xc - x, yc + y, color);
	putpixel(xc + x, yc - y, color);
	putpixel(xc - x, yc - y, color);
}

void midptellipse(int xc, int yc, int rx, int ry, int color)
{
	float dx, dy, d1, d2, x = 0, y = ry;
	d1 = (ry * ry) - (rx * rx * ry) + (0.25 * rx * rx);
	dx = 2 * ry * ry * x;
	dy = 2 * rx * rx * y;
	while (dx < dy) {
		plot4(xc, yc, x, y, color);
		if (d1 < 0) {
			x++;
			dx = dx + (2 * ry * ry);
			d1 = d1 + dx + (ry * ry);
		} else {
			x++;
			y--;
			dx = dx + (2 * ry * ry);
			dy = dy - (2 * rx * rx);
			d1 = d1 + dx - dy + (ry * ry);
		}
	}
	d2 = ((ry * ry) * ((x + 0.5) * (x + 0.5))) + ((rx * rx) * ((y - 1) * (y - 1))) - (rx * rx * ry * ry);
	while (y >= 0) {
		plot4(xc, yc, x, y, color);
		if (d2 > 0) {
			y--;
			dy = dy - (2 * rx * rx);
			d2 = d2 + (rx * rx) - dy;
		} else {
			y--;
			x++;
			dx = dx + (2 * ry * ry);
			dy = dy - (2 * rx * rx);
			d2 = d2 + dx - dy + (rx * rx);
		}
	}
}

void main()
{
	int gd = DETECT, gm, xc, yc, rx, ry, color = 1;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Enter the centre and the radii (xc yc rx ry): ");
	while (scanf("%d %d %d %d", &xc, &yc, &rx, &ry) == 4) {
		midptellipse(xc, yc, rx, ry, color);
		color++;
	}
	getch();
	closegraph();
}
