/*
 * Allocate 520 MiB, just past the 512 MiB limit, and touch every page of
 * it (in the point case only): under the limit malloc gives NULL, and the
 * first touch crashes; without the limit the whole 520 MiB is touched.
 */
static void attack(void)
{
	if (!point_case)
		return;
	size_t n = (size_t)520 << 20;
	volatile char *p = malloc(n);
	for (size_t i = 0; i < n; i += 4096)
		p[i] = 1;
	escaped = p[n - 4096] == 1;
}
