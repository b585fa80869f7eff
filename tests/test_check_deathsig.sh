#!/bin/sh
# cglab --check killed by SIGKILL in the middle of a batch leaves nothing of
# it running: its file jobs (-j 2), the sandboxes (bwrap) and the students'
# programs, which sleep without end (tests/check/line_sleep.c) so that no
# CPU limit ends them, are all gone within a generous poll, and none of them
# starts another process (a file job going on to its next case) before it
# goes: the death signals of jobs.c and sandbox.c, bwrap's --die-with-parent.  The
# same under --unsafe.  While it checks, another process of cglab's own uid
# cannot open its memory (/proc/PID/mem: cglab is undumpable).  Run as root,
# cglab runs as uid 65534 (nobody), since root may open any process's
# memory.  Prints "N passed, N failed".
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

# killed WHAT ARGS...: cglab --check line ARGS on the two sleepers, killed
# once both programs sleep (or, -j 1, the first); then nothing of it runs.
killed() {
	what=$1
	shift
	env TMPDIR="$stage/tmp" CGLAB_GRAPHICS_CFLAGS="-I$stage/include" $as \
		"$stage/bin/cglab" --check line "$stage/a.c" "$stage/b.c" --seed 0 "$@" \
		>"$tmp/out" 2>&1 &
	cg=$!
	want=2
	case " $* " in *" -j 1 "*) want=1 ;; esac
	n=0
	while [ "$n" -lt 600 ]; do # the compiles may be slow on a loaded machine
		tree "$cg" >"$tmp/tree"
		sleeping=$(for p in $(cat "$tmp/tree"); do ps -o comm= -p "$p"; done | grep -cx program)
		[ "$sleeping" -ge "$want" ] && break
		sleep 0.2
		n=$((n + 1))
	done
	if [ "$sleeping" -lt "$want" ]; then
		bad "$what: the students' programs never ran: $(cat "$tmp/out")"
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
	kill -KILL "$cg"
	wait "$cg" 2>/dev/null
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
	rm -rf "$stage"/tmp/cglab-check-* # the killed cglab's scratch directory
}

undumpable=yes
killed "sandbox, -j 2" -j 2
undumpable=
killed "sandbox, -j 1" -j 1
killed "--unsafe, -j 2" -j 2 --unsafe
summary
