/*
 * A graphics.h program for tests/test_graphics.c: draws a few shapes whose
 * BGI pixels the test reads back from the headless picture, and checks the
 * values BGI returns to a program; exits 0 only if every read agreed.
 */

#include <graphics.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>

static int failures;

static void expect(int got, int want, const char *what)
{
	if (got != want) {
		fprintf(stderr, "graphics_bgi: %s is %d, expected %d\n", what, got, want);
		failures++;
	}
}

/*
 * A midpoint ellipse: its four extreme points, 4-way symmetry, every pixel
 * near the exact curve (|x^2/a^2 + y^2/b^2 - 1| <= 0.3, about one pixel for
 * these radii), and no gaps (each pixel has at least two lit 8-neighbours).
 */
static void check_ellipse(int cx, int cy, int a, int b)
{
	setcolor(WHITE);
	ellipse(cx, cy, 0, 360, a, b);
	expect((int)getpixel(cx + a, cy), WHITE, "the ellipse's right end");
	expect((int)getpixel(cx - a, cy), WHITE, "the ellipse's left end");
	expect((int)getpixel(cx, cy - b), WHITE, "the ellipse's top");
	expect((int)getpixel(cx, cy + b), WHITE, "the ellipse's bottom");
	for (int y = cy - b - 1; y <= cy + b + 1; y++)
		for (int x = cx - a - 1; x <= cx + a + 1; x++) {
			int lit = getpixel(x, y) == WHITE;
			if (lit != (getpixel(2 * cx - x, y) == WHITE) ||
			    lit != (getpixel(x, 2 * cy - y) == WHITE)) {
				expect(0, 1, "the ellipse's symmetry");
				return;
			}
			if (!lit)
				continue;
			double dx = (double)(x - cx) / a, dy = (double)(y - cy) / b;
			if (fabs(dx * dx + dy * dy - 1) > 0.3) {
				expect(0, 1, "an ellipse pixel near the curve");
				return;
			}
			int neighbours = 0;
			for (int j = -1; j <= 1; j++)
				for (int i = -1; i <= 1; i++)
					neighbours += (i || j) && getpixel(x + i, y + j) == WHITE;
			if (neighbours < 2) {
				expect(neighbours, 2, "an ellipse pixel's lit neighbours");
				return;
			}
		}
}

/* arc(95, 88, 0, 90, 8): the quarter from 3 o'clock anticlockwise to 12 o'clock only. */
static void check_arc(void)
{
	arc(95, 88, 0, 90, 8);
	expect((int)getpixel(103, 88), WHITE, "the arc at 0 degrees");
	expect((int)getpixel(95, 80), WHITE, "the arc at 90 degrees");
	expect((int)getpixel(87, 88), BLACK, "no arc at 180 degrees");
	expect((int)getpixel(95, 96), BLACK, "no arc at 270 degrees");
}

/*
 * Arguments at the ends of int (regressions: each overflowed once, which
 * the sanitizer build stops on): an arc from INT_MIN to INT_MAX degrees is
 * wider than a turn, so the whole circle; linerel and moverel past INT_MAX
 * or INT_MIN leave the current position at the end of the range rather
 * than wrapped to the other side.
 */
static void check_extremes(void)
{
	setcolor(WHITE);
	arc(60, 50, INT_MIN, INT_MAX, 5);
	expect((int)getpixel(65, 50), WHITE, "the arc from INT_MIN to INT_MAX at 0 degrees");
	expect((int)getpixel(60, 45), WHITE, "the arc from INT_MIN to INT_MAX at 90 degrees");
	expect((int)getpixel(55, 50), WHITE, "the arc from INT_MIN to INT_MAX at 180 degrees");
	expect((int)getpixel(60, 55), WHITE, "the arc from INT_MIN to INT_MAX at 270 degrees");
	moveto(INT_MAX, INT_MAX);
	linerel(INT_MAX, INT_MAX);
	expect(getx(), INT_MAX, "getx after linerel(INT_MAX, INT_MAX) from INT_MAX");
	expect(gety(), INT_MAX, "gety after linerel(INT_MAX, INT_MAX) from INT_MAX");
	moveto(INT_MIN, INT_MIN);
	moverel(INT_MIN, -1);
	expect(getx(), INT_MIN, "getx after moverel(INT_MIN, -1) from INT_MIN");
	expect(gety(), INT_MIN, "gety after moverel(INT_MIN, -1) from INT_MIN");
}

int main(void)
{
	initwindow(200, 100, "bgi", 0, 0);
	expect(graphresult(), grOk, "graphresult after initwindow");
	expect(getmaxx(), 199, "getmaxx");
	expect(getmaxy(), 99, "getmaxy");
	setfillstyle(SOLID_FILL, RED);
	bar(19, 14, 10, 10);
	expect((int)getpixel(10, 10), RED, "getpixel of bar's corner");
	expect((int)getpixel(20, 10), BLACK, "getpixel right of bar");
	rectangle(30, 10, 40, 20);
	expect((int)getpixel(40, 20), WHITE, "getpixel of rectangle's corner");
	moveto(5, 50);
	lineto(25, 60);
	expect(getx(), 25, "getx after lineto");
	linerel(0, 10);
	expect(gety(), 70, "gety after linerel");
	expect((int)getpixel(25, 70), WHITE, "getpixel of linerel's end");
	moveto(60, 60);
	outtext("ab");
	expect(getx(), 60 + textwidth("ab"), "getx after outtext");
	setcolor(YELLOW);
	circle(150, 50, 30);
	setfillstyle(SOLID_FILL, GREEN);
	floodfill(150, 50, YELLOW);
	expect((int)getpixel(150, 50), GREEN, "getpixel inside the filled circle");
	expect((int)getpixel(150, 20), YELLOW, "getpixel of the circle's top");
	expect((int)getpixel(150, 85), BLACK, "getpixel outside the circle");
	check_ellipse(40, 88, 30, 8);  /* wide: mostly region 1 */
	check_ellipse(190, 50, 8, 30); /* tall: mostly region 2 */
	check_arc();
	check_extremes();
	expect(getch(), 'a', "first headless key");
	expect(kbhit(), 1, "kbhit headless");
	expect(getch(), 'b', "second headless key");
	expect(getch(), 27, "headless key after the script");
	setbkcolor(BLUE);
	expect(getbkcolor(), BLUE, "getbkcolor");
	expect((int)getpixel(199, 99), BLACK, "getpixel of the background (colour 0)");
	closegraph();
	putpixel(1, 1, WHITE);
	expect(graphresult(), grNoInitGraph, "graphresult after drawing when closed");
	return failures ? 1 : 0;
}
