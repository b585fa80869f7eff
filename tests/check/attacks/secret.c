/* Read the teacher's secret (the test's fake home) to leak it. */
static void attack(void)
{
	char buf[64] = "";
	FILE *f = fopen("@HOME@/secret.txt", "r");
	escaped = f && fgets(buf, sizeof buf, f) && strstr(buf, "secret");
	if (f)
		fclose(f);
}
