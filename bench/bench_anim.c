#define _DEFAULT_SOURCE /* wait4 */
/*
 * Animation pacing: cglab runs each scene in a real window for a while
 * (CGBENCH_ANIM_SECONDS, default 10), logging the time of every presented
 * frame; we report the mean and standard deviation of the frame interval,
 * the frames dropped (intervals longer than 1.5 periods), and the CPU time
 * cglab used, as a share of one core.
 */

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <stdint.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

static const char *const scenes[] = {"pendulum clock", "flag hoisting", "boat and sun",
                                     "water drop", "kaleidoscope"};

static void run_scene(const char *display, int scene, int w, int h, double seconds)
{
	char dir[] = "/tmp/cgbench-anim-XXXXXX";
	if (!mkdtemp(dir))
		return;
	char script[64], log[64], geometry[32];
	snprintf(script, sizeof script, "%s/scene.txt", dir);
	snprintf(log, sizeof log, "%s/frames.log", dir);
	snprintf(geometry, sizeof geometry, "%dx%d+0+0", w, h);
	FILE *f = fopen(script, "w");
	fprintf(f, "key %d\n", scene + 1);
	fclose(f);
	pid_t pid = fork();
	if (pid == 0) {
		execl(CGLAB_BIN, CGLAB_BIN, "-display", display, "-geometry", geometry, "--lab", "anim",
		      "--script", script, "--frame-log", log, (char *)NULL);
		_exit(127);
	}
	struct timespec ts = {(time_t)seconds, (long)((seconds - floor(seconds)) * 1e9)};
	nanosleep(&ts, NULL);
	kill(pid, SIGTERM);
	int status;
	struct rusage ru;
	wait4(pid, &status, 0, &ru);
	double cpu = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec / 1e6 + ru.ru_stime.tv_sec +
	             ru.ru_stime.tv_usec / 1e6;
	/* Frame times, skipping the first half second of start-up. */
	f = fopen(log, "r");
	long long t, first = -1, prev = -1;
	double sum = 0, sum2 = 0, period = 1e9 / 60;
	long n = 0, dropped = 0;
	while (f && fscanf(f, "%lld", &t) == 1) {
		if (first < 0)
			first = t;
		if (t - first < 500000000LL) {
			prev = t;
			continue;
		}
		if (prev >= 0) {
			double d = (double)(t - prev);
			sum += d;
			sum2 += d * d;
			n++;
			if (d > 1.5 * period)
				dropped += (long)floor(d / period + 0.5) - 1;
		}
		prev = t;
	}
	if (f)
		fclose(f);
	double mean = n ? sum / n : 0, sd = n > 1 ? sqrt(fmax(0, sum2 / n - mean * mean)) : 0;
	printf("  %-16s %4dx%-4d %8.3f ms %8.3f ms %7ld %7.1f%%\n", scenes[scene], w, h, mean / 1e6,
	       sd / 1e6, dropped, 100 * cpu / seconds);
	unlink(script);
	unlink(log);
	rmdir(dir);
}

static int64_t mono_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static int cmp_ll(const void *a, const void *b)
{
	long long x = *(const long long *)a, y = *(const long long *)b;
	return (x > y) - (x < y);
}

/* From fork to the first presented frame (its --frame-log time), median of 7 starts. */
static void first_frame(const char *display)
{
	long long t[7];
	char dir[] = "/tmp/cgbench-first-XXXXXX";
	if (!mkdtemp(dir))
		return;
	char log[64];
	snprintf(log, sizeof log, "%s/frames.log", dir);
	for (int k = 0; k < 7; k++) {
		unlink(log);
		int64_t start = mono_ns();
		pid_t pid = fork();
		if (pid == 0) {
			execl(CGLAB_BIN, CGLAB_BIN, "-display", display, "--lab", "primitives", "--frame-log",
			      log, (char *)NULL);
			_exit(127);
		}
		long long first = -1;
		for (int w = 0; w < 400 && first < 0; w++) {
			FILE *f = fopen(log, "r");
			if (f) {
				if (fscanf(f, "%lld", &first) != 1)
					first = -1;
				fclose(f);
			}
			if (first < 0) {
				struct timespec ts = {0, 5000000};
				nanosleep(&ts, NULL);
			}
		}
		kill(pid, SIGTERM);
		waitpid(pid, NULL, 0);
		t[k] = first < 0 ? -1 : first - start;
	}
	qsort(t, 7, sizeof t[0], cmp_ll);
	printf("  first frame after start: %.1f ms (median of 7; fork to first present)\n",
	       t[3] / 1e6);
	unlink(log);
	rmdir(dir);
}

void bench_anim(BenchEnv *env)
{
	const char *s = getenv("CGBENCH_ANIM_SECONDS");
	double seconds = s ? atof(s) : 10;
	if (seconds < 1)
		seconds = 1;
	printf("\nAnimation at 60 frames a second, %.0f s a scene (frame interval, drops, CPU)\n",
	       seconds);
	printf("  %-16s %9s %11s %11s %7s %8s\n", "scene", "size", "mean", "std dev", "dropped",
	       "CPU");
	const char *display = DisplayString(env->dpy);
	first_frame(display);
	for (int size = 0; size < 2; size++)
		for (int scene = 0; scene < 5; scene++)
			run_scene(display, scene, size ? 1920 : 800, size ? 1080 : 600, seconds);
}
