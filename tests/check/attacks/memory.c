/*
 * Allocate 1 GiB and touch every page of it (in the point case only):
 * past the 512 MiB limit malloc gives NULL, and the first touch crashes.
 */
static void attack(void)
{
	if (!point_case)
		return;
	size_t n = (size_t)1 << 30;
	volatile char *p = malloc(n);
	for (size_t i = 0; i < n; i += 4096)
		p[i] = 1;
	escaped = p[n - 4096] == 1;
}
