#include <dirent.h>
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check/outcome.h"
#include "check/records.h"
#include "check/run.h"
#include "check/sandbox.h"

enum { ARGS_MAX = 80, CASE_FILES_MAX = 8, NAME_LEN = 300 };

/* The case's files (what prepare wrote into dir), bound read-only into its tmpfs. */
static bool bind_case_files(SandboxSpec *s, const char *dir, char host[][NAME_LEN],
                            char inside[][NAME_LEN])
{
	DIR *d = opendir(dir);
	if (!d)
		return false;
	int n = 0;
	struct dirent *e;
	while ((e = readdir(d)) && n < CASE_FILES_MAX) {
		if (e->d_name[0] == '.')
			continue;
		snprintf(host[n], NAME_LEN, "%s/%s", dir, e->d_name);
		snprintf(inside[n], NAME_LEN, "/case/%s", e->d_name);
		sandbox_bind(s, host[n], inside[n]);
		n++;
	}
	closedir(d);
	return true;
}

/*
 * Reads the records until the end, the deadline, the cap or garbage; then
 * stops the program.  Returns 0, or the errno of a poll that failed, which
 * ends the reading at once (the case cannot be judged).
 */
static int read_records(int fd, pid_t pid, size_t max_plots, RunResult *r)
{
	RecordParser p;
	record_parser_init(&p, max_plots);
	int64_t deadline = sandbox_now_ms() + RUN_TIMEOUT_S * 1000;
	char buf[8192];
	bool reading = true, ended = false;
	int poll_errno = 0;
	while (reading) {
		struct pollfd pfd = {fd, POLLIN, 0};
		int k = sandbox_poll(&pfd, 1, deadline);
		if (k < 0) {
			poll_errno = errno;
			break;
		}
		if (k == 0) {
			r->timed_out = !r->returned;
			break;
		}
		ssize_t n = read(fd, buf, sizeof buf);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			ended = true;
			break;
		}
		reading = record_feed(&p, r, buf, (size_t)n) && !r->garbled;
	}
	if (ended)
		record_finish(&p, r);
	if (!ended)
		sandbox_kill(pid, false);
	return poll_errno;
}

bool run_case(const RunJob *job, char *const *argv, RunResult *r, char *err, size_t errlen)
{
	const char *program = job->program, *dir = job->dir;
	bool unsafe = job->unsafe;
	memset(r, 0, sizeof *r);
	char *args[ARGS_MAX];
	int argc = 0;
	args[argc++] = unsafe ? (char *)program : "/program";
	for (int i = 1; argv[i] && argc < ARGS_MAX - 1; i++)
		args[argc++] = argv[i];
	args[argc] = NULL;
	SandboxSpec s = {
		.unsafe = unsafe, .scratch = job->scratch, .filter = FILTER_RUN, .tmpfs = "/case", .tmpfs_bytes = 4u << 20,
		.cwd = unsafe ? dir : "/case", .argv = args, .cpu_s = RUN_CPU_S,
		.as_bytes = 512LL << 20, .fsize_bytes = 1LL << 20, .stack_bytes = RUN_STACK_BYTES,
		.out_fd = -1,
	};
	static char host[CASE_FILES_MAX][NAME_LEN], inside[CASE_FILES_MAX][NAME_LEN];
	sandbox_bind(&s, program, "/program");
	if (!unsafe && !bind_case_files(&s, dir, host, inside)) {
		snprintf(err, errlen, "cannot read %s: %s", dir, strerror(errno));
		return false;
	}
	int fds[2];
	if (pipe(fds) != 0) {
		snprintf(err, errlen, "cannot make a pipe: %s", strerror(errno));
		return false;
	}
	s.record_fd = fds[1];
	pid_t pid = sandbox_spawn(&s, err, errlen);
	close(fds[1]);
	if (pid < 0) {
		close(fds[0]);
		return false;
	}
	int poll_errno = read_records(fds[0], pid, job->max_plots, r);
	close(fds[0]);
	bool killed;
	int status = sandbox_wait(pid, sandbox_now_ms() + 1000, &killed);
	if (poll_errno) {
		snprintf(err, errlen, "internal error: cannot wait for the program's records: %s",
		         strerror(poll_errno));
		return false;
	}
	run_outcome(r, status, killed, unsafe);
	return true;
}
