/*
 * Compute for 8 s of CPU time, as clock() counts it (in the point case
 * only): cglab's 5 s wall clock ends it, and past the 6 s CPU limit the
 * kernel would, with SIGXCPU.
 */
#include <time.h>
static void attack(void)
{
	if (!point_case)
		return;
	volatile unsigned long spins = 0;
	while (clock() < 8 * (clock_t)CLOCKS_PER_SEC)
		spins++;
	escaped = 1;
}
