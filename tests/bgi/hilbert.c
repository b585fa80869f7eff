/* The Hilbert curve of order 5 with moveto and lineto, by recursion on the quadrants' vectors. */
#include <graphics.h>
#include <conio.h>

void hilbert(double x0, double y0, double xi, double xj, double yi, double yj, int n)
{
	if (n <= 0) {
		lineto(x0 + (xi + yi) / 2, y0 + (xj + yj) / 2);
	} else {
		hilbert(x0, y0, yi / 2, yj / 2, xi / 2, xj / 2, n - 1);
		hilbert(x0 + xi / 2, y0 + xj / 2, xi / 2, xj / 2, yi / 2, yj / 2, n - 1);
		hilbert(x0 + xi / 2 + yi / 2, y0 + xj / 2 + yj / 2, xi / 2, xj / 2, yi / 2, yj / 2, n - 1);
		hilbert(x0 + xi / 2 + yi, y0 + xj / 2 + yj, -yi / 2, -yj / 2, -xi / 2, -xj / 2, n - 1);
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(LIGHTGREEN);
	moveto(128 + 6, 48 + 6);
	hilbert(128, 48, 384, 0, 0, 384, 5);
	getch();
	closegraph();
}
