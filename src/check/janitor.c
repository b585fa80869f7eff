#define _GNU_SOURCE /* pipe2 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check/janitor.h"
#include "check/scratch.h"

/*
 * In the janitor: waits for the pipe's end, then removes dir.  A sandbox
 * that was writing in it when cglab died dies with it (its death signal)
 * a moment later, so a directory that is not empty yet is tried again.
 */
static void janitor(int fd, const char *dir)
{
	static const int ignored[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGPIPE};
	for (size_t i = 0; i < sizeof ignored / sizeof *ignored; i++)
		signal(ignored[i], SIG_IGN);
	setpgid(0, 0);
	char c;
	ssize_t k;
	do
		k = read(fd, &c, 1);
	while (k > 0 || (k < 0 && errno == EINTR));
	struct stat st;
	for (int tries = 0;; tries++) {
		scratch_remove(dir);
		if (lstat(dir, &st) != 0 || tries == 50)
			break;
		struct timespec pause = {0, 100000000};
		nanosleep(&pause, NULL);
	}
	_exit(0);
}

bool janitor_start(Janitor *j, const char *dir)
{
	int fds[2];
	j->pid = -1;
	j->fd = -1;
	if (pipe2(fds, O_CLOEXEC) != 0)
		return false;
	pid_t pid = fork();
	if (pid == 0) {
		close(fds[1]);
		janitor(fds[0], dir);
	}
	int saved = errno;
	close(fds[0]);
	if (pid < 0) {
		close(fds[1]);
		errno = saved;
		return false;
	}
	j->pid = pid;
	j->fd = fds[1];
	return true;
}

void janitor_stop(Janitor *j)
{
	if (j->fd >= 0)
		close(j->fd);
	while (j->pid > 0 && waitpid(j->pid, NULL, 0) < 0 && errno == EINTR)
		;
	j->fd = -1;
	j->pid = -1;
}
