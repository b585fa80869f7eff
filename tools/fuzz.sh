#!/bin/sh
# Builds each libFuzzer target in fuzz/ with clang (ASan and UBSan on) and
# runs it for a bounded time on a copy of its seed corpus.  A crash stops the
# run with status 1 and leaves the input (crash-*) in fuzz-build/: fix the
# bug and turn the input into a regression test named after it.
# Usage: tools/fuzz.sh CC SECONDS SRCDIR SOURCES...
set -e
cc=$1 seconds=$2 srcdir=$3
shift 3
sources=
for f in "$@"; do
	case $f in *.c) sources="$sources $srcdir/$f" ;; esac
done
mkdir -p fuzz-build
for target in script ppm raster; do
	# shellcheck disable=SC2086
	"$cc" -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
		-std=c99 -D_XOPEN_SOURCE=700 -I. -I"$srcdir/include" -I"$srcdir/src" \
		-o "fuzz-build/fuzz_$target" "$srcdir/fuzz/fuzz_$target.c" $sources \
		$(pkg-config --cflags --libs libpng cairo) -lm
	rm -rf "fuzz-build/corpus-$target"
	cp -r "$srcdir/fuzz/corpus/$target" "fuzz-build/corpus-$target"
	# The fuzzer's progress goes to fuzz-build/fuzz_TARGET.log; on a crash, its end is shown.
	if ! (cd fuzz-build && "./fuzz_$target" -max_total_time="$seconds" -max_len=4096 \
		-print_final_stats=1 "corpus-$target" >"fuzz_$target.log" 2>&1); then
		tail -n 40 "fuzz-build/fuzz_$target.log"
		echo "fuzz_$target: CRASH; the input is in fuzz-build/"
		exit 1
	fi
	runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "fuzz-build/fuzz_$target.log")
	echo "fuzz_$target: no crash in $seconds s ($runs runs)"
done
