## Benchmarks (included from the top Makefile.am): built by `make bench`,
## never by `make check`; they measure, they do not assert.

EXTRA_PROGRAMS += bench/cgbench
bench_cgbench_SOURCES = bench/bench.c bench/bench.h bench/bench_foundation.c bench/bench_lines.c bench/bench_fill.c bench/bench_clip.c bench/bench_curves.c bench/bench_anim.c \
	bench/bench_steps.c bench/bench_fill_steps.c bench/bench_graphics.c bench/bench_check.c \
	tests/xvfb.c tests/xvfb.h
bench_cgbench_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS) -O2
bench_cgbench_CPPFLAGS = $(AM_CPPFLAGS) -DCGLAB_BIN='"$(abs_top_builddir)/cglab$(EXEEXT)"' \
	-DGFXBENCH='"$(abs_top_builddir)/bench/gfxbench$(EXEEXT)"'
bench_cgbench_LDADD = libcgx11.a libcgapp.a libcgpage.a libcgpng.a libcgcore.a $(X11_LIBS) $(PNG_LIBS) $(CAIRO_LIBS) $(LIBS)
## The comparison with OpenCV's flood fill: a C++ wrapper, linked by the C++
## compiler, only when configure found OpenCV.
if HAVE_OPENCV
bench_cgbench_SOURCES += bench/cvfill.cpp bench/cvfill.h
bench_cgbench_CPPFLAGS += -DCGBENCH_OPENCV
bench_cgbench_CXXFLAGS = $(OPENCV_CFLAGS) -O2
bench_cgbench_LDADD += $(OPENCV_LIBS)
bench_cgbench_LINK = $(CXXLINK)
else
bench_cgbench_LINK = $(LINK)
endif

## The graphics section's program: a graphics.h program linked with the
## library as make check links its examples (statically).  With
## GFXBENCH_BASELINE=REV (a git revision), gfxbench-base.sh builds the same
## program against that revision's library, and the section runs both.
EXTRA_PROGRAMS += bench/gfxbench
bench_gfxbench_SOURCES = bench/gfxbench.c
bench_gfxbench_CPPFLAGS = -I$(top_srcdir)/src/graphics
bench_gfxbench_LDFLAGS = $(AM_LDFLAGS) -static
bench_gfxbench_LDADD = libcglab-graphics.la
EXTRA_DIST += bench/gfxbench-base.sh
GFXBENCH_BASELINE =

## With GFXBENCH_PEER_CFLAGS and GFXBENCH_PEER_LIBS (the compile and link
## flags of another graphics.h library, built by hand: BENCHMARKS.md says
## how SDL_bgi was), the same program is built against it as
## bench/gfxbench-peer, and the section runs it too, round by round.
GFXBENCH_PEER_CFLAGS =
GFXBENCH_PEER_LIBS =

.PHONY: bench bench-baseline bench-peer
bench-baseline:
	$(AM_V_GEN)rm -f bench/gfxbench-base$(EXEEXT) bench/gfxbench-base$(EXEEXT).rev; \
	if test -n "$(GFXBENCH_BASELINE)"; then \
	  $(SHELL) $(srcdir)/bench/gfxbench-base.sh "$(GFXBENCH_BASELINE)" "$(abs_top_srcdir)" \
	    bench/gfxbench-base$(EXEEXT) "$(CC)" \
	    "$(AM_CFLAGS) $(X11_CFLAGS) -pthread $(CFLAGS)" "$(X11_LIBS) $(PNG_LIBS) $(LIBS) -lm"; \
	fi

bench-peer:
	$(AM_V_GEN)rm -f bench/gfxbench-peer$(EXEEXT); \
	if test -n "$(GFXBENCH_PEER_LIBS)"; then \
	  $(CC) $(CFLAGS) $(GFXBENCH_PEER_CFLAGS) $(srcdir)/bench/gfxbench.c \
	    $(GFXBENCH_PEER_LIBS) -o bench/gfxbench-peer$(EXEEXT); \
	else \
	  echo "make bench: no peer library (GFXBENCH_PEER_CFLAGS=... GFXBENCH_PEER_LIBS=... adds one)"; \
	fi

bench: bench/cgbench$(EXEEXT) bench/gfxbench$(EXEEXT) cglab$(EXEEXT) bench-baseline bench-peer
	./bench/cgbench$(EXEEXT)

CLEANFILES += bench/cgbench$(EXEEXT) bench/gfxbench$(EXEEXT) bench/gfxbench-base$(EXEEXT) \
	bench/gfxbench-base$(EXEEXT).rev bench/gfxbench-peer$(EXEEXT)
