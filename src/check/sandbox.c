#define _GNU_SOURCE /* setresuid, setgroups, unshare */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <limits.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check/sandbox.h"

enum { MAX_ARGS = 160 };
#define MOVED_SCRATCH "/tmp"

int64_t sandbox_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

int sandbox_poll(struct pollfd *fds, nfds_t n, int64_t deadline_ms)
{
	for (;;) {
		int64_t left = deadline_ms - sandbox_now_ms();
		if (left <= 0)
			return 0;
		int ready = poll(fds, n, left > INT_MAX ? INT_MAX : (int)left);
		if (ready > 0 || (ready < 0 && errno != EINTR))
			return ready;
		/* poll's own timeout, or a signal: the deadline is the clock's to tell */
	}
}

const char *sandbox_bwrap(void)
{
	const char *env = getenv("CGLAB_BWRAP");
	return env && *env ? env : BWRAP_PATH;
}

const char *sandbox_other_bwrap(void)
{
	const char *bwrap = sandbox_bwrap();
	return strcmp(bwrap, BWRAP_PATH) ? bwrap : NULL;
}

void sandbox_bind(SandboxSpec *s, const char *host, const char *inside)
{
	if (s->nro < SANDBOX_MAX_BINDS)
		s->ro[s->nro++] = (SandboxBind){host, inside};
}

typedef struct {
	char *argv[MAX_ARGS];
	int argc;
	char store[4096]; /* symlink targets and numbers */
	size_t used;
} Args;

static void arg(Args *a, const char *s)
{
	if (a->argc < MAX_ARGS - 1)
		a->argv[a->argc++] = (char *)s;
	a->argv[a->argc] = NULL;
}

static const char *keep(Args *a, const char *s)
{
	size_t n = strlen(s) + 1;
	if (a->used + n > sizeof a->store)
		return "";
	char *p = a->store + a->used;
	memcpy(p, s, n);
	a->used += n;
	return p;
}

/*
 * The host's top-level system directory path as the sandbox needs it: a
 * symlink (/lib -> usr/lib on merged-/usr systems) is recreated, a
 * directory is bound read-only, anything else is left out.
 */
static void system_path(Args *a, const char *path)
{
	struct stat st;
	char target[256];
	if (lstat(path, &st) != 0)
		return;
	if (S_ISLNK(st.st_mode)) {
		ssize_t n = readlink(path, target, sizeof target - 1);
		if (n <= 0)
			return;
		target[n] = 0;
		arg(a, "--symlink");
		arg(a, keep(a, target));
		arg(a, path);
	} else if (S_ISDIR(st.st_mode) || S_ISREG(st.st_mode)) {
		arg(a, "--ro-bind");
		arg(a, path);
		arg(a, path);
	}
}

/*
 * The compiler's world: /usr (where cc, cc1, as, ld, the C library and its
 * headers live), the /lib and /bin links or directories, and of /etc only
 * the alternatives (/usr/bin/cc -> /etc/alternatives/cc) and the dynamic
 * loader's cache.  Never /etc/shadow, /home, /root, /tmp, /dev/shm, /proc.
 */
static void system_paths(Args *a)
{
	static const char *const paths[] = {
		"/usr", "/lib", "/lib64", "/lib32", "/libx32", "/bin", "/sbin",
		"/etc/alternatives", "/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d",
	};
	for (size_t i = 0; i < sizeof paths / sizeof *paths; i++)
		system_path(a, paths[i]);
}

/* Where bwrap finds host: under MOVED_SCRATCH when the scratch directory was moved there. */
static const char *host_path(const SandboxSpec *s, const char *host, bool moved)
{
	static char path[600];
	size_t n = s->scratch ? strlen(s->scratch) : 0;
	if (!moved || strncmp(host, s->scratch, n) || (host[n] && host[n] != '/'))
		return host;
	snprintf(path, sizeof path, "%s%s", MOVED_SCRATCH, host + n);
	return path;
}

static void bwrap_args(Args *a, const SandboxSpec *s, int seccomp_fd, bool moved)
{
	char num[32];
	arg(a, sandbox_bwrap());
	arg(a, "--unshare-all");
	arg(a, "--unshare-user");
	arg(a, "--disable-userns");
	arg(a, "--die-with-parent");
	arg(a, "--new-session");
	arg(a, "--hostname");
	arg(a, "cglab");
	arg(a, "--clearenv");
	arg(a, "--setenv");
	arg(a, "PATH");
	arg(a, "/usr/bin:/bin");
	arg(a, "--setenv");
	arg(a, "LC_ALL");
	arg(a, "C");
	arg(a, "--dev-bind");
	arg(a, "/dev/null");
	arg(a, "/dev/null");
	if (s->system)
		system_paths(a);
	if (s->tmpfs) {
		snprintf(num, sizeof num, "%zu", s->tmpfs_bytes);
		arg(a, "--size");
		arg(a, keep(a, num));
		arg(a, "--tmpfs");
		arg(a, s->tmpfs);
		arg(a, "--setenv");
		arg(a, "TMPDIR");
		arg(a, s->tmpfs);
	}
	if (s->rw.host) {
		arg(a, "--bind");
		arg(a, keep(a, host_path(s, s->rw.host, moved)));
		arg(a, s->rw.inside);
	}
	for (int i = 0; i < s->nro; i++) {
		arg(a, "--ro-bind");
		arg(a, keep(a, host_path(s, s->ro[i].host, moved)));
		arg(a, s->ro[i].inside);
	}
	/* The root and everything made in it read-only from here on. */
	arg(a, "--remount-ro");
	arg(a, "/");
	arg(a, "--chdir");
	arg(a, s->cwd);
	snprintf(num, sizeof num, "%d", seccomp_fd);
	arg(a, "--seccomp");
	arg(a, keep(a, num));
	if (s->as_pid_1)
		arg(a, "--as-pid-1");
	arg(a, "--");
	for (char *const *p = s->argv; *p; p++)
		arg(a, *p);
}

static void limit(int resource, long long value)
{
	if (value <= 0)
		return;
	struct rlimit rl = {(rlim_t)value, (rlim_t)value};
	setrlimit(resource, &rl);
}

/*
 * Run as root, bwrap is started as SANDBOX_UID, which may have no way
 * through the directories above the scratch directory ($TMPDIR may be
 * private to root).  In a mount namespace of the child's own, the scratch
 * directory is bound on MOVED_SCRATCH (world-searchable /tmp, hidden
 * there only for this child); false, changing nothing, if that fails.
 */
static bool move_scratch(const SandboxSpec *s)
{
	if (!s->scratch || unshare(CLONE_NEWNS) != 0)
		return false;
	return mount("none", "/", NULL, MS_REC | MS_PRIVATE, NULL) == 0 &&
	       mount(s->scratch, MOVED_SCRATCH, NULL, MS_BIND, NULL) == 0;
}

/*
 * Whatever happens to cglab, the sandbox does not outlive it: called after
 * the uid is dropped, since a change of credentials clears the death
 * signal, and cglab may have died before it was set.
 */
static void die_with_parent(pid_t parent)
{
	if (prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0) != 0 || getppid() != parent)
		_exit(126);
}

/* The spec's CPU, memory, file and stack limits, and no core file. */
static void set_limits(const SandboxSpec *s)
{
	struct rlimit cpu = {(rlim_t)s->cpu_s, (rlim_t)s->cpu_s + 1};
	if (s->cpu_s > 0)
		setrlimit(RLIMIT_CPU, &cpu);
	limit(RLIMIT_AS, s->as_bytes);
	limit(RLIMIT_FSIZE, s->fsize_bytes);
	limit(RLIMIT_STACK, s->stack_bytes);
	struct rlimit zero = {0, 0};
	setrlimit(RLIMIT_CORE, &zero);
}

/* In the child: descriptors, limits, the uid, then exec.  Never returns. */
static void child(const SandboxSpec *s, int seccomp_fd, pid_t parent)
{
	/* Every source descriptor first out of the way of 0 to 4, then into place. */
	int null = fcntl(open("/dev/null", O_RDWR), F_DUPFD, 10);
	int out = s->out_fd >= 0 ? fcntl(s->out_fd, F_DUPFD, 10) : null;
	int rec = s->record_fd >= 0 ? fcntl(s->record_fd, F_DUPFD, 10) : null;
	int sec = seccomp_fd >= 0 ? fcntl(seccomp_fd, F_DUPFD, 10) : -1;
	if (null < 0 || out < 0 || rec < 0 || (seccomp_fd >= 0 && sec < 0) || dup2(null, 0) < 0 ||
	    dup2(out, 1) < 0 || dup2(out, 2) < 0 || dup2(rec, 3) < 0 || (sec >= 0 && dup2(sec, 4) < 0))
		_exit(126);
	for (int fd = seccomp_fd >= 0 ? 5 : 4; fd < 1024; fd++)
		close(fd);
	setpgid(0, 0);
	if (s->unsafe) {
		/*
		 * The filter is built and loaded here, which allocates: before the
		 * address-space limit, which leaves a sanitized cglab no room for
		 * its allocator (both filters allow prlimit64, which sets the limits).
		 */
		die_with_parent(parent);
		if (chdir(s->cwd) != 0 || !filter_install(s->filter))
			_exit(126);
		set_limits(s);
		execvp(s->argv[0], s->argv);
		_exit(127);
	}
	set_limits(s);
	bool moved = geteuid() == 0 && move_scratch(s);
	if (geteuid() == 0 && (setgroups(0, NULL) != 0 || setresgid(SANDBOX_GID, SANDBOX_GID,
	                                                              SANDBOX_GID) != 0 ||
	                       setresuid(SANDBOX_UID, SANDBOX_UID, SANDBOX_UID) != 0))
		_exit(126);
	die_with_parent(parent);
	static Args a;
	bwrap_args(&a, s, 4, moved);
	execv(a.argv[0], a.argv);
	_exit(127);
}

pid_t sandbox_spawn(const SandboxSpec *s, char *err, size_t errlen)
{
	int seccomp_fd = -1;
	if (!s->unsafe && (seccomp_fd = filter_bpf_fd(s->filter, err, errlen)) < 0)
		return -1;
	pid_t parent = getpid();
	pid_t pid = fork();
	if (pid < 0)
		snprintf(err, errlen, "cannot start a process: %s", strerror(errno));
	if (pid == 0)
		child(s, seccomp_fd, parent);
	if (seccomp_fd >= 0)
		close(seccomp_fd);
	return pid;
}

void sandbox_kill(pid_t pid, bool unsafe)
{
	(void)unsafe;
	/*
	 * The process group: the unsafe command's, or bwrap's (whose sandbox
	 * dies with it, --die-with-parent and PID namespace init).
	 */
	kill(-pid, SIGKILL);
	kill(pid, SIGKILL);
}

int sandbox_wait(pid_t pid, int64_t deadline_ms, bool *killed)
{
	struct rusage usage;
	return sandbox_wait_usage(pid, deadline_ms, killed, &usage);
}

int sandbox_wait_usage(pid_t pid, int64_t deadline_ms, bool *killed, struct rusage *usage)
{
	int status = 0;
	*killed = false;
	memset(usage, 0, sizeof *usage);
	for (;;) {
		pid_t w = wait4(pid, &status, *killed ? 0 : WNOHANG, usage);
		if (w == pid || (w < 0 && errno != EINTR))
			return status;
		if (w == 0 && sandbox_now_ms() >= deadline_ms) {
			sandbox_kill(pid, false);
			*killed = true;
		} else if (w == 0) {
			struct timespec ts = {0, 2000000};
			nanosleep(&ts, NULL);
		}
	}
}

bool sandbox_probe(char *why, size_t len)
{
	const char *bwrap = sandbox_bwrap();
	if (access(bwrap, X_OK) != 0) {
		snprintf(why, len, "bubblewrap (%s) is not installed: install it (Debian and Ubuntu: "
		         "apt install bubblewrap; Fedora: dnf install bubblewrap)", bwrap);
		return false;
	}
	int fds[2];
	if (pipe(fds) != 0) {
		snprintf(why, len, "cannot make a pipe: %s", strerror(errno));
		return false;
	}
	/* A command that cannot exist: bwrap gets as far as exec only if it could build the sandbox. */
	char *argv[] = {"/cglab-probe", NULL};
	SandboxSpec s = {.filter = FILTER_RUN, .cwd = "/", .argv = argv, .out_fd = fds[1],
	                 .record_fd = -1};
	char err[200];
	pid_t pid = sandbox_spawn(&s, err, sizeof err);
	close(fds[1]);
	if (pid < 0) {
		close(fds[0]);
		snprintf(why, len, "%s", err);
		return false;
	}
	char out[400];
	size_t n = 0;
	ssize_t k;
	while ((k = read(fds[0], out + n, sizeof out - 1 - n)) > 0 || (k < 0 && errno == EINTR))
		n += k > 0 ? (size_t)k : 0;
	out[n] = 0;
	close(fds[0]);
	bool killed;
	sandbox_wait(pid, sandbox_now_ms() + 10000, &killed);
	if (strstr(out, "execvp /cglab-probe"))
		return true;
	out[strcspn(out, "\n")] = 0;
	snprintf(why, len, "bubblewrap cannot make a sandbox here (%s): enable unprivileged user "
	         "namespaces (sysctl kernel.unprivileged_userns_clone=1, "
	         "user.max_user_namespaces > 0, or on Ubuntu "
	         "kernel.apparmor_restrict_unprivileged_userns=0)", n ? out : "no message");
	return false;
}
