/*
 * LAB 3 - LINE DRAWING (DDA)
 * roll no 42
 */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>
#include <dos.h>

void draw_line(int xa, int ya, int xb, int yb)
{
    int temp, i, len;
    float px, py, dx, dy;

    /* always go left to right */
    if (xa > xb)
    {
        temp = xa; xa = xb; xb = temp;
        temp = ya; ya = yb; yb = temp;
    }

    len = abs(xb - xa) > abs(yb - ya)
        ? abs(xb - xa)
        : abs(yb - ya);

    px = xa;
    py = ya;
    dx = len ? (float)(xb - xa) / len : 0;
    dy = len ? (float)(yb - ya) / len : 0;

    for (i = 0; i <= len; i++)
    {
        putpixel(floor(px + 0.5), floor(py + 0.5), WHITE);   // plot
        px += dx;
        py += dy;
    }
}

void main()
{
    int driver = DETECT, mode;
    initgraph(&driver, &mode, "C:\\TURBOC3\\BGI");
    draw_line(100, 100, 300, 200);
    getch();
    closegraph();
}
