#ifndef CGLAB_TESTUTIL_H
#define CGLAB_TESTUTIL_H

/* Shared by the check suites: each defines make_suite(); grid helpers. */

#include <check.h>
#include <stdbool.h>
#include <stdio.h>
#include <sys/types.h>
#include <time.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"

Suite *make_suite(void);

/*
 * test_read_stream reads f from its start to its end, NUL-terminated, on the
 * heap, its length in *len unless len is NULL, and closes f; NULL if f is
 * NULL or cannot be read.  test_read_file does so for the file at path, and
 * test_read_source for a file of the source tree (name under $top_srcdir);
 * test_read_built for a file the build makes (under $top_builddir, else,
 * as a tarball ships it, under $top_srcdir).
 */
char *test_read_stream(FILE *f, size_t *len);
char *test_read_file(const char *path, size_t *len);
char *test_read_source(const char *name);
char *test_read_built(const char *name);

/*
 * test_make_tmpdir creates a fresh directory $TMPDIR/PREFIX-XXXXXX (under
 * /tmp without TMPDIR), its name in dir (n bytes), or fails the test;
 * test_remove_tree removes dir, its files and its folders, making each
 * writable first (a test may have made one read-only).
 */
void test_make_tmpdir(char *dir, size_t n, const char *prefix);
void test_remove_tree(const char *dir);

/*
 * test_enter_workdir makes a fresh directory as test_make_tmpdir does and
 * works in it: the current directory (where pictures and pages are saved
 * without XDG_PICTURES_DIR, which it unsets) and XDG_CONFIG_HOME (so that
 * no user-dirs.dirs of the user's own is read).
 */
void test_enter_workdir(char *dir, size_t n, const char *prefix);

/*
 * test_cpu_ticks reads the CPU time pid has used (utime + stime, in clock
 * ticks) and its state letter (into *state) from /proc; -1 if it cannot.
 */
long test_cpu_ticks(pid_t pid, char *state);

/* test_fixed_now is an app clock (app_set_clock) stopped at 2026-12-13 09:45:01. */
bool test_fixed_now(void *ctx, struct tm *now);

/*
 * test_thick_line draws Borland's THICK_WIDTH line (x0, y0)-(x1, y1) into c
 * by its definition: at each step i of the core's thin line whose bit
 * i % 16 of bits is set, the pixel and its two neighbours across the major
 * axis (above and below when |dx| >= |dy|, else left and right); phase is
 * the style's step at the first pixel (a figure's segments continue it).
 */
void test_thick_line(Canvas *c, int x0, int y0, int x1, int y1, uint32_t bits, int64_t phase,
                     uint32_t color);

/*
 * canvas_from_grid fills c from rows of characters: '.' is 0 (black), any
 * other character is the colour legend[ch] (legend indexes by character).
 */
static inline void canvas_from_grid(Canvas *c, const char *const *rows, const uint32_t *legend)
{
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			c->pixels[y * c->stride + x] = rows[y][x] == '.' ? 0 : legend[(unsigned char)rows[y][x]];
}

/* canvas_matches_grid: '#' where the pixel is `ink`, '.' where it is 0. */
static inline bool canvas_matches_grid(const Canvas *c, const char *const *rows, uint32_t ink)
{
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++) {
			uint32_t want = rows[y][x] == '#' ? ink : 0;
			if (c->pixels[y * c->stride + x] != want) {
				fprintf(stderr, "pixel (%d,%d) is %06x, expected %06x\n", x, y,
				        c->pixels[y * c->stride + x], want);
				return false;
			}
		}
	return true;
}

/* A deterministic generator for the random tests (xorshift64*). */
static inline unsigned long long test_rand(unsigned long long *s)
{
	*s ^= *s >> 12;
	*s ^= *s << 25;
	*s ^= *s >> 27;
	return *s * 2685821657736338717ULL;
}

static inline int test_range(unsigned long long *s, int lo, int hi)
{
	return lo + (int)(test_rand(s) % (unsigned long long)(hi - lo + 1));
}

/*
 * test_convex_hull writes the convex hull of p[0..n-1] (sorted in place)
 * anticlockwise into out (room for n + 1 points), by Andrew's monotone
 * chain, and returns its size.  An oracle for clipping and curve tests.
 */
static inline size_t test_convex_hull(PointF *p, size_t n, PointF *out)
{
	for (size_t i = 1; i < n; i++)
		for (size_t j = i; j > 0 && (p[j].x < p[j - 1].x ||
		                             (p[j].x == p[j - 1].x && p[j].y < p[j - 1].y)); j--) {
			PointF t = p[j];
			p[j] = p[j - 1];
			p[j - 1] = t;
		}
	size_t k = 0;
	for (int pass = 0; pass < 2; pass++) {
		size_t start = k;
		for (size_t ii = 0; ii < n; ii++) {
			PointF q = p[pass ? n - 1 - ii : ii];
			while (k >= start + 2 && (out[k - 1].x - out[k - 2].x) * (q.y - out[k - 2].y) -
			                                 (out[k - 1].y - out[k - 2].y) * (q.x - out[k - 2].x) <= 0)
				k--;
			out[k++] = q;
		}
		k--;
	}
	return k;
}

#endif
