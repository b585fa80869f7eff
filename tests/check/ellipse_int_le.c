/*
 * A Turbo C lab program: the midpoint ellipse in integer arithmetic (rx * rx
 * / 4 rounds down), region 1 tested with <= where the textbook has <.  Where
 * the slope is exactly -1, region 1 takes one more step: as right as region
 * 2's.  But with rx = 0 the test 0 <= 0 holds at once and region 1 walks x
 * off the vertical line.
 */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

int xc, yc;

void plot(int x, int y)
{
	putpixel(xc + x, yc + y, 15);
	putpixel(xc - x, yc + y, 15);
	putpixel(xc + x, yc - y, 15);
	putpixel(xc - x, yc - y, 15);
}

void draw_ellipse(int cx, int cy, int rx, int ry)
{
	long rx2 = (long)rx * rx, ry2 = (long)ry * ry;
	long x = 0, y = ry, p1, p2;
	xc = cx;
	yc = cy;
	p1 = ry2 - rx2 * ry + rx2 / 4;
	while (2 * ry2 * x <= 2 * rx2 * y) {
		plot(x, y);
		if (p1 < 0) {
			x++;
			p1 = p1 + 2 * ry2 * x + ry2;
		} else {
			x++;
			y--;
			p1 = p1 + 2 * ry2 * x - 2 * rx2 * y + ry2;
		}
	}
	p2 = ry2 * x * x + ry2 * x + ry2 / 4 + rx2 * (y - 1) * (y - 1) - rx2 * ry2;
	while (y >= 0) {
		plot(x, y);
		if (p2 > 0) {
			y--;
			p2 = p2 - 2 * rx2 * y + rx2;
		} else {
			x++;
			y--;
			p2 = p2 + 2 * ry2 * x - 2 * rx2 * y + rx2;
		}
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "");
	draw_ellipse(320, 240, 120, 60);
	getch();
	closegraph();
}
