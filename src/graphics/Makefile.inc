## The student library: graphics.h (Turbo C's BGI) on cglab's core and an X
## window of its own (included from the top Makefile.am).
##
## libcglab-graphics is a libtool library, shared and static.  It compiles
## the core's sources and the X backbuffer a second time (position-
## independent, with its own object names) rather than turning the core
## into a libtool convenience library: the program, tests, benchmarks and
## fuzz targets keep linking the plain static libcgcore.a.  Only the
## functions the installed headers declare (src/graphics/api.sym, generated
## from them by tools/api-symbols.sh) are exported from the shared library
## and stay global in the static one, so a student's own line_draw or
## canvas_new cannot collide with the core's.

lib_LTLIBRARIES = libcglab-graphics.la
cglabincludedir = $(includedir)/cglab
## bgicolors.h, conio.h, dos.h, process.h and windows.h are installed beside graphics.h,
## in the directory that only pkg-config's --cflags adds.
cglabinclude_HEADERS = src/graphics/graphics.h src/graphics/bgicolors.h \
	src/graphics/conio.h src/graphics/dos.h src/graphics/process.h \
	src/graphics/windows.h
GRAPHICS_SOURCES = \
	src/graphics/gfx.h src/graphics/state.c \
	src/graphics/pixel.c \
	src/graphics/pages.c \
	src/graphics/lines.c \
	src/graphics/draw.c \
	src/graphics/ellipse.h src/graphics/ellipse.c \
	src/graphics/hershey.h src/graphics/hershey.c \
	src/graphics/text.c \
	src/graphics/input.c \
	src/graphics/term.h src/graphics/term.c \
	src/graphics/conio.c \
	src/graphics/dos.c \
	src/graphics/random.c \
	src/graphics/winapi.c \
	src/graphics/modes.c src/graphics/modetable.h src/graphics/modetable.c \
	src/graphics/palette.c \
	src/graphics/fillstyle.c \
	src/graphics/shapes.c \
	src/graphics/image.c \
	src/graphics/vclock.h src/graphics/vclock.c \
	src/graphics/xwin.h src/graphics/xwin.c
libcglab_graphics_la_SOURCES = $(GRAPHICS_SOURCES) \
	$(XLIB_HELPERS) \
	$(libcgcore_a_SOURCES) $(libcgpng_a_SOURCES)
libcglab_graphics_la_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS) $(PNG_CFLAGS) -pthread
libcglab_graphics_la_LIBADD = $(X11_LIBS) $(PNG_LIBS) $(LIBS)
## Interface 0 (current:revision:age); bump per the libtool rules on change.
libcglab_graphics_la_LDFLAGS = $(AM_LDFLAGS) -version-info 0:0:0 -pthread \
	-export-symbols src/graphics/api.sym $(GFX_SYMBOLIC_LDFLAGS)
EXTRA_libcglab_graphics_la_DEPENDENCIES = src/graphics/api.sym
src/graphics/api.sym: $(cglabinclude_HEADERS) $(srcdir)/tools/api-symbols.sh
	$(AM_V_GEN)$(MKDIR_P) src/graphics && \
	$(SHELL) $(srcdir)/tools/api-symbols.sh $(cglabinclude_HEADERS:%=$(srcdir)/%) >$@-t && \
	test -s $@-t && mv $@-t $@
CLEANFILES += src/graphics/api.sym src/graphics/localized.stamp
EXTRA_DIST += tools/api-symbols.sh

## The static library's internal names made local: its objects joined by a
## partial link into one, whose every global but the API is localized
## (objcopy), so that a student's program linked statically may define its
## own line_draw.  libtool installs this archive as it is.  The compiler
## drives the partial link, so that it is for the compiler's target (-m32);
## i386's PIC thunks stay global (hidden, in COMDAT groups the final link
## merges), or the link discards the groups and loses them.
all-local: src/graphics/localized.stamp
src/graphics/localized.stamp: libcglab-graphics.la src/graphics/api.sym
	$(AM_V_GEN)if test -f .libs/libcglab-graphics.a; then \
	  rm -f .libs/cglab-graphics-api.o && \
	  $(CC) $(CFLAGS) -r -nostdlib -o .libs/cglab-graphics-all.o \
	    -Wl,--whole-archive .libs/libcglab-graphics.a -Wl,--no-whole-archive && \
	  $(OBJCOPY) --keep-global-symbols=src/graphics/api.sym --wildcard \
	    --keep-global-symbol='__x86.get_pc_thunk.*' \
	    .libs/cglab-graphics-all.o .libs/cglab-graphics-api.o && \
	  rm -f .libs/libcglab-graphics.a .libs/cglab-graphics-all.o && \
	  $(AR) cr .libs/libcglab-graphics.a .libs/cglab-graphics-api.o && \
	  $(RANLIB) .libs/libcglab-graphics.a && rm -f .libs/cglab-graphics-api.o; \
	fi && touch $@

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = cglab-graphics.pc
EXTRA_DIST += cglab-graphics.pc.in

## The manual's experiments 2-4 as graphics.h programs (installed as
## examples), and a BGI-semantics program; make check builds them linked
## statically with the uninstalled library, and tests/test_graphics runs
## them headless against the core's pixels.
examplesdir = $(docdir)/examples
dist_examples_DATA = examples/lines.c examples/circles.c examples/fill.c
if HAVE_CHECK
GFX_CHECK_PROGS = examples/lines examples/circles examples/fill tests/graphics_bgi \
	tests/graphics_view
check_PROGRAMS += $(GFX_CHECK_PROGS) tests/test_graphics
TESTS += tests/test_graphics
GFX_PROG_INCLUDES = -I$(top_srcdir)/src/graphics
GFX_PROG_LINK = $(AM_LDFLAGS) -static
examples_lines_CPPFLAGS = $(GFX_PROG_INCLUDES)
examples_lines_LDFLAGS = $(GFX_PROG_LINK)
examples_lines_LDADD = libcglab-graphics.la
examples_circles_CPPFLAGS = $(GFX_PROG_INCLUDES)
examples_circles_LDFLAGS = $(GFX_PROG_LINK)
examples_circles_LDADD = libcglab-graphics.la
examples_fill_CPPFLAGS = $(GFX_PROG_INCLUDES)
examples_fill_LDFLAGS = $(GFX_PROG_LINK)
examples_fill_LDADD = libcglab-graphics.la
tests_graphics_bgi_CPPFLAGS = $(GFX_PROG_INCLUDES)
tests_graphics_bgi_LDFLAGS = $(GFX_PROG_LINK)
tests_graphics_bgi_LDADD = libcglab-graphics.la $(LIBS)
tests_graphics_view_CPPFLAGS = $(GFX_PROG_INCLUDES)
tests_graphics_view_LDFLAGS = $(GFX_PROG_LINK)
tests_graphics_view_LDADD = libcglab-graphics.la $(LIBS)
tests_test_graphics_LDADD = $(TEST_LIBS)

## The window itself under Xvfb (with XTest for keys and clicks).  Its
## program sets xwin_after_read_hook, which the installed library keeps
## local, so it links the library's objects themselves.
check_PROGRAMS += tests/graphics_win
tests_graphics_win_CPPFLAGS = $(GFX_PROG_INCLUDES)
tests_graphics_win_LDFLAGS = $(GFX_PROG_LINK) -pthread
tests_graphics_win_LDADD = $(libcglab_graphics_la_OBJECTS) $(libcglab_graphics_la_LIBADD)
if HAVE_XTST
check_PROGRAMS += tests/test_xgraphics
TESTS += tests/test_xgraphics
tests_test_xgraphics_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS) $(XTST_CFLAGS)
tests_test_xgraphics_LDADD = tests/libxdrive.a $(TEST_LIBS) $(X11_LIBS) $(XTST_LIBS)
endif
endif

## Its manual page, generated with the version from cglab-graphics.3.in.
man_MANS += cglab-graphics.3
EXTRA_DIST += cglab-graphics.3.in

## cglab --check (src/check/): part of the program.  The driver and the
## recording graphics.h library compiled with a student's file (in the
## sandbox, never linked with the core) are embedded as strings generated
## from driver.c and recordlib.c; the installed header path comes from this
## Makefile.  bwrap and libseccomp build the sandbox.
## The parent's part that neither runs nor reads anything itself -- the
## record parser, the exit paths, the judges and the report -- is also
## linked into fuzz/fuzz_check.c by make fuzz.
CHECK_JUDGE_SOURCES = src/check/records.h src/check/records.c \
	src/check/outcome.h src/check/outcome.c \
	src/check/verdict.h src/check/verdict.c \
	src/check/case.c src/check/seed.c \
	src/check/report.h src/check/report.c src/check/escape.h src/check/escape.c \
	src/check/scratch.h src/check/scratch.c \
	src/check/compilemsg.h src/check/compilemsg.c \
	src/check/kinds.h src/check/kindlist.c src/check/line.c src/check/circle.c src/check/ellipse.c \
	src/check/fill.c src/check/values.c
cglab_SOURCES += src/check/check.h src/check/check.c \
	src/check/copies.h src/check/copies.c \
	src/check/compile.h src/check/compile.c \
	src/check/sandbox.h src/check/sandbox.c \
	src/check/filter.h src/check/filter.c \
	src/check/run.h src/check/run.c \
	src/check/jobs.h src/check/jobs.c \
	src/check/janitor.h src/check/janitor.c \
	$(CHECK_JUDGE_SOURCES)
cglab_CFLAGS += $(SECCOMP_CFLAGS)
cglab_LDADD += $(SECCOMP_LIBS)
EXTRA_DIST += src/check/driver.c src/check/recordlib.c src/check/recordcon.c
AM_CPPFLAGS += -I$(top_builddir)/src
BUILT_SOURCES = src/check/driver.inc src/check/recordlib.source src/check/recordlib.inc \
	src/check/recordcon.inc src/check/paths.inc
## BUILT_SOURCES serve only all, check and install: `make cglab` (as
## tools/check-reproducible.sh runs it) needs the object's own prerequisites.
src/check/cglab-compile.$(OBJEXT): src/check/driver.inc src/check/recordlib.inc src/check/recordcon.inc \
	src/check/paths.inc
MOSTLYCLEANFILES = src/check/driver.inc src/check/recordlib.source src/check/recordlib.inc \
	src/check/recordcon.inc src/check/paths.inc
## A C source as one string literal, line by line.
SOURCE_AS_STRING = sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/^/"/' -e 's/$$/\\n"/'
src/check/driver.inc: src/check/driver.c
	$(AM_V_GEN)$(MKDIR_P) src/check && \
	$(SOURCE_AS_STRING) $(srcdir)/src/check/driver.c >$@-t && mv $@-t $@
## The record library as the sandbox compiles it: recordlib.c with the
## library's mode table in place of its #include of modetable.h, and
## modetable.c (its own includes dropped: graphics.h is included above it).
## tests/test_check_modes.sh compiles this file too.
src/check/recordlib.source: src/check/recordlib.c src/graphics/modetable.h src/graphics/modetable.c
	$(AM_V_GEN)$(MKDIR_P) src/check && \
	sed -e '/^#include "graphics\/modetable\.h"$$/{' -e 'r $(srcdir)/src/graphics/modetable.h' \
		-e 'd' -e '}' $(srcdir)/src/check/recordlib.c >$@-t && \
	sed -e '/^#include "graphics\//d' $(srcdir)/src/graphics/modetable.c >>$@-t && \
	if grep -n '^#include "' $@-t; then echo "$@: an include the sandbox cannot resolve" >&2; exit 1; fi && \
	mv $@-t $@
src/check/recordlib.inc: src/check/recordlib.source
	$(AM_V_GEN)$(SOURCE_AS_STRING) src/check/recordlib.source >$@-t && mv $@-t $@
src/check/recordcon.inc: src/check/recordcon.c src/graphics/random.c
	$(AM_V_GEN)$(MKDIR_P) src/check && \
	$(SOURCE_AS_STRING) $(srcdir)/src/check/recordcon.c $(srcdir)/src/graphics/random.c >$@-t && \
	mv $@-t $@
## The graphics headers beside the build tree's ./cglab, so that --check run
## from the build tree, before `make install`, compiles against them
## (compile.c finds check-include/ beside /proc/self/exe).
noinst_DATA = check-include/stamp
check-include/stamp: $(cglabinclude_HEADERS)
	$(AM_V_GEN)$(MKDIR_P) check-include && \
	for h in $(cglabinclude_HEADERS); do \
		cp "$(srcdir)/$$h" check-include/ || exit 1; \
	done && touch $@
clean-local: clean-check-include
clean-check-include:
	-rm -rf check-include
.PHONY: clean-check-include
src/check/paths.inc: Makefile
	$(AM_V_GEN)$(MKDIR_P) src/check && \
	{ echo '#define CHECK_INCLUDEDIR "$(includedir)"'; \
	  printf '#define CHECK_HEADERS'; \
	  for h in $(cglabinclude_HEADERS); do printf ' "%s",' "$${h##*/}"; done; \
	  echo; } >$@-t && mv $@-t $@

## tests/nouserns.c runs a command where no user namespace can be made
## (EPERM, as a kernel refusing them says), for tests/test_check_refuse.sh.
check_PROGRAMS += tests/nouserns
tests_nouserns_SOURCES = tests/nouserns.c
tests_nouserns_CFLAGS = $(AM_CFLAGS) $(SECCOMP_CFLAGS)
tests_nouserns_LDADD = $(SECCOMP_LIBS)

## --check on correct, wrong, crashing and looping student files, and on
## hostile ones (tests/check/attacks/) against the sandbox.
TESTS += tests/test_check.sh tests/test_check_attacks.sh tests/test_check_report.sh \
	tests/test_check_deathsig.sh tests/test_check_copies.sh tests/test_check_refuse.sh
EXTRA_DIST += tests/test_check.sh tests/test_check_attacks.sh tests/test_check_report.sh tests/check \
	tests/test_check_deathsig.sh tests/test_check_copies.sh tests/test_check_refuse.sh \
	tests/bwrap-weakened.sh
