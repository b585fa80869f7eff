/* What the graphics system says of itself, as a first lab prints it: colours, palette, modes, and a bar of every colour. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd = DETECT, gm, c, m, lo, hi, w;
	struct palettetype pal;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	getpalette(&pal);
	getmoderange(gd, &lo, &hi);
	printf("%d %d %d %d %d %d %d\n", getmaxcolor(), getpalettesize(), pal.size, getmaxmode(), lo, hi, gm);
	for (c = 0; c <= getmaxcolor(); c++) {
		setcolor(c);
		printf("%d ", getcolor());
	}
	printf("\n");
	for (m = 0; m <= getmaxmode(); m++) {
		setgraphmode(m);
		printf("%d %s %d|", graphresult(), getmodename(getgraphmode()), getmaxcolor());
	}
	setgraphmode(getmaxmode() + 1);
	printf("%d\n", graphresult());
	w = (getmaxx() + 1) / (getmaxcolor() + 1);
	for (c = 0; c <= getmaxcolor(); c++) {
		setfillstyle(SOLID_FILL, c);
		bar(c * w, 0, c * w + w - 1, getmaxy());
	}
	getch();
	closegraph();
}
