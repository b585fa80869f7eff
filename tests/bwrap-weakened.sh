#!/bin/sh
# bwrap-weakened.sh LAYERS ARGS...: the bwrap cglab runs (ARGS), with the
# layers named in LAYERS (comma-separated) left out, so that
# tests/test_check_attacks.sh can prove each attack's check able to fail:
#   net      the host's network namespace kept (its abstract sockets too)
#   pid      the host's PID namespace kept (and no --as-pid-1, which needs one)
#   ipc      the host's IPC namespace kept (its System V objects)
#   uts      the host's UTS namespace kept (its host name, no --hostname)
#   userns   no --disable-userns (the program may make user namespaces)
#   env      no --clearenv (the teacher's environment reaches the program)
#   proc     the host's /proc bound in read-only
#   seccomp  no system call filter
#   session  no new session (the terminal stays the controlling one)
#   tty      /dev/tty bound into the sandbox
#   home     the directory $WEAK_HOME (the test's teacher's home) bound in
#            read-write at its own path, as if the empty root were the host's
# Given through CGLAB_BWRAP, which a teacher's environment never sets to
# this; the real bwrap is $REAL_BWRAP, else bwrap on PATH.
set -u
layers=,$1,
shift
has() { case $layers in *,$1,*) return 0 ;; esac; return 1; }
unshare=
for ns in user ipc pid net uts cgroup-try; do
	has "$ns" || unshare="$unshare --unshare-$ns"
done
n=$#
while [ "$n" -gt 0 ]; do
	a=$1
	shift
	n=$((n - 1))
	case $a in
	--unshare-all) set -- "$@" $unshare ;;
	--unshare-user) ;; # in $unshare already
	--disable-userns) has userns || set -- "$@" "$a" ;;
	--clearenv) has env || set -- "$@" "$a" ;;
	# --hostname and --seccomp alike on purpose: each takes a value, dropped with it.
	--hostname)
		if has uts; then
			shift
			n=$((n - 1))
		else
			set -- "$@" "$a"
		fi ;;
	--new-session) has session || set -- "$@" "$a" ;;
	--as-pid-1) has pid || set -- "$@" "$a" ;; # bwrap's init only in a PID namespace
	--seccomp)
		if has seccomp; then
			shift
			n=$((n - 1))
		else
			set -- "$@" "$a"
		fi ;;
	*) set -- "$@" "$a" ;;
	esac
done
has proc && set -- --ro-bind /proc /proc "$@"
has tty && set -- --dev-bind /dev/tty /dev/tty "$@"
has home && set -- --bind "$WEAK_HOME" "$WEAK_HOME" "$@"
exec "${REAL_BWRAP:-$(command -v bwrap)}" "$@"
