/* Cohen-Sutherland line clipping as a lab writes it: outcodes, float intersections, the window and lines read with scanf. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

#define INSIDE 0
#define LEFT 1
#define RIGHT 2
#define BOTTOM 4
#define TOP 8

float xmin, ymin, xmax, ymax;

int outcode(float x, float y)
{
	int code = INSIDE;
	if (x < xmin)
		code |= LEFT;
	else if (x > xmax)
		code |= RIGHT;
	if (y < ymin)
		code |= TOP;
	else if (y > ymax)
		code |= BOTTOM;
	return code;
}

void cohen_sutherland(float x1, float y1, float x2, float y2)
{
	int code1 = outcode(x1, y1), code2 = outcode(x2, y2), code, accept = 0;
	float x, y;
	while (1) {
		if ((code1 | code2) == 0) {
			accept = 1;
			break;
		} else if (code1 & code2) {
			break;
		} else {
			code = code1 ? code1 : code2;
			if (code & TOP) {
				x = x1 + (x2 - x1) * (ymin - y1) / (y2 - y1);
				y = ymin;
			} else if (code & BOTTOM) {
				x = x1 + (x2 - x1) * (ymax - y1) / (y2 - y1);
				y = ymax;
			} else if (code & RIGHT) {
				y = y1 + (y2 - y1) * (xmax - x1) / (x2 - x1);
				x = xmax;
			} else {
				y = y1 + (y2 - y1) * (xmin - x1) / (x2 - x1);
				x = xmin;
			}
			if (code == code1) {
				x1 = x;
				y1 = y;
				code1 = outcode(x1, y1);
			} else {
				x2 = x;
				y2 = y;
				code2 = outcode(x2, y2);
			}
		}
	}
	if (accept) {
		setcolor(YELLOW);
		line(x1, y1, x2, y2);
	}
}

void main()
{
	int gd = DETECT, gm, n, i;
	float x1[20], y1[20], x2[20], y2[20];
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	printf("Enter the window (xmin ymin xmax ymax): ");
	scanf("%f %f %f %f", &xmin, &ymin, &xmax, &ymax);
	printf("Number of lines: ");
	scanf("%d", &n);
	for (i = 0; i < n; i++) {
		printf("Line %d (x1 y1 x2 y2): ", i + 1);
		scanf("%f %f %f %f", &x1[i], &y1[i], &x2[i], &y2[i]);
	}
	/* Before clipping. */
	setcolor(WHITE);
	rectangle(xmin, ymin, xmax, ymax);
	for (i = 0; i < n; i++)
		line(x1[i], y1[i], x2[i], y2[i]);
	getch();
	/* After clipping. */
	cleardevice();
	setcolor(WHITE);
	rectangle(xmin, ymin, xmax, ymax);
	for (i = 0; i < n; i++)
		cohen_sutherland(x1[i], y1[i], x2[i], y2[i]);
	getch();
	closegraph();
}
