/* A table fan turning until a key: three pieslice blades, a step further each frame (while (!kbhit()), delay, cleardevice). */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, angle = 0, blade, frames = 0;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		for (blade = 0; blade < 3; blade++) {
			setfillstyle(SOLID_FILL, LIGHTGREEN + blade);
			pieslice(getmaxx() / 2, getmaxy() / 2, angle + blade * 120, angle + blade * 120 + 40, 100);
		}
		delay(50);
		cleardevice();
		angle = (angle + 15) % 90;
		frames++;
	}
	getch();
	closegraph();
	printf("%d\n", frames);
}
