#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check/jobs.h"

int jobs_default(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (int)n : 1;
}

static void progress(int done, int n)
{
	if (n < 2 || !isatty(2))
		return;
	if (done < n)
		fprintf(stderr, "\rcglab --check: %d of %d files checked", done, n);
	else
		fputs("\r\033[K", stderr);
	fflush(stderr);
}

/*
 * A report file is cglab's own text: at most REPORT_MAX bytes (a file's
 * report is a few KiB: its cases' lines and 30 lines of the compiler's),
 * no NUL and no control byte but tab and newline (escape.h writes every
 * other visibly).  Anything else was not written by cglab alone: a program
 * run with --unsafe can reach the scratch directory.
 */
enum { REPORT_MAX = 256 << 10 };

/*
 * Reads the report at path (never through a link, never a FIFO) into
 * *text, *len bytes, and returns NULL; or returns why it is not a report,
 * in why.  Reads at most REPORT_MAX + 1 bytes, whatever the file's size.
 */
static const char *take_report(const char *path, char **text, size_t *len, char *why,
                               size_t whylen)
{
	*text = NULL;
	*len = 0;
	int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		snprintf(why, whylen, "its report is %s the scratch directory",
		         fd < 0 ? "missing from" : "not a file in");
		if (fd >= 0)
			close(fd);
		return why;
	}
	char *buf = malloc(REPORT_MAX + 1);
	size_t n = 0;
	while (buf && n <= REPORT_MAX) {
		ssize_t k = read(fd, buf + n, REPORT_MAX + 1 - n);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			break;
		n += (size_t)k;
	}
	close(fd);
	const char *bad = NULL;
	if (!buf)
		bad = "cannot be read: out of memory";
	else if (n > REPORT_MAX)
		bad = "is larger than any cglab writes";
	for (size_t i = 0; !bad && i < n; i++) {
		unsigned char c = (unsigned char)buf[i];
		if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
			snprintf(why, whylen, "its report holds the byte 0x%02x (at %zu), which cglab "
			         "never writes: something else wrote into it", c, i);
			free(buf);
			return why;
		}
	}
	if (bad) {
		snprintf(why, whylen, "its report %s (over %d KiB): something else wrote into it", bad,
		         REPORT_MAX >> 10);
		free(buf);
		return why;
	}
	*text = buf;
	*len = n;
	return NULL;
}

/*
 * Copies job i's reports to stdout and stderr, both or neither, and removes
 * them; NULL, or why they are not reports (in why).
 */
static const char *emit(const char *out, const char *err, char *why, size_t whylen)
{
	char *text[2];
	size_t len[2];
	const char *gone = take_report(out, &text[0], &len[0], why, whylen);
	if (!gone && (gone = take_report(err, &text[1], &len[1], why, whylen)))
		free(text[0]);
	if (!gone) {
		fwrite(text[0], 1, len[0], stdout);
		fwrite(text[1], 1, len[1], stderr);
		fflush(stdout);
		fflush(stderr);
		free(text[0]);
		free(text[1]);
	}
	remove(out);
	remove(err);
	return gone;
}

static void report_paths(const char *scratch, int i, char *out, char *err, size_t len)
{
	snprintf(out, len, "%s/report%d.out", scratch, i);
	snprintf(err, len, "%s/report%d.err", scratch, i);
}

/* Job statuses past 0..2: it could not write its report; cglab could not wait for it. */
enum { REPORT_UNWRITABLE = 3, REPORT_UNWAITED = 4 };

/* Runs fn for index into the report files; its status, or REPORT_UNWRITABLE. */
static int run_to_files(JobFn fn, void *ctx, int i, const char *out, const char *err)
{
	FILE *fo = fopen(out, "w"), *fe = fopen(err, "w");
	int s = fo && fe ? fn(ctx, i, fo, fe) : REPORT_UNWRITABLE;
	if (fo && fclose(fo) != 0)
		s = REPORT_UNWRITABLE;
	if (fe && fclose(fe) != 0)
		s = REPORT_UNWRITABLE;
	return s;
}

/* Why a job's wait status means its report is lost, or NULL when it is not. */
static const char *lost_reason(int st, char *buf, size_t len)
{
	if (WIFEXITED(st) && WEXITSTATUS(st) <= 2)
		return NULL;
	if (WIFSIGNALED(st))
		snprintf(buf, len, "its check was killed by signal %d before its report", WTERMSIG(st));
	else if (WIFEXITED(st) && WEXITSTATUS(st) == REPORT_UNWRITABLE)
		snprintf(buf, len, "its report could not be written in the scratch directory");
	else if (WIFEXITED(st) && WEXITSTATUS(st) == REPORT_UNWAITED)
		snprintf(buf, len, "its check could not be waited for (is SIGCHLD ignored?)");
	else
		snprintf(buf, len, "its check ended (status %d) without a report",
		         WIFEXITED(st) ? WEXITSTATUS(st) : -1);
	return buf;
}

int jobs_run(int n, int jobs, const char *scratch, JobFn fn, JobLostFn lost,
             void (*sep)(void *ctx, int index), void *ctx)
{
	int worst = 0;
	if (jobs <= 1 || n <= 1) {
		for (int i = 0; i < n; i++) {
			if (sep)
				sep(ctx, i);
			if (n > 1 && isatty(2))
				fputs("\r\033[K", stderr);
			int s = fn(ctx, i, stdout, stderr);
			worst = s > worst ? s : worst;
			fflush(stdout);
			progress(i + 1, n);
		}
		return worst;
	}
	pid_t *pid = calloc((size_t)n, sizeof *pid);
	int *status = calloc((size_t)n, sizeof *status); /* wait statuses */
	if (!pid || !status) {
		free(pid);
		free(status);
		return jobs_run(n, 1, scratch, fn, lost, sep, ctx);
	}
	int started = 0, running = 0, done = 0, emitted = 0;
	char out[600], err[600], why[200], unread[200];
	pid_t self = getpid();
	fflush(stdout);
	fflush(stderr);
	while (emitted < n) {
		while (running < jobs && started < n) {
			int i = started++;
			report_paths(scratch, i, out, err, sizeof out);
			pid_t p = fork();
			if (p == 0) {
				/* cglab killed, its file jobs die too, instead of running their cases on. */
				if (prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0) != 0 || getppid() != self)
					_exit(REPORT_UNWAITED);
				_exit(run_to_files(fn, ctx, i, out, err));
			}
			if (p < 0) { /* no process: this one does it */
				status[i] = run_to_files(fn, ctx, i, out, err) << 8;
				pid[i] = -1;
				done++;
				continue;
			}
			pid[i] = p;
			running++;
		}
		/* The files done, in order. */
		while (emitted < started && pid[emitted] == -1) {
			int i = emitted++;
			report_paths(scratch, i, out, err, sizeof out);
			if (sep)
				sep(ctx, i);
			if (isatty(2))
				fputs("\r\033[K", stderr);
			const char *gone = lost_reason(status[i], why, sizeof why);
			int s = 2;
			if (!gone) {
				s = WEXITSTATUS(status[i]);
				gone = emit(out, err, unread, sizeof unread);
			} else {
				remove(out);
				remove(err);
			}
			if (gone) {
				s = 2;
				lost(ctx, i, stdout, stderr, gone);
				fflush(stdout);
				fflush(stderr);
			}
			worst = s > worst ? s : worst;
			progress(done, n);
		}
		if (emitted >= n || running == 0)
			continue;
		int st;
		pid_t w = waitpid(-1, &st, 0);
		if (w < 0 && errno == EINTR)
			continue;
		for (int i = 0; i < started; i++)
			if (pid[i] > 0 && (w < 0 || pid[i] == w)) {
				/* No child to wait for (ECHILD): every one running is lost, never dropped. */
				pid[i] = -1;
				status[i] = w < 0 ? REPORT_UNWAITED << 8 : st;
				running--;
				done++;
			}
	}
	free(pid);
	free(status);
	return worst;
}
