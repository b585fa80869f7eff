#ifndef CGLAB_USERDIRS_H
#define CGLAB_USERDIRS_H

/*
 * The XDG user directories of xdg-user-dirs: the lines of
 * $XDG_CONFIG_HOME/user-dirs.dirs (default ~/.config/user-dirs.dirs), as
 * the desktop writes them:
 *
 *     XDG_PICTURES_DIR="$HOME/Pictures"
 *     XDG_PICTURES_DIR="/srv/lab/pictures"
 *
 * A value is "$HOME" followed by nothing or a '/' and a path under it, or
 * an absolute path, in double quotes, a backslash taking the character
 * after it as it is; any other line (comments, other forms) is ignored and
 * the last line that sets the key wins, as the shell that sources the file
 * would have it.
 */

#include <stdbool.h>
#include <stddef.h>

/*
 * userdirs_parse finds key (say "XDG_PICTURES_DIR") in text, the file's
 * contents, with $HOME as home; false when no line sets it or it does not
 * fit in len.
 */
bool userdirs_parse(const char *text, const char *key, const char *home, char *out, size_t len);

/* userdirs_lookup reads the user's file for key; false without a file, a home or the key. */
bool userdirs_lookup(const char *key, char *out, size_t len);

#endif
