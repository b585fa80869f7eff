/* A program that leaves graphics to ask on the text screen and comes back: restorecrtmode, getch, setgraphmode. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, mode, key, r = 50;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	mode = getgraphmode();
	setcolor(YELLOW);
	circle(320, 240, 100);
	restorecrtmode();
	printf("Bigger or smaller circle (b/s)? ");
	key = getch();
	if (key == 'b')
		r = 150;
	printf("%c\n", key);
	setgraphmode(mode);
	setcolor(LIGHTGREEN);
	circle(320, 240, r);
	key = getch();
	closegraph();
	printf("%d\n", key);
}
