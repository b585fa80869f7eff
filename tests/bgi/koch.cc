// The Koch snowflake in C++: each side's middle third replaced by two, recursively.
#include <graphics.h>
#include <cmath>

static void koch(double x1, double y1, double x2, double y2, int depth)
{
	if (depth == 0) {
		line((int)round(x1), (int)round(y1), (int)round(x2), (int)round(y2));
		return;
	}
	double dx = (x2 - x1) / 3, dy = (y2 - y1) / 3;
	double xa = x1 + dx, ya = y1 + dy, xb = x1 + 2 * dx, yb = y1 + 2 * dy;
	// The peak: (dx, dy) turned 60 degrees outwards (y grows downwards).
	double xc = xa + dx * cos(M_PI / 3) + dy * sin(M_PI / 3);
	double yc = ya - dx * sin(M_PI / 3) + dy * cos(M_PI / 3);
	koch(x1, y1, xa, ya, depth - 1);
	koch(xa, ya, xc, yc, depth - 1);
	koch(xc, yc, xb, yb, depth - 1);
	koch(xb, yb, x2, y2, depth - 1);
}

int main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	setcolor(LIGHTCYAN);
	koch(170, 330, 320, 70, 3);
	koch(320, 70, 470, 330, 3);
	koch(470, 330, 170, 330, 3);
	getch();
	closegraph();
	return 0;
}
