#ifndef CGLAB_TEST_PLANTLIST_H
#define CGLAB_TEST_PLANTLIST_H

/*
 * The fault libraries' one reading of CGLAB_FAULT (tests/xfault.c,
 * tests/sandboxfault.c): a comma-separated list of fault names.  A header
 * of one static function, as each library is one file the compiler builds
 * alone into a shared object.
 */

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

/* planted: whether fault is one of CGLAB_FAULT's names, whole (no prefix of a longer one). */
static bool planted(const char *fault)
{
	const char *all = getenv("CGLAB_FAULT");
	size_t n = strlen(fault);
	for (const char *p = all; p && *p; p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL)
		if (strncmp(p, fault, n) == 0 && (p[n] == ',' || p[n] == 0))
			return true;
	return false;
}

#endif
