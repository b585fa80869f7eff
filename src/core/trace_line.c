#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cglab/trace_line.h"
#include "core/int128.h"
#include "core/trace_fmt.h"

void bresenham_trace_init(BresenhamTrace *t, int x0, int y0, int x1, int y1)
{
	*t = (BresenhamTrace){.x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1};
	int64_t adx = llabs((long long)x1 - x0), ady = llabs((long long)y1 - y0);
	t->xmajor = adx >= ady;
	/* The same normalisation as line_draw: the major axis increases. */
	int64_t a0 = t->xmajor ? x0 : y0, b0 = t->xmajor ? y0 : x0;
	int64_t a1 = t->xmajor ? x1 : y1, b1 = t->xmajor ? y1 : x1;
	t->swapped = a1 < a0;
	if (t->swapped) {
		int64_t s = a0; a0 = a1; a1 = s;
		s = b0; b0 = b1; b1 = s;
	}
	t->a0 = a0;
	t->b0 = b0;
	t->dx = a1 - a0;
	t->dy = b1 >= b0 ? b1 - b0 : b0 - b1;
	t->sy = b1 >= b0 ? 1 : -1;
}

int64_t bresenham_trace_steps(const BresenhamTrace *t)
{
	return t->dx;
}

static Point to_xy(const BresenhamTrace *t, int64_t a, int64_t b)
{
	return t->xmajor ? (Point){(int)a, (int)b} : (Point){(int)b, (int)a};
}

Point bresenham_trace_start(const BresenhamTrace *t)
{
	return to_xy(t, t->a0, t->b0);
}

/*
 * Step k in closed form.  line_draw's numerator at step k is
 * 2dy k + dx = m_k 2dx + r_k (0 <= r_k < 2dx): m_k is the minor offset of
 * pixel k, r_k its remainder, and p_k = r_k + 2dy - 2dx (see trace_line.h).
 */
BresenhamStep bresenham_trace_step(const BresenhamTrace *t, int64_t k)
{
	int64_t two_dx = 2 * t->dx, two_dy = 2 * t->dy;
	int64_t r, m = i128_floor_divmod(i128_add(i128_mul(two_dy, k), i128_of(t->dx)), two_dx, &r);
	BresenhamStep s;
	s.k = k;
	s.p = r + two_dy - two_dx;
	int64_t a = t->a0 + k + 1, bk = t->b0 + t->sy * m;
	int64_t chosen = s.p >= 0 ? bk + t->sy : bk, other = s.p >= 0 ? bk : bk + t->sy;
	s.pixel = to_xy(t, a, chosen);
	s.other = to_xy(t, a, other);
	double mid = (double)bk + 0.5 * t->sy;
	s.midpoint = t->xmajor ? (PointF){(double)a, mid} : (PointF){mid, (double)a};
	return s;
}

void dda_trace_init(DdaTrace *t, int x0, int y0, int x1, int y1, LineAlgo algo)
{
	*t = (DdaTrace){.x0 = x0, .y0 = y0, .x1 = x1, .y1 = y1, .algo = algo};
	t->accumulating = algo == LINE_DDA_ACCUMULATING || algo == LINE_DDA_ACCUMULATING_DOUBLE;
	int64_t dx = (int64_t)x1 - x0, dy = (int64_t)y1 - y0;
	int64_t adx = llabs((long long)dx), ady = llabs((long long)dy);
	t->xmajor = adx >= ady;
	t->n = adx > ady ? adx : ady;
	/* line_dda_walk's setup. */
	int64_t da = t->xmajor ? dx : dy;
	t->db = t->xmajor ? dy : dx;
	t->a0 = t->xmajor ? x0 : y0;
	t->b0 = t->xmajor ? y0 : x0;
	t->sa = da < 0 ? -1 : 1;
	/* The accumulating walks' setup. */
	dda_acc_start(&t->acc, x0, y0, x1, y1, algo == LINE_DDA_ACCUMULATING);
	t->at = 0;
}

/* The exact minor value at step k is b0 + num / n, num = k db. */
static Int128 exact_num(const DdaTrace *t, int64_t k)
{
	return i128_mul(k, t->db);
}

/*
 * held minus the exact minor value at step k, from their exact difference:
 * held = M 2^e (M an integer), so held - (b0 + k db / n) is
 * (M n - (b0 n + k db) 2^-e) / (n 2^-e), whose numerator is an exact
 * integer while 2^-e stays within 128 bits; one division then rounds
 * the quotient, not the difference, so the drift's digits are right.
 */
static long double drift_of(const DdaTrace *t, int64_t k, double held)
{
	if (t->n == 0)
		return 0;
	int e;
	double f = frexp(held, &e); /* held = f 2^e, 0.5 <= |f| < 1 */
	int64_t m = (int64_t)ldexp(f, 53);
	e -= 53;
	while (m != 0 && m % 2 == 0 && e < 0) {
		m /= 2;
		e++;
	}
	Int128 exact = i128_add(i128_mul(t->b0, t->n), exact_num(t, k));
	if (e >= 0 || e < -60)
		return (long double)held - i128_to_ld(exact) / (long double)t->n;
	Int128 num = i128_sub(i128_mul(m, t->n), i128_shl(exact, -e));
	return ldexpl(i128_to_ld(num) / (long double)t->n, e);
}

DdaStep dda_trace_step(DdaTrace *t, int64_t k)
{
	DdaStep s = {.k = k};
	if (t->accumulating) {
		if (k < t->at) {
			dda_acc_start(&t->acc, t->x0, t->y0, t->x1, t->y1, t->acc.in_float);
			t->at = 0;
		}
		/* The same sum, in the same order and precision, as the accumulating walk. */
		while (t->at < k) {
			dda_acc_next(&t->acc);
			t->at++;
		}
		s.x = t->acc.x;
		s.y = t->acc.y;
		s.pixel = (Point){(int)dda_acc_round(s.x), (int)dda_acc_round(s.y)};
		s.drift = (double)drift_of(t, k, t->xmajor ? s.y : s.x);
	} else {
		/* line_dda_walk's exact rounding; the double value only for display. */
		int64_t a = t->a0 + t->sa * k;
		int64_t rem, b = t->b0;
		if (t->n)
			b += i128_floor_divmod(i128_add(i128_shl(exact_num(t, k), 1), i128_of(t->n)),
			                       2 * t->n, &rem);
		double v = (double)t->b0 + (t->n ? (double)(i128_to_ld(exact_num(t, k)) / t->n) : 0);
		s.x = t->xmajor ? (double)a : v;
		s.y = t->xmajor ? v : (double)a;
		s.pixel = t->xmajor ? (Point){(int)a, (int)b} : (Point){(int)b, (int)a};
	}
	return s;
}

/*
 * The exact minor value b0 + num / n as a decimal: every digit where the
 * expansion ends within 12 places, else 12 places rounded half up from
 * the exact remainder (a tie, exactly .5, is always printed as one).
 */
static void exact_text(char *buf, size_t len, int64_t b0, Int128 num, int64_t n)
{
	Int128 whole = i128_add(i128_mul(b0, n), num);
	bool neg = i128_negative(whole);
	uint64_t un = (uint64_t)n, rem, ip = u128_divmod(neg ? i128_neg(whole) : whole, un, &rem);
	char frac[16];
	int nd = 0;
	for (; nd < 12 && rem; nd++) {
		rem *= 10;
		frac[nd] = (char)('0' + (int)(rem / un));
		rem %= un;
	}
	if (rem && 2 * rem >= un) { /* round the 12th place up, carrying */
		int i = nd - 1;
		while (i >= 0 && frac[i] == '9')
			frac[i--] = '0';
		if (i >= 0)
			frac[i]++;
		else
			ip++;
	}
	while (nd > 0 && frac[nd - 1] == '0')
		nd--;
	frac[nd] = 0;
	snprintf(buf, len, "%s%lld%s%s", neg && (ip || nd) ? "-" : "", (long long)ip, nd ? "." : "",
	         frac);
}

/* The tables. */

static const char *const bresenham_headers[] = {"k", "p", "x", "y"};

static bool bresenham_row(Trace *tr, int64_t k, TraceCell *cells)
{
	BresenhamStep s = bresenham_trace_step(tr->state, k);
	cell_int(&cells[0], s.k);
	cell_int(&cells[1], s.p);
	cell_int(&cells[2], s.pixel.x);
	cell_int(&cells[3], s.pixel.y);
	return true;
}

static const TraceOps bresenham_ops = {4, bresenham_headers, bresenham_row, free};

Trace *trace_bresenham(int x0, int y0, int x1, int y1)
{
	BresenhamTrace *b = malloc(sizeof *b);
	if (!b)
		return NULL;
	bresenham_trace_init(b, x0, y0, x1, y1);
	Trace *t = trace_new(&bresenham_ops, b, bresenham_trace_steps(b));
	if (!t)
		return NULL;
	snprintf(t->title, sizeof t->title, "Bresenham line (%d, %d) -> (%d, %d)", x0, y0, x1, y1);
	const char *a = b->xmajor ? "x" : "y", *m = b->xmajor ? "y" : "x";
	Point st = bresenham_trace_start(b);
	if (b->xmajor)
		trace_note(t, "dx = %lld, dy = %lld, p0 = 2dy - dx = %lld", (long long)b->dx,
		           (long long)b->dy, (long long)(2 * b->dy - b->dx));
	else
		trace_note(t, "y-major: x and y exchange roles; dy = %lld, dx = %lld, "
		           "p0 = 2dx - dy = %lld", (long long)b->dx, (long long)b->dy,
		           (long long)(2 * b->dy - b->dx));
	trace_note(t, "p < 0: %s + 1, same %s, p += 2d%s; p >= 0: %s + 1, %s %s 1, p += 2d%s - 2d%s",
	           a, m, m, a, m, b->sy > 0 ? "+" : "-", m, a);
	if (b->swapped)
		trace_note(t, "the endpoints are exchanged so that %s increases", a);
	trace_note(t, "start pixel (%d, %d); row k: p_k and the pixel (x_k+1, y_k+1) it chose",
	           st.x, st.y);
	return t;
}

static const char *const dda_headers[] = {"k", "x", "y", "px", "py", "drift"};

static bool dda_row(Trace *tr, int64_t k, TraceCell *cells)
{
	DdaTrace *d = tr->state;
	DdaStep s = dda_trace_step(d, k);
	cell_int(&cells[0], s.k);
	cell_real(&cells[1], s.x);
	cell_real(&cells[2], s.y);
	if (!d->accumulating && d->n) {
		TraceCell *minor = &cells[d->xmajor ? 2 : 1];
		exact_text(minor->text, sizeof minor->text, d->b0, exact_num(d, k), d->n);
	}
	cell_int(&cells[3], s.pixel.x);
	cell_int(&cells[4], s.pixel.y);
	if (d->accumulating) {
		snprintf(cells[5].text, sizeof cells[5].text, "%.3g", s.drift == 0 ? 0.0 : s.drift);
		cells[5].numeric = true;
	}
	return true;
}

static const TraceOps dda_ops = {5, dda_headers, dda_row, free};
static const TraceOps dda_acc_ops = {6, dda_headers, dda_row, free};

static Trace *dda_table(int x0, int y0, int x1, int y1, LineAlgo algo)
{
	DdaTrace *d = malloc(sizeof *d);
	if (!d)
		return NULL;
	dda_trace_init(d, x0, y0, x1, y1, algo);
	Trace *t = trace_new(d->accumulating ? &dda_acc_ops : &dda_ops, d, d->n + 1);
	if (!t)
		return NULL;
	const char *prec = d->acc.in_float ? "float" : "double";
	snprintf(t->title, sizeof t->title, d->accumulating
	         ? "Textbook DDA, accumulating in %s (%d, %d) -> (%d, %d)"
	         : "DDA%.0s (%d, %d) -> (%d, %d)", prec, x0, y0, x1, y1);
	if (d->accumulating) {
		char xinc[40], yinc[40];
		real_text(xinc, sizeof xinc, d->acc.xinc);
		real_text(yinc, sizeof yinc, d->acc.yinc);
		trace_note(t, "steps = %lld, xinc = dx/steps = %s, yinc = dy/steps = %s (in %s)",
		           (long long)d->n, xinc, yinc, prec);
		trace_note(t, "x += xinc, y += yinc in %s at each step; drift = accumulated %s "
		           "minus its exact value", prec, d->xmajor ? "y" : "x");
		trace_note(t, "plotted pixel: px = floor(x + 0.5), py = floor(y + 0.5)");
	} else {
		trace_note(t, "steps = %lld; %s steps by %s1, %s = %s0 + k * %lld/%lld exactly "
		           "(evaluated afresh, no drift)", (long long)d->n, d->xmajor ? "x" : "y",
		           d->sa < 0 ? "-" : "+", d->xmajor ? "y" : "x", d->xmajor ? "y" : "x",
		           (long long)d->db, (long long)(d->n ? d->n : 1));
		trace_note(t, "plotted pixel: floor(v + 1/2) of the exact value (a tie, .5, rounds up)");
	}
	return t;
}

Trace *trace_dda(int x0, int y0, int x1, int y1)
{
	return dda_table(x0, y0, x1, y1, LINE_DDA);
}

Trace *trace_dda_accumulating(int x0, int y0, int x1, int y1, bool in_float)
{
	return dda_table(x0, y0, x1, y1, in_float ? LINE_DDA_ACCUMULATING : LINE_DDA_ACCUMULATING_DOUBLE);
}
