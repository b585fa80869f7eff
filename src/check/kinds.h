#ifndef CGLAB_CHECK_KINDS_H
#define CGLAB_CHECK_KINDS_H

/*
 * The check kinds: for each, the student's function, a battery of cases,
 * and the judge that compares a case's run with cglab's core.
 *
 * A case is prepared into argv for driver.c (and, for the fills, a canvas
 * file in the run's directory); the judge gets the run's plots and writes
 * the first difference into msg ("step 3: you plotted (2,-5), Bresenham
 * plots (2,-6) (p_2 = 1)").  State carries what a kind learns across the
 * cases of one file (the line algorithm chosen by --algo auto).
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "check/run.h"
#include "ui/runview.h"

/* The line algorithms a student's pixels are checked against (--algo). */
typedef enum {
	ALGO_AUTO,
	ALGO_BRESENHAM,
	ALGO_DDA,          /* the exact DDA: floor(y0 + k dy / n + 1/2) */
	ALGO_DDA_FLOAT,    /* the manual's accumulating DDA, in float */
	ALGO_DDA_DOUBLE,   /* the same in double */
} CheckAlgo;

enum { CHECK_NALGOS = 5 };

/*
 * What a kind learns across the cases of one file.  judge sets fault to a
 * one-line diagnosis of the case's failure when it is of a recognisable
 * kind ("never plots the last pixel"), and counts the steps where a tie
 * was decided the other way (accepted unless strict).
 */
typedef struct {
	CheckAlgo algo;    /* for lines: as asked, then as chosen (choose) */
	int conn;          /* for the seed fills: 4 or 8 */
	int variant;       /* for ellipses: the midpoint variant chosen (choose) */
	char note[200];    /* a warning to print after the verdict, or "" */
	uint64_t seed;     /* the run's seed: the cases' instances (check_rng) */
	bool strict;       /* --strict: a tie is the reference's pixel only */
	const char *fault; /* set by judge for a failing case, or NULL */
	int ties;          /* steps where the student took the other pixel of a tie */
	char tie_first[200]; /* the first of them: "case 2, step 10: (20,13) for (20,14)" */
} CheckState;

/*
 * Classes of cases (an octant, reversed, one point, radius 0): the report
 * gives each its verdict, and when the failing cases are exactly one or a
 * few whole classes, their diagnoses ("fails every steep line: y is never
 * the driving axis").
 *
 * Every kind writes its classes, and its CheckKind below, as a table of this
 * shape: the kinds' tables are alike line for line by design (data, one row
 * a class), which duplicate finders report; there is no code to fold.
 */
typedef struct {
	const char *name;       /* "steep": a word or two, also the CSV column */
	const char *diagnosis;  /* said when the failures are this class */
} CaseClass;

enum { CHECK_MAX_CLASSES = 16 };

enum { CASE_ARGS = 72, CASE_ARG_LEN = 24 };

typedef struct {
	char desc[160];                      /* "line (0,0)-(5,-9)" */
	char store[CASE_ARGS][CASE_ARG_LEN]; /* the argument strings */
	char *argv[CASE_ARGS + 2];
	int argc;
} CheckCase;

typedef struct {
	const char *name;       /* "line" */
	const char *define;     /* driver.c's switch: "CHECK_LINE" */
	const char *signature;  /* "void draw_line(int x0, int y0, int x1, int y1)" */
	const char *summary;    /* what it checks, one line */
	int ncases;             /* the battery's size: cases 0 .. ncases - 1 */
	/* prepare fills c (argv[0] is set by the caller) and writes any files into dir. */
	bool (*prepare)(int k, const CheckState *st, const char *dir, CheckCase *c);
	/* judge returns true when the run matches; otherwise msg says where it first differs. */
	bool (*judge)(int k, const RunResult *r, CheckState *st, char *msg, size_t len);
	size_t max_plots;       /* how many plots a case may make before it is stopped */
	bool plots;             /* the student draws (steps are pixels), else computes */
	/*
	 * show (may be NULL: no --show) builds case k's run against the
	 * reference for the window (runview.h), after judge; the caller sets
	 * its title and verdict and frees it.  NULL if out of memory.
	 */
	StudentRun *(*show)(int k, const RunResult *r, const CheckState *st);
	/*
	 * Classes (may be 0: the report has none); classes_of(k, st) is the
	 * set of case k's classes, bit i for classes[i].
	 */
	const CaseClass *classes;
	int nclasses;
	unsigned (*classes_of)(int k, const CheckState *st);
	/*
	 * choose (may be NULL) sees every case's run before any is judged
	 * (runs[k] NULL where case k did not run to the end) and settles
	 * st->algo, the reference the student's pixels follow best.
	 */
	void (*choose)(const RunResult *const *runs, int n, CheckState *st);
	/* algo_name names st->algo for "checked as: ..." (NULL: not said). */
	const char *(*algo_name)(const CheckState *st);
} CheckKind;

extern const CheckKind check_line_kind;
extern const CheckKind check_circle_kind;
extern const CheckKind check_ellipse_kind;
extern const CheckKind check_flood_kind;
extern const CheckKind check_boundary_kind;
extern const CheckKind check_scanline_kind;
extern const CheckKind check_clip_kind;
extern const CheckKind check_transform_kind;
extern const CheckKind check_bezier_kind;

/* Every kind above, in the order of cglab --check help (kindlist.c). */
extern const CheckKind *const check_kinds[];
extern const int check_nkinds;

/*
 * Random instances.  A kind's cases are classes (an octant, a tie, a
 * radius); each run draws its instances from the seed, so a table of
 * answers is worth nothing, and --seed N draws the same ones again.
 * check_rng gives case k of the run its own generator, the same in
 * prepare, judge and show.  check_vary returns the class's textbook value
 * base under seed 0 (the battery as listed, for the tests and the manual)
 * and otherwise a number drawn uniformly from lo .. hi (inclusive).
 */
typedef struct {
	uint64_t state;
	bool fixed; /* seed 0 */
} CheckRng;

CheckRng check_rng(const CheckState *st, int k);
long check_vary(CheckRng *g, long base, long lo, long hi);

/* case_arg appends one integer argument to c. */
void case_arg(CheckCase *c, long v);
void case_arg_str(CheckCase *c, const char *s);
/* case_call sets c's arguments to the driver's name for the call, then n integers. */
void case_call(CheckCase *c, const char *call, const int *v, int n);

#endif
