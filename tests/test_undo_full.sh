#!/bin/sh
# A lab's Undo history filled, through cglab: with CGLAB_HISTORY_MAX=4 (the
# variable cglab(1) gives tests) the Lines lab's history is full after two
# lines (a click is a press and a release at least).  Then Ctrl+Z takes
# nothing back and the work goes on: the picture, a third line drawn after
# it, is the one the script without Ctrl+Z (and without the cap) draws.
# Without the cap the same Ctrl+Z takes the second line back: the picture
# of the first and third lines.  (What Undo says when full, "the lab's
# history is full (4 entries)", is read from the status line in
# test_history.)
# Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"

lines='click 1 100 100
click 1 500 300
click 1 200 400
click 1 600 100
'
printf '%skey ctrl+z\nclick 1 100 300\nclick 1 300 500\n' "$lines" >"$tmp/undo.script"
printf '%sclick 1 100 300\nclick 1 300 500\n' "$lines" >"$tmp/kept.script"
printf 'click 1 100 100\nclick 1 500 300\nclick 1 100 300\nclick 1 300 500\n' >"$tmp/two.script"

# render NAME SCRIPT [ENV...]: the Lines lab after SCRIPT as NAME.ppm.
render() {
	name=$1 script=$2
	shift 2
	exits 0 "$name" env "$@" "$CGLAB" --render lines --size 800x600 --script "$script" \
		--format ppm -o "$tmp/$name.ppm"
}

if render full "$tmp/undo.script" CGLAB_HISTORY_MAX=4 &&
	render kept "$tmp/kept.script" &&
	render undone "$tmp/undo.script" && render two "$tmp/two.script"; then
	check "with the history full, Ctrl+Z leaves the picture as no Ctrl+Z does" \
		'cmp -s "$tmp/full.ppm" "$tmp/kept.ppm"'
	check "with room in the history, Ctrl+Z takes the second line back" \
		'cmp -s "$tmp/undone.ppm" "$tmp/two.ppm" && ! cmp -s "$tmp/undone.ppm" "$tmp/kept.ppm"'
fi
summary
