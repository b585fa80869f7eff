#!/bin/sh
# cglab --check names the files of a batch that are the same program
# (src/check/copies.h): a Turbo C DDA copied with its variables renamed,
# its layout, comments and BGI path changed (tests/check/copies/); a
# Bresenham copied into C++ on a few long lines with new names and other
# headers; a third copy, made here, whose name needs quoting in CSV and
# holds an ESC, which no format may write as it is; and line_tie.c, line_ok.c with >= made > (nearly the
# same: one token apart).  Other submissions of the same algorithms
# (line_dda.c, line_cpp.cpp, line_noswap.c) are named as copies of none.
# Every format says it: the text, the CSV's same_as column and the JSON's
# same_as array.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
cglab=$CGLAB
srcdir=${top_srcdir:-.}
dir="$srcdir/tests/check"

CGLAB_GRAPHICS_CFLAGS="-I$srcdir/src/graphics"
export CGLAB_GRAPHICS_CFLAGS

# The third copy: line_ok.c with every run of blanks one space, p renamed err.
odd="$tmp/o'k, \"copy\"$(printf '\033').c"
odd_shown="$tmp/o'k, \"copy\"\\x1b.c" # as the text and CSV write it (escape.h)
tr -s ' \t' '  ' <"$dir/line_ok.c" | sed 's/\bp\b/err/g' >"$odd"
cmp -s "$odd" "$dir/line_ok.c" && bad "the made copy is the original itself"
turbo="$dir/line_turboc.c"
turbo_copy="$dir/copies/turboc_copy.c"
ok_c="$dir/line_ok.c"
ok_copy="$dir/copies/ok_copy.cpp"
tie="$dir/line_tie.c"
set -- "$turbo" "$ok_c" "$dir/line_dda.c" "$turbo_copy" "$dir/line_cpp.cpp" "$ok_copy" \
	"$tie" "$odd" "$dir/line_noswap.c"
for format in csv json text; do
	"$cglab" --check line "$@" --format $format --seed 3 -j 2 >"$tmp/out.$format" 2>"$tmp/err.$format"
	status=$?
	[ "$status" -eq 0 ] && ok "$format: every file passes (status 0)" ||
		bad "$format: status $status: $(cat "$tmp/err.$format")"
done

# CSV: same_as is the last column, the others of the group in batch order.
same_as() { # the same_as field of FILE's row, unquoted, as Python's csv reads it
	python3 -c '
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
col = rows[0].index("same_as")
print([r[col] for r in rows[1:] if r[0] == sys.argv[2]][0])
' "$tmp/out.csv" "$1"
}
expect_same() { # expect_same FILE WANTED WHAT
	got=$(same_as "$1")
	[ "$got" = "$2" ] && ok "csv: $3" || bad "csv: $3: wanted '$2', got '$got'"
}
[ "$(head -n 1 "$tmp/out.csv" | sed 's/.*,//')" = same_as ] && ok "csv: the header ends with same_as" ||
	bad "csv header: $(head -n 1 "$tmp/out.csv")"
expect_same "$turbo" "$turbo_copy" "the Turbo C DDA names its renamed, reformatted copy"
expect_same "$turbo_copy" "$turbo" "the copy names the original"
expect_same "$ok_c" "$ok_copy; $tie (1 token apart); $odd_shown" \
	"the Bresenham names its C++ copy, the respaced one and the nearly same one"
expect_same "$odd_shown" "$ok_c; $ok_copy; $tie (1 token apart)" \
	"a name with a comma, quotes and ESC, read back by a CSV reader"
expect_same "$tie" "$ok_c (1 token apart); $ok_copy (1 token apart); $odd_shown (1 token apart)" \
	"p > 0 for p >= 0: nearly the same, one token apart"
for honest in line_dda.c line_cpp.cpp line_noswap.c; do
	expect_same "$dir/$honest" "" "$honest, another program, is a copy of none"
done
[ "$(wc -l <"$tmp/out.csv")" -eq 10 ] && ok "csv: a header and nine rows" ||
	bad "csv: $(cat "$tmp/out.csv")"

# JSON: the same groups, as arrays of names.
python3 - "$tmp/out.json" "$turbo" "$turbo_copy" "$ok_c" "$ok_copy" "$odd" "$tie" >"$tmp/json.check" 2>&1 <<'PY'
import json, sys
path, turbo, turbo_copy, ok_c, ok_copy, odd, tie = sys.argv[1:]
same = {o["file"]: [(c["file"], c["same"], c["apart"]) for c in o["same_as"]]
        for o in json.load(open(path))}
near = (tie, False, 1)
want = {turbo: [(turbo_copy, True, 0)], turbo_copy: [(turbo, True, 0)],
        ok_c: [(ok_copy, True, 0), near, (odd, True, 0)],
        ok_copy: [(ok_c, True, 0), near, (odd, True, 0)],
        odd: [(ok_c, True, 0), (ok_copy, True, 0), near],
        tie: [(ok_c, False, 1), (ok_copy, False, 1), (odd, False, 1)]}
bad = [(f, same[f], want.get(f, [])) for f in same if same[f] != want.get(f, [])]
print(bad or "ok")
sys.exit(1 if bad or len(same) != 9 else 0)
PY
[ $? -eq 0 ] && ok "json: same_as arrays name the same groups" || bad "json: $(cat "$tmp/json.check")"

# Text: a line for each file of a group, none for the others.
grep -Fqx "$turbo: same program as $turbo_copy (the same tokens, layout, comments, names and strings set aside: was it copied?)" \
	"$tmp/out.text" && ok "text: the original's line names its copy" || bad "text: $(cat "$tmp/out.text")"
grep -Fqx "$tie: nearly the same program as $ok_c (1 token apart), $ok_copy (1 token apart), $odd_shown (1 token apart) (a few tokens added or removed, names set aside: was it copied?)" \
	"$tmp/out.text" && ok "text: the nearly same one's line" || bad "text: $(grep "^$tie" "$tmp/out.text")"
[ "$(grep -c ': same program as ' "$tmp/out.text")" -eq 5 ] && ok "text: five files are named copies" ||
	bad "text: $(grep ': same program as ' "$tmp/out.text")"
grep -q "^$dir/line_dda.c: same program" "$tmp/out.text" && bad "text: line_dda.c called a copy" ||
	ok "text: line_dda.c is named a copy of none"

grep -q "$(printf '\033')" "$tmp/out.text" "$tmp/out.csv" && bad "an ESC reached the text or the CSV" ||
	ok "no ESC in the text or the CSV"

# One file alone has no one to copy.
"$cglab" --check line "$turbo_copy" --format csv --seed 3 >"$tmp/alone.csv" 2>&1
[ "$(sed -n 2p "$tmp/alone.csv" | sed 's/.*,//')" = "" ] && ok "a file checked alone: same_as empty" ||
	bad "alone: $(cat "$tmp/alone.csv")"

summary
