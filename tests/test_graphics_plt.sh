#!/bin/sh
# The shared graphics library calls its own API functions directly, not
# through its PLT: configure links it with -Bsymbolic-functions where the
# linker takes it, since an interposable call (lineto's line, bar3d's bar
# or getche's getch) costs a PLT jump each (BENCHMARKS.md, "The PLT").  No
# instruction of .libs/libcglab-graphics.so may jump or call to the PLT entry
# of a function the installed headers declare.
. "$(dirname "$0")/harness.sh"
: "${top_srcdir:=.}" "${top_builddir:=.}"
so=$top_builddir/.libs/libcglab-graphics.so
# Configured --disable-shared (libtool's record names no shared library):
# there is no PLT to go through, and nothing to check.
if test -z "$(sed -n "s/^library_names='\([^']\)/\1/p" "$top_builddir/libcglab-graphics.la")"; then
	echo "no shared library configured (--disable-shared): no PLT to check"
	exit 0
fi
if test ! -f "$so"; then
	echo "no shared library $so, although libtool built one" >&2
	exit 1
fi
s=$top_srcdir
sh "$s/tools/api-symbols.sh" "$s/src/graphics/graphics.h" "$s/src/graphics/conio.h" \
	"$s/src/graphics/dos.h" "$s/src/graphics/process.h" "$s/src/graphics/windows.h" \
	"$s/src/graphics/bgicolors.h" |
	sort -u >"$tmp/api"
test -s "$tmp/api" || { echo "no API functions found" >&2; exit 1; }
${OBJDUMP:-objdump} -d "$so" >"$tmp/dis" || exit 99
grep -oE '(call|jmp)[a-z]* +[0-9a-f]+ <[^>]+@plt>' "$tmp/dis" |
	sed 's/.*<//; s/@plt>//' | sort -u >"$tmp/plt"
test -s "$tmp/plt" || { echo "no PLT calls at all in $so: is the disassembly read right?" >&2; exit 1; }
comm -12 "$tmp/api" "$tmp/plt" >"$tmp/bad"
if test -s "$tmp/bad"; then
	bad "$so calls its own API through the PLT: $(echo $(cat "$tmp/bad"))"
else
	ok "no API function of $(wc -l <"$tmp/api") is called through the PLT"
fi
summary
