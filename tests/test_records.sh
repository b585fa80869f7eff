#!/bin/sh
# Lab records from the command line: the output format chosen by -o's name
# or --format, PNG that is reproducible and says where it came from, and
# Ctrl+S's saved pictures.  Prints "N passed, N failed".
. "$(dirname "$0")/harness.sh"
case $CGLAB in /*) ;; *) CGLAB=$(pwd)/$CGLAB ;; esac

# The first bytes of a file, as text: "PNG" or "P6".
magic() {
	case $(head -c 4 "$1") in
	"$(printf '\211PNG')") echo PNG ;;
	P6*) echo P6 ;;
	*) echo other ;;
	esac
}

printf 'click 1 100 100\nclick 1 300 200\n' >"$tmp/s.txt"
"$CGLAB" --render lines --script "$tmp/s.txt" -o "$tmp/a.png" || bad "render to a.png"
"$CGLAB" --render lines --script "$tmp/s.txt" -o "$tmp/b.png" || bad "render to b.png"
"$CGLAB" --render lines --script "$tmp/s.txt" -o "$tmp/a.ppm" || bad "render to a.ppm"
"$CGLAB" --render lines --script "$tmp/s.txt" --format ppm -o "$tmp/c.png" || bad "--format ppm"
"$CGLAB" --render lines --script "$tmp/s.txt" --format PNG -o "$tmp/c.ppm" || bad "--format PNG"
"$CGLAB" --render lines --script "$tmp/s.txt" -o - >"$tmp/stdout" || bad "render to -"
"$CGLAB" --render lines --script "$tmp/s.txt" -o "$tmp/noext" || bad "render to noext"

check "-o x.png writes PNG" '[ "$(magic "$tmp/a.png")" = PNG ]'
check "-o x.ppm writes PPM" '[ "$(magic "$tmp/a.ppm")" = P6 ]'
check "--format ppm wins over .png" '[ "$(magic "$tmp/c.png")" = P6 ]'
check "--format png wins over .ppm" '[ "$(magic "$tmp/c.ppm")" = PNG ]'
check "-o - writes PNG to standard output" '[ "$(magic "$tmp/stdout")" = PNG ]'
check "a name without extension gets PNG" '[ "$(magic "$tmp/noext")" = PNG ]'
check "two renders are byte-identical" 'cmp -s "$tmp/a.png" "$tmp/b.png"'
check "standard output has the same bytes as the file" 'cmp -s "$tmp/a.png" "$tmp/stdout"'
check "no tIME chunk" '! grep -q tIME "$tmp/a.png"'
# The tEXt chunks: keyword, NUL, text (PNG 1.2, 11.3.4.3).
texts=$(tr '\0' '=' <"$tmp/a.png")
case $texts in *"tEXtLab=lines"*) ok "tEXt Lab";; *) bad "no tEXt Lab=lines";; esac
case $texts in *"tEXtSoftware=cglab "[0-9]*) ok "tEXt Software";; *) bad "no tEXt Software";; esac
case $texts in *"tEXtScript=click 1 100 100"*) ok "tEXt Script";; *) bad "no tEXt Script";; esac
"$CGLAB" --render lines --format jpeg -o "$tmp/j" 2>"$tmp/err"
st=$?
check "--format jpeg: status 2 and a message" \
	'[ $st -eq 2 ] && grep -q "bad --format .jpeg.: expected png or ppm" "$tmp/err"'
"$CGLAB" --format png 2>/dev/null
st=$?
check "--format without --render: status 2" '[ $st -eq 2 ]'

"$CGLAB" --render lines --record "$tmp/r.txt" -o "$tmp/r.png" 2>/dev/null
st=$?
check "--record with --render: status 2, nothing recorded" '[ $st -eq 2 ] && [ ! -e "$tmp/r.txt" ]'

"$CGLAB" --render lines --theme light -o "$tmp/light.png" || bad "--theme light"
"$CGLAB" --render lines --theme dark -o "$tmp/dark.png" || bad "--theme dark"
"$CGLAB" --render lines -o "$tmp/default.png" || bad "the default theme"
check "--theme dark is the default" 'cmp -s "$tmp/dark.png" "$tmp/default.png"'
check "--theme light writes another picture" '! cmp -s "$tmp/light.png" "$tmp/dark.png"'
"$CGLAB" --render lines --theme blue -o "$tmp/blue.png" 2>"$tmp/err"
st=$?
check "--theme blue: status 2 and a message" \
	'[ $st -eq 2 ] && grep -q "bad --theme .blue.: expected dark or light" "$tmp/err"'

# --frames: numbered PNGs the same way, or PPMs for a .ppm pattern.
"$CGLAB" --render anim --size 160x120 --frames 3 -o "$tmp/f-%d.png" || bad "--frames to PNG"
check "--frames writes numbered PNGs" \
	'[ "$(magic "$tmp/f-0.png")" = PNG ] && [ "$(magic "$tmp/f-2.png")" = PNG ]'
check "the frames differ" '! cmp -s "$tmp/f-0.png" "$tmp/f-1.png"'

# Ctrl+S in a replayed script saves a PNG named after the lab and the time in
# the working directory; the menu item saves another beside it, never over it.
mkdir "$tmp/cwd"
printf 'click 1 100 100\nkey ctrl+s\nmenu Save picture\n' >"$tmp/save.txt"
(cd "$tmp/cwd" && XDG_PICTURES_DIR= XDG_CONFIG_HOME="$tmp/cwd" "$CGLAB" --render lines --script "$tmp/save.txt" -o "$tmp/saved.ppm") \
	|| bad "render with ctrl+s"
n=$(ls "$tmp/cwd" | grep -c '^cglab-lines-[0-9]\{4\}-[0-9][0-9]-[0-9][0-9]-[0-9]\{6\}\(-1\)\{0,1\}\.png$')
check "Ctrl+S and the menu item saved two pictures in the working directory" '[ "$n" -eq 2 ]'
first=$(ls "$tmp/cwd" | head -n 1)
check "the saved picture is PNG" '[ "$(magic "$tmp/cwd/$first")" = PNG ]'

summary
