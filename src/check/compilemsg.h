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
 * excerpts after the former, with name replaced by shown.  A NUL byte in a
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
 * compile_limit_reported says which of the compile's limits the tools'
 * own lines of out (outlen bytes) report: gcc and clang name a program of
 * theirs killed by SIGXCPU or SIGXFSZ by strsignal's text ("CPU time limit
 * exceeded", "File size limit exceeded"), and an allocation the memory
 * limit refused as "memory exhausted" or "out of memory".  Lines naming
 * the submission (name, then ':') and the source excerpts (which begin
 * with a blank) are not read, so that a student's own text (an #error)
 * names no limit.  The first such line counts.
 */
typedef enum {
	COMPILE_LIMIT_NONE,
	COMPILE_LIMIT_CPU,
	COMPILE_LIMIT_MEMORY,
	COMPILE_LIMIT_FSIZE,
} CompileLimit;
CompileLimit compile_limit_reported(const char *out, size_t outlen, const char *name);

#endif
