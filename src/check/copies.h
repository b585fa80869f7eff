#ifndef CGLAB_CHECK_COPIES_H
#define CGLAB_CHECK_COPIES_H

/*
 * Copied submissions in one batch, read from the sources by cglab itself
 * before any student code runs.
 *
 * A file's tokens are its C (or C++) tokens without layout, comments and
 * preprocessor lines (#include, #define); every string literal is one
 * token, whatever it says.  Two files are
 *   the same program   when their tokens are the same once the names each
 *                      declares or uses are numbered in the order they
 *                      first appear (renaming variables and functions
 *                      consistently changes nothing; keywords stay);
 *   nearly the same    when, every name taken as one and the same token,
 *                      at most COPIES_NEAR_PERCENT per cent of the longer
 *                      file's tokens (at least COPIES_NEAR_MIN) must be
 *                      added or removed to turn one into the other: an
 *                      operator changed, a short statement added.
 * A file of fewer than COPIES_MIN_TOKENS tokens, one that is not a regular
 * file, cannot be read or is larger than COPIES_MAX_BYTES is compared with
 * none; nearness is measured only between files of at most
 * COPIES_NEAR_MAX_TOKENS tokens.  The report names the files to look at;
 * it does not prove copying (two students may write the textbook's loop
 * token for token).
 */

#include <stdbool.h>
#include <stddef.h>

enum {
	COPIES_MIN_TOKENS = 30,
	COPIES_MAX_BYTES = 1 << 20,
	COPIES_NEAR_PERCENT = 3,
	COPIES_NEAR_MIN = 2,
	COPIES_NEAR_MAX_TOKENS = 20000,
};

/* Another file of the batch that is the same program, or nearly: apart tokens apart. */
typedef struct {
	const char *file;
	bool same;
	int apart; /* every name taken as one token (0 when same; 0 possible when not) */
} CopyNote;

/*
 * copies_find reads the n files and returns, for each, the files it is
 * the same as or nearly the same as (in the batch's order), each list
 * ended by a note whose file is NULL; NULL when out of memory.  Free it
 * with copies_free.
 */
CopyNote **copies_find(const char *const *files, int n);
void copies_free(CopyNote **notes, int n);

/*
 * copies_distance is the number of tokens to add or remove to turn a[0..n)
 * into b[0..m), or max + 1 when that is more than max (Myers's O((n+m)max)
 * walk; -1 when out of memory).
 */
int copies_distance(const unsigned long *a, int n, const unsigned long *b, int m, int max);

#endif
