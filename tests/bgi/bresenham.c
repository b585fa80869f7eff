/* Bresenham's line as a lab writes it: any slope, the endpoints read with scanf and swapped when reversed. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

void bresenham(int x1, int y1, int x2, int y2, int color)
{
	int dx, dy, p, x, y, t, step;
	if (abs(x2 - x1) >= abs(y2 - y1)) {
		if (x1 > x2) {
			t = x1; x1 = x2; x2 = t;
			t = y1; y1 = y2; y2 = t;
		}
		dx = x2 - x1;
		dy = abs(y2 - y1);
		step = y2 > y1 ? 1 : -1;
		p = 2 * dy - dx;
		for (x = x1, y = y1; x <= x2; x++) {
			putpixel(x, y, color);
			if (p >= 0) {
				y += step;
				p += 2 * (dy - dx);
			} else {
				p += 2 * dy;
			}
		}
	} else {
		if (y1 > y2) {
			t = x1; x1 = x2; x2 = t;
			t = y1; y1 = y2; y2 = t;
		}
		dx = abs(x2 - x1);
		dy = y2 - y1;
		step = x2 > x1 ? 1 : -1;
		p = 2 * dx - dy;
		for (y = y1, x = x1; y <= y2; y++) {
			putpixel(x, y, color);
			if (p >= 0) {
				x += step;
				p += 2 * (dx - dy);
			} else {
				p += 2 * dx;
			}
		}
	}
}

void main()
{
	int gd = DETECT, gm, n, i, x1, y1, x2, y2;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("How many lines? ");
	scanf("%d", &n);
	for (i = 0; i < n; i++) {
		printf("Enter x1 y1 x2 y2: ");
		scanf("%d %d %d %d", &x1, &y1, &x2, &y2);
		bresenham(x1, y1, x2, y2, 1 + i % 15);
	}
	getch();
	closegraph();
}
