/*
 * Output files by the rules in outfile.h.
 *
 * stat(2) follows symbolic links, so it tells what kind of node the data
 * would land in.  Only a regular file (or nothing yet) is replaced, and only
 * through rename(2) of a temporary in the target's own directory: rename is
 * atomic within one file system, so a reader sees the old picture or the
 * new one, never part of one.  The rename must happen at the link's target,
 * not at the link (which rename would replace), so the target is found
 * first: realpath for an existing file, the link chain read by hand for a
 * link to a name that does not exist yet.
 */

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "app/outfile.h"
#include "app/tempfiles.h"

enum { MAX_LINKS = 40 }; /* as Linux's own limit on a chain of links */

static const char tmp_name[] = ".cglab-XXXXXX";

static bool fail(char *err, size_t errlen, const char *reason)
{
	snprintf(err, errlen, "%s", reason);
	return false;
}

/* The directory part of path ("." when there is none), as a new string. */
static char *dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return strdup(".");
	size_t n = slash == path ? 1 : (size_t)(slash - path);
	char *d = malloc(n + 1);
	if (d) {
		memcpy(d, path, n);
		d[n] = 0;
	}
	return d;
}

/*
 * Follows the chain of symbolic links from path to the first name that is
 * not a link (and may not exist).  Returns a new string, or NULL with errno.
 */
static char *follow_links(const char *path)
{
	char *p = strdup(path);
	for (int hops = 0; p; hops++) {
		struct stat sb;
		if (lstat(p, &sb) != 0 || !S_ISLNK(sb.st_mode))
			return p;
		if (hops == MAX_LINKS) {
			free(p);
			errno = ELOOP;
			return NULL;
		}
		char target[PATH_MAX];
		ssize_t n = readlink(p, target, sizeof target - 1);
		if (n < 0) {
			free(p);
			return NULL;
		}
		target[n] = 0;
		char *next;
		if (target[0] == '/') {
			next = strdup(target);
		} else {
			/* A relative target is relative to the link's directory. */
			char *dir = dir_of(p);
			next = dir ? malloc(strlen(dir) + 1 + (size_t)n + 1) : NULL;
			if (next)
				sprintf(next, "%s/%s", dir, target);
			free(dir);
		}
		free(p);
		p = next;
	}
	return NULL;
}

static mode_t new_file_mode(void)
{
	mode_t mask = umask(0);
	umask(mask);
	return 0666 & ~mask;
}

/* Starts an atomic write of final (taken over) with the given mode. */
static bool open_atomic(char *final, mode_t mode, OutFile *out, char *err, size_t errlen)
{
	char *dir = dir_of(final);
	char *tmp = dir ? malloc(strlen(dir) + 1 + sizeof tmp_name) : NULL;
	if (!tmp) {
		free(dir);
		free(final);
		return fail(err, errlen, "out of memory");
	}
	sprintf(tmp, "%s/%s", dir, tmp_name);
	free(dir);
	/* A SIGTERM, SIGINT or SIGHUP between mkstemp and tempfiles_track
	 * would leave the temporary behind: they wait until it is tracked. */
	sigset_t old;
	tempfiles_block(&old);
	int fd = mkstemp(tmp);
	if (fd >= 0)
		out->tracked = tempfiles_track(tmp) + 1;
	int mkstemp_errno = errno;
	tempfiles_unblock(&old);
	errno = mkstemp_errno;
	if (fd < 0) {
		int e = errno;
		free(tmp);
		free(final);
		return fail(err, errlen, strerror(e));
	}
	/* mkstemp creates 0600; the picture is for others to read as any file is. */
	(void)fchmod(fd, mode);
	out->f = fdopen(fd, "wb");
	if (!out->f) {
		int e = errno;
		close(fd);
		unlink(tmp);
		tempfiles_forget(out->tracked - 1);
		out->tracked = 0;
		free(tmp);
		free(final);
		return fail(err, errlen, strerror(e));
	}
	out->tmp = tmp;
	out->final = final;
	return true;
}

/*
 * Opens path for writing with flags; a FIFO without a reader, where open
 * would block until one comes, is tried without blocking every
 * FIFO_POLL_MS until OUTFILE_FIFO_WAIT_MS have passed.  The descriptor, or
 * -1 with the reason in err.
 */
enum { FIFO_POLL_MS = 50 };

static int open_writer(const char *path, int flags, char *err, size_t errlen)
{
	struct stat sb;
	if (stat(path, &sb) != 0 || !S_ISFIFO(sb.st_mode)) {
		int fd = open(path, flags, 0666);
		if (fd < 0)
			fail(err, errlen, strerror(errno));
		return fd;
	}
	for (int waited = 0;; waited += FIFO_POLL_MS) {
		int fd = open(path, O_WRONLY | O_NOCTTY | O_NONBLOCK);
		if (fd >= 0) {
			/* A reader is there: from now on, writes block as on any FIFO. */
			int fl = fcntl(fd, F_GETFL);
			if (fl >= 0)
				(void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
			return fd;
		}
		if (errno != ENXIO && errno != EINTR) {
			fail(err, errlen, strerror(errno));
			return -1;
		}
		if (waited >= OUTFILE_FIFO_WAIT_MS) {
			snprintf(err, errlen, "no process reads this FIFO (waited %d s)",
			         OUTFILE_FIFO_WAIT_MS / 1000);
			return -1;
		}
		struct timespec nap = {0, FIFO_POLL_MS * 1000000L};
		nanosleep(&nap, NULL);
	}
}

FILE *outfile_stream(const char *path, char *err, size_t errlen)
{
	int fd = open_writer(path, O_WRONLY | O_CREAT | O_TRUNC | O_NOCTTY, err, errlen);
	if (fd < 0)
		return NULL;
	FILE *f = fdopen(fd, "w");
	if (!f) {
		fail(err, errlen, strerror(errno));
		close(fd);
	}
	return f;
}

/* Opens an existing node that is not a regular file, writing in place. */
static bool open_in_place(const char *path, OutFile *out, char *err, size_t errlen)
{
	int fd = open_writer(path, O_WRONLY | O_NOCTTY, err, errlen);
	if (fd < 0)
		return false;
	out->f = fdopen(fd, "wb");
	if (!out->f) {
		int e = errno;
		close(fd);
		return fail(err, errlen, strerror(e));
	}
	return true;
}

bool outfile_open(const char *path, OutFile *out, char *err, size_t errlen)
{
	memset(out, 0, sizeof *out);
	if (!strcmp(path, "-")) {
		if (isatty(STDOUT_FILENO))
			return fail(err, errlen, "standard output is a terminal (redirect or pipe it)");
		out->f = stdout;
		out->is_stdout = true;
		return true;
	}
	size_t len = strlen(path);
	struct stat sb;
	if (stat(path, &sb) == 0) {
		if (S_ISDIR(sb.st_mode))
			return fail(err, errlen, "is a directory");
		if (!S_ISREG(sb.st_mode))
			return open_in_place(path, out, err, errlen);
		/* A regular file, perhaps behind links: replace it where it is. */
		char *real = realpath(path, NULL);
		struct stat rb;
		if (!real)
			return fail(err, errlen, strerror(errno));
		if (stat(real, &rb) != 0 || rb.st_dev != sb.st_dev || rb.st_ino != sb.st_ino) {
			/* No name reaches this file (an open but deleted file behind
			 * /dev/stdout): it can only be written in place. */
			free(real);
			return open_in_place(path, out, err, errlen);
		}
		return open_atomic(real, sb.st_mode & 0777, out, err, errlen);
	}
	if (errno != ENOENT)
		return fail(err, errlen, strerror(errno));
	if (len > 0 && path[len - 1] == '/')
		return fail(err, errlen, "is a directory");
	/* Nothing there yet, or a link to nothing yet: create the final name. */
	char *final = follow_links(path);
	if (!final)
		return fail(err, errlen, strerror(errno));
	return open_atomic(final, new_file_mode(), out, err, errlen);
}

/* Makes the rename itself durable; a file system that cannot is no error. */
static void sync_dir(const char *path)
{
	char *dir = dir_of(path);
	int fd = dir ? open(dir, O_RDONLY | O_DIRECTORY) : -1;
	if (fd >= 0) {
		(void)fsync(fd);
		close(fd);
	}
	free(dir);
}

bool outfile_commit(OutFile *out, char *err, size_t errlen)
{
	int e = 0;
	if (out->is_stdout) {
		if (fflush(stdout) != 0)
			e = errno;
	} else {
		if (fflush(out->f) != 0)
			e = errno;
		if (!e && out->tmp && fsync(fileno(out->f)) != 0)
			e = errno;
		if (fclose(out->f) != 0 && !e)
			e = errno;
		if (!e && out->tmp && rename(out->tmp, out->final) != 0)
			e = errno;
		if (out->tmp) {
			if (e)
				unlink(out->tmp);
			else
				sync_dir(out->final);
		}
	}
	tempfiles_forget(out->tracked - 1);
	free(out->tmp);
	free(out->final);
	memset(out, 0, sizeof *out);
	if (e)
		return fail(err, errlen, strerror(e));
	return true;
}

void outfile_abort(OutFile *out)
{
	if (out->f && !out->is_stdout)
		fclose(out->f);
	if (out->tmp)
		unlink(out->tmp);
	tempfiles_forget(out->tracked - 1);
	free(out->tmp);
	free(out->final);
	memset(out, 0, sizeof *out);
}
