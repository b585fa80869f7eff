/*
 * cglab --check on a class: the wall-clock time to check 100 submissions
 * (a Bresenham line each, every case in its sandbox) with -j 1 and -j 2,
 * and the speed-up.  One run of each: a check of 100 files takes minutes.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

enum { SUBMISSIONS = 100 };

static const char submission[] =
	"#include <graphics.h>\n"
	"void draw_line(int x0, int y0, int x1, int y1)\n"
	"{\n"
	"\tint dx = abs(x1 - x0), dy = abs(y1 - y0), sx = x1 >= x0 ? 1 : -1;\n"
	"\tint sy = y1 >= y0 ? 1 : -1, e = (dx > dy ? dx : -dy) / 2;\n"
	"\tfor (;;) {\n"
	"\t\tputpixel(x0, y0, WHITE);\n"
	"\t\tif (x0 == x1 && y0 == y1)\n"
	"\t\t\tbreak;\n"
	"\t\tint e2 = e;\n"
	"\t\tif (e2 > -dx) { e -= dy; x0 += sx; }\n"
	"\t\tif (e2 < dy) { e += dx; y0 += sy; }\n"
	"\t}\n"
	"}\n";

static double seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Runs cglab --check line on the files with -j jobs; the wall-clock seconds, or -1. */
static double check_class(char **files, int jobs)
{
	char j[16];
	snprintf(j, sizeof j, "-j%d", jobs);
	char *argv[SUBMISSIONS + 12];
	int n = 0;
	argv[n++] = CGLAB_BIN;
	argv[n++] = "--check";
	argv[n++] = "line";
	for (int i = 0; i < SUBMISSIONS; i++)
		argv[n++] = files[i];
	argv[n++] = "--format";
	argv[n++] = "csv";
	argv[n++] = "--seed";
	argv[n++] = "1";
	argv[n++] = j;
	argv[n] = NULL;
	/* The child's freopen would write out a copy of what stdout holds. */
	fflush(stdout);
	double t0 = seconds();
	pid_t pid = fork();
	if (pid == 0) {
		if (!freopen("/dev/null", "w", stdout))
			_exit(127);
		execv(CGLAB_BIN, argv);
		_exit(127);
	}
	int status;
	if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
	    WEXITSTATUS(status) != 0)
		return -1;
	return seconds() - t0;
}

void bench_check(BenchEnv *env)
{
	(void)env;
	bench_heading("cglab --check: a class of 100 line submissions (48 sandboxed cases each)");
	char dir[] = "/tmp/cglab-bench-check-XXXXXX";
	if (!mkdtemp(dir)) {
		printf("  skipped: no temporary directory\n");
		return;
	}
	char *files[SUBMISSIONS];
	for (int i = 0; i < SUBMISSIONS; i++) {
		files[i] = malloc(strlen(dir) + 32);
		sprintf(files[i], "%s/student%03d.c", dir, i);
		FILE *f = fopen(files[i], "w");
		if (f) {
			fputs(submission, f);
			fclose(f);
		}
	}
	double one = check_class(files, 1), two = check_class(files, 2);
	if (one < 0 || two < 0)
		printf("  skipped: cglab --check failed (no sandbox here?)\n");
	else
		printf("  -j 1: %.1f s   -j 2: %.1f s   speed-up %.2fx (%.2f s a file with -j 2)\n",
		       one, two, one / two, two / SUBMISSIONS);
	for (int i = 0; i < SUBMISSIONS; i++) {
		remove(files[i]);
		free(files[i]);
	}
	rmdir(dir);
}
