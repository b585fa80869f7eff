#!/bin/sh
# The include graph of src/ and include/ follows the design's layers
# (DESIGN.md): data flows one way, down the list, and nothing includes
# upward.  Every #include of every source file is read and its edge checked
# against the one table below; a lab's private folder (src/labs/NAME/) is
# for that lab alone, only the X code includes <X11/...>, and no two
# modules use each other (X.c including Y.h while Y.c includes X.h, or a
# longer ring), in any layer.  A header of CALLERS_ONLY is included by the
# files that call it and by no header, which would show it to every file
# including that header.  The checker
# proves itself first on a small tree with planted upward includes.
. "$(dirname "$0")/harness.sh"
: "${top_srcdir:=.}"

# LAYER: the layers it may include besides itself.  ui may see the lab
# contract (labs/lab.h: the abstract events its widgets react to) and no
# other lab file.  main is the one file that chooses a frontend.
RULES='
core:
ui: core labs/lab.h
labs: core ui
app: core ui labs
headless: core ui labs app
x11: core ui labs app xlib
main: core ui labs app headless x11 check
xlib: core
graphics: core xlib
check: core ui graphics/modetable.h
'
X11_LAYERS='x11 xlib graphics'
# The rasterizer: imm.h and pipeline.h show their users only the state
# they keep (cglab/raster_state.h), and the Primitives lab, which draws
# with the rasterizer itself, includes it where it does.
CALLERS_ONLY='cglab/raster.h'

# check_tree ROOT: prints every edge ROOT's sources have that RULES do not
# allow, then "read N includes in LAYER..." for the layers seen; exits 1 on
# any disallowed edge.
check_tree() {
	(cd "$1" && find src include -type f \( -name '*.c' -o -name '*.h' -o -name '*.inc' \) |
		LC_ALL=C sort | xargs awk -v rules="$RULES" -v xlayers="$X11_LAYERS" -v callers_only="$CALLERS_ONLY" '
	function layer(path,   p) {
		if (path ~ /^include\/cglab\// || path ~ /^src\/core\//) return "core"
		if (path == "src/main.c") return "main"
		if (path ~ /^src\/[^\/]+\//) { p = path; sub(/^src\//, "", p); sub(/\/.*/, "", p); return p }
		return ""
	}
	# A module: a .c file and its header, named without the extension
	# (include/cglab/X.h and src/core/X.c are core/X).
	function module(path) {
		sub(/^include\/cglab\//, "core/", path); sub(/^cglab\//, "core/", path)
		sub(/^src\//, "", path); sub(/\.[a-z]+$/, "", path)
		return path
	}
	# cycle_from(m): a module cycle through m as "m -> ... -> m", or "".
	function cycle_from(m, path,   k, to, found) {
		state[m] = 1
		for (k = 1; k <= nout[m]; k++) {
			to = out[m, k]
			if (state[to] == 1)
				return path " -> " to
			if (!state[to] && (found = cycle_from(to, path " -> " to)) != "")
				return found
		}
		state[m] = 2
		return ""
	}
	BEGIN {
		n = split(rules, line, "\n")
		for (i = 1; i <= n; i++) {
			if (line[i] == "") continue
			split(line[i], f, ":"); name = f[1]; known[name] = 1
			m = split(f[2], to, " ")
			allowed[name] = f[2]
			for (j = 1; j <= m; j++) may[name, to[j]] = 1
		}
		n = split(xlayers, to, " ")
		for (j = 1; j <= n; j++) xok[to[j]] = 1
		n = split(callers_only, to, " ")
		for (j = 1; j <= n; j++) only_callers[to[j]] = 1
		bad = 0
	}
	FNR == 1 { from = layer(FILENAME)
		if (!(from in known)) { print FILENAME ": in no layer of the table"; bad = 1 } }
	/^[ \t]*#[ \t]*include[ \t]*[<"]/ {
		target = $0
		sub(/^[ \t]*#[ \t]*include[ \t]*/, "", target)
		quote = substr(target, 1, 1)
		target = substr(target, 2); sub(/[">].*/, "", target)
		if (quote == "<") {
			if (target ~ /^X11\// && !(from in xok)) {
				print FILENAME ":" FNR ": " from " includes <" target ">: only " xlayers " include X"
				bad = 1
			}
			next
		}
		read[from]++
		if (target == "config.h") next
		# A bare name is the neighbour of the including file (a quoted
		# include looks there first in C), as the installed headers name
		# each other.
		if (target !~ /\//) {
			d = FILENAME; sub(/\/[^\/]*$/, "", d)
			sub(/^include\//, "", d); sub(/^src\//, "", d)
			target = d "/" target
		}
		mf = module(FILENAME); mt = module(target)
		# Between implementations: X.c using Y while Y.c uses X is a
		# cycle, which no module may have.
		if (FILENAME ~ /\.c$/ && mf != mt &&
		    !((mf, mt) in edge)) {
			edge[mf, mt] = 1
			out[mf, ++nout[mf]] = mt
			mods[mf] = 1
		}
		if (target ~ /^cglab\//) to_layer = "core"
		else { to_layer = target; sub(/\/.*/, "", to_layer) }
		if (!(to_layer in known) || to_layer == "main") {
			print FILENAME ":" FNR ": includes \"" target "\", which is in no layer"; bad = 1; next
		}
		if (to_layer != from && !may[from, to_layer] && !may[from, target]) {
			print FILENAME ":" FNR ": " from " includes \"" target "\" (" to_layer "): " \
				from " may include only" (allowed[from] == "" ? " itself" : allowed[from])
			bad = 1
		}
		if (FILENAME ~ /\.h$/ && (target in only_callers)) {
			print FILENAME ":" FNR ": a header includes \"" target "\": only the files that call it may"
			bad = 1
		}
		# A lab s private folder labs/NAME/: only labs/NAME.c and the folder itself.
		if (target ~ /^labs\/[^\/]+\//) {
			owner = target; sub(/^labs\//, "", owner); sub(/\/.*/, "", owner)
			if (FILENAME != "src/labs/" owner ".c" && index(FILENAME, "src/labs/" owner "/") != 1) {
				print FILENAME ":" FNR ": includes \"" target "\", private to the " owner " lab"
				bad = 1
			}
		}
	}
	END {
		for (m in mods)
			if (!state[m] && (c = cycle_from(m, m)) != "") {
				print "modules include each other: " c
				bad = 1
				break
			}
		s = ""
		for (l in read) s = s " " l "=" read[l]
		print "read includes:" s
		exit bad
	}')
}

work=$tmp/tree

# The checker first, on a tree with planted faults: each must be named.
# (src/core/font.c and textlog.c including each other is a module cycle.)
mkdir -p "$work/src/core" "$work/src/labs/fill" "$work/src/app" "$work/src/ui" "$work/include/cglab"
printf '#include "cglab/canvas.h"\n#include "app/app.h"\n' >"$work/src/core/canvas.c"
printf '#include "cglab/textlog.h"\n' >"$work/src/core/font.c"
printf '#include "cglab/font.h"\n' >"$work/src/core/textlog.c"
printf '#include "ui/plane.h"\n#include "labs/fill/lastfill.h"\n' >"$work/src/labs/lines.c"
printf '#include "labs/fill/lastfill.h"\n' >"$work/src/labs/fill.c"
printf '#include "labs/lab.h"\n#include <X11/Xlib.h>\n' >"$work/src/ui/zoom.c"
printf '#include "ui/zoom.h"\n#include "labs/lab.h"\n' >"$work/src/app/app.c"
mkdir -p "$work/src/graphics" # a bare name is its neighbour: no fault
printf '#include "bgicolors.h"\n' >"$work/src/graphics/conio.h"
printf '#include "raster.h"\n' >"$work/include/cglab/imm.h"
printf '#include "cglab/raster.h"\n' >"$work/src/core/imm.c"
out=$(check_tree "$work")
status=$?
for want in 'src/core/canvas.c:2: core includes "app/app.h"' \
	'src/labs/lines.c:2: includes "labs/fill/lastfill.h", private to the fill lab' \
	'src/ui/zoom.c:2: ui includes <X11/Xlib.h>' \
	'include/cglab/imm.h:1: a header includes "cglab/raster.h"' \
	'modules include each other: core/'; do
	check "the checker names the planted fault: $want" 'printf "%s\n" "$out" | grep -qF "$want"'
done
if [ "$status" -ne 0 ] && [ "$(printf '%s\n' "$out" | grep -c '^src/\|^include/\|^modules')" -eq 5 ]; then
	ok "the planted tree fails with its five faults and no other"
else
	bad "the planted tree gave status $status and:"
	printf '%s\n' "$out"
fi

# Then the real tree: no disallowed edge, and every layer read.
out=$(check_tree "$top_srcdir")
status=$?
printf '%s\n' "$out"
check "every include follows the layers" '[ "$status" -eq 0 ]'
for l in core ui labs app headless x11 main xlib graphics check; do
	check "includes of layer $l were read" 'printf "%s\n" "$out" | grep -q "^read includes:.* $l=[1-9]"'
done
summary
