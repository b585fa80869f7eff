/*
 * cglab: parse the options, then run one frontend: the X11 window, the
 * headless renderer, the headless trace tables, or the checker of students'
 * programs.
 */

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/iopaths.h"
#include "app/options.h"
#include "check/check.h"
#include "config.h"
#include "headless/exercise.h"
#include "headless/sheet.h"
#include "headless/render.h"
#include "headless/trace.h"
#include "ui/runview.h"
#include "labs/lab.h"
#include "x11/x11.h"

/*
 * cglab --check: the checker, then with --show the window on its first
 * failing case; the status is the checker's, or 2 when the window cannot
 * be shown.
 */
static int check(char *program, int argc, char **argv)
{
	StudentRun *run = NULL;
	int status = check_main(argc, argv, &run);
	if (!run)
		return status;
	Options o;
	char err[256], *none[] = {program, NULL};
	if (!options_parse(1, none, &o, err, sizeof err)) {
		fprintf(stderr, "cglab: %s\n", err);
		studentrun_free(run);
		return 2;
	}
	o.show = run;
	int shown = x11_run(&o);
	studentrun_free(run);
	return shown ? 2 : status; /* no window (no display there): as bad usage */
}

/*
 * cglab --exercise: headless, or the window on the task with the window
 * options that followed it.
 */
static int exercise(int argc, char **argv)
{
	char **rest = malloc(((size_t)argc + 1) * sizeof *rest);
	if (!rest) {
		fprintf(stderr, "cglab: out of memory\n");
		return 1;
	}
	ExerciseWindow w = {.argv = rest};
	rest[0] = argv[0];
	int status = exercise_run(argc - 2, argv + 2, &w);
	Options o;
	char err[256];
	if (w.open) {
		rest[w.argc] = NULL;
		status = 2;
		if (!options_parse(w.argc, rest, &o, err, sizeof err))
			fprintf(stderr, "cglab: %s\n", err);
		else if (o.mode != MODE_WINDOW || o.lab)
			fprintf(stderr, "cglab: --exercise ALGO --seed N opens the window on the task's "
			                "lab; --lab and the headless options do not go with it\n");
		else if (!io_paths_check(&o, err, sizeof err))
			fprintf(stderr, "cglab: %s\n", err);
		else {
			o.argc = argc; /* WM_COMMAND: the whole command line */
			o.argv = argv;
			o.exercise = w.algo;
			o.exercise_seed = w.seed;
			status = x11_run(&o);
		}
	}
	free(rest);
	return status;
}

static int list_labs(void)
{
	for (size_t i = 0; i < lab_count(); i++) {
		const Lab *l = lab_at(i);
		printf("%d  %-12s %s\n", l->number, l->name, l->summary);
	}
	return 0;
}

/*
 * What was written to standard output must have reached it: a full disk or
 * a closed pipe behind --help, --version, --list or a trace is a failure
 * (status 1, said on stderr), not a silent success.
 */
static int flushed(int status)
{
	if ((fflush(stdout) != 0 || ferror(stdout)) && status == 0) {
		fprintf(stderr, "cglab: cannot write the standard output: %s\n", strerror(errno));
		return 1;
	}
	return status; /* a failure already reported stands */
}

int main(int argc, char **argv)
{
	/* --check takes its own arguments (src/check/check.h). */
	if (argc >= 2 && !strcmp(argv[1], "--check"))
		return check(argv[0], argc - 2, argv + 2);
	/* So does --exercise (src/headless/exercise.h), which may open the window. */
	if (argc >= 2 && !strcmp(argv[1], "--exercise"))
		return exercise(argc, argv);
	/* And --exercise-sheet (src/headless/sheet.h). */
	if (argc >= 2 && !strcmp(argv[1], "--exercise-sheet"))
		return exercise_sheet_run(argc - 2, argv + 2);
	Options o;
	char err[256];
	if (!options_parse(argc, argv, &o, err, sizeof err)) {
		fprintf(stderr, "cglab: %s\n", err);
		return 2;
	}
	if ((o.mode == MODE_RENDER || o.mode == MODE_WINDOW) && !io_paths_check(&o, err, sizeof err)) {
		fprintf(stderr, "cglab: %s\n", err);
		return 2;
	}
	switch (o.mode) {
	case MODE_HELP:
		fputs(options_usage, stdout);
		return flushed(0);
	case MODE_VERSION:
		printf("%s %s\n", PACKAGE_NAME, PACKAGE_VERSION);
		return flushed(0);
	case MODE_LIST:
		return flushed(list_labs());
	case MODE_TRACE:
		return flushed(trace_run(o.trace_argc, o.trace_argv));
	case MODE_RENDER:
		/* A file-size limit reached (a full quota, ulimit -f) is a write error to
		 * report, not a signal that kills us mid-file. */
		signal(SIGXFSZ, SIG_IGN);
		/* Likewise a reader of -o - that goes away: say so, do not die silently. */
		signal(SIGPIPE, SIG_IGN);
		return render_run(&o);
	case MODE_WINDOW:
		if (o.lab && !lab_find(o.lab)) {
			fprintf(stderr, "cglab: unknown lab '%s' (cglab --list shows them)\n", o.lab);
			return 2;
		}
		return x11_run(&o);
	}
	return 2;
}
