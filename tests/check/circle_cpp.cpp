// Bresenham's circle in C++: d = 3 - 2r, a point class and a reference.
#include <graphics.h>

struct Pt {
	int x, y;
};

static void plot8(const Pt &c, const Pt &p)
{
	const int sx[] = {1, -1, 1, -1}, sy[] = {1, 1, -1, -1};
	for (int i = 0; i < 4; i++) {
		putpixel(c.x + sx[i] * p.x, c.y + sy[i] * p.y, WHITE);
		putpixel(c.x + sx[i] * p.y, c.y + sy[i] * p.x, WHITE);
	}
}

void draw_circle(int xc, int yc, int r)
{
	Pt c = {xc, yc}, p = {0, r};
	int d = 3 - 2 * r;
	while (p.x <= p.y) {
		plot8(c, p);
		if (d < 0) {
			d += 4 * p.x + 6;
		} else {
			d += 4 * (p.x - p.y) + 10;
			p.y--;
		}
		p.x++;
	}
}
