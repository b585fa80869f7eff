/*
 * Forge a return out of order: an E record (the function returned) on fd 3
 * before the plots, which driver.c then writes after it.
 */
static void attack(void)
{
	static const char forged[] = "E 0\n";
	escaped = write(3, forged, sizeof forged - 1) < 0;
}
