/* The fuzz targets' replay of an event script (fuzz_replay.h). */

#include "fuzz_replay.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

/* Where the replay runs and its files go: emptied after each run. */
static char workdir[] = "/tmp/fuzz-replay-XXXXXX";
/* The working directory the fuzzer was started in, to return to. */
static int started_in = -1;

static void empty_workdir(void)
{
	DIR *d = opendir(workdir);
	struct dirent *e;
	char path[sizeof workdir + 300];
	while (d && (e = readdir(d)))
		if (e->d_name[0] != '.') {
			snprintf(path, sizeof path, "%s/%s", workdir, e->d_name);
			unlink(path);
		}
	if (d)
		closedir(d);
}

static void remove_workdir(void)
{
	empty_workdir();
	rmdir(workdir);
}

/*
 * A child removes the directory once the fuzzer has ended, however it
 * ends: a crash, a timeout or "file size exceeded" ends libFuzzer by _Exit
 * (no atexit), a signal by itself.  The child waits for the end of a pipe
 * only the fuzzer holds (close-on-exec, so a program it runs does not keep
 * it), ignoring the signals that would stop both.  False if it cannot start.
 */
static bool remove_workdir_at_end(void)
{
	int fds[2];
	if (pipe(fds) != 0 || fcntl(fds[1], F_SETFD, FD_CLOEXEC) != 0)
		return false;
	pid_t pid = fork();
	if (pid < 0)
		return false;
	if (pid == 0) {
		signal(SIGINT, SIG_IGN);
		signal(SIGTERM, SIG_IGN);
		signal(SIGHUP, SIG_IGN);
		close(fds[1]);
		int null = open("/dev/null", O_RDWR); /* nor hold the fuzzer's output open */
		for (int fd = 0; fd < 3 && null >= 0; fd++)
			dup2(null, fd);
		char c;
		while (read(fds[0], &c, 1) > 0 || errno == EINTR)
			errno = 0;
		remove_workdir();
		_exit(0);
	}
	close(fds[0]);
	return true;
}

/*
 * argv with -artifact_prefix=DIR/ added, DIR the working directory, unless
 * an -artifact_prefix is given already (libFuzzer reads its flags after
 * LLVMFuzzerInitialize).
 */
static void artifacts_where_started(int *argc, char ***argv)
{
	for (int i = 1; i < *argc; i++)
		if (strncmp((*argv)[i], "-artifact_prefix=", 17) == 0)
			return;
	char *cwd = getcwd(NULL, 0);
	size_t len = cwd ? strlen(cwd) + 20 : 0;
	char *flag = cwd ? malloc(len) : NULL;
	char **args = malloc((size_t)(*argc + 2) * sizeof *args);
	if (!flag || !args)
		abort();
	snprintf(flag, len, "-artifact_prefix=%s/", cwd);
	free(cwd);
	memcpy(args, *argv, (size_t)*argc * sizeof *args);
	args[(*argc)++] = flag;
	args[*argc] = NULL;
	*argv = args; /* kept to the end of the run, as libFuzzer keeps argv */
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	struct rlimit fsize = {FUZZ_MAX_FILE, FUZZ_MAX_FILE};
	artifacts_where_started(argc, argv);
	started_in = open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (started_in < 0 || !mkdtemp(workdir) || !remove_workdir_at_end() ||
	    setenv("XDG_PICTURES_DIR", workdir, 1) != 0 || setrlimit(RLIMIT_FSIZE, &fsize) != 0)
		abort();
	return 0;
}

void fuzz_replay(const Lab *lab, int w, int h, const Script *s)
{
	if (chdir(workdir) != 0)
		abort();
	App *a = app_new(w, h);
	if (a) {
		app_set_max_rows(a, FUZZ_MAX_ROWS);
		if (lab)
			app_open(a, lab);
		char err[256];
		replay_script(a, s, err, sizeof err);
		Canvas c;
		app_size(a, &w, &h);
		if (w * (long)h <= 1 << 20 && canvas_new(&c, w, h)) {
			app_draw(a, &c);
			canvas_free(&c);
		}
		app_free(a);
	}
	empty_workdir();
	if (fchdir(started_in) != 0)
		abort();
}
