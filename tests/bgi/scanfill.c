/* Scan-line polygon fill: the edge table, the crossings of each scan line sorted, and the spans between pairs drawn. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

#define MAX 20

void main()
{
	int gd = DETECT, gm;
	int n, i, j, k, y, ymin, ymax, temp;
	int x[MAX + 1], yv[MAX + 1];
	int edge[MAX][4], ne = 0, xi[MAX];
	clrscr();
	printf("Enter number of vertices: ");
	scanf("%d", &n);
	for (i = 0; i < n; i++) {
		printf("Enter vertex %d (x y): ", i + 1);
		scanf("%d %d", &x[i], &yv[i]);
	}
	x[n] = x[0];
	yv[n] = yv[0];
	initgraph(&gd, &gm, "C:\\TC\\BGI");

	/* The edge table: every edge but the horizontal ones, its lower y first. */
	ymin = ymax = yv[0];
	for (i = 0; i < n; i++) {
		if (yv[i] < ymin)
			ymin = yv[i];
		if (yv[i] > ymax)
			ymax = yv[i];
		if (yv[i] == yv[i + 1])
			continue;
		if (yv[i] < yv[i + 1]) {
			edge[ne][0] = x[i]; edge[ne][1] = yv[i];
			edge[ne][2] = x[i + 1]; edge[ne][3] = yv[i + 1];
		} else {
			edge[ne][0] = x[i + 1]; edge[ne][1] = yv[i + 1];
			edge[ne][2] = x[i]; edge[ne][3] = yv[i];
		}
		ne++;
	}

	setcolor(YELLOW);
	for (y = ymin; y <= ymax; y++) {
		k = 0;
		for (i = 0; i < ne; i++)
			if (y >= edge[i][1] && y < edge[i][3])
				xi[k++] = edge[i][0] + (float)(y - edge[i][1]) * (edge[i][2] - edge[i][0]) /
				                            (edge[i][3] - edge[i][1]);
		/* bubble sort the crossings */
		for (i = 0; i < k - 1; i++)
			for (j = 0; j < k - 1 - i; j++)
				if (xi[j] > xi[j + 1]) {
					temp = xi[j];
					xi[j] = xi[j + 1];
					xi[j + 1] = temp;
				}
		for (i = 0; i + 1 < k; i += 2)
			line(xi[i], y, xi[i + 1], y);
		delay(1);
	}
	getch();
	closegraph();
}
