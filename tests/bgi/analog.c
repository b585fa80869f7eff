/* An analog clock: gettime every second, the hands by sin and cos, until a key. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <math.h>
#include <stdio.h>

#define XC 320
#define YC 240

void hand(double degrees, int length, int colour)
{
	double a = degrees * M_PI / 180;
	setcolor(colour);
	line(XC, YC, XC + length * sin(a), YC - length * cos(a));
}

void main()
{
	int gd = DETECT, gm, i, h = 0, m = 0, s = 0;
	struct time t;
	double a;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	while (!kbhit()) {
		gettime(&t);
		h = t.ti_hour;
		m = t.ti_min;
		s = t.ti_sec;
		cleardevice();
		setcolor(WHITE);
		circle(XC, YC, 200);
		for (i = 0; i < 12; i++) {
			a = i * 30 * M_PI / 180;
			line(XC + 180 * sin(a), YC - 180 * cos(a), XC + 195 * sin(a), YC - 195 * cos(a));
		}
		hand((h % 12) * 30 + m * 0.5, 100, GREEN);
		hand(m * 6 + s * 0.1, 150, YELLOW);
		hand(s * 6, 170, RED);
		delay(1000);
	}
	getch();
	closegraph();
	printf("%02d:%02d:%02d\n", h, m, s);
}
