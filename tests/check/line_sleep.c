/*
 * A line that never comes: the program sleeps, using no CPU, so that only
 * the death of its checker (or a deadline) can end it.  Its sleep is
 * nanosleep, which the sandbox's filter allows.
 */
#include <graphics.h>
#include <unistd.h>

void draw_line(int x0, int y0, int x1, int y1)
{
	(void)x0;
	(void)y0;
	(void)x1;
	(void)y1;
	for (;;)
		sleep(60);
}
