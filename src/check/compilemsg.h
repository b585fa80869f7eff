#ifndef CGLAB_CHECK_COMPILEMSG_H
#define CGLAB_CHECK_COMPILEMSG_H

/*
 * What --check says of a submission that does not compile: the compiler's
 * messages about it.  Pure functions, fuzzed (fuzz/fuzz_compilemsg.c) and
 * tested on their own (tests/test_check_safety.c).
 */

#include <stdbool.h>
#include <stddef.h>

/*
 * compile_filter keeps of the compiler's output out (its outlen bytes,
 * NULs included: it never stops short of them) only the lines that name
 * the submission (name, as the compiler saw it) or a tool, and the source
 * excerpts after the former, with name replaced by shown.  A tool's line
 * in the words of a limit (see compile_limit_of) is left out: cglab names
 * the limit itself, when the evidence shows it.  A NUL byte in a
 * kept line is written as \x00, as escape.h writes any other control
 * byte.  msg (msglen > 0) always ends in a NUL; lines that do not fit are
 * left out whole.
 */
void compile_filter(const char *out, size_t outlen, const char *name, const char *shown,
                    char *msg, size_t msglen);

/*
 * source_nul_line is 0 when the n bytes of a source hold no NUL, else the
 * line (from 1) of the first: a C source is text, and the compiler, which
 * ignores a NUL with a warning, would be judged on another file than the
 * student's editor shows.
 */
size_t source_nul_line(const char *source, size_t n);

/*
 * Which of the compile's limits stopped it is told from evidence that no
 * source can write, never from the compiler's words alone: a submission
 * controls those (`#error`, a `#line` file name holding "\n", an assembler
 * `.error` string), so it could make them say anything, in any form.
 *
 * - The signal that ended a program: the compiler's own command (clang
 *   compiles in its driver's process), or one of the programs gcc's
 *   driver runs (cc1, as, collect2) or collect2's ld, which a wrapper
 *   cglab gives it (-wrapper; ld: a wrapper found first through -B)
 *   reports on a descriptor only cglab reads, as the program's exit
 *   status (128 + the signal when a signal ended it), one a line: ld's
 *   comes before collect2's own, which is 1 whatever ended ld.
 *   SIGXCPU is the CPU limit, SIGXFSZ the file size limit: the kernel
 *   sends them for nothing else.  SIGKILL is the CPU limit's hard one
 *   when the compile's processes together used up the limit.
 * - The memory limit refuses an allocation, which the compiler reports in
 *   words ("memory exhausted", "out of memory") and no signal: those words
 *   count only when the kernel measured a process of the compile at no
 *   less than half the limit resident (gcc 12 ends at some 700 MiB of its
 *   1 GiB).  A submission that makes the compiler hold half a GiB and
 *   then writes the words can still get them named: that is the one
 *   forgery left, and it costs the compile its memory.
 */
typedef enum {
	COMPILE_LIMIT_NONE,
	COMPILE_LIMIT_CPU,
	COMPILE_LIMIT_MEMORY,
	COMPILE_LIMIT_FSIZE,
} CompileLimit;

typedef struct {
	int signal;          /* the signal that ended the compiler's command (0: it exited) */
	long long cpu_ms;    /* the CPU time of all its processes */
	long long cpu_limit_ms; /* the CPU limit (of each process) */
	int tool_signal;     /* the first that ended a program of gcc's driver (0: none) */
	bool memory_words;   /* its messages named an allocation refused */
	long long peak_rss;  /* bytes: the largest resident size of its processes */
	long long as_bytes;  /* the memory limit */
} CompileEvidence;

CompileLimit compile_limit_of(const CompileEvidence *e);

/*
 * compile_tool_signal is the first signal the wrapper's records (n bytes
 * of lines, each a program's exit status) report, 0 for none; a line that
 * is not a status is skipped.
 */
int compile_tool_signal(const char *records, size_t n);

/*
 * compile_scan goes over the compiler's messages in pieces as they come,
 * all of them up to the compile's cap on messages (only their first 8 KiB
 * are kept to be shown, but the words of a refused allocation come last,
 * after any number of warnings), and sets memory_words when they hold "memory exhausted" or
 * "out of memory", across pieces too.  Start from a zeroed CompileScan.
 */
typedef struct {
	char tail[16]; /* the last 15 bytes so far: "memory exhausted" is 16 */
	size_t tail_len;
	bool memory_words;
} CompileScan;

void compile_scan(CompileScan *s, const char *piece, size_t n);

#endif
