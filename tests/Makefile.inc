## Test suites (included from the top Makefile.am).
##
## One check suite per module; each program runs its suite and exits 0 only
## if every test passed.  test_xoracle compares the core with the X server's
## own rasterizer; the X suites drive the real window, by concern:
## test_xstart (start-up and pixels), test_xmenu (the popup menu),
## test_xinput (input, time and sleep) and test_xfaults (closing, killing,
## memory and MIT-SHM failures).  All start a private Xvfb and skip (exit 77)
## when none is installed.  Whatever is missing is reported as a SKIP, never
## left out of the list: without check no suite can be built and
## tests/no_check.sh reports them all skipped; without libXtst the window
## suites are built from tests/skip.c.

UNIT_SUITES = tests/test_canvas tests/test_circle tests/test_clip tests/test_curve \
	tests/test_fill tests/test_font tests/test_ppm tests/test_line tests/test_polyfill \
	tests/test_xform tests/test_imm tests/test_pixfmt tests/test_script tests/test_script_file tests/test_menu \
	tests/test_options tests/test_shell tests/test_lab_primitives tests/test_lab_lines \
	tests/test_lab_circles tests/test_lab_fill tests/test_lab_clipping tests/test_lab_transform \
	tests/test_lab_curves tests/test_lab_anim \
	tests/test_stepview tests/test_trace tests/test_trace_more tests/test_fittings tests/test_lab_steps \
	tests/test_pipeline tests/test_lab_pipeline
UNIT_SUITES += tests/test_png tests/test_recorder tests/test_resources
UNIT_SUITES += tests/test_lab_runview
## Undo's history: repeats as one entry, the log bounded.
UNIT_SUITES += tests/test_history
## SIGTERM at each point of a snapshot's writing leaves no file (open and
## fclose interposed by the test itself, the real ones found with dlsym).
UNIT_SUITES += tests/test_snapshot_signals
tests_test_snapshot_signals_LDADD = $(TEST_LIBS) $(DL_LIBS)
## The XDG user directories and UTF-8 text.
UNIT_SUITES += tests/test_userdirs tests/test_utf8
## --check's report escaping, the compiler's messages it keeps and its
## scratch files (no cglab process, no sandbox).
UNIT_SUITES += tests/test_check_safety
tests_test_check_safety_SOURCES = tests/test_check_safety.c src/check/escape.c \
	src/check/compilemsg.c src/check/scratch.c
## fuzz_check's seeds (fuzz/corpus/check) against the one list of kinds.
UNIT_SUITES += tests/test_check_corpus
tests_test_check_corpus_SOURCES = tests/test_check_corpus.c $(CHECK_JUDGE_SOURCES)
UNIT_SUITES += tests/test_lab_fill_leak tests/test_lab_fill_steps
## The Fill lab's table is compared with the headless --trace frontend itself.
tests_test_lab_fill_steps_LDADD = libcgheadless.a $(TEST_LIBS)
UNIT_SUITES += tests/test_clip_convex tests/test_lab_clipping_more
UNIT_SUITES += tests/test_textlog tests/test_text_layout
## Printable pages, read back with poppler's pdftotext and pdfinfo.
UNIT_SUITES += tests/test_page tests/test_journal
## Every lab's trace table in the window at three sizes: every column reachable.
UNIT_SUITES += tests/test_tableview
UNIT_SUITES += tests/test_exercise
## A task's statement in a student's words; the rows and cells a sheet gives.
UNIT_SUITES += tests/test_exercise_words
## The exercise mode in the window's labs, driven by event scripts.
UNIT_SUITES += tests/test_lab_exercise tests/test_lab_exercise_typed
## Exercise tasks posed in the labs: each lab's run on a task is its key.
UNIT_SUITES += tests/test_lab_pose
## Typed inputs draw what the clicks giving the same values draw.
UNIT_SUITES += tests/test_lab_typed
## The canvas suite again, on a canvas built without its run-time-chosen
## AVX2 span fill, so that the baseline paths are tested on every processor.
UNIT_SUITES += tests/test_canvas_baseline
tests_test_canvas_baseline_SOURCES = tests/test_canvas.c src/core/canvas.c
tests_test_canvas_baseline_CPPFLAGS = $(AM_CPPFLAGS) -DCANVAS_NO_AVX2
X_WINDOW_SUITES = tests/test_xstart tests/test_xmenu tests/test_xinput tests/test_xfaults
X_SUITES = tests/test_xoracle $(X_WINDOW_SUITES)
SCRIPT_TESTS = tests/test_cli.sh tests/test_install.sh tests/test_trace_cli.sh
SCRIPT_TESTS += tests/test_records.sh tests/test_metainfo.sh
## The include graph follows the layers of the design.
SCRIPT_TESTS += tests/test_layers.sh
## tools/pixel-bisect.sh names the commits that changed a picture.
SCRIPT_TESTS += tests/test_pixel_bisect.sh
SCRIPT_TESTS += tests/test_outputs.sh
## graphics.h's headers, its manual page and the lab-program corpus agree.
SCRIPT_TESTS += tests/test_api_docs.sh
## The shared library's own calls of its API bypass the PLT (-Bsymbolic-functions).
SCRIPT_TESTS += tests/test_graphics_plt.sh
## The journal page, read back with poppler (pdftotext, pdfinfo, pdfimages).
SCRIPT_TESTS += tests/test_journal_cli.sh
## A lab's Undo history filled (CGLAB_HISTORY_MAX): Undo says so, the work goes on.
SCRIPT_TESTS += tests/test_undo_full.sh
SCRIPT_TESTS += tests/test_exercise_cli.sh
SCRIPT_TESTS += tests/test_exercise_sheet.sh
X_SUITES += tests/test_xrecord tests/test_xresources
X_SUITES += tests/test_xsteps tests/test_xfill

## The Primitives lab's pipeline against Mesa's software OpenGL (OSMesa),
## pixel for pixel on random cases; it needs no check.
GL_ORACLE = tests/test_gloracle
if HAVE_OSMESA
tests_test_gloracle_SOURCES = tests/test_gloracle.c
tests_test_gloracle_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_gloracle_CFLAGS = $(AM_CFLAGS) $(OSMESA_CFLAGS)
tests_test_gloracle_LDADD = libcgcore.a $(OSMESA_LIBS) $(LIBS)
else
tests_test_gloracle_SOURCES = tests/skip.c
tests_test_gloracle_CPPFLAGS = $(AM_CPPFLAGS) -DSKIP_REASON='"OSMesa (libosmesa6-dev) was not found by configure"'
endif

check_DATA = tests/libsandboxfault.so
if HAVE_CHECK
TESTS = $(UNIT_SUITES) $(X_SUITES) $(SCRIPT_TESTS) $(GL_ORACLE)
check_PROGRAMS = $(UNIT_SUITES) $(X_SUITES) $(GL_ORACLE)
check_LIBRARIES = tests/libtestmain.a tests/libxoracle.a tests/libxdrive.a
if HAVE_XTST
check_LIBRARIES += tests/libxrun.a
check_DATA += tests/libxfault.so
endif
else
TESTS = tests/no_check.sh $(SCRIPT_TESTS) $(GL_ORACLE)
check_PROGRAMS = $(GL_ORACLE)
endif

## The environment of every test: where the program and the trees are, one
## timeout for every check test (generous, for loaded build machines; no
## suite sets its own), and a sanitizer exit status (86) that no tested path
## expects, so a memory error or undefined behaviour can never pass as an
## expected failure; LeakSanitizer skips only fontconfig's own allocations
## (tests/lsan.supp), which cairo's text for the journal pages makes.
AM_TESTS_ENVIRONMENT = CGLAB=$(abs_top_builddir)/cglab$(EXEEXT); export CGLAB; \
	top_srcdir=$(abs_top_srcdir); export top_srcdir; \
	top_builddir=$(abs_top_builddir); export top_builddir; MAKE="$(MAKE)"; export MAKE; \
	CK_DEFAULT_TIMEOUT=300; export CK_DEFAULT_TIMEOUT; \
	ASAN_OPTIONS="$${ASAN_OPTIONS:+$$ASAN_OPTIONS:}exitcode=86"; export ASAN_OPTIONS; \
	UBSAN_OPTIONS="$${UBSAN_OPTIONS:+$$UBSAN_OPTIONS:}halt_on_error=1:exitcode=86"; export UBSAN_OPTIONS; \
	LSAN_OPTIONS="$${LSAN_OPTIONS:+$$LSAN_OPTIONS:}suppressions=$(abs_top_srcdir)/tests/lsan.supp:print_suppressions=0"; export LSAN_OPTIONS;

## Every test runs with a private, empty TMPDIR and fails if it leaves
## anything there (tests/private_tmp.sh).
TEST_EXTENSIONS = .sh
LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/private_tmp.sh
SH_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/private_tmp.sh $(SHELL)

## The default for every program without its own: the suites.  (cglab and
## the benchmarks set their own _LDADD.)
TEST_LIBS = tests/libtestmain.a libcgapp.a libcgpage.a libcgpng.a libcgcore.a $(CHECK_LIBS) $(PNG_LIBS) $(CAIRO_LIBS) $(LIBS)
LDADD = $(TEST_LIBS)
tests_libtestmain_a_SOURCES = tests/check_main.c tests/testutil.h tests/testutil.c tests/labutil.h \
	tests/exerciseutil.h \
	tests/xvfb.c tests/xvfb.h

## The X suites also need Xlib, and the window suites XTest.
X_TEST_LIBS = tests/libxoracle.a $(TEST_LIBS) $(X11_LIBS)
tests_libxoracle_a_SOURCES = tests/xoracle.c tests/xoracle.h
tests_libxoracle_a_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_test_xoracle_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_test_xoracle_LDADD = $(X_TEST_LIBS)

## The suites for pictures, records and resources (xdrive.c: cglab as a child process).
## tests/pngdecode.c: libpng's reader, the oracle of test_png, test_xrecord and test_bgi_anim.
tests_test_png_SOURCES = tests/test_png.c tests/pngdecode.c tests/pngdecode.h
tests_test_png_CFLAGS = $(AM_CFLAGS) $(PNG_CFLAGS)
tests_libxdrive_a_SOURCES = tests/xdrive.c tests/xdrive.h
tests_libxdrive_a_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
X_DRIVE_CPPFLAGS = $(AM_CPPFLAGS) -DCGLAB_BIN='"$(abs_top_builddir)/cglab$(EXEEXT)"'
tests_test_xresources_CPPFLAGS = $(X_DRIVE_CPPFLAGS)
tests_test_xresources_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_test_xresources_LDADD = tests/libxdrive.a $(X_TEST_LIBS)
## The bitmap font's non-ASCII glyphs against the X server's misc-fixed fonts (xfonts-base).
X_SUITES += tests/test_xglyphs
tests_test_xglyphs_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_test_xglyphs_LDADD = $(X_TEST_LIBS)
## The window's X conventions, against xclock's (x11-apps).
X_SUITES += tests/test_xconventions
tests_test_xconventions_CPPFLAGS = $(X_DRIVE_CPPFLAGS)
tests_test_xconventions_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_test_xconventions_LDADD = tests/libxdrive.a $(X_TEST_LIBS)

## The window suites share xrun.c; xfault.c is an LD_PRELOAD library of
## planted faults (a refused XShmAttach, a stop before it, an invalid read),
## built only for the tests so that cglab itself has no test hooks.  It is
## built without the sanitizers: it is loaded before their runtime.
X_TEST_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
X_RUN_CPPFLAGS = $(AM_CPPFLAGS) -DCGLAB_BIN='"$(abs_top_builddir)/cglab$(EXEEXT)"' \
	-DCGLAB_FAULT_LIB='"$(abs_top_builddir)/tests/libxfault.so"'
tests_libxrun_a_SOURCES = tests/xrun.c tests/xrun.h
tests_libxrun_a_CPPFLAGS = $(X_RUN_CPPFLAGS)
tests_libxrun_a_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
## The compiler builds it directly, not libtool: libtool refuses any shared
## object when configured with --disable-shared.
tests/libxfault.so: tests/xfault.c tests/plantlist.h
	$(AM_V_CCLD)$(MKDIR_P) tests && \
	$(CC) -std=c99 $(WARN_CFLAGS) $(X11_CFLAGS) $(CPPFLAGS) $(CFLAGS) -fPIC -shared $(LDFLAGS) \
		-o $@ $(srcdir)/tests/xfault.c $(X11_LIBS) $(DL_LIBS)
CLEANFILES += tests/libxfault.so
EXTRA_DIST += tests/xfault.c tests/lsan.supp

## tests/sandboxfault.c, the same for --check's sandbox: the layers that are
## cglab's own calls (the uid drop, the undumpable flag, the limits, the
## program's output on /dev/null), taken out from outside by
## tests/test_check_attacks.sh.  Built the same way, without the sanitizers.
tests/libsandboxfault.so: tests/sandboxfault.c tests/plantlist.h
	$(AM_V_CCLD)$(MKDIR_P) tests && \
	$(CC) -std=c99 $(WARN_CFLAGS) $(CPPFLAGS) $(CFLAGS) -fPIC -shared $(LDFLAGS) \
		-o $@ $(srcdir)/tests/sandboxfault.c $(DL_LIBS)
CLEANFILES += tests/libsandboxfault.so
EXTRA_DIST += tests/sandboxfault.c tests/plantlist.h

## The suites that drive the window through XTest, each built from its
## source with libXtst, or from tests/skip.c (a skip naming the reason)
## without it.  Automake takes every program's _SOURCES and per-program
## flags literally, one set for each branch: one defined in a branch only
## is empty in the other, not the default (tests/NAME.c, AM_CPPFLAGS), and
## no pattern or loop makes them; so each suite is written in both.
if HAVE_XTST
X_RUN_LIBS = tests/libxrun.a tests/libxdrive.a $(X_TEST_LIBS) $(XTST_LIBS)
tests_test_xstart_SOURCES = tests/test_xstart.c
tests_test_xstart_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xstart_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xstart_LDADD = $(X_RUN_LIBS)
tests_test_xmenu_SOURCES = tests/test_xmenu.c
tests_test_xmenu_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xmenu_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xmenu_LDADD = $(X_RUN_LIBS)
tests_test_xinput_SOURCES = tests/test_xinput.c
tests_test_xinput_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xinput_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xinput_LDADD = $(X_RUN_LIBS)
tests_test_xfaults_SOURCES = tests/test_xfaults.c
tests_test_xfaults_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xfaults_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xfaults_LDADD = $(X_RUN_LIBS)
tests_test_xrecord_SOURCES = tests/test_xrecord.c tests/pngdecode.c tests/pngdecode.h
tests_test_xrecord_CPPFLAGS = $(X_DRIVE_CPPFLAGS)
tests_test_xrecord_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS) $(PNG_CFLAGS)
tests_test_xrecord_LDADD = tests/libxdrive.a $(X_TEST_LIBS) $(XTST_LIBS)
tests_test_xsteps_SOURCES = tests/test_xsteps.c
tests_test_xsteps_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xsteps_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xsteps_LDADD = $(X_RUN_LIBS)
tests_test_xfill_SOURCES = tests/test_xfill.c
tests_test_xfill_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xfill_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xfill_LDADD = $(X_RUN_LIBS)
tests_test_xclipping_SOURCES = tests/test_xclipping.c
tests_test_xclipping_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xclipping_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xclipping_LDADD = $(X_RUN_LIBS)
tests_test_xtyped_SOURCES = tests/test_xtyped.c
tests_test_xtyped_CPPFLAGS = $(AM_CPPFLAGS)
tests_test_xtyped_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xtyped_LDADD = $(X_RUN_LIBS)
tests_test_xdesktop_SOURCES = tests/test_xdesktop.c
tests_test_xdesktop_CPPFLAGS = $(X_DRIVE_CPPFLAGS)
tests_test_xdesktop_CFLAGS = $(X_TEST_CFLAGS) $(XTST_CFLAGS)
tests_test_xdesktop_LDADD = tests/libxdrive.a $(X_TEST_LIBS) $(XTST_LIBS)
else
X_SKIP_CPPFLAGS = $(AM_CPPFLAGS) -DSKIP_REASON='"libXtst was not found by configure"'
tests_test_xstart_SOURCES = tests/skip.c
tests_test_xstart_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xstart_LDADD =
tests_test_xmenu_SOURCES = tests/skip.c
tests_test_xmenu_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xmenu_LDADD =
tests_test_xinput_SOURCES = tests/skip.c
tests_test_xinput_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xinput_LDADD =
tests_test_xfaults_SOURCES = tests/skip.c
tests_test_xfaults_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xfaults_LDADD =
tests_test_xrecord_SOURCES = tests/skip.c
tests_test_xrecord_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xrecord_LDADD =
tests_test_xsteps_SOURCES = tests/skip.c
tests_test_xsteps_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xsteps_LDADD =
tests_test_xfill_SOURCES = tests/skip.c
tests_test_xfill_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xfill_LDADD =
tests_test_xclipping_SOURCES = tests/skip.c
tests_test_xclipping_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xclipping_LDADD =
tests_test_xtyped_SOURCES = tests/skip.c
tests_test_xtyped_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xtyped_LDADD =
tests_test_xdesktop_SOURCES = tests/skip.c
tests_test_xdesktop_CPPFLAGS = $(X_SKIP_CPPFLAGS)
tests_test_xdesktop_LDADD =
endif

EXTRA_DIST += $(SCRIPT_TESTS) tests/harness.sh tests/no_check.sh tests/private_tmp.sh \
	tests/suite_count.sh tests/test_gloracle.c tests/api-effects.txt

## After the suite: every entry of TESTS left one result of its own, in a
## log no other test writes (tests/suite_count.sh), so that TOTAL is the
## number of tests listed and each of them ran.
check-local: check-TESTS
	@$(SHELL) $(top_srcdir)/tests/suite_count.sh $(TESTS) -- $(TEST_LOGS)

## A failing oracle test leaves its images in the build directory for a person to look at.
CLEANFILES += cglab-*-ours.ppm cglab-*-x.ppm cglab-*-diff.ppm

## The Clipping lab's window input: the viewport dragged and typed, a convex window.
X_SUITES += tests/test_xclipping  # built in the HAVE_XTST block above

## Typed inputs in the window: keys typed through XTest draw what the clicks draw.
X_SUITES += tests/test_xtyped  # built in the HAVE_XTST block above

## The desktop suites: the interface scale, small windows, and the window on
## small and HiDPI screens (an X suite, built from tests/skip.c without XTest).
UNIT_SUITES += tests/test_uiscale tests/test_smallwin
X_SUITES += tests/test_xdesktop  # built in the HAVE_XTST block above

## Lab programs in the styles of Turbo C and WinBGIm (tests/bgi/: void main,
## conio.h and dos.h, initgraph with a DOS path, scanf, while (!kbhit()), C++),
## built as a student builds them: only the include directory that
## `pkg-config --cflags cglab-graphics` names, no warnings asked for but
## void main's silenced (VOID_MAIN_CFLAGS), linked with the library.  tests/test_bgi runs each
## one headless and asserts its picture and output.  tests/bgi/README says
## why the programs repeat each other.
EXTRA_DIST += tests/bgi/README tests/test_check_modes.sh
BGI_C_CORPUS = tests/bgi/ball tests/bgi/endless tests/bgi/menu tests/bgi/lineinput tests/bgi/clock tests/bgi/randoms tests/bgi/flipbook \
	tests/bgi/patterns tests/bgi/piechart tests/bgi/images tests/bgi/palette tests/bgi/styles \
	tests/bgi/fonts tests/bgi/pages tests/bgi/thick tests/bgi/leftovers tests/bgi/textscreen tests/bgi/walker \
	tests/bgi/thickarcs tests/bgi/smiley tests/bgi/bresenham tests/bgi/traffic \
	tests/bgi/hilbert tests/bgi/midcircle \
	tests/bgi/dda tests/bgi/cohen tests/bgi/bezier tests/bgi/analog tests/bgi/rain tests/bgi/solar \
	tests/bgi/barchart tests/bgi/boundary tests/bgi/flood8 tests/bgi/midellipse tests/bgi/flag tests/bgi/hut \
	tests/bgi/chess tests/bgi/sine tests/bgi/sierpinski tests/bgi/concentric tests/bgi/olympic tests/bgi/car tests/bgi/bounce \
	tests/bgi/sysinfo tests/bgi/textgraph tests/bgi/siren tests/bgi/drivers tests/bgi/scanfill tests/bgi/piefan \
	tests/bgi/fanspin tests/bgi/crtmode
BGI_CXX_CORPUS = tests/bgi/winbgim tests/bgi/modes tests/bgi/koch tests/bgi/transform
BGI_CORPUS = $(BGI_C_CORPUS) $(BGI_CXX_CORPUS)
## Each is built by the suffix rule for its source (tests/bgi/NAME.c, or
## .cc for the C++ ones), compiled and linked in one step as a program of
## the library is linked (GFX_PROG_LINK), rather than as an automake
## program each with its five lines of flags; a change to the library or
## its headers rebuilds them all.
BGI_CPPFLAGS = -I$(top_srcdir)/src/graphics
BGI_CFLAGS = $(SAN_CFLAGS) $(VOID_MAIN_CFLAGS)
BGI_LIB = libcglab-graphics.la
BGI_LINK = $(LIBTOOL) $(AM_V_lt) $(AM_LIBTOOLFLAGS) $(LIBTOOLFLAGS) --mode=link
EXTRA_DIST += $(BGI_C_CORPUS:=.c) $(BGI_CXX_CORPUS:=.cc)
CLEANFILES += $(BGI_CORPUS)
$(BGI_CORPUS): $(BGI_LIB) $(cglabinclude_HEADERS)
SUFFIXES = .cc
.c:
	$(AM_V_CCLD)$(MKDIR_P) $(@D) && $(BGI_LINK) --tag=CC $(CC) $(BGI_CPPFLAGS) $(CPPFLAGS) \
		$(BGI_CFLAGS) $(CFLAGS) $(GFX_PROG_LINK) $(LDFLAGS) -o $@ $< $(BGI_LIB) $(LIBS)
.cc:
	$(AM_V_CXXLD)$(MKDIR_P) $(@D) && $(BGI_LINK) --tag=CXX $(CXX) $(BGI_CPPFLAGS) $(CPPFLAGS) \
		$(SAN_CFLAGS) $(CXXFLAGS) $(GFX_PROG_LINK) $(LDFLAGS) -o $@ $< $(BGI_LIB) $(LIBS)
if HAVE_CHECK
check_DATA += $(BGI_CORPUS)
check_PROGRAMS += tests/test_bgi
TESTS += tests/test_bgi
tests_test_bgi_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"' \
	-DHERSHEY_FONTS_DIR='"$(HERSHEY_FONTS_DIR)"'
tests_test_bgi_SOURCES = tests/test_bgi.c tests/bgioracle.h tests/bgioracle.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_LDADD = $(TEST_LIBS)
## --check's record library against the library: drivers.c's every mode.
TESTS += tests/test_check_modes.sh
## Animated PNGs of the corpus's animations, read back with libpng;
## THICK_WIDTH arcs and pie slices.
check_PROGRAMS += tests/test_bgi_anim tests/test_bgi_arcs
TESTS += tests/test_bgi_anim tests/test_bgi_arcs
## The effects of the calls the other suites only call (fillellipse, sound).
check_PROGRAMS += tests/test_bgi_effects
TESTS += tests/test_bgi_effects
tests_test_bgi_effects_SOURCES = tests/test_bgi_effects.c tests/bgioracle.h tests/bgioracle.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_effects_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_effects_LDADD = $(TEST_LIBS)
## Lab programs of the kinds courses hand out (Bresenham, a midpoint circle, a traffic
## light, Koch, Hilbert).
check_PROGRAMS += tests/test_bgi_labs
TESTS += tests/test_bgi_labs
tests_test_bgi_labs_SOURCES = tests/test_bgi_labs.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_labs_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_labs_LDADD = $(TEST_LIBS)
## Geometry labs (a float DDA, Cohen-Sutherland with outcodes, a C++ triangle's
## transformations, a Bezier curve), against exact arithmetic, the core and the curve.
check_PROGRAMS += tests/test_bgi_geometry
TESTS += tests/test_bgi_geometry
tests_test_bgi_geometry_SOURCES = tests/test_bgi_geometry.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_geometry_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_geometry_LDADD = $(TEST_LIBS)
## Animated scenes (an analog clock, a man in the rain, a solar system), their
## last frames computed from what they must show.
check_PROGRAMS += tests/test_bgi_scenes
TESTS += tests/test_bgi_scenes
tests_test_bgi_scenes_SOURCES = tests/test_bgi_scenes.c tests/bgioracle.h tests/bgioracle.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_scenes_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_scenes_LDADD = $(TEST_LIBS)
## Still pictures of first labs (bar3d charts, recursive fills, a float midpoint
## ellipse, a flag, a hut, a chessboard, waves, Sierpinski, circles, rings).
check_PROGRAMS += tests/test_bgi_drawings
TESTS += tests/test_bgi_drawings
tests_test_bgi_drawings_SOURCES = tests/test_bgi_drawings.c tests/bgioracle.h tests/bgioracle.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_drawings_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_drawings_LDADD = $(TEST_LIBS)
tests_test_bgi_arcs_SOURCES = tests/test_bgi_arcs.c tests/bgirun.h tests/bgirun.c
tests_test_bgi_arcs_CPPFLAGS = $(AM_CPPFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_arcs_LDADD = $(TEST_LIBS)
tests_test_bgi_anim_SOURCES = tests/test_bgi_anim.c tests/bgirun.h tests/bgirun.c \
	tests/pngdecode.c tests/pngdecode.h tests/bgioracle.h tests/bgioracle.c
tests_test_bgi_anim_CPPFLAGS = $(AM_CPPFLAGS) $(PNG_CFLAGS) -DBGI_CORPUS_DIR='"$(abs_top_builddir)/tests/bgi"'
tests_test_bgi_anim_LDADD = $(TEST_LIBS)
endif
