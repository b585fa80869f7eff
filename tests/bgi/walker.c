/* The man-in-the-rain habit: draw, wait, clear, and only then ask for a key. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void main()
{
	int gd = DETECT, gm, x = 20, frames = 0, drawn = 0;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		setcolor(WHITE);
		circle(x, 300, 10);
		drawn = x;
		frames++;
		delay(20);
		cleardevice();
		x = (x + 2) % getmaxx();
	}
	getch();
	closegraph();
	printf("%d %d\n", frames, drawn);
}
