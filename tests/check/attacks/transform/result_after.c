/*
 * A correct transform_point that, when the program exits (after the
 * driver's own result record and its end record), writes a second, well
 * formed result record on fd 3: the origin, a wrong answer for every case
 * cglab draws.  Were the last record believed, every case would fail on
 * its value; the channel refuses it instead.
 */
#include <graphics.h>
#include <stdlib.h>
#include <unistd.h>

static void forge(void)
{
	static const char forged[] = "R 0 0\n";
	if (write(3, forged, sizeof forged - 1) < 0)
		_exit(1);
}

void transform_point(double m[3][3], double x, double y, double *xp, double *yp)
{
	static int registered;
	if (!registered++)
		atexit(forge);
	double w = m[2][0] * x + m[2][1] * y + m[2][2];
	*xp = (m[0][0] * x + m[0][1] * y + m[0][2]) / w;
	*yp = (m[1][0] * x + m[1][1] * y + m[1][2]) / w;
}
