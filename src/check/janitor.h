#ifndef CGLAB_CHECK_JANITOR_H
#define CGLAB_CHECK_JANITOR_H

/*
 * The scratch directory removed however cglab ends.  janitor_start forks
 * a small process of its own process group that ignores SIGTERM, SIGINT,
 * SIGHUP and SIGQUIT (a Ctrl+C, a hang-up or a `kill` of cglab's group
 * leaves it) and waits on a pipe whose writing end only cglab and its file
 * jobs hold (close-on-exec, and closed before any sandbox starts, so no
 * student's program holds it).  When the last of them has ended, by
 * janitor_stop, by exit or by any signal, SIGKILL included, it removes the
 * directory (scratch.h: never through a link) and exits.  Only a SIGKILL
 * of the janitor itself (or the machine stopping) leaves the directory.
 */

#include <stdbool.h>
#include <sys/types.h>

typedef struct {
	pid_t pid; /* the janitor, or -1 */
	int fd;    /* the pipe's writing end, or -1 */
} Janitor;

/* janitor_start: a janitor for dir; false (with errno) if it could not be started. */
bool janitor_start(Janitor *j, const char *dir);

/* janitor_stop lets the janitor go (it removes dir, if any is left) and waits for it. */
void janitor_stop(Janitor *j);

#endif
