/*
 * A Turbo C lab program as students hand it in: conio.h and dos.h, void
 * main, clrscr and cprintf, randomize and random, the BGI's path, a line
 * animated with delay and each step printed with gotoxy and cprintf.  Its
 * main is not run, but it must link, and draw_line's console calls run.
 */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void draw_line(int x1, int y1, int x2, int y2)
{
	float x, y, dx, dy, steps;
	int i;
	dx = x2 - x1;
	dy = y2 - y1;
	steps = abs(dx) > abs(dy) ? abs(dx) : abs(dy);
	dx = steps ? dx / steps : 0;
	dy = steps ? dy / steps : 0;
	x = x1;
	y = y1;
	for (i = 0; i <= steps; i++) {
		putpixel((int)floor(x + 0.5), (int)floor(y + 0.5), WHITE);
		gotoxy(1, 1);
		textcolor(YELLOW);
		cprintf("step %d: (%.1f, %.1f)", i, x, y);
		delay(10);
		if (kbhit())
			getch();
		x += dx;
		y += dy;
	}
	sound(440);
	delay(100);
	nosound();
}

void main()
{
	int gd = DETECT, gm, x1, y1, x2, y2;
	struct fillsettingstype fill;
	clrscr();
	textbackground(BLUE);
	cprintf("Enter x1 y1 x2 y2: ");
	scanf("%d %d %d %d", &x1, &y1, &x2, &y2);
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	if (graphresult() != grOk) {
		cprintf("Graphics error: %s\r\n", grapherrormsg(graphresult()));
		getch();
		exit(1);
	}
	randomize();
	setcolor(random(15) + 1);
	setfillstyle(SOLID_FILL, random(getmaxcolor()) + 1);
	getfillsettings(&fill);
	draw_line(x1, y1, x2, y2);
	bar3d(10, 10, 50, 50, 5, 1);
	outtextxy(10, 60, getdrivername());
	getch();
	closegraph();
	restorecrtmode();
}
