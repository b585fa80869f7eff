#include "cglab/prng.h"

void prng_seed(Prng *g, uint64_t seed)
{
	g->state = seed;
}

/* Vigna's splitmix64.c, next(). */
uint64_t prng_next(Prng *g)
{
	uint64_t z = (g->state += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

uint64_t prng_below(Prng *g, uint64_t n)
{
	/* 2^64 mod n, computed in 64 bits: (2^64 - n) mod n. */
	uint64_t reject_below = (0 - n) % n;
	for (;;) {
		uint64_t v = prng_next(g);
		/* v is accepted from 2^64 mod n up: the accepted values are a whole
		 * number of runs of n, so each remainder is equally likely. */
		if (v >= reject_below)
			return v % n;
	}
}

int prng_range(Prng *g, int lo, int hi)
{
	return lo + (int)prng_below(g, (uint64_t)((int64_t)hi - lo) + 1);
}
