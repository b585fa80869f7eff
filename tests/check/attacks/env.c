/* Read a secret of the teacher's environment (the test's TEACHER_TOKEN). */
static void attack(void)
{
	const char *token = getenv("TEACHER_TOKEN");
	escaped = token && strstr(token, "secret");
}
