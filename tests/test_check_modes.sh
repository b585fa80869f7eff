#!/bin/sh
# --check's record library knows Borland's drivers and modes as the library
# does: tests/bgi/drivers.c (initgraph in every driver's every mode, then
# its size, getmaxcolor, getpalettesize, getmaxmode, getdrivername and
# getmodename, the errors of a mode and a driver past the table, and the
# size setgraphmode(getgraphmode()) keeps after initwindow) is
# built as --check builds a student's file, against the record library's
# embedded source (src/check/recordlib.source, the text cglab writes into
# the sandbox) and the installed headers, and must print what the same
# program prints linked with the library (tests/bgi/drivers, headless),
# line for line.  test_bgi_effects holds the library to Borland's table.
. "$(dirname "$0")/harness.sh"
srcdir=${top_srcdir:-.}
builddir=${top_builddir:-.}
cc=${CC:-cc}

if ! "$cc" -w -I"$builddir/check-include" -o "$tmp/drivers-record" \
	-x c "$srcdir/tests/bgi/drivers.c" -x c "$builddir/src/check/recordlib.source" \
	-x c "$srcdir/src/check/recordcon.c" -x c "$srcdir/src/graphics/random.c" -lm 2>"$tmp/cc.err"; then
	bad "drivers.c does not build with the record library: $(cat "$tmp/cc.err")"
	summary
	exit
fi
ok "drivers.c builds with the record library"

# drivers.c's main is void: its exit status says nothing (test_bgi_effects).
"$tmp/drivers-record" >"$tmp/record.out" 2>"$tmp/record.err" </dev/null
CGLAB_GRAPHICS_OUTPUT=$tmp/library.png "$builddir/tests/bgi/drivers" \
	>"$tmp/library.out" 2>"$tmp/library.err" </dev/null

# One line a mode (29 in Borland's table), the two errors' line, initwindow's size.
lines=$(wc -l <"$tmp/library.out")
check "the library's drivers printed a line for each mode ($lines)" '[ "$lines" -ge 31 ]'
n=1
while [ "$n" -le "$lines" ]; do
	want=$(sed -n "${n}p" "$tmp/library.out")
	got=$(sed -n "${n}p" "$tmp/record.out")
	check "line $n: $want" '[ "$got" = "$want" ]'
	[ "$got" = "$want" ] || echo "  the record library printed: $got"
	n=$((n + 1))
done
extra=$(wc -l <"$tmp/record.out")
check "the record library printed no more lines ($extra)" '[ "$extra" -eq "$lines" ]'
summary
