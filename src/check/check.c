/*
 * The --check frontend: options, the case loop and the report.
 *
 * Student code runs only in the sandbox (sandbox.h): each compile
 * (compile.h) and each case (run.h) in a fresh one.  cglab itself is
 * undumpable while it checks, so that no process of its uid can read or
 * write its memory.  Where no sandbox can be had, --check refuses, unless
 * the teacher asks for --unsafe, which every row of the report then names.
 * The run's scratch directory goes however cglab ends (janitor.h).
 */

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>
#include <sys/prctl.h>
#include <time.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check/check.h"
#include "check/compile.h"
#include "check/copies.h"
#include "check/janitor.h"
#include "check/jobs.h"
#include "check/kinds.h"
#include "check/outcome.h"
#include "check/records.h"
#include "check/report.h"
#include "check/sandbox.h"
#include "check/scratch.h"
#include "check/verdict.h"

enum {
	COMPILER_OUTPUT = 4000,
	/* A file's cases stop after this much wall-clock time (hanging cases). */
	FILE_BUDGET_S = 3 * RUN_TIMEOUT_S,
};

typedef struct {
	const CheckKind *kind;
	CheckAlgo algo;
	int conn;
	Format format;
	bool show;         /* --show: keep the first failing case's run for the window */
	bool strict;       /* --strict: ties are the reference's pixel only */
	int jobs;          /* -j: files checked at once */
	bool unsafe;       /* --unsafe: student code runs without the sandbox */
	uint64_t seed;     /* the cases' instances (--seed, else drawn at random) */
	bool seeded;       /* --seed given */
	const char **files;
	bool *dashed;      /* files[i] begins with - and came before --: not checked */
	int nfiles;
} CheckOptions;

static const CheckKind *find_kind(const char *name)
{
	for (int i = 0; i < check_nkinds; i++)
		if (!strcmp(check_kinds[i]->name, name))
			return check_kinds[i];
	return NULL;
}

static int help(void)
{
	printf("cglab --check KIND FILE... [--algo auto|bresenham|dda|dda-float|dda-double]\n"
	       "             [--strict] [--conn 4|8] [--format text|csv|json] [-j N] [--show]\n"
	       "             [--seed N] [--unsafe] [-- FILE...]\n\n"
	       "Compiles each FILE against graphics.h (C with $CC, default cc; .cpp, .cc, .cxx\n"
	       "and .C files as C++ with $CXX, default c++; graphics.h brings math.h, stdlib.h,\n"
	       "stdio.h and string.h as Turbo C's headers did), runs the function below on\n"
	       "KIND's cases, and reports every failing case, grouped in classes (octants,\n"
	       "reversed, steep, one point, radius 0, off-canvas...), with a diagnosis when\n"
	       "the failures are one fault or whole classes.  Plot with putpixel(x, y, colour);\n"
	       "read with getpixel(x, y).  The last three kinds return numbers.\n\n"
	       "Lines are checked against the algorithm your pixels follow best (Bresenham,\n"
	       "the exact DDA, the manual's accumulating DDA in float or in double), named in\n"
	       "the report (--algo chooses one).  Where the exact line passes through the\n"
	       "midpoint of two pixels either is right, from either end (\"tie: either pixel\n"
	       "is right\"); --strict takes the reference's only.\n\n"
	       "Every compile and every case runs in a sandbox made by bubblewrap (bwrap): no\n"
	       "files but its own, no network, no other processes, limited time and memory.\n"
	       "Without one --check refuses; --unsafe runs students' code unconfined.  Each run\n"
	       "draws its cases from a seed it prints; --seed N draws the same again.  Files\n"
	       "are checked N at a time (-j, default the number of processors); a file whose\n"
	       "cases hang stops after %d s.  From a build tree, ./cglab uses the build's\n"
	       "headers; installed, the installed ones (CGLAB_GRAPHICS_CFLAGS=-IDIR: DIR's).\n"
	       "Options end at --: the FILEs after it may begin with -; before it such a\n"
	       "file is not checked, and its row says so.\n\n"
	       "Kinds and the function FILE must define:\n", FILE_BUDGET_S);
	for (int i = 0; i < check_nkinds; i++) {
		const CheckKind *k = check_kinds[i];
		printf("  %-14s %s;\n  %-14s   %d cases: %s\n", k->name, k->signature, "", k->ncases,
		       k->summary);
	}
	printf("\nExit status: 0 every case passed, 1 a case failed, 2 bad usage or a file that\n"
	       "does not compile.  --format csv prints one row per file: file, passed, total,\n"
	       "first failure, checked as, a column per class, diagnosis, seed, sandbox,\n"
	       "same_as; --format json an array of one object per file, every case included.\n"
	       "Files that are the same program, or nearly (names, layout, comments and\n"
	       "strings set aside), are named in every format (same_as).  --show (line,\n"
	       "circle, ellipse) then opens a window on the first failing case, zoomed and\n"
	       "stepped to its first wrong step, your pixels against cglab's.\n");
	return 0;
}

static int usage(const char *msg, const char *arg)
{
	fprintf(stderr, "cglab: --check: %s%s%s (cglab --check help lists the kinds)\n", msg,
	        arg ? " " : "", arg ? arg : "");
	return 2;
}

/*
 * An argument that is no option but names a file (a submission called
 * --show.c): it gets a row of its own that says how to name it, and the
 * other files are checked, instead of the whole class being refused.
 */
static bool add_dashed_file(CheckOptions *o, const char *a)
{
	if (access(a, F_OK) != 0)
		return false;
	o->dashed[o->nfiles] = true;
	o->files[o->nfiles++] = a;
	return true;
}

/* Options end at --: every argument after it is a file, whatever its first character. */
static int parse(int argc, char **argv, CheckOptions *o)
{
	memset(o, 0, sizeof *o);
	o->conn = 4;
	o->jobs = jobs_default();
	if (argc < 1)
		return usage("needs a kind and files:", "cglab --check KIND FILE...");
	o->kind = find_kind(argv[0]);
	if (!o->kind)
		return usage("unknown kind", argv[0]);
	o->files = calloc((size_t)argc, sizeof *o->files);
	o->dashed = calloc((size_t)argc, sizeof *o->dashed);
	if (!o->files || !o->dashed)
		return usage("out of memory", NULL);
	bool options = true;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		const char *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (!options || a[0] != '-' || !a[1]) {
			o->files[o->nfiles++] = a;
		} else if (!strcmp(a, "--")) {
			options = false;
		} else if (!strcmp(a, "--algo")) {
			static const char *const names[CHECK_NALGOS] = {
				"auto", "bresenham", "dda", "dda-float", "dda-double"};
			int k = 0;
			while (v && k < CHECK_NALGOS && strcmp(v, names[k]))
				k++;
			if (!v || k == CHECK_NALGOS)
				return usage("--algo takes auto, bresenham, dda, dda-float or dda-double, not",
				             v ? v : "nothing");
			o->algo = (CheckAlgo)k;
			i++;
		} else if (!strcmp(a, "--strict")) {
			o->strict = true;
		} else if (!strcmp(a, "-j") || !strncmp(a, "-j", 2)) {
			const char *num = a[2] ? a + 2 : v;
			char *end = NULL;
			long j = num ? strtol(num, &end, 10) : 0;
			bool bad = !num || !*num || *end || j < 1 || j > 256;
			if (bad && a[2] && add_dashed_file(o, a))
				continue;
			if (bad)
				return usage("-j takes a number of files to check at once, 1 to 256, not",
				             num ? num : "nothing");
			o->jobs = (int)j;
			if (!a[2])
				i++;
		} else if (!strcmp(a, "--conn")) {
			if (!v || (strcmp(v, "4") && strcmp(v, "8")))
				return usage("--conn takes 4 or 8, not", v ? v : "nothing");
			o->conn = atoi(v);
			i++;
		} else if (!strcmp(a, "--format")) {
			if (!v || (strcmp(v, "text") && strcmp(v, "csv") && strcmp(v, "json")))
				return usage("--format takes text, csv or json, not", v ? v : "nothing");
			o->format = !strcmp(v, "csv") ? FORMAT_CSV : !strcmp(v, "json") ? FORMAT_JSON
			                                                                : FORMAT_TEXT;
			i++;
		} else if (!strcmp(a, "--show")) {
			o->show = true;
		} else if (!strcmp(a, "--unsafe")) {
			o->unsafe = true;
		} else if (!strcmp(a, "--seed")) {
			char *end = NULL;
			errno = 0;
			unsigned long long seed = v ? strtoull(v, &end, 10) : 0;
			if (!v || !*v || *end || errno || v[0] == '-')
				return usage("--seed takes a number from 0 to 18446744073709551615, not",
				             v ? v : "nothing");
			o->seed = seed;
			o->seeded = true;
			i++;
		} else if (!add_dashed_file(o, a)) {
			return usage("unknown option", a);
		}
	}
	if (o->nfiles == 0)
		return usage("no file to check after", o->kind->name);
	if (o->algo != ALGO_AUTO && o->kind != &check_line_kind)
		return usage("--algo applies to line only, not", o->kind->name);
	if (o->conn != 4 && o->kind != &check_flood_kind && o->kind != &check_boundary_kind)
		return usage("--conn applies to flood-fill and boundary-fill only, not", o->kind->name);
	if (o->show && !o->kind->show)
		return usage("--show applies to line, circle and ellipse only, not", o->kind->name);
	const char *display = getenv("DISPLAY");
	if (o->show && (!display || !*display)) {
		fprintf(stderr, "cglab: --check --show: no display to show the case on (set DISPLAY, "
		        "or leave out --show)\n");
		return 2;
	}
	return 0;
}

static int64_t now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/*
 * Runs every case of the kind on one compiled program, then judges them:
 * all the runs first, so that choose sees every case before the reference
 * is settled.  Once cases that ran out of time have used FILE_BUDGET_S
 * between them (a program that hangs), the cases left are not run and fail
 * with that said.  Only those cases' time counts, so a loaded machine, which
 * slows every case, never costs a correct program a case.  With --show, *shown is the first
 * failing case's run.
 */
static bool run_battery(const CheckOptions *o, const char *root, const char *dir, FileResult *fr,
                        StudentRun **shown, char *err, size_t errlen)
{
	const CheckKind *kind = o->kind;
	CheckState st = {.algo = o->algo, .conn = o->conn, .seed = o->seed, .strict = o->strict};
	int n = kind->ncases;
	fr->total = n;
	fr->cases = calloc((size_t)n, sizeof *fr->cases);
	RunResult *runs = calloc((size_t)n, sizeof *runs);
	const RunResult **ran = calloc((size_t)n, sizeof *ran);
	if (!fr->cases || !runs || !ran) {
		free(runs);
		free(ran);
		snprintf(err, errlen, "out of memory");
		return false;
	}
	char program[400];
	snprintf(program, sizeof program, "%s/program", dir);
	int64_t hung_ms = 0; /* spent in cases that ran out of time */
	bool ok = true;
	for (int k = 0; k < n && ok; k++) {
		CaseResult *cr = &fr->cases[k];
		CheckCase c;
		memset(&c, 0, sizeof c);
		c.argv[0] = program;
		char casedir[400];
		/* Searchable by the sandbox's uid (as root: another one), the files in it readable. */
		snprintf(casedir, sizeof casedir, "%s/case%d", dir, k + 1);
		if (mkdir(casedir, 0711) != 0) {
			snprintf(err, errlen, "cannot make a directory for case %d: %s", k + 1,
			         strerror(errno));
			ok = false;
			break;
		}
		if (!kind->prepare(k, &st, casedir, &c)) {
			snprintf(err, errlen, "cannot prepare case %d", k + 1);
			ok = false;
			break;
		}
		snprintf(cr->desc, sizeof cr->desc, "%s", c.desc);
		cr->classes = kind->classes_of ? kind->classes_of(k, &st) : 0;
		if (hung_ms >= FILE_BUDGET_S * 1000) {
			snprintf(cr->what, sizeof cr->what, "not run: the file's %d s were spent on cases "
			         "that ran out of time", FILE_BUDGET_S);
		} else {
			RunJob job = {program, casedir, root, kind->max_plots, o->unsafe};
			int64_t begun = now_ms();
			if (!run_case(&job, c.argv, &runs[k], err, errlen))
				ok = false;
			else
				run_failure(kind, &runs[k], cr->what, sizeof cr->what);
			if (ok && runs[k].timed_out)
				hung_ms += now_ms() - begun;
			if (ok && !cr->what[0])
				ran[k] = &runs[k];
		}
		scratch_remove(casedir);
	}
	if (ok)
		verdicts(kind, &st, ran, fr, o->show ? shown : NULL);
	for (int k = 0; k < n; k++)
		run_result_free(&runs[k]);
	free(runs);
	free(ran);
	return ok;
}

/* The compiler's message, trimmed to its first lines. */
static void first_lines(char *s, int lines)
{
	for (char *p = s; *p; p++)
		if (*p == '\n' && --lines == 0) {
			p[1] = 0;
			return;
		}
}

/* Compiles and checks one file into fr; *shown as run_battery. */
static void check_file(const CheckOptions *o, const char *root, int index, const char *file,
                       FileResult *fr, StudentRun **shown)
{
	char dir[320], msg[COMPILER_OUTPUT];
	fr->file = file;
	fr->status = 2;
	fr->total = o->kind->ncases;
	snprintf(dir, sizeof dir, "%s/file%d", root, index);
	/* cglab's own (the compile writes only in dir/build), searchable by the sandbox's uid. */
	if (mkdir(dir, 0711) != 0) {
		snprintf(fr->error, sizeof fr->error, "cannot make %s: %s", dir, strerror(errno));
		return;
	}
	if (o->dashed[index - 1]) {
		snprintf(fr->error, sizeof fr->error, "not checked: its name begins with - and came "
		         "before --, where it is read as an option; name it after -- (cglab --check "
		         "%s ... -- %s) or as ./%s", o->kind->name, file, file);
		return;
	}
	if (access(file, R_OK) != 0) {
		snprintf(fr->error, sizeof fr->error, "cannot read the file: %s", strerror(errno));
		return;
	}
	CompileJob job = {root, o->kind->define, o->kind->signature, o->unsafe};
	if (!compile_submission(&job, file, dir, msg, sizeof msg)) {
		first_lines(msg, 30);
		snprintf(fr->error, sizeof fr->error, "%s", msg);
		fr->compile_error = true;
		return;
	}
	char err[256];
	if (!run_battery(o, root, dir, fr, shown, err, sizeof err)) {
		snprintf(fr->error, sizeof fr->error, "%s", err);
		fr->status = 2;
	}
	scratch_remove(dir);
}

typedef struct {
	const CheckOptions *o;
	const char *root;
	ReportStyle style;
	StudentRun **show;
	CopyNote **copies; /* copies_find's notes on the files, or NULL */
} CheckRun;

/* jobs.h's JobFn: file index checked and reported. */
static int check_job(void *ctx, int index, FILE *out, FILE *err)
{
	CheckRun *run = ctx;
	FileResult *fr = calloc(1, sizeof *fr);
	if (!fr) {
		fprintf(err, "cglab: --check: out of memory\n");
		return 2;
	}
	StudentRun *shown = NULL;
	check_file(run->o, run->root, index + 1, run->o->files[index], fr, run->o->show ? &shown
	                                                                                : NULL);
	fr->copies = run->copies ? run->copies[index] : NULL;
	report_file(out, err, &run->style, fr);
	if (shown && !*run->show)
		*run->show = shown;
	else
		studentrun_free(shown);
	int status = fr->status;
	free(fr->cases);
	free(fr);
	return status;
}

/* jobs.h's JobLostFn: a file whose check ended without a report is reported as not checked. */
static void check_lost(void *ctx, int index, FILE *out, FILE *err, const char *why)
{
	CheckRun *run = ctx;
	FileResult *fr = calloc(1, sizeof *fr);
	if (!fr) {
		fprintf(err, "cglab: --check: out of memory\n");
		return;
	}
	fr->file = run->o->files[index];
	fr->status = 2;
	fr->total = run->o->kind->ncases;
	snprintf(fr->error, sizeof fr->error, "%s", why);
	fr->copies = run->copies ? run->copies[index] : NULL;
	report_file(out, err, &run->style, fr);
	free(fr);
}

/* json's array: a comma before every file but the first. */
static void json_separator(void *ctx, int index)
{
	CheckRun *run = ctx;
	if (run->style.format == FORMAT_JSON && index > 0)
		fputs(",\n", stdout);
}

/* A seed from the kernel's random numbers (the clock if they cannot be read). */
static uint64_t random_seed(void)
{
	uint64_t seed = 0;
	FILE *f = fopen("/dev/urandom", "rb");
	if (!f || fread(&seed, sizeof seed, 1, f) != 1) {
		struct timespec ts;
		clock_gettime(CLOCK_REALTIME, &ts);
		seed = (uint64_t)ts.tv_sec * 1000000007u ^ (uint64_t)ts.tv_nsec ^ (uint64_t)getpid();
	}
	if (f)
		fclose(f);
	return seed;
}

int check_main(int argc, char **argv, StudentRun **show)
{
	*show = NULL;
	if (argc == 1 && !strcmp(argv[0], "help"))
		return help();
	CheckOptions o;
	int bad = parse(argc, argv, &o);
	if (bad) {
		free(o.files);
		free(o.dashed);
		return bad;
	}
	/* Inherited ignored, SIGCHLD would reap the sandboxes and the file jobs unwaited. */
	signal(SIGCHLD, SIG_DFL);
	/* No process of the teacher's uid, a student's included, may touch cglab's memory. */
	prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);
	char why[600];
	if (!o.unsafe && !sandbox_probe(why, sizeof why)) {
		fprintf(stderr, "cglab: --check: cannot run students' code safely: %s; or, accepting "
		        "that a submission can then do anything you can, use --unsafe\n", why);
		free(o.files);
		free(o.dashed);
		return 2;
	}
	if (!o.seeded)
		o.seed = random_seed();
	const char *tmp = getenv("TMPDIR");
	char root[256];
	snprintf(root, sizeof root, "%s/cglab-check-XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(root)) {
		fprintf(stderr, "cglab: --check: cannot make a temporary directory: %s\n",
		        strerror(errno));
		free(o.files);
		free(o.dashed);
		return 2;
	}
	/* From here on the directory goes however cglab ends (a signal, SIGKILL included). */
	Janitor janitor;
	if (!janitor_start(&janitor, root)) {
		fprintf(stderr, "cglab: --check: cannot start the process that removes %s: %s\n",
		        root, strerror(errno));
		scratch_remove(root);
		free(o.files);
		free(o.dashed);
		return 2;
	}
	char err[300];
	if (!compile_setup(root, err, sizeof err)) {
		fprintf(stderr, "cglab: --check: %s\n", err);
		scratch_remove(root);
		janitor_stop(&janitor);
		free(o.files);
		free(o.dashed);
		return 2;
	}
	/* Read by cglab itself, before any student code runs (none can change a file first). */
	CopyNote **copies = copies_find(o.files, o.nfiles);
	CheckRun run = {&o, root, {o.kind, o.format, o.nfiles > 1, o.seed, o.unsafe,
	                           sandbox_other_bwrap()}, show, copies};
	report_header(stdout, &run.style);
	if (o.format == FORMAT_JSON)
		fputs("[\n", stdout);
	fflush(stdout);
	/* --show keeps a run for this process's window: one file at a time, here. */
	int status = jobs_run(o.nfiles, o.show ? 1 : o.jobs, root, check_job, check_lost,
	                      json_separator, &run);
	if (o.format == FORMAT_JSON)
		fputs("\n]\n", stdout);
	if (o.show && !*show && status == 0)
		printf("Every case passed: nothing to show.\n");
	else if (o.show && !*show)
		fprintf(stderr, "cglab: --check --show: no failing case to show\n");
	scratch_remove(root);
	janitor_stop(&janitor);
	copies_free(copies, o.nfiles);
	free(o.files);
	free(o.dashed);
	return status;
}
