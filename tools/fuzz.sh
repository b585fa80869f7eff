#!/bin/sh
# Builds each libFuzzer target in fuzz/ with clang (ASan and UBSan on) and
# runs it for a bounded time on a copy of its seed corpus.  A crash stops the
# run with status 1 and leaves the input (crash-*) in fuzz-build/: fix the
# bug and turn the input into a regression test named after it.
#
# The sources are compiled once, with the fuzzer's coverage but not its
# main, into fuzz-build/libfuzzed.a, which every target links.  fuzz_check's
# seeds are made from the test fixtures (tests/check/*.c) by
# tools/fuzz.sh CC seeds ...: each is compiled with --check's driver and
# recording library, as --check does but outside the sandbox, and run on
# its kind's battery by fuzz_check_seeds (fuzz_check.c's seed maker), which
# writes what it wrote and how it ended.
# Usage: tools/fuzz.sh CC SECONDS|seeds SRCDIR SOURCES...
set -e
cc=$1 seconds=$2 srcdir=$3
shift 3
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
# Word-split where used: the source directory's path must have no blanks.
cflags="-g -O1 $san -std=c99 -D_XOPEN_SOURCE=700 -I. -I$srcdir/include -I$srcdir/src \
	$(pkg-config --cflags libpng cairo x11 xext) -pthread"
libs="$(pkg-config --libs libpng cairo x11 xext) -lm -pthread"
rm -rf fuzz-build/obj
mkdir -p fuzz-build/obj
objs=
for f in "$@"; do
	case $f in *.c) ;; *) continue ;; esac
	o=fuzz-build/obj/$(echo "$f" | tr / _ | sed 's/\.c$/.o/')
	# shellcheck disable=SC2086
	"$cc" $cflags -fsanitize=fuzzer-no-link -c -o "$o" "$srcdir/$f"
	objs="$objs $o"
done
rm -f fuzz-build/libfuzzed.a
# shellcheck disable=SC2086
ar rcs fuzz-build/libfuzzed.a $objs

# fuzz_check's corpus, fuzz/corpus/check, is checked in; with SECONDS "seeds"
# (make fuzz-seeds) it is made again from the fixtures: the runs of those
# that end (not the loops, nor those that attack the run itself), one kind
# each by the name's first word, flood8_ok.c 8-connected; of those, the ones
# libFuzzer's merge keeps (the same coverage in fewer).  A seed is named
# KIND.FIXTURE-PART; tests/test_check_corpus checks that its first byte
# names that kind and that every kind has seeds.
if [ "$seconds" = seeds ]; then
	seeds=fuzz-build/seeds-all
	rm -rf "$seeds" fuzz-build/seeds-kept fuzz-build/seedwork
	mkdir -p "$seeds" fuzz-build/seeds-kept fuzz-build/seedwork
	# shellcheck disable=SC2086
	"$cc" $cflags -fsanitize=fuzzer-no-link -DFUZZ_CHECK_SEEDS -o fuzz-build/fuzz_check_seeds \
		"$srcdir/fuzz/fuzz_check.c" fuzz-build/libfuzzed.a $libs
	for fixture in "$srcdir"/tests/check/*.c; do
		name=$(basename "$fixture" .c)
		conn=4
		case $name in
		*_loop | line_bigfile | line_fork | line_syntax | line_missing | line_report*) continue ;;
		line_*) kind=line ;;
		circle_*) kind=circle ;;
		ellipse_*) kind=ellipse ;;
		flood8_*) kind=flood-fill conn=8 ;;
		flood_*) kind=flood-fill ;;
		boundary_*) kind=boundary-fill ;;
		scanline_*) kind=scanline-fill ;;
		clip_*) kind=cohen-sutherland ;;
		transform_*) kind=transform ;;
		bezier_*) kind=bezier ;;
		*) echo "fuzz.sh: no kind for the fixture $name.c: name it KIND_..." >&2; exit 1 ;;
		esac
		define=$(fuzz-build/fuzz_check_seeds define "$kind")
		work=fuzz-build/seedwork/$name
		"$cc" -w -I"$srcdir/src/graphics" -Dmain=cglab_student_main -c -o "$work.o" "$fixture"
		"$cc" -w -I"$srcdir/src/graphics" -I"$srcdir/src" -D"$define" -o "$work" "$srcdir/src/check/driver.c" \
			"$srcdir/src/check/recordlib.c" "$srcdir/src/graphics/modetable.c" "$srcdir/src/check/recordcon.c" \
			"$srcdir/src/graphics/random.c" "$work.o" -lm
		fuzz-build/fuzz_check_seeds make "$kind" "$conn" "$PWD/$work" "$seeds/$kind.$name"
	done
	rm -rf fuzz-build/seedwork
	# shellcheck disable=SC2086
	"$cc" $cflags -fsanitize=fuzzer -o fuzz-build/fuzz_check "$srcdir/fuzz/fuzz_check.c" \
		fuzz-build/libfuzzed.a $libs
	fuzz-build/fuzz_check -merge=1 -max_len=4096 fuzz-build/seeds-kept "$seeds" \
		>fuzz-build/seeds-merge.log 2>&1
	# The merge names what it keeps by its SHA-1: the seeds of those contents keep their names.
	rm -rf "$srcdir/fuzz/corpus/check"
	mkdir "$srcdir/fuzz/corpus/check"
	for seed in "$seeds"/*; do
		sum=$(sha1sum <"$seed" | cut -d' ' -f1)
		if [ -e "fuzz-build/seeds-kept/$sum" ]; then
			cp "$seed" "$srcdir/fuzz/corpus/check/"
		fi
	done
	echo "fuzz_check: $(ls "$srcdir/fuzz/corpus/check" | wc -l) of $(ls "$seeds" | wc -l) seeds" \
		"from the fixtures of tests/check/ kept in fuzz/corpus/check"
	exit 0
fi

for target in script events ppm raster graphics check compilemsg; do
	# shellcheck disable=SC2086
	"$cc" $cflags -fsanitize=fuzzer -o "fuzz-build/fuzz_$target" "$srcdir/fuzz/fuzz_$target.c" \
		fuzz-build/libfuzzed.a $libs
	# fuzz_graphics_print FILE... prints the graphics.h calls an input makes, as C.
	if [ "$target" = graphics ]; then
		# shellcheck disable=SC2086
		"$cc" $cflags -DFUZZ_GRAPHICS_PRINT -o fuzz-build/fuzz_graphics_print \
			"$srcdir/fuzz/fuzz_graphics.c" fuzz-build/libfuzzed.a $libs
	fi
	rm -rf "fuzz-build/corpus-$target"
	cp -r "$srcdir/fuzz/corpus/$target" "fuzz-build/corpus-$target"
	chmod -R u+w "fuzz-build/corpus-$target"
	# A target's dictionary (fuzz/TARGET.dict), if it has one: tokens worth inserting.
	dict=
	if [ -f "$srcdir/fuzz/$target.dict" ]; then
		dict=-dict=$(cd "$srcdir/fuzz" && pwd)/$target.dict
	fi
	# The fuzzer's progress goes to fuzz-build/fuzz_TARGET.log; on a crash, its end is shown.
	before=$(cd fuzz-build && printf '%s\n' * .[!.]*)
	# shellcheck disable=SC2086
	if ! (cd fuzz-build && "./fuzz_$target" -max_total_time="$seconds" -max_len=4096 $dict \
		-print_final_stats=1 "corpus-$target" >"fuzz_$target.log" 2>&1); then
		tail -n 40 "fuzz-build/fuzz_$target.log"
		echo "fuzz_$target: CRASH; the input is in fuzz-build/"
		exit 1
	fi
	# A run writes in its working directory only its log (the replays write in
	# a directory of their own, fuzz_replay.h) and what libFuzzer itself keeps
	# of an input slower than 10 s (slow-unit-SHA1, not a failure): anything
	# else is a bug.
	left=
	for f in fuzz-build/* fuzz-build/.[!.]*; do
		name=${f#fuzz-build/}
		case $name in slow-unit-*) continue ;; esac
		if [ -e "$f" ] && [ "$name" != "fuzz_$target.log" ] &&
			! printf '%s\n' "$before" | grep -qxF "$name"; then
			left="$left $name"
		fi
	done
	if [ -n "$left" ]; then
		echo "fuzz_$target: left in fuzz-build/:$left"
		exit 1
	fi
	runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "fuzz-build/fuzz_$target.log")
	echo "fuzz_$target: no crash in $seconds s ($runs runs)"
done
