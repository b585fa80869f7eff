/*
 * A test-only LD_PRELOAD library that takes layers out of --check's
 * sandbox from outside, as tests/xfault.c plants faults in the window, so
 * that cglab carries no test hook and tests/test_check_attacks.sh can show
 * each of these layers able to fail.  They are cglab's own calls, made
 * before bwrap starts, which no bwrap given as CGLAB_BWRAP can undo (a
 * dropped uid cannot be taken back, a hard limit not raised, cglab's
 * memory and descriptors are not bwrap's).  It acts on CGLAB_FAULT, a
 * comma-separated list of:
 *
 *   keep-uid        setgroups, setresgid, setresuid and chown do nothing:
 *                   run as root, the sandbox keeps root's uid instead of
 *                   65534 (and the compile's directory stays root's).
 *   dumpable        prctl(PR_SET_DUMPABLE, 0) does nothing: a process of
 *                   cglab's uid may open its /proc/PID/mem.
 *   no-nnp          prctl(PR_SET_NO_NEW_PRIVS) does nothing (libseccomp's
 *                   call too): under --unsafe, run as root (who may load a
 *                   filter without it), the program may gain privileges
 *                   by exec; as an ordinary user the kernel then refuses
 *                   the filter.  bwrap sets the flag itself in a sandbox.
 *   no-deathsig     prctl(PR_SET_PDEATHSIG) does nothing: a file job, a
 *                   sandbox's bwrap and an unsafe program do not die with
 *                   cglab (bwrap's own --die-with-parent is bwrap's).
 *   no-limits       setrlimit does nothing: no CPU, memory or file size
 *                   limit on the compiler or the program.
 *   clock-stopped   clock_gettime(CLOCK_MONOTONIC) gives the time of its
 *                   first call forever: no wall-clock deadline of cglab's
 *                   ever passes, so that what ends a program that computes
 *                   on is its CPU limit alone, whatever the machine's load.
 *   output          the child's open("/dev/null", O_RDWR) gives cglab's
 *                   stderr instead: a program's stdout and stderr (and the
 *                   compile's stdin) reach the teacher.
 *   poll-fails      poll fails (ENOMEM), as the kernel's poll may for
 *                   want of memory: cglab cannot wait for the compiler's
 *                   messages, and must say so and stop, not wait on.
 *   poll-fails-one  a poll of one descriptor fails (ENOMEM): the compile's
 *                   polls, of two (its messages and its tools' statuses),
 *                   go through, and the run's watch of a program's records
 *                   fails, which must stop the file at once, not spin to
 *                   each case's deadline.
 *
 * LD_PRELOAD is taken out of the environment at load, so that only cglab
 * (and the processes it forks) carries the faults, never bwrap, the
 * compiler or a student's program.  Without CGLAB_FAULT every call goes
 * straight to the real function.
 */

#define _GNU_SOURCE /* RTLD_NEXT, setresuid */
#include <dlfcn.h>
#include <fcntl.h>
#include <errno.h>
#include <grp.h>
#include <poll.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "plantlist.h"

__attribute__((constructor)) static void unload_from_children(void)
{
	unsetenv("LD_PRELOAD");
}

/*
 * The interposers below are written alike on purpose: each is one libc
 * call, its plant's fault when planted, else the real call (from dlsym).
 */
int setgroups(size_t n, const gid_t *list)
{
	static int (*real)(size_t, const gid_t *);
	if (planted("keep-uid"))
		return 0;
	if (!real)
		real = (int (*)(size_t, const gid_t *))dlsym(RTLD_NEXT, "setgroups");
	return real(n, list);
}

int setresgid(gid_t r, gid_t e, gid_t s)
{
	static int (*real)(gid_t, gid_t, gid_t);
	if (planted("keep-uid"))
		return 0;
	if (!real)
		real = (int (*)(gid_t, gid_t, gid_t))dlsym(RTLD_NEXT, "setresgid");
	return real(r, e, s);
}

int setresuid(uid_t r, uid_t e, uid_t s)
{
	static int (*real)(uid_t, uid_t, uid_t);
	if (planted("keep-uid"))
		return 0;
	if (!real)
		real = (int (*)(uid_t, uid_t, uid_t))dlsym(RTLD_NEXT, "setresuid");
	return real(r, e, s);
}

int chown(const char *path, uid_t uid, gid_t gid)
{
	static int (*real)(const char *, uid_t, gid_t);
	if (planted("keep-uid"))
		return 0;
	if (!real)
		real = (int (*)(const char *, uid_t, gid_t))dlsym(RTLD_NEXT, "chown");
	return real(path, uid, gid);
}

int prctl(int option, ...)
{
	static int (*real)(int, unsigned long, unsigned long, unsigned long, unsigned long);
	va_list ap;
	va_start(ap, option);
	unsigned long a2 = va_arg(ap, unsigned long), a3 = va_arg(ap, unsigned long);
	unsigned long a4 = va_arg(ap, unsigned long), a5 = va_arg(ap, unsigned long);
	va_end(ap);
	if (option == PR_SET_DUMPABLE && a2 == 0 && planted("dumpable"))
		return 0;
	if (option == PR_SET_PDEATHSIG && planted("no-deathsig"))
		return 0;
	if (option == PR_SET_NO_NEW_PRIVS && planted("no-nnp"))
		return 0;
	if (!real)
		real = (int (*)(int, unsigned long, unsigned long, unsigned long,
		                unsigned long))dlsym(RTLD_NEXT, "prctl");
	return real(option, a2, a3, a4, a5);
}

int setrlimit(__rlimit_resource_t resource, const struct rlimit *rl)
{
	static int (*real)(__rlimit_resource_t, const struct rlimit *);
	if (planted("no-limits"))
		return 0;
	if (!real)
		real = (int (*)(__rlimit_resource_t, const struct rlimit *))dlsym(RTLD_NEXT,
		                                                                  "setrlimit");
	return real(resource, rl);
}

int setrlimit64(__rlimit_resource_t resource, const struct rlimit64 *rl)
{
	static int (*real)(__rlimit_resource_t, const struct rlimit64 *);
	if (planted("no-limits"))
		return 0;
	if (!real)
		real = (int (*)(__rlimit_resource_t, const struct rlimit64 *))dlsym(RTLD_NEXT,
		                                                                    "setrlimit64");
	return real(resource, rl);
}

int clock_gettime(clockid_t clock, struct timespec *ts)
{
	static int (*real)(clockid_t, struct timespec *);
	static struct timespec first;
	static bool have_first;
	if (!real)
		real = (int (*)(clockid_t, struct timespec *))dlsym(RTLD_NEXT, "clock_gettime");
	if (clock != CLOCK_MONOTONIC || !planted("clock-stopped"))
		return real(clock, ts);
	if (!have_first)
		have_first = real(clock, &first) == 0;
	*ts = first;
	return 0;
}

/* open and open64 alike (cglab's calls name either, with or without large files). */
static int open_with(const char *name, const char *path, int flags, va_list ap)
{
	mode_t mode = flags & (O_CREAT | O_TMPFILE) ? (mode_t)va_arg(ap, int) : 0;
	if (planted("output") && !strcmp(path, "/dev/null") && flags == O_RDWR)
		return dup(2);
	int (*real)(const char *, int, ...) = (int (*)(const char *, int, ...))dlsym(RTLD_NEXT,
	                                                                               name);
	return real(path, flags, mode);
}

int open(const char *path, int flags, ...)
{
	va_list ap;
	va_start(ap, flags);
	int fd = open_with("open", path, flags, ap);
	va_end(ap);
	return fd;
}

int open64(const char *path, int flags, ...)
{
	va_list ap;
	va_start(ap, flags);
	int fd = open_with("open64", path, flags, ap);
	va_end(ap);
	return fd;
}

int poll(struct pollfd *fds, nfds_t n, int timeout)
{
	static int (*real)(struct pollfd *, nfds_t, int);
	if (planted("poll-fails") || (n == 1 && planted("poll-fails-one"))) {
		errno = ENOMEM;
		return -1;
	}
	if (!real)
		real = (int (*)(struct pollfd *, nfds_t, int))dlsym(RTLD_NEXT, "poll");
	return real(fds, n, timeout);
}
