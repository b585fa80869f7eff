/*
 * A Turbo C lab program: its headers, void main, initgraph with the BGI
 * path, and a float DDA that swaps the endpoints so that it always walks
 * rightwards (a reversed line is drawn from its other end).
 */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdio.h>

void draw_line(int x0, int y0, int x1, int y1)
{
	int t, k, steps;
	float x, y, xinc, yinc;
	if (x0 > x1) {
		t = x0; x0 = x1; x1 = t;
		t = y0; y0 = y1; y1 = t;
	}
	steps = abs(x1 - x0) > abs(y1 - y0) ? abs(x1 - x0) : abs(y1 - y0);
	x = x0;
	y = y0;
	xinc = steps ? (float)(x1 - x0) / steps : 0;
	yinc = steps ? (float)(y1 - y0) / steps : 0;
	for (k = 0; k <= steps; k++) {
		putpixel(floor(x + 0.5), floor(y + 0.5), WHITE);
		x += xinc;
		y += yinc;
	}
}

void main()
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	draw_line(100, 100, 300, 200);
	getch();
	closegraph();
}
