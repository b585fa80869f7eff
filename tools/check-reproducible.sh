#!/bin/sh
# Reproducible and relocatable: builds cglab twice from the distribution
# tarball, in two directories of different names and depths, and compares
# the programs byte for byte; then installs one build with prefix=/opt/cglab
# into a DESTDIR and checks that the installed program runs and holds no
# path of the build.  Usage: tools/check-reproducible.sh TARBALL [MAKE]
set -eu
tarball=$1
make=${2:-make}
work=$(pwd)/build-reproducible
rm -rf "$work"
mkdir -p "$work/a" "$work/second/b"
base=$(basename "$tarball" .tar.gz)
status=0
for d in "$work/a" "$work/second/b"; do
	(cd "$d" && tar -xzf "$tarball" && cd "$base" &&
		./configure -q >configure.log 2>&1 && nice "$make" -s -j2 cglab >make.log 2>&1) || {
		echo "FAILED: the build in $d (see its configure.log and make.log)"
		exit 1
	}
done
a=$work/a/$base/cglab
b=$work/second/b/$base/cglab
if cmp -s "$a" "$b"; then
	echo "ok: two builds in different directories made identical programs"
else
	echo "FAILED: the programs differ: $(cmp "$a" "$b")"
	status=1
fi
for d in "$work/a/$base" "$work/second/b/$base"; do
	if grep -q -F -a "$d" "$a"; then
		echo "FAILED: the program holds the build path $d"
		status=1
	fi
done
[ "$status" -eq 0 ] && echo "ok: no build path in the program"
(cd "$work/a/$base" && "$make" -s install prefix=/opt/cglab DESTDIR="$work/root" >install.log 2>&1) || {
	echo "FAILED: make install prefix=/opt/cglab DESTDIR=..."
	exit 1
}
root=$work/root/opt/cglab
for f in bin/cglab share/man/man1/cglab.1 share/applications/cglab.desktop \
	share/metainfo/io.github.cglab.cglab.metainfo.xml share/icons/hicolor/scalable/apps/cglab.svg; do
	[ -f "$root/$f" ] || { echo "FAILED: $f is not under /opt/cglab"; status=1; }
done
# Moved away from its build, the installed program still renders.
mv "$work/a" "$work/a.moved"
if "$root/bin/cglab" --render lines -o "$work/lines.png" && [ -s "$work/lines.png" ]; then
	echo "ok: the program installed under /opt/cglab runs with its build tree gone"
else
	echo "FAILED: the installed program does not run"
	status=1
fi
[ "$status" -eq 0 ] && rm -rf "$work"
exit "$status"
