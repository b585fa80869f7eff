/* A midpoint ellipse whose student took rx for the half-height: the radii swapped. */
#include <graphics.h>

static void plot4(int xc, int yc, int x, int y)
{
	putpixel(xc + x, yc + y, WHITE);
	putpixel(xc - x, yc + y, WHITE);
	putpixel(xc + x, yc - y, WHITE);
	putpixel(xc - x, yc - y, WHITE);
}

void draw_ellipse(int xc, int yc, int ry, int rx)
{
	long rx2 = (long)rx * rx, ry2 = (long)ry * ry;
	long x = 0, y = ry, px = 0, py = 2 * rx2 * y;
	double p = ry2 - rx2 * ry + 0.25 * rx2;
	plot4(xc, yc, x, y);
	while (px < py) {
		x++;
		px += 2 * ry2;
		if (p < 0) {
			p += ry2 + px;
		} else {
			y--;
			py -= 2 * rx2;
			p += ry2 + px - py;
		}
		plot4(xc, yc, x, y);
	}
	p = ry2 * (x + 0.5) * (x + 0.5) + rx2 * (y - 1) * (y - 1) - rx2 * ry2;
	while (y > 0) {
		y--;
		py -= 2 * rx2;
		if (p > 0) {
			p += rx2 - py;
		} else {
			x++;
			px += 2 * ry2;
			p += rx2 - py + px;
		}
		plot4(xc, yc, x, y);
	}
}
