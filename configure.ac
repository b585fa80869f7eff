dnl cglab: a computer graphics laboratory for X11 desktops.
AC_PREREQ([2.69])
AC_INIT([cglab], [0.2.0], [], [cglab])
AC_CONFIG_SRCDIR([src/main.c])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_HEADERS([config.h])

dnl Strict automake: every warning is an error in our own Makefile.am.
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror 1.14])
AM_SILENT_RULES([yes])

dnl A C99 compiler and the archiver for the core's convenience library.
AC_PROG_CC
dnl man-keys writes the man page's key table during the build, so it is
dnl compiled for the build machine: $CC_FOR_BUILD, by default $CC where
dnl configure could run what $CC makes, else cc (a cross build, or an i386
dnl build on a kernel that runs no i386 programs).
AC_ARG_VAR([CC_FOR_BUILD], [C compiler for the programs run during the build])
AC_ARG_VAR([CFLAGS_FOR_BUILD], [flags for $CC_FOR_BUILD])
AS_IF([test -z "$CC_FOR_BUILD"],
      [AS_IF([test "x$cross_compiling" = xyes], [CC_FOR_BUILD=cc], [CC_FOR_BUILD=$CC])])
AM_PROG_AR

dnl graphics.h for students' programs: an installed libtool library
dnl (shared and static) with a pkg-config file.
LT_INIT
AC_CONFIG_MACRO_DIRS([m4])
dnl The static library's internal names are localized by a partial link
dnl ($LD -r, from LT_INIT) and objcopy.
AC_CHECK_TOOL([OBJCOPY], [objcopy], [no])
AS_IF([test "x$OBJCOPY" = xno && test "x$enable_static" != xno],
      [AC_MSG_ERROR([objcopy (binutils) is needed to build the static library; or configure --disable-static])])
dnl A static-only build (--disable-shared) has no shared library to carry
dnl its dependencies, so the .pc file's plain --libs name them; otherwise
dnl they are private, for pkg-config --static only.
AS_IF([test "x$enable_shared" = xno],
      [PC_REQUIRES="x11 xext libpng"; PC_REQUIRES_PRIVATE=""; PC_LIBS="-pthread"; PC_LIBS_PRIVATE=""],
      [PC_REQUIRES=""; PC_REQUIRES_PRIVATE="x11 xext libpng"; PC_LIBS=""; PC_LIBS_PRIVATE="-pthread"])
AC_SUBST([PC_REQUIRES])
AC_SUBST([PC_REQUIRES_PRIVATE])
AC_SUBST([PC_LIBS])
AC_SUBST([PC_LIBS_PRIVATE])
AC_CONFIG_FILES([cglab-graphics.pc cglab-graphics.3])

dnl The core needs libm only (sqrt, sin, cos in transforms and curves).
AC_SEARCH_LIBS([sqrt], [m])

dnl The X frontend: Xlib and the MIT-SHM extension (in libXext).
PKG_CHECK_MODULES([X11], [x11 xext])

dnl --check runs students' compiles and programs in a kernel sandbox: bubblewrap
dnl for the namespaces, libseccomp for the system call filters.  bwrap is
dnl looked up again at run time ($CGLAB_BWRAP), so a build host without it
dnl only warns; --check refuses to run student code where it is missing.
PKG_CHECK_MODULES([SECCOMP], [libseccomp >= 2.4], [],
  [AC_MSG_ERROR([libseccomp not found: --check filters students' system calls with it (Debian: apt install libseccomp-dev)])])
AC_PATH_PROG([BWRAP], [bwrap], [], [$PATH$PATH_SEPARATOR/usr/bin])
AS_IF([test -z "$BWRAP"],
      [BWRAP=/usr/bin/bwrap
       AC_MSG_WARN([bubblewrap (bwrap) not found: cglab --check will refuse to run student code until it is installed at $BWRAP (Debian: apt install bubblewrap)])])
AC_DEFINE_UNQUOTED([BWRAP_PATH], ["$BWRAP"], [The bubblewrap --check's sandbox is built with])

dnl graphics.h's stroked fonts (TRIPLEX_FONT, GOTHIC_FONT, ...) are the
dnl public-domain Hershey fonts of Debian's hershey-fonts-data, read at run
dnl time from where the package installs them.
AC_ARG_WITH([hershey-fonts],
  [AS_HELP_STRING([--with-hershey-fonts=DIR],
    [the Hershey fonts' .jhf files, for graphics.h's stroked fonts @<:@/usr/share/hershey-fonts@:>@])],
  [HERSHEY_FONTS_DIR=$withval], [HERSHEY_FONTS_DIR=/usr/share/hershey-fonts])
AC_MSG_CHECKING([for the Hershey fonts in $HERSHEY_FONTS_DIR])
hershey_missing=
for f in rowmans rowmand rowmant futural futuram gothiceng scripts scriptc timesrb; do
  test -r "$HERSHEY_FONTS_DIR/$f.jhf" || hershey_missing="$hershey_missing $f.jhf"
done
AS_IF([test -n "$hershey_missing"],
  [AC_MSG_RESULT([no])
   AC_MSG_ERROR([the Hershey fonts are missing from $HERSHEY_FONTS_DIR ($hershey_missing ): graphics.h draws its stroked fonts (TRIPLEX_FONT, SANS_SERIF_FONT, GOTHIC_FONT, SCRIPT_FONT, ...) with them (Debian: apt install hershey-fonts-data), or name their directory with --with-hershey-fonts=DIR])],
  [AC_MSG_RESULT([yes])])
AC_DEFINE_UNQUOTED([HERSHEY_FONTS_DIR], ["$HERSHEY_FONTS_DIR"], [Where graphics.h reads its stroked fonts])
AC_SUBST([HERSHEY_FONTS_DIR])

dnl PNG output (--render -o out.png, Ctrl+S in the window) through libpng.
PKG_CHECK_MODULES([PNG], [libpng])

dnl The printable pages (the lab journal, Ctrl+P and --journal; exercise
dnl sheets) are laid out and written as PDF with cairo.
PKG_CHECK_MODULES([CAIRO], [cairo >= 1.16 cairo-pdf], [],
  [AC_MSG_ERROR([cairo (>= 1.16, with its PDF surface) not found: the lab journal's pages are written with it (Debian: apt install libcairo2-dev)])])

dnl The test suites use check; the window suites also inject input through XTest.
dnl Both are optional so that a packager can build without them.
dnl --without-check builds as a machine without check would, even where it is
dnl installed (tools/ci-variants.sh tests that build).
AC_ARG_WITH([check],
  [AS_HELP_STRING([--without-check], [build no check suites: make check runs the script tests and reports the suites skipped])],
  [], [with_check=auto])
AS_IF([test "x$with_check" = xno], [have_check=no],
      [PKG_CHECK_MODULES([CHECK], [check >= 0.10], [have_check=yes],
         [AS_IF([test "x$with_check" = xyes],
                [AC_MSG_ERROR([--with-check: check (>= 0.10) not found (Debian: apt install check)])])
          have_check=no])])
PKG_CHECK_MODULES([XTST], [xtst], [have_xtst=yes], [have_xtst=no])
AM_CONDITIONAL([HAVE_CHECK], [test "x$have_check" = xyes])
AM_CONDITIONAL([HAVE_XTST], [test "x$have_xtst" = xyes])
dnl The Primitives lab's oracle test draws the same calls with Mesa's
dnl software OpenGL (OSMesa); optional, the test is reported skipped without it.
PKG_CHECK_MODULES([OSMESA], [osmesa], [have_osmesa=yes], [have_osmesa=no])
AM_CONDITIONAL([HAVE_OSMESA], [test "x$have_osmesa" = xyes])
dnl The flood-fill benchmark compares with OpenCV's cv::floodFill when a C++
dnl compiler and OpenCV's imgproc library are found: through pkg-config
dnl (opencv4), else in Debian's libopencv-imgproc-dev layout, which ships no
dnl .pc file.  Nothing else needs C++: without a working C++ compiler the
dnl link test fails and the benchmark is built without the comparison.
AC_PROG_CXX
PKG_CHECK_MODULES([OPENCV], [opencv4], [],
  [OPENCV_CFLAGS="-I/usr/include/opencv4"; OPENCV_LIBS="-lopencv_imgproc -lopencv_core"])
AC_LANG_PUSH([C++])
cglab_save_CPPFLAGS=$CPPFLAGS
cglab_save_LIBS=$LIBS
CPPFLAGS="$CPPFLAGS $OPENCV_CFLAGS"
LIBS="$OPENCV_LIBS $LIBS"
AC_MSG_CHECKING([whether cv::floodFill can be linked])
AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <opencv2/imgproc.hpp>]],
  [[cv::Mat m(2, 2, CV_8UC3, cv::Scalar(0)); return cv::floodFill(m, cv::Point(0, 0), cv::Scalar(1)) != 4;]])],
  [have_opencv=yes], [have_opencv=no])
AC_MSG_RESULT([$have_opencv])
CPPFLAGS=$cglab_save_CPPFLAGS
LIBS=$cglab_save_LIBS
AC_LANG_POP([C++])
AM_CONDITIONAL([HAVE_OPENCV], [test "x$have_opencv" = xyes])
AS_IF([test "x$have_check" != xyes],
      [AC_MSG_WARN([check (>= 0.10) not found or --without-check: 'make check' runs the script tests and reports every check suite skipped])])
AS_IF([test "x$have_osmesa" != xyes],
      [AC_MSG_WARN([OSMesa (osmesa.pc, Debian's libosmesa6-dev) not found: 'make check' reports tests/test_gloracle skipped])])
AS_IF([test "x$have_check" = xyes && test "x$have_xtst" != xyes],
      [AC_MSG_WARN([libXtst not found: 'make check' reports the window suites (tests/test_xstart, test_xmenu, test_xinput, test_xfaults) skipped])])

dnl Warnings are always on; -Werror is the developer's choice.
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors])],
  [], [enable_werror=no])
WARN_CFLAGS="-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith -Wvla"
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
AC_SUBST([WARN_CFLAGS])

dnl The Turbo C programs of tests/bgi have void main, as students write it:
dnl gcc's -Wno-main silences that; clang reports it as -Wmain-return-type.
AC_MSG_CHECKING([whether $CC has -Wmain-return-type])
save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -Werror -Wmain-return-type"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])],
  [AC_MSG_RESULT([yes]); VOID_MAIN_CFLAGS="-Wno-main -Wno-main-return-type"],
  [AC_MSG_RESULT([no]); VOID_MAIN_CFLAGS="-Wno-main"])
CFLAGS=$save_CFLAGS
AC_SUBST([VOID_MAIN_CFLAGS])

dnl AddressSanitizer and UndefinedBehaviorSanitizer for the whole build.
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with ASan and UBSan])],
  [], [enable_sanitizers=no])
SAN_CFLAGS=""
AS_IF([test "x$enable_sanitizers" = xyes],
      [SAN_CFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
       AC_DEFINE([CGLAB_SANITIZERS], [1], [Built with ASan and UBSan (the test suites check they report)])])
AC_SUBST([SAN_CFLAGS])

dnl The shared library binds its own calls of its API (lineto's line, bar3d's
dnl bar, getche's getch) to its own definitions, not through the PLT, where
dnl the linker can (GNU ld, gold, lld; BENCHMARKS.md, "The PLT").  A program
dnl cannot then interpose those functions for the library's own calls,
dnl which no graphics.h program needs.
AC_MSG_CHECKING([whether the linker takes -Bsymbolic-functions])
save_LDFLAGS=$LDFLAGS
LDFLAGS="$LDFLAGS -Wl,-Bsymbolic-functions"
AC_LINK_IFELSE([AC_LANG_PROGRAM([], [])],
               [GFX_SYMBOLIC_LDFLAGS=-Wl,-Bsymbolic-functions; AC_MSG_RESULT([yes])],
               [GFX_SYMBOLIC_LDFLAGS=; AC_MSG_RESULT([no])])
LDFLAGS=$save_LDFLAGS
AC_SUBST([GFX_SYMBOLIC_LDFLAGS])

dnl The X suites' fault library finds the functions it interposes with dlsym.
save_LIBS=$LIBS
AC_SEARCH_LIBS([dlsym], [dl])
AS_IF([test "x$ac_cv_search_dlsym" != "xnone required" && test "x$ac_cv_search_dlsym" != xno],
      [DL_LIBS=$ac_cv_search_dlsym])
LIBS=$save_LIBS
AC_SUBST([DL_LIBS])

dnl The X test suite runs its own Xvfb when one is installed.
AC_PATH_PROG([XVFB], [Xvfb], [])
AS_IF([test -z "$XVFB"],
      [AC_MSG_WARN([Xvfb not found: 'make check' reports the X suites (tests/test_xoracle and the window suites) skipped])])
AC_DEFINE_UNQUOTED([XVFB_PATH], ["$XVFB"], [Path of Xvfb for the X test suite, empty if absent])

dnl Reproducible binaries wherever they are built: the build and source
dnl directories are mapped to "." in the debug information and __FILE__.
AC_MSG_CHECKING([whether $CC accepts -ffile-prefix-map])
save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -ffile-prefix-map=/src=."
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([], [])], [have_prefix_map=yes], [have_prefix_map=no])
CFLAGS=$save_CFLAGS
AC_MSG_RESULT([$have_prefix_map])
AS_IF([test "x$have_prefix_map" = xyes],
      [REPRO_CFLAGS='-ffile-prefix-map=$(abs_top_builddir)=. -ffile-prefix-map=$(abs_top_srcdir)=.'])
AC_SUBST([REPRO_CFLAGS])

dnl The man pages' date: the month of SOURCE_DATE_EPOCH when it is set (as
dnl reproducible builds set it), else the month of this release.
RELEASE_DATE=2026-12-24
MAN_DATE="December 2026"
AS_IF([test -n "$SOURCE_DATE_EPOCH"],
      [MAN_DATE=`LC_ALL=C date -u -d "@$SOURCE_DATE_EPOCH" '+%B %Y' 2>/dev/null ||
                 LC_ALL=C date -u -r "$SOURCE_DATE_EPOCH" '+%B %Y' 2>/dev/null ||
                 echo "$MAN_DATE"`])
AC_SUBST([MAN_DATE])

dnl make dist writes the same tarball every time: names sorted, owners 0,
dnl modes without the umask's group write, every mtime SOURCE_DATE_EPOCH
dnl (else the release date); gzip, reading the tar from a pipe, stores no
dnl name and a zero time stamp of its own.  That needs GNU
dnl tar's --sort; another tar makes automake's own (unsorted) tarball.
AS_IF([test -n "$SOURCE_DATE_EPOCH"], [DIST_MTIME="@$SOURCE_DATE_EPOCH"],
      [DIST_MTIME="$RELEASE_DATE 00:00:00Z"])
AC_MSG_CHECKING([whether tar can make a reproducible tarball])
AS_IF([${TAR-tar} --format=ustar --sort=name --owner=0 --group=0 --numeric-owner \
        --mtime="$DIST_MTIME" --mode=u+rwX,go+rX,go-w -cf - "$srcdir/configure.ac" >/dev/null 2>&1],
      [AC_MSG_RESULT([yes])
       am__tar='$${TAR-tar} --format=ustar --sort=name --owner=0 --group=0 --numeric-owner --mtime="$(DIST_MTIME)" --mode=u+rwX,go+rX,go-w -chf - "$$tardir"'],
      [AC_MSG_RESULT([no (make dist will not be reproducible)])])
AC_SUBST([DIST_MTIME])

dnl The man page carries the version and the date.
AC_CONFIG_FILES([Makefile cglab.1.sub:cglab.1.in])
AC_OUTPUT
