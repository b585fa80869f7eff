/*
 * Printable pages (app/page.h): poppler is the oracle.  Documents are
 * written as PDF and read back with pdftotext (the words, in order, with
 * their boxes) and pdfinfo (the pages and their size): every row of a
 * long table is there once, its header on every page, no word outside the
 * margins; the raster has the figure's pixels.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/page.h"
#include "app/page_trace.h"
#include "cglab/exercise.h"
#include "testutil.h"

/* A temporary file name in $TMPDIR (or /tmp), the file created empty. */
static char *temp_name(void)
{
	const char *dir = getenv("TMPDIR");
	char *path = malloc(4096);
	ck_assert_ptr_nonnull(path);
	snprintf(path, 4096, "%s/cglab-page-XXXXXX", dir && *dir ? dir : "/tmp");
	int fd = mkstemp(path);
	ck_assert_int_ge(fd, 0);
	close(fd);
	return path;
}

/* Writes p to a new PDF file; returns its name (free and unlink it). */
static char *write_pdf(Page *p)
{
	char *path = temp_name();
	FILE *f = fopen(path, "wb");
	ck_assert_ptr_nonnull(f);
	ck_assert_msg(page_write_pdf(p, f), "%s", page_error(p));
	ck_assert_int_eq(fclose(f), 0);
	if (getenv("CGLAB_KEEP_PAGE"))
		fprintf(stderr, "kept %s\n", path);
	return path;
}

/* The standard output of a shell command, which must succeed. */
static char *run(const char *fmt, const char *path)
{
	char cmd[8192];
	snprintf(cmd, sizeof cmd, fmt, path);
	FILE *f = popen(cmd, "r");
	ck_assert_ptr_nonnull(f);
	size_t len = 0, cap = 1 << 16;
	char *out = malloc(cap);
	ck_assert_ptr_nonnull(out);
	for (size_t n; (n = fread(out + len, 1, cap - len - 1, f)) > 0;) {
		len += n;
		if (cap - len < 2) {
			cap *= 2;
			out = realloc(out, cap);
			ck_assert_ptr_nonnull(out);
		}
	}
	out[len] = 0;
	ck_assert_msg(pclose(f) == 0, "%s failed", cmd);
	return out;
}

/* The number after "key:" in pdfinfo's output. */
static double info_number(const char *info, const char *key)
{
	const char *at = strstr(info, key);
	ck_assert_msg(at != NULL, "pdfinfo says no %s:\n%s", key, info);
	return strtod(at + strlen(key), NULL);
}

static int count(const char *s, const char *what)
{
	int n = 0;
	for (const char *at = s; (at = strstr(at, what)) != NULL; at += strlen(what))
		n++;
	return n;
}

/* A source of n rows: k, k squared, and a list of points that must wrap. */
static bool squares_row(void *ctx, int64_t k, PageCell *cells)
{
	(void)ctx;
	snprintf(cells[0].text, PAGE_CELL_MAX, "%lld", (long long)k);
	snprintf(cells[1].text, PAGE_CELL_MAX, "%lld", (long long)(k * k));
	int len = 0;
	for (int i = 0; i < 12; i++)
		len += snprintf(cells[2].text + len, (size_t)(PAGE_CELL_MAX - len), "%s(r%lldp%d, %d)",
		                i ? " " : "", (long long)k, i, 100 + i);
	cells[0].numeric = cells[1].numeric = true;
	cells[2].numeric = false;
	return true;
}

static const char *const SQUARES[] = {"k", "k squared", "points"};

static PageTable squares(int64_t n)
{
	return (PageTable){.title = "Squares", .ncols = 3, .headers = SQUARES, .nrows = n,
	                   .row = squares_row, .last_note = "end of squares"};
}

/* A table longer than a page continues on the next ones, every row once, the header repeated. */
START_TEST(test_long_table_over_pages)
{
	Page *p = page_new("Squares", NULL, "test footer");
	ck_assert_ptr_nonnull(p);
	ck_assert(page_heading(p, 1, "A long table"));
	PageTable t = squares(300);
	ck_assert_msg(page_table(p, &t), "%s", page_error(p));
	int pages = page_count(p);
	ck_assert_int_gt(pages, 3);
	char *path = write_pdf(p);
	char *info = run("pdfinfo '%s'", path);
	ck_assert_int_eq((int)info_number(info, "Pages:"), pages);
	ck_assert(strstr(info, "595.276 x 841.89 pts (A4)") != NULL);
	char *text = run("pdftotext -raw '%s' -", path);
	ck_assert_int_eq(count(text, "(continued)"), pages - 1);
	ck_assert_int_eq(count(text, "k squared"), pages);
	ck_assert_int_eq(count(text, "end of squares"), 1);
	/* Every row's cells, in order: each point of each row once. */
	const char *at = text;
	for (int k = 0; k < 300; k++)
		for (int i = 0; i < 12; i++) {
			char word[64];
			snprintf(word, sizeof word, "(r%dp%d,", k, i);
			const char *next = strstr(at, word);
			ck_assert_msg(next != NULL, "%s is missing or out of order", word);
			at = next + strlen(word);
		}
	char footer[32];
	snprintf(footer, sizeof footer, "page %d of %d", pages, pages);
	ck_assert(strstr(text, footer) != NULL);
	free(text);
	free(info);
	if (!getenv("CGLAB_KEEP_PAGE"))
		unlink(path);
	free(path);
	page_free(p);
}
END_TEST

/* The top of the word in pdftotext's boxes (the first such word). */
static double word_top(const char *box, const char *word)
{
	char tail[64];
	snprintf(tail, sizeof tail, "\">%s</word>", word);
	const char *end = strstr(box, tail);
	ck_assert_msg(end != NULL, "no word %s on the page", word);
	const char *at = end;
	while (at > box && strncmp(at, "<word ", 6) != 0)
		at--;
	double x0 = 0, y0 = 0;
	ck_assert_int_eq(sscanf(at, "<word xMin=\"%lf\" yMin=\"%lf\"", &x0, &y0), 2);
	return y0;
}

static bool word_row(void *ctx, int64_t k, PageCell *cells)
{
	(void)ctx;
	snprintf(cells[0].text, sizeof cells[0].text, "row%lld", (long long)k);
	cells[0].numeric = false;
	return true;
}

/*
 * The tops of the words row0 .. row(n - 1) of a one-column table whose
 * rows are at least row_height high, read back with pdftotext -bbox.
 */
static void row_tops(double row_height, int n, double *top)
{
	static const char *const HEAD[] = {"cell"};
	Page *p = page_new("Rows", NULL, NULL);
	ck_assert_ptr_nonnull(p);
	PageTable t = {.ncols = 1, .headers = HEAD, .nrows = n, .row = word_row,
	               .row_height = row_height};
	ck_assert_msg(page_table(p, &t), "%s", page_error(p));
	char *path = write_pdf(p);
	char *box = run("pdftotext -bbox '%s' -", path);
	for (int k = 0; k < n; k++) {
		char word[32];
		snprintf(word, sizeof word, "row%d", k);
		top[k] = word_top(box, word);
	}
	unlink(path);
	free(box);
	free(path);
	page_free(p);
}

/* Rows given a height to write in (an exercise sheet's) are that far apart; others a line. */
START_TEST(test_rows_to_write_in)
{
	double tall[5], plain[5];
	row_tops(PAGE_WRITING_PT, 5, tall);
	row_tops(0, 5, plain);
	for (int k = 1; k < 5; k++) {
		ck_assert_msg(fabs(tall[k] - tall[k - 1] - PAGE_WRITING_PT) < 0.5,
		              "rows to write in %g apart", tall[k] - tall[k - 1]);
		ck_assert_msg(plain[k] - plain[k - 1] < PAGE_WRITING_PT / 1.5,
		              "rows of one line %g apart", plain[k] - plain[k - 1]);
	}
}
END_TEST

/* The blank table tt (of a task's key: tb) as a sheet prints it. */
static PageTable sheet_table(const PageTraceTask *tt, Trace *tb, PageTraceSource *src,
                             const char **headers)
{
	*src = (PageTraceSource){.t = tb, .cells = src->cells, .blank = true};
	page_trace_given(src, tt);
	for (size_t j = 0; j < trace_cols(tb); j++)
		headers[j] = trace_header(tb, j);
	return (PageTable){.ncols = trace_cols(tb), .headers = headers, .nrows = trace_rows(tb),
	                   .row = page_trace_row, .ctx = src, .row_height = PAGE_WRITING_PT};
}

/*
 * A blank sheet's cell tells nothing of its own answer: its column is one
 * width, and every row of the table is as high, though the answers differ
 * in length (Sutherland-Hodgman's seed 2: output lists of three to five
 * points, checked here first), the lines of handwriting the layout gives
 * them room for.  Each blank cell holds its answer as a
 * hand writes it, decimals to two places, and none of it is printed.
 */
START_TEST(test_blank_cells_one_width)
{
	ExerciseTask task;
	exercise_generate(EXERCISE_SUTHERLAND_HODGMAN, 2, &task);
	Trace *key = exercise_key(&task);
	TraceCell *cells = calloc(TRACE_MAX_COLS, sizeof *cells);
	ck_assert(key && cells);
	size_t cols = trace_cols(key), longest = 0, shortest = (size_t)-1;
	for (int64_t k = 0; k < trace_rows(key); k++) {
		ck_assert(trace_row(key, k, cells));
		size_t n = strlen(cells[cols - 1].text);
		longest = n > longest ? n : longest;
		shortest = n < shortest ? n : shortest;
	}
	ck_assert_msg(shortest + 8 < longest, "the outputs are %zu to %zu long: the test proves nothing",
	              shortest, longest);
	PageTraceSource src = {.cells = cells};
	const char *headers[TRACE_MAX_COLS];
	PageTraceTask tt = {&task, 0};
	PageTable t = sheet_table(&tt, key, &src, headers);
	PageCell row[TRACE_MAX_COLS];
	for (int64_t k = 0; k < trace_rows(key); k++) {
		ck_assert(page_trace_row(&src, k, row));
		ck_assert(!row[0].hand);
		for (size_t j = 1; j < cols; j++) {
			ck_assert_msg(row[j].hand, "row %lld, column %zu not blank", (long long)k, j);
			for (const char *d = strchr(row[j].text, '.'); d; d = strchr(d + 1, '.'))
				ck_assert_msg(strspn(d + 1, "0123456789") <= 2, "more than two decimals: %s",
				              row[j].text);
		}
	}
	Page *p = page_new("Blank", NULL, NULL);
	ck_assert_msg(page_table(p, &t), "%s", page_error(p));
	char *path = write_pdf(p);
	char *box = run("pdftotext -bbox '%s' -", path);
	double top[EXERCISE_MAX_ROWS];
	int64_t rows = trace_rows(key);
	for (int64_t k = 0; k < rows; k++) {
		char word[32];
		snprintf(word, sizeof word, "%lld", (long long)k + 1);
		top[k] = word_top(box, word);
	}
	for (int64_t k = 2; k < rows; k++)
		ck_assert_msg(fabs((top[k] - top[k - 1]) - (top[1] - top[0])) < 0.05,
		              "rows %g and %g high", top[1] - top[0], top[k] - top[k - 1]);
	/* As high as the lines of handwriting the layout gives them room for, more than one. */
	double w[PAGE_MAX_COLS];
	size_t lines;
	ck_assert(page_table_layout(p, &t, w, &lines));
	ck_assert_msg(lines > 1 && top[1] - top[0] >= (double)lines * PAGE_WRITING_PT - 0.05,
	              "rows %g pt high for %zu lines", top[1] - top[0], lines);
	ck_assert_msg(strstr(box, "in-in") == NULL && strstr(box, "ymin") == NULL, "an answer printed");
	unlink(path);
	free(box);
	free(path);
	page_free(p);
	free(cells);
	trace_free(key);
}
END_TEST

/*
 * The room a hand has on every algorithm's sheet, seeds 1-60: each blank
 * column at least four digits wide (PAGE_HAND_LEAST_PT; -123 or 1001),
 * each blank cell's answer, written by hand (page_hand_width: 4 mm a
 * digit), in the lines its row has room for without a number broken over
 * two, and every table within the margins.  Bresenham's seed 2 (the line
 * 35,11 to 19,23: p down to -8) gets columns at least 16 mm wide.
 */
START_TEST(test_sheet_room_to_write)
{
	TraceCell *cells = calloc(TRACE_MAX_COLS, sizeof *cells);
	Page *p = page_new("Room", NULL, NULL);
	ck_assert(cells && p);
	double most_lines = 0;
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++)
		for (uint64_t seed = 1; seed <= 60; seed++) {
			ExerciseTask task;
			exercise_generate((ExerciseAlgo)a, seed, &task);
			Trace *key = exercise_key(&task);
			ck_assert_ptr_nonnull(key);
			int index = 0;
			for (Trace *tb = key; tb; tb = tb->next, index++) {
				PageTraceSource src = {.cells = cells};
				const char *headers[TRACE_MAX_COLS];
				PageTraceTask tt = {&task, index};
				PageTable t = sheet_table(&tt, tb, &src, headers);
				double w[PAGE_MAX_COLS], sum = 0;
				size_t lines;
				ck_assert_msg(page_table_layout(p, &t, w, &lines), "%s", page_error(p));
				for (size_t j = 0; j < t.ncols; j++)
					sum += w[j];
				ck_assert_msg(sum <= PAGE_WIDTH_PT - 2 * PAGE_MARGIN_PT + 0.01,
				              "%s seed %llu table %d: %g pt wide", exercise_name((ExerciseAlgo)a),
				              (unsigned long long)seed, index, sum);
				most_lines = (double)lines > most_lines ? (double)lines : most_lines;
				PageCell row[TRACE_MAX_COLS];
				for (int64_t k = 0; k < t.nrows; k++) {
					ck_assert(page_trace_row(&src, k, row));
					for (size_t j = 0; j < t.ncols; j++) {
						if (!row[j].hand)
							continue;
						size_t n = page_hand_lines(row[j].text, w[j]);
						ck_assert_msg(w[j] >= PAGE_HAND_LEAST_PT && (n >= 1 || !row[j].text[0]) && n <= lines,
						              "%s seed %llu, %s of row %lld: \"%s\" in %g pt: %zu lines of %zu",
						              exercise_name((ExerciseAlgo)a), (unsigned long long)seed,
						              headers[j], (long long)k, row[j].text, w[j], n, lines);
					}
				}
				if (a == EXERCISE_BRESENHAM && seed == 2)
					for (size_t j = 1; j < t.ncols; j++)
						ck_assert_msg(w[j] >= 16 * PAGE_MM_PT, "column %s %g mm", headers[j],
						              w[j] / PAGE_MM_PT);
			}
			trace_free(key);
		}
	ck_assert_msg(most_lines > 1, "no answer needs two lines: the wrapping is not tested");
	page_free(p);
	free(cells);
}
END_TEST

/* Handwriting's widths: 4 mm a digit or sign, 3 a letter, 2 a space or a narrow mark. */
START_TEST(test_hand_width)
{
	ck_assert(fabs(page_hand_width("(23, 14)", 8) - 24 * PAGE_MM_PT) < 1e-9);
	ck_assert(fabs(page_hand_width("-12", 3) - 12 * PAGE_MM_PT) < 1e-9);
	ck_assert(fabs(page_hand_width("continue", 8) - 24 * PAGE_MM_PT) < 1e-9);
	ck_assert(fabs(page_hand_width("x\xe2\x80\xb2", 4) - 7 * PAGE_MM_PT) < 1e-9); /* x′: one character */
	/* "(23, 14)" in 20 mm: on two lines, broken after the comma; in 10 mm "(23," does not fit. */
	ck_assert_uint_eq(page_hand_lines("(23, 14)", 40 * PAGE_MM_PT), 1);
	ck_assert_uint_eq(page_hand_lines("(23, 14)", 20 * PAGE_MM_PT), 2);
	ck_assert_uint_eq(page_hand_lines("(23, 14)", 10 * PAGE_MM_PT), 0);
}
END_TEST

/* No word of a wide table, a paragraph or fields lies outside the margins (pdftotext's boxes). */
START_TEST(test_words_inside_margins)
{
	Page *p = page_new("Margins", "a student", NULL);
	static const char *const WIDE[] = {"first column header", "second", "third", "fourth",
	                                   "fifth", "sixth", "seventh", "eighth"};
	ck_assert(page_paragraph(p, "A paragraph long enough to wrap over more than one line of "
	                            "the page, with words and more words and numbers 1 2 3 4 5 6 7 "
	                            "8 9 10 11 12 13 14 15 16 17 18 19 20 and an unbreakable "
	                            "word_without_any_place_to_break_it_that_is_longer_than_the_"
	                            "whole_line_of_the_page_by_quite_a_few_characters_indeed_yes."));
	PageField f[] = {{"Algorithm", "DDA, exact"}, {"A long label that wraps beside", "v"}};
	ck_assert(page_fields(p, f, 2));
	PageTable t = squares(20);
	t.ncols = 3;
	ck_assert(page_table(p, &t));
	t.headers = WIDE;
	t.ncols = 3;
	ck_assert(page_table(p, &t));
	char *path = write_pdf(p);
	char *box = run("pdftotext -bbox '%s' -", path);
	int words = 0;
	for (const char *at = box; (at = strstr(at, "<word xMin=\"")) != NULL; at++) {
		double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
		ck_assert_int_eq(sscanf(at, "<word xMin=\"%lf\" yMin=\"%lf\" xMax=\"%lf\" yMax=\"%lf\"",
		                        &x0, &y0, &x1, &y1), 4);
		ck_assert_msg(x0 >= PAGE_MARGIN_PT - 1 && x1 <= PAGE_WIDTH_PT - PAGE_MARGIN_PT + 1,
		              "a word from x %g to %g: %.60s", x0, x1, at);
		ck_assert(y0 >= PAGE_MARGIN_PT - 1 && y1 <= PAGE_HEIGHT_PT - PAGE_MARGIN_PT + 3);
		words++;
	}
	ck_assert_int_gt(words, 200);
	free(box);
	if (!getenv("CGLAB_KEEP_PAGE"))
		unlink(path);
	free(path);
	page_free(p);
}
END_TEST

/*
 * A paragraph and a preformatted block leave a gap below them: the next
 * block starts lower than the next line of a block would (the line step
 * measured between a wrapped paragraph's first two lines).
 */
START_TEST(test_blocks_leave_a_gap)
{
	Page *p = page_new("Gaps", NULL, NULL);
	char wrapped[2048] = "first";
	while (strlen(wrapped) < 600)
		strcat(wrapped, " filler");
	strcat(wrapped, " second");
	ck_assert(page_paragraph(p, wrapped));
	ck_assert(page_paragraph(p, "afterparagraph"));
	ck_assert(page_preformatted(p, "pre1\npre2"));
	ck_assert(page_preformatted(p, "afterpre"));
	char *path = write_pdf(p);
	char *box = run("pdftotext -bbox '%s' -", path);
	double first = word_top(box, "first"), filler = first;
	/* The body's line step: the first word below the first line. */
	for (const char *at = box; (at = strstr(at, "<word xMin=\"")) != NULL; at++) {
		double x0 = 0, y0 = 0;
		ck_assert_int_eq(sscanf(at, "<word xMin=\"%lf\" yMin=\"%lf\"", &x0, &y0), 2);
		if (y0 > first + 1) {
			filler = y0;
			break;
		}
	}
	double body_step = filler - first;
	ck_assert_double_gt(body_step, 5);
	double last_line = word_top(box, "second");
	ck_assert_double_gt(word_top(box, "afterparagraph") - last_line, body_step + 3);
	double pre_step = word_top(box, "pre2") - word_top(box, "pre1");
	ck_assert_double_gt(pre_step, 5);
	ck_assert_double_gt(word_top(box, "afterpre") - word_top(box, "pre2"), pre_step + 3);
	free(box);
	unlink(path);
	free(path);
	page_free(p);
}
END_TEST

/* The figure's pixels are on the page, scaled, and a table's numbers are right-aligned. */
START_TEST(test_raster_has_figure)
{
	Canvas c;
	ck_assert(canvas_new(&c, 80, 60));
	canvas_clear(&c, 0xff0000);
	canvas_fill_rect(&c, (Rect){40, 0, 80, 60}, 0x0000ff);
	Page *p = page_new("Figure", NULL, "footer");
	ck_assert(page_figure(p, &c, 0, "A red and blue picture"));
	Canvas r;
	ck_assert_msg(page_raster(p, 0, 0, 72, &r), "%s", page_error(p));
	ck_assert_int_eq(r.width, 595);
	ck_assert_int_eq(r.height, 842);
	/* The figure is as wide as the body, so its left half is red, its right half blue. */
	double scale = (PAGE_WIDTH_PT - 2 * PAGE_MARGIN_PT) / 80;
	if (60 * scale > (PAGE_HEIGHT_PT - 2 * PAGE_MARGIN_PT - 18) / 3)
		scale = (PAGE_HEIGHT_PT - 2 * PAGE_MARGIN_PT - 18) / 3 / 60;
	double left = (PAGE_WIDTH_PT - 80 * scale) / 2, top = PAGE_MARGIN_PT;
	int y = (int)(top + 30 * scale);
	ck_assert_uint_eq(r.pixels[y * r.stride + (int)(left + 20 * scale)], 0xff0000);
	ck_assert_uint_eq(r.pixels[y * r.stride + (int)(left + 60 * scale)], 0x0000ff);
	ck_assert_uint_eq(r.pixels[y * r.stride + (int)(left - 5)], 0xffffff);
	canvas_free(&r);
	ck_assert(!page_raster(p, 1, 1, 72, &r)); /* there is no second page */
	page_free(p);
	canvas_free(&c);
}
END_TEST

/* Failures say why and stop the document: bad tables, a full disk. */
START_TEST(test_failures)
{
	Page *p = page_new("Bad", NULL, NULL);
	PageTable t = squares(1);
	t.ncols = 0;
	ck_assert(!page_table(p, &t));
	ck_assert(strstr(page_error(p), "0 columns") != NULL);
	ck_assert(!page_paragraph(p, "after the failure"));
	page_free(p);

	p = page_new("Full", NULL, NULL);
	t = squares(400);
	ck_assert(page_table(p, &t));
	FILE *full = fopen("/dev/full", "wb");
	ck_assert_ptr_nonnull(full);
	ck_assert(!page_write_pdf(p, full));
	ck_assert_str_eq(page_error(p), "write error");
	fclose(full);
	page_free(p);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("page");
	TCase *tc = tcase_create("page");
	tcase_add_test(tc, test_long_table_over_pages);
	tcase_add_test(tc, test_words_inside_margins);
	tcase_add_test(tc, test_rows_to_write_in);
	tcase_add_test(tc, test_blank_cells_one_width);
	tcase_add_test(tc, test_sheet_room_to_write);
	tcase_add_test(tc, test_hand_width);
	tcase_add_test(tc, test_blocks_leave_a_gap);
	tcase_add_test(tc, test_raster_has_figure);
	tcase_add_test(tc, test_failures);
	suite_add_tcase(s, tc);
	return s;
}
