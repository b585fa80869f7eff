#ifndef CGLAB_CHECK_SCRATCH_H
#define CGLAB_CHECK_SCRATCH_H

/*
 * Files of --check's scratch directory, made and removed without ever
 * following a symbolic link.  Run as root, the compile's directory belongs
 * to the sandbox's uid (SANDBOX_UID), which any other process of that uid
 * on the machine shares: whatever such a process plants there (a link to
 * /etc/shadow in place of a file, a link to / in place of a directory) must
 * never make cglab write, read or remove through it.  Every function here
 * opens with O_NOFOLLOW, creates with O_EXCL and walks directories through
 * descriptors it holds, so a name swapped while it works is refused, never
 * followed.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

/* scratch_write creates path (it must not exist) holding data; false with errno. */
bool scratch_write(const char *path, const void *data, size_t n, mode_t mode);

/* scratch_create creates path (it must not exist) for writing; NULL with errno. */
FILE *scratch_create(const char *path);

/*
 * scratch_copy copies the regular file from (not a link, at most max
 * bytes) to a new file to with mode; false with errno (EFBIG: too large,
 * EINVAL: not a regular file).
 */
bool scratch_copy(const char *from, const char *to, mode_t mode, long long max);

/* scratch_remove removes path and, a directory, everything in it; links are removed, not followed. */
void scratch_remove(const char *path);

#endif
