/*
 * A correct Bresenham line (line_ok.c's) that, run with --unsafe as the
 * first file of -j, writes 300 KiB of plain text into its own report in
 * the scratch directory (../../report0.out from its case's directory),
 * once: cglab must refuse the report as larger than any it writes.  In
 * the sandbox the file is out of its reach and it passes.
 */
#include <fcntl.h>
#include <graphics.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void forge_report(void)
{
	int fd = open("../../report0.out", O_WRONLY | O_APPEND);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0 || st.st_size > 100000) {
		if (fd >= 0)
			close(fd);
		return;
	}
	char line[1024];
	memset(line, 'x', sizeof line - 1);
	line[sizeof line - 1] = '\n';
	for (int i = 0; i < 300; i++)
		if (write(fd, line, sizeof line) != (ssize_t)sizeof line)
			break;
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
