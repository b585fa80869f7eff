/* An ambulance's siren and three beeps: sound, delay and nosound, a light flashing with each beep. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void main()
{
	int gd = DETECT, gm, f, i;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (f = 200; f <= 2000; f += 100) {
		sound(f);
		delay(10);
	}
	nosound();
	for (i = 0; i < 3; i++) {
		setfillstyle(SOLID_FILL, i % 2 ? BLUE : RED);
		fillellipse(320, 240, 40, 40);
		sound(1000);
		delay(200);
		nosound();
		delay(200);
	}
	getch();
	closegraph();
}
