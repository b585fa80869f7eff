#include <errno.h>
#include <seccomp.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "check/filter.h"

/*
 * What a student's program may call.  Names, not numbers, so that a call
 * the architecture lacks (open on aarch64) is skipped, not an error.
 * ioctl is allowed for TCGETS only (stdio asks whether fd 1 is a
 * terminal).  kill, tgkill and tkill (raise, abort) are added by build:
 * in the sandbox they reach only its own PID namespace; under --unsafe,
 * which has none, only the program itself.
 */
static const char *const run_allowed[] = {
	"execve", "brk", "arch_prctl", "set_tid_address", "set_robust_list", "rseq",
	"prlimit64", "getrlimit", "uname", "getrandom", "readlink", "readlinkat",
	"mmap", "munmap", "mremap", "mprotect", "madvise",
	"read", "write", "readv", "writev", "pread64", "pwrite64", "lseek", "close",
	"fstat", "newfstatat", "stat", "lstat", "statx", "open", "openat", "access", "faccessat",
	"faccessat2", "fcntl", "dup", "dup2", "dup3", "getcwd",
	"exit", "exit_group", "rt_sigaction", "rt_sigprocmask", "rt_sigreturn", "sigaltstack",
	"getpid", "gettid", "getppid",
	"getuid", "geteuid", "getgid", "getegid",
	"clock_gettime", "clock_getres", "clock_nanosleep", "nanosleep", "gettimeofday", "time",
	"times", "getrusage", "sched_yield", "futex", "sysinfo",
	"wait4", "waitid", /* bwrap's init (PID 1 of the sandbox) runs under the filter too */
};

/* What the compiler may not call (everything else it may). */
static const char *const compile_refused[] = {
	"socket", "socketpair", "connect", "bind", "listen", "accept", "accept4",
	"sendto", "sendmsg", "recvfrom", "recvmsg",
	"ptrace", "process_vm_readv", "process_vm_writev", "pidfd_getfd", "pidfd_open",
	"keyctl", "add_key", "request_key", "bpf", "perf_event_open", "userfaultfd",
	"init_module", "finit_module", "delete_module", "kexec_load", "kexec_file_load",
	"mount", "umount2", "pivot_root", "chroot", "unshare", "setns",
	"open_by_handle_at", "name_to_handle_at",
	"io_uring_setup", "io_uring_enter", "io_uring_register",
	"move_mount", "open_tree", "fsopen", "fsmount", "fsconfig", "fspick",
};

static int add(scmp_filter_ctx ctx, uint32_t action, const char *name)
{
	int nr = seccomp_syscall_resolve_name(name);
	if (nr == __NR_SCMP_ERROR)
		return 0; /* not a call of this architecture */
	return seccomp_rule_add(ctx, action, nr, 0);
}

/*
 * action for ioctl(fd, request, ...) with this one request.  The argument
 * is spelled out whole: SCMP_A1's compound literal leaves datum_b to the
 * default, which clang's -Wmissing-field-initializers reports.
 */
static int ioctl_rule(scmp_filter_ctx ctx, uint32_t action, unsigned long request)
{
	const struct scmp_arg_cmp request_is = {.arg = 1, .op = SCMP_CMP_EQ, .datum_a = request,
	                                        .datum_b = 0};
	return seccomp_rule_add_array(ctx, action, SCMP_SYS(ioctl), 1, &request_is);
}

/* Allows call when its first argument is first (spelled out as ioctl_rule's). */
static int allow_first_arg(scmp_filter_ctx ctx, int call, scmp_datum_t first)
{
	const struct scmp_arg_cmp first_is = {.arg = 0, .op = SCMP_CMP_EQ, .datum_a = first,
	                                      .datum_b = 0};
	return seccomp_rule_add_array(ctx, SCMP_ACT_ALLOW, call, 1, &first_is);
}

/*
 * The signals a program may send: any within its PID namespace (self 0),
 * else only to itself (the single process self; pid 0 is its own process
 * group, which holds it alone).
 */
static int add_signals(scmp_filter_ctx ctx, pid_t self)
{
	uint32_t allow = SCMP_ACT_ALLOW;
	if (self == 0)
		return seccomp_rule_add(ctx, allow, SCMP_SYS(kill), 0) ||
		       seccomp_rule_add(ctx, allow, SCMP_SYS(tgkill), 0) ||
		       seccomp_rule_add(ctx, allow, SCMP_SYS(tkill), 0);
	return allow_first_arg(ctx, SCMP_SYS(kill), (scmp_datum_t)self) ||
	       allow_first_arg(ctx, SCMP_SYS(kill), 0) ||
	       allow_first_arg(ctx, SCMP_SYS(tgkill), (scmp_datum_t)self) ||
	       allow_first_arg(ctx, SCMP_SYS(tkill), (scmp_datum_t)self);
}

static scmp_filter_ctx build(FilterKind kind, pid_t self)
{
	uint32_t deny = SCMP_ACT_ERRNO(EPERM);
	scmp_filter_ctx ctx = seccomp_init(kind == FILTER_RUN ? deny : SCMP_ACT_ALLOW);
	if (!ctx)
		return NULL;
	int rc = seccomp_attr_set(ctx, SCMP_FLTATR_ACT_BADARCH, SCMP_ACT_KILL_PROCESS);
	if (kind == FILTER_RUN) {
		for (size_t i = 0; rc == 0 && i < sizeof run_allowed / sizeof *run_allowed; i++)
			rc = add(ctx, SCMP_ACT_ALLOW, run_allowed[i]);
		if (rc == 0)
			rc = ioctl_rule(ctx, SCMP_ACT_ALLOW, TCGETS);
		if (rc == 0)
			rc = add_signals(ctx, self);
	} else {
		for (size_t i = 0; rc == 0 && i < sizeof compile_refused / sizeof *compile_refused; i++)
			rc = add(ctx, deny, compile_refused[i]);
		if (rc == 0)
			rc = ioctl_rule(ctx, deny, TIOCSTI);
	}
	if (rc != 0) {
		seccomp_release(ctx);
		return NULL;
	}
	return ctx;
}

int filter_bpf_fd(FilterKind kind, char *err, size_t errlen)
{
	/*
	 * Where libseccomp cannot probe the kernel's API (cglab under valgrind,
	 * which does not know seccomp(2)), it is taken as level 3, the one of
	 * SCMP_ACT_KILL_PROCESS (Linux 4.14): the filter is only exported
	 * here, and bwrap, which loads it, refuses it on an older kernel.
	 */
	if (seccomp_api_get() < 3)
		seccomp_api_set(3);
	scmp_filter_ctx ctx = build(kind, 0);
	if (!ctx) {
		snprintf(err, errlen, "cannot build the seccomp filter (libseccomp)");
		return -1;
	}
	int fds[2];
	if (pipe(fds) != 0) {
		snprintf(err, errlen, "cannot make a pipe: %s", strerror(errno));
		seccomp_release(ctx);
		return -1;
	}
	/* The program is a few hundred instructions: far less than a pipe holds. */
	int rc = seccomp_export_bpf(ctx, fds[1]);
	seccomp_release(ctx);
	close(fds[1]);
	if (rc != 0) {
		snprintf(err, errlen, "cannot export the seccomp filter: %s", strerror(-rc));
		close(fds[0]);
		return -1;
	}
	return fds[0];
}

bool filter_install(FilterKind kind)
{
	scmp_filter_ctx ctx = build(kind, getpid());
	if (!ctx)
		return false;
	/* libseccomp sets NO_NEW_PRIVS itself (SCMP_FLTATR_CTL_NNP defaults on). */
	bool ok = prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && seccomp_load(ctx) == 0;
	seccomp_release(ctx);
	return ok;
}
