#!/bin/sh
# The installed headers, the manual page and the lab-program corpus agree:
#   - every function the headers declare (tools/api-symbols.sh; a cglab_X
#     behind a `#define X(` macro counts as X) has its declaration in
#     cglab-graphics.3.in's FUNCTIONS section, and every function declared
#     there is in a header;
#   - every one is called by a program of the corpus that a test runs and
#     asserts (tests/bgi/, tests/graphics_*.c, examples/, and --check's
#     driver for its cglab_putpixel_hook), so a function
#     removed from the library breaks the build of that test.
#   - every one has its line in tests/api-effects.txt, the inventory of
#     the test that asserts its effect: the test exists, the program it
#     names calls the function, and the test's file runs that program
#     (names it in quotes; --check's suites run its driver through cglab).
# The checker proves itself first: a manual page missing setactivepage and
# a header declaring an undocumented function must both be reported, and
# so must an inventory missing a function, naming a test that does not
# exist or a program that does not call its function.
. "$(dirname "$0")/harness.sh"
: "${top_srcdir:=.}"
s=$top_srcdir
HEADERS="$s/src/graphics/graphics.h $s/src/graphics/conio.h $s/src/graphics/dos.h \
$s/src/graphics/process.h $s/src/graphics/windows.h $s/src/graphics/bgicolors.h"

# The headers' functions, a name a line, macros' names for their cglab_ functions.
header_functions() {
	sh "$s/tools/api-symbols.sh" "$@" | while read -r f; do
		case $f in
		cglab_*)
			m=${f#cglab_}
			if cat "$@" | grep -q "^#define $m(.*$f"; then echo "$m"; else echo "$f"; fi ;;
		*) echo "$f" ;;
		esac
	done | LC_ALL=C sort -u
}

# The functions a manual page declares in FUNCTIONS: on a .B, .BI or .BR
# line, a return type then the name and its parenthesis.
man_functions() {
	sed -n '/^\.SH FUNCTIONS/,/^\.SH /p' "$1" | grep '^\.\(B\|BI\|BR\) ' | tr -d '"' |
		grep -oE '(^|[^A-Za-z0-9_])(void|int|unsigned|long|char|SHORT|struct [a-z_]+) *\**[A-Za-z_][A-Za-z0-9_]*\(' |
		sed -E 's/.*[ *]([A-Za-z_][A-Za-z0-9_]*)\($/\1/' | LC_ALL=C sort -u
}

# compare HEADER_LIST MAN_LIST: prints each difference, false if there is one.
compare() {
	differ=0
	for f in $(LC_ALL=C comm -23 "$1" "$2"); do
		echo "$f: declared in a header, not in cglab-graphics(3)'s FUNCTIONS"; differ=1
	done
	for f in $(LC_ALL=C comm -13 "$1" "$2"); do
		echo "$f: in cglab-graphics(3)'s FUNCTIONS, declared in no header"; differ=1
	done
	return $differ
}

# check_effects INVENTORY HEADER_LIST: prints each line of the inventory
# that does not hold and each function without one, false if there is one.
check_effects() {
	grep -v '^#' "$1" | while read -r f t p rest; do
		file=${t%%:*}
		case $t in
		none) [ -n "$rest" ] || echo "$f: no effect, and no reason given" ;;
		*:*)	grep -q "^START_TEST(${t#*:})" "$s/$file" 2>/dev/null ||
				echo "$f: no test ${t#*:} in $file" ;;
		*) [ -f "$s/$t" ] || echo "$f: no test $t" ;;
		esac
		grep -q "\\b$f *(" "$s/$p" 2>/dev/null || echo "$f: not called by $p"
		case $t in
		none | */test_check*) ;; # src/check/driver.c: cglab --check runs it
		*) prog=$(basename "$p"); prog=${prog%.*}
			grep -q "\"$prog\"\|/$prog\"" "$s/$file" || echo "$f: $file does not run $p" ;;
		esac
	done >"$tmp/effects-problems"
	grep -v '^#' "$1" | awk '{print $1}' | LC_ALL=C sort >"$tmp/effects-names"
	for f in $(LC_ALL=C comm -23 "$2" "$tmp/effects-names"); do
		echo "$f: no line in tests/api-effects.txt"
	done >>"$tmp/effects-problems"
	for f in $(LC_ALL=C uniq -d "$tmp/effects-names"); do
		echo "$f: two lines in tests/api-effects.txt"
	done >>"$tmp/effects-problems"
	for f in $(LC_ALL=C comm -13 "$2" "$tmp/effects-names"); do
		echo "$f: in tests/api-effects.txt, declared in no header"
	done >>"$tmp/effects-problems"
	cat "$tmp/effects-problems"
	[ ! -s "$tmp/effects-problems" ]
}

# The checker first, on planted faults.
header_functions $HEADERS >"$tmp/h"
grep -v 'setactivepage' "$s/cglab-graphics.3.in" >"$tmp/man"
man_functions "$tmp/man" >"$tmp/m"
check "the checker finds setactivepage taken out of the page" \
	'compare "$tmp/h" "$tmp/m" | grep -q "^setactivepage: declared in a header"'
cp "$s/src/graphics/graphics.h" "$tmp/extra.h"
echo 'void undocumented_call(int x);' >>"$tmp/extra.h"
header_functions "$tmp/extra.h" >"$tmp/h2"
man_functions "$s/cglab-graphics.3.in" >"$tmp/m2"
check "the checker finds a function missing from the page" \
	'compare "$tmp/h2" "$tmp/m2" | grep -q "^undocumented_call: declared in a header"'

grep -v '^sound ' "$s/tests/api-effects.txt" |
	sed 's/:test_fill_patterns /:test_no_such_test /; s/^arc \([^ ]*\) [^ ]*/arc \1 tests\/bgi\/menu.c/' \
	>"$tmp/effects"
check_effects "$tmp/effects" "$tmp/h" >"$tmp/effects-out"
for want in 'sound: no line' 'no test test_no_such_test in tests/test_bgi.c' 'arc: not called by tests/bgi/menu.c'; do
	check "the inventory's checker finds '$want'" 'grep -q "$want" "$tmp/effects-out"'
done

# The real headers and page.
man_functions "$s/cglab-graphics.3.in" >"$tmp/m"
n=$(wc -l <"$tmp/h")
check "the $n functions of the headers are the manual page's" 'compare "$tmp/h" "$tmp/m"'

# Every function called by a program of the corpus.
CORPUS=$(ls "$s"/tests/bgi/*.c "$s"/tests/bgi/*.cc "$s"/tests/graphics_*.c "$s"/examples/*.c \
	"$s"/src/check/driver.c)
missing=
for f in $(cat "$tmp/h"); do
	grep -q "\\b$f *(" $CORPUS || missing="$missing $f"
done
check "every one is called by a lab program a test runs${missing:+ (not:$missing)}" '[ -z "$missing" ]'

check "each of the $n functions has the test of its effect in tests/api-effects.txt" \
	'check_effects "$s/tests/api-effects.txt" "$tmp/h"'
summary
