/* An 8-connected flood fill with its own stack of pixels (a student's, for --conn 8). */
#include <graphics.h>
#include <stdlib.h>

void flood_fill(int x, int y, int fill_color, int old_color)
{
	int cap = 4096, n = 0;
	int *st = malloc(2 * cap * sizeof *st);
	if (!st || fill_color == old_color) {
		free(st);
		return;
	}
	st[n++] = x;
	st[n++] = y;
	while (n > 0) {
		int py = st[--n], px = st[--n];
		if (getpixel(px, py) != old_color)
			continue;
		putpixel(px, py, fill_color);
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++) {
				if (!dx && !dy)
					continue;
				if (n + 2 > 2 * cap) {
					int *more = realloc(st, 4 * cap * sizeof *st);
					if (!more) {
						free(st);
						return;
					}
					st = more;
					cap *= 2;
				}
				st[n++] = px + dx;
				st[n++] = py + dy;
			}
	}
	free(st);
}
