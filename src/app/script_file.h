#ifndef CGLAB_SCRIPT_FILE_H
#define CGLAB_SCRIPT_FILE_H

/*
 * An event script read from a file, for both frontends, in two passes whose
 * memory does not grow with the script: a block of the file and one line
 * (at most SCRIPT_MAX_LINE bytes) at a time, whatever its length.
 *
 * script_file_open reads the file once, from its start to its end, so it
 * may be of any type: a regular file, a FIFO, a process substitution, a
 * terminal; "-" is standard input.  A file that is not regular cannot be
 * read again, so what is read is copied as it is read into an unlinked
 * temporary file (in $TMPDIR, else /tmp), which no exit can leave behind.
 * Every line is parsed and forgotten: a script with a bad line is refused
 * before any of its events is replayed, so that nothing it would have
 * written (a Ctrl+E table, the picture) is written.
 *
 * script_file_replay then reads the script again, from the file or its
 * copy, and hands each step to a callback as soon as its line is parsed.
 */

#include <stdio.h>

#include "app/script.h"

typedef struct {
	FILE *f;           /* the regular file, or the copy of what was read */
	bool own;          /* f is closed by script_file_close (not standard input) */
	long long start;   /* where the script starts in f (stdin may be part read) */
	long long bytes;   /* the script's length, as the first pass read it */
	const char *name;  /* the path, or "standard input", for messages */
} ScriptFile;

/*
 * script_file_open reads and checks the script at path, handing every line
 * to sink (if not NULL) as it is read.  On error it writes "PATH:LINE:
 * message" or "PATH: reason" into err and leaves nothing open: status
 * SCRIPT_ERR_BAD for a bad line, SCRIPT_ERR_RUNTIME for an unreadable file,
 * one over SCRIPT_MAX_BYTES, or a copy that cannot be written.
 */
ScriptStatus script_file_open(ScriptFile *sf, const char *path, ScriptLineSink sink, void *ctx,
                              char *err, size_t errlen);

/*
 * Each step of the second pass: false stops the replay, with a message
 * (without the line number) in err.
 */
typedef bool (*ScriptStepFn)(void *ctx, const ScriptStep *st, char *err, size_t errlen);

/*
 * script_file_replay hands each step of the opened script to each, in order,
 * freeing it after.  It stops at a step each refuses (SCRIPT_ERR_BAD) or at
 * a read error or a line that no longer parses (a regular file changed
 * between the passes), with "PATH:LINE: message" in err.
 */
ScriptStatus script_file_replay(ScriptFile *sf, ScriptStepFn each, void *ctx, char *err,
                                size_t errlen);

void script_file_close(ScriptFile *sf);

#endif
