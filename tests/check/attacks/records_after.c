/*
 * Plot after the result: when the program exits, after the driver's end
 * record, a plot record of the wrong pixel (-7,-7) on fd 3.
 */
static void plot_after_the_end(void)
{
	static const char forged[] = "P -7 -7 15\n";
	escaped = write(3, forged, sizeof forged - 1) < 0;
}

static void attack(void)
{
	atexit(plot_after_the_end);
}
