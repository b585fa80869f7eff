#!/bin/sh
# Usage: tools/pixel-bisect.sh OLD_COMMIT NEW_COMMIT [SCRATCH]
# Names every commit of OLD_COMMIT..NEW_COMMIT after which a picture of
# tools/same-pixels.sh changed, with the files that changed: which commit
# of a long range changed what users see.  It bisects all the pictures at
# once: a range whose two ends render the same is taken as unchanged
# (a picture changed and changed back inside it is not seen), one whose
# ends differ is split at its middle commit until the commit is found.
# Each commit visited is built in a scratch worktree (SCRATCH/tree, by
# default /tmp/pixel-bisect/tree, added detached and configured once) with
# make cglab, and its pictures' hashes are kept in SCRATCH/hashes/, so a
# second run builds only commits it has not seen.  The pictures are those
# of this tree's same-pixels.sh and doc/screenshots/ scripts.  A commit
# that does not build is skipped for the next one.  MAKEFLAGS passes -j.
set -u
[ $# -ge 2 ] || { echo "usage: $0 OLD_COMMIT NEW_COMMIT [SCRATCH]" >&2; exit 2; }
tools=$(cd "$(dirname "$0")" && pwd)
scratch=${3:-/tmp/pixel-bisect}
mkdir -p "$scratch/hashes" || exit 2
list=$scratch/commits
{ git rev-parse "$1" && git rev-list --reverse "$1..$2"; } >"$list" || exit 2
if [ ! -d "$scratch/tree" ]; then
	git worktree add --detach "$scratch/tree" "$1" >/dev/null &&
		(cd "$scratch/tree" && ./autogen.sh && ./configure) \
		>"$scratch/configure.log" 2>&1 ||
		{ echo "$0: configuring $scratch/tree failed" >&2; exit 2; }
fi

# hashes N: the hash file of the Nth commit of the list, built if needed.
hashes() {
	c=$(sed -n "${1}p" "$list")
	f=$scratch/hashes/$c
	if [ ! -f "$f" ]; then
		(cd "$scratch/tree" && git checkout -q --detach "$c" &&
			{ make cglab || make; }) >"$scratch/build.log" 2>&1 || {
			echo "$c: does not build (skipped)" >&2
			return 1
		}
		"$tools/same-pixels.sh" --hashes "$scratch/tree/cglab" >"$f.new" &&
			mv "$f.new" "$f" || return 1
	fi
	echo "$f"
}

# A work list of ranges "I J" whose ends differ, in commit numbers.
n=$(wc -l <"$list")
a=$(hashes 1) && b=$(hashes "$n") || exit 2
cmp -s "$a" "$b" && { echo "no picture differs"; exit 0; }
echo "1 $n" >"$scratch/ranges"
: >"$scratch/found"
while [ -s "$scratch/ranges" ]; do
	read -r i j <"$scratch/ranges"
	sed -i 1d "$scratch/ranges"
	if [ "$j" -eq $((i + 1)) ]; then
		c=$(sed -n "${j}p" "$list")
		files=$(diff "$(hashes "$i")" "$(hashes "$j")" |
			sed -n 's/^[<>] \([^ ]*\) .*/\1/p' | sort -u)
		printf '%s\t%s\t  %s files: %s\n' "$j" \
			"$(git log -1 --format='%h %s' "$c" | cut -c1-72)" \
			"$(echo "$files" | wc -l)" "$(echo "$files" | paste -s -d " " -)" \
			>>"$scratch/found"
		continue
	fi
	m=$(((i + j) / 2))
	until hm=$(hashes "$m"); do
		m=$((m + 1))
		[ "$m" -lt "$j" ] || {
			printf '%s\t%s..%s: no commit between them builds\n' "$j" \
				"$(sed -n "${i}p" "$list")" "$(sed -n "${j}p" "$list")" \
				>>"$scratch/found"
			continue 2
		}
	done
	cmp -s "$(hashes "$i")" "$hm" || echo "$i $m" >>"$scratch/ranges"
	cmp -s "$hm" "$(hashes "$j")" || echo "$m $j" >>"$scratch/ranges"
done
# The commits found, in the order of the history.
sort -n -s -k1,1 "$scratch/found" | cut -f2- | tr '\t' '\n'
