/* Bresenham for the two octants around the +x axis only: no steep case, no leftward walk. */
#include <graphics.h>

void draw_line(int x0, int y0, int x1, int y1)
{
	int dx = x1 - x0, dy = y1 - y0, sy = 1, x, y, p;
	if (dy < 0) {
		dy = -dy;
		sy = -1;
	}
	p = 2 * dy - dx;
	y = y0;
	for (x = x0; x <= x1; x++) {
		putpixel(x, y, WHITE);
		if (p >= 0) {
			y += sy;
			p -= 2 * dx;
		}
		p += 2 * dy;
	}
}
