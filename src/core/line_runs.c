#include "core/line_runs.h"

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__)) && \
	!defined(LINE_NO_AVX512)
#include <immintrin.h>

#define LINE_RUNS_TARGET __attribute__((target("avx512f,avx512vl,bmi2")))

/*
 * The pixels between two minor steps of an x-major line form one run, the
 * idea of run-slice (line.c's run_slice, derived there): with two_dx = 2n,
 * two_ady = 2m and r the walk's remainder at a run's first pixel, the run
 * is s = ceil((two_dx - r) / two_ady) pixels, and after the first run every
 * run is base = floor(n / m) or base + 1 pixels.  Written for
 * e = r + base * two_ady - two_dx, the next run is base + 1 exactly when
 * e < 0, and the next run's e is e + C, plus two_ady when e < 0, with
 * C = base * two_ady - two_dx: no multiplication or division in the chain
 * from one run to the next, and the sign of e as a mask (e >> 31) in place
 * of a branch.  Each run is one masked store of up to 16 (or 8) lanes;
 * masked-off lanes are neither written nor able to fault, so a run at the
 * end of the pixel buffer is safe.
 */
typedef struct {
	uint32_t *p;   /* the run's first pixel */
	int32_t s;     /* its length */
	int32_t e;     /* the next run's decision, as above */
	int32_t count; /* pixels left to light, this run included */
} Walker;

/*
 * The walker at pixel i of the line, from the closed form of the walk
 * (unsigned 32-bit arithmetic: 2 m i + n < 2^31 as m <= n / 2 <= 16383).
 */
static Walker walker_at(uint32_t *p, int n, int m, int base, ptrdiff_t minor_step, int i)
{
	const uint32_t two_dx = 2u * (uint32_t)n, two_ady = 2u * (uint32_t)m;
	uint32_t num = two_ady * (uint32_t)i + (uint32_t)n;
	uint32_t k = num / two_dx, r = num % two_dx;
	uint32_t s = (two_dx - r + two_ady - 1) / two_ady;
	int32_t r_next = (int32_t)(r + s * two_ady - two_dx);
	return (Walker){p + i + (ptrdiff_t)k * minor_step, (int32_t)s,
	                r_next + base * (int32_t)two_ady - (int32_t)two_dx, n + 1 - i};
}

/* Writes s pixels of colour v at p: 1 <= s <= 16, or <= 8 when !wide. */
LINE_RUNS_TARGET static inline __attribute__((always_inline)) void
store_run(uint32_t *p, int32_t s, __m512i v, bool wide)
{
	if (wide)
		_mm512_mask_storeu_epi32(p, (__mmask16)_bzhi_u32(0xffffu, (unsigned)s), v);
	else
		_mm256_mask_storeu_epi32(p, (__mmask8)_bzhi_u32(0xffu, (unsigned)s),
		                         _mm512_castsi512_si256(v));
}

/* One run: lights it, then moves w to the next. */
LINE_RUNS_TARGET static inline __attribute__((always_inline)) void
step_run(Walker *w, __m512i v, bool wide, int32_t base, int32_t C, int32_t two_ady,
         ptrdiff_t minor_step)
{
	store_run(w->p, w->s, v, wide);
	w->p += w->s + minor_step;
	w->count -= w->s;
	int32_t longer = w->e >> 31; /* -1 when the next run is base + 1 */
	w->s = base - longer;
	w->e += C + (longer & two_ady);
}

/*
 * Two walkers, from the first pixel and from the middle one, take their
 * runs in turn so that their two chains of work overlap; each stops before
 * its last run, which it writes with the pixels it has left.
 */
LINE_RUNS_TARGET static inline __attribute__((always_inline)) void
runs(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color, bool wide)
{
	const __m512i v = _mm512_set1_epi32((int)color);
	const int32_t two_ady = 2 * m, base = n / m, C = base * two_ady - 2 * n;
	const int half = (n + 1) / 2;
	Walker a = walker_at(p, n, m, base, minor_step, 0);
	Walker b = walker_at(p, n, m, base, minor_step, half);
	a.count = half;
	while (a.count > a.s && b.count > b.s) {
		step_run(&a, v, wide, base, C, two_ady, minor_step);
		step_run(&b, v, wide, base, C, two_ady, minor_step);
	}
	while (a.count > a.s)
		step_run(&a, v, wide, base, C, two_ady, minor_step);
	store_run(a.p, a.count, v, wide);
	while (b.count > b.s)
		step_run(&b, v, wide, base, C, two_ady, minor_step);
	store_run(b.p, b.count, v, wide);
}

/*
 * Runs of up to 8 pixels take 32-byte stores, longer ones 64-byte stores: a
 * wider store crosses a cache line more often, and on the benchmark's random
 * lines (BENCHMARKS.md) the 32-byte stores measured 5 percent faster where
 * they suffice.
 */
LINE_RUNS_TARGET static void runs8(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	runs(p, n, m, minor_step, color, false);
}

LINE_RUNS_TARGET static void runs16(uint32_t *p, int n, int m, ptrdiff_t minor_step,
                                    uint32_t color)
{
	runs(p, n, m, minor_step, color, true);
}

bool line_runs_masked(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512vl") ||
	    !__builtin_cpu_supports("bmi2"))
		return false;
	if (n < 8 * m)
		runs8(p, n, m, minor_step, color);
	else
		runs16(p, n, m, minor_step, color);
	return true;
}
#else
bool line_runs_masked(uint32_t *p, int n, int m, ptrdiff_t minor_step, uint32_t color)
{
	(void)p, (void)n, (void)m, (void)minor_step, (void)color;
	return false;
}
#endif
