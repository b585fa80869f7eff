## cglab: one non-recursive Makefile for the program, its libraries, tests and
## benchmarks.

ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src -D_XOPEN_SOURCE=700
## check's flags (-pthread) are in the default so that the test suites need
## no per-target flags; they change nothing for the program.
AM_CFLAGS = -std=c99 $(WARN_CFLAGS) $(SAN_CFLAGS) $(CHECK_CFLAGS) $(REPRO_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS)

## Set here, before any fragment is included, so each fragment only adds.
EXTRA_DIST =
CLEANFILES =
EXTRA_PROGRAMS =

bin_PROGRAMS = cglab
noinst_LIBRARIES = libcgcore.a libcgpng.a libcgpage.a libcgapp.a libcgheadless.a libcgx11.a

## The core: algorithms only, no X.
libcgcore_a_SOURCES = \
	include/cglab/canvas.h src/core/canvas.c \
	include/cglab/circle.h src/core/circle.c \
	include/cglab/circle_bresenham.h src/core/circle_bresenham.c src/core/circle_octant.h \
	include/cglab/clip.h src/core/clip.c src/core/clip_convex.c \
	include/cglab/curve.h src/core/curve.c \
	include/cglab/fill.h src/core/fill.c \
	include/cglab/fill_order.h src/core/fill_order.c \
	include/cglab/font.h src/core/font.c src/core/font_glyphs.h src/core/font_unicode.h \
	include/cglab/utf8.h src/core/utf8.c \
	include/cglab/textlog.h src/core/textlog.c \
	include/cglab/textcheck.h src/core/textcheck.c \
	include/cglab/geom.h \
	include/cglab/imm.h src/core/imm.c \
	include/cglab/line.h src/core/line.c src/core/line_runs.h src/core/line_runs.c \
	src/core/line_segments.h src/core/line_segments.c \
	src/core/line4.c src/core/line_dda.c \
	include/cglab/pixfmt.h src/core/pixfmt.c \
	include/cglab/polyfill.h src/core/polyfill.c \
	include/cglab/ppm.h src/core/ppm.c \
	include/cglab/raster.h include/cglab/raster_state.h src/core/raster.c \
	include/cglab/pipeline.h src/core/pipeline.c \
	include/cglab/xform.h src/core/xform.c \
	src/core/int128.h \
	src/core/intmath.h \
	include/cglab/line_dda_acc.h src/core/line_dda_acc.c \
	include/cglab/trace.h src/core/trace.c src/core/trace_fmt.h \
	include/cglab/trace_line.h src/core/trace_line.c \
	include/cglab/trace_circle.h src/core/trace_circle.c \
	include/cglab/trace_clip.h src/core/trace_clip.c \
	include/cglab/trace_scan.h src/core/trace_scan.c \
	include/cglab/trace_fill.h src/core/trace_fill.c src/core/trace_span.c \
	src/core/fill_run.h src/core/fill_run.c \
	include/cglab/trace_xform.h src/core/trace_xform.c \
	include/cglab/trace_curve.h src/core/trace_curve.c \
	include/cglab/trace_pipeline.h src/core/trace_pipeline.c \
	include/cglab/prng.h src/core/prng.c \
	include/cglab/exercise.h src/core/exercise.c src/core/exercise_mark.c

## The core's PNG writer, apart: only the program and its tests need libpng.
libcgpng_a_SOURCES = include/cglab/pngout.h src/core/pngout.c \
	include/cglab/apngout.h src/core/apngout.c
libcgpng_a_CFLAGS = $(AM_CFLAGS) $(PNG_CFLAGS)

## Printable pages (src/app/page.h), apart: the one module that includes cairo.
libcgpage_a_SOURCES = src/app/page.h src/app/page_impl.h src/app/page.c src/app/page_table.c
libcgpage_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)

## The shared widgets, the labs and the shell around them: pure C, shared
## by both frontends.  src/ui/ the widgets every lab may use, src/labs/ one
## file per lab (a lab's private helpers in the folder of its name), src/app/
## the shell.
libcgapp_a_SOURCES = \
	src/ui/keys.h src/ui/keys.c \
	src/ui/choice.h src/ui/choice.c \
	src/ui/grow.h src/ui/grow.c \
	src/ui/caption.h src/ui/caption.c \
	src/ui/label.h src/ui/label.c \
	src/ui/polyedit.h src/ui/polyedit.c \
	src/ui/theme.h \
	src/ui/plane.h src/ui/plane.c \
	src/ui/prompt.h src/ui/prompt.c \
	src/ui/zoom.h src/ui/zoom_factors.h src/ui/zoom.c \
	src/ui/question.h src/ui/question.c \
	src/ui/tablepanel.h src/ui/tablepanel.c \
	src/ui/runview.h src/ui/runview.c \
	src/labs/lab.h src/labs/registry.c \
	src/labs/primitives.c \
	src/labs/primitives/clipplanes.h src/labs/primitives/clipplanes.c \
	src/labs/primitives/gallery.h src/labs/primitives/gallery.c \
	src/labs/primitives/pipeview.h src/labs/primitives/pipeview.c \
	src/labs/primitives/matstack.h src/labs/primitives/matstack.c \
	src/labs/lines.c \
	src/labs/circles.c \
	src/labs/fill.c \
	src/labs/fill/fillregion.h src/labs/fill/fillregion.c \
	src/labs/fill/lastfill.h src/labs/fill/lastfill.c \
	src/labs/clipping.c src/labs/clipping/clipping.h \
	src/labs/clipping/clipping_draw.c src/labs/clipping/clipping_steps.c \
	src/labs/transform.c \
	src/labs/curves.c \
	src/labs/anim.c \
	src/app/stepper.h src/app/stepper.c \
	src/app/app.h src/app/app.c \
	src/app/history.h src/app/history.c \
	src/app/journal.h src/app/journal.c src/app/page_trace.h src/app/page_trace.c \
	src/app/icon.h src/app/icon.c \
	src/app/imgformat.h src/app/imgformat.c \
	src/app/menu.h src/app/menu.c \
	src/app/number.h \
	src/app/options.h src/app/options.c \
	src/app/outfile.h src/app/outfile.c \
	src/app/tempfiles.h src/app/tempfiles.c \
	src/app/iopaths.h src/app/iopaths.c \
	src/app/lighttheme.h src/app/lighttheme.c \
	src/app/recolour.h src/app/recolour.c \
	src/app/recorder.h src/app/recorder.c \
	src/app/resources.h src/app/resources.c \
	src/app/replay.h src/app/replay.c \
	src/app/script.h src/app/script.c src/app/script_file.h src/app/script_file.c \
	src/app/stepping.h src/app/stepping.c \
	src/app/exercise_mode.h src/app/exercise_mode.c \
	src/app/shellkeys.h src/app/shellkeys.c src/app/shellkeys_doc.h src/app/shellkeys_doc.c \
	src/app/labkeys_doc.h src/app/labkeys_doc.c \
	src/app/snapshot.h src/app/snapshot.c \
	src/app/userdirs.h src/app/userdirs.c \
	src/app/trace_export.h src/app/trace_export.c \
	src/app/csvread.h src/app/csvread.c \
	src/app/uiscale.h src/app/uiscale.c \
	src/app/helpview.h src/app/helpview.c \
	src/app/home.h src/app/home.c \
	src/app/textboxes.h src/app/textboxes.c

## The two frontends, one library each: neither includes the other.  The
## X frontend uses the app-free Xlib helpers of src/xlib/, which the student
## library (src/graphics/) builds too.
XLIB_HELPERS = \
	src/xlib/backbuffer.h src/xlib/backbuffer.c \
	src/xlib/xerror.h src/xlib/xerror.c \
	src/xlib/wmwindow.h src/xlib/wmwindow.c
libcgheadless_a_SOURCES = src/headless/render.h src/headless/render.c \
	src/headless/trace.h src/headless/trace.c \
	src/headless/exercise.h src/headless/exercise.c src/headless/sheet.h src/headless/sheet.c

libcgx11_a_SOURCES = \
	src/x11/x11.h src/x11/loop.c \
	src/x11/menuwin.h src/x11/menuwin.c \
	src/x11/window.h src/x11/window.c \
	src/x11/xresources.h src/x11/xresources.c \
	$(XLIB_HELPERS)
libcgx11_a_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)

cglab_SOURCES = src/main.c
cglab_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
cglab_LDADD = libcgx11.a libcgheadless.a libcgapp.a libcgpage.a libcgpng.a libcgcore.a $(X11_LIBS) $(PNG_LIBS) $(CAIRO_LIBS) $(LIBS)

## Installed data: the man page, the desktop entry, the icon and the AppStream metadata.
## The man page is config.status's cglab.1.sub with its KEYS IN EVERY LAB
## written from the shell's key table by man-keys; the page is in the
## tarball too.  man-keys runs here, so it is built for the build machine
## with $(CC_FOR_BUILD) (configure.ac), not as one of the host's programs.
man_MANS = cglab.1
EXTRA_DIST += cglab.1 tools/man-keys.c
MAN_KEYS_C_FILES = $(top_srcdir)/tools/man-keys.c $(top_srcdir)/src/app/shellkeys.c \
	$(top_srcdir)/src/app/shellkeys_doc.c $(top_srcdir)/src/ui/keys.c
MAN_KEYS_H_FILES = $(top_srcdir)/src/app/shellkeys.h $(top_srcdir)/src/app/shellkeys_doc.h \
	$(top_srcdir)/src/ui/keys.h $(top_srcdir)/src/ui/zoom_factors.h
man-keys: $(MAN_KEYS_C_FILES) $(MAN_KEYS_H_FILES)
	$(AM_V_CCLD)$(CC_FOR_BUILD) -std=c99 $(WARN_CFLAGS) $(CFLAGS_FOR_BUILD) \
		-I$(top_srcdir)/src -o $@ $(MAN_KEYS_C_FILES)
cglab.1: cglab.1.sub man-keys
	$(AM_V_GEN)./man-keys cglab.1.sub >$@.tmp && mv $@.tmp $@
CLEANFILES += man-keys
DISTCLEANFILES = cglab.1
## The labs' key lists in the LABS section are written from the labs' choice
## tables by man-labs, which links the labs and so runs on the host: not
## during the build but by `make update-man`, into the source tree's
## cglab.1.in; test_fittings fails while the page differs from the tables.
EXTRA_PROGRAMS += man-labs
man_labs_SOURCES = tools/man-labs.c
man_labs_LDADD = libcgapp.a libcgpage.a libcgpng.a libcgcore.a $(PNG_LIBS) $(CAIRO_LIBS) $(LIBS)
CLEANFILES += man-labs$(EXEEXT)
update-man: man-labs$(EXEEXT)
	./man-labs$(EXEEXT) $(srcdir)/cglab.1.in
.PHONY: update-man
desktopdir = $(datadir)/applications
dist_desktop_DATA = data/cglab.desktop
iconsdir = $(datadir)/icons/hicolor/scalable/apps
dist_icons_DATA = data/cglab.svg
metainfodir = $(datadir)/metainfo
dist_metainfo_DATA = data/io.github.cglab.cglab.metainfo.xml

## The whole suite again, built with ASan and UBSan, in a clean copy of the
## distribution (build-sanitizers/), so it works beside an in-tree build.
check-sanitizers:
	rm -rf build-sanitizers
	$(MAKE) $(AM_MAKEFLAGS) distdir distdir=build-sanitizers
	cd build-sanitizers && ./configure -q --enable-sanitizers CC="$(CC)" && $(MAKE) $(AM_MAKEFLAGS) check
.PHONY: check-sanitizers

## Two builds from the distribution tarball, in two directories, give the
## same program; make install prefix=/opt/cglab DESTDIR=... works and the
## installed program runs without its build tree (tools/check-reproducible.sh).
check-reproducible: dist
	$(SHELL) $(top_srcdir)/tools/check-reproducible.sh "$(abs_top_builddir)/$(distdir).tar.gz" "$(MAKE)"
.PHONY: check-reproducible

## The builds distributions make (tools/ci-variants.sh): clang -Werror with
## --disable-static and its own --docdir, --disable-shared --without-check,
## and i386 (gcc -m32), each from make dist's tarball with make check.
check-variants: dist
	$(SHELL) $(top_srcdir)/tools/ci-variants.sh "$(abs_top_builddir)/$(distdir).tar.gz"
.PHONY: check-variants

## libFuzzer targets (clang): built and run for FUZZ_SECONDS each by
## tools/fuzz.sh on a copy of their seed corpora in fuzz/corpus/.  make
## fuzz-seeds makes fuzz_check's (fuzz/corpus/check) again from the fixtures
## of tests/check/, after a fixture or a kind is added.
FUZZ_CC = clang
FUZZ_SECONDS = 20
FUZZ_TARGET_INPUTS = $(libcgcore_a_SOURCES) $(libcgpng_a_SOURCES) $(libcgpage_a_SOURCES) \
	$(libcgapp_a_SOURCES) $(CHECK_JUDGE_SOURCES) $(GRAPHICS_SOURCES) $(XLIB_HELPERS) \
	fuzz/fuzz_replay.c
fuzz:
	$(SHELL) $(top_srcdir)/tools/fuzz.sh "$(FUZZ_CC)" "$(FUZZ_SECONDS)" "$(top_srcdir)" \
		$(FUZZ_TARGET_INPUTS)
fuzz-seeds:
	$(SHELL) $(top_srcdir)/tools/fuzz.sh "$(FUZZ_CC)" seeds "$(top_srcdir)" $(FUZZ_TARGET_INPUTS)
.PHONY: fuzz fuzz-seeds

## The window suites' depth24 cases once more with cglab under valgrind's
## memcheck.  Every test ends cglab the way a user does (WM_DELETE_WINDOW,
## Ctrl+Q, another client destroying the window) and asserts its exit
## status, so a memory error or a definite leak (valgrind exits 99) fails
## it.  Then the net is proven on every run: the menu suite again with an
## invalid read planted by the test-only tests/libxfault.so must fail, and
## fail for that reason.
##
## Then --check's suite (tests/test_check.sh) with cglab under memcheck
## through the wrapper tests/cglab-valgrind: the parent -- compiling and
## starting the sandboxes, the record parser, the judges, the report, and
## the -j jobs it forks -- but not the sandboxes it starts (bwrap and what
## runs in them).  Valgrind writes to valgrind-check.PID.log, so that the
## suite's assertions on cglab's output hold, and its status 99 fails them;
## tests/valgrind.supp names its false reports.  A child that execs after
## an error (a sandbox's, before bwrap) ends with the new program's status,
## not 99: so the logs of every process are read too
## (tools/valgrind-errors.sh), and any error in one fails the target.
VALGRIND = valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
	--show-leak-kinds=definite --quiet
VALGRIND_CHECK = $(VALGRIND) --suppressions=$(abs_top_srcdir)/tests/valgrind.supp \
	--log-file=$(abs_top_builddir)/valgrind-check.%p.log
check-valgrind: all $(X_WINDOW_SUITES:=$(EXEEXT)) tests/libxfault.so
	@test -n "$(X_WINDOW_SUITES)" || { echo "check-valgrind: the X suites need libXtst" >&2; exit 1; }
	for t in $(X_WINDOW_SUITES); do \
		CGLAB_WRAPPER="$(VALGRIND)" CK_RUN_CASE=depth24 $$t$(EXEEXT) || exit 1; \
	done
	@echo "check-valgrind: --check's suite with cglab under valgrind"
	rm -f valgrind-check.*.log
	printf '#!/bin/sh\nexec %s "%s" "$$@"\n' '$(VALGRIND_CHECK)' '$(abs_top_builddir)/cglab$(EXEEXT)' \
		>tests/cglab-valgrind && chmod +x tests/cglab-valgrind
	@CGLAB=$(abs_top_builddir)/tests/cglab-valgrind top_srcdir=$(abs_top_srcdir) \
		top_builddir=$(abs_top_builddir) $(SHELL) $(top_srcdir)/tests/private_tmp.sh \
		$(SHELL) $(top_srcdir)/tests/test_check.sh >test_check-valgrind.log 2>&1 || { \
		grep FAILED test_check-valgrind.log; cat valgrind-check.*.log; \
		echo "check-valgrind: --check under valgrind failed (test_check-valgrind.log)" >&2; exit 1; }
	@tail -n 1 test_check-valgrind.log
	@$(SHELL) $(top_srcdir)/tools/valgrind-errors.sh valgrind-check.*.log || { \
		echo "check-valgrind: valgrind reported an error in a process of --check (above)" >&2; exit 1; }
	@echo "check-valgrind: a planted invalid read must turn it red"
	@out=`CGLAB_WRAPPER="$(VALGRIND)" CGLAB_PLANT=invalid-read CK_RUN_CASE=depth24 \
		tests/test_xmenu$(EXEEXT) 2>&1`; status=$$?; \
	if test $$status -eq 0 || ! echo "$$out" | grep -q "99: valgrind found a memory error"; then \
		echo "$$out"; echo "check-valgrind: the planted invalid read went unnoticed" >&2; exit 1; \
	fi; echo "check-valgrind: the planted invalid read was caught"
CLEANFILES += tests/cglab-valgrind test_check-valgrind.log valgrind-check.*.log
.PHONY: check-valgrind

include tests/Makefile.inc
include src/graphics/Makefile.inc
EXTRA_DIST += fuzz/fuzz_replay.c fuzz/fuzz_replay.h fuzz/fuzz_script.c fuzz/fuzz_events.c fuzz/fuzz_ppm.c fuzz/fuzz_raster.c \
	fuzz/fuzz_check.c fuzz/fuzz_compilemsg.c fuzz/fuzz_graphics.c fuzz/check.dict fuzz/corpus
include bench/Makefile.inc

EXTRA_DIST += autogen.sh README.md LICENSE NEWS BENCHMARKS.md cglab.1.in \
	tools/debian-deps.sh tools/screenshots.sh tools/fuzz.sh tools/soak.sh doc/screenshots \
	tools/check-reproducible.sh tools/ci-variants.sh tools/same-pixels.sh doc/HACKING.md \
	tools/valgrind-errors.sh tools/misc-fixed-glyphs.py tests/valgrind.supp \
	tools/tsan-window.sh tools/pixel-bisect.sh
