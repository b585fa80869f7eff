#!/bin/sh
# cglab --check killed in the middle of a batch leaves nothing of it
# running and no scratch directory: killed by SIGKILL, SIGTERM, SIGHUP, or
# SIGINT sent to its process group as a terminal's Ctrl+C is, while the
# students' programs sleep without end (tests/check/line_sleep.c: no CPU
# limit ends them) or while their compiles hang (CC is a tail -f, which
# only the compile's 20 s would end), its file jobs (-j 2), the sandboxes
# (bwrap) and the programs are all gone within a generous poll, none of
# them starts another process (a file job going on to its next case)
# before it goes, and the scratch directory is removed (janitor.c): the
# death signals of jobs.c and sandbox.c, bwrap's --die-with-parent.  The
# same under --unsafe.  While it checks, another process of cglab's own uid
# cannot open its memory (/proc/PID/mem: cglab is undumpable).  Run as
# root, cglab runs as uid 65534 (nobody), since root may open any
# process's memory.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
srcdir=${top_srcdir:-.}

# As root, what cglab needs is staged where uid 65534 can read it, outside
# the test's private TMPDIR (which only root can enter).
as=
stage=$tmp
if [ "$(id -u)" -eq 0 ]; then
	stage=$(mktemp -d /var/tmp/cglab-deathsig.XXXXXX) || exit 99
	trap 'rm -rf "$tmp" "$stage"' EXIT
	as="setpriv --reuid=65534 --regid=65534 --clear-groups"
fi
mkdir "$stage/include" "$stage/tmp" "$stage/bin"
cp "$srcdir"/src/graphics/*.h "$stage/include/"
cp "$srcdir/tests/check/line_sleep.c" "$stage/a.c"
cp "$srcdir/tests/check/line_sleep.c" "$stage/b.c"
cp "$CGLAB" "$stage/bin/cglab"
chmod -R a+rX "$stage"
[ -n "$as" ] && chown 65534:65534 "$stage/tmp"

# tree PID: PID and every process below it, one pid a line.
tree() {
	ps -e -o pid=,ppid= | awk -v root="$1" '
		{ parent[$1] = $2 }
		END {
			keep[root] = 1
			for (changed = 1; changed; ) {
				changed = 0
				for (p in parent)
					if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; changed = 1 }
			}
			for (p in keep) print p
		}'
}
# alive FILE: the processes of FILE's pids that still run (a zombie has ended).
alive() {
	for p in $(cat "$1"); do
		s=$(ps -o stat=,comm= -p "$p" 2>/dev/null) || continue
		case $s in Z*) ;; *) echo "$p $s" ;; esac
	done
}

# killed WHAT SIGNAL ARGS...: cglab --check line ARGS on the two sleepers,
# in a session of its own, sent SIGNAL (INT: to its process group) once
# both of them are at $point (or, -j 1, the first): "program", their
# programs sleep, or "tail", their compiles hang; then nothing of it runs.
killed() {
	what=$1 sig=$2
	shift 2
	cc=
	[ "$point" = tail ] && cc="tail -f /dev/null --"
	# A command run with & has SIGINT ignored, which a terminal's cglab has not.
	env --default-signal=INT TMPDIR="$stage/tmp" CGLAB_GRAPHICS_CFLAGS="-I$stage/include" \
		${cc:+"CC=$cc"} $as \
		setsid "$stage/bin/cglab" --check line "$stage/a.c" "$stage/b.c" --seed 0 "$@" \
		>"$tmp/out" 2>&1 &
	cg=$!
	want=2
	case " $* " in *" -j 1 "*) want=1 ;; esac
	n=0
	while [ "$n" -lt 600 ]; do # the compiles may be slow on a loaded machine
		tree "$cg" >"$tmp/tree"
		at=$(for p in $(cat "$tmp/tree"); do ps -o comm= -p "$p"; done | grep -cx "$point")
		[ "$at" -ge "$want" ] && break
		sleep 0.2
		n=$((n + 1))
	done
	if [ "$at" -lt "$want" ]; then
		bad "$what: the students' files never reached $point: $(cat "$tmp/out")"
		kill -KILL "$cg"
		wait "$cg" 2>/dev/null
		return
	fi
	if [ -n "$undumpable" ] && [ "$(cat /proc/sys/kernel/yama/ptrace_scope 2>/dev/null || echo 0)" != 0 ]; then
		echo "note: Yama's ptrace_scope refuses /proc/$cg/mem to a process not above cglab whether or not cglab is dumpable: that check is left out here"
	elif [ -n "$undumpable" ]; then
		$as sh -c "exec 3<\"/proc/$cg/mem\"" 2>/dev/null &&
			bad "$what: a process of cglab's uid opened its memory" ||
			ok "$what: a process of cglab's uid cannot open its memory (/proc/$cg/mem)"
	fi
	if [ "$sig" = INT ]; then
		kill -INT "-$cg"
	else
		kill "-$sig" "$cg"
	fi
	wait "$cg" 2>/dev/null
	status=$?
	case $sig in HUP) num=1 ;; INT) num=2 ;; KILL) num=9 ;; TERM) num=15 ;; esac
	[ "$status" -eq $((128 + num)) ] && ok "$what: cglab died of SIG$sig" ||
		bad "$what: cglab ended with status $status, not by SIG$sig: $(cat "$tmp/out")"
	# Until they are gone, any process started below them is new work (a
	# file job running its next case), whatever the time it took.
	sort "$tmp/tree" >"$tmp/old"
	: >"$tmp/new"
	n=0
	while [ "$n" -lt 300 ] && [ -n "$(alive "$tmp/tree")" ]; do
		for p in $(alive "$tmp/tree" | cut -d' ' -f1); do tree "$p"; done | sort -u |
			comm -13 "$tmp/old" - >>"$tmp/new"
		sleep 0.2
		n=$((n + 1))
	done
	left=$(alive "$tmp/tree")
	[ -z "$left" ] && ok "$what: cglab killed, none of its $(wc -l <"$tmp/tree") processes runs on" ||
		bad "$what: cglab killed, still running: $left"
	[ ! -s "$tmp/new" ] && ok "$what: nothing of it started a process after cglab was killed" ||
		bad "$what: after cglab was killed, its processes started $(sort -u "$tmp/new" | wc -l) more"
	for p in $left $(cat "$tmp/new"); do kill -KILL "$p" 2>/dev/null; done
	# Its processes gone, the janitor included, the scratch directory is too.
	scratch=$(ls -A "$stage/tmp")
	[ -z "$scratch" ] && ok "$what: no scratch directory left" ||
		bad "$what: left in \$TMPDIR: $scratch"
	rm -rf "$stage"/tmp/cglab-check-*
}

point=program
undumpable=yes
killed "SIGKILL, sandbox, -j 2" KILL -j 2
undumpable=
killed "SIGKILL, sandbox, -j 1" KILL -j 1
killed "SIGKILL, --unsafe, -j 2" KILL -j 2 --unsafe
killed "SIGKILL, --unsafe, -j 1" KILL -j 1 --unsafe
killed "SIGTERM, sandbox, -j 2" TERM -j 2
killed "SIGINT to its group, sandbox, -j 1" INT -j 1
killed "SIGHUP, --unsafe, -j 2" HUP -j 2 --unsafe
point=tail
killed "SIGTERM while compiling, -j 1" TERM -j 1
killed "SIGINT to its group while compiling, -j 2" INT -j 2
killed "SIGHUP while compiling, -j 2" HUP -j 2
killed "SIGKILL while compiling, --unsafe, -j 1" KILL -j 1 --unsafe
summary
