#!/bin/sh
# The command line as a user meets it: options, exit statuses, messages, and
# output files that are never half-written.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
trap 'chattr -i "$tmp/ro" 2>/dev/null; rm -rf "$tmp"' EXIT

# expect STATUS PATTERN DESCRIPTION -- COMMAND...: status and a stderr/stdout match.
expect() {
	want=$1 pattern=$2 what=$3
	shift 4
	exits "$want" "$what" "$@" || return
	if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/out" "$tmp/err"; then
		bad "$what: no '$pattern' in the output: $(cat "$tmp/out" "$tmp/err")"
		return
	fi
	ok "$what"
}

expect 0 "Usage: cglab" "--help prints the usage" -- "$CGLAB" --help
expect 0 "^cglab [0-9]" "--version prints the version" -- "$CGLAB" --version
expect 0 "transform" "--list lists the labs" -- "$CGLAB" --list
expect 2 "unknown option '--bogus'" "an unknown option" -- "$CGLAB" --bogus
expect 2 "unknown lab 'nolab'" "an unknown lab to render" -- "$CGLAB" --render nolab -o "$tmp/x.ppm"
expect 2 "unknown lab 'nolab'" "an unknown lab for the window" -- "$CGLAB" --lab nolab
expect 2 "bad size '0x5'" "a bad size" -- "$CGLAB" --render lines --size 0x5 -o "$tmp/x.ppm"
expect 2 "bad size '99999x5'" "a huge size" -- "$CGLAB" --render lines --size 99999x5 -o "$tmp/x.ppm"
expect 2 "bad geometry 'big'" "a bad geometry" -- "$CGLAB" -geometry big
expect 2 "needs an output" "--render without -o" -- "$CGLAB" --render lines
expect 2 "bad --fps 'fast'" "a bad --fps" -- "$CGLAB" --render anim --fps fast -o "$tmp/x.ppm"
expect 2 "bad --fps ' 5'" "--fps with a space" -- "$CGLAB" --lab anim --fps ' 5'
expect 2 "bad --fps '+5'" "--fps with a plus" -- "$CGLAB" --lab anim --fps +5
expect 2 "'--list' and '--render' contradict" "--render and --list" -- \
	"$CGLAB" --render lines -o "$tmp/x.ppm" --list
expect 2 "'--render' and '--lab' contradict" "--lab and --render" -- \
	"$CGLAB" --lab lines --render anim -o "$tmp/x.ppm"
[ ! -e "$tmp/x.ppm" ] && ok "nothing is written for contradicting options" || bad "x.ppm written"
expect 2 "bad --frames '-3'" "negative --frames" -- "$CGLAB" --render anim --frames -3 -o "$tmp/f%d.ppm"
expect 2 "one %d" "--frames without a pattern" -- "$CGLAB" --render anim --frames 3 -o "$tmp/f.ppm"
expect 2 "one %d" "--frames with two conversions" -- "$CGLAB" --render anim --frames 3 -o "$tmp/%d-%d.ppm"

# A bad script line: FILE:LINE and what was expected; nothing written.
printf 'click 1 10 10\nclick 1 x 5\n' >"$tmp/bad.txt"
expect 2 "bad.txt:2: expected integer coordinates" "a bad script line" -- \
	"$CGLAB" --render lines --script "$tmp/bad.txt" -o "$tmp/bad.ppm"
[ ! -e "$tmp/bad.ppm" ] && ok "nothing is written for a bad script" || bad "bad script left a file"
printf 'menu No such item\n' >"$tmp/menu.txt"
expect 2 "menu.txt:1: no menu item 'No such item'" "an unknown menu item" -- \
	"$CGLAB" --render fill --script "$tmp/menu.txt" -o "$tmp/menu.ppm"
expect 1 "missing.txt" "a missing script" -- "$CGLAB" --render lines --script "$tmp/missing.txt" -o "$tmp/x.ppm"

# A NUL byte is a bad line wherever it is, not the end of the script.
printf 'click 1 10 10\n\0click 1 x y\n' >"$tmp/nul.txt"
expect 2 "nul.txt:2: a NUL byte" "a NUL byte in a script" -- \
	"$CGLAB" --render lines --script "$tmp/nul.txt" -o "$tmp/nul.ppm"
printf '\0click 1 10 10\n' >"$tmp/nul1.txt"
expect 2 "nul1.txt:1: a NUL byte" "a script starting with a NUL byte" -- \
	"$CGLAB" --render lines --script "$tmp/nul1.txt" -o "$tmp/nul.ppm"
[ ! -e "$tmp/nul.ppm" ] && ok "nothing is written for a NUL byte" || bad "a NUL script left a file"

# The script limit is 64 MiB exactly, from a file or a pipe.
mib64=67108864
head -c $mib64 /dev/zero | tr '\0' '\n' >"$tmp/64m.txt"
expect 0 "" "a script of exactly 64 MiB" -- \
	"$CGLAB" --render lines --size 8x8 --script "$tmp/64m.txt" -o "$tmp/64m.ppm"
printf '\n' >>"$tmp/64m.txt"
expect 1 "larger than the 64 MiB" "a script of 64 MiB and one byte" -- \
	"$CGLAB" --render lines --size 8x8 --script "$tmp/64m.txt" -o "$tmp/64m.ppm"
expect 1 "larger than the 64 MiB" "a piped script of 64 MiB and one byte" -- \
	sh -c '"$1" --render lines --size 8x8 --script /dev/stdin -o "$2" <"$3"' sh \
	"$CGLAB" "$tmp/64m.ppm" "$tmp/64m.txt"
expect 1 "larger than the 64 MiB" "an endless piped script" -- \
	sh -c 'yes "key a" | "$1" --render lines --size 8x8 --script - -o "$2"' sh \
	"$CGLAB" "$tmp/64m.ppm"
expect 2 "/dev/zero:1: longer than the 4096 bytes" "an endless script device, no newline" -- \
	"$CGLAB" --render lines --size 8x8 --script /dev/zero -o "$tmp/64m.ppm"
rm -f "$tmp/64m.txt"
# A line may have 4096 bytes, not one more: refused at its line, nothing written.
{ printf 'key a\n#'; head -c 4095 /dev/zero | tr '\0' x; printf '\nkey a\n'; } >"$tmp/long.txt"
expect 0 "" "a line of 4096 bytes" -- \
	"$CGLAB" --render lines --size 8x8 --script "$tmp/long.txt" -o "$tmp/long.ppm"
rm -f "$tmp/long.ppm"
{ printf 'key a\n#'; head -c 4096 /dev/zero | tr '\0' x; printf '\nkey a\n'; } >"$tmp/long.txt"
expect 2 "long.txt:2: longer than the 4096 bytes a line may have" "a line of 4097 bytes" -- \
	"$CGLAB" --render lines --size 8x8 --script "$tmp/long.txt" -o "$tmp/long.ppm"
test ! -e "$tmp/long.ppm" || bad "a script with a line too long left its picture"
rm -f "$tmp/long.txt"

# Output that cannot be written: a clear error, status 1, no file and no temporary left.
expect 1 "cannot write" "an unwritable output" -- "$CGLAB" --render lines -o "$tmp/nodir/x.ppm"
: >"$tmp/plain"
expect 1 "cannot write" "an output under a regular file" -- "$CGLAB" --render lines -o "$tmp/plain/x.ppm"
# A directory cglab may not write into: mode 555, or, since root ignores
# modes, the immutable attribute (chattr +i, where the file system has it).
mkdir "$tmp/ro"
if [ "$(id -u)" -ne 0 ]; then
	chmod 555 "$tmp/ro"
	ro=yes
elif chattr +i "$tmp/ro" 2>/dev/null; then
	ro=yes
else
	ro=no
	echo "skip: a read-only directory: running as root where chattr +i is not supported"
fi
if [ "$ro" = yes ]; then
	if touch "$tmp/ro/probe" 2>/dev/null; then
		bad "a read-only directory: the test could write into it"
	else
		expect 1 "cannot write" "a read-only directory" -- "$CGLAB" --render lines -o "$tmp/ro/x.ppm"
		[ -z "$(ls -A "$tmp/ro")" ] && ok "nothing is left in the read-only directory" \
			|| bad "files left in ro/: $(ls -A "$tmp/ro")"
	fi
fi

# What -o does with what is already at the path.  The reference picture is a
# render to a new regular file; every other route must carry the same bytes.
o=$tmp/o
mkdir "$o"
size=$((13 + 32 * 24 * 3)) # "P6\n32 24\n255\n" and the pixels
# PPM whatever the name (a FIFO, -, a device get PNG by default): these
# tests are about where -o writes, compared with a PPM reference.
render() { "$CGLAB" --render lines --size 32x24 --format ppm "$@"; }
render -o "$o/ref.ppm" && [ "$(wc -c <"$o/ref.ppm")" -eq $size ] && ok "a reference render" \
	|| bad "the reference render failed"

# -o - writes the picture to standard output, for a pipe.
render -o - | cat >"$o/piped.ppm"
cmp -s "$o/ref.ppm" "$o/piped.ppm" && ok "-o - writes the picture to a pipe" \
	|| bad "-o - wrote $(wc -c <"$o/piped.ppm") bytes to the pipe"
[ ! -e ./- ] && [ ! -e "$o/-" ] && ok "-o - creates no file named '-'" || bad "a file named '-'"
"$CGLAB" --render anim --size 32x24 --frames 3 --format ppm -o - | cat >"$o/stream.ppm"
"$CGLAB" --render anim --size 32x24 --frames 3 -o "$o/fr%d.ppm"
cat "$o/fr0.ppm" "$o/fr1.ppm" "$o/fr2.ppm" | cmp -s - "$o/stream.ppm" \
	&& ok "--frames -o - streams the frames one after another" || bad "--frames -o - differs"
rm -f "$o"/fr*.ppm "$o/stream.ppm"

# A FIFO is written in place, streaming; it stays a FIFO.
mkfifo "$o/fifo"
cat "$o/fifo" >"$o/fromfifo" &
reader=$!
render -o "$o/fifo"
status=$?
if [ "$status" -eq 0 ] && [ -p "$o/fifo" ]; then
	wait "$reader"
	cmp -s "$o/ref.ppm" "$o/fromfifo" && ok "-o FIFO streams the picture into the FIFO" \
		|| bad "-o FIFO: the reader got $(wc -c <"$o/fromfifo") bytes"
else
	kill "$reader" 2>/dev/null
	wait "$reader" 2>/dev/null
	bad "-o FIFO: status $status, and the FIFO is $(ls -l "$o/fifo")"
fi

# A symbolic link is followed: its target is replaced, the link stays.
echo old >"$o/target.ppm"
ln -s target.ppm "$o/link.ppm"
render -o "$o/link.ppm"
[ -L "$o/link.ppm" ] && cmp -s "$o/ref.ppm" "$o/target.ppm" \
	&& ok "-o LINK writes the link's target and keeps the link" \
	|| bad "-o LINK: $(ls -l "$o/link.ppm") target $(wc -c <"$o/target.ppm") bytes"
mkdir "$o/sub"
ln -s sub/new.ppm "$o/dangling.ppm"
render -o "$o/dangling.ppm"
[ -L "$o/dangling.ppm" ] && cmp -s "$o/ref.ppm" "$o/sub/new.ppm" \
	&& ok "-o LINK to a name not there yet creates the target" \
	|| bad "-o dangling LINK: $(ls -l "$o/dangling.ppm" "$o/sub")"
ln -s /proc/self/fd/1 "$o/stdout"
render -o "$o/stdout" | cat >"$o/viastdout.ppm"
[ -L "$o/stdout" ] && cmp -s "$o/ref.ppm" "$o/viastdout.ppm" \
	&& ok "-o a link to standard output on a pipe writes into the pipe" \
	|| bad "-o link to /proc/self/fd/1: $(ls -l "$o/stdout")"
# --frames follows the same rules for each file.
ln -s sub/frame1.ppm "$o/f1.ppm"
"$CGLAB" --render lines --size 32x24 --frames 2 -o "$o/f%d.ppm"
[ -L "$o/f1.ppm" ] && [ -f "$o/f0.ppm" ] && cmp -s "$o/ref.ppm" "$o/sub/frame1.ppm" \
	&& ok "--frames follows a link in the sequence" || bad "--frames and a link: $(ls -l "$o")"

# A character device is written in place: it stays a device.  A private one
# first (as root, mknod works); the system's /dev/null only once that held.
in_place=yes
if mknod "$o/null" c 1 3 2>/dev/null; then
	render -o "$o/null"
	status=$?
	[ "$status" -eq 0 ] && [ -c "$o/null" ] && ok "-o a private null device keeps the device" \
		|| { in_place=no; bad "-o DEVICE: status $status, now $(ls -l "$o/null")"; }
fi
if [ "$in_place" = yes ]; then
	render -o /dev/null
	status=$?
	[ "$status" -eq 0 ] && [ -c /dev/null ] && ok "-o /dev/null keeps /dev/null a device" \
		|| bad "-o /dev/null: status $status, now $(ls -l /dev/null)"
	render -o /dev/stdout | cat >"$o/devstdout.ppm"
	[ -L /dev/stdout ] && cmp -s "$o/ref.ppm" "$o/devstdout.ppm" \
		&& ok "-o /dev/stdout writes into the pipe" || bad "-o /dev/stdout: $(ls -l /dev/stdout)"
fi

# A new file's mode follows the umask; a replaced file keeps its mode.
(umask 027 && render -o "$o/m027.ppm")
(umask 002 && render -o "$o/m002.ppm")
[ "$(stat -c %a "$o/m027.ppm")" = 640 ] && [ "$(stat -c %a "$o/m002.ppm")" = 664 ] \
	&& ok "a new file's mode is 0666 & ~umask" \
	|| bad "modes $(stat -c %a "$o/m027.ppm") and $(stat -c %a "$o/m002.ppm") for umasks 027, 002"
chmod 604 "$o/m027.ppm"
(umask 077 && render -o "$o/m027.ppm")
[ "$(stat -c %a "$o/m027.ppm")" = 604 ] && ok "a replaced file keeps its mode" \
	|| bad "a replaced 604 file is now $(stat -c %a "$o/m027.ppm")"

# A 255-byte file name (NAME_MAX) works: the temporary's name is short.
long=$(printf '%0251d' 0).ppm
render -o "$o/$long" && cmp -s "$o/ref.ppm" "$o/$long" && ok "a 255-byte file name" \
	|| bad "a 255-byte file name failed"

# A directory is refused, with or without the slash, and left as it was.
mkdir "$o/dir"
expect 1 "is a directory" "-o DIR" -- "$CGLAB" --render lines -o "$o/dir"
expect 1 "is a directory" "-o DIR/" -- "$CGLAB" --render lines -o "$o/dir/"
[ -d "$o/dir" ] && [ -z "$(ls -A "$o/dir")" ] && ok "the directory is untouched" \
	|| bad "the directory now holds $(ls -A "$o/dir")"
# No temporary is left anywhere by any of the above.
[ -z "$(find "$o" -name '.cglab-*')" ] && ok "no temporary left behind" \
	|| bad "temporaries left: $(find "$o" -name '.cglab-*')"

# Rendering: a binary PPM of the requested size.
expect 0 "" "a render" -- "$CGLAB" --render primitives --size 320x200 -o "$tmp/p.ppm"
if [ "$(head -c 11 "$tmp/p.ppm" | tr '\n' ' ')" = "P6 320 200 " ]; then
	ok "the render is a 320x200 P6 image"
else
	bad "the render's header is $(head -c 11 "$tmp/p.ppm" | od -c | head -2)"
fi

# --frames: N numbered frames, 1/fps s apart; frames 0 and 1 differ for an animation.
expect 0 "" "--frames renders a sequence" -- \
	"$CGLAB" --render anim --size 160x120 --frames 5 --fps 10 -o "$tmp/frame-%03d.ppm"
n=$(ls "$tmp" | grep -c '^frame-00[0-4]\.ppm$')
[ "$n" -eq 5 ] && ok "five frames were written" || bad "$n frames were written"
cmp -s "$tmp/frame-000.ppm" "$tmp/frame-001.ppm" && bad "frames 0 and 1 are identical" \
	|| ok "the animation moves between frames"

# A full disk: a 256 KiB tmpfs, mounted in a private mount namespace, holds
# frame 0 (320x240: 230,415 bytes) but not frame 1.  Expected: a clear error
# naming frame 1, status 1, frame 0 complete and nothing else left (no
# half-written frame, no temporary).  `unshare -r -m` needs no privileges
# where user namespaces are enabled.
mkdir "$tmp/full"
if unshare -r -m sh -c 'mount -t tmpfs -o size=256k cglab-full "$1"' sh "$tmp/full" 2>/dev/null; then
	unshare -r -m sh -c 'mount -t tmpfs -o size=256k cglab-full "$1" || exit 3
		"$2" --render anim --size 320x240 --frames 5 -o "$1/f%d.ppm" 2>"$3"
		status=$?
		for f in "$1"/* "$1"/.*; do
			[ -f "$f" ] && echo "$(basename "$f") $(wc -c <"$f")"
		done
		exit $status' sh "$tmp/full" "$CGLAB" "$tmp/err" >"$tmp/out"
	status=$?
	if [ "$status" -eq 1 ] && grep -q "cannot write .*frame 1 of 5" "$tmp/err"; then
		ok "a full disk stops --frames at frame 1 with a clear error"
	else
		bad "a full disk: status $status, $(cat "$tmp/err")"
	fi
	[ "$(cat "$tmp/out")" = "f0.ppm $((15 + 320 * 240 * 3))" ] \
		&& ok "frame 0 is complete and nothing half-written is left" \
		|| bad "files on the full disk: $(cat "$tmp/out")"
else
	echo "skip: a full disk: cannot mount a tmpfs in a private namespace (unshare -r -m)"
fi

# Out of memory is a runtime failure: status 1 and a message, no picture.
# The memory is limited with ulimit -v, from the smallest limit (in 8 MiB
# steps) under which the same run without the costly part works.  A
# sanitizer build cannot run under any such limit; there it is skipped.
floor() {
	l=16384
	while [ $l -le 1048576 ]; do
		(ulimit -v $l && "$@" >/dev/null 2>&1) && { echo $l; return; }
		l=$((l + 8192))
	done
	echo 0
}
printf 'menu Flood fill\nmenu Animate\n' >"$tmp/ff0.txt"
{ cat "$tmp/ff0.txt"; printf 'click 1 5 5\n'; } >"$tmp/ff.txt"
base=$(floor "$CGLAB" --render fill --size 2048x2048 --script "$tmp/ff0.txt" -o "$tmp/ff.ppm")
if [ "$base" -eq 0 ]; then
	echo "skip: cglab cannot run under ulimit -v (a sanitizer build): no out-of-memory cases"
else
	# The animated flood fill of a 2048x2048 paper needs some 75 MiB more.
	expect 0 "" "an animated fill with memory enough" -- \
		"$CGLAB" --render fill --size 2048x2048 --script "$tmp/ff.txt" -o "$tmp/ff.ppm"
	rm -f "$tmp/ff.ppm"
	(ulimit -v $((base + 24576)) &&
		"$CGLAB" --render fill --size 2048x2048 --script "$tmp/ff.txt" -o "$tmp/ff.ppm") \
		>"$tmp/out" 2>"$tmp/err"
	status=$?
	[ "$status" -eq 1 ] && grep -q "ff.txt: .*stopped part way" "$tmp/err" && [ ! -e "$tmp/ff.ppm" ] \
		&& ok "a fill that ran out of memory is status 1 with a message" \
		|| bad "a fill out of memory: status $status, $(cat "$tmp/err")"
	# Reading a script takes at most three times its size: 1M events in
	# 11 MiB, given 33 MiB more than a run without a script needs.
	base=$(floor "$CGLAB" --render lines --size 8x8 -o "$tmp/s.ppm")
	awk 'BEGIN { for (i = 0; i < 1048576; i++) print "motion 1 1" }' >"$tmp/many.txt"
	expect 0 "" "a script of 11 MiB reads in 33 MiB" -- sh -c \
		'ulimit -v $(($1 + 33792)) && exec "$2" --render lines --size 8x8 --script "$3" -o "$4"' \
		sh "$base" "$CGLAB" "$tmp/many.txt" "$tmp/s.ppm"
	rm -f "$tmp/many.txt"
fi

# No display: one line naming it, status 1 (only where no X server answers at :4095).
expect 1 "cannot open display ':4095'" "no display" -- "$CGLAB" -display :4095

# Output that cannot be written is a failure, as in every GNU tool.
if [ -w /dev/full ]; then
	for opt in --help --version --list "--trace dda 0 0 3 2"; do
		# shellcheck disable=SC2086 # the trace's words
		"$CGLAB" $opt >/dev/full 2>"$tmp/err"
		got=$?
		[ "$got" -eq 1 ] && grep -q 'standard output' "$tmp/err" &&
			ok "$opt >/dev/full fails with a message" ||
			bad "$opt >/dev/full: status $got, stderr '$(cat "$tmp/err")'"
	done
else
	bad "/dev/full is not writable here"
fi
summary
