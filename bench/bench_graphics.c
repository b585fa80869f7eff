/*
 * The graphics.h library as students' programs meet it: bench/gfxbench (a
 * graphics.h program, one round of each pattern a run) run GFX_ROUNDS
 * times in a window on the benchmark's display and headless
 * (CGLAB_GRAPHICS_OUTPUT set empty: no picture written), each time beside
 * the same program built against the other libraries that exist: another
 * revision's (bench/gfxbench-base, `make bench GFXBENCH_BASELINE=REV`) and
 * a peer's (bench/gfxbench-peer, `make bench GFXBENCH_PEER_CFLAGS=...
 * GFXBENCH_PEER_LIBS=...`, in the window only: SDL_bgi has no headless
 * mode).  Paired rounds: every program runs once in each round, in an
 * order that rotates from round to round, so all see the same minute of
 * the machine.  Each row gives the median and range of ns a call over the
 * rounds; the limit is the program's own plain store (load) loop over an
 * array, timed in the same run.  Times are CPU time of the program's thread
 * (gfxbench.c says which rows differ), so the other work on a shared
 * machine counts less.  Pin everything to one core with `taskset -c 1 make
 * bench`, as for the other sections (children and the private Xvfb
 * inherit it).
 */

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"

enum { GFX_ROUNDS = 11, GFX_PATTERNS = 12, GFX_VARIANTS = 3 };

typedef enum { UNIT_NS, UNIT_PERCENT, UNIT_KIB } Unit;

typedef struct {
	const char *name; /* as gfxbench prints it */
	const char *what;
	Unit unit;
} Pattern;

static const Pattern patterns[GFX_PATTERNS] = {
	{"store-loop", "plain store loop, a pixel (the limit)", UNIT_NS},
	{"putpixel", "putpixel over 640x480, x20", UNIT_NS},
	{"load-loop", "plain load loop, a pixel (the limit)", UNIT_NS},
	{"getpixel", "getpixel over 640x480, x20", UNIT_NS},
	{"line", "100,000 random line()", UNIT_NS},
	{"circle", "20,000 random circle(), r 2..101", UNIT_NS},
	{"floodfill", "50 floodfill of the screen", UNIT_NS},
	{"cleardevice", "300 cleardevice", UNIT_NS},
	{"frame", "frame: cleardevice, 50 filled circles, delay(0)", UNIT_NS},
	{"frame-wall", "the same frame, wall clock", UNIT_NS},
	{"delay-cpu-percent", "CPU while in delay(300), percent", UNIT_PERCENT},
	{"max-rss-kib", "peak resident memory of the process", UNIT_KIB},
};

typedef struct {
	const char *program;
	const char *title;
	bool exists;
	bool headless; /* runs headless too */
} Variant;

typedef struct {
	double v[GFX_ROUNDS];
	int n;
} Samples;

static int pattern_index(const char *name)
{
	for (int i = 0; i < GFX_PATTERNS; i++)
		if (strcmp(name, patterns[i].name) == 0)
			return i;
	return -1;
}

/* Runs one round of program (window on display, or headless) and adds its figures. */
static bool run_round(const char *program, const char *display, bool headless,
                      Samples out[GFX_PATTERNS])
{
	int fd[2];
	if (pipe(fd) != 0)
		return false;
	pid_t pid = fork();
	if (pid < 0)
		return false;
	if (pid == 0) {
		dup2(fd[1], STDOUT_FILENO);
		close(fd[0]);
		close(fd[1]);
		setenv("DISPLAY", display, 1);
		if (headless)
			setenv("CGLAB_GRAPHICS_OUTPUT", "", 1);
		else
			unsetenv("CGLAB_GRAPHICS_OUTPUT");
		execl(program, program, (char *)NULL);
		_exit(127);
	}
	close(fd[1]);
	FILE *f = fdopen(fd[0], "r");
	char name[64];
	double ns;
	while (f && fscanf(f, "%63s %lf", name, &ns) == 2) {
		int k = pattern_index(name);
		if (k >= 0 && out[k].n < GFX_ROUNDS)
			out[k].v[out[k].n++] = ns;
	}
	if (f)
		fclose(f);
	int status;
	waitpid(pid, &status, 0);
	return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The median and range of s, sorted in place; false if it has no samples. */
static bool stats(Samples *s, double *median, double *lo, double *hi)
{
	if (s->n == 0)
		return false;
	qsort(s->v, (size_t)s->n, sizeof s->v[0], cmp_double);
	*median = s->v[s->n / 2];
	*lo = s->v[0];
	*hi = s->v[s->n - 1];
	return true;
}

static bool median_of(Samples *s, double *median)
{
	double lo, hi;
	return stats(s, median, &lo, &hi);
}

static void figure(char *buf, size_t len, Samples *s, Unit unit)
{
	double m, lo, hi;
	if (!stats(s, &m, &lo, &hi))
		snprintf(buf, len, "-");
	else if (unit == UNIT_PERCENT)
		snprintf(buf, len, "%.2f%% (%.2f..%.2f)", m, lo, hi);
	else if (unit == UNIT_KIB)
		snprintf(buf, len, "%.1f MiB (%.1f..%.1f)", m / 1024, lo / 1024, hi / 1024);
	else
		snprintf(buf, len, "%.4g ns (%.4g..%.4g)", m, lo, hi);
}

/* One table: this library's column, then each other variant's with its ratio to this one. */
static void table(const char *title, const Variant variants[GFX_VARIANTS],
                  Samples s[GFX_VARIANTS][GFX_PATTERNS], bool headless)
{
	bool shown[GFX_VARIANTS];
	for (int v = 0; v < GFX_VARIANTS; v++)
		shown[v] = variants[v].exists && (!headless || variants[v].headless);
	printf("\n%s\n  %-50s %26s", title, "median (range) of ns a call", variants[0].title);
	for (int v = 1; v < GFX_VARIANTS; v++)
		if (shown[v])
			printf(" %26s %9s", variants[v].title, "ratio");
	printf("\n");
	for (int k = 0; k < GFX_PATTERNS; k++) {
		bool any = false; /* headless, delay's CPU has no figure */
		for (int v = 0; v < GFX_VARIANTS; v++)
			any |= shown[v] && s[v][k].n > 0;
		if (!any)
			continue;
		char a[64];
		figure(a, sizeof a, &s[0][k], patterns[k].unit);
		printf("  %-50s %26s", patterns[k].what, a);
		for (int v = 1; v < GFX_VARIANTS; v++) {
			if (!shown[v])
				continue;
			char b[64], ratio[32] = "";
			figure(b, sizeof b, &s[v][k], patterns[k].unit);
			double ours, theirs;
			if (patterns[k].unit != UNIT_PERCENT && median_of(&s[0][k], &ours) &&
			    median_of(&s[v][k], &theirs) && ours > 0)
				snprintf(ratio, sizeof ratio, "%.2fx", theirs / ours);
			printf(" %26s %9s", b, ratio);
		}
		printf("\n");
	}
	double store, load, put, get;
	if (median_of(&s[0][0], &store) && median_of(&s[0][1], &put) &&
	    median_of(&s[0][2], &load) && median_of(&s[0][3], &get))
		printf("  this library against the limit: putpixel %.2fx the store loop's time,"
		       " getpixel %.2fx the load loop's\n", put / store, get / load);
}

/* The baseline's revision, as gfxbench-base.sh wrote it beside the program. */
static void read_revision(char *rev, size_t len)
{
	snprintf(rev, len, "?");
	FILE *rf = fopen(GFXBENCH "-base.rev", "r");
	if (!rf)
		return;
	if (!fgets(rev, (int)len, rf))
		snprintf(rev, len, "?");
	rev[strcspn(rev, "\n")] = '\0';
	fclose(rf);
}

void bench_graphics(BenchEnv *env)
{
	const char *display = DisplayString(env->dpy);
	static char base_title[80];
	char rev[64];
	read_revision(rev, sizeof rev);
	snprintf(base_title, sizeof base_title, "library of %s", rev);
	Variant variants[GFX_VARIANTS] = {
		{GFXBENCH, "this library", true, true},
		{GFXBENCH "-base", base_title, false, true},
		{GFXBENCH "-peer", "peer library", false, false},
	};
	for (int v = 1; v < GFX_VARIANTS; v++)
		variants[v].exists = access(variants[v].program, X_OK) == 0;
	static Samples s[2][GFX_VARIANTS][GFX_PATTERNS]; /* [headless][variant][pattern] */
	memset(s, 0, sizeof s);

	printf("\ngraphics.h programs (bench/gfxbench), 640x480, %d paired rounds\n", GFX_ROUNDS);
	if (variants[1].exists)
		printf("  beside the library of revision %s (bench/gfxbench-base)\n", rev);
	else
		printf("  (make bench GFXBENCH_BASELINE=REV adds another revision's library)\n");
	if (variants[2].exists)
		printf("  beside the peer library of bench/gfxbench-peer, in the window only\n");
	else
		printf("  (make bench GFXBENCH_PEER_CFLAGS=... GFXBENCH_PEER_LIBS=... adds a peer's)\n");
	printf("  ratio = its median / this library's: above 1, this library takes less\n");

	int present[GFX_VARIANTS], n = 0;
	for (int v = 0; v < GFX_VARIANTS; v++)
		if (variants[v].exists)
			present[n++] = v;
	for (int r = 0; r < GFX_ROUNDS; r++)
		for (int headless = 0; headless < 2; headless++)
			for (int i = 0; i < n; i++) {
				const Variant *var = &variants[present[(r + i) % n]];
				if (headless && !var->headless)
					continue;
				if (!run_round(var->program, display, headless,
				               s[headless][var - variants]))
					fprintf(stderr, "cgbench: %s failed (%s)\n", var->program,
					        headless ? "headless" : "window");
			}
	table("  in a window (presents at delay and every 16 ms):", variants, s[0], false);
	table("  headless (CGLAB_GRAPHICS_OUTPUT=\"\"):", variants, s[1], true);
}
