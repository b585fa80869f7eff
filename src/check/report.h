#ifndef CGLAB_CHECK_REPORT_H
#define CGLAB_CHECK_REPORT_H

/*
 * The --check report of one file, in three formats:
 *   text  the verdict, the first failing case, "checked as", then for a
 *         failing file each class of cases with its verdict and the first
 *         wrong step of a failing class, each case that did not finish
 *         (a crash, no result in time) that no class line shows, a diagnosis when
 *         the failures are one fault or a few whole classes, and the ties
 *         taken the other way ("tie: either pixel is right");
 *   csv   one row a file: file, passed, total, first_failure, checked_as,
 *         a column per class (pass, fail, or empty when no case of it
 *         ran), diagnosis, seed, sandbox ("bwrap", "none (--unsafe)" or
 *         "CGLAB_BWRAP=PATH"), same_as (the other files that
 *         are the same program, copies.h, separated by "; ", a nearly
 *         same one followed by " (N tokens apart)", "1 token");
 *   json  one object a file (the caller writes the array around them):
 *         the same, with every case.
 * In every format a file that is the same program as others names them.
 * A pure formatter: report_file writes only to out and err.
 */

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "check/copies.h"
#include "check/kinds.h"

typedef enum { FORMAT_TEXT, FORMAT_CSV, FORMAT_JSON } Format;

typedef struct {
	char desc[160];     /* "line (0,0)-(5,-9)" */
	char what[400];     /* why it failed, "" when it passed */
	bool pass;
	unsigned classes;   /* kinds.h's classes_of */
	const char *fault;  /* the judge's one-line diagnosis, or NULL */
	bool judged;        /* it ran to the end and was judged (false: it crashed, ran out
	                       of time or was not run, and what says which) */
} CaseResult;

typedef struct {
	const char *file;
	int status;          /* 0 every case passed, 1 some failed, 2 not checked (error) */
	char error[4096];    /* status 2: what stopped it (a compiler's messages) */
	bool compile_error;  /* error is the compiler's */
	int passed, total;
	CaseResult *cases;   /* total of them */
	const char *checked_as; /* the reference named, or NULL */
	int ties;            /* steps where a tie was taken the other way (accepted) */
	char tie_first[200];
	char note[200];      /* a warning (a fill's stack) */
	const CopyNote *copies; /* the files that are the same program or nearly (copies.h), ended
	                           by a NULL file; or NULL */
} FileResult;

typedef struct {
	const CheckKind *kind;
	Format format;
	bool prefix;         /* several files: text lines start with the file's name */
	uint64_t seed;
	bool unsafe;
	/*
	 * The program that built the sandbox when it is not bubblewrap as
	 * installed (CGLAB_BWRAP named another), else NULL: the sandbox
	 * column and the text's seed line name it, since cglab cannot vouch
	 * for what another program makes.
	 */
	const char *other_bwrap;
} ReportStyle;

/* The CSV header, the text's seed line, or nothing (json: the caller's "["). */
void report_header(FILE *out, const ReportStyle *s);
void report_file(FILE *out, FILE *err, const ReportStyle *s, const FileResult *fr);

/*
 * report_diagnosis writes the one-line diagnosis of fr's failures into buf
 * ("" when no pattern is clear): the fault every failing case shares, else
 * the diagnoses of the fewest whole classes (at most three) whose cases are
 * exactly the failing ones.  When some cases were judged wrong and others
 * did not finish, the pattern is that of the judged ones (a crash says
 * nothing of the pixels), followed by the cases that did not finish.
 */
void report_diagnosis(const CheckKind *kind, const FileResult *fr, char *buf, size_t len);

/*
 * A failed compile's reason in one line, for one-line formats.  compile.c
 * puts cglab's own words first, on a line of their own that begins "the
 * compiler ": the limit that stopped the compiler, whose line alone is the
 * reason (what the compiler says after it is its consequence), or "the
 * compiler failed (status N); its messages:", which the compiler's first
 * error line (not the linker's last) follows on the same line.  Any other
 * message gives its first error line.
 */
void report_first_error(const char *msg, char *line, size_t len);

#endif
