#!/bin/sh
# What cglab --check writes and how it runs its files, beyond the verdicts:
# a submission's file name and the compiler's quotes of its lines reach
# the teacher's terminal with every control byte escaped, CSV quotes CR,
# JSON is valid UTF-8; every file is reported even when cglab starts with
# SIGCHLD ignored; the build tree's headers are found beside ./cglab and
# the installed ones under the configured includedir; under --unsafe a
# program can signal only itself; with -j a report another hand wrote into
# is refused; a source holding a NUL is refused at its line.  Prints "N
# passed, N failed".
. "$(dirname "$0")/harness.sh"
srcdir=${top_srcdir:-.}
builddir=${top_builddir:-.}
dir="$srcdir/tests/check"
unset CGLAB_GRAPHICS_CFLAGS

subs="$tmp/subs"
mkdir "$subs"
esc=$(printf '\033')
bad_name=$(printf 'title\033]0;owned\007.c')
cr_name=$(printf 'cr\rrow\377.c')
printf '#include <graphics.h>\nvoid draw_line(int a, int b, int c, int d)\n{ char *s = "\033[2J\302\233"; oops }\n' \
	>"$subs/$bad_name"
cp "$dir/line_ok.c" "$subs/$cr_name"

# The terminal: no ESC or C1 byte in either stream, the names and the quoted line escaped.
"$CGLAB" --check line "$subs"/* --seed 0 >"$tmp/text" 2>"$tmp/text.err"
if grep -q "$esc" "$tmp/text" "$tmp/text.err" || LC_ALL=C grep -q "$(printf '\302\233')" "$tmp/text.err"; then
	bad "a control byte reached the terminal: $(od -c "$tmp/text.err" | head -5)"
else
	ok "no control byte in the text report"
fi
grep -qF 'title\x1b]0;owned\x07.c does not compile:' "$tmp/text.err" &&
	ok "the file name's controls are written as \\xHH" || bad "text: $(cat "$tmp/text.err")"
grep -qF 'cr\x0drow\xff.c: PASS 48/48 cases' "$tmp/text" &&
	ok "CR and a byte that is not UTF-8 in a name are written as \\xHH" || bad "text: $(cat "$tmp/text")"

# CSV: the CR is inside quotes (and a space), the controls escaped; one line a file.
"$CGLAB" --check line "$subs"/* --seed 0 --format csv >"$tmp/csv" 2>/dev/null
lines=$(wc -l <"$tmp/csv")
check "CSV: a header and two rows ($lines lines)" '[ "$lines" -eq 3 ] && ! grep -q "$esc" "$tmp/csv"'
grep -qF "\"$subs/cr row\\xff.c\",48,48," "$tmp/csv" && ok "CSV quotes the field holding CR" ||
	bad "CSV: $(cat -A "$tmp/csv")"
python3 - "$tmp/csv" <<'PY' && ok "CSV reads back as two rows of the header's width" || bad "CSV does not parse"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="", encoding="utf-8")))
sys.exit(not (len(rows) == 3 and all(len(r) == len(rows[0]) for r in rows)))
PY

# JSON: valid UTF-8 (strict), both file names as written, the bad byte as U+FFFD.
"$CGLAB" --check line "$subs"/* --seed 0 --format json >"$tmp/json" 2>/dev/null
python3 - "$tmp/json" "$subs" <<'PY' && ok "JSON is valid UTF-8 and names both files" || bad "JSON: $(cat "$tmp/json")"
import json, sys
files = [o["file"] for o in json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))]
sub = sys.argv[2]
sys.exit(files != [sub + "/cr\rrow\ufffd.c", sub + "/title\x1b]0;owned\x07.c"])
PY

# SIGCHLD ignored by whatever started cglab: every file is still checked and reported.
python3 -c '
import os, signal, sys
signal.signal(signal.SIGCHLD, signal.SIG_IGN)
os.execv(sys.argv[1], sys.argv[1:])' "$CGLAB" --check line "$dir/line_ok.c" "$dir/line_dda.c" \
	"$dir/line_crash.c" -j 2 --seed 0 --format csv >"$tmp/sigchld" 2>&1
status=$?
cut -d, -f1-3 "$tmp/sigchld" | sed 1d >"$tmp/sigchld.rows"
printf '%s\n' "$dir/line_ok.c,48,48" "$dir/line_dda.c,48,48" "$dir/line_crash.c,13,48" >"$tmp/sigchld.want"
if [ "$status" -eq 1 ] && cmp -s "$tmp/sigchld.rows" "$tmp/sigchld.want"; then
	ok "with SIGCHLD ignored, -j 2 reports every file as when it is not"
else
	bad "with SIGCHLD ignored (status $status): $(cat "$tmp/sigchld")"
fi

# The headers: the build tree's copy beside ./cglab, CGLAB_GRAPHICS_CFLAGS unset.
"$CGLAB" --check line "$dir/line_ok.c" --seed 0 >"$tmp/tree" 2>&1 &&
	grep -qx "PASS 48/48 cases" "$tmp/tree" && ok "the build tree's ./cglab finds its headers" ||
	bad "the build tree's headers: $(cat "$tmp/tree")"
# Installed: the program alone, away from the build tree, finds $(includedir)/cglab.
# The install goes to a DESTDIR, which a mount namespace (root only) shows at $(includedir).
mkdir "$tmp/bin"
cp "$CGLAB" "$tmp/bin/cglab"
# The configured $(includedir), ${prefix} and all, as the shell expands it.
prefix=$(sed -n 's/^prefix = //p' "$builddir/Makefile")
includedir=$(sed -n 's/^includedir = //p' "$builddir/Makefile")
eval "includedir=$includedir"
if [ ! -e "$includedir/cglab/graphics.h" ]; then
	"$tmp/bin/cglab" --check line "$dir/line_ok.c" --seed 0 >"$tmp/installed" 2>&1
	grep -qF "cannot find graphics.h: not installed ($includedir/cglab)" "$tmp/installed" &&
		ok "without its headers installed, the program names $includedir/cglab" ||
		bad "not installed: $(cat "$tmp/installed")"
fi
if [ "$(id -u)" -eq 0 ] && [ -d "$includedir" ] && unshare --mount true 2>/dev/null; then
	${MAKE:-make} -s -C "$builddir" install-cglabincludeHEADERS DESTDIR="$tmp/root" >/dev/null 2>&1
	unshare --mount sh -c 'mount --bind "$1" "$2" && exec "$3" --check line "$4" --seed 0' sh \
		"$tmp/root$includedir" "$includedir" "$tmp/bin/cglab" "$dir/line_ok.c" >"$tmp/installed" 2>&1
	grep -qx "PASS 48/48 cases" "$tmp/installed" && ok "installed, the program finds $includedir/cglab" ||
		bad "installed: $(cat "$tmp/installed")"
else
	echo "note: not root: the installed headers' lookup is checked by its message only"
fi

# --unsafe: no PID namespace, so the filter lets the program signal only itself.
cat "$dir/attacks/line.h" "$dir/attacks/stop.c" >"$tmp/stop.c"
timeout 60 "$CGLAB" --check line "$tmp/stop.c" --unsafe --seed 0 >"$tmp/unsafe" 2>&1
status=$?
[ "$status" -eq 0 ] && grep -q "PASS 48/48 cases" "$tmp/unsafe" &&
	ok "--unsafe: kill(getppid(), SIGSTOP) is refused" || bad "--unsafe stop (status $status): $(cat "$tmp/unsafe")"
printf '#include <graphics.h>\n#include <stdlib.h>\nvoid draw_line(int a, int b, int c, int d) { putpixel(a, b, 1); abort(); }\n' >"$tmp/abort.c"
"$CGLAB" --check line "$tmp/abort.c" --unsafe --seed 0 >"$tmp/abort" 2>&1
grep -q "crashed (SIGABRT) at step 1" "$tmp/abort" && ok "--unsafe: abort() still signals itself" ||
	bad "--unsafe abort: $(cat "$tmp/abort")"

# -j: a report file is copied only if it is cglab's (at most 256 KiB, no
# control byte but tab and newline).  Under --unsafe a program reaches the
# scratch directory: one appends 300 KiB to its file's report, one writes a
# forged verdict with terminal controls and NULs past its end; each file is
# reported as not checked, saying why, and the file after it as ever.
for forge in huge garbage; do
	"$CGLAB" --check line "$dir/line_report_$forge.c" "$dir/line_ok.c" -j 2 --unsafe --seed 0 \
		>"$tmp/forge" 2>"$tmp/forge.err"
	status=$?
	size=$(cat "$tmp/forge" "$tmp/forge.err" | wc -c)
	case $forge in
	huge) why="its report is larger than any cglab writes (over 256 KiB): something else wrote into it" ;;
	*) why="its report holds the byte 0x00 (at " ;;
	esac
	if [ "$status" -eq 2 ] && [ "$size" -lt 4000 ] && grep -qF "$why" "$tmp/forge" "$tmp/forge.err" &&
		grep -qF "$dir/line_ok.c: PASS 48/48 cases" "$tmp/forge" && ! grep -q "$esc" "$tmp/forge" &&
		! grep -q "line_report_$forge.c: PASS" "$tmp/forge"; then
		ok "-j: a $forge report written into by the program is refused, saying why"
	else
		bad "-j, a $forge report (status $status, $size bytes): $(head -c 2000 "$tmp/forge" "$tmp/forge.err" | od -c | head -20)"
	fi
done
# In the sandbox the scratch directory is out of their reach: both pass.
"$CGLAB" --check line "$dir/line_report_huge.c" "$dir/line_report_garbage.c" -j 2 --seed 0 \
	>"$tmp/forge" 2>&1
status=$?
[ "$status" -eq 0 ] && [ "$(grep -c ': PASS 48/48 cases$' "$tmp/forge")" -eq 2 ] &&
	ok "-j in the sandbox: neither reaches its report" || bad "-j sandboxed (status $status): $(cat "$tmp/forge")"
# A source holding a NUL byte is refused at its line, not compiled as another text.
printf '#include <graphics.h>\nvoid draw_line(int a, int b, int c, int d)\n{ putpixel(a, b, 1);\0 }\n' \
	>"$tmp/nul.c"
"$CGLAB" --check line "$tmp/nul.c" --seed 0 >"$tmp/nul" 2>&1
status=$?
[ "$status" -eq 2 ] && grep -qF "$tmp/nul.c:3: a NUL byte: a C source is text" "$tmp/nul" &&
	ok "a NUL in the source is an error naming its line" || bad "a NUL in the source (status $status): $(cat "$tmp/nul")"

summary
