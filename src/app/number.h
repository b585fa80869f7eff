#ifndef CGLAB_NUMBER_H
#define CGLAB_NUMBER_H

/* Strict whole-number parsing for options and script arguments. */

#include <errno.h>
#include <stdbool.h>
#include <stdlib.h>

/* parse_whole reads all of s as a decimal integer in [lo, hi]; false otherwise. */
static inline bool parse_whole(const char *s, long lo, long hi, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || end == s || *end || v < lo || v > hi)
		return false;
	*out = v;
	return true;
}

#endif
