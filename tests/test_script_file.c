/*
 * Event scripts read from files (app/script_file.h): both passes give the
 * steps the script parses to, from a regular file, a pipe or standard
 * input; what is not a regular file is copied where no name is left; a bad
 * line or one too long is refused by the first pass; and a replay's memory
 * does not grow with the script (cglab itself, its peak resident memory).
 */

#define _DEFAULT_SOURCE /* wait4 */

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/script_file.h"
#include "testutil.h"

/* The steps a replay handed on, copied (their labels are freed after). */
static bool collect(void *ctx, const ScriptStep *st, char *err, size_t errlen)
{
	(void)err, (void)errlen;
	Script *s = ctx;
	s->steps = realloc(s->steps, (s->n + 1) * sizeof *s->steps);
	ck_assert_ptr_nonnull(s->steps);
	s->steps[s->n] = *st;
	s->steps[s->n].label = st->label ? strdup(st->label) : NULL;
	s->n++;
	return true;
}

/* The text the first pass handed to its sink, a newline after each line. */
typedef struct {
	char *text;
	size_t len;
} Seen;

static void seen_line(void *ctx, const char *line, size_t len)
{
	Seen *s = ctx;
	s->text = realloc(s->text, s->len + len + 2);
	ck_assert_ptr_nonnull(s->text);
	memcpy(s->text + s->len, line, len);
	s->len += len;
	s->text[s->len++] = '\n';
	s->text[s->len] = 0;
}

/* The steps of text as script_parse gives them equal got's. */
static void same_steps(const char *text, const Script *got)
{
	Script want;
	char err[256];
	ck_assert_msg(script_parse(text, &want, err, sizeof err), "%s", err);
	ck_assert_uint_eq(got->n, want.n);
	for (size_t i = 0; i < want.n; i++) {
		const ScriptStep *a = &got->steps[i], *b = &want.steps[i];
		ck_assert_msg(a->kind == b->kind && a->type == b->type && a->button == b->button &&
		                  a->mods == b->mods && a->line == b->line && a->a == b->a &&
		                  a->b == b->b,
		              "step %zu (line %d) differs", i, b->line);
		ck_assert_str_eq(a->label ? a->label : "", b->label ? b->label : "");
	}
	script_free(&want);
}

/* Opens path, checks what the sink saw is text, and replays it twice into same_steps. */
static void read_both_passes(const char *path, const char *text)
{
	ScriptFile sf;
	Seen seen = {0};
	char err[512];
	ck_assert_int_eq(script_file_open(&sf, path, seen_line, &seen, err, sizeof err), SCRIPT_OK);
	ck_assert_str_eq(seen.text, text);
	for (int pass = 0; pass < 2; pass++) {
		Script got = {0};
		ck_assert_msg(script_file_replay(&sf, collect, &got, err, sizeof err) == SCRIPT_OK, "%s",
		              err);
		same_steps(text, &got);
		script_free(&got);
	}
	script_file_close(&sf);
	free(seen.text);
}

static const char sample[] = "# a sample\n"
                             "click 1 10 20\n"
                             "\n"
                             "key ctrl+e\n"
                             "menu Flood fill\n"
                             "motion -1000000000 1000000000\n"
                             "tick 40\n";

/* Files in dir other than . and .. */
static int entries(const char *dir)
{
	DIR *d = opendir(dir);
	ck_assert_ptr_nonnull(d);
	int n = 0;
	for (struct dirent *e; (e = readdir(d));)
		n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
	closedir(d);
	return n;
}

/* A scratch directory made TMPDIR, so that a copy left behind shows. */
static char scratch[4096];

static void scratch_setup(void)
{
	test_make_tmpdir(scratch, sizeof scratch, "scriptfile");
	setenv("TMPDIR", scratch, 1);
}

static void scratch_teardown(void)
{
	char *old = strdup(scratch), *slash = strrchr(old, '/');
	*slash = 0;
	setenv("TMPDIR", old, 1);
	free(old);
	test_remove_tree(scratch);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

START_TEST(regular_file)
{
	char path[4200];
	snprintf(path, sizeof path, "%s/s.txt", scratch);
	FILE *f = fopen(path, "w");
	fputs(sample, f);
	fclose(f);
	read_both_passes(path, sample);
	ck_assert_int_eq(entries(scratch), 1);
	/* A regular file is read again, not copied: the replay reads its inode. */
	ScriptFile sf;
	char err[512];
	ck_assert_int_eq(script_file_open(&sf, path, NULL, NULL, err, sizeof err), SCRIPT_OK);
	struct stat file, replayed;
	ck_assert_int_eq(stat(path, &file), 0);
	ck_assert_int_eq(fstat(fileno(sf.f), &replayed), 0);
	ck_assert(file.st_dev == replayed.st_dev && file.st_ino == replayed.st_ino);
	script_file_close(&sf);
}
END_TEST

/*
 * A pipe fed by a child with about 300 KiB of clicks (more than a block of
 * 64 KiB): *text is what the child writes (free it), *pid the child, and
 * the pipe's read end is returned.
 */
static int pipe_of_clicks(char **text, pid_t *pid)
{
	size_t cap = 300 * 1024, len = 0;
	*text = malloc(cap);
	ck_assert_ptr_nonnull(*text);
	for (int i = 0; len + 64 < cap; i++)
		len += (size_t)snprintf(*text + len, cap - len, "click 1 %d %d\n", i, -i);
	int fds[2];
	ck_assert_int_eq(pipe(fds), 0);
	*pid = fork();
	if (*pid == 0) {
		close(fds[0]);
		_exit(write(fds[1], *text, len) == (ssize_t)len ? 0 : 1);
	}
	close(fds[1]);
	return fds[0];
}

/*
 * A pipe fed by a child with more than a block (64 KiB) of lines, read as
 * /dev/fd/N (as a process substitution is): both passes give its steps and
 * no file is left in TMPDIR, even while the copy is open.
 */
START_TEST(pipe_copied_without_a_name)
{
	char *text;
	pid_t pid;
	int in = pipe_of_clicks(&text, &pid);
	char path[64];
	snprintf(path, sizeof path, "/dev/fd/%d", in);
	ScriptFile sf;
	char err[512];
	ck_assert_int_eq(script_file_open(&sf, path, NULL, NULL, err, sizeof err), SCRIPT_OK);
	ck_assert_int_eq(entries(scratch), 0);
	Script got = {0};
	ck_assert_int_eq(script_file_replay(&sf, collect, &got, err, sizeof err), SCRIPT_OK);
	same_steps(text, &got);
	script_free(&got);
	script_file_close(&sf);
	close(in);
	int status;
	waitpid(pid, &status, 0);
	ck_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	ck_assert_int_eq(entries(scratch), 0);
	free(text);
}
END_TEST

/*
 * The copy of a pipe that cannot be written (a file size limit of 64 KiB,
 * SIGXFSZ ignored, 300 KiB of script) fails with the write's own reason.
 * The limit and the ignored signal are a child's, so that they never
 * outlast the test (the test's own process with CK_FORK=no): it sends its
 * error back on a pipe.
 */
START_TEST(copy_write_error_reason)
{
	char *text;
	pid_t pid;
	int in = pipe_of_clicks(&text, &pid);
	char path[64], want[128];
	snprintf(path, sizeof path, "/dev/fd/%d", in);
	snprintf(want, sizeof want, "%s: cannot keep a copy of the script: %s", path, strerror(EFBIG));
	int back[2];
	ck_assert_int_eq(pipe(back), 0);
	pid_t opener = fork();
	ck_assert_int_ge(opener, 0);
	if (opener == 0) {
		close(back[0]);
		signal(SIGXFSZ, SIG_IGN);
		struct rlimit fsize = {64 << 10, 64 << 10};
		ScriptFile sf;
		char err[512] = "";
		if (setrlimit(RLIMIT_FSIZE, &fsize) != 0)
			_exit(3);
		if (script_file_open(&sf, path, NULL, NULL, err, sizeof err) != SCRIPT_ERR_RUNTIME)
			_exit(4);
		size_t len = strlen(err);
		_exit(write(back[1], err, len) == (ssize_t)len ? 0 : 5);
	}
	close(back[1]);
	char err[512];
	ssize_t got = read(back[0], err, sizeof err - 1);
	close(back[0]);
	int status;
	ck_assert_int_eq(waitpid(opener, &status, 0), opener);
	ck_assert_msg(WIFEXITED(status) && WEXITSTATUS(status) == 0, "the opener ended: %d", status);
	ck_assert_int_ge(got, 0);
	err[got] = 0;
	ck_assert_str_eq(err, want);
	close(in);
	kill(pid, SIGKILL);
	waitpid(pid, NULL, 0);
	ck_assert_int_eq(entries(scratch), 0);
	free(text);
}
END_TEST

/* "-" is standard input: a pipe, copied, and a regular file read from where stdin is. */
START_TEST(standard_input)
{
	int saved = dup(0), fds[2];
	ck_assert_int_eq(pipe(fds), 0);
	ck_assert_int_eq(write(fds[1], sample, strlen(sample)), (ssize_t)strlen(sample));
	close(fds[1]);
	dup2(fds[0], 0);
	close(fds[0]);
	read_both_passes("-", sample);
	ck_assert_int_eq(entries(scratch), 0);

	char path[4200];
	snprintf(path, sizeof path, "%s/in.txt", scratch);
	FILE *f = fopen(path, "w");
	fputs("click 1 1 1\n", f);
	fputs(sample, f);
	fclose(f);
	int fd = open(path, O_RDONLY);
	dup2(fd, 0);
	close(fd);
	clearerr(stdin);
	ck_assert_int_eq(lseek(0, (off_t)strlen("click 1 1 1\n"), SEEK_SET), 12);
	read_both_passes("-", sample);
	dup2(saved, 0);
	close(saved);
	clearerr(stdin);
}
END_TEST

/* A bad line, past the first block, is refused with its file and line; nothing open is left. */
START_TEST(bad_line_refused)
{
	char path[4200];
	snprintf(path, sizeof path, "%s/bad.txt", scratch);
	FILE *f = fopen(path, "w");
	for (int i = 0; i < 20000; i++)
		fputs("key a\n", f);
	fputs("click 1 x 5\nkey a\n", f);
	fclose(f);
	ScriptFile sf;
	char err[512], want[4300];
	ck_assert_int_eq(script_file_open(&sf, path, NULL, NULL, err, sizeof err), SCRIPT_ERR_BAD);
	snprintf(want, sizeof want, "%s:20001: expected integer coordinates X Y within +-1000000000",
	         path);
	ck_assert_str_eq(err, want);
	ck_assert_ptr_null(sf.f);
}
END_TEST

/*
 * A line may have SCRIPT_MAX_LINE bytes (a comment as long, across a block's
 * end), not one more: the first pass refuses it, naming its line.
 */
START_TEST(line_limit)
{
	char path[4200];
	snprintf(path, sizeof path, "%s/long.txt", scratch);
	for (int extra = 0; extra < 2; extra++) {
		FILE *f = fopen(path, "w");
		for (int i = 0; i < 9350; i++) /* 65450 bytes: the long line crosses 65536 */
			fputs("tick 0\n", f);
		fputc('#', f);
		for (int i = 1; i < SCRIPT_MAX_LINE + extra; i++)
			fputc('x', f);
		fputs("\nkey a\n", f);
		fclose(f);
		ScriptFile sf;
		char err[512];
		ScriptStatus st = script_file_open(&sf, path, NULL, NULL, err, sizeof err);
		if (!extra) {
			ck_assert_msg(st == SCRIPT_OK, "%s", err);
			Script got = {0};
			ck_assert_int_eq(script_file_replay(&sf, collect, &got, err, sizeof err), SCRIPT_OK);
			ck_assert_uint_eq(got.n, 9351);
			ck_assert_int_eq(got.steps[9350].line, 9352);
			script_free(&got);
			script_file_close(&sf);
		} else {
			char want[4300];
			snprintf(want, sizeof want, "%s:9351: longer than the 4096 bytes a line may have",
			         path);
			ck_assert_int_eq(st, SCRIPT_ERR_BAD);
			ck_assert_str_eq(err, want);
		}
	}
}
END_TEST

/* cglab's peak resident memory (KiB) replaying bytes bytes of line (with its newline) in Lines. */
static long replay_rss(const char *line, size_t bytes)
{
	char path[4200], out[4200];
	snprintf(path, sizeof path, "%s/keys.txt", scratch);
	snprintf(out, sizeof out, "%s/keys.ppm", scratch);
	FILE *f = fopen(path, "w");
	ck_assert_ptr_nonnull(f);
	for (size_t n = 0; n + strlen(line) <= bytes; n += strlen(line))
		fputs(line, f);
	ck_assert_int_eq(fclose(f), 0);
	const char *cglab = getenv("CGLAB");
	ck_assert_ptr_nonnull(cglab);
	pid_t pid = fork();
	if (pid == 0) {
		execl(cglab, cglab, "--render", "lines", "--size", "8x8", "--script", path, "-o", out,
		      (char *)NULL);
		_exit(127);
	}
	int status;
	struct rusage ru;
	ck_assert_int_eq(wait4(pid, &status, 0, &ru), pid);
	ck_assert_msg(WIFEXITED(status) && WEXITSTATUS(status) == 0, "cglab failed: %d", status);
	unlink(path);
	unlink(out);
	return ru.ru_maxrss;
}

/*
 * 64 MiB of script (six million events, 146 MiB of steps when a replay kept
 * them all, and refused past 2^20 events before that) replay in the memory
 * of 1 MiB, give or take REPLAY_SLACK_KIB: a replay holds a line, not the
 * script.  The events are motions to where the pointer is, which the replay
 * delivers to no lab: what a lab keeps of the events it is given (its
 * history, for Undo) is the lab's, not the replay's.  (Under
 * AddressSanitizer, freed memory is held in quarantine: its size is set to
 * 0 for cglab here; see make_suite.)
 */
enum { REPLAY_SLACK_KIB = 4096 };

START_TEST(replay_memory_bounded)
{
	long small = replay_rss("motion 1 1\n", 1 << 20), big = replay_rss("motion 1 1\n", 64 << 20);
	printf("peak resident memory: %ld KiB replaying 1 MiB, %ld KiB replaying 64 MiB\n", small,
	       big);
	ck_assert_msg(big - small < REPLAY_SLACK_KIB, "%ld KiB for 1 MiB, %ld KiB for 64 MiB", small,
	              big);
}
END_TEST

/*
 * The same key pressed again and again (8 MiB of "key a", 1.4 million
 * choices of the Accumulating DDA) is one entry of the Lines lab's Undo
 * history (src/app/history.h), so the replay's memory is that of 1 MiB:
 * when each was an entry of its own (64 bytes), 8 MiB took 60 MiB
 * more (78 MiB against 18 MiB).
 */
START_TEST(repeated_key_memory_bounded)
{
	long small = replay_rss("key a\n", 1 << 20), big = replay_rss("key a\n", 8 << 20);
	printf("peak resident memory: %ld KiB replaying 1 MiB of key a, %ld KiB replaying 8 MiB\n",
	       small, big);
	ck_assert_msg(big - small < REPLAY_SLACK_KIB, "%ld KiB for 1 MiB, %ld KiB for 8 MiB", small,
	              big);
}
END_TEST

Suite *make_suite(void)
{
	/* The sanitizers' quarantine of freed memory would grow with the script: none here. */
	const char *asan = getenv("ASAN_OPTIONS");
	char opts[1024];
	snprintf(opts, sizeof opts, "%s%squarantine_size_mb=0", asan ? asan : "", asan ? ":" : "");
	setenv("ASAN_OPTIONS", opts, 1);
	Suite *s = suite_create("script_file");
	TCase *tc = tcase_create("script_file");
	tcase_add_checked_fixture(tc, scratch_setup, scratch_teardown);
	tcase_add_test(tc, regular_file);
	tcase_add_test(tc, pipe_copied_without_a_name);
	tcase_add_test(tc, standard_input);
	tcase_add_test(tc, bad_line_refused);
	tcase_add_test(tc, line_limit);
	tcase_add_test(tc, replay_memory_bounded);
	tcase_add_test(tc, repeated_key_memory_bounded);
	suite_add_tcase(s, tc);
	TCase *errors = tcase_create("write_errors");
	tcase_add_checked_fixture(errors, scratch_setup, scratch_teardown);
	tcase_add_test(errors, copy_write_error_reason);
	suite_add_tcase(s, errors);
	return s;
}
