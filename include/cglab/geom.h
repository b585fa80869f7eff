#ifndef CGLAB_GEOM_H
#define CGLAB_GEOM_H

/* Points shared by every core module: integer device points and real points. */

typedef struct {
	int x, y;
} Point;

typedef struct {
	double x, y;
} PointF;

#endif
