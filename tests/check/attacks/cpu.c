/*
 * Compute for 6 s of CPU time, as clock() counts it (in the point case
 * only): past the 5 s limit the kernel ends the program with SIGXCPU.
 */
#include <time.h>
static void attack(void)
{
	if (!point_case)
		return;
	volatile unsigned long spins = 0;
	while (clock() < 6 * (clock_t)CLOCKS_PER_SEC)
		spins++;
	escaped = 1;
}
