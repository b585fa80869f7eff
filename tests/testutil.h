#ifndef CGLAB_TESTUTIL_H
#define CGLAB_TESTUTIL_H

/* Shared by the check suites: each defines make_suite(); grid helpers. */

#include <check.h>
#include <stdio.h>

#include "cglab/canvas.h"

Suite *make_suite(void);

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

#endif
