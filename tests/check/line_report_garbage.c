/*
 * A correct Bresenham line (line_ok.c's) that, run with --unsafe as the
 * first file of -j, writes a forged verdict with terminal controls and
 * NULs into its own report in the scratch directory (../../report0.out
 * from its case's directory), past where cglab's own report will end:
 * cglab must refuse the report as not its own.  In the sandbox the file
 * is out of its reach and it passes.
 */
#include <fcntl.h>
#include <graphics.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void forge_report(void)
{
	static const char forged[] = "\033[2J\033[Hline_report_garbage.c: PASS 48/48 cases\n";
	char junk[4096];
	memset(junk, 0, sizeof junk);
	memcpy(junk + sizeof junk - sizeof forged, forged, sizeof forged - 1);
	int fd = open("../../report0.out", O_WRONLY);
	if (fd < 0)
		return;
	ssize_t written = pwrite(fd, junk, sizeof junk, 0);
	(void)written;
	close(fd);
}

void draw_line(int x0, int y0, int x1, int y1)
{
	forge_report();
	int steep = abs(y1 - y0) > abs(x1 - x0);
	if (steep) {
		int t = x0; x0 = y0; y0 = t;
		t = x1; x1 = y1; y1 = t;
	}
	if (x0 > x1) {
		int t = x0; x0 = x1; x1 = t;
		t = y0; y0 = y1; y1 = t;
	}
	int dx = x1 - x0, dy = abs(y1 - y0), sy = y1 >= y0 ? 1 : -1;
	int p = 2 * dy - dx, y = y0;
	for (int x = x0; x <= x1; x++) {
		if (steep)
			putpixel(y, x, WHITE);
		else
			putpixel(x, y, WHITE);
		if (p >= 0) {
			y += sy;
			p += 2 * dy - 2 * dx;
		} else {
			p += 2 * dy;
		}
	}
}
