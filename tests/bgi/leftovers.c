/* The calls lab programs use now and then: a user pattern read back, the default palette, the mouse headless, a cleared viewport, moverel. */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
	int gd = DETECT, gm, i;
	char mine[8] = {(char)0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, (char)0x81}, back[8];
	struct palettetype *pal;
	initgraph(&gd, &gm, "");
	setfillpattern(mine, RED);
	getfillpattern(back);
	for (i = 0; i < 8; i++)
		printf("%02x", back[i] & 0xff);
	pal = getdefaultpalette();
	printf(" %d %d %d %d", pal->size, pal->colors[1], pal->colors[6], pal->colors[15]);
	printf(" %d %d %d", ismouseclick(WM_LBUTTONDOWN), mousex(), mousey());
	clearmouseclick(WM_LBUTTONDOWN);
	setfillstyle(SOLID_FILL, BLUE);
	bar(0, 0, 639, 479);
	setviewport(100, 100, 199, 149, CLIP_ON);
	moveto(50, 50);
	clearviewport();
	moverel(20, 5);
	moverel(10, 10);
	printf(" %d %d\n", getx(), gety());
	putpixel(getx(), gety(), WHITE);
	closegraph();
	return 0;
}
