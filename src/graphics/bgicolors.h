#ifndef CGLAB_BGICOLORS_H
#define CGLAB_BGICOLORS_H

/*
 * The sixteen BGI colours, the one definition that graphics.h (drawing
 * colours) and conio.h (text colours) both include, so a program may
 * include either or both in any order.  Installed beside them.
 */

enum colors {
	BLACK, BLUE, GREEN, CYAN, RED, MAGENTA, BROWN, LIGHTGRAY,
	DARKGRAY, LIGHTBLUE, LIGHTGREEN, LIGHTCYAN, LIGHTRED, LIGHTMAGENTA, YELLOW, WHITE
};

#endif
