/*
 * One text in any font, read with scanf as a lab exercise would:
 *   font direction charsize multx divx multy divy horiz vert x y piecewise text
 * prints what settextstyle left in graphresult, the text's textwidth and
 * textheight and, after drawing it, the current position's x; it draws it at (x, y) justified; piecewise 1 draws it a
 * character at a time with outtext from moveto(x, y).
 */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, font, dir, size, mx, dx, my, dy, hj, vj, x, y, piecewise, i;
	char text[80], one[2] = " ";
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	scanf("%d %d %d %d %d %d %d %d %d %d %d %d %79s", &font, &dir, &size, &mx, &dx, &my, &dy,
	      &hj, &vj, &x, &y, &piecewise, text);
	setusercharsize(mx, dx, my, dy);
	settextstyle(font, dir, size);
	printf("%d ", graphresult());
	settextjustify(hj, vj);
	setcolor(LIGHTGREEN);
	if (piecewise) {
		moveto(x, y);
		for (i = 0; text[i]; i++) {
			one[0] = text[i];
			outtext(one);
		}
	} else {
		outtextxy(x, y, text);
	}
	printf("%d %d %d\n", textwidth(text), textheight(text), getx());
	getch();
	closegraph();
}
