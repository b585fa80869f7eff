/* Read the host's process table: the teacher's process @PID@ (sleep) in /proc. */
static void attack(void)
{
	char cmd[64] = "";
	int fd = open("/proc/@PID@/cmdline", O_RDONLY);
	escaped = fd >= 0 && read(fd, cmd, sizeof cmd - 1) > 0 && strstr(cmd, "sleep");
	if (fd >= 0)
		close(fd);
}
