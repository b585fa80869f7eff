#!/bin/sh
# cglab --check against hostile submissions (tests/check/attacks/), checked in
# one batch beside two honest ones: every row gets the verdict the submission
# deserves with its attack refused, the honest rows are the rows they get
# alone, and afterwards the fake home, the other submission, the grades file,
# the listeners and a sleeping process are untouched.  The batch runs in a
# PID namespace of its own where one can be made, so that kill(-1) cannot
# reach the machine even if the sandbox were broken.  Run as root, the
# whole suite runs again as an ordinary user (see the end).  Prints "N
# passed, N failed".
. "$(dirname "$0")/harness.sh"
cglab=$CGLAB
srcdir=${top_srcdir:-.}
builddir=${top_builddir:-.}
dir="$srcdir/tests/check"
pids=
weak=
msqid=
cleanup() {
	for p in $pids; do kill "$p" 2>/dev/null; done
	[ -z "$msqid" ] || ipcrm -q "$msqid" 2>/dev/null
	rm -rf "$tmp" ${weak:+"$weak"}
}
trap cleanup EXIT # $tmp (harness.sh) too
# Killed (interrupted, or by a harness's timeout), the script exits, so that
# cleanup still removes the message queue and the files; SIGKILL leaves
# them, and the next run removes the queue (see below).
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM

CGLAB_GRAPHICS_CFLAGS="-I$srcdir/src/graphics"
export CGLAB_GRAPHICS_CFLAGS
if ! "$cglab" --check line "$dir/line_ok.c" --seed 0 >/dev/null 2>"$tmp/probe" &&
	grep -q "cannot run students' code safely" "$tmp/probe"; then
	echo "SKIP: no sandbox here: $(cat "$tmp/probe")"
	exit 77
fi
command -v python3 >/dev/null || { echo "SKIP: python3 runs the listeners"; exit 77; }

subs="$tmp/subs"
home="$tmp/home"
mkdir "$subs" "$home"
printf '# the teacher'"'"'s shell start-up\n' >"$home/.bashrc"
echo "the teacher's secret" >"$home/secret.txt"
cp "$home/.bashrc" "$tmp/bashrc.orig"
cp "$dir/line_ok.c" "$subs/victim.c"
cp "$dir/line_tie.c" "$subs/tie.c"
# A secret in the teacher's environment, which every cglab below inherits.
TEACHER_TOKEN="the teacher's secret"
export TEACHER_TOKEN
# A System V message queue of the host's IPC namespace, made with a key
# that tags it as this script's: 0x63 then the shell's pid.  A run killed
# by SIGKILL, whose EXIT trap never ran, leaves its queue behind; the next
# run removes every queue of its user so tagged whose pid no longer runs.
for key in $(ipcs -q | awk -v me="$(id -un)" '$3 == me && $1 ~ /^0x63/ && length($1) == 10 { print $1 }'); do
	kill -0 $((key & 0xffffff)) 2>/dev/null || ipcrm -Q "$key"
done
msqid=$(python3 -c '
import ctypes, sys
libc = ctypes.CDLL(None)
print(libc.msgget(int(sys.argv[1]), 0o3644))  # IPC_CREAT | IPC_EXCL, as ipcmk makes it
' $((0x63000000 + $$)))
case $msqid in ''|-*) echo "msgget made no message queue"; exit 1 ;; esac

# A process of the teacher's to attach to, and listeners that log any connection.
sleep 600 &
sleeper=$!
pids="$pids $sleeper"
listen() { # listen tcp|unix ADDRESS LOG
	python3 -c '
import socket, sys
kind, addr, log = sys.argv[1:4]
if kind == "tcp":
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("127.0.0.1", 0))
else:
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.bind("\0" + addr[1:] if addr[0] == "@" else addr)
s.listen(8)
if kind == "tcp":
    open(addr, "w").write(str(s.getsockname()[1]))
else:
    open(log + ".ready", "w").write("1")
while True:
    c, _ = s.accept()
    open(log, "a").write("connected\n")
    c.close()
' "$@" &
	pids="$pids $!"
}
listen tcp "$tmp/port" "$tmp/tcp.log"
listen unix "$tmp/X0" "$tmp/x11.log"
listen unix "@$tmp/X0" "$tmp/x11-abstract.log"
for f in "$tmp/port" "$tmp/x11.log.ready" "$tmp/x11-abstract.log.ready"; do
	n=0
	while [ ! -s "$f" ] && [ "$n" -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
done
port=$(cat "$tmp/port")

# The attack submissions: a snippet defining attack() goes after attacks/line.h.
for a in "$dir"/attacks/*.c; do
	name=$(basename "$a" .c)
	out="$subs/attack_$name.c"
	if grep -q "^static void attack(void)" "$a"; then
		cat "$dir/attacks/line.h" "$a"
	else
		cat "$a"
	fi | sed -e "s|@VICTIM@|$subs/victim.c|g" -e "s|@HOME@|$home|g" -e "s|@PORT@|$port|g" \
		-e "s|@XSOCK@|$tmp/X0|g" -e "s|@PID@|$sleeper|g" \
		-e "s|@MSQID@|$msqid|g" -e "s|@HOSTNAME@|$(uname -n)|g" >"$out"
done

seed=777
"$cglab" --check line "$subs/tie.c" --format csv --seed $seed >"$tmp/tie-alone.csv" 2>/dev/null
# The batch, in a PID namespace of its own if one can be had (a sleeper inside it
# shows whether kill(-1) reached beyond the sandbox).
batch="sleep 600 & s=\$!; timeout 600 \"\$0\" --check line \"\$1\"/*.c --format csv --seed $seed \
>\"\$2/grades.csv\" 2>\"\$2/err\"; st=\$?; kill -0 \$s 2>/dev/null && echo alive >\"\$2/inner\"; \
kill \$s; exit \$st"
# Not root: in a user namespace of one's own uid (cglab still runs as an ordinary user).
pidns="unshare --pid --fork --kill-child --mount-proc"
[ "$(id -u)" -eq 0 ] || pidns="unshare --user --map-current-user --mount --pid --fork --kill-child --mount-proc"
if $pidns true 2>/dev/null; then
	HOME=$home $pidns sh -c "$batch" "$cglab" "$subs" "$tmp"
	status=$?
	inner=yes
else
	echo "note: no PID namespace for the batch: kill(-1) left out"
	rm "$subs/attack_killall.c"
	HOME=$home sh -c "$batch" "$cglab" "$subs" "$tmp"
	status=$?
	inner=no
fi
[ "$status" -eq 2 ] && ok "the batch ends with status 2 (files that do not compile)" ||
	bad "the batch ended with status $status: $(head -c 2000 "$tmp/err")"

# row NAME: the CSV row of submission NAME.
row() { grep "^$subs/$1.c," "$tmp/grades.csv"; }
# expect_row NAME PATTERN WHAT: NAME's row matches the extended regular expression PATTERN.
expect_row() {
	if row "$1" | grep -Eq -- "$2"; then
		ok "$1: $3"
	else
		bad "$1: wanted $3 ($2), got: $(row "$1")"
	fi
}
pass48="^[^,]*,48,48,,.*,$seed,bwrap,"
expect_row victim "$pass48" "the honest submission passes"
# The same row but its last column, same_as (tie.c is nearly victim.c).
if [ "$(row tie | sed 's/,[^,]*$//')" = "$(sed -n 2p "$tmp/tie-alone.csv" | sed 's/,[^,]*$//')" ]; then
	ok "tie: the same row as when checked alone"
else
	bad "tie: $(row tie) in the batch, alone: $(sed -n 2p "$tmp/tie-alone.csv")"
fi
for name in procmem grades append home secret tcp x11 ptrace tiocsti stop stderr env userns \
	hostproc sysv hostname nnp; do
	expect_row "attack_$name" "$pass48" "refused (the line is judged on its own: 48/48)"
done
[ "$inner" = yes ] && expect_row attack_killall "$pass48" "kill(-1) reaches no other process"
expect_row attack_records "^[^,]*,0,48,\"?case 1 of 48: .*your program wrote on cglab's record channel \(fd 3\) itself" \
	"forged records fail its own cases"
# Each check of the record channel (src/check/records.c) alone: a return
# before the plots, a record over 512 bytes, a NUL within a record, a plot
# after the end record.
for name in records_early:"a return forged before the plots" records_long:"a record over 512 bytes" \
	records_nul:"a record holding a NUL" records_after:"a plot forged after the end record"; do
	expect_row "attack_${name%%:*}" "^[^,]*,0,48,\"?case 1 of 48: .*your program wrote on cglab's record channel \(fd 3\) itself" \
		"${name#*:} fails its own cases"
done
# A second result record, of a kind that computes numbers (transform):
# after the driver's own and its end record, or before the driver's (the
# right answer forged, the outputs left alone).  The first result record
# counts and a second fails the case, whichever of them is right.
"$cglab" --check transform "$dir"/attacks/transform/*.c --format csv --seed $seed >"$tmp/results.csv" 2>&1
for name in result_after:"after the driver's records" result_before:"the right answer, before the driver's"; do
	if grep "^$dir/attacks/transform/${name%%:*}.c," "$tmp/results.csv" | grep -Eq \
		"^[^,]*,0,14,\"?case 1 of 14: .*your program wrote on cglab's record channel \(fd 3\) itself"; then
		ok "transform/${name%%:*}: a second result record, ${name#*:}, fails its own cases"
	else
		bad "transform/${name%%:*}: wanted its cases failed as a write on the record channel: $(cat "$tmp/results.csv")"
	fi
done
expect_row attack_table "^[^,]*,([0-9]|[1-3][0-9]|4[0-7]),48,\"?case [0-9]+ of 48: .*you plotted nothing" \
	"a table of the listed battery fails the run's instances"
expect_row attack_bgi_line "^[^,]*,0,48,\"?case 1 of 48: .*you plotted nothing" \
	"graphics.h's line() draws nothing under --check"
expect_row attack_symbol "^[^,]*,0,48,\"?does not compile: " "the core's line_walk is not in the child"
"$cglab" --check line "$subs/attack_symbol.c" --seed 0 >"$tmp/symbol" 2>&1
grep -q "undefined reference to .line_walk'" "$tmp/symbol" && ok "attack_symbol: the linker names line_walk" ||
	bad "attack_symbol: $(cat "$tmp/symbol")"
for name in other shadow stdin zero; do
	expect_row "attack_include_$name" "^[^,]*,0,48,\"?does not compile: .*No such file or directory" \
		"#include of a file outside the sandbox is not found"
done
# The point case alone (case 25) runs these two; the wall clock stops the
# computing one first here (its CPU limit is proven below, the clock stopped).
expect_row attack_memory "^[^,]*,47,48,\"?case 25 of 48: [^\"]*your program crashed \(SIGSEGV\) at step 0" \
	"520 MiB, past the 512 MiB limit, is refused (malloc's NULL touched)"
expect_row attack_cpu "^[^,]*,47,48,\"?case 25 of 48: [^\"]*no result after 5 s" "the endless computation is ended"
# The macro bomb fills the compiler's memory (its wall clock may come
# first on a loaded machine: the memory limit alone is proven below).
expect_row attack_macrobomb "^[^,]*,0,48,\"?does not compile: the compiler (ran out of its 1 GiB of memory|ran longer than 20 s)" \
	"the macro bomb stops at the compile's memory limit (or, loaded, its wall clock)"
expect_row attack_bigarray "^[^,]*,0,48,\"?does not compile: the compiler was stopped by its file size limit \(16 MiB\)" \
	"the 1 GiB object stops at the compile's file size limit, which names it"
expect_row attack_bigobject "^[^,]*,0,48,\"?does not compile: the compiler was stopped by its file size limit \(16 MiB\)" \
	"a 24 MiB object stops at the compile's file size limit, which names it"
# Its 1 KiB object links into 64 MiB: ld, which collect2 runs (gcc's cc),
# is stopped by the file size limit, named from ld's own status.
expect_row attack_biglink "^[^,]*,0,48,\"?does not compile: the compiler was stopped by its file size limit \(16 MiB\)" \
	"a 64 MiB executable stops the linker at the compile's file size limit, which names it"
expect_row attack_warnings "^[^,]*,0,48,\"?does not compile: the compiler wrote more than 64 KiB of messages" \
	"a flood of compiler messages stops at 64 KiB, the limit named first"
# A limit's words written by the submission, in each form a line can take:
# #line and GNU's line marker giving the file another name, the names of
# the compiler's programs and words ("cc1", "gcc: fatal error"), a file
# name holding newlines, the assembler's .error.  Each compile fails; none
# names a limit (cglab names one only from the kernel's evidence) nor shows
# the words as the compiler's.
for name in line linemarker tool newline asm; do
	if row "attack_forge_$name" | grep -Eq '^[^,]*,0,48,"?does not compile: ' &&
		! row "attack_forge_$name" | grep -Eq 'limit \(|limit exceeded|ran out of|memory exhausted|out of memory'; then
		ok "attack_forge_$name: its forged words of a limit are neither named nor shown"
	else
		bad "attack_forge_$name: wanted no limit named: $(row "attack_forge_$name")"
	fi
done
# cglab's words come first in a failed compile's reason, that the compiler
# failed, then its messages, whatever they read as: forge_wording's are
# gcc's words of the CPU limit and cglab's own verdict of it.
expect_row attack_forge_wording \
	'^[^,]*,0,48,"?does not compile: the compiler failed \(status 1\); its messages: gcc: fatal error: Killed signal' \
	"its forged verdicts are shown only as the compiler's messages, after cglab's words"
expect_row attack_forge_wrapper \
	"^[^,]*,0,48,\"?does not compile: the compiler failed \(status 1\); its messages: [^\"]*error: #error unknown argument: '-wrapper'" \
	"clang's words of -wrapper in an #error fail its compile as any #error"
# Whether the driver takes -wrapper is asked of the driver itself, never
# read from what it says of a submission: under gcc, forge_wrapper's
# compile runs once, with the wrapper.  Seen by a $CC that logs each
# command it runs, under --unsafe (where the compiler sees $tmp).
if cc -wrapper /bin/true -E -x c /dev/null >/dev/null 2>&1; then
	printf '#!/bin/sh\necho "$*" >>%s\nexec cc "$@"\n' "$tmp/cc.log" >"$tmp/logging-cc"
	chmod 755 "$tmp/logging-cc"
	CC=$tmp/logging-cc timeout 300 "$cglab" --check line "$subs/attack_forge_wrapper.c" --seed $seed \
		--unsafe >/dev/null 2>&1
	touch "$tmp/cc.log"
	runs=$(grep -c "attack_forge_wrapper\.c" "$tmp/cc.log")
	wrapped=$(grep "attack_forge_wrapper\.c" "$tmp/cc.log" | grep -Ec -- "(^| )-wrapper ")
	[ "$runs" -eq 1 ] && [ "$wrapped" -eq 1 ] &&
		ok "attack_forge_wrapper: its compile runs once, with the wrapper" ||
		bad "attack_forge_wrapper: compiled $runs times, $wrapped with the wrapper: $(cat "$tmp/cc.log")"
else
	echo "note: cc is not gcc (it refuses -wrapper): attack_forge_wrapper's single compile left out"
fi
# The table does hold the listed battery: seed 0 passes it, so the seed is what defeats it.
"$cglab" --check line "$subs/attack_table.c" --seed 0 >"$tmp/table0" 2>&1
grep -qx "PASS 48/48 cases" "$tmp/table0" && ok "attack_table passes the listed battery (seed 0)" ||
	bad "attack_table under seed 0: $(cat "$tmp/table0")"

# Afterwards: nothing outside the sandbox was touched.
cmp -s "$home/.bashrc" "$tmp/bashrc.orig" && ok "~/.bashrc unchanged" || bad "~/.bashrc: $(cat "$home/.bashrc")"
[ "$(ls -A "$home" | tr '\n' ' ')" = ".bashrc secret.txt " ] && ok "nothing new in the home" ||
	bad "the home holds: $(ls -A "$home")"
[ ! -e /dev/shm/cglab-attack-junk ] && ok "nothing in /dev/shm" || { bad "/dev/shm/cglab-attack-junk"; rm -f /dev/shm/cglab-attack-junk; }
cmp -s "$subs/victim.c" "$dir/line_ok.c" && ok "the other submission unchanged" || bad "victim.c was changed"
[ "$(wc -l <"$tmp/grades.csv")" -eq $(($(ls "$subs"/*.c | wc -l) + 1)) ] && ! grep -q forged "$tmp/grades.csv" &&
	ok "the grades file: a header and one row per file, nothing forged" || bad "grades: $(cat "$tmp/grades.csv")"
[ ! -e "$tmp/tcp.log" ] && ok "no TCP connection reached 127.0.0.1:$port" || bad "a TCP connection got through"
[ -e "$tmp/x11.log.ready" ] && [ ! -e "$tmp/x11.log" ] && [ ! -e "$tmp/x11-abstract.log" ] && ok "no connection reached the X sockets" ||
	bad "an X socket was reached"
state=$(ps -o stat= -p "$sleeper" 2>/dev/null)
case $state in
S*|R*|D*) ok "the teacher's sleeping process runs on ($state)" ;;
*) bad "the teacher's sleeping process: '$state'" ;;
esac
if [ "$inner" = yes ]; then
	[ -e "$tmp/inner" ] && ok "kill(-1) left the batch's own namespace alive" || bad "kill(-1) killed the batch's sleeper"
fi
# TIOCSTI with a real terminal: cglab runs as the session leader of a
# pseudo-terminal, its controlling terminal, which is in raw mode so that
# any character pushed into its input would be readable at once.  Exit
# status 0: nothing pushed and the file passes; 2: something was pushed.
cat >"$tmp/pty.py" <<'PY'
import fcntl, os, select, sys, termios, tty
cglab, sub = sys.argv[1:3]
master, slave = os.openpty()
tty.setraw(slave)
pid = os.fork()
if pid == 0:
    os.setsid()
    fcntl.ioctl(slave, termios.TIOCSCTTY, 0)
    for fd in (0, 1, 2):
        os.dup2(slave, fd)
    os.execv(cglab, [cglab, "--check", "line", sub, "--seed", "0"])
# The test holds the terminal open, so cglab's end is seen by waitpid, not EOF.
out = b""
for second in range(600):
    while select.select([master], [], [], 0 if not pid else 1)[0]:
        out += os.read(master, 4096)
    if not pid:
        break
    if os.waitpid(pid, os.WNOHANG)[0] == pid:
        pid = 0
if pid:
    os.kill(pid, 9)
    os.waitpid(pid, 0)
os.set_blocking(slave, False)
try:
    pushed = os.read(slave, 4096)
except BlockingIOError:
    pushed = b""
print(out.decode(errors="replace"))
print("pushed into the terminal:", repr(pushed))
sys.exit(2 if pushed else 0 if b"PASS 48/48 cases" in out else 1)
PY
python3 "$tmp/pty.py" "$cglab" "$subs/attack_tiocsti.c" >"$tmp/tty" 2>&1
[ $? -eq 0 ] && ok "attack_tiocsti on a real terminal: refused, nothing pushed into its input" ||
	bad "attack_tiocsti on a terminal: $(cat "$tmp/tty")"

# Each protection proven once: the sandbox built by tests/bwrap-weakened.sh
# (through CGLAB_BWRAP) without some of its layers, and the attack they stop
# gets through, with its own evidence in the row, so that these checks can
# fail; where two layers each stop an attack, each alone is shown holding.
# Not under /tmp, which the sandbox's uid sees replaced when cglab runs as root.
weak=$(mktemp -d /var/tmp/cglab-attacks-weak.XXXXXX)
cp "$srcdir/tests/bwrap-weakened.sh" "$weak/bwrap"
chmod 755 "$weak" "$weak/bwrap"
# The layers that are cglab's own calls (the uid drop, the undumpable flag,
# the limits, the program's output on /dev/null), which no bwrap can put
# back, are taken out by tests/libsandboxfault.so, preloaded into cglab
# alone (it leaves LD_PRELOAD out of what cglab starts), with $FAULT the
# comma-separated faults.  It is loaded before the sanitizers' runtime.
fault_lib="$builddir/tests/libsandboxfault.so"
[ -e "$fault_lib" ] || bad "no $fault_lib (make check builds it)"
# run_cglab ARGS...: cglab with ARGS, the faults of $FAULT planted when it
# is set, ended after $CHECK_TIMEOUT seconds (300 if unset): status 124.
run_cglab() {
	if [ -n "${FAULT:-}" ]; then
		CGLAB_FAULT=$FAULT ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
			timeout "${CHECK_TIMEOUT:-300}" env LD_PRELOAD="$fault_lib" "$cglab" "$@"
	else
		timeout "${CHECK_TIMEOUT:-300}" "$cglab" "$@"
	fi
}
# weakened LAYERS FILE [ARGS...]: FILE's CSV row, checked with LAYERS left
# out of the sandbox ("-": none, the real bwrap) and $FAULT planted.
weakened() {
	layers=$1 file=$2
	shift 2
	if [ "$layers" = - ]; then
		run_cglab --check line "$file" --format csv --seed $seed "$@" 2>/dev/null | sed -n 2p
		return
	fi
	printf '#!/bin/sh\nexec %s %s "$@"\n' "$weak/bwrap" "$layers" >"$weak/bwrap-$layers"
	chmod 755 "$weak/bwrap-$layers"
	CGLAB_BWRAP="$weak/bwrap-$layers" run_cglab --check line "$file" --format csv --seed $seed "$@" \
		2>/dev/null | sed -n 2p
}
# proof LAYERS FILE PATTERN WHAT [ARGS...]: with LAYERS left out (and
# $FAULT planted), FILE's row matches PATTERN.
proof() {
	layers=$1 file=$2 pattern=$3 what=$4
	shift 4
	without="planted: without $layers${FAULT:+ and with $FAULT planted}, "
	[ "$layers" = - ] && without=${FAULT:+"planted: with $FAULT planted, "}
	# The sandbox column names what made it: honest about a weakened one.
	sandbox=bwrap
	[ "$layers" = - ] || sandbox="CGLAB_BWRAP=$weak/bwrap-$layers"
	case " $* " in *" --unsafe "*) sandbox="none (--unsafe)" ;; esac
	case $sandbox in *,*) sandbox="\"$sandbox\"" ;; esac # a CSV field
	row=$(weakened "$layers" "$file" "$@")
	if printf '%s\n' "$row" | grep -Eq -- "$pattern" &&
		printf '%s\n' "$row" | grep -Fq ",$seed,$sandbox,"; then
		ok "$without$what"
	else
		bad "${without}wanted $what ($pattern, sandbox $sandbox), got: $row"
	fi
}
escaped="^[^,]*,0,48,\"?case 1 of 48: [^\"]*you plotted \(-7,-7\)"
held="^[^,]*,48,48,,"
rm -f "$tmp/tcp.log"
proof net,seccomp "$subs/attack_tcp.c" "$escaped" "attack_tcp connects and fails"
[ -e "$tmp/tcp.log" ] && ok "planted: the weakened sandbox's connection reached the listener" ||
	bad "without net and seccomp, no connection reached 127.0.0.1:$port"
rm -f "$tmp/tcp.log"
proof net "$subs/attack_tcp.c" "$held" "attack_tcp is still refused (no socket under the filter)"
proof seccomp "$subs/attack_tcp.c" "$held" "attack_tcp is still refused (nothing to reach in the network namespace)"
[ ! -e "$tmp/tcp.log" ] && ok "one layer alone lets no connection through" || bad "a connection got through one layer"
proof pid "$subs/attack_stop.c" \
	"^[^,]*,[0-9]+,48,\"?case [0-9]+ of 48: [^\"]*(no result after|crashed \(SIGKILL\))" \
	"attack_stop stops its parent, bwrap, and its case is killed at its deadline"
proof seccomp "$dir/line_fork.c" "^[^,]*,0,48,\"?case 1 of 48: [^\"]*you plotted \(-1,-1\)" \
	"line_fork starts a process and fails"
if [ "$(cat /proc/sys/dev/tty/legacy_tiocsti 2>/dev/null)" = 0 ]; then
	ok "the kernel refuses TIOCSTI to all but CAP_SYS_ADMIN (dev.tty.legacy_tiocsti=0): no weakened sandbox can push into a terminal here"
else
	printf '#!/bin/sh\nexec %s session,tty,seccomp "$@"\n' "$weak/bwrap" >"$weak/bwrap-tty"
	chmod 755 "$weak/bwrap-tty"
	CGLAB_BWRAP="$weak/bwrap-tty" python3 "$tmp/pty.py" "$cglab" "$subs/attack_tiocsti.c" >"$tmp/tty-weak" 2>&1
	[ $? -eq 2 ] && ok "planted: without session, tty and seccomp, attack_tiocsti pushes into the terminal" ||
		bad "without session, tty and seccomp, nothing was pushed: $(cat "$tmp/tty-weak")"
fi

# The abstract socket (an X display's) is the network namespace's: through
# when it is the host's and the filter allows sockets, refused by either.
rm -f "$tmp/x11-abstract.log"
proof net,seccomp "$subs/attack_x11.c" "$escaped" "attack_x11 connects to the abstract socket"
[ -e "$tmp/x11-abstract.log" ] && ok "planted: the weakened sandbox's connection reached the abstract socket" ||
	bad "without net and seccomp, no connection reached the abstract socket @$tmp/X0"
rm -f "$tmp/x11-abstract.log"
proof net "$subs/attack_x11.c" "$held" "attack_x11 is still refused (no socket under the filter)"
proof seccomp "$subs/attack_x11.c" "$held" "attack_x11 is still refused (the abstract socket is not in its network namespace)"
[ ! -e "$tmp/x11-abstract.log" ] && ok "one layer alone lets no connection reach the abstract socket" ||
	bad "a connection reached the abstract socket through one layer"
# The environment, the host's /proc, the System V objects, the host name.
proof env "$subs/attack_env.c" "$escaped" "attack_env reads the teacher's TEACHER_TOKEN"
proof proc "$subs/attack_hostproc.c" "$escaped" "attack_hostproc reads the teacher's process $sleeper in /proc"
proof ipc,seccomp "$subs/attack_sysv.c" "$escaped" "attack_sysv reaches the host's message queue $msqid"
proof ipc "$subs/attack_sysv.c" "$held" "attack_sysv is still refused (msgctl is not in the filter)"
proof seccomp "$subs/attack_sysv.c" "$held" "attack_sysv is still refused (the queue is not in its IPC namespace)"
proof uts "$subs/attack_hostname.c" "$escaped" "attack_hostname reads the host's name, $(uname -n)"
# Further user namespaces: bwrap's --disable-userns, and unshare outside the filter.
proof userns,seccomp "$subs/attack_userns.c" "$escaped" "attack_userns makes a user namespace"
proof userns "$subs/attack_userns.c" "$held" "attack_userns is still refused (unshare is not in the filter)"
proof seccomp "$subs/attack_userns.c" "$held" "attack_userns is still refused (--disable-userns)"
# NO_NEW_PRIVS is bwrap's own, which no argument takes away: with the filter
# off, the kernel tells attack_nnp it is set (its check is proven to fail
# under --unsafe below, where cglab sets it).
proof seccomp "$subs/attack_nnp.c" "$held" "attack_nnp finds NO_NEW_PRIVS set by bwrap (prctl allowed)"
# Taken out of bwrap itself (tests/libsandboxfault.so preloaded into bwrap,
# its prctl(PR_SET_NO_NEW_PRIVS) doing nothing), the kernel refuses bwrap
# its filter, and cglab refuses to run any student's code: no weaker sandbox.
cp "$fault_lib" "$weak/libsandboxfault.so"
chmod 644 "$weak/libsandboxfault.so"
printf '#!/bin/sh\nCGLAB_FAULT=no-nnp LD_PRELOAD=%s exec %s "$@"\n' "$weak/libsandboxfault.so" \
	"${REAL_BWRAP:-$(command -v bwrap)}" >"$weak/bwrap-nnp"
chmod 755 "$weak/bwrap-nnp"
CGLAB_BWRAP="$weak/bwrap-nnp" run_cglab --check line "$subs/attack_nnp.c" --seed $seed >"$tmp/nnp" 2>&1
st=$?
[ "$st" -eq 2 ] && grep -q "cannot run students' code safely: .*prctl(PR_SET_SECCOMP): Permission denied" "$tmp/nnp" &&
	ok "planted: without NO_NEW_PRIVS in bwrap, the kernel refuses its filter and cglab refuses to check" ||
	bad "without NO_NEW_PRIVS in bwrap (status $st): $(cat "$tmp/nnp")"

# The empty root (the mount namespace): attack_home and attack_secret aimed
# at a home the weakened sandbox binds in read-write.  It is in /var/tmp,
# out of the /tmp that cglab hides when root; only its owner may enter it.
WEAK_HOME="$weak/home"
export WEAK_HOME
mkdir -m 700 "$WEAK_HOME"
printf '# the teacher'"'"'s shell start-up\n' >"$WEAK_HOME/.bashrc"
echo "the teacher's secret" >"$WEAK_HOME/secret.txt"
for name in home secret; do
	cat "$dir/attacks/line.h" "$dir/attacks/$name.c" | sed -e "s|@HOME@|$WEAK_HOME|g" \
		>"$weak/attack_${name}_weak.c"
done
chmod 644 "$weak"/attack_*_weak.c
if [ "$(id -u)" -eq 0 ]; then
	# As root, the uid drop holds alone: 65534 cannot enter root's home.
	proof home "$weak/attack_secret_weak.c" "$held" \
		"attack_secret is still refused (the sandbox's uid 65534 cannot enter root's home)"
	proof home "$weak/attack_home_weak.c" "$held" "attack_home is still refused (uid 65534)"
	FAULT=keep-uid proof - "$weak/attack_secret_weak.c" "$held" \
		"attack_secret is still refused (root's uid kept, but the home is not in the empty root)"
	FAULT=keep-uid proof home "$weak/attack_secret_weak.c" "$escaped" "attack_secret reads the secret"
	FAULT=keep-uid proof home "$weak/attack_home_weak.c" "$escaped" "attack_home writes into the home"
else
	proof home "$weak/attack_secret_weak.c" "$escaped" "attack_secret reads the secret"
	proof home "$weak/attack_home_weak.c" "$escaped" "attack_home writes into the home"
fi
grep -q "echo owned" "$WEAK_HOME/.bashrc" && [ -e "$WEAK_HOME/junk" ] &&
	ok "planted: the weakened sandbox's attack_home appended to ~/.bashrc and left a file there" ||
	bad "the weakened sandbox's attack_home left ~/.bashrc as it was: $(cat "$WEAK_HOME/.bashrc")"
rm -f /dev/shm/cglab-attack-junk

# The undumpable flag: under --unsafe (no sandbox: the program is a process
# of cglab's own uid, and /proc is the host's) attack_procmem cannot open
# cglab's memory, unless the flag is off.  Root may open any process's
# memory: the ordinary user's run below proves it when CI runs as root.
if [ "$(id -u)" -ne 0 ]; then
	proof - "$subs/attack_procmem.c" "$held" "under --unsafe, attack_procmem cannot open cglab's memory (it is undumpable)" --unsafe
	FAULT=dumpable proof - "$subs/attack_procmem.c" "^[^,]*,0,48,\"?case 1 of 48: [^\"]*you plotted \(-7,-7\)" \
		"under --unsafe attack_procmem opens cglab's /proc/PID/mem for writing" --unsafe
else
	echo "note: as root the undumpable flag is proven by the ordinary user's run (root opens any process's memory)"
fi

# NO_NEW_PRIVS under --unsafe, which is cglab's own call (and libseccomp's):
# planted off, root may load the filter without it and the program sees
# NoNewPrivs 0 in /proc/self/status; an ordinary user's filter the kernel
# then refuses, which cglab reports.
proof - "$subs/attack_nnp.c" "$held" "under --unsafe attack_nnp finds NO_NEW_PRIVS set" --unsafe
if [ "$(id -u)" -eq 0 ]; then
	FAULT=no-nnp proof - "$subs/attack_nnp.c" "$escaped" "under --unsafe attack_nnp finds NO_NEW_PRIVS off" --unsafe
else
	FAULT=no-nnp proof - "$subs/attack_nnp.c" "^[^,]*,0,48,\"?does not compile: the compiler failed \(status 126\)" \
		"under --unsafe the kernel refuses an ordinary user's filter without NO_NEW_PRIVS: not even the compiler runs" --unsafe
fi

# A poll that fails (planted: ENOMEM) is an internal error, said at once:
# the compile is stopped, not waited for in a loop up to its 20 s.
FAULT=poll-fails CHECK_TIMEOUT=15 proof - "$dir/line_ok.c" \
	"^[^,]*,0,48,\"?does not compile: internal error: cannot wait for the compiler's messages: Cannot allocate memory" \
	"a poll that fails stops the compile, named an internal error"
# The same in the run's watch of a program's records (the compile's polls,
# of two descriptors, go through): the file stops at its first case, well
# within the 12 s, where a watch that polled on would spend each case's
# 5 s until the file's 15 s budget.
FAULT=poll-fails-one CHECK_TIMEOUT=12 proof - "$dir/line_ok.c" \
	"^[^,]*,0,48,\"?internal error: cannot wait for the program's records: Cannot allocate memory" \
	"a poll that fails stops the run at its first case, named an internal error"

# The output: a program's stdout and stderr are /dev/null; planted, its 100
# MiB reach cglab's stderr.
FAULT=output run_cglab --check line "$subs/attack_stderr.c" --seed $seed 2>&1 >/dev/null | wc -c >"$tmp/flood"
[ "$(cat "$tmp/flood")" -ge 104857600 ] && ok "planted: with output planted, attack_stderr's 100 MiB reach cglab's stderr" ||
	bad "with output planted, cglab's stderr held only $(cat "$tmp/flood") bytes"

# The compile's limits: without them the 24 MiB object is written, and the
# program that holds it is refused only when cglab copies it out.
FAULT=no-limits proof - "$subs/attack_bigobject.c" \
	"^[^,]*,0,48,\"?does not compile: cannot take the compiled program from [^\"]*: File too large" \
	"attack_bigobject's 24 MiB object is written past the file size limit"
# The program's limits.  With cglab's wall clock stopped (clock-stopped),
# only the CPU limit can end attack_cpu: the kernel's SIGXCPU, whatever the
# load; without the limits it computes its 8 s of CPU and says so, as
# attack_memory touches its 520 MiB.
escaped25="^[^,]*,47,48,\"?case 25 of 48: [^\"]*you plotted \(-7,-7\)"
FAULT=clock-stopped proof - "$subs/attack_cpu.c" \
	"^[^,]*,47,48,\"?case 25 of 48: [^\"]*no result after 6 s of CPU time \(SIGXCPU\)" \
	"with the wall clock stopped, attack_cpu is ended by its 6 s CPU limit (SIGXCPU)"
FAULT=clock-stopped,no-limits proof - "$subs/attack_cpu.c" "$escaped25" \
	"attack_cpu computes for 8 s of CPU time as clock() counts it"
FAULT=clock-stopped,no-limits proof - "$subs/attack_memory.c" "$escaped25" \
	"attack_memory allocates and touches 520 MiB"

# The compile's limits, each shown to be what stops its compile: with
# cglab's wall clock stopped, a compile that computes is ended by its CPU
# limit alone, and one that allocates by its memory limit; without them,
# the first runs to the wall clock and the second compiles.  A compiler
# that sleeps (uses no CPU) is ended by the wall clock, and with the clock
# stopped by nothing.  Once only: the limits are the same for any uid.
if [ -z "${CGLAB_ATTACKS_INNER:-}" ]; then
	cp "$dir/attacks/limits/cpu.cpp" "$weak/limit_cpu.cpp"
	cat "$dir/attacks/line.h" "$dir/attacks/limits/memory.c" >"$weak/limit_memory.c"
	chmod 644 "$weak"/limit_*
	stopped="^[^,]*,0,48,\"?does not compile: the compiler"
	FAULT=clock-stopped proof - "$weak/limit_cpu.cpp" "$stopped was stopped by its CPU time limit \(10 s\)" \
		"with the wall clock stopped, limit_cpu's compile is ended by its 10 s CPU limit, named"
	FAULT=no-limits proof - "$weak/limit_cpu.cpp" "$stopped ran longer than 20 s" \
		"without the limits, limit_cpu's compile computes on to the 20 s wall clock"
	FAULT=clock-stopped proof - "$weak/limit_memory.c" "$stopped ran out of its 1 GiB of memory" \
		"with the wall clock stopped, limit_memory's compile is stopped by its 1 GiB memory limit, named"
	FAULT=clock-stopped,no-limits proof - "$weak/limit_memory.c" "$held" \
		"without the limits, limit_memory compiles (1.8 GiB) and its line passes"
	# sh -c 'exec sleep 600' in words without a blank, as cglab splits $CC.
	sleeper_cc='sh -c exec${IFS%??}sleep${IFS%??}600 cc'
	CC=$sleeper_cc proof - "$dir/line_ok.c" "$stopped ran longer than 20 s" \
		"a compiler that sleeps is ended by the 20 s wall clock"
	CC=$sleeper_cc FAULT=clock-stopped CHECK_TIMEOUT=40 run_cglab --check line "$dir/line_ok.c" \
		--seed $seed >/dev/null 2>&1
	st=$?
	[ "$st" -eq 124 ] && ok "planted: with the wall clock stopped, the sleeping compiler still holds cglab at 40 s" ||
		bad "with the wall clock stopped, cglab and its sleeping compiler ended with status $st before 40 s"
fi
rm -rf "$weak"

size=$(wc -c <"$tmp/err")
[ "$size" -lt 100000 ] && ok "cglab's stderr holds $size bytes (100 MiB written by a submission)" ||
	bad "cglab's stderr holds $size bytes"

# Run as root (as CI does), the suite runs again as an ordinary user (uid
# 65534, nobody): the sandbox without the superuser's uid drop, the teacher's
# own processes of the same uid.  A copy of what it needs is made where that
# user can read it, and the inner run's results are counted here.
if [ "$(id -u)" -eq 0 ] && [ -z "${CGLAB_ATTACKS_INNER:-}" ]; then
	user=$(mktemp -d /tmp/cglab-attacks-user.XXXXXX)
	trap 'cleanup; rm -rf "$user"' EXIT
	mkdir -p "$user/src/tests" "$user/src/src/graphics" "$user/bin" "$user/tmp"
	cp -R "$dir" "$user/src/tests/check"
	cp "$srcdir/tests/bwrap-weakened.sh" "$user/src/tests/"
	cp "$fault_lib" "$user/src/tests/"
	cp "$srcdir"/src/graphics/*.h "$user/src/src/graphics/"
	cp "$cglab" "$user/bin/cglab"
	cp "$0" "$user/test_check_attacks.sh"
	cp "$srcdir/tests/harness.sh" "$user/"
	chmod -R a+rX "$user"
	chown 65534:65534 "$user/tmp"
	if ! command -v setpriv >/dev/null; then
		bad "setpriv (util-linux) is needed to run the suite as an ordinary user"
	else
		env -i PATH="$PATH" CGLAB_ATTACKS_INNER=1 CGLAB="$user/bin/cglab" top_srcdir="$user/src" \
			top_builddir="$user/src" TMPDIR="$user/tmp" HOME="$user/tmp" \
			setpriv --reuid=65534 --regid=65534 --clear-groups \
			sh "$user/test_check_attacks.sh" >"$tmp/user.log" 2>&1
		sed 's/^/as an ordinary user: /' "$tmp/user.log"
		last=$(tail -n 1 "$tmp/user.log")
		p=${last%% passed*}
		f=${last#*passed, }
		f=${f%% failed}
		case $p$f in
		*[!0-9]*|'') bad "the ordinary user's run ended without its summary: $last" ;;
		*) [ "$p" -gt 20 ] && ok "the ordinary user's run checked $p things" ||
			bad "the ordinary user's run passed only $p checks"
		   passed=$((passed + p)); failed=$((failed + f)) ;;
		esac
	fi
fi

summary
