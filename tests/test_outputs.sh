#!/bin/sh
# Outputs as a careless or hostile script meets them: every growing output
# stops at its limit and says so, every writer killed part way leaves no
# temporary behind, and nothing waits forever on a FIFO.  Prints "N passed,
# N failed".
. "$(dirname "$0")/harness.sh"
case $CGLAB in /*) ;; *) CGLAB=$(pwd)/$CGLAB ;; esac

# Three lines of script make a line two billion pixels long and export its
# trace table (Ctrl+E): the CSV stops at --max-rows, its last row and stderr
# say so, and the picture is still written.
mkdir "$tmp/export"
printf 'click 1 -1000000000 300\nclick 1 1000000000 301\nkey ctrl+e\n' >"$tmp/long.txt"
(cd "$tmp/export" && "$CGLAB" --render lines --script "$tmp/long.txt" --max-rows 5 -o pic.png \
	2>"$tmp/err")
st=$?
csv=$tmp/export/cglab-lines-1.csv
if [ "$st" -eq 0 ] && [ -s "$tmp/export/pic.png" ] && [ "$(wc -l <"$csv")" -eq 7 ] &&
	[ "$(tail -n 1 "$csv")" = "cut at 5 of 2000000000 rows (--max-rows N changes the limit),,," ] &&
	grep -q "^cglab: cglab-lines-1.csv: the table was cut at 5 of 2000000000 rows" "$tmp/err"; then
	ok "Ctrl+E of a line 2*10^9 long writes --max-rows rows, then says it was cut"
else
	bad "Ctrl+E with --max-rows 5: status $st, $(cat "$csv" "$tmp/err" 2>&1)"
fi

# Each writer killed mid-write by SIGTERM, SIGINT or SIGHUP leaves no
# temporary behind and still ends by that signal.  A writer is killed once
# its temporary exists (the table it writes would take hours); a background
# job of sh ignores SIGINT, which env --default-signal gives back.
printf 'click 1 -1000000000 300\nclick 1 1000000000 301\nkey T\nkey ctrl+shift+s\n' >"$tmp/save.txt"
defaults=
env --default-signal=INT true 2>/dev/null && defaults=--default-signal=INT
# temporary DIR: waits (up to 300 s of a loaded machine) for a .cglab- file in DIR.
temporary() {
	n=0
	while [ -z "$(ls -A "$1" | grep '^\.cglab-')" ] && [ "$n" -lt 3000 ]; do
		sleep 0.1
		n=$((n + 1))
	done
	[ "$n" -lt 3000 ]
}
# killed WHAT SIGNAL STATUS [LEFT] -- COMMAND...: run in a fresh directory, killed
# mid-write; no file whose name matches the pattern LEFT (grep's; a temporary
# unless given) may be left.
killed() {
	what=$1 sig=$2 want=$3 pattern='^\.cglab-'
	shift 3
	if [ "$1" != -- ]; then
		pattern=$1
		shift
	fi
	shift
	rm -rf "$tmp/kill"
	mkdir "$tmp/kill"
	(cd "$tmp/kill" && exec env $defaults "$@" 2>/dev/null) &
	pid=$!
	if ! temporary "$tmp/kill"; then
		kill -KILL "$pid"
		wait "$pid"
		bad "$what: no temporary appeared"
		return
	fi
	kill -"$sig" "$pid"
	wait "$pid"
	st=$?
	left=$(ls -A "$tmp/kill" | grep "$pattern")
	if [ "$st" -ne "$want" ]; then
		bad "$what, SIG$sig: exit status $st, expected $want (killed by the signal)"
	elif [ -n "$left" ]; then
		bad "$what, SIG$sig: left $left"
	else
		ok "$what, killed by SIG$sig mid-write, leaves no file matching $pattern"
	fi
}
for sig in TERM INT HUP; do
	case $sig in TERM) want=143 ;; INT) want=130 ;; HUP) want=129 ;; esac
	if [ "$sig" = INT ] && [ -z "$defaults" ]; then
		ok "SIGINT not tested: env has no --default-signal"
		continue
	fi
	killed "--trace -o" "$sig" "$want" -- "$CGLAB" --trace bresenham 0 0 2147483647 0 \
		--max-rows 1000000000 -o table.txt
	killed "Ctrl+E in --render" "$sig" "$want" -- "$CGLAB" --render lines --script "$tmp/long.txt" \
		--max-rows 1000000000 -o pic.png
	# Ctrl+Shift+S saves the picture and, beside it, the table shown: killed while the
	# table is filled, it leaves neither the picture nor any part of the table.
	killed "Ctrl+Shift+S in --render" "$sig" "$want" . -- env XDG_PICTURES_DIR="$tmp/kill" \
		"$CGLAB" --render lines --script "$tmp/save.txt" --max-rows 1000000000 -o "$tmp/save.png"
done

# A script that is also an output is refused before anything is written,
# whatever name reaches it (a hard link too).
printf 'click 1 100 100\n' >"$tmp/same.txt"
ln "$tmp/same.txt" "$tmp/hard.txt"
for args in "--script $tmp/same.txt --record $tmp/same.txt" \
	"--render lines --script $tmp/same.txt -o $tmp/same.txt" \
	"--render lines --script $tmp/hard.txt -o $tmp/same.txt"; do
	# shellcheck disable=SC2086
	"$CGLAB" $args >"$tmp/out" 2>"$tmp/err"
	st=$?
	if [ "$st" -eq 2 ] && grep -q "are the same file" "$tmp/err" &&
		[ "$(cat "$tmp/same.txt")" = "click 1 100 100" ]; then
		ok "refused, the script untouched: cglab $(echo "$args" | sed "s|$tmp/||g")"
	else
		bad "cglab $args: status $st, $(cat "$tmp/err"), script now $(head -c 80 "$tmp/same.txt")"
	fi
done

# A script is read once, from any kind of file, and the picture's Script
# chunk holds what was read.  (A second open of a FIFO would wait for ever:
# timeout turns that into a failure.)
wait_for() { if command -v timeout >/dev/null; then timeout 120 "$@"; else "$@"; fi; }
script_chunk() { tr '\0' '=' <"$1" | grep -a -c "tEXtScript=click 1 100 100"; }
mkfifo "$tmp/script.fifo"
printf 'click 1 100 100\nclick 1 300 200\n' >"$tmp/script.fifo" &
wait_for "$CGLAB" --render lines --script "$tmp/script.fifo" -o "$tmp/fifo.png" 2>"$tmp/err"
st=$?
wait
[ "$st" -eq 0 ] && [ "$(script_chunk "$tmp/fifo.png")" -eq 1 ] &&
	ok "--script FIFO: read once, its text in the Script chunk" ||
	bad "--script FIFO: status $st, $(cat "$tmp/err")"
printf 'click 1 100 100\nclick 1 300 200\n' |
	wait_for "$CGLAB" --render lines --script - -o "$tmp/stdin.png" 2>"$tmp/err"
st=$?
[ "$st" -eq 0 ] && cmp -s "$tmp/fifo.png" "$tmp/stdin.png" &&
	ok "--script - reads standard input: the same picture and chunk" ||
	bad "--script -: status $st, $(cat "$tmp/err")"
printf 'click 1 100 100\nclick 1 300 200\n' >"$tmp/script.txt"
wait_for "$CGLAB" --render lines --script - -o "$tmp/stdinfile.png" <"$tmp/script.txt" 2>"$tmp/err"
st=$?
[ "$st" -eq 0 ] && cmp -s "$tmp/fifo.png" "$tmp/stdinfile.png" &&
	ok "--script - from a regular file: the same picture and chunk" ||
	bad "--script - <file: status $st, $(cat "$tmp/err")"
# shellcheck disable=SC2016 # bash's own expansions
wait_for bash -c '"$1" --render lines --script <(printf "click 1 100 100\nclick 1 300 200\n") -o "$2"' \
	bash "$CGLAB" "$tmp/subst.png" 2>"$tmp/err"
st=$?
[ "$st" -eq 0 ] && cmp -s "$tmp/fifo.png" "$tmp/subst.png" &&
	ok "--script <(...), a process substitution: the same picture and chunk" ||
	bad "--script <(...): status $st, $(cat "$tmp/err")"
# A bad line at the end of a FIFO's script: the whole script is read and
# checked before any of it is replayed, so the Ctrl+E before that line
# exports no table, and no picture is written (nor a copy of the script
# left in TMPDIR, which tests/private_tmp.sh checks).
mkdir "$tmp/badfifo"
mkfifo "$tmp/bad.fifo"
{ cat "$tmp/long.txt"; printf 'click 1 x 5\n'; } >"$tmp/bad.fifo" &
(cd "$tmp/badfifo" && wait_for "$CGLAB" --render lines --script "$tmp/bad.fifo" --max-rows 5 \
	-o pic.png 2>"$tmp/err")
st=$?
wait
[ "$st" -eq 2 ] && grep -q "bad.fifo:4: expected integer coordinates" "$tmp/err" &&
	[ -z "$(ls -A "$tmp/badfifo")" ] &&
	ok "a FIFO's script with a bad last line: refused, its Ctrl+E before it wrote nothing" ||
	bad "a bad FIFO script: status $st, left '$(ls -A "$tmp/badfifo")', $(cat "$tmp/err")"
# Over a mebibyte of script: the chunk keeps the first whole lines and says so.
{
	printf 'click 1 100 100\n'
	i=0
	while [ $i -lt 1200 ]; do
		printf 'motion 1 1\nmotion 2 2\nmotion 3 3\nmotion 4 4\nmotion 5 5\n%0900d\n' 0 | sed 's/^0*$/#&/'
		i=$((i + 1))
	done
} >"$tmp/big.txt"
"$CGLAB" --render lines --script "$tmp/big.txt" -o "$tmp/big.png" 2>"$tmp/err"
st=$?
bytes=$(wc -c <"$tmp/big.txt" | tr -d ' ')
[ "$st" -eq 0 ] && [ "$(script_chunk "$tmp/big.png")" -eq 1 ] &&
	tr '\0' '\n' <"$tmp/big.png" | grep -a -q "^# cut: these are the first [0-9]* of the script's $bytes bytes$" &&
	ok "a script over 1 MiB: the chunk keeps its start and says it was cut" ||
	bad "a script over 1 MiB: status $st, $(cat "$tmp/err")"

# An output FIFO that nobody reads is given up with a message, not waited on
# for ever; one with a reader gets the picture.
mkfifo "$tmp/out.fifo"
wait_for "$CGLAB" --render lines -o "$tmp/out.fifo" 2>"$tmp/err"
st=$?
[ "$st" -eq 1 ] && grep -q "cannot write $tmp/out.fifo: no process reads this FIFO" "$tmp/err" &&
	ok "-o FIFO without a reader: refused after a wait" || bad "-o FIFO without a reader: status $st, $(cat "$tmp/err")"
cat "$tmp/out.fifo" >"$tmp/from.fifo" &
"$CGLAB" --render lines -o "$tmp/out.fifo" 2>"$tmp/err"
st=$?
wait
[ "$st" -eq 0 ] && [ "$(head -c 4 "$tmp/from.fifo" | tail -c 3)" = PNG ] &&
	ok "-o FIFO with a reader: the picture" || bad "-o FIFO with a reader: status $st, $(cat "$tmp/err")"

# A reader of -o - that goes away early: a message and status 1, not a
# silent death by SIGPIPE.
{ "$CGLAB" --render lines --size 2000x2000 -o - 2>"$tmp/err"; echo $? >"$tmp/st"; } | head -c 1 >/dev/null
[ "$(cat "$tmp/st")" -eq 1 ] && grep -q "^cglab: cannot write -: Broken pipe" "$tmp/err" &&
	ok "-o - into a pipe closed early: 'Broken pipe', status 1" ||
	bad "-o - into a closed pipe: status $(cat "$tmp/st"), $(cat "$tmp/err")"

summary
