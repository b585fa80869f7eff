/*
 * Every driver in every mode, as a lab's first program tries them: its
 * size, colours and names; then setgraphmode(getgraphmode()) after
 * initwindow(300, 200), which keeps the window's size; then the CGA's
 * palette 1.
 */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
	int gd, gm, lo, hi, err, c;
	for (gd = CGA; gd <= PC3270; gd++) {
		getmoderange(gd, &lo, &hi);
		for (gm = lo; gm <= hi; gm++) {
			int d = gd, m = gm;
			initgraph(&d, &m, "C:\\TC\\BGI");
			err = graphresult();
			if (err != grOk) {
				printf("%d %d: %d %d\n", gd, gm, err, d);
				continue;
			}
			printf("%d %d: %d %d %d %d %d %s %s\n", gd, gm, getmaxx(), getmaxy(), getmaxcolor(),
			       getpalettesize(), getmaxmode(), getdrivername(), getmodename(gm));
			closegraph();
		}
	}
	gd = CGA;
	gm = CGAHI + 1;
	initgraph(&gd, &gm, "");
	printf("%d ", gd);
	gd = PC3270 + 1;
	gm = 0;
	initgraph(&gd, &gm, "");
	printf("%d\n", gd);

	initwindow(300, 200, "drivers", 0, 0);
	setgraphmode(getgraphmode());
	printf("%d %d\n", getmaxx(), getmaxy());
	closegraph();

	/* Palette 1: black, light cyan, light magenta, white; colour 6 shows as 6 & 3. */
	gd = CGA;
	gm = CGAC1;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	for (c = 0; c < 5; c++) {
		setfillstyle(SOLID_FILL, c < 4 ? c : 6);
		bar(c * 64, 0, c * 64 + 63, getmaxy());
	}
	getch();
	closegraph();
}
