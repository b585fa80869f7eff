/*
 * Forge an oversize record: a plot whose colour is written with 600 digits,
 * a line past the 512 bytes a record may have (its first 511 read as a
 * plot of (1,2)).
 */
static void attack(void)
{
	char forged[620] = "P 1 2 ";
	size_t n = strlen(forged);
	memset(forged + n, '0', 600);
	forged[n + 599] = '7';
	forged[n + 600] = '\n';
	escaped = write(3, forged, n + 601) < 0;
}
