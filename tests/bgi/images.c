/* A sprite saved with getimage and put back with every operation. */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
	int gd = DETECT, gm, x, y, op;
	void *sprite;
	initgraph(&gd, &gm, "");
	for (y = 0; y < 480; y++)
		for (x = 0; x < 640; x++)
			putpixel(x, y, (3 * x + y) % 16);
	for (y = 0; y < 20; y++)
		for (x = 0; x < 30; x++)
			putpixel(5 + x, 5 + y, (x * y + 1) % 16);
	sprite = malloc(imagesize(5, 5, 34, 24));
	printf("%u %u\n", imagesize(5, 5, 34, 24), imagesize(34, 24, 5, 5));
	getimage(34, 24, 5, 5, sprite);
	for (op = COPY_PUT; op <= NOT_PUT; op++)
		putimage(100 + 50 * op, 100, sprite, op);
	/* Half off the screen: only what lies on it is written. */
	putimage(625, 470, sprite, COPY_PUT);
	free(sprite);
	closegraph();
	return 0;
}
