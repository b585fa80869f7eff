#ifndef CGLAB_PRNG_H
#define CGLAB_PRNG_H

/*
 * The exercises' random numbers: SplitMix64 (Steele, Lea and Flood,
 * "Fast splittable pseudorandom number generators", OOPSLA 2014; the
 * reference code is Vigna's splitmix64.c).  The state is one 64-bit word
 * advanced by the golden-ratio increment 0x9e3779b97f4a7c15 and each
 * output is that word mixed (xor-shifts and two multiplications, all mod
 * 2^64), so the same seed gives the same numbers on every machine and
 * compiler: no rand(), no floating point, nothing the C library chooses.
 *
 * prng_below draws a whole number in [0, n) without the bias of a bare
 * remainder: a draw below 2^64 mod n is thrown away and drawn again (the
 * draws kept are a whole number of runs of n; at most one in two is
 * thrown away, for any n), and the kept draw's remainder mod n is taken.
 */

#include <stdint.h>

typedef struct {
	uint64_t state;
} Prng;

void prng_seed(Prng *g, uint64_t seed);
uint64_t prng_next(Prng *g);
/* prng_below is uniform in [0, n), n >= 1. */
uint64_t prng_below(Prng *g, uint64_t n);
/* prng_range is uniform in [lo, hi], lo <= hi. */
int prng_range(Prng *g, int lo, int hi);

#endif
