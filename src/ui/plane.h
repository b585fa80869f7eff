#ifndef CGLAB_PLANE_H
#define CGLAB_PLANE_H

/*
 * The Cartesian plane of the labs that need one (lines, circles,
 * transformations): the origin at the canvas centre, y up, the screen
 * divided into four quadrants.  Lab coordinates are whole pixels, so a
 * clicked pixel has exact lab coordinates and back.
 */

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "ui/label.h"

typedef struct {
	int ox, oy; /* the device pixel of the origin */
	int width, height;
} Plane;

Plane plane_make(int width, int height);

/* plane_name_rect is where plane_draw writes quadrant q's name (1..4: I..IV). */
Rect plane_name_rect(const Plane *p, int q);

/* plane_take_labels marks where plane_draw writes text (scale numbers, names) taken in l. */
void plane_take_labels(const Plane *p, Labels *l);

/* Device pixel to lab coordinates and back. */
static inline Point plane_to_lab(const Plane *p, int x, int y)
{
	return (Point){x - p->ox, p->oy - y};
}

static inline Point plane_to_device(const Plane *p, int x, int y)
{
	return (Point){p->ox + x, p->oy - y};
}

/*
 * PlaneView is the first member of a plane lab's state: its plane and the
 * pointer in lab coordinates.  plane_view_motion and plane_view_resize, given
 * such a state, follow the pointer and the canvas size: they serve as the
 * lab's motion and resize handlers (lab.h).
 */
typedef struct {
	Plane plane;
	Point pointer;
} PlaneView;

bool plane_view_motion(void *self, int x, int y);
bool plane_view_resize(void *self, int width, int height);

/* plane_draw draws the grid, the axes with their scale, and the quadrant names. */
void plane_draw(Canvas *c, const Plane *p);

#endif
