/*
 * libFuzzer target: compile_filter, compile_tool_signal and compile_scan
 * (src/check/compilemsg.c), which read what the compiler wrote about a
 * submission, NULs and all.  The first
 * byte picks the room for the message (bits 0-1: 1, 64 or 4000 bytes, or
 * ample) and the submission's name (bit 2: a.c, else submission.cpp); the
 * rest is the compiler's output.  Besides ASan's and UBSan's faults, the
 * message must end in its room, and with ample room keep every line that
 * names the submission (none is lost at a NUL).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/compilemsg.h"

static size_t lines_starting(const char *s, size_t n, const char *prefix)
{
	size_t count = 0, k = strlen(prefix);
	for (size_t at = 0; at < n;) {
		const char *nl = memchr(s + at, '\n', n - at);
		size_t len = nl ? (size_t)(nl - (s + at)) : n - at;
		count += len > k && !memcmp(s + at, prefix, k);
		at += len + 1;
	}
	return count;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	if (!size)
		return 0;
	unsigned how = data[0];
	const char *out = (const char *)data + 1;
	size_t n = size - 1;
	const char *name = how & 4 ? "a.c" : "submission.cpp";
	static const size_t rooms[] = {1, 64, 4000, 0};
	size_t room = rooms[how & 3] ? rooms[how & 3] : 8 * n + 1024; /* see below */
	/* Ample: a line of len bytes is at most 4 len + 1 (a NUL as \x00), and the
	 * name's replacement adds 12 to an own line, which is at least 5 bytes. */
	char *msg = malloc(room);
	if (!msg)
		return 0;
	compile_filter(out, n, name, "hw/Ann's line.c", msg, room);
	size_t len = strnlen(msg, room);
	if (len == room)
		abort(); /* no NUL in the message's room */
	if (!rooms[how & 3]) {
		char own[32], shown[32];
		snprintf(own, sizeof own, "%s:", name);
		snprintf(shown, sizeof shown, "%s:", "hw/Ann's line.c");
		if (lines_starting(msg, len, shown) < lines_starting(out, n, own))
			abort(); /* a line about the submission was lost */
	}
	free(msg);
	/* The wrapper's records and the scan of the messages go over the same bytes. */
	int sig = compile_tool_signal(out, n);
	if (sig < 0 || sig > 64)
		abort();
	CompileScan scan = {0};
	compile_scan(&scan, out, n);
	if (scan.tail_len >= sizeof scan.tail)
		abort();
	return 0;
}
