/*
 * A Turbo C lab program: the midpoint ellipse as the lab manuals print it,
 * with float decision parameters d1 and d2 and float dx, dy.  For large
 * radii p is beyond 2^22 and float rounds its quarters away, so where the
 * exact p is near 0 it may see the other sign.
 */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>
#include <dos.h>

void draw_ellipse(int xc, int yc, int rx, int ry)
{
	float dx, dy, d1, d2, x, y;
	x = 0;
	y = ry;
	/* Region 1 */
	d1 = (ry * ry) - (rx * rx * ry) + (0.25 * rx * rx);
	dx = 2 * ry * ry * x;
	dy = 2 * rx * rx * y;
	while (dx < dy) {
		putpixel(x + xc, y + yc, WHITE);
		putpixel(-x + xc, y + yc, WHITE);
		putpixel(x + xc, -y + yc, WHITE);
		putpixel(-x + xc, -y + yc, WHITE);
		if (d1 < 0) {
			x++;
			dx = dx + (2 * ry * ry);
			d1 = d1 + dx + (ry * ry);
		} else {
			x++;
			y--;
			dx = dx + (2 * ry * ry);
			dy = dy - (2 * rx * rx);
			d1 = d1 + dx - dy + (ry * ry);
		}
	}
	/* Region 2 */
	d2 = ((ry * ry) * ((x + 0.5) * (x + 0.5))) + ((rx * rx) * ((y - 1) * (y - 1))) -
	     (rx * rx * ry * ry);
	while (y >= 0) {
		putpixel(x + xc, y + yc, WHITE);
		putpixel(-x + xc, y + yc, WHITE);
		putpixel(x + xc, -y + yc, WHITE);
		putpixel(-x + xc, -y + yc, WHITE);
		if (d2 > 0) {
			y--;
			dy = dy - (2 * rx * rx);
			d2 = d2 + (rx * rx) - dy;
		} else {
			y--;
			x++;
			dx = dx + (2 * ry * ry);
			dy = dy - (2 * rx * rx);
			d2 = d2 + dx - dy + (rx * rx);
		}
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	draw_ellipse(320, 240, 200, 100);
	getch();
	closegraph();
}
