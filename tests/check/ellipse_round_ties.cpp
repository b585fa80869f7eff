// Hearn and Baker's ellipseMidpoint in C++ (int p, their ROUND), with the
// tests written p <= 0 in region 1 and p >= 0 in region 2: where the rounded
// p is 0 it takes the other pixel of the tie, which is as right.
#include <graphics.h>

#define ROUND(a) ((int)((a) + 0.5))

class Ellipse {
public:
	Ellipse(int xc, int yc, int rx, int ry) : xc(xc), yc(yc), rx(rx), ry(ry) {}
	void draw();

private:
	void plotPoints(int x, int y);
	int xc, yc, rx, ry;
};

void Ellipse::plotPoints(int x, int y)
{
	putpixel(xc + x, yc + y, WHITE);
	putpixel(xc - x, yc + y, WHITE);
	putpixel(xc + x, yc - y, WHITE);
	putpixel(xc - x, yc - y, WHITE);
}

void Ellipse::draw()
{
	int rx2 = rx * rx, ry2 = ry * ry;
	int x = 0, y = ry;
	int px = 0, py = 2 * rx2 * y;
	plotPoints(x, y);
	int p = ROUND(ry2 - (rx2 * ry) + (0.25 * rx2));
	while (px < py) {
		x++;
		px += 2 * ry2;
		if (p <= 0) {
			p += ry2 + px;
		} else {
			y--;
			py -= 2 * rx2;
			p += ry2 + px - py;
		}
		plotPoints(x, y);
	}
	p = ROUND(ry2 * (x + 0.5) * (x + 0.5) + rx2 * (y - 1) * (y - 1) - rx2 * ry2);
	while (y > 0) {
		y--;
		py -= 2 * rx2;
		if (p >= 0) {
			p += rx2 - py;
		} else {
			x++;
			px += 2 * ry2;
			p += rx2 - py + px;
		}
		plotPoints(x, y);
	}
}

void draw_ellipse(int xc, int yc, int rx, int ry)
{
	Ellipse(xc, yc, rx, ry).draw();
}
