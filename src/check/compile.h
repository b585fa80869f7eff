#ifndef CGLAB_CHECK_COMPILE_H
#define CGLAB_CHECK_COMPILE_H

/*
 * The compile step of --check, in the sandbox (sandbox.h) like the runs.
 *
 * compile_setup writes the run's shared files into root: include/ (a copy
 * of cglab's public graphics headers), driver.c, recordlib.c, recordcon.c
 * and tools/ld (the ld gcc's collect2 runs, which reports its status).
 *
 * compile_submission copies a student's file into dir/build (made for it,
 * the one writable place of its compile; run as root, handed to the
 * sandbox's uid) and compiles it there with $CC (default cc): the file
 * alone, its main renamed out of the way, then linked statically with the
 * driver and the recording library.  The program is copied out to
 * dir/program (scratch.h: never through a link) and dir/build removed, so
 * dir itself stays cglab's alone.  The compiler sees the system's compiler paths, the copy
 * and the headers only, so `#include` of any other file (another
 * submission, /etc/shadow, /dev/stdin) is not found; it gets
 * COMPILE_CPU_S of CPU, COMPILE_WALL_S of wall-clock time, COMPILE_AS of
 * memory, COMPILE_FSIZE a file and COMPILE_OUTPUT bytes of messages.  On
 * failure msg holds the compiler's messages about the submission's own
 * lines (and the tools' own, such as the linker's), with the file named
 * as the teacher did, after a first line of cglab's own words (the report
 * keeps only the first lines): the limit that stopped it, if one did (told
 * from the kernel's evidence, never from the compiler's words alone, which
 * the source controls: compilemsg.h), else "the compiler failed (status
 * N); its messages:".  So nothing the submission has the compiler print
 * can pass for cglab's verdict.
 */

#include <stdbool.h>
#include <stddef.h>

enum {
	COMPILE_CPU_S = 10,
	COMPILE_WALL_S = 20,
	COMPILE_OUTPUT = 64 << 10,
	COMPILE_SOURCE_MAX = 1 << 20,
};
#define COMPILE_AS (1LL << 30)
#define COMPILE_FSIZE (16LL << 20)

typedef struct {
	const char *root;    /* the run's directory (compile_setup) */
	const char *define;  /* driver.c's switch: "CHECK_LINE" */
	const char *prototype; /* the student's function: "void draw_line(int x0, ...)" */
	bool unsafe;         /* --unsafe: no sandbox */
} CompileJob;

bool compile_setup(const char *root, char *err, size_t errlen);

bool compile_submission(const CompileJob *job, const char *file, const char *dir, char *msg,
                        size_t msglen);

#endif
