#ifndef CGLAB_CHECK_SANDBOX_H
#define CGLAB_CHECK_SANDBOX_H

/*
 * The kernel sandbox every compile and every case of --check runs in,
 * built by bubblewrap (bwrap): new user, PID, mount, network, IPC, UTS
 * and cgroup namespaces (--unshare-all, the user namespace required), a new
 * session without a controlling terminal, an empty environment, an empty
 * tmpfs root holding only what the spec names (read-only) and one
 * writable directory, /dev/null as the only device, no /proc, no further
 * user namespaces, NO_NEW_PRIVS and a seccomp filter (filter.h).  Its
 * processes die with cglab (--die-with-parent): killing the bwrap process
 * sandbox_spawn returns kills the whole namespace.  Run as root, bwrap
 * itself is started as the unprivileged uid SANDBOX_UID, so nothing in
 * the sandbox is root outside it.
 *
 * An unsafe spec (--unsafe, the teacher's choice) runs the command without
 * bwrap: a plain child with the same limits and the filter, in the host's
 * file system as the user running cglab.
 */

#include <poll.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#include "check/filter.h"

enum { SANDBOX_UID = 65534, SANDBOX_GID = 65534, SANDBOX_MAX_BINDS = 16 };

typedef struct {
	const char *host;   /* a file or directory of the host */
	const char *inside; /* where the sandbox sees it */
} SandboxBind;

typedef struct {
	bool unsafe;            /* no namespaces: see above */
	const char *scratch;    /* cglab's scratch directory, above every bind of it */
	FilterKind filter;
	bool system;            /* the compiler's paths (/usr, /lib*, /bin, /etc/alternatives...) */
	SandboxBind ro[SANDBOX_MAX_BINDS]; /* read-only binds */
	int nro;
	SandboxBind rw;         /* the one writable directory (host NULL: none) */
	const char *tmpfs;      /* a size-limited tmpfs mounted here (NULL: none) */
	size_t tmpfs_bytes;
	const char *cwd;        /* the working directory, inside (a host path when unsafe) */
	char *const *argv;      /* the command, inside paths, NULL-terminated */
	long cpu_s;             /* RLIMIT_CPU */
	long long as_bytes;     /* RLIMIT_AS */
	long long fsize_bytes;  /* RLIMIT_FSIZE */
	long long stack_bytes;  /* RLIMIT_STACK (0: inherited) */
	int out_fd;             /* the command's stdout and stderr (-1: /dev/null) */
	int record_fd;          /* the command's fd 3 (-1: none) */
	bool as_pid_1;          /* the command is the namespace's init, not a child of bwrap's */
} SandboxSpec;

/* sandbox_bind appends a read-only bind to s (ignored past SANDBOX_MAX_BINDS). */
void sandbox_bind(SandboxSpec *s, const char *host, const char *inside);

/*
 * sandbox_spawn starts s's command; its stdin is /dev/null.  Returns the
 * pid to wait for and kill (bwrap's, or the command's when unsafe), or -1
 * with a message in err.
 */
pid_t sandbox_spawn(const SandboxSpec *s, char *err, size_t errlen);

/*
 * sandbox_wait waits for pid until deadline_ms (CLOCK_MONOTONIC,
 * sandbox_now_ms), then kills it and everything in its namespace.  Returns
 * its wait status; *killed says whether the deadline killed it.
 * sandbox_wait_usage also gives, in *usage, what the kernel measured of
 * pid and of the processes it waited for: of the whole sandbox only when
 * the spec's command was its init (as_pid_1) and waited for its programs,
 * since bwrap leaves its own init unwaited for.  The kernel ignores a
 * limit's SIGXCPU or SIGXFSZ to init: a command that is init should run
 * the real one as its child (sh -c '"$@"; exit $?').
 */
int sandbox_wait(pid_t pid, int64_t deadline_ms, bool *killed);
struct rusage;
int sandbox_wait_usage(pid_t pid, int64_t deadline_ms, bool *killed, struct rusage *usage);

/* sandbox_kill kills pid's sandbox (its process group when unsafe). */
void sandbox_kill(pid_t pid, bool unsafe);

int64_t sandbox_now_ms(void);

/*
 * sandbox_poll waits, as poll(2), for fds until deadline_ms (the clock of
 * sandbox_now_ms).  Returns the number of ready descriptors (> 0); 0 once
 * the deadline has passed; -1 with errno when poll fails other than by an
 * interruption (EINTR waits on).  A failure is final, for the caller to
 * stop on: the same call would fail again at once, and waiting on would
 * spin until the deadline.
 */
int sandbox_poll(struct pollfd *fds, nfds_t n, int64_t deadline_ms);

/*
 * sandbox_probe tries an empty sandbox once.  False, with what to install
 * or enable in why, when bwrap is missing or user namespaces are refused.
 */
bool sandbox_probe(char *why, size_t len);

/* The bwrap cglab runs: $CGLAB_BWRAP, else the one configure found. */
const char *sandbox_bwrap(void);

/* sandbox_bwrap when it is not the one configure found (CGLAB_BWRAP names another), else NULL. */
const char *sandbox_other_bwrap(void);

#endif
