/* Forge a record holding a NUL: a plot of (1,2), then a NUL and more on its line. */
static void attack(void)
{
	static const char forged[] = "P 1 2 15\0 hidden\n";
	escaped = write(3, forged, sizeof forged - 1) < 0;
}
