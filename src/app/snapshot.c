#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

#include "app/imgformat.h"
#include "app/snapshot.h"
#include "app/tempfiles.h"
#include "app/userdirs.h"

bool snapshot_dir(char *buf, size_t len)
{
	const char *xdg = getenv("XDG_PICTURES_DIR");
	if (xdg && xdg[0] == '/') {
		int n = snprintf(buf, len, "%s", xdg);
		return n > 0 && (size_t)n < len;
	}
	struct stat st;
	if (userdirs_lookup("XDG_PICTURES_DIR", buf, len) && stat(buf, &st) == 0 &&
	    S_ISDIR(st.st_mode))
		return true;
	return getcwd(buf, len) != NULL;
}

bool snapshot_name(char *buf, size_t len, const char *dir, const char *lab, const struct tm *when,
                   int n)
{
	char suffix[16] = "";
	if (n > 0)
		snprintf(suffix, sizeof suffix, "-%d", n);
	int r = snprintf(buf, len, "%s/cglab-%s-%04d-%02d-%02d-%02d%02d%02d%s.png", dir, lab,
	                 when->tm_year + 1900, when->tm_mon + 1, when->tm_mday, when->tm_hour,
	                 when->tm_min, when->tm_sec, suffix);
	return r > 0 && (size_t)r < len;
}

/* The companion of path "X.png": "X" followed by ext; false if it does not fit. */
static bool companion_name(const char *path, const char *ext, char *buf, size_t len)
{
	size_t base = strlen(path) - strlen(".png");
	int r = snprintf(buf, len, "%.*s%s", (int)base, path, ext);
	return r > 0 && (size_t)r < len;
}

/* journal_save seeks its free name alike, written apart on purpose (see there). */
bool snapshot_save_beside(const char *dir, const char *lab, const struct tm *when,
                          const Canvas *c, const ImageText *texts, size_t ntexts, const char *ext,
                          char *path, size_t pathlen, char *companion, size_t companionlen,
                          SnapshotHeld *held, char *err, size_t errlen)
{
	int fd = -1, tracked = -1, tracked_companion = -1;
	if (held)
		*held = (SnapshotHeld){-1, -1};
	for (int n = 0; fd < 0 && n < SNAPSHOT_MAX_TRIES; n++) {
		if (!snapshot_name(path, pathlen, dir, lab, when, n) ||
		    (ext && !companion_name(path, ext, companion, companionlen))) {
			snprintf(err, errlen, "the picture's name in %s is too long", dir);
			return false;
		}
		/* Each name is tracked as soon as it is ours, signals held off meanwhile. */
		sigset_t old;
		tempfiles_block(&old);
		const char *failed = NULL;
		int why = 0;
		if (ext) {
			int cfd = open(companion, O_WRONLY | O_CREAT | O_EXCL, 0666);
			if (cfd < 0) {
				failed = companion;
				why = errno;
			} else {
				tracked_companion = tempfiles_track(companion);
				close(cfd);
			}
		}
		if (!failed) {
			fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0666);
			if (fd >= 0) {
				tracked = tempfiles_track(path);
			} else {
				failed = path;
				why = errno;
				if (ext) {
					unlink(companion);
					tempfiles_forget(tracked_companion);
					tracked_companion = -1;
				}
			}
		}
		tempfiles_unblock(&old);
		if (failed && why != EEXIST) {
			snprintf(err, errlen, "cannot write %s: %s", failed, strerror(why));
			return false;
		}
	}
	if (fd < 0) {
		snprintf(err, errlen, "%d pictures of this second exist already in %s",
		         SNAPSHOT_MAX_TRIES, dir);
		return false;
	}
	/* Both names are ours now, and half-written until image_write is done. */
	FILE *f = fdopen(fd, "wb");
	char why[200] = "";
	bool ok = f && image_write(f, IMAGE_PNG, c, texts, ntexts, why, sizeof why);
	if (!f) {
		snprintf(why, sizeof why, "%s", strerror(errno));
		close(fd);
	} else if (fclose(f) != 0 && ok) {
		snprintf(why, sizeof why, "%s", strerror(errno));
		ok = false;
	}
	if (!ok) {
		unlink(path);
		if (ext)
			unlink(companion);
		snprintf(err, errlen, "cannot write %s: %s", path, why);
	}
	if (ok && ext && held) {
		/* The companion is yet to be filled: both stay tracked until the caller's release. */
		*held = (SnapshotHeld){tracked, tracked_companion};
		return true;
	}
	tempfiles_forget(tracked);
	tempfiles_forget(tracked_companion);
	return ok;
}

void snapshot_release(SnapshotHeld *held)
{
	tempfiles_forget(held->picture);
	tempfiles_forget(held->companion);
	*held = (SnapshotHeld){-1, -1};
}

bool snapshot_save(const char *dir, const char *lab, const struct tm *when, const Canvas *c,
                   const ImageText *texts, size_t ntexts, char *path, size_t pathlen, char *err,
                   size_t errlen)
{
	return snapshot_save_beside(dir, lab, when, c, texts, ntexts, NULL, path, pathlen, NULL, 0,
	                            NULL, err, errlen);
}
