/* A cubic Bezier curve from its parametric form: four control points read with scanf, t stepped by 0.001 in float. */
#include <stdio.h>
#include <conio.h>
#include <math.h>
#include <graphics.h>

void main()
{
	int gd = DETECT, gm, x[4], y[4], i;
	float t, xt, yt;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Enter the four control points: ");
	for (i = 0; i < 4; i++)
		scanf("%d %d", &x[i], &y[i]);
	setcolor(DARKGRAY);
	for (i = 0; i < 3; i++)
		line(x[i], y[i], x[i + 1], y[i + 1]);
	for (t = 0; t <= 1; t = t + 0.001) {
		xt = pow(1 - t, 3) * x[0] + 3 * t * pow(1 - t, 2) * x[1] + 3 * t * t * (1 - t) * x[2] + pow(t, 3) * x[3];
		yt = pow(1 - t, 3) * y[0] + 3 * t * pow(1 - t, 2) * y[1] + 3 * t * t * (1 - t) * y[2] + pow(t, 3) * y[3];
		putpixel(round(xt), round(yt), YELLOW);
	}
	getch();
	closegraph();
}
