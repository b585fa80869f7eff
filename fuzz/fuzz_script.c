/*
 * libFuzzer target: the event script parser, and the replay of what it
 * accepts.  The input is parsed by its length, so NUL bytes reach the parser.
 */

#include "fuzz_replay.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	Script s;
	char err[256];
	if (script_parse_buffer((const char *)data, size, &s, err, sizeof err) == SCRIPT_OK) {
		/* Replayed (up to 200 steps) into a small window of the lab chosen by the first byte. */
		if (s.n < 200)
			fuzz_replay(size > 0 ? lab_at(data[0] % lab_count()) : NULL, 64, 48, &s);
		script_free(&s);
	}
	return 0;
}
