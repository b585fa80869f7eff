/*
 * A snapshot (snapshot_save, snapshot_save_beside) ended by SIGTERM at any
 * point of its writing leaves no file: not the empty companion it has just
 * created, not the picture it has just created, not the half-written
 * picture, not the two while the caller fills the companion (before
 * snapshot_release).  The points are made deterministic by interposing
 * open and fclose in this program (snapshot.c, linked statically, calls
 * ours): the process sends itself SIGTERM right after the chosen open
 * created its file in the test's directory, in fclose before the picture
 * is complete, or once the companion holds a part of its table.
 * Each case runs in a child, which must die by SIGTERM (tempfiles.c's
 * handler raises it again) and leave the directory empty; with no signal
 * both files are there.
 */

#define _GNU_SOURCE /* RTLD_NEXT */
#undef _FORTIFY_SOURCE /* its open is an inline wrapper, which could not be defined here */
#include <dirent.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/snapshot.h"
#include "testutil.h"

/* Where the signal comes: after the n-th file created in dir, or in fclose. */
static struct {
	const char *dir;
	int after_create; /* 0: never */
	bool in_fclose;
	int created;
} plant;

static void after_open(const char *path, int flags, int fd)
{
	if (fd < 0 || !(flags & O_CREAT) || !plant.dir ||
	    strncmp(path, plant.dir, strlen(plant.dir)) != 0)
		return;
	if (++plant.created == plant.after_create)
		raise(SIGTERM);
}

/* Prototypes for the interposed functions (-Wmissing-prototypes). */
int open(const char *path, int flags, ...);
int open64(const char *path, int flags, ...);
int fclose(FILE *f);

static int real_open(const char *name, const char *path, int flags, mode_t mode)
{
	int (*next)(const char *, int, ...) = (int (*)(const char *, int, ...))dlsym(RTLD_NEXT, name);
	int fd = next(path, flags, mode);
	after_open(path, flags, fd);
	return fd;
}

/* Both names: with _FILE_OFFSET_BITS=64 on a 32-bit system open is open64. */
int open(const char *path, int flags, ...)
{
	va_list ap;
	va_start(ap, flags);
	mode_t mode = (flags & O_CREAT) ? (mode_t)va_arg(ap, int) : 0;
	va_end(ap);
	return real_open("open", path, flags, mode);
}

int open64(const char *path, int flags, ...)
{
	va_list ap;
	va_start(ap, flags);
	mode_t mode = (flags & O_CREAT) ? (mode_t)va_arg(ap, int) : 0;
	va_end(ap);
	return real_open("open64", path, flags, mode);
}

int fclose(FILE *f)
{
	if (plant.in_fclose)
		raise(SIGTERM);
	int (*next)(FILE *) = (int (*)(FILE *))dlsym(RTLD_NEXT, "fclose");
	return next(f);
}

static int files_in(const char *dir)
{
	DIR *d = opendir(dir);
	ck_assert_ptr_nonnull(d);
	int n = 0;
	struct dirent *e;
	while ((e = readdir(d)))
		n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
	closedir(d);
	return n;
}

/*
 * Saves a picture (with a ".csv" companion when beside, which the child
 * then fills) in a child, the signal planted after_create / in_fclose /
 * while the companion is filled; returns the child's wait status
 * and leaves the number of files in the directory in *left.
 */
static int save_in_child(bool beside, int after_create, bool in_fclose, bool signal_while_filling,
                         int *left)
{
	char dir[] = "/tmp/cglab-snapsig-XXXXXX";
	ck_assert_ptr_nonnull(mkdtemp(dir));
	fflush(NULL);
	pid_t pid = fork();
	ck_assert_int_ge(pid, 0);
	if (pid == 0) {
		/* As a program starts: check's runner handles SIGTERM (it signals
		 * its process group), which tempfiles.c would leave in place. */
		signal(SIGTERM, SIG_DFL);
		signal(SIGINT, SIG_DFL);
		signal(SIGHUP, SIG_DFL);
		Canvas c;
		if (!canvas_new(&c, 64, 48))
			_exit(3);
		canvas_clear(&c, 0x336699);
		plant.dir = dir;
		plant.after_create = after_create;
		plant.in_fclose = in_fclose;
		struct tm when = {.tm_year = 126, .tm_mon = 11, .tm_mday = 24};
		char path[512], companion[512], err[256];
		SnapshotHeld held;
		bool ok = beside ? snapshot_save_beside(dir, "lines", &when, &c, NULL, 0, ".csv", path,
		                                        sizeof path, companion, sizeof companion, &held,
		                                        err, sizeof err)
		                 : snapshot_save(dir, "lines", &when, &c, NULL, 0, path, sizeof path,
		                                 err, sizeof err);
		if (ok && beside) {
			/* The caller fills the companion while both are held, then releases them. */
			FILE *f = fopen(companion, "w");
			if (!f || fputs("x,y\n0,0\n", f) < 0 || fflush(f) != 0)
				_exit(3);
			if (signal_while_filling)
				raise(SIGTERM);
			fclose(f);
			snapshot_release(&held);
		}
		_exit(ok ? 0 : 2);
	}
	int status;
	ck_assert_int_eq(waitpid(pid, &status, 0), pid);
	*left = files_in(dir);
	DIR *d = opendir(dir);
	struct dirent *e;
	while (d && (e = readdir(d))) {
		char p[600];
		snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
		if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
			unlink(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
	return status;
}

static void expect_nothing_left(bool beside, int after_create, bool in_fclose,
                                bool signal_while_filling)
{
	int left;
	int status = save_in_child(beside, after_create, in_fclose, signal_while_filling, &left);
	ck_assert_msg(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM,
	              "beside %d, create %d, fclose %d: the child was not ended by SIGTERM (status %d)",
	              beside, after_create, in_fclose, status);
	ck_assert_msg(left == 0, "beside %d, signal after create %d, in fclose %d: %d files left",
	              beside, after_create, in_fclose, left);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Without a signal the picture and its companion are written. */
START_TEST(no_signal_writes_both)
{
	int left;
	int status = save_in_child(true, 0, false, false, &left);
	ck_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	ck_assert_int_eq(left, 2);
	status = save_in_child(false, 0, false, false, &left);
	ck_assert(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	ck_assert_int_eq(left, 1);
}
END_TEST

/* SIGTERM just after the companion is created, just after the picture is. */
START_TEST(sigterm_after_each_create)
{
	expect_nothing_left(true, 1, false, false);
	expect_nothing_left(true, 2, false, false);
	expect_nothing_left(false, 1, false, false);
}
END_TEST

/* SIGTERM while the picture is written, before it is closed. */
START_TEST(sigterm_while_writing)
{
	expect_nothing_left(true, 0, true, false);
	expect_nothing_left(false, 0, true, false);
}
END_TEST

/* SIGTERM while the caller fills the companion: neither it nor the picture is left. */
START_TEST(sigterm_while_filling_companion)
{
	expect_nothing_left(true, 0, false, true);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("snapshot_signals");
	TCase *t = tcase_create("sigterm");
	tcase_add_test(t, no_signal_writes_both);
	tcase_add_test(t, sigterm_after_each_create);
	tcase_add_test(t, sigterm_while_writing);
	tcase_add_test(t, sigterm_while_filling_companion);
	suite_add_tcase(s, t);
	return s;
}
