#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cglab/exercise.h"
#include "cglab/ppm.h"
#include "app/csvread.h"
#include "app/number.h"
#include "app/trace_export.h"
#include "headless/exercise.h"

enum { LINE_MAX_BYTES = 4096 };

static void list_algos(FILE *f)
{
	fputs("Usage: cglab --exercise ALGO --seed N [--picture FILE.ppm] --task|--key|--answers FILE\n"
	      "       cglab --exercise ALGO --seed N [WINDOW-OPTION...]  (the window, on the task)\n"
	      "A task for each seed (a student's roll number), 10 to 20 steps of the\n"
	      "algorithm's trace table.  A fill's task is on a picture: --picture writes it\n"
	      "(a P6 PPM, the file its --trace command reads).  ALGO is one of:\n", f);
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++)
		fprintf(f, "  %s\n", exercise_name((ExerciseAlgo)a));
}

/* The student's answer table as read: the cells of each row by k, and where. */
typedef struct {
	char *text;              /* the line's cells, split in place */
	char *cells[TRACE_MAX_COLS];
	long line;               /* the first line with row k, 0 when none */
	bool bad;                /* malformed or given twice: not marked */
} Answer;

/*
 * One table of the key (most keys have one; transform's two, the steps'
 * and the vertices') and the student's rows of it.
 */
typedef struct {
	Trace *key;
	int64_t rows;
	Answer *answers;                 /* by k */
	size_t label;                    /* the column that names a row (exercise_label_col) */
	char (*labels)[TRACE_CELL_MAX];  /* the key's label of each row: its k, iter, y, ... */
	bool numeric[TRACE_MAX_COLS];    /* the columns that need a number */
	bool points[TRACE_MAX_COLS];     /* the columns that need points, (x, y) (x, y) ... */
	bool (*dash)[TRACE_MAX_COLS];    /* the key's cells "-" of each row: may be blank */
	bool given[TRACE_MAX_COLS];      /* the columns not asked (exercise_col_given): anything */
	long header;                     /* the line of its header, 0 when not read */
} Table;

typedef struct {
	const char *path;        /* as named in messages */
	int64_t right, ties, wrong, missing, malformed;
	int64_t left_out;        /* given rows (exercise_row_given) not written: not counted */
} Tally;

enum { MAX_TABLES = 2 };

/* The row of the table whose label is label, or -1. */
static int64_t row_of(const Table *tb, const char *label)
{
	for (int64_t k = 0; k < tb->rows; k++)
		if (!strcmp(tb->labels[k], label))
			return k;
	return -1;
}

/* A numeric column of the key needs a number: one token that strtod reads whole. */
static bool is_number(const char *s)
{
	char *end;
	if (!*s)
		return false;
	errno = 0;
	(void)strtod(s, &end);
	return !*end && (*s == '-' || *s == '+' || *s == '.' || (*s >= '0' && *s <= '9'));
}

/* A column of points needs a list of them as the key writes it (exercise_read_points). */
static bool are_points(const char *s)
{
	PointF p[EXERCISE_LEVEL_MAX];
	return exercise_read_points(s, false, p, EXERCISE_LEVEL_MAX) > 0;
}

static bool header_matches(char **cells, size_t n, const Trace *key)
{
	if (n != trace_cols(key))
		return false;
	for (size_t i = 0; i < n; i++)
		if (strcasecmp(csv_trim(cells[i]), trace_header(key, i)))
			return false;
	return true;
}

static void write_header(FILE *f, const Trace *key)
{
	for (size_t i = 0; i < trace_cols(key); i++)
		fprintf(f, "%s%s", i ? "," : "", trace_header(key, i));
}

/*
 * Reads one data line of table tb into its answers (by its k); a
 * malformed line is named on stdout and counted.  line (allocated) is
 * kept in the answer's text, or freed.
 */
static void read_row(char *line, long lineno, Table *tb, Tally *tally)
{
	Trace *key = tb->key;
	size_t ncols = trace_cols(key), n;
	char *cells[TRACE_MAX_COLS], why[128];
	const char *path = tally->path;
	if (!csv_split(line, cells, ncols, &n, why, sizeof why)) {
		printf("%s:%ld: malformed: %s\n", path, lineno, why);
		tally->malformed++;
		free(line);
		return;
	}
	/* n < ncols when the row is short: then its label may not be there. */
	const char *kt = tb->label < n ? csv_trim(cells[tb->label]) : "";
	const char *kname = trace_header(key, tb->label);
	int64_t k = row_of(tb, kt);
	bool is_row = k >= 0;
	Answer *answers = tb->answers;
	if (n != ncols) {
		/* Named once, as this row's when its k says which: not missing as well. */
		printf("%s:%ld: malformed: ", path, lineno);
		if (is_row)
			printf("row %s = %s: ", kname, kt);
		printf("expected %zu cells (", ncols);
		write_header(stdout, key);
		printf("), got %zu\n", n);
		tally->malformed++;
		if (is_row) {
			if (!answers[k].line)
				answers[k].line = lineno;
			answers[k].bad = true;
		}
		free(line);
		return;
	}
	if (!is_row) {
		printf("%s:%ld: malformed: %s '%s' is not a row of this task (%s to %s)\n", path, lineno,
		       kname, kt, tb->labels[0], tb->labels[tb->rows - 1]);
		tally->malformed++;
		free(line);
		return;
	}
	if (answers[k].line) {
		printf("%s:%ld: malformed: row %s = %s again (first on line %ld)\n", path, lineno,
		       kname, kt, answers[k].line);
		tally->malformed++;
		answers[k].bad = true; /* neither copy is marked */
		free(line);
		return;
	}
	answers[k].text = line;
	answers[k].line = lineno;
	for (size_t i = 0; i < ncols; i++) {
		if (i == tb->label)
			continue;
		char *c = csv_trim(cells[i]);
		const char *fault = tb->given[i] || (!*c && tb->dash[k][i]) ? NULL
		                  : !*c                                   ? "is empty"
		                  : tb->numeric[i] && !is_number(c)       ? "is not a number"
		                  : tb->points[i] && !are_points(c)       ? "is not points, (x, y) (x, y) ..."
		                                                          : NULL;
		if (fault) {
			printf("%s:%ld: malformed: row %s = %s: %s %s%s%s%s\n", path, lineno, kname, kt,
			       trace_header(key, i), *c ? "'" : "", c, *c ? "' " : "", fault);
			tally->malformed++;
			answers[k].bad = true;
			return;
		}
		cells[i] = c;
	}
	memcpy(answers[k].cells, cells, sizeof cells);
}

/*
 * Marks the rows of each table in order of k, the tables in turn (as
 * exercise_mark takes them): wrong and tie rows and missing ones named,
 * and a table whose header never came.
 */
static bool mark_rows(ExerciseMarker *m, ExerciseAlgo algo, Table *tables, int ntables,
                      Tally *tally)
{
	for (int ti = 0; ti < ntables; ti++) {
		Table *tb = &tables[ti];
		Trace *key = tb->key;
		const char *k_name = trace_header(key, tb->label);
		if (!tb->header) {
			printf("%s: the table ", tally->path);
			write_header(stdout, key);
			puts(" is missing (no header)");
		}
		for (int64_t k = 0; k < tb->rows; k++) {
			Answer *a = &tb->answers[k];
			Mark mk;
			bool given = a->line && !a->bad;
			if (!exercise_mark(m, given ? (const char *const *)a->cells : NULL, &mk))
				return false;
			if (a->bad)
				continue; /* malformed, named already */
			if (!a->line && exercise_row_given(algo, ti, k)) {
				tally->left_out++; /* given whole by the statement: it may be left out */
				continue;
			}
			if (!a->line) {
				printf("%s: row %s = %s is missing\n", tally->path, k_name, tb->labels[k]);
				tally->missing++;
			} else if (mk.verdict == MARK_RIGHT) {
				tally->right++;
			} else if (mk.verdict == MARK_RIGHT_TIE) {
				printf("%s:%ld: row %s = %s: right, the tie taken the other way\n", tally->path,
				       a->line, k_name, tb->labels[k]);
				tally->right++;
				tally->ties++;
			} else {
				printf("%s:%ld: row %s = %s: wrong: %s is %s, the key has %s%s%s", tally->path,
				       a->line, k_name, tb->labels[k], trace_header(key, mk.col),
				       a->cells[mk.col], mk.expected[mk.col].text, mk.tie ? " (a tie: or " : "",
				       mk.tie ? mk.other[mk.col].text : "");
				if (mk.tie)
					fputs(")", stdout);
				if (mk.carried)
					printf(" (from your %s %s: %s)", k_name, tb->labels[k - 1],
					       mk.other[mk.col].text);
				if (mk.cut && mk.col == 4)
					printf(" (the whole stack: %s)", mk.other[4].text);
				if (mk.not_four_bits)
					fputs(" (an outcode is four bits, TBRL)", stdout);
				fputs("\n", stdout);
				tally->wrong++;
			}
		}
	}
	return true;
}

/*
 * Prepares table tb for key, table number index of a task of algorithm a:
 * its rows' labels (the key's first cell of each row), which columns need
 * a number or points (those whose every row is one or that), which cells
 * are "-" and which columns are given.  false when memory ran out.
 */
static bool table_init(Table *tb, Trace *key, ExerciseAlgo a, int index)
{
	TraceCell c[TRACE_MAX_COLS];
	*tb = (Table){.key = key, .rows = trace_rows(key), .label = exercise_label_col(a, index)};
	tb->answers = calloc((size_t)tb->rows + 1, sizeof *tb->answers);
	tb->labels = calloc((size_t)tb->rows + 1, sizeof *tb->labels);
	tb->dash = calloc((size_t)tb->rows + 1, sizeof *tb->dash);
	if (!tb->answers || !tb->labels || !tb->dash)
		return false;
	for (size_t i = 0; i < trace_cols(key); i++) {
		tb->numeric[i] = tb->points[i] = true;
		tb->given[i] = i != tb->label && exercise_col_given(a, index, i);
	}
	for (int64_t k = 0; k < tb->rows; k++) {
		if (!trace_row(key, k, c))
			return false;
		snprintf(tb->labels[k], TRACE_CELL_MAX, "%s", c[tb->label].text);
		for (size_t i = 0; i < trace_cols(key); i++) {
			tb->numeric[i] = tb->numeric[i] && c[i].numeric;
			tb->points[i] = tb->points[i] && are_points(c[i].text);
			tb->dash[k][i] = !strcmp(c[i].text, "-");
		}
	}
	return true;
}

static void table_free(Table *tb)
{
	for (int64_t k = 0; tb->answers && k < tb->rows; k++)
		free(tb->answers[k].text);
	free(tb->answers);
	free(tb->labels);
	free(tb->dash);
}

/*
 * Whether a line of n cells, read among the rows of table tb, is the
 * first row of the table after it, next, its header left out: it has
 * next's number of cells and not tb's, its label is one of next's rows,
 * and it is no row of tb still to come (so a row of tb with a cell too
 * many, a step's text typed without its quotes, stays tb's: malformed
 * there).
 */
static bool is_next_row(char **cells, size_t n, const Table *tb, const Table *next)
{
	if (n != trace_cols(next->key) || n == trace_cols(tb->key) ||
	    row_of(next, csv_trim(cells[next->label])) < 0)
		return false;
	int64_t k = tb->label < n ? row_of(tb, csv_trim(cells[tb->label])) : -1;
	return k < 0 || tb->answers[k].line;
}

/*
 * What a line of the file is: the header of the table after cur that it
 * names (its cells the header, or for the next table its first cell that
 * header's first: a header written wrong, named and counted), or -1 for
 * a row of table cur.  The next table's first row where its header was
 * expected (is_next_row) is named and counted, and the next table is
 * returned with *row set: the line is read as its row, and the lines
 * after it.
 */
static int header_of(char *text, const Table *tables, int ntables, int cur, long lineno,
                     Tally *tally, bool *row)
{
	char *cells[TRACE_MAX_COLS], why[128];
	size_t n;
	char *copy = strdup(text);
	int found = -1;
	if (copy && csv_split(copy, cells, TRACE_MAX_COLS, &n, why, sizeof why) && n <= TRACE_MAX_COLS) {
		for (int ti = cur + 1; ti < ntables && found < 0; ti++)
			if (header_matches(cells, n, tables[ti].key))
				found = ti;
		if (found < 0 && cur >= 0 && cur + 1 < ntables &&
		    !strcasecmp(csv_trim(cells[0]), trace_header(tables[cur + 1].key, 0))) {
			printf("%s:%ld: malformed: expected the header ", tally->path, lineno);
			write_header(stdout, tables[cur + 1].key);
			puts(", the key's next table's columns");
			tally->malformed++;
			found = cur + 1;
		}
		if (found < 0 && cur >= 0 && cur + 1 < ntables &&
		    is_next_row(cells, n, &tables[cur], &tables[cur + 1])) {
			printf("%s:%ld: malformed: expected the header ", tally->path, lineno);
			write_header(stdout, tables[cur + 1].key);
			printf(" here, the key's next table's columns: this row of %zu cells and those after it"
			       " are read as its rows\n", n);
			tally->malformed++;
			found = cur + 1;
			*row = true;
		}
	}
	free(copy);
	return found;
}

/* Marks the file at path (- for standard input); the exit status. */
static int mark_file(const ExerciseTask *task, const char *path)
{
	FILE *f = strcmp(path, "-") ? fopen(path, "r") : stdin;
	const char *name = strcmp(path, "-") ? path : "standard input";
	if (!f) {
		fprintf(stderr, "cglab: --exercise: %s: %s\n", name, strerror(errno));
		return 2;
	}
	ExerciseMarker *m = exercise_marker_new(task);
	Table tables[MAX_TABLES] = {{0}};
	int ntables = 0;
	int64_t rows = 0;
	bool ready = m != NULL;
	for (Trace *key = m ? exercise_marker_key(m) : NULL; ready && key && ntables < MAX_TABLES;
	     key = key->next) {
		ready = table_init(&tables[ntables], key, task->algo, ntables);
		rows += tables[ntables++].rows;
	}
	Tally tally = {.path = name};
	char *line = NULL;
	size_t cap = 0;
	ssize_t got;
	long lineno = 0;
	int cur = -1; /* the table whose rows are being read */
	bool nomem = !ready;
	while (!nomem && (got = getline(&line, &cap, f)) >= 0) {
		lineno++;
		if (got && line[got - 1] == '\n')
			line[--got] = 0;
		/* A spreadsheet's UTF-8 byte order mark before the header. */
		char *text = lineno == 1 && !strncmp(line, "\xef\xbb\xbf", 3) ? line + 3 : line;
		if (!*csv_trim(text))
			continue; /* a blank line */
		bool row = false;
		int h = header_of(text, tables, ntables, cur, lineno, &tally, &row);
		if (h >= 0) {
			cur = h;
			tables[cur].header = lineno;
		}
		if (h >= 0 && !row)
			continue;
		if (cur < 0) {
			printf("%s:%ld: malformed: expected the header ", name, lineno);
			write_header(stdout, tables[0].key);
			puts(", the key's columns");
			tally.malformed++;
			break;
		}
		char *copy = strdup(text);
		if (!copy)
			nomem = true;
		else
			read_row(copy, lineno, &tables[cur], &tally);
	}
	int status = 2;
	if (ferror(f)) {
		fprintf(stderr, "cglab: --exercise: %s: %s\n", name, strerror(errno));
	} else if (nomem || (cur >= 0 && !mark_rows(m, task->algo, tables, ntables, &tally))) {
		fprintf(stderr, "cglab: --exercise: out of memory\n");
	} else {
		if (cur < 0 && !tally.malformed) {
			printf("%s: malformed: empty, expected the header ", name);
			write_header(stdout, tables[0].key);
			puts("");
			tally.malformed++;
		}
		printf("%s: %lld of %lld rows right", name, (long long)tally.right,
		       (long long)(rows - tally.left_out));
		if (tally.ties)
			printf(" (%lld with a tie taken the other way)", (long long)tally.ties);
		printf(", %lld wrong, %lld missing, %lld malformed\n", (long long)tally.wrong,
		       (long long)tally.missing, (long long)tally.malformed);
		status = tally.missing || tally.malformed ? 2 : tally.wrong ? 1 : 0;
	}
	free(line);
	for (int ti = 0; ti < ntables; ti++)
		table_free(&tables[ti]);
	exercise_marker_free(m);
	if (f != stdin)
		fclose(f);
	return status;
}

/* Reads --seed's value: a whole number from 0 to EXERCISE_SEED_MAX. */
static bool seed_parse(const char *s, uint64_t *out)
{
	long v;
	if (!parse_whole(s, 0, EXERCISE_SEED_MAX, &v))
		return false;
	*out = (uint64_t)v;
	return true;
}

static int usage_error(const char *fmt, const char *what)
{
	fputs("cglab: --exercise: ", stderr);
	fprintf(stderr, fmt, what);
	fputs(" (cglab --exercise help)\n", stderr);
	return 2;
}

/*
 * Prints a fill's picture as text, a pixel three characters wide: '.'
 * white, '#' the black outline, 'b' the blue island, '@' the seed (the
 * sheet's ring).
 */
static void print_picture(const ExerciseTask *t)
{
	static const char mark[] = {[PIC_BACKGROUND] = '.', [PIC_OUTLINE] = '#', [PIC_ISLAND] = 'b'};
	fputs("y\\x ", stdout);
	for (int x = 0; x < EXERCISE_PIC_W; x++)
		printf("%3d", x);
	fputs("\n", stdout);
	for (int y = 0; y < EXERCISE_PIC_H; y++) {
		printf("%3d ", y);
		for (int x = 0; x < EXERCISE_PIC_W; x++)
			printf("%3c", x == t->x0 && y == t->y0 ? '@' : mark[t->pic[y][x]]);
		fputs("\n", stdout);
	}
	fputs("(. white, # black, b blue, @ the seed)\n", stdout);
}

/* The longest --picture name taken: --task prints it in a command. */
enum { PICTURE_NAME_MAX = 1024 };

/*
 * Writes name at buf as one shell word: as it is when it holds only
 * characters no shell treats specially, else in single quotes (each ' as
 * '\''), so that --task's --trace command can be pasted.  buf holds at
 * least 4 * PICTURE_NAME_MAX + 3 bytes.
 */
static void shell_word(const char *name, char *buf)
{
	if (*name && strspn(name, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./+-,:=@%") ==
	                 strlen(name)) {
		strcpy(buf, name);
		return;
	}
	*buf++ = '\'';
	for (; *name; name++)
		if (*name == '\'') {
			memcpy(buf, "'\\''", 4);
			buf += 4;
		} else {
			*buf++ = *name;
		}
	*buf++ = '\'';
	*buf = 0;
}

/* The task; picture names the file of a fill's picture (NULL: not written). */
static int print_task(const ExerciseTask *t, const char *picture)
{
	char statement[640], word[4 * PICTURE_NAME_MAX + 3], args[sizeof word + 256];
	exercise_statement(t, statement, sizeof statement);
	shell_word(picture ? picture : "PICTURE.ppm", word);
	exercise_args(t, word, args, sizeof args);
	Trace *key = exercise_key(t);
	if (!key) {
		fprintf(stderr, "cglab: --exercise: out of memory\n");
		return 1;
	}
	int64_t rows = trace_rows(key), steps = exercise_steps(t->algo, key);
	printf("%s\n", statement);
	if (exercise_has_picture(t->algo))
		print_picture(t);
	printf("%lld rows", (long long)rows);
	if (steps != rows)
		printf(" (%lld steps)", (long long)steps);
	fputs(": ", stdout);
	write_header(stdout, key);
	/* The tables after the first (transform: the vertices), in the answers' order. */
	for (Trace *next = key->next; next; next = next->next) {
		printf("; then %lld rows: ", (long long)trace_rows(next));
		write_header(stdout, next);
	}
	printf("\n(cglab --trace %s %s)\n", exercise_name(t->algo), args);
	if (exercise_has_picture(t->algo) && !picture)
		printf("(PICTURE.ppm: cglab --exercise %s --seed %llu --picture PICTURE.ppm)\n",
		       exercise_name(t->algo), (unsigned long long)t->seed);
	trace_free(key);
	if (fflush(stdout) || ferror(stdout)) {
		fprintf(stderr, "cglab: --exercise: standard output: %s\n", strerror(errno));
		return 1;
	}
	return 0;
}

/* Writes a fill's picture to path; the exit status. */
static int write_picture(const ExerciseTask *t, const char *path)
{
	Canvas c;
	if (!exercise_picture(t, &c)) {
		fprintf(stderr, "cglab: --exercise: out of memory\n");
		return 1;
	}
	PpmStatus st = ppm_save(path, &c);
	canvas_free(&c);
	if (st != PPM_OK) {
		fprintf(stderr, "cglab: --exercise: cannot write %s: %s\n", path,
		        st == PPM_ERR_IO ? strerror(errno) : ppm_strerror(st));
		return 1;
	}
	return 0;
}

static int print_key(const ExerciseTask *t)
{
	Trace *key = exercise_key(t);
	if (!key) {
		fprintf(stderr, "cglab: --exercise: out of memory\n");
		return 1;
	}
	TraceLimits lim = trace_limits_default();
	TraceWriteStatus st = trace_write(stdout, key, TRACE_CSV, &lim, NULL);
	trace_free(key);
	if (st != TRACE_WRITTEN || fflush(stdout)) {
		fprintf(stderr, "cglab: --exercise: standard output: %s\n",
		        st == TRACE_NO_MEMORY ? "out of memory" : strerror(errno));
		return 1;
	}
	return 0;
}

int exercise_run(int argc, char **argv, ExerciseWindow *window)
{
	if (argc < 1)
		return usage_error("%sneeds an algorithm", "");
	if (!strcmp(argv[0], "help") || !strcmp(argv[0], "--help")) {
		list_algos(stdout);
		return 0;
	}
	ExerciseAlgo algo;
	if (!exercise_lookup(argv[0], &algo))
		return usage_error("unknown algorithm '%s'", argv[0]);
	const char *seed = NULL, *answers = NULL, *action = NULL, *picture = NULL;
	const char *other = NULL; /* the first argument not ours: a window option, or a mistake */
	int rest = 1;             /* window->argv's arguments, and its [0] */
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		bool takes = !strcmp(a, "--seed") || !strcmp(a, "--answers") || !strcmp(a, "--picture");
		if (takes && i + 1 >= argc)
			return usage_error("option '%s' needs a value", a);
		if (!strcmp(a, "--seed") || !strcmp(a, "--picture")) {
			*(!strcmp(a, "--seed") ? &seed : &picture) = argv[++i];
			continue;
		}
		if (strcmp(a, "--task") && strcmp(a, "--key") && strcmp(a, "--answers")) {
			other = other ? other : a;
			window->argv[rest++] = argv[i];
			continue;
		}
		if (action)
			return usage_error("%s: one of --task, --key and --answers at a time", a);
		action = a;
		if (takes)
			answers = argv[++i];
	}
	uint64_t n;
	if (!seed)
		return usage_error("%sneeds --seed N", "");
	if (!seed_parse(seed, &n))
		return usage_error("bad --seed '%s': expected a whole number from 0 to 2147483647", seed);
	if (picture && !exercise_has_picture(algo))
		return usage_error("--picture: %s's tasks have no picture", exercise_name(algo));
	if (picture && strlen(picture) > PICTURE_NAME_MAX) {
		char most[16];
		snprintf(most, sizeof most, "%d", PICTURE_NAME_MAX);
		return usage_error("--picture: the file name is longer than %s bytes", most);
	}
	if (other && (action || picture))
		return usage_error("unknown option '%s'", other);
	if (!action && !picture) { /* the window, on the task */
		*window = (ExerciseWindow){true, (int)algo, (int)n, rest, window->argv};
		return 0;
	}
	ExerciseTask t;
	exercise_generate(algo, n, &t);
	if (picture && write_picture(&t, picture))
		return 1;
	if (!action)
		return 0;
	if (!strcmp(action, "--task"))
		return print_task(&t, picture);
	if (!strcmp(action, "--key"))
		return print_key(&t);
	return mark_file(&t, answers);
}
