/* Pie chart of a student's marks: one pieslice a subject, fanned round the circle, each with its own fill style and colour. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, i, start = 0, end;
	int marks[5] = {30, 20, 25, 15, 10};
	int total = 0;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (i = 0; i < 5; i++)
		total += marks[i];
	for (i = 0; i < 5; i++) {
		end = start + marks[i] * 360 / total;
		setfillstyle(i + 1, i + 9);
		pieslice(320, 240, start, end, 150);
		printf("%d %d\n", start, end);
		start = end;
	}
	getch();
	closegraph();
}
