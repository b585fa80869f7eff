#include <signal.h>
#include <string.h>

#include "check/compilemsg.h"

/* True when the len bytes at s hold needle. */
static bool holds(const char *s, size_t len, const char *needle)
{
	size_t k = strlen(needle);
	for (size_t i = 0; i + k <= len; i++)
		if (!memcmp(s + i, needle, k))
			return true;
	return false;
}

/* True when the line's text before its first ':' is the name of a tool, not a file. */
static bool tool_line(const char *line, size_t len)
{
	const char *colon = memchr(line, ':', len);
	if (!colon || colon == line)
		return false;
	const char *base = line;
	for (const char *p = line; p < colon; p++) {
		if (*p == ' ' || *p == '\t' || *p == '\0')
			return false;
		if (*p == '/')
			base = p + 1;
	}
	return !memchr(base, '.', (size_t)(colon - base));
}

/*
 * The words in which the compiler's driver and programs report a limit
 * that stopped them.  Since a submission can have them printed in any
 * form, cglab states a limit itself, from evidence (compile_limit_of),
 * and shows no line of them but the submission's own.
 */
static bool limit_words(const char *line, size_t len)
{
	return holds(line, len, "CPU time limit exceeded") ||
	       holds(line, len, "File size limit exceeded") || holds(line, len, "memory exhausted") ||
	       holds(line, len, "out of memory");
}

/* The linker's complaints name symbols, never quote a file. */
static bool linker_line(const char *line, size_t len)
{
	return holds(line, len, ": undefined reference to ") ||
	       holds(line, len, ": multiple definition of ");
}

/* gcc's and clang's source excerpt lines: "   12 | text", "      |   ^~~". */
static bool excerpt_line(const char *line, size_t len)
{
	size_t i = 0;
	while (i < len && line[i] == ' ')
		i++;
	while (i < len && line[i] >= '0' && line[i] <= '9')
		i++;
	while (i < len && line[i] == ' ')
		i++;
	return i < len && line[i] == '|' && line[0] == ' ';
}

/* Appends the len bytes at s to msg (a NUL as \x00) if they fit whole; false if not. */
static bool append(char *msg, size_t msglen, size_t *used, const char *s, size_t len)
{
	size_t need = len;
	for (size_t i = 0; i < len; i++)
		need += s[i] ? 0 : 3;
	if (need >= msglen - *used)
		return false;
	for (size_t i = 0; i < len; i++) {
		if (s[i]) {
			msg[(*used)++] = s[i];
		} else {
			memcpy(msg + *used, "\\x00", 4);
			*used += 4;
		}
	}
	msg[*used] = 0;
	return true;
}

void compile_filter(const char *out, size_t outlen, const char *name, const char *shown,
                    char *msg, size_t msglen)
{
	size_t used = 0, nlen = strlen(name);
	bool after_own = false;
	msg[0] = 0;
	for (size_t at = 0; at < outlen;) {
		const char *line = out + at;
		const char *nl = memchr(line, '\n', outlen - at);
		size_t len = nl ? (size_t)(nl - line) : outlen - at;
		bool own = len > nlen && !memcmp(line, name, nlen) && line[nlen] == ':';
		bool keep = own || ((tool_line(line, len) || linker_line(line, len)) &&
		                    !limit_words(line, len)) ||
		            (after_own && excerpt_line(line, len));
		if (own || !excerpt_line(line, len))
			after_own = own;
		if (keep) {
			size_t mark = used;
			bool fits = (!own || append(msg, msglen, &used, shown, strlen(shown))) &&
			            append(msg, msglen, &used, own ? line + nlen : line,
			                   own ? len - nlen : len) &&
			            append(msg, msglen, &used, "\n", 1);
			if (!fits) {
				msg[mark] = 0;
				break;
			}
		}
		at += len + 1;
	}
}

size_t source_nul_line(const char *source, size_t n)
{
	const char *nul = memchr(source, 0, n);
	if (!nul)
		return 0;
	size_t line = 1;
	for (const char *p = source; p < nul; p++)
		line += *p == '\n';
	return line;
}

CompileLimit compile_limit_of(const CompileEvidence *e)
{
	int sig = e->signal ? e->signal : e->tool_signal;
	if (sig == SIGXCPU || (sig == SIGKILL && e->cpu_ms >= e->cpu_limit_ms))
		return COMPILE_LIMIT_CPU;
	if (sig == SIGXFSZ)
		return COMPILE_LIMIT_FSIZE;
	if (e->memory_words && e->peak_rss >= e->as_bytes / 2)
		return COMPILE_LIMIT_MEMORY;
	return COMPILE_LIMIT_NONE;
}

int compile_tool_signal(const char *records, size_t n)
{
	for (size_t at = 0; at < n;) {
		const char *line = records + at;
		const char *nl = memchr(line, '\n', n - at);
		size_t len = nl ? (size_t)(nl - line) : n - at;
		int status = 0;
		size_t i = 0;
		while (i < len && i < 4 && line[i] >= '0' && line[i] <= '9')
			status = status * 10 + (line[i++] - '0');
		if (i == len && len > 0 && status > 128 && status < 128 + 65)
			return status - 128;
		at += len + 1;
	}
	return 0;
}

void compile_scan(CompileScan *s, const char *piece, size_t n)
{
	static const char *const words[] = {"memory exhausted", "out of memory"};
	char window[sizeof s->tail + 4096];
	while (n > 0) {
		size_t take = n < 4096 ? n : 4096;
		memcpy(window, s->tail, s->tail_len);
		memcpy(window + s->tail_len, piece, take);
		size_t len = s->tail_len + take;
		for (size_t w = 0; w < sizeof words / sizeof *words; w++)
			s->memory_words |= holds(window, len, words[w]);
		/* Kept: one byte fewer than the longer phrase, so that one split between pieces is found. */
		s->tail_len = len < sizeof s->tail - 1 ? len : sizeof s->tail - 1;
		memmove(s->tail, window + len - s->tail_len, s->tail_len);
		piece += take;
		n -= take;
	}
}
