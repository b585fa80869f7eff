#define _GNU_SOURCE /* O_NOFOLLOW, O_DIRECTORY, fdopendir */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check/scratch.h"

enum { CREATE = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC };

static bool write_all(int fd, const char *data, size_t n)
{
	size_t off = 0;
	while (off < n) {
		ssize_t k = write(fd, data + off, n - off);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0) {
			if (k == 0)
				errno = EIO;
			return false;
		}
		off += (size_t)k;
	}
	return true;
}

/* Closes fd; false (errno kept) when ok was false or the close failed. */
static bool close_keeping(int fd, bool ok)
{
	int saved = errno;
	bool closed = close(fd) == 0;
	if (!ok)
		errno = saved;
	return ok && closed;
}

bool scratch_write(const char *path, const void *data, size_t n, mode_t mode)
{
	int fd = open(path, CREATE, mode);
	return fd >= 0 && close_keeping(fd, write_all(fd, data, n));
}

FILE *scratch_create(const char *path)
{
	int fd = open(path, CREATE, 0644);
	FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
	if (fd >= 0 && !f)
		close_keeping(fd, false);
	return f;
}

bool scratch_copy(const char *from, const char *to, mode_t mode, long long max)
{
	int in = open(from, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
	if (in < 0)
		return false;
	struct stat st;
	if (fstat(in, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > max) {
		int why = errno;
		if (fstat(in, &st) == 0)
			why = S_ISREG(st.st_mode) ? EFBIG : EINVAL;
		close(in);
		errno = why;
		return false;
	}
	int out = open(to, CREATE, mode);
	if (out < 0)
		return close_keeping(in, false);
	bool ok = true;
	long long total = 0;
	char buf[65536];
	for (;;) {
		ssize_t k = read(in, buf, sizeof buf);
		if (k < 0 && errno == EINTR)
			continue;
		if (k < 0 || (total += k) > max) {
			errno = k < 0 ? errno : EFBIG;
			ok = false;
		}
		if (k <= 0 || !ok || !(ok = write_all(out, buf, (size_t)k)))
			break;
	}
	close(in);
	ok = close_keeping(out, ok);
	if (!ok)
		unlink(to);
	return ok;
}

/* Removes name in the directory dirfd, a directory's entries first, through descriptors only. */
static void remove_at(int dirfd, const char *name, int depth)
{
	if (unlinkat(dirfd, name, 0) == 0 || (errno != EISDIR && errno != EPERM) || depth > 64)
		return;
	int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
	DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
	if (!d) {
		if (fd >= 0)
			close(fd);
		return;
	}
	struct dirent *e;
	while ((e = readdir(d)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			remove_at(fd, e->d_name, depth + 1);
	closedir(d);
	unlinkat(dirfd, name, AT_REMOVEDIR);
}

void scratch_remove(const char *path)
{
	remove_at(AT_FDCWD, path, 0);
}
