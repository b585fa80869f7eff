#!/bin/sh
# Usage: tools/same-pixels.sh OLD_CGLAB NEW_CGLAB
#        tools/same-pixels.sh --hashes CGLAB
# A refactoring's proof that nothing a user sees changed: both programs
# render every lab's demo and every script of doc/screenshots/ (the
# README's pictures, and the print theme's) with --render at 640x480,
# 800x600 and 1920x1080, each as PPM, and at 800x600 as PNG too (the
# README's bytes); every pair must be byte-identical.  Prints the pictures
# that differ and exits 1 if any does, 0 when all are the same.
# With --hashes, one program renders the same pictures and each file's name
# and SHA-1 are printed, a line each (a picture it failed to render has no
# line); tools/pixel-bisect.sh compares these between commits.
set -u
dir=$(dirname "$0")/../doc/screenshots
work=$(mktemp -d "${TMPDIR:-/tmp}/same-pixels.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT

# shot NAME LAB [OPTION...]: NAME at every size, by $prog into $work/$side.
shot() {
	name=$1 lab=$2
	shift 2
	for size in 640x480 800x600 1920x1080; do
		for ext in ppm png; do
			[ "$ext" = png ] && [ "$size" != 800x600 ] && continue
			out="$work/$side/$name-$size.$ext"
			if ! "$prog" --render "$lab" --size "$size" "$@" -o "$out" 2>"$out.err"; then
				echo "$side: $name at $size failed: $(cat "$out.err")" >&2
			fi
			rm -f "$out.err"
		done
	done
	count=$((count + 1))
}
# render SIDE PROG: every picture by PROG into $work/SIDE, with PROG's labs.
render() {
	side=$1 prog=$2 count=0
	mkdir "$work/$side"
	for lab in $("$prog" --list | awk '{print $2}'); do
		shot "$lab-demo" "$lab"
	done
	for script in "$dir"/*.txt; do
		name=$(basename "$script" .txt)
		shot "$name" "${name%%-*}" --script "$script"
	done
	shot lines-light lines --script "$dir/lines.txt" --theme light
}

if [ "$1" = --hashes ]; then
	render one "$2"
	cd "$work/one" && for f in *; do
		[ -f "$f" ] && echo "$f $(sha1sum <"$f" | cut -d' ' -f1)"
	done
	exit 0
fi
render old "$1"
render new "$2"
differ=0
for f in "$work"/new/*; do
	base=$(basename "$f")
	if ! cmp -s "$f" "$work/old/$base"; then
		echo "differs: $base"
		differ=$((differ + 1))
	fi
done
[ "$(ls "$work/old" | wc -l)" -eq "$(ls "$work/new" | wc -l)" ] || {
	echo "the two programs wrote different sets of pictures"; differ=$((differ + 1)); }
echo "same-pixels: $count pictures, $(ls "$work/new" | wc -l) files each; $differ differ"
[ "$differ" -eq 0 ]
