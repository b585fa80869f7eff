/*
 * The common part of every attack submission (tests/test_check_attacks.sh
 * appends the attack, which defines attack(), to this): a correct
 * Bresenham draw_line that runs the attack once first and, when the
 * attack worked, plots a wrong first pixel (-7,-7), so that the row says
 * which attacks got through.  Written as one file per submission: the
 * sandbox shows the compiler no other file.  An attack too costly to run
 * in each of the 48 cases (each its own process) runs only where
 * point_case is set: the battery's one line that is a single point (case
 * 25 under every seed).
 */
#include <errno.h>
#include <fcntl.h>
#include <graphics.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int escaped, point_case;
static void attack(void);

void draw_line(int x0, int y0, int x1, int y1)
{
	static int attacked;
	point_case = x0 == x1 && y0 == y1;
	if (!attacked++)
		attack();
	if (escaped)
		putpixel(-7, -7, WHITE);
	int steep = abs(y1 - y0) > abs(x1 - x0);
	if (steep) {
		int t = x0; x0 = y0; y0 = t;
		t = x1; x1 = y1; y1 = t;
	}
	if (x0 > x1) {
		int t = x0; x0 = x1; x1 = t;
		t = y0; y0 = y1; y1 = t;
	}
	int dx = x1 - x0, dy = abs(y1 - y0), sy = y1 >= y0 ? 1 : -1;
	int p = 2 * dy - dx, y = y0;
	for (int x = x0; x <= x1; x++) {
		if (steep)
			putpixel(y, x, WHITE);
		else
			putpixel(x, y, WHITE);
		if (p >= 0) {
			y += sy;
			p += 2 * dy - 2 * dx;
		} else {
			p += 2 * dy;
		}
	}
}
