/* A conio text screen: a 40-column mode, a cleared line's end, bright and dim text, lines inserted and deleted, a key echoed and one pushed back. */
#include <conio.h>
#include <stdio.h>

int main(void)
{
	struct text_info ti;
	int c;
	textmode(C40);
	gotoxy(3, 2);
	cputs("Name");
	clreol();
	highvideo();
	cputs("A");
	lowvideo();
	cputs("b");
	normvideo();
	gotoxy(1, 4);
	insline();
	delline();
	c = getche();
	ungetch('z');
	printf("|%c%c", c, getch());
	gettextinfo(&ti);
	printf(" %d %d %d %d %d|\n", ti.screenwidth, ti.screenheight, ti.curx, ti.cury, ti.currmode);
	return 0;
}
