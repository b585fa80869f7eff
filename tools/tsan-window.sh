#!/bin/sh
# tools/tsan-window.sh [BUILDDIR]: the graphics library's window thread
# under ThreadSanitizer.  Compiles the library's sources and
# tests/graphics_win.c with clang -fsanitize=thread (a configured build
# tree gives the sources, config.h and the flags), runs
# `graphics_win palettes` on a private Xvfb -- mode, background, palette
# and DAC changes while the window thread presents -- and exits 1 when
# ThreadSanitizer reports a race.  The canvas's own race (a periodic
# present reads pixels the program is storing, on purpose: gfx.h,
# Threads) is suppressed by the function that reads them,
# gfx_numbers_to_rgb; every other report fails.  Run by hand (the suites
# run under ASan and valgrind, which cannot share a build with TSan).
set -eu
build=$(cd "${1:-.}" && pwd)
query() {
	make -s --no-print-directory -C "$build" --eval="tsan-query: ; @echo $1" tsan-query
}
srcdir=$(cd "$build" && cd "$(query '$(srcdir)')" && pwd)
sources=$(query '$(filter %.c,$(libcglab_graphics_la_SOURCES))')
libs=$(query '$(libcglab_graphics_la_LIBADD)')
cflags=$(query '$(X11_CFLAGS) $(PNG_CFLAGS)')
work=$(mktemp -d "${TMPDIR:-/tmp}/cglab-tsan-XXXXXX")
xvfb_pid=
cleanup() {
	[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
	rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

objs=
for s in $sources tests/graphics_win.c; do
	o="$work/$(echo "$s" | tr / _).o"
	clang -g -O1 -fsanitize=thread -pthread -DHAVE_CONFIG_H -I"$build" -I"$srcdir/include" \
		-I"$srcdir/src" -I"$srcdir/src/graphics" -D_XOPEN_SOURCE=700 $cflags \
		-c "$srcdir/$s" -o "$o"
	objs="$objs $o"
done
clang -fsanitize=thread -pthread $objs $libs -o "$work/graphics_win"

# The server picks a free display and writes its number (DESIGN.md: -displayfd).
Xvfb -displayfd 5 -screen 0 640x480x24 -nolisten tcp 5>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
tries=0
until [ -n "$(cat "$work/display" 2>/dev/null)" ]; do
	tries=$((tries + 1))
	[ "$tries" -lt 100 ] || { echo "tsan-window: Xvfb did not start" >&2; exit 1; }
	sleep 0.1
done
display=:$(cat "$work/display")

echo 'race:gfx_numbers_to_rgb' >"$work/tsan.supp"
status=0
# One answer to each of the program's four lines; "background" is its last.
printf '\n\n\n\n' | DISPLAY=$display TSAN_OPTIONS="suppressions=$work/tsan.supp exitcode=66" \
	"$work/graphics_win" palettes >"$work/out" 2>"$work/err" || status=$?
if [ "$status" -ne 0 ] || ! grep -qx background "$work/out"; then
	cat "$work/err" >&2
	echo "tsan-window: FAIL (status $status)" >&2
	exit 1
fi
echo "tsan-window: no race reported"
