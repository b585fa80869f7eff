/* A traffic light: red, yellow, green in turn until a key, each frame drawn afresh. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, i, state = 0, turns = 0;
	int colours[3] = {RED, YELLOW, GREEN};
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		cleardevice();
		setcolor(WHITE);
		rectangle(270, 80, 370, 400);
		for (i = 0; i < 3; i++) {
			circle(320, 140 + 100 * i, 40);
			setfillstyle(SOLID_FILL, i == state ? colours[i] : DARKGRAY);
			floodfill(320, 140 + 100 * i, WHITE);
		}
		delay(state == 1 ? 500 : 1500);
		state = (state + 1) % 3;
		turns++;
	}
	printf("%d %d\n", turns, state);
	getch();
	closegraph();
}
