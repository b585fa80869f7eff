#!/bin/sh
# tools/pixel-bisect.sh finds every commit after which a picture changed:
# a repository of ten empty commits, c0..c9, whose pictures' hashes are
# given beforehand (so nothing is built), b.ppm changing at c2 and c.png at
# c6 and again at c7; c4, the first middle commit, has none, so its build is
# tried, fails, and c5 is taken instead.
. "$(dirname "$0")/harness.sh"
: "${top_srcdir:=.}"
command -v git >/dev/null || { echo "SKIP: no git"; exit 77; }
tool=$(cd "$top_srcdir/tools" && pwd)/pixel-bisect.sh
repo=$tmp/repo scratch=$tmp/scratch
mkdir -p "$repo" "$scratch/tree" "$scratch/hashes"
export GIT_CEILING_DIRECTORIES=$tmp GIT_CONFIG_NOSYSTEM=1 HOME=$tmp
cd "$repo" && git init -q . || exit 99
for k in 0 1 2 3 4 5 6 7 8 9; do
	git -c user.name=t -c user.email=t@t commit -q --allow-empty -m "c$k" || exit 99
	b=1 c=1
	[ "$k" -ge 2 ] && b=2
	[ "$k" -ge 6 ] && c=2
	[ "$k" -ge 7 ] && c=3
	[ "$k" -eq 4 ] ||
		printf 'a.ppm 1\nb.ppm %s\nc.png %s\n' "$b" "$c" >"$scratch/hashes/$(git rev-parse HEAD)"
done

if exits 0 "three changes found" "$tool" HEAD~9 HEAD "$scratch"; then
	sed 's/^[0-9a-f]\{7,\} //' "$tmp/out" >"$tmp/found"
	printf '%s\n' c2 '  1 files: b.ppm' c6 '  1 files: c.png' c7 '  1 files: c.png' >"$tmp/want"
	check "the changing commits in order, with their files" 'cmp -s "$tmp/found" "$tmp/want"'
	check "the commit that does not build is named" 'grep -q ": does not build (skipped)" "$tmp/err"'
fi
if exits 0 "a range with equal ends" "$tool" HEAD~9 HEAD~8 "$scratch"; then
	check "a range with equal ends changes nothing" 'grep -qx "no picture differs" "$tmp/out"'
fi

summary
