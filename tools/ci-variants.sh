#!/bin/sh
# Builds cglab from its distribution tarball the ways distributions and lab
# installs do, and runs make check in each build:
#   clang     CC=clang with -Werror, --disable-static (Fedora's default), a
#             --docdir of its own; umask 002, and make dist there remakes
#             the very tarball it was built from (reproducible dist)
#   minimal   --disable-shared --without-check: the check suites report
#             SKIP (the only skips allowed), the script tests pass; with
#             SOURCE_DATE_EPOCH=0 both man pages say January 1970
#   i386      gcc -m32 and g++ -m32 with -Werror: the program, the library
#             and every test compiled for i386, and the suites of the core's
#             arithmetic run where the kernel runs i386 programs (it says
#             "compiled only" where it does not); the i386 -dev packages
#             are installed first when run as root
# Usage: tools/ci-variants.sh TARBALL [VARIANT...] (default: all three).
# Each build is in build-variants/VARIANT, its logs there; prints one line
# per variant and exits non-zero if any failed.  make check-variants makes
# the tarball and runs this.
set -u
tarball=$1
shift
variants=${*:-clang minimal i386}
make=${MAKE:-make}
work=$(pwd)/build-variants
case $tarball in /*) ;; *) tarball=$(pwd)/$tarball ;; esac
base=$(tar -tzf "$tarball" | sed -n '1s|/.*||p') # the tarball's top directory
status=0

# The i386 -dev packages of tools/debian-deps.sh's libraries.
i386_packages="gcc-multilib g++-multilib libc6-dev:i386 libx11-dev:i386 libxext-dev:i386 libxtst-dev:i386
	libpng-dev:i386 libcairo2-dev:i386 libseccomp-dev:i386 check:i386"
i386_deps() {
	missing=
	for p in $i386_packages; do
		dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
	done
	[ -z "$missing" ] && return 0
	if [ "$(id -u)" -ne 0 ]; then
		echo "missing i386 packages:$missing (run as root to install them)"
		return 1
	fi
	dpkg --add-architecture i386 && apt-get update -q >/dev/null &&
		DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing \
			>"$work/i386-apt.log" 2>&1 || { echo "apt-get failed (see $work/i386-apt.log)"; return 1; }
}

# unpack VARIANT: a fresh tree of the tarball in build-variants/VARIANT.
unpack() {
	rm -rf "$work/$1"
	mkdir -p "$work/$1" && (cd "$work/$1" && tar -xzf "$tarball")
}

# The summary lines of make check's log, and its SKIP count.
skips() {
	sed -n 's/^# SKIP: *//p' "$1" | tail -n 1
}

# run VARIANT: builds and checks one variant in $tree; prints why it failed.
run() {
	tree=$work/$1/$base
	case $1 in
	clang)
		(umask 002 && cd "$tree" &&
			./configure CC=clang --enable-werror --disable-static \
				--docdir='${datarootdir}/doc/cglab-packaged' >configure.log 2>&1) ||
			{ echo "configure failed"; return 1; }
		(umask 002 && cd "$tree" && $make dist >dist.log 2>&1) || { echo "make dist failed"; return 1; }
		cmp -s "$tree/$base.tar.gz" "$tarball" ||
			{ echo "make dist is not reproducible: $(cmp "$tree/$base.tar.gz" "$tarball")"; return 1; }
		(cd "$tree" && nice $make -j2 check >check.log 2>&1) ||
			{ echo "make check failed (see $tree/check.log, tests/*.log)"; return 1; }
		[ "$(skips "$tree/check.log")" = 0 ] ||
			{ echo "tests were skipped (every tool is here): $(grep '^SKIP' "$tree/check.log")"; return 1; }
		;;
	minimal)
		(cd "$tree" && SOURCE_DATE_EPOCH=0 ./configure --disable-shared --without-check \
			>configure.log 2>&1) || { echo "configure failed"; return 1; }
		for page in cglab.1.sub cglab-graphics.3; do # cglab.1.sub: cglab.1 before make writes its keys
			head -n 1 "$tree/$page" | grep -q '"January 1970"' ||
				{ echo "$page is not dated by SOURCE_DATE_EPOCH: $(head -n 1 "$tree/$page")"; return 1; }
		done
		(cd "$tree" && nice $make -j2 check >check.log 2>&1) ||
			{ echo "make check failed (see $tree/check.log)"; return 1; }
		# Skipped: exactly the check suites, each saying why.
		bad=$(cd "$tree" && for t in tests/*.trs; do
			grep -q '^:test-result: SKIP' "$t" || continue
			grep -q 'SKIP: the check library' "${t%.trs}.log" || echo "${t%.trs}"
		done)
		[ -z "$bad" ] || { echo "skipped for another reason than check: $bad"; return 1; }
		[ "$(skips "$tree/check.log")" != 0 ] || { echo "no check suite was skipped"; return 1; }
		;;
	i386)
		i386_deps || return 1
		# --host: this kernel may not run i386 programs (no IA32 emulation),
		# and configure then cannot run its test programs.
		(cd "$tree" && ./configure --host=i686-linux-gnu CC='gcc -m32' CXX='g++ -m32' \
			--enable-werror PKG_CONFIG_LIBDIR=/usr/lib/i386-linux-gnu/pkgconfig:/usr/share/pkgconfig \
			>configure.log 2>&1) || { echo "configure failed"; return 1; }
		(cd "$tree" && nice $make -j2 check TESTS= >build.log 2>&1) ||
			{ echo "the i386 build failed (see $tree/build.log)"; return 1; }
		# ELF's class byte: 1 for 32-bit programs.
		[ "$(od -An -tx1 -j4 -N1 "$tree/cglab" | tr -d ' ')" = 01 ] ||
			{ echo "cglab is not a 32-bit program"; return 1; }
		if ! "$tree/tests/test_canvas" >/dev/null 2>&1 && ! "$tree/cglab" --version >/dev/null 2>&1; then
			echo "compiled only: this kernel does not run i386 programs"
			return 0
		fi
		(cd "$tree" && nice $make -j2 check \
			TESTS='tests/test_line tests/test_trace tests/test_circle tests/test_fill tests/test_clip' \
			>check.log 2>&1) || { echo "the core suites failed on i386 (see $tree/check.log)"; return 1; }
		echo "compiled, and the core suites passed"
		;;
	*)
		echo "unknown variant (clang, minimal, i386)"
		return 1
		;;
	esac
}

mkdir -p "$work"
for v in $variants; do
	start=$(date +%s)
	if unpack "$v" && why=$(run "$v"); then
		echo "ok: $v ($(( $(date +%s) - start )) s)${why:+: $why}"
	else
		echo "FAILED: $v: ${why:-cannot unpack $tarball}"
		status=1
	fi
done
exit $status
