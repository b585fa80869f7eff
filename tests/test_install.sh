#!/bin/sh
# make install into a temporary DESTDIR: every file where it belongs, the
# installed program runs, the man page renders without warnings and the
# desktop entry validates (where desktop-file-validate is installed), so
# does the installed tree's AppStream metadata (appstreamcli); a C
# and a C++ graphics.h program build against the installed library with
# pkg-config and draw headless.
# Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
builddir=${top_builddir:-.}

if ! ${MAKE:-make} -s -C "$builddir" install DESTDIR="$tmp/root" >"$tmp/log" 2>&1; then
	cat "$tmp/log"
	echo "0 passed, 1 failed"
	exit 1
fi
prefix=$(sed -n 's/^prefix = //p' "$builddir/Makefile")
root="$tmp/root$prefix"
# The configured documentation directory (--docdir), as make expands it
# (a make of its own, not one printing the directories of the running make).
docdir=$(cd "$builddir" && printf 'print-docdir:\n\t@echo $(docdir)\n' |
	MAKEFLAGS= MAKELEVEL= ${MAKE:-make} -s -f Makefile -f - print-docdir)
# The kinds of library configure chose (--disable-shared, --disable-static):
# libtool's own record of what it built.
la="$builddir/libcglab-graphics.la"
shared=$(sed -n "s/^library_names='\([^']\)/\1/p" "$la")
static=$(sed -n "s/^old_library='\([^']\)/\1/p" "$la")
for f in bin/cglab share/man/man1/cglab.1 share/applications/cglab.desktop \
	share/icons/hicolor/scalable/apps/cglab.svg share/metainfo/io.github.cglab.cglab.metainfo.xml; do
	[ -f "$root/$f" ] && ok "installed $f" || bad "missing $f"
done
"$root/bin/cglab" --version | grep -q '^cglab [0-9]' && ok "the installed cglab runs" \
	|| bad "the installed cglab does not run"
grep -q 'cglab [0-9][0-9.]*"' "$root/share/man/man1/cglab.1" && ok "the man page carries the version" \
	|| bad "the man page has no version"
if command -v groff >/dev/null 2>&1; then
	warnings=$(groff -ww -man -Tutf8 "$root/share/man/man1/cglab.1" 2>&1 >/dev/null)
	[ -z "$warnings" ] && ok "the man page renders without warnings" || bad "groff: $warnings"
else
	echo "skip: groff is not installed"
fi
if command -v desktop-file-validate >/dev/null 2>&1; then
	# Hints (both Education and Graphics are main categories, as intended) do not fail it.
	if out=$(desktop-file-validate "$root/share/applications/cglab.desktop" 2>&1) &&
		! echo "$out" | grep -q -E 'error|warning'; then
		ok "the desktop entry validates"
	else
		bad "desktop-file-validate: $out"
	fi
else
	echo "skip: desktop-file-validate is not installed"
fi
# The installed tree as software centres read it: the metadata named by its
# component ID, its launchable desktop entry found beside it.
if command -v appstreamcli >/dev/null 2>&1; then
	if out=$(appstreamcli validate-tree --no-net "$root" 2>&1); then
		ok "appstreamcli validate-tree passes on the installed tree"
	else
		bad "appstreamcli validate-tree: $out"
	fi
else
	echo "skip: appstreamcli is not installed"
fi

# graphics.h: the header, the library (shared and static) and the
# pkg-config file, then a C and a C++ program built the way a student would.
for f in include/cglab/graphics.h include/cglab/conio.h include/cglab/dos.h \
	include/cglab/process.h include/cglab/windows.h include/cglab/bgicolors.h share/man/man3/cglab-graphics.3; do
	[ -f "$root/$f" ] && ok "installed $f" || bad "missing $f"
done
[ -f "$tmp/root$docdir/examples/lines.c" ] && ok "installed $docdir/examples/lines.c" \
	|| bad "missing $docdir/examples/lines.c"
if command -v groff >/dev/null 2>&1; then
	warnings=$(groff -ww -man -Tutf8 "$root/share/man/man3/cglab-graphics.3" 2>&1 >/dev/null)
	[ -z "$warnings" ] && ok "cglab-graphics(3) renders without warnings" || bad "groff: $warnings"
fi
pc=$(find "$tmp/root" -name cglab-graphics.pc | head -n 1)
if [ -z "$pc" ]; then
	bad "missing cglab-graphics.pc"
elif ! command -v pkg-config >/dev/null 2>&1; then
	echo "skip: pkg-config is not installed"
else
	ok "installed $(echo "$pc" | sed "s|^$tmp/root$prefix/||")"
	libdir=$(dirname "$(dirname "$pc")")
	if ls "$libdir"/libcglab-graphics.so* >/dev/null 2>&1; then
		[ -n "$shared" ] && ok "installed the shared library" \
			|| bad "a shared libcglab-graphics in $libdir, configured --disable-shared"
	else
		[ -z "$shared" ] && ok "no shared library (configured --disable-shared)" \
			|| bad "no shared libcglab-graphics in $libdir"
	fi
	if [ -f "$libdir/libcglab-graphics.a" ]; then
		[ -n "$static" ] && ok "installed the static library" \
			|| bad "a static libcglab-graphics.a in $libdir, configured --disable-static"
		# A student's functions named like the core's link against the
		# static library as they do against the shared one.
		cat >"$tmp/own.c" <<'PROG'
#include <graphics.h>
int line_draw(int x) { return x + 1; }
void canvas_new(void) {}
void main(void)
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "");
	line(0, 0, 10, 10);
	canvas_new();
	closegraph();
	exit(line_draw(1) == 2 ? 0 : 3);
}
PROG
		sflags=$(PKG_CONFIG_PATH="$(dirname "$pc")" pkg-config --define-variable=prefix="$root" \
			--static --cflags --libs cglab-graphics | sed "s|-lcglab-graphics|$libdir/libcglab-graphics.a|")
		# A library built with sanitizers (make check-sanitizers) links with their runtime.
		if grep -q __asan_init "$libdir/libcglab-graphics.a" 2>/dev/null; then
			sflags="-fsanitize=address,undefined $sflags"
		fi
		# shellcheck disable=SC2086  # the flags are words
		if ${CC:-cc} -w "$tmp/own.c" $sflags -o "$tmp/own" >"$tmp/own.log" 2>&1 &&
			CGLAB_GRAPHICS_OUTPUT="$tmp/own.ppm" "$tmp/own" </dev/null; then
			ok "a program defining line_draw and canvas_new links with the static library"
		else
			bad "a program defining line_draw links not with the static library: $(cat "$tmp/own.log")"
		fi
	else
		[ -z "$static" ] && ok "no static library (configured --disable-static)" \
			|| bad "no static libcglab-graphics.a in $libdir"
	fi
	flags=$(PKG_CONFIG_PATH="$(dirname "$pc")" pkg-config --define-variable=prefix="$root" \
		--cflags --libs cglab-graphics)
	cat >"$tmp/prog.c" <<'PROG'
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <math.h>
int main(void)
{
	int gd = DETECT, gm;
	initgraph(&gd, &gm, "");
	setcolor(YELLOW);
	circle(getmaxx() / 2, getmaxy() / 2, (int)sqrt(10000.0));
	line(0, 0, getmaxx(), getmaxy());
	while (!kbhit())
		delay(100);
	getch();
	closegraph();
	return getpixel(0, 0) == 0 && getmaxx() == 639 ? 0 : 3;
}
PROG
	cp "$tmp/prog.c" "$tmp/prog.cc"
	# A library built with sanitizers needs their runtime first in a program.
	if grep -q __asan_init "$libdir"/libcglab-graphics.so* 2>/dev/null; then
		ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0
		export ASAN_OPTIONS
	fi
	cc=${CC:-cc}
	cxx=${CXX:-c++}
	for lang in c cc; do
		[ "$lang" = c ] && compiler=$cc || compiler=$cxx
		if ! command -v "$compiler" >/dev/null 2>&1; then
			echo "skip: no $compiler for the .$lang program"
			continue
		fi
		# shellcheck disable=SC2086  # the flags are words
		if ! "$compiler" "$tmp/prog.$lang" $flags -o "$tmp/prog-$lang" >"$tmp/cc.log" 2>&1; then
			bad "the .$lang program does not build with pkg-config: $(cat "$tmp/cc.log")"
			continue
		fi
		ok "a .$lang program builds with \$(pkg-config --cflags --libs cglab-graphics)"
		if LD_LIBRARY_PATH="$libdir" CGLAB_GRAPHICS_OUTPUT="$tmp/prog-$lang.ppm" \
			"$tmp/prog-$lang" </dev/null && head -c 15 "$tmp/prog-$lang.ppm" | grep -q '640 480'; then
			ok "the .$lang program draws headless"
		else
			bad "the .$lang program did not draw its 640x480 picture"
		fi
	done
fi
summary
