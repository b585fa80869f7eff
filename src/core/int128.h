#ifndef CGLAB_INT128_H
#define CGLAB_INT128_H

/*
 * Exact 128-bit signed integers in two 64-bit halves, on every target
 * (private to the core).  The trace tables (trace_line.c) state exact
 * values of the rasterizers' rules, whose numerators reach 2^65 and more;
 * intmath.h's Wide is __int128 only where the compiler has one and an
 * inexact long double elsewhere (i386), so the tables use this instead.
 * Plain C, two's complement in the halves; no speed is asked of it.
 */

#include <stdbool.h>
#include <stdint.h>

typedef struct {
	uint64_t hi, lo; /* the value is hi 2^64 + lo, hi read as signed */
} Int128;

static inline Int128 i128_of(int64_t v)
{
	return (Int128){v < 0 ? UINT64_MAX : 0, (uint64_t)v};
}

static inline bool i128_negative(Int128 a)
{
	return a.hi >> 63;
}

static inline bool i128_is_zero(Int128 a)
{
	return (a.hi | a.lo) == 0;
}

static inline Int128 i128_add(Int128 a, Int128 b)
{
	uint64_t lo = a.lo + b.lo;
	return (Int128){a.hi + b.hi + (lo < a.lo), lo};
}

static inline Int128 i128_neg(Int128 a)
{
	return i128_add((Int128){~a.hi, ~a.lo}, i128_of(1));
}

static inline Int128 i128_sub(Int128 a, Int128 b)
{
	return i128_add(a, i128_neg(b));
}

/* a 2^s for 0 <= s < 64 (the caller keeps the result within 127 bits). */
static inline Int128 i128_shl(Int128 a, int s)
{
	if (s == 0)
		return a;
	return (Int128){(a.hi << s) | (a.lo >> (64 - s)), a.lo << s};
}

/* The full product of two 64-bit magnitudes, from four 32x32-bit products. */
static inline Int128 u128_mul(uint64_t a, uint64_t b)
{
	uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
	uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
	uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
	return (Int128){p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & 0xffffffffu)};
}

/* |v| as an unsigned 64-bit number (INT64_MIN included). */
static inline uint64_t u64_abs(int64_t v)
{
	return v < 0 ? 0 - (uint64_t)v : (uint64_t)v;
}

static inline Int128 i128_mul(int64_t a, int64_t b)
{
	Int128 p = u128_mul(u64_abs(a), u64_abs(b));
	return (a < 0) != (b < 0) ? i128_neg(p) : p;
}

/*
 * The magnitude a of a non-negative value divided by 0 < d < 2^63: the
 * quotient (assumed below 2^64, as the callers' are) and *rem, by binary
 * long division (the remainder stays below 2d, so it fits).
 */
static inline uint64_t u128_divmod(Int128 a, uint64_t d, uint64_t *rem)
{
	uint64_t q = 0, r = 0;
	for (int bit = 127; bit >= 0; bit--) {
		uint64_t b = bit >= 64 ? (a.hi >> (bit - 64)) & 1 : (a.lo >> bit) & 1;
		r = (r << 1) | b;
		q <<= 1;
		if (r >= d) {
			r -= d;
			q |= 1;
		}
	}
	*rem = r;
	return q;
}

/* floor(a / d) for 0 < d < 2^63, result assumed to fit int64; *mod gets a mod d in [0, d). */
static inline int64_t i128_floor_divmod(Int128 a, int64_t d, int64_t *mod)
{
	bool neg = i128_negative(a);
	uint64_t r, q = u128_divmod(neg ? i128_neg(a) : a, (uint64_t)d, &r);
	if (!neg) {
		*mod = (int64_t)r;
		return (int64_t)q;
	}
	/* -(q d + r) = -(q + 1) d + (d - r) when r != 0. */
	*mod = r ? d - (int64_t)r : 0;
	return r ? -(int64_t)q - 1 : -(int64_t)q;
}

/* a as a long double, rounded once (the halves convert exactly, the sum rounds). */
static inline long double i128_to_ld(Int128 a)
{
	bool neg = i128_negative(a);
	Int128 m = neg ? i128_neg(a) : a;
	long double v = (long double)m.hi * 18446744073709551616.0L + (long double)m.lo;
	return neg ? -v : v;
}

#endif
