/* The midpoint circle of a student who thought radius 0 draws nothing. */
#include <graphics.h>

void draw_circle(int xc, int yc, int r)
{
	int x = 0, y = r, p = 1 - r;
	if (r == 0)
		return;
	while (x <= y) {
		putpixel(xc + x, yc + y, WHITE);
		putpixel(xc - x, yc + y, WHITE);
		putpixel(xc + x, yc - y, WHITE);
		putpixel(xc - x, yc - y, WHITE);
		putpixel(xc + y, yc + x, WHITE);
		putpixel(xc - y, yc + x, WHITE);
		putpixel(xc + y, yc - x, WHITE);
		putpixel(xc - y, yc - x, WHITE);
		if (p < 0) {
			p += 2 * x + 3;
		} else {
			p += 2 * (x - y) + 5;
			y--;
		}
		x++;
	}
}
