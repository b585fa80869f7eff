#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "cglab/exercise.h"
#include "app/number.h"
#include "app/outfile.h"
#include "app/page.h"
#include "app/page_trace.h"
#include "headless/sheet.h"

/* A class's seeds at most: a sheet of more pages is no class's. */
enum { SHEET_MAX_SEEDS = 1000 };

/*
 * A fill's pixel on the sheet, in points (about 4.2 mm): large enough to
 * read a pixel's coordinates off, small enough that the picture and a
 * blank table of 20 rows fit on one page.
 */
#define SHEET_PIXEL_PT 12.0

/* The answer key's reals rounded to this many places: the marking's 0.01 and two more. */
enum { KEY_DECIMALS = 4 };

static int usage_error(const char *fmt, const char *what)
{
	fputs("cglab: --exercise-sheet: ", stderr);
	fprintf(stderr, fmt, what);
	fputs(" (usage: cglab --exercise-sheet ALGO --seeds A-B [--answers] -o FILE.pdf)\n", stderr);
	return 2;
}

/* Reads --seeds' value: N or A-B, whole numbers from 0 to EXERCISE_SEED_MAX, A <= B. */
static bool seeds_parse(const char *s, long *first, long *last)
{
	char a[32];
	const char *dash = strchr(s, '-');
	size_t n = dash ? (size_t)(dash - s) : strlen(s);
	if (n == 0 || n >= sizeof a)
		return false;
	memcpy(a, s, n);
	a[n] = 0;
	if (!parse_whole(a, 0, EXERCISE_SEED_MAX, first))
		return false;
	if (!dash) {
		*last = *first;
		return true;
	}
	return parse_whole(dash + 1, 0, EXERCISE_SEED_MAX, last) && *last >= *first;
}

/* A fill's picture as a grid of pixels, the seed ringed. */
static bool add_picture(Page *p, const ExerciseTask *t)
{
	Canvas c;
	if (!exercise_picture(t, &c))
		return false;
	bool ok = page_grid(p, &c, SHEET_PIXEL_PT, t->x0, t->y0, NULL);
	canvas_free(&c);
	return ok;
}

/* The task of one seed on a page of its own: blank for the student, or the key. */
static bool add_task(Page *p, ExerciseAlgo algo, long seed, bool answers, TraceCell *cells)
{
	ExerciseTask t;
	exercise_generate(algo, (uint64_t)seed, &t);
	Trace *key = exercise_key(&t);
	if (!key)
		return false;
	char heading[160], statement[1024], seed_text[32], steps[64];
	snprintf(heading, sizeof heading, "%s %s, seed %ld", answers ? "Answer key:" : "Exercise:",
	         exercise_name(algo), seed);
	exercise_statement(&t, statement, sizeof statement);
	char rounding[128], notes[TRACE_NOTES_MAX];
	page_trace_rounded(key->notes, KEY_DECIMALS, notes, sizeof notes);
	snprintf(rounding, sizeof rounding, "Reals are rounded to %d decimals here (--key has them in "
	         "full; the marking accepts 0.01).", KEY_DECIMALS);
	snprintf(seed_text, sizeof seed_text, "%ld", seed);
	snprintf(steps, sizeof steps, "%lld", (long long)exercise_steps(algo, key));
	PageField fields[] = {
		{"Name", "______________________________"},
		{"Seed", seed_text},
		{"Steps", steps},
	};
	/* A task of several pages: each says whose it is (a scan-line task often takes two). */
	char whose[96];
	snprintf(whose, sizeof whose, "%s, seed %ld", exercise_name(algo), seed);
	bool ok = page_section(p, answers ? "Answer key" : "Name ______________________________", whose) &&
	          page_heading(p, 1, heading) &&
	          page_fields(p, answers ? fields + 1 : fields, answers ? 2 : 3) &&
	          page_paragraph(p, statement) && (!exercise_has_picture(algo) || add_picture(p, &t)) &&
	          (!answers || !key->notes[0] || page_preformatted(p, notes)) &&
	          (!answers || page_paragraph(p, rounding));
	/* Each table of the key in turn (transform: the steps', then the vertices'). */
	int index = 0;
	for (Trace *tb = key; ok && tb; tb = tb->next, index++) {
		const char *headers[TRACE_MAX_COLS];
		PageTraceSource src = {.t = tb, .cells = cells, .blank = !answers,
		                       .decimals = answers ? KEY_DECIMALS : 0};
		PageTraceTask tt = {&t, index};
		page_trace_given(&src, &tt);
		for (size_t j = 0; j < trace_cols(tb); j++)
			headers[j] = trace_header(tb, j);
		char title[TRACE_TITLE_MAX + 16], asked[TRACE_TITLE_MAX];
		if (tb == key)
			snprintf(title, sizeof title, "%s", answers ? "The trace table" : "Fill in the trace table");
		else if (answers)
			snprintf(title, sizeof title, "%s", tb->title);
		else
			snprintf(title, sizeof title, "Fill in: %s",
			         exercise_sheet_title(algo, index, key, asked, sizeof asked) ? asked : tb->title);
		PageTable table = {
			.title = title,
			.ncols = trace_cols(tb), .headers = headers, .nrows = trace_rows(tb),
			.row = page_trace_row, .ctx = &src, .last_note = NULL,
			.row_height = answers ? 0 : PAGE_WRITING_PT,
		};
		ok = page_table(p, &table);
	}
	trace_free(key);
	return ok;
}

/* The sheet or key of seeds first..last, written to path; the exit status. */
static int write_sheet(ExerciseAlgo algo, long first, long last, bool answers, const char *path)
{
	char title[160], footer[256], err[512];
	snprintf(title, sizeof title, "%s %s, seeds %ld-%ld", answers ? "Answer key" : "Exercise sheet",
	         exercise_name(algo), first, last);
	snprintf(footer, sizeof footer, "%s %s, %s", PACKAGE_NAME, PACKAGE_VERSION, title);
	Page *p = page_new(title, NULL, footer);
	TraceCell *cells = calloc(TRACE_MAX_COLS, sizeof *cells);
	bool ok = p && cells;
	for (long seed = first; ok && seed <= last; seed++)
		ok = add_task(p, algo, seed, answers, cells);
	free(cells);
	if (!ok) {
		fprintf(stderr, "cglab: --exercise-sheet: %s\n",
		        p && page_error(p)[0] ? page_error(p) : "out of memory");
		page_free(p);
		return 1;
	}
	OutFile out;
	ok = outfile_open(path, &out, err, sizeof err);
	if (ok && !page_write_pdf(p, out.f)) {
		snprintf(err, sizeof err, "%s", page_error(p));
		outfile_abort(&out);
		ok = false;
	} else if (ok) {
		ok = outfile_commit(&out, err, sizeof err);
	}
	if (!ok)
		fprintf(stderr, "cglab: --exercise-sheet: cannot write %s: %s\n", path, err);
	page_free(p);
	return ok ? 0 : 1;
}

int exercise_sheet_run(int argc, char **argv)
{
	if (argc < 1)
		return usage_error("%sneeds an algorithm", "");
	ExerciseAlgo algo;
	if (!exercise_lookup(argv[0], &algo))
		return usage_error("unknown algorithm '%s' (cglab --exercise help lists them)", argv[0]);
	const char *seeds = NULL, *path = NULL;
	bool answers = false;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--answers")) {
			answers = true;
			continue;
		}
		if (strcmp(a, "--seeds") && strcmp(a, "-o"))
			return usage_error("unknown option '%s'", a);
		if (i + 1 >= argc)
			return usage_error("option '%s' needs a value", a);
		*(!strcmp(a, "-o") ? &path : &seeds) = argv[++i];
	}
	long first, last;
	if (!seeds)
		return usage_error("%sneeds --seeds A-B", "");
	if (!seeds_parse(seeds, &first, &last))
		return usage_error("bad --seeds '%s': expected N or A-B, 0 <= A <= B <= 2147483647",
		                   seeds);
	if (last - first >= SHEET_MAX_SEEDS) {
		char n[32];
		snprintf(n, sizeof n, "%d", SHEET_MAX_SEEDS);
		return usage_error("--seeds: at most %s seeds a sheet", n);
	}
	if (!path)
		return usage_error("%sneeds -o FILE.pdf", "");
	return write_sheet(algo, first, last, answers, path);
}
