#include <math.h>

#include "cglab/xform.h"

Mat3 xf_identity(void)
{
	return (Mat3){{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
}

Mat3 xf_mul(Mat3 a, Mat3 b)
{
	Mat3 r;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
	return r;
}

Mat3 xf_translate(double tx, double ty)
{
	return (Mat3){{{1, 0, tx}, {0, 1, ty}, {0, 0, 1}}};
}

Mat3 xf_scale(double sx, double sy)
{
	return (Mat3){{{sx, 0, 0}, {0, sy, 0}, {0, 0, 1}}};
}

/* Exact values at multiples of 90 degrees, so quarter turns compose exactly. */
static void sincos_deg(double deg, double *s, double *c)
{
	double q = fmod(deg, 360.0);
	if (q < 0)
		q += 360.0;
	if (q == 0) { *s = 0; *c = 1; return; }
	if (q == 90) { *s = 1; *c = 0; return; }
	if (q == 180) { *s = 0; *c = -1; return; }
	if (q == 270) { *s = -1; *c = 0; return; }
	double r = deg * (M_PI / 180.0);
	*s = sin(r);
	*c = cos(r);
}

Mat3 xf_rotate(double degrees)
{
	double s, c;
	sincos_deg(degrees, &s, &c);
	return (Mat3){{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

double xf_det(Mat3 m)
{
	return m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
	       m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
	       m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
}

bool xf_inverse(Mat3 m, Mat3 *out)
{
	double scale = 0;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (fabs(m.m[i][j]) > scale)
				scale = fabs(m.m[i][j]);
	double det = xf_det(m);
	if (scale == 0 || fabs(det) < 1e-12 * scale * scale * scale)
		return false;
	Mat3 r;
	/* The adjugate (transposed cofactors) over the determinant. */
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
			r.m[i][j] = (m.m[r0][c0] * m.m[r1][c1] - m.m[r0][c1] * m.m[r1][c0]) / det;
		}
	*out = r;
	return true;
}

PointF xf_apply(Mat3 m, PointF p)
{
	double x = m.m[0][0] * p.x + m.m[0][1] * p.y + m.m[0][2];
	double y = m.m[1][0] * p.x + m.m[1][1] * p.y + m.m[1][2];
	double w = m.m[2][0] * p.x + m.m[2][1] * p.y + m.m[2][2];
	if (w != 1 && w != 0) {
		x /= w;
		y /= w;
	}
	return (PointF){x, y};
}

bool xf_near(Mat3 a, Mat3 b, double eps)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (fabs(a.m[i][j] - b.m[i][j]) > eps)
				return false;
	return true;
}

Mat3 xf_scale_about(double sx, double sy, double px, double py)
{
	return xf_mul(xf_translate(px, py), xf_mul(xf_scale(sx, sy), xf_translate(-px, -py)));
}

Mat3 xf_rotate_about(double degrees, double px, double py)
{
	return xf_mul(xf_translate(px, py), xf_mul(xf_rotate(degrees), xf_translate(-px, -py)));
}

Mat3 xf_reflect_x_axis(void) { return xf_scale(1, -1); }
Mat3 xf_reflect_y_axis(void) { return xf_scale(-1, 1); }
Mat3 xf_reflect_origin(void) { return xf_scale(-1, -1); }
Mat3 xf_reflect_diagonal(void) { return (Mat3){{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}}; }
Mat3 xf_reflect_antidiagonal(void) { return (Mat3){{{0, -1, 0}, {-1, 0, 0}, {0, 0, 1}}}; }

bool xf_reflect_line(double a, double b, double c, Mat3 *out)
{
	double n = a * a + b * b;
	if (n == 0)
		return false;
	/* x' = x - 2a(ax + by + c)/n, y' = y - 2b(ax + by + c)/n, as a matrix. */
	*out = (Mat3){{{1 - 2 * a * a / n, -2 * a * b / n, -2 * a * c / n},
	               {-2 * a * b / n, 1 - 2 * b * b / n, -2 * b * c / n},
	               {0, 0, 1}}};
	return true;
}

bool xf_reflect_through(PointF p, PointF q, Mat3 *out)
{
	/* The line through p and q: (q.y - p.y) x - (q.x - p.x) y + c = 0. */
	double a = q.y - p.y, b = p.x - q.x;
	return xf_reflect_line(a, b, -(a * p.x + b * p.y), out);
}

Mat3 xf_shear_x(double shx, double yref)
{
	return (Mat3){{{1, shx, -shx * yref}, {0, 1, 0}, {0, 0, 1}}};
}

Mat3 xf_shear_y(double shy, double xref)
{
	return (Mat3){{{1, 0, 0}, {shy, 1, -shy * xref}, {0, 0, 1}}};
}

void xf_apply_points(Mat3 m, const PointF *in, size_t n, PointF *out)
{
	for (size_t i = 0; i < n; i++)
		out[i] = xf_apply(m, in[i]);
}
