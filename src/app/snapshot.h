#ifndef CGLAB_SNAPSHOT_H
#define CGLAB_SNAPSHOT_H

/*
 * Saving the window's picture (Ctrl+S): where, under which name, and the
 * never-overwriting write.  The caller supplies the time.
 */

#include <stdbool.h>
#include <stddef.h>
#include <time.h>

#include "cglab/canvas.h"
#include "cglab/pngout.h"

/*
 * snapshot_dir writes the directory pictures go to: $XDG_PICTURES_DIR when
 * it is set to an absolute path, else the one user-dirs.dirs names
 * (userdirs.h) when it is a directory, else the working directory (cglab
 * never changes it: the directory it was started in).  False if none is
 * known.
 */
bool snapshot_dir(char *buf, size_t len);

/*
 * snapshot_name writes "DIR/cglab-LAB-YYYY-MM-DD-HHMMSS.png", or with
 * "-N" before ".png" when n > 0.  False if it does not fit.
 */
bool snapshot_name(char *buf, size_t len, const char *dir, const char *lab, const struct tm *when,
                   int n);

enum { SNAPSHOT_MAX_TRIES = 1000 };

/*
 * snapshot_save writes c as PNG (with the texts) to the first of the names
 * n = 0, 1, 2 ... that does not exist yet, created with O_EXCL so that an
 * existing file is never overwritten, even by a race.  The chosen name goes
 * to path.  On failure: false, a one-line message in err, and no file left.
 */
bool snapshot_save(const char *dir, const char *lab, const struct tm *when, const Canvas *c,
                   const ImageText *texts, size_t ntexts, char *path, size_t pathlen, char *err,
                   size_t errlen);

/*
 * snapshot_save_beside does the same and also reserves a companion file of
 * the same base name with extension ext (".csv"): a name n counts as taken
 * when either file exists, and the companion is created empty (O_EXCL) for
 * the caller to fill, its name in companion.  On failure neither is left.
 * With ext, both files stay tracked for removal on a signal (tempfiles.h)
 * on success, in *held, until the caller has filled the companion and
 * calls snapshot_release(held): a signal that ends the program before then
 * leaves neither the picture nor a part of the companion.
 */
typedef struct {
	int picture, companion; /* tempfiles_track's handles, -1 for none */
} SnapshotHeld;
bool snapshot_save_beside(const char *dir, const char *lab, const struct tm *when,
                          const Canvas *c, const ImageText *texts, size_t ntexts, const char *ext,
                          char *path, size_t pathlen, char *companion, size_t companionlen,
                          SnapshotHeld *held, char *err, size_t errlen);

/* snapshot_release stops tracking what snapshot_save_beside held (the files stay). */
void snapshot_release(SnapshotHeld *held);

#endif
