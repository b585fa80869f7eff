/*
 * What --check writes of a submission and where (src/check/escape.c,
 * src/check/compilemsg.c, src/check/scratch.c): the report's bytes cannot
 * act on the teacher's terminal or break CSV and JSON, the compiler's
 * messages are read whole, and the scratch directory's files are
 * made, copied and removed without following a link another process
 * planted there.
 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check/compilemsg.h"
#include "check/escape.h"
#include "check/scratch.h"
#include "testutil.h"

static char buf[512];

static const char *esc(const char *s, EscapeMode mode)
{
	escape_str(s, mode, buf, sizeof buf);
	return buf;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Terminal controls (ESC, BEL, CSI as C1, DEL), a bidi override and bad UTF-8 become \xHH. */
START_TEST(line_escapes_controls)
{
	ck_assert_str_eq(esc("a\033]0;t\007b", ESCAPE_LINE), "a\\x1b]0;t\\x07b");
	ck_assert_str_eq(esc("x\302\233y\177", ESCAPE_LINE), "x\\xc2\\x9by\\x7f");
	ck_assert_str_eq(esc("\342\200\256evil", ESCAPE_LINE), "\\xe2\\x80\\xaeevil");
	ck_assert_str_eq(esc("\377\300\257\355\240\200", ESCAPE_LINE),
	                 "\\xff\\xc0\\xaf\\xed\\xa0\\x80"); /* stray, overlong, surrogate */
	ck_assert_str_eq(esc("r\rn\n", ESCAPE_LINE), "r\\x0dn\\x0a");
	ck_assert_str_eq(esc("cut \303", ESCAPE_LINE), "cut \\xc3");
}
END_TEST

/* Printable text, UTF-8 included, passes unchanged; messages keep their newlines and tabs. */
START_TEST(printable_passes)
{
	ck_assert_str_eq(esc("línea_ok.c: 12 | x\ty", ESCAPE_LINE), "línea_ok.c: 12 | x\ty");
	ck_assert_str_eq(esc("€ 𝄞 \\n", ESCAPE_LINE), "€ 𝄞 \\n");
	ck_assert_str_eq(esc("a.c:1: error\n  1 | \033x\n", ESCAPE_LINES),
	                 "a.c:1: error\n  1 | \\x1bx\n");
}
END_TEST

/* A CSV field's inside: quotes doubled, CR and LF spaces, controls escaped. */
START_TEST(csv_field_inside)
{
	ck_assert_str_eq(esc("a \"b\"\r\nc\033", ESCAPE_CSV), "a \"\"b\"\"  c\\x1b");
}
END_TEST

/* A JSON string's inside is valid UTF-8 and valid JSON whatever the bytes. */
START_TEST(json_string_inside)
{
	ck_assert_str_eq(esc("q\"b\\\n\033\302\233\342\200\256é", ESCAPE_JSON),
	                 "q\\\"b\\\\\\u000a\\u001b\\u009b\\u202eé");
	ck_assert_str_eq(esc("\377x\303", ESCAPE_JSON), "\\ufffdx\\ufffd");
}
END_TEST

/* escape_str cuts to its buffer and always terminates. */
START_TEST(str_cut)
{
	char small[6];
	escape_str("\033\033", ESCAPE_LINE, small, sizeof small);
	ck_assert_str_eq(small, "\\x1b\\");
	escape_str("\303\251\303\251\303\251", ESCAPE_LINE, small, sizeof small);
	ck_assert_str_eq(small, "\303\251\303\251");
	escape_str("abcdefgh", ESCAPE_LINE, small, sizeof small);
	ck_assert_str_eq(small, "abcde");
}
END_TEST

static char dir[1024], path[1200], target[1100];

static void make_dir(void)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(dir, sizeof dir, "%s/cglab-scratch-XXXXXX", tmp && *tmp ? tmp : "/tmp");
	ck_assert_ptr_nonnull(mkdtemp(dir));
	snprintf(target, sizeof target, "%s/target", dir);
	FILE *f = fopen(target, "w");
	ck_assert_ptr_nonnull(f);
	fputs("the teacher's file\n", f);
	fclose(f);
}

static void target_untouched(void)
{
	char *text = test_read_file(target, NULL);
	ck_assert_ptr_nonnull(text);
	ck_assert_str_eq(text, "the teacher's file\n");
	free(text);
}

/* A link planted where a case file is to be made is refused, its target untouched. */
START_TEST(write_refuses_link)
{
	make_dir();
	snprintf(path, sizeof path, "%s/canvas", dir);
	ck_assert_int_eq(symlink(target, path), 0);
	ck_assert(!scratch_write(path, "x", 1, 0644));
	ck_assert_ptr_null(scratch_create(path));
	target_untouched();
	unlink(path);
	ck_assert(scratch_write(path, "abc", 3, 0600));
	struct stat st;
	ck_assert_int_eq(stat(path, &st), 0);
	ck_assert_int_eq(st.st_size, 3);
	ck_assert_int_eq(st.st_mode & 0777, 0600);
	ck_assert(!scratch_write(path, "x", 1, 0644)); /* never replaces */
	scratch_remove(dir);
	ck_assert_int_eq(access(dir, F_OK), -1);
}
END_TEST

/* The compiled program is copied only when it is a regular file, not a link or a FIFO. */
START_TEST(copy_refuses_link_and_fifo)
{
	make_dir();
	char to[1100];
	snprintf(path, sizeof path, "%s/program", dir);
	snprintf(to, sizeof to, "%s/copy", dir);
	ck_assert_int_eq(symlink(target, path), 0);
	ck_assert(!scratch_copy(path, to, 0755, 1 << 20));
	ck_assert_int_eq(access(to, F_OK), -1);
	unlink(path);
	ck_assert_int_eq(mkfifo(path, 0600), 0);
	ck_assert(!scratch_copy(path, to, 0755, 1 << 20));
	ck_assert_int_eq(errno, EINVAL);
	unlink(path);
	ck_assert(scratch_copy(target, to, 0755, 1 << 20));
	char *text = test_read_file(to, NULL);
	ck_assert_str_eq(text, "the teacher's file\n");
	free(text);
	unlink(to);
	ck_assert(!scratch_copy(target, to, 0755, 5));
	ck_assert_int_eq(errno, EFBIG);
	ck_assert_int_eq(access(to, F_OK), -1);
	scratch_remove(dir);
}
END_TEST

/* Removing a tree removes a planted link to a directory, never what it points to. */
START_TEST(remove_does_not_follow)
{
	make_dir();
	char outside[1100], sub[1200];
	snprintf(outside, sizeof outside, "%s-outside", dir);
	ck_assert_int_eq(mkdir(outside, 0700), 0);
	snprintf(path, sizeof path, "%s/keep", outside);
	ck_assert(scratch_write(path, "k", 1, 0644));
	snprintf(sub, sizeof sub, "%s/case1", dir);
	ck_assert_int_eq(mkdir(sub, 0700), 0);
	snprintf(path, sizeof path, "%s/case1/link", dir);
	ck_assert_int_eq(symlink(outside, path), 0);
	snprintf(path, sizeof path, "%s/case2", dir);
	ck_assert_int_eq(symlink(outside, path), 0);
	scratch_remove(dir);
	ck_assert_int_eq(access(dir, F_OK), -1);
	snprintf(path, sizeof path, "%s/keep", outside);
	ck_assert_int_eq(access(path, F_OK), 0);
	scratch_remove(outside);
	ck_assert_int_eq(access(outside, F_OK), -1);
}
END_TEST

/*
 * The compiler's messages are read to their length: a NUL (a compiler
 * quoting a stray byte) neither ends them nor is copied raw, and the
 * lines about other files are left out.
 */
START_TEST(compile_messages_past_nul)
{
	static const char out[] = "a.c:1:5: error: stray \0 here\n"
	                          "other.c:2:1: error: not yours\n"
	                          "    2 | int q;\n"
	                          "a.c:3:1: error: the second\n"
	                          "    3 | x\0y\n"
	                          "collect2: error: ld returned 1 exit status\n";
	char msg[400];
	compile_filter(out, sizeof out - 1, "a.c", "hw/Ann.c", msg, sizeof msg);
	ck_assert_str_eq(msg, "hw/Ann.c:1:5: error: stray \\x00 here\n"
	                      "hw/Ann.c:3:1: error: the second\n"
	                      "    3 | x\\x00y\n"
	                      "collect2: error: ld returned 1 exit status\n");
	/* No room for the first line: nothing, not a part of it. */
	compile_filter(out, sizeof out - 1, "a.c", "hw/Ann.c", msg, 20);
	ck_assert_str_eq(msg, "");
}
END_TEST

/*
 * The limit that stopped the compiler, from the kernel's evidence only:
 * the signal that ended the command or a program of gcc's driver (SIGKILL
 * counting only with the CPU used up), and the words of a refused
 * allocation only with half the memory limit resident.
 */
START_TEST(compile_limit_from_evidence_only)
{
	const long long gib = 1LL << 30;
	CompileEvidence e = {.cpu_limit_ms = 10000, .as_bytes = gib};
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_NONE);
	e.tool_signal = SIGXCPU;
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_CPU);
	e.tool_signal = SIGXFSZ;
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_FSIZE);
	e.signal = SIGXCPU; /* the command's own comes first */
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_CPU);
	e = (CompileEvidence){.signal = SIGKILL, .cpu_ms = 9999, .cpu_limit_ms = 10000, .as_bytes = gib};
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_NONE);
	e.cpu_ms = 10000;
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_CPU);
	e = (CompileEvidence){.memory_words = true, .peak_rss = gib / 2 - 1, .as_bytes = gib};
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_NONE);
	e.peak_rss = gib / 2;
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_MEMORY);
	e.memory_words = false;
	ck_assert_int_eq(compile_limit_of(&e), COMPILE_LIMIT_NONE);
}
END_TEST

/* The wrapper's records: exit statuses a line, the first over 128 a signal. */
START_TEST(compile_tool_signal_reads_statuses)
{
	ck_assert_int_eq(compile_tool_signal("0\n1\n", 4), 0);
	ck_assert_int_eq(compile_tool_signal("0\n153\n152\n", 10), SIGXFSZ);
	ck_assert_int_eq(compile_tool_signal("152", 3), SIGXCPU); /* no newline at the end */
	static const char odd[] = "x152\n1520\n128\n193\n152"; /* not statuses, 128, 128 + 65 */
	ck_assert_int_eq(compile_tool_signal(odd, sizeof odd - 1), SIGXCPU);
	ck_assert_int_eq(compile_tool_signal("", 0), 0);
}
END_TEST

/* The words of a refused allocation anywhere in the stream, split between pieces too. */
START_TEST(compile_scan_reads_every_piece)
{
	static const char words[] = "cc1: virtual memory exhausted: Cannot allocate memory\n";
	for (size_t cut = 0; cut < sizeof words - 1; cut++) {
		CompileScan s = {0};
		char warnings[9000]; /* more than the 8 KiB kept to be shown */
		memset(warnings, 'w', sizeof warnings);
		compile_scan(&s, warnings, sizeof warnings);
		compile_scan(&s, words, cut);
		compile_scan(&s, words + cut, 1);
		compile_scan(&s, words + cut + 1, sizeof words - 2 - cut);
		ck_assert_msg(s.memory_words, "cut at %zu", cut);
	}
	CompileScan s = {0};
	compile_scan(&s, "memory exhauste", 15);
	compile_scan(&s, "out of memor", 12);
	ck_assert(!s.memory_words);
	compile_scan(&s, "y", 1);
	ck_assert(s.memory_words);
}
END_TEST

/*
 * The compiler's words of a limit, which a submission can have printed as
 * any line it likes (a #line file name "x\ncc1: ...", an assembler
 * .error), are not shown but on the submission's own lines.
 */
START_TEST(compile_filter_shows_no_limit_words)
{
	static const char out[] = "x\n"
	                          "cc: internal compiler error: File size limit exceeded signal "
	                          "terminated program as\n"
	                          ":1:2: error: #error stopped\n"
	                          "cc1: out of memory allocating 6 bytes\n"
	                          "a.c:1:2: error: #error CPU time limit exceeded\n"
	                          "collect2: error: ld returned 1 exit status\n";
	char msg[500];
	compile_filter(out, sizeof out - 1, "a.c", "hw/Ann.c", msg, sizeof msg);
	ck_assert_str_eq(msg, "hw/Ann.c:1:2: error: #error CPU time limit exceeded\n"
	                      "collect2: error: ld returned 1 exit status\n");
}
END_TEST

/* A source holding a NUL is refused at its line. */
START_TEST(source_nul_is_found)
{
	ck_assert_uint_eq(source_nul_line("int x;\nint y;\n", 14), 0);
	ck_assert_uint_eq(source_nul_line("int x;\nint\0 y;\n", 15), 2);
	ck_assert_uint_eq(source_nul_line("\0", 1), 1);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("check_safety");
	TCase *t = tcase_create("escape");
	tcase_add_test(t, line_escapes_controls);
	tcase_add_test(t, printable_passes);
	tcase_add_test(t, csv_field_inside);
	tcase_add_test(t, json_string_inside);
	tcase_add_test(t, str_cut);
	tcase_add_test(t, compile_messages_past_nul);
	tcase_add_test(t, compile_limit_from_evidence_only);
	tcase_add_test(t, compile_tool_signal_reads_statuses);
	tcase_add_test(t, compile_scan_reads_every_piece);
	tcase_add_test(t, compile_filter_shows_no_limit_words);
	tcase_add_test(t, source_nul_is_found);
	suite_add_tcase(s, t);
	t = tcase_create("scratch");
	tcase_add_test(t, write_refuses_link);
	tcase_add_test(t, copy_refuses_link_and_fifo);
	tcase_add_test(t, remove_does_not_follow);
	suite_add_tcase(s, t);
	return s;
}
