/*
 * Bresenham whose loop stops one step early (the last pixel is never
 * plotted) and whose x step is dx / |dx|: a vertical line or a single
 * point divides by zero (SIGFPE).  Two faults: every case fails, but a
 * crash says nothing of the pixels, so the diagnosis is the last pixel's.
 */
#include <graphics.h>
#include <stdlib.h>

void draw_line(int x0, int y0, int x1, int y1)
{
	int dx = abs(x1 - x0), dy = abs(y1 - y0);
	int sx = (x1 - x0) / dx, sy = y1 >= y0 ? 1 : -1;
	int n = dx > dy ? dx : dy, x = x0, y = y0;
	int e = (dx > dy ? dx : -dy) / 2;
	for (int i = 0; i < n; i++) {
		putpixel(x, y, WHITE);
		int e2 = e;
		if (e2 > -dx) { e -= dy; x += sx; }
		if (e2 < dy) { e += dx; y += sy; }
	}
}
