// Hearn and Baker's ellipseMidpoint in C++, int p and their ROUND macro:
// (int)(a + 0.5) rounds -2.75 to -2, so its pixels are not the exact walk's.
#include <graphics.h>

#define ROUND(a) ((int)((a) + 0.5))

static void ellipsePlotPoints(int xCenter, int yCenter, int x, int y)
{
	putpixel(xCenter + x, yCenter + y, WHITE);
	putpixel(xCenter - x, yCenter + y, WHITE);
	putpixel(xCenter + x, yCenter - y, WHITE);
	putpixel(xCenter - x, yCenter - y, WHITE);
}

void draw_ellipse(int xCenter, int yCenter, int Rx, int Ry)
{
	int Rx2 = Rx * Rx;
	int Ry2 = Ry * Ry;
	int twoRx2 = 2 * Rx2;
	int twoRy2 = 2 * Ry2;
	int p;
	int x = 0;
	int y = Ry;
	int px = 0;
	int py = twoRx2 * y;

	ellipsePlotPoints(xCenter, yCenter, x, y);
	/* Region 1 */
	p = ROUND(Ry2 - (Rx2 * Ry) + (0.25 * Rx2));
	while (px < py) {
		x++;
		px += twoRy2;
		if (p < 0)
			p += Ry2 + px;
		else {
			y--;
			py -= twoRx2;
			p += Ry2 + px - py;
		}
		ellipsePlotPoints(xCenter, yCenter, x, y);
	}
	/* Region 2 */
	p = ROUND(Ry2 * (x + 0.5) * (x + 0.5) + Rx2 * (y - 1) * (y - 1) - Rx2 * Ry2);
	while (y > 0) {
		y--;
		py -= twoRx2;
		if (p > 0)
			p += Rx2 - py;
		else {
			x++;
			px += twoRy2;
			p += Rx2 - py + px;
		}
		ellipsePlotPoints(xCenter, yCenter, x, y);
	}
}
