/*
 * Reading an event script from a file, in two passes (app/script_file.h).
 *
 * Both passes read the file in blocks and parse each line as soon as its
 * newline arrives, so the memory is a block and one line, never the text
 * nor its steps; the first pass counts the bytes as they arrive, so not
 * even an endless device (--script /dev/zero) can give more than
 * SCRIPT_MAX_BYTES, and that bounds the copy of one that is not a regular
 * file too.  Lines are handled by length: a NUL byte is a bad line.
 */

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/script_file.h"
#include "app/tempfiles.h"

enum { BLOCK = 64 << 10 };

static const char too_big[] = "larger than the 64 MiB a script may have";

/*
 * The reason a stdio call failed: e, the errno it left (errno cleared just
 * before the call, so that an older errno is not taken for its reason), or
 * EIO when it set none.
 */
static const char *io_reason(int e)
{
	return strerror(e ? e : EIO);
}

/* What a line read becomes in the pass reading it: a status, msg without the line number. */
typedef ScriptStatus (*LineFn)(void *ctx, const char *line, size_t len, int lineno, char *msg,
                               size_t msglen);

/*
 * Reads f in blocks to its end, or to limit bytes when limit is not
 * negative, copying each block to copy (if not NULL), and hands each line to
 * fn; the last line may end without a newline.  Without a limit, more than
 * SCRIPT_MAX_BYTES is an error.  *total is the bytes read.  On error err is
 * "NAME:LINE: message" or "NAME: reason".
 */
static ScriptStatus read_lines(FILE *f, const char *name, long long limit, FILE *copy, LineFn fn,
                               void *ctx, long long *total, char *err, size_t errlen)
{
	char *block = malloc(BLOCK + SCRIPT_MAX_LINE), msg[256];
	char *line = block + BLOCK; /* the line being assembled from blocks */
	size_t len = 0;
	int lineno = 0;
	ScriptStatus st = SCRIPT_OK;
	*total = 0;
	if (!block) {
		snprintf(err, errlen, "%s: out of memory", name);
		return SCRIPT_ERR_RUNTIME;
	}
	bool eof = false;
	while (st == SCRIPT_OK && !eof) {
		size_t want = BLOCK;
		if (limit >= 0 && limit - *total < BLOCK)
			want = (size_t)(limit - *total);
		errno = 0;
		size_t got = want ? fread(block, 1, want, f) : 0;
		int read_errno = errno;
		if (got < want || want == 0) {
			if (ferror(f)) {
				snprintf(err, errlen, "%s: %s", name, io_reason(read_errno));
				st = SCRIPT_ERR_RUNTIME;
				break;
			}
			eof = true;
		}
		*total += (long long)got;
		if (limit < 0 && *total > SCRIPT_MAX_BYTES) {
			snprintf(err, errlen, "%s: %s", name, too_big);
			st = SCRIPT_ERR_RUNTIME;
			break;
		}
		errno = 0;
		bool copied = !copy || !got || (fwrite(block, 1, got, copy) == got && !ferror(copy));
		int write_errno = errno;
		if (!copied) {
			snprintf(err, errlen, "%s: cannot keep a copy of the script: %s", name,
			         io_reason(write_errno));
			st = SCRIPT_ERR_RUNTIME;
			break;
		}
		/* Split the block at newlines; the last line may end only at EOF. */
		const char *p = block, *end = block + got;
		while (st == SCRIPT_OK && (p < end || (eof && len > 0))) {
			const char *nl = memchr(p, '\n', (size_t)(end - p));
			size_t n = (size_t)((nl ? nl : end) - p);
			if (len + n > SCRIPT_MAX_LINE) {
				snprintf(err, errlen, "%s:%d: longer than the %d bytes a line may have", name,
				         lineno + 1, SCRIPT_MAX_LINE);
				st = SCRIPT_ERR_BAD;
				break;
			}
			memcpy(line + len, p, n);
			len += n;
			p = nl ? nl + 1 : end;
			if (!nl && !eof)
				break;
			lineno++;
			st = fn(ctx, line, len, lineno, msg, sizeof msg);
			if (st != SCRIPT_OK)
				snprintf(err, errlen, "%s:%d: %s", name, lineno, msg);
			len = 0;
		}
	}
	free(block);
	return st;
}

/*
 * Both passes read a line the same way: the first hands it to the sink (when
 * there is one), parses it and forgets the step; the second hands each step
 * that is not blank to each, then frees it.  A pass sets one of sink, each.
 */
typedef struct {
	ScriptLineSink sink;
	ScriptStepFn each;
	void *ctx;
} Pass;

static ScriptStatus pass_line(void *ctx, const char *line, size_t len, int lineno, char *msg,
                              size_t msglen)
{
	Pass *p = ctx;
	if (p->sink)
		p->sink(p->ctx, line, len);
	ScriptStep st;
	ScriptStatus status = script_parse_step(line, len, lineno, &st, msg, msglen);
	if (status == SCRIPT_OK && p->each && st.kind != STEP_NONE && !p->each(p->ctx, &st, msg, msglen))
		status = SCRIPT_ERR_BAD;
	script_step_free(&st);
	return status;
}

/*
 * A new temporary file for the copy of a script, in $TMPDIR or /tmp, with no
 * name: O_TMPFILE makes it so; where the file system cannot, it is named by
 * mkstemp and unlinked at once, the signals that end cglab held back between
 * the two.  NULL with "NAME: reason" in err.
 */
static FILE *new_copy(const char *name, char *err, size_t errlen)
{
	const char *dir = getenv("TMPDIR");
	if (!dir || !*dir)
		dir = "/tmp";
	int fd = -1;
#ifdef O_TMPFILE
	fd = open(dir, O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
#endif
	if (fd < 0) {
		char path[4096];
		if ((size_t)snprintf(path, sizeof path, "%s/.cglab-script-XXXXXX", dir) >= sizeof path) {
			snprintf(err, errlen, "%s: TMPDIR is too long a path", name);
			return NULL;
		}
		sigset_t old;
		tempfiles_block(&old);
		fd = mkstemp(path);
		int e = errno;
		if (fd >= 0) {
			unlink(path);
			fcntl(fd, F_SETFD, FD_CLOEXEC); /* as O_TMPFILE's: no child inherits it */
		}
		tempfiles_unblock(&old);
		errno = e;
	}
	FILE *f = fd >= 0 ? fdopen(fd, "w+b") : NULL;
	if (!f) {
		snprintf(err, errlen, "%s: cannot keep a copy of the script in %s: %s", name, dir,
		         strerror(errno));
		if (fd >= 0)
			close(fd);
	}
	return f;
}

ScriptStatus script_file_open(ScriptFile *sf, const char *path, ScriptLineSink sink, void *ctx,
                              char *err, size_t errlen)
{
	memset(sf, 0, sizeof *sf);
	bool is_stdin = !strcmp(path, "-");
	sf->name = is_stdin ? "standard input" : path;
	FILE *f = is_stdin ? stdin : fopen(path, "rb");
	if (!f) {
		snprintf(err, errlen, "%s: %s", sf->name, strerror(errno));
		return SCRIPT_ERR_RUNTIME;
	}
	/* A regular file is read again from where it starts; anything else, from a copy. */
	struct stat sb;
	bool regular = fstat(fileno(f), &sb) == 0 && S_ISREG(sb.st_mode);
	if (regular)
		regular = (sf->start = ftello(f)) >= 0;
	FILE *copy = NULL;
	ScriptStatus st = SCRIPT_OK;
	if (regular && sb.st_size - sf->start > SCRIPT_MAX_BYTES) {
		snprintf(err, errlen, "%s: %s", sf->name, too_big); /* refused before reading */
		st = SCRIPT_ERR_RUNTIME;
	} else if (!regular && !(copy = new_copy(sf->name, err, errlen))) {
		st = SCRIPT_ERR_RUNTIME;
	}
	if (st == SCRIPT_OK) {
		Pass c = {sink, NULL, ctx};
		st = read_lines(f, sf->name, -1, copy, pass_line, &c, &sf->bytes, err, errlen);
	}
	errno = 0;
	if (st == SCRIPT_OK && copy && fflush(copy) != 0) {
		snprintf(err, errlen, "%s: cannot keep a copy of the script: %s", sf->name,
		         io_reason(errno));
		st = SCRIPT_ERR_RUNTIME;
	}
	if (copy) {
		if (!is_stdin)
			fclose(f);
		sf->f = copy;
		sf->own = true;
		sf->start = 0;
	} else {
		sf->f = f;
		sf->own = !is_stdin;
	}
	if (st != SCRIPT_OK)
		script_file_close(sf);
	return st;
}

ScriptStatus script_file_replay(ScriptFile *sf, ScriptStepFn each, void *ctx, char *err,
                                size_t errlen)
{
	if (fseeko(sf->f, sf->start, SEEK_SET) != 0) {
		snprintf(err, errlen, "%s: %s", sf->name, strerror(errno));
		return SCRIPT_ERR_RUNTIME;
	}
	Pass r = {NULL, each, ctx};
	long long total;
	return read_lines(sf->f, sf->name, sf->bytes, NULL, pass_line, &r, &total, err, errlen);
}

void script_file_close(ScriptFile *sf)
{
	if (sf->f && sf->own)
		fclose(sf->f);
	sf->f = NULL;
}
