#!/bin/sh
# Renders the README's screenshots with cglab --render, so they always show
# the current program.  cglab writes PNG itself (by the extension), and its
# PNGs carry no timestamp, so an unchanged picture gives unchanged bytes
# from the same version of cglab (each PNG names it, in a Software text
# chunk); the journal page shows the date it was rendered on, so it changes
# with every run.
# Usage: tools/screenshots.sh [path/to/cglab]
set -e
cglab=${1:-./cglab}
dir=$(dirname "$0")/../doc/screenshots
# render NAME LAB [OPTION...]: doc/screenshots/NAME.png from NAME.txt if there is one.
render() {
	name=$1 lab=$2
	shift 2
	script=
	[ -f "$dir/$name.txt" ] && script="--script $dir/$name.txt"
	# shellcheck disable=SC2086
	"$cglab" --render "$lab" --size 800x600 $script "$@" -o "$dir/$name.png"
	echo "$dir/$name.png"
}
for lab in $("$cglab" --list | awk '{print $2}'); do
	render "$lab" "$lab"
done
# The zoomed, stepped and other views: LAB-VIEW.txt takes LAB to that view.
for script in "$dir"/*-*.txt; do
	[ -f "$script" ] || continue
	name=$(basename "$script" .txt)
	render "$name" "${name%%-*}"
done
# One lab in the print theme.
"$cglab" --render lines --size 800x600 --script "$dir/lines.txt" --theme light \
	-o "$dir/lines-light.png"
echo "$dir/lines-light.png"
# The journal page of a short DDA line (Ctrl+P in the window), as PNG.
"$cglab" --render lines --size 800x600 --script "$dir/lines-journal.txt" \
	--journal "$dir/journal-page.png"
echo "$dir/journal-page.png"
# The first page of a class's Cohen-Sutherland sheet, as PNG (poppler's pdftoppm).
sheet=$(mktemp) || exit 1
"$cglab" --exercise-sheet cohen-sutherland --seeds 1-60 -o "$sheet" &&
	pdftoppm -r 100 -f 1 -l 1 -png -singlefile "$sheet" "$dir/exercise-sheet"
rm -f "$sheet"
echo "$dir/exercise-sheet.png"
