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
#include <stddef.h>

#include "cglab/geom.h"

typedef struct {
	double m[3][3]; /* m[row][col] */
} Mat3;

Mat3 xf_identity(void);
Mat3 xf_mul(Mat3 a, Mat3 b);
Mat3 xf_translate(double tx, double ty);
Mat3 xf_scale(double sx, double sy);
Mat3 xf_rotate(double degrees);

/* Scaling about a fixed point (px, py), which stays where it is. */
Mat3 xf_scale_about(double sx, double sy, double px, double py);

/* Rotation about (px, py); positive is anticlockwise (y up), so clockwise is -degrees. */
Mat3 xf_rotate_about(double degrees, double px, double py);

/* Reflections: about the x axis (y -> -y), the y axis, the origin, y = x, y = -x. */
Mat3 xf_reflect_x_axis(void);
Mat3 xf_reflect_y_axis(void);
Mat3 xf_reflect_origin(void);
Mat3 xf_reflect_diagonal(void);
Mat3 xf_reflect_antidiagonal(void);

/*
 * xf_reflect_line reflects about the line a x + b y + c = 0:
 *     p' = p - 2 (a x + b y + c) / (a^2 + b^2) (a, b).
 * Returns false (and leaves *out) when a = b = 0.
 */
bool xf_reflect_line(double a, double b, double c, Mat3 *out);

/* xf_reflect_through reflects about the line through p and q (false if p = q). */
bool xf_reflect_through(PointF p, PointF q, Mat3 *out);

/* Shears: x' = x + shx (y - yref), or y' = y + shy (x - xref). */
Mat3 xf_shear_x(double shx, double yref);
Mat3 xf_shear_y(double shy, double xref);

/* xf_apply_points transforms n points (in and out may be the same array). */
void xf_apply_points(Mat3 m, const PointF *in, size_t n, PointF *out);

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
