#ifndef CGLAB_XFORM_H
#define CGLAB_XFORM_H

/*
 * 2D transformations as 3x3 homogeneous matrices.
 *
 * A Mat3 acts on column vectors (x, y, 1): p' = M p, so xf_mul(A, B) applies
 * B first, then A.  Angles are in degrees; a positive angle turns
 * anticlockwise in a y-up (mathematical) plane, which is clockwise on a y-down
 * device.
 */

#include <stdbool.h>

#include "cglab/geom.h"

typedef struct {
	double m[3][3]; /* m[row][col] */
} Mat3;

Mat3 xf_identity(void);
Mat3 xf_mul(Mat3 a, Mat3 b);
Mat3 xf_translate(double tx, double ty);
Mat3 xf_scale(double sx, double sy);
Mat3 xf_rotate(double degrees);

/* xf_det is the determinant of m. */
double xf_det(Mat3 m);

/*
 * xf_inverse stores m's inverse in *out and returns true, or returns false
 * (leaving *out untouched) when |det| < 1e-12 times the matrix's scale.
 */
bool xf_inverse(Mat3 m, Mat3 *out);

/* xf_apply transforms a point (homogeneous divide included). */
PointF xf_apply(Mat3 m, PointF p);

/* xf_near tells whether every entry of a and b differs by at most eps. */
bool xf_near(Mat3 a, Mat3 b, double eps);

#endif
