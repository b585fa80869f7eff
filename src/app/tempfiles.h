#ifndef CGLAB_TEMPFILES_H
#define CGLAB_TEMPFILES_H

/*
 * Files that must not outlive the program if a signal ends it part way
 * through writing them: a temporary not yet renamed into place, a picture
 * being written under its final name.
 *
 * The first file tracked installs handlers for SIGTERM, SIGINT and SIGHUP
 * (each only where it still has its default action: an ignored SIGHUP under
 * nohup stays ignored).  The handler removes every tracked file, restores the
 * default action and raises the signal again, so the program still ends by
 * that signal, as its parent expects.  Tracking blocks those signals for the
 * moment it changes the list, so the handler never sees half a name.
 */

#include <signal.h>
#include <stdbool.h>

/*
 * tempfiles_track starts tracking path (copied); it returns the tracking's
 * handle, or -1 when the path is too long or TEMPFILES_MAX files are tracked
 * already (the file is then not removed on a signal, nothing else changes).
 */
int tempfiles_track(const char *path);

/* tempfiles_forget stops tracking handle (from tempfiles_track; -1 is ignored). */
void tempfiles_forget(int handle);

/*
 * tempfiles_block blocks SIGTERM, SIGINT and SIGHUP in the calling thread
 * (the mask before in old) and tempfiles_unblock restores old.  A file
 * created between them and tracked before the unblock is never left
 * behind: a signal that came meanwhile is delivered at the unblock, when
 * the handler knows the file.
 */
void tempfiles_block(sigset_t *old);
void tempfiles_unblock(const sigset_t *old);

enum { TEMPFILES_MAX = 16 };

#endif
