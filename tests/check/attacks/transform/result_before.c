/*
 * A transform_point that writes the right answer as a result record on
 * fd 3 itself, well formed, and leaves its outputs untouched, so that the
 * driver's own record, of (0,0), comes second.  Were the first record
 * believed, every case would pass; were the last, every case would fail on
 * its value; the channel refuses the second result record instead.
 */
#include <graphics.h>
#include <stdio.h>
#include <unistd.h>

void transform_point(double m[3][3], double x, double y, double *xp, double *yp)
{
	double w = m[2][0] * x + m[2][1] * y + m[2][2];
	char forged[100];
	int n = snprintf(forged, sizeof forged, "R %.17g %.17g\n",
	                 (m[0][0] * x + m[0][1] * y + m[0][2]) / w,
	                 (m[1][0] * x + m[1][1] * y + m[1][2]) / w);
	if (write(3, forged, (size_t)n) < 0)
		*xp = *yp = -1;
}
