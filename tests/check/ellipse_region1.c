/* A Turbo C student's midpoint ellipse that stops after region 1. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void draw_ellipse(int xc, int yc, int rx, int ry)
{
	float p, x = 0, y = ry;
	p = ry * ry - rx * rx * ry + 0.25 * rx * rx;
	while (ry * ry * x < rx * rx * y) {
		putpixel(xc + x, yc + y, WHITE);
		putpixel(xc - x, yc + y, WHITE);
		putpixel(xc + x, yc - y, WHITE);
		putpixel(xc - x, yc - y, WHITE);
		x++;
		if (p < 0) {
			p += 2 * ry * ry * x + ry * ry;
		} else {
			y--;
			p += 2 * ry * ry * x - 2 * rx * rx * y + ry * ry;
		}
	}
	putpixel(xc + x, yc + y, WHITE);
	putpixel(xc - x, yc + y, WHITE);
	putpixel(xc + x, yc - y, WHITE);
	putpixel(xc - x, yc - y, WHITE);
}
