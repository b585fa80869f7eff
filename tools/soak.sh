#!/bin/sh
# Soak test (not part of make check): runs each animation scene for MINUTES
# (default 10) in a real window under a private Xvfb while random input is
# injected with xdotool (motion, clicks, the menu, keys), and reports each
# scene's resident memory after a tenth of its time (once the menu and every
# image have been made) and at the end, and anything
# cglab wrote to stderr.  Fails if cglab dies or its memory grows by more
# than 10 percent.  Needs Xvfb and xdotool.
# Usage: tools/soak.sh [MINUTES] [path/to/cglab]
set -u
minutes=${1:-10}
cglab=${2:-./cglab}
seconds=$(awk "BEGIN { print int($minutes * 60) }")
tmp=$(mktemp -d)
exec 3>"$tmp/display"
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in 1 2 3 4 5 6 7 8 9 10; do
	[ -s "$tmp/display" ] && break
	sleep 1
done
DISPLAY=:$(cat "$tmp/display")
export DISPLAY
rss() { awk '/^VmRSS/ { print $2 }' "/proc/$1/status" 2>/dev/null; }
rand() { echo $(($(od -An -N2 -tu2 /dev/urandom) % $1)); }
status=0
for scene in 1 2 3 4 5; do
	printf 'key %s\n' "$scene" >"$tmp/scene.txt"
	"$cglab" --lab anim --script "$tmp/scene.txt" -geometry 800x600+0+0 2>"$tmp/err" &
	pid=$!
	sleep 2
	begin=$(date +%s)
	end_at=$((begin + seconds))
	warm_at=$((begin + seconds / 10))
	start=
	while [ "$(date +%s)" -lt "$end_at" ] && kill -0 $pid 2>/dev/null; do
		[ -z "$start" ] && [ "$(date +%s)" -ge "$warm_at" ] && start=$(rss $pid)
		x=$(rand 800)
		y=$(rand 600)
		case $(rand 6) in
		0) xdotool mousemove "$x" "$y" click 1 ;;
		1) xdotool mousemove "$x" "$y" click 3 sleep 0.1 key Escape ;;
		2) xdotool key plus ;;
		3) xdotool key minus ;;
		4) xdotool key p ;;
		*) xdotool mousemove "$x" "$y" ;;
		esac
		sleep 0.1
	done
	if ! kill -0 $pid 2>/dev/null; then
		echo "scene $scene: cglab died; stderr: $(cat "$tmp/err")"
		status=1
		continue
	fi
	end=$(rss $pid)
	[ -n "$start" ] || start=$end
	kill $pid
	wait $pid 2>/dev/null
	echo "scene $scene: RSS ${start} kB after a tenth of the run, ${end} kB at the end (${minutes} min); stderr: $(cat "$tmp/err")"
	if [ "$end" -gt $((start + start / 10)) ]; then
		echo "scene $scene: memory grew"
		status=1
	fi
done
exit $status
