/* A man walking in the rain under an umbrella: the drops from random(), none under the umbrella, until a key. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdlib.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, x = 0, i, rx, ry, frames = 0;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		cleardevice();
		/* rain */
		setcolor(LIGHTBLUE);
		for (i = 0; i < 300; i++) {
			rx = random(640);
			ry = random(430);
			if (rx >= x - 10 && rx <= x + 110 && ry + 10 >= 190)
				continue;
			line(rx, ry, rx + 2, ry + 10);
		}
		setcolor(WHITE);
		line(0, 430, 639, 430);
		/* the man */
		circle(x + 30, 300, 15);
		line(x + 30, 315, x + 30, 380);
		line(x + 30, 330, x + 50, 340);
		if (frames % 2 == 0) {
			line(x + 30, 380, x + 15, 430);
			line(x + 30, 380, x + 45, 430);
		} else {
			line(x + 30, 380, x + 25, 430);
			line(x + 30, 380, x + 35, 430);
		}
		/* the umbrella */
		line(x + 50, 340, x + 50, 250);
		arc(x + 50, 250, 0, 180, 50);
		line(x, 250, x + 100, 250);
		setfillstyle(SOLID_FILL, RED);
		floodfill(x + 50, 230, WHITE);
		delay(100);
		x = (x + 5) % 540;
		frames++;
	}
	getch();
	closegraph();
	printf("%d\n", frames);
}
