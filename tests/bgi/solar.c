/* The solar system: the sun, four planets going round their elliptical orbits at their own speeds, until a key. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <math.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, i, frames = 0;
	int a[4] = {80, 140, 200, 260}, b[4] = {40, 70, 100, 130};
	int size[4] = {6, 9, 11, 8}, colour[4] = {LIGHTGRAY, LIGHTCYAN, LIGHTBLUE, LIGHTRED};
	int angle[4] = {0, 90, 180, 270}, speed[4] = {12, 8, 5, 3};
	int x, y;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		cleardevice();
		setcolor(YELLOW);
		setfillstyle(SOLID_FILL, YELLOW);
		fillellipse(320, 240, 25, 25);
		for (i = 0; i < 4; i++) {
			setcolor(DARKGRAY);
			ellipse(320, 240, 0, 360, a[i], b[i]);
			x = 320 + a[i] * cos(angle[i] * M_PI / 180);
			y = 240 - b[i] * sin(angle[i] * M_PI / 180);
			setcolor(colour[i]);
			setfillstyle(SOLID_FILL, colour[i]);
			fillellipse(x, y, size[i], size[i]);
			angle[i] = (angle[i] + speed[i]) % 360;
		}
		delay(50);
		frames++;
	}
	getch();
	closegraph();
	printf("%d\n", frames);
}
