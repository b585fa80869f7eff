#ifndef CGLAB_CHECK_FILTER_H
#define CGLAB_CHECK_FILTER_H

/*
 * The seccomp filters of --check's sandbox, built with libseccomp.
 *
 * FILTER_RUN is an allowlist for a student's program on one case: the
 * calls a computing program and a static C library make (memory, its own
 * open files, time, its own signals, exit) and the one execve that starts
 * it.  New processes and threads, sockets, ptrace, other processes'
 * memory, terminal ioctls (TIOCSTI), namespaces, mounts and keyrings are
 * refused with EPERM; a call of another architecture's numbering kills.
 * Signals reach the sandbox's PID namespace (filter_bpf_fd), or, loaded
 * by filter_install (--unsafe: no namespace), the program alone.
 *
 * FILTER_COMPILE is a denylist for the compiler, which must start cc1, as
 * and ld: sockets, ptrace, process_vm_*, TIOCSTI, namespaces and mounts,
 * keyrings, bpf, perf events and kernel modules are refused.
 */

#include <stdbool.h>
#include <stddef.h>

typedef enum { FILTER_RUN, FILTER_COMPILE } FilterKind;

/*
 * filter_bpf_fd returns the read end of a pipe holding kind's filter as a
 * classic BPF program (bwrap --seccomp FD), or -1 with a message in err.
 */
int filter_bpf_fd(FilterKind kind, char *err, size_t errlen);

/*
 * filter_install sets NO_NEW_PRIVS and loads kind's filter into the
 * calling process, its signals limited to that process (see above).
 */
bool filter_install(FilterKind kind);

#endif
