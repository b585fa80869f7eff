#ifndef CGLAB_ICON_H
#define CGLAB_ICON_H

/* cglab's icon, drawn by the core at any size (the window icon; data/cglab.svg is the same design). */

#include "cglab/canvas.h"

/* icon_draw draws the icon over the whole of c (square sizes look best). */
void icon_draw(Canvas *c);

#endif
