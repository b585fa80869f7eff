/* The recursive 4-connected flood fill with the other neighbour order: y +- 1 first. */
#include <graphics.h>

void flood_fill(int x, int y, int fill_color, int old_color)
{
	if (getpixel(x, y) == old_color && fill_color != old_color) {
		putpixel(x, y, fill_color);
		flood_fill(x, y + 1, fill_color, old_color);
		flood_fill(x, y - 1, fill_color, old_color);
		flood_fill(x + 1, y, fill_color, old_color);
		flood_fill(x - 1, y, fill_color, old_color);
	}
}
