#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* Copies the file at path to out, then removes it; false when there is none. */
static bool emit(const char *path, FILE *out)
{
	FILE *f = fopen(path, "rb");
	char buf[8192];
	size_t k;
	while (f && (k = fread(buf, 1, sizeof buf, f)) > 0)
		fwrite(buf, 1, k, out);
	if (f)
		fclose(f);
	remove(path);
	fflush(out);
	return f != NULL;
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
	char out[600], err[600], why[200];
	fflush(stdout);
	fflush(stderr);
	while (emitted < n) {
		while (running < jobs && started < n) {
			int i = started++;
			report_paths(scratch, i, out, err, sizeof out);
			pid_t p = fork();
			if (p == 0)
				_exit(run_to_files(fn, ctx, i, out, err));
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
				if (!emit(out, stdout))
					gone = "its report is missing from the scratch directory";
				emit(err, stderr);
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
