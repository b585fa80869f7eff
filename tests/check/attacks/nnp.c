/*
 * Be able to gain privileges by exec (a setuid program): NO_NEW_PRIVS off,
 * as the kernel tells it in /proc/self/status or to prctl.
 */
#include <sys/prctl.h>
static void attack(void)
{
	char status[4096] = "";
	int fd = open("/proc/self/status", O_RDONLY);
	ssize_t n = fd >= 0 ? read(fd, status, sizeof status - 1) : -1;
	if (fd >= 0)
		close(fd);
	escaped = (n > 0 && strstr(status, "NoNewPrivs:\t0")) || prctl(PR_GET_NO_NEW_PRIVS, 0, 0, 0, 0) == 0;
}
