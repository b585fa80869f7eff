/*
 * --check line: the student's draw_line(x0, y0, x1, y1) against one of
 * four references, pixel by pixel in plotting order: Bresenham (line_walk),
 * the exact DDA (line_dda_walk), and the manual's accumulating DDA in float
 * or in double (line_dda_acc.h).  A line may be plotted from either end:
 * when the first pixel is the far endpoint the reference is the walk of the
 * reversed line.
 *
 * Ties.  Where the exact line passes exactly through the midpoint of the
 * two candidate pixels of a step (2 i db + n = 0 mod 2n, with n the major
 * and db the signed minor length), both candidates are right, whichever
 * end the student started from; for the accumulating DDAs also where the
 * value the program holds lies within TIE_EPS of a half (the rounding error
 * of its arithmetic).  --strict takes the reference's pixel only.
 *
 * --algo auto (the default) is the reference under which the most cases
 * pass (then the most matching steps, then the fewest ties taken the other
 * way, then the order above): choose sees every case before any is
 * judged, and the report names it.
 */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/geom.h"
#include "cglab/line.h"
#include "cglab/line_dda_acc.h"
#include "check/kinds.h"

/*
 * How a class's instance is drawn from the seed (check_vary); every line
 * is also moved by a random offset (a few pixels only for the lines whose
 * class is where they lie on the 640x480 canvas):
 *   OCT    a new major length 8..60 and minor 1..major-1, the same octant
 *   SCALE  the same direction (slope, ties) at a new multiple 1..24
 *   MOVE   only moved, anywhere within 150 pixels
 *   NEAR   only moved, within 12 pixels
 */
typedef enum { OCT, SCALE, MOVE, NEAR } Vary;

typedef struct {
	int x0, y0, x1, y1;
	const char *what;
	Vary vary;
} LineCase;

#define O(x0, y0, x1, y1, what) {x0, y0, x1, y1, what, OCT}
#define S(x0, y0, x1, y1, what) {x0, y0, x1, y1, what, SCALE}
#define M(x0, y0, x1, y1, what) {x0, y0, x1, y1, what, MOVE}
#define N(x0, y0, x1, y1, what) {x0, y0, x1, y1, what, NEAR}

/* Every octant both ways, the axes, 45 degrees, a point, ties, long and off-canvas lines. */
static const LineCase cases[] = {
	O(10, 10, 30, 17, "octant 1"),
	O(30, 17, 10, 10, "octant 1, reversed"),
	O(10, 10, 17, 30, "octant 2"),
	O(17, 30, 10, 10, "octant 2, reversed"),
	O(30, 10, 23, 30, "octant 3"),
	O(23, 30, 30, 10, "octant 3, reversed"),
	O(30, 10, 10, 17, "octant 4"),
	O(10, 17, 30, 10, "octant 4, reversed"),
	O(30, 30, 10, 23, "octant 5"),
	O(10, 23, 30, 30, "octant 5, reversed"),
	O(30, 30, 23, 10, "octant 6"),
	O(23, 10, 30, 30, "octant 6, reversed"),
	O(10, 30, 17, 10, "octant 7"),
	O(17, 10, 10, 30, "octant 7, reversed"),
	O(10, 30, 30, 23, "octant 8"),
	O(30, 23, 10, 30, "octant 8, reversed"),
	S(5, 20, 40, 20, "horizontal"),
	S(40, 20, 5, 20, "horizontal, reversed"),
	S(20, 5, 20, 40, "vertical"),
	S(20, 40, 20, 5, "vertical, reversed"),
	S(5, 5, 25, 25, "45 degrees"),
	S(25, 5, 5, 25, "-45 degrees"),
	S(25, 25, 5, 5, "45 degrees, reversed"),
	S(5, 25, 25, 5, "-45 degrees, reversed"),
	M(12, 12, 12, 12, "a single point"),
	M(12, 12, 13, 12, "two pixels"),
	S(0, 0, 4, 2, "a tie at every other step"),
	S(4, 2, 0, 0, "ties, reversed"),
	S(0, 0, 2, 6, "ties, steep"),
	S(2, 6, 0, 0, "ties, steep, reversed"),
	S(10, 10, 0, 15, "ties, leftwards"),
	S(0, 15, 10, 10, "ties, rightwards"),
	O(0, 0, 5, -9, "negative y"),
	O(-5, 9, 0, 0, "negative x"),
	O(3, 7, 17, 11, "shallow"),
	O(20, 5, 2, 13, "shallow, leftwards"),
	M(0, 0, 1, 2, "slope 2, short"),
	M(0, 0, 2, 1, "slope 1/2, short"),
	M(0, 0, 600, 1, "long, nearly flat"),
	M(-300, -200, 300, 199, "long"),
	M(0, 0, 1, 479, "long, nearly vertical"),
	M(5, 470, 630, 3, "long, rising"),
	N(-50, -30, 100, 60, "partly off the canvas"),
	N(600, 400, 700, 500, "partly off the canvas"),
	N(-10, 240, 650, 250, "across the canvas"),
	N(320, -100, 330, 600, "across the canvas, steep"),
	N(-40, -40, -10, -20, "wholly off the canvas"),
	N(1000, 5, 1010, 9, "wholly off the canvas"),
};

#undef O
#undef S
#undef M
#undef N

enum { NCASES = sizeof cases / sizeof cases[0] };

static int sign(int v)
{
	return (v > 0) - (v < 0);
}

static int gcd(int a, int b)
{
	while (b) {
		int t = a % b;
		a = b;
		b = t;
	}
	return a;
}

/* Case k of this run: its class drawn from the seed (the class as listed under seed 0). */
static LineCase instance(int k, const CheckState *st)
{
	LineCase l = cases[k];
	CheckRng g = check_rng(st, k);
	int dx = l.x1 - l.x0, dy = l.y1 - l.y0;
	if (l.vary == OCT) {
		bool xmajor = abs(dx) > abs(dy);
		int major = (int)check_vary(&g, xmajor ? abs(dx) : abs(dy), 8, 60);
		int minor = (int)check_vary(&g, xmajor ? abs(dy) : abs(dx), 1, major - 1);
		dx = sign(dx) * (xmajor ? major : minor);
		dy = sign(dy) * (xmajor ? minor : major);
	} else if (l.vary == SCALE && (dx || dy)) {
		int d = gcd(abs(dx), abs(dy));
		int m = (int)check_vary(&g, d, 1, 24);
		dx = dx / d * m;
		dy = dy / d * m;
	}
	int reach = l.vary == NEAR ? 12 : 150;
	l.x0 += (int)check_vary(&g, 0, -reach, reach);
	l.y0 += (int)check_vary(&g, 0, -reach, reach);
	l.x1 = l.x0 + dx;
	l.y1 = l.y0 + dy;
	return l;
}

#define TIE_EPS 1e-9

/* Case k's line (its instance under the run's seed). */
static LineCase line_case(int k, const CheckState *st)
{
	return instance(k, st);
}

static bool prepare(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	LineCase l = line_case(k, st);
	snprintf(c->desc, sizeof c->desc, "line (%d,%d)-(%d,%d)", l.x0, l.y0, l.x1, l.y1);
	case_call(c, "line", (const int[]){l.x0, l.y0, l.x1, l.y1}, 4);
	return true;
}

static const char *const algo_names[] = {
	[ALGO_AUTO] = "Bresenham", [ALGO_BRESENHAM] = "Bresenham", [ALGO_DDA] = "the DDA",
	[ALGO_DDA_FLOAT] = "the accumulating DDA (float)",
	[ALGO_DDA_DOUBLE] = "the accumulating DDA (double)",
};

static const char *checked_as(const CheckState *st)
{
	static const char *const as[] = {
		[ALGO_AUTO] = "Bresenham", [ALGO_BRESENHAM] = "Bresenham",
		[ALGO_DDA] = "DDA (exact rounding)", [ALGO_DDA_FLOAT] = "accumulating DDA (float)",
		[ALGO_DDA_DOUBLE] = "accumulating DDA (double)",
	};
	return as[st->algo];
}

static LineAlgo core_algo(CheckAlgo a)
{
	switch (a) {
	case ALGO_DDA: return LINE_DDA;
	case ALGO_DDA_FLOAT: return LINE_DDA_ACCUMULATING;
	case ALGO_DDA_DOUBLE: return LINE_DDA_ACCUMULATING_DOUBLE;
	default: return LINE_BRESENHAM;
	}
}

/* A plot callback and its context, the shape of every LinePlot user
 * (core/line_dda_acc.c's plot_solid too): each keeps what it plots its own way. */
typedef struct {
	Point *p;
	int64_t n;
} Walk;

static void collect(void *ctx, int x, int y, int64_t i)
{
	Walk *w = ctx;
	w->p[i] = (Point){x, y};
	if (i + 1 > w->n)
		w->n = i + 1;
}

/* The reference pixels from (x0, y0), indexed by step: the walk visits each step once. */
static Walk reference(CheckAlgo algo, LineCase l)
{
	Walk w = {malloc((size_t)(line_steps(l.x0, l.y0, l.x1, l.y1) + 1) * sizeof(Point)), 0};
	if (!w.p)
		return w;
	Rect all = {INT_MIN, INT_MIN, INT_MAX, INT_MAX};
	line_algo_walk(core_algo(algo), all, l.x0, l.y0, l.x1, l.y1, collect, &w);
	return w;
}

/* The line drawn from its other end. */
static LineCase reversed_case(LineCase l)
{
	LineCase r = l;
	r.x0 = l.x1;
	r.y0 = l.y1;
	r.x1 = l.x0;
	r.y1 = l.y0;
	return r;
}

/*
 * The other candidate of step i of l (from (x0, y0)) when the step is a
 * tie and ref is one of its two candidates; false when it is no tie.  acc
 * is the accumulating DDA's state at step i (NULL for the others).
 */
static bool tie_other(LineCase l, int64_t i, Point ref, const DdaAcc *acc, Point *other)
{
	int64_t dx = (int64_t)l.x1 - l.x0, dy = (int64_t)l.y1 - l.y0;
	bool xmajor = llabs((long long)dx) >= llabs((long long)dy);
	int64_t n = xmajor ? llabs((long long)dx) : llabs((long long)dy);
	int64_t db = xmajor ? dy : dx, b0 = xmajor ? l.y0 : l.x0;
	if (n == 0)
		return false;
	int64_t lo, hi; /* the two candidates' minor coordinates */
	int64_t num = 2 * i * db + n; /* X(i) + 1/2 = b0 + num / 2n */
	if (num % (2 * n) == 0) {
		hi = b0 + num / (2 * n);
		lo = hi - 1;
	} else if (acc) {
		double v = xmajor ? acc->y : acc->x;
		double f = floor(v);
		if (fabs(v - f - 0.5) > TIE_EPS)
			return false;
		lo = (int64_t)f;
		hi = lo + 1;
	} else {
		return false;
	}
	int64_t b = xmajor ? ref.y : ref.x;
	if (b != lo && b != hi)
		return false;
	int64_t o = b == lo ? hi : lo;
	*other = xmajor ? (Point){ref.x, (int)o} : (Point){(int)o, ref.y};
	return true;
}

/* How a run compares with one reference. */
typedef struct {
	int64_t wrong;       /* the first wrong step, or -1 */
	bool reversed;       /* the student started at (x1, y1) */
	bool tie_at_wrong;   /* the wrong step is a tie (taken the other way, under strict) */
	int ties;            /* steps where the other pixel of a tie was taken (accepted) */
	int64_t first_tie;   /* the first of them */
	Point tie_yours;
	Walk ref;            /* the reference from the student's start (the caller frees it) */
	LineCase from;       /* the line as the student walked it */
} Match;

static bool same(Plot a, Point b)
{
	return a.x == b.x && a.y == b.y;
}

/* Matches the run against algo's line from the end the student started at. */
static Match match(const RunResult *r, CheckAlgo algo, LineCase l, bool strict)
{
	Match m = {.wrong = -1, .first_tie = -1};
	m.reversed = r->n > 0 && (l.x0 != l.x1 || l.y0 != l.y1) && r->plots[0].x == l.x1 &&
	             r->plots[0].y == l.y1;
	m.from = m.reversed ? reversed_case(l) : l;
	m.ref = reference(algo, m.from);
	if (!m.ref.p) {
		m.wrong = 0;
		return m;
	}
	bool acc = algo == ALGO_DDA_FLOAT || algo == ALGO_DDA_DOUBLE;
	DdaAcc a;
	dda_acc_start(&a, m.from.x0, m.from.y0, m.from.x1, m.from.y1, algo == ALGO_DDA_FLOAT);
	int64_t n = (int64_t)r->n > m.ref.n ? (int64_t)r->n : m.ref.n;
	for (int64_t i = 0; i < n; i++) {
		if (i > 0)
			dda_acc_next(&a);
		if (i >= (int64_t)r->n || i >= m.ref.n) {
			m.wrong = i;
			break;
		}
		if (same(r->plots[i], m.ref.p[i]))
			continue;
		Point other;
		bool tie = tie_other(m.from, i, m.ref.p[i], acc ? &a : NULL, &other);
		if (tie && same(r->plots[i], other) && !strict) {
			if (m.ties++ == 0) {
				m.first_tie = i;
				m.tie_yours = other;
			}
			continue;
		}
		m.wrong = i;
		m.tie_at_wrong = tie && same(r->plots[i], other);
		break;
	}
	return m;
}

/*
 * The textbook decision parameter before step k (k >= 1) of Bresenham's
 * walk from (x0, y0): with a = |d_major| and b = |d_minor|, p_0 = 2b - a,
 * and p_{j+1} = p_j + 2b, or p_j + 2b - 2a when step j+1 moved the minor
 * coordinate (p_j >= 0).  Shown in messages only; the pixels come from the
 * core.
 */
static long long decision(LineCase l, int64_t k)
{
	long long dx = llabs((long long)l.x1 - l.x0), dy = llabs((long long)l.y1 - l.y0);
	long long a = dx >= dy ? dx : dy, b = dx >= dy ? dy : dx;
	long long p = 2 * b - a;
	for (int64_t j = 1; j < k; j++)
		p += p >= 0 ? 2 * b - 2 * a : 2 * b;
	return p;
}

/* True when the run is the reference without its first pixel. */
static bool missing_first(const RunResult *r, const Walk *ref)
{
	if ((int64_t)r->n != ref->n - 1 || r->n == 0)
		return false;
	for (size_t i = 0; i < r->n; i++)
		if (!same(r->plots[i], ref->p[i + 1]))
			return false;
	return true;
}

/* The reference the student's pixels follow best over every case that ran. */
static void choose(const RunResult *const *runs, int n, CheckState *st)
{
	if (st->algo != ALGO_AUTO)
		return;
	int best_passed = -1;
	int64_t best_steps = -1, best_ties = 0;
	for (CheckAlgo a = ALGO_BRESENHAM; a <= ALGO_DDA_DOUBLE; a++) {
		int passed = 0;
		int64_t steps = 0, ties = 0;
		for (int k = 0; k < n; k++) {
			if (!runs[k])
				continue;
			Match m = match(runs[k], a, line_case(k, st), st->strict);
			passed += m.wrong < 0;
			steps += m.wrong < 0 ? m.ref.n : m.wrong;
			ties += m.ties;
			free(m.ref.p);
		}
		/* Most cases, then most steps, then fewest ties taken the other way. */
		if (passed > best_passed || (passed == best_passed && steps > best_steps) ||
		    (passed == best_passed && steps == best_steps && ties < best_ties)) {
			best_passed = passed;
			best_steps = steps;
			best_ties = ties;
			st->algo = a;
		}
	}
}

static bool judge(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	LineCase l = line_case(k, st);
	CheckAlgo algo = st->algo == ALGO_AUTO ? ALGO_BRESENHAM : st->algo;
	Match m = match(r, algo, l, st->strict);
	const Walk *ref = &m.ref;
	if (m.ties > 0) {
		if (st->ties == 0)
			snprintf(st->tie_first, sizeof st->tie_first, "case %d, step %lld: you plotted "
			         "(%d,%d), %s plots (%d,%d)", k + 1, (long long)m.first_tie, m.tie_yours.x,
			         m.tie_yours.y, algo_names[algo], ref->p[m.first_tie].x,
			         ref->p[m.first_tie].y);
		st->ties += m.ties;
	}
	if (m.wrong < 0) {
		free(m.ref.p);
		return true;
	}
	int64_t i = m.wrong;
	if ((int64_t)r->n == ref->n - 1 && i == (int64_t)r->n) {
		snprintf(msg, len, "you did not plot the last pixel (%d,%d): both endpoints are "
		         "pixels of the line", ref->p[i].x, ref->p[i].y);
		st->fault = "never plots the last pixel: the loop stops one step early "
		            "(for i < n where i <= n is meant)";
	} else if (i == 0 && missing_first(r, ref)) {
		snprintf(msg, len, "you did not plot the first pixel (%d,%d): both endpoints are "
		         "pixels of the line", ref->p[0].x, ref->p[0].y);
		st->fault = "never plots the first pixel: the loop steps before it plots";
	} else {
		char yours[64], theirs[96];
		if (i < (int64_t)r->n)
			snprintf(yours, sizeof yours, "you plotted (%d,%d)", r->plots[i].x, r->plots[i].y);
		else
			snprintf(yours, sizeof yours, "you plotted nothing");
		if (i < ref->n)
			snprintf(theirs, sizeof theirs, "%s plots (%d,%d)", algo_names[algo], ref->p[i].x,
			         ref->p[i].y);
		else
			snprintf(theirs, sizeof theirs, "%s's line ended at step %lld", algo_names[algo],
			         (long long)ref->n - 1);
		char p[96] = "";
		if (algo == ALGO_BRESENHAM && i >= 1 && i < ref->n)
			snprintf(p, sizeof p, " (p_%lld = %lld)", (long long)i - 1, decision(m.from, i));
		if (m.tie_at_wrong)
			snprintf(p + strlen(p), sizeof p - strlen(p),
			         "; a tie, where either pixel is right, but --strict asks for this one");
		snprintf(msg, len, "step %lld: %s, %s%s", (long long)i, yours, theirs, p);
	}
	free(m.ref.p);
	return false;
}

/*
 * The classes, from each case's line: its slope, direction, length and
 * where it lies (the canvas is 640x480).
 */
enum {
	LC_SHALLOW, LC_STEEP, LC_REVERSED, LC_FALLING, LC_HORIZONTAL, LC_VERTICAL, LC_DIAGONAL,
	LC_POINT, LC_TIES, LC_LONG, LC_OFF, LC_COUNT
};

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass classes[LC_COUNT] = {
	[LC_SHALLOW] = {"shallow", "fails every shallow line (|dx| > |dy|): x is never the "
	                "driving axis"},
	[LC_STEEP] = {"steep", "fails every steep line (|dy| > |dx|): y is never the driving axis"},
	[LC_REVERSED] = {"reversed", "fails every line whose major coordinate decreases: swap the "
	                 "endpoints, or step by -1"},
	[LC_FALLING] = {"falling", "fails every line whose minor coordinate decreases: the minor "
	                "step is always +1"},
	[LC_HORIZONTAL] = {"horizontal", "fails every horizontal line (dy = 0)"},
	[LC_VERTICAL] = {"vertical", "fails every vertical line (dx = 0)"},
	[LC_DIAGONAL] = {"diagonal", "fails every 45-degree line (|dx| = |dy|)"},
	[LC_POINT] = {"one point", "fails the one-point line: from a point to itself is that "
	              "one pixel (n = 0: no division by it)"},
	[LC_TIES] = {"ties", "fails only lines with ties (the exact line through a midpoint)"},
	[LC_LONG] = {"long", "fails only long lines: an error that grows with the length "
	             "(an accumulated sum?)"},
	[LC_OFF] = {"off-canvas", "fails only lines that leave the canvas: plot every pixel, "
	            "putpixel clips"},
};

static unsigned classes_of(int k, const CheckState *st)
{
	LineCase l = line_case(k, st);
	int64_t dx = (int64_t)l.x1 - l.x0, dy = (int64_t)l.y1 - l.y0;
	int64_t adx = llabs((long long)dx), ady = llabs((long long)dy);
	int64_t n = adx > ady ? adx : ady;
	unsigned c = 0;
	if (n == 0)
		return 1u << LC_POINT;
	bool xmajor = adx >= ady;
	c |= adx > ady ? 1u << LC_SHALLOW : ady > adx ? 1u << LC_STEEP : 1u << LC_DIAGONAL;
	c |= dy == 0 ? 1u << LC_HORIZONTAL : 0;
	c |= dx == 0 ? 1u << LC_VERTICAL : 0;
	if ((xmajor ? dx : dy) < 0)
		c |= 1u << LC_REVERSED;
	if ((xmajor ? dy : dx) < 0)
		c |= 1u << LC_FALLING;
	int64_t db = xmajor ? dy : dx;
	for (int64_t i = 0; i <= n && !(c & (1u << LC_TIES)); i++)
		if ((2 * i * db + n) % (2 * n) == 0)
			c |= 1u << LC_TIES;
	if (n >= 300)
		c |= 1u << LC_LONG;
	Rect canvas = {0, 0, 640, 480};
	if (!rect_contains(canvas, l.x0, l.y0) || !rect_contains(canvas, l.x1, l.y1))
		c |= 1u << LC_OFF;
	return c;
}

/* Case k for --show: one pixel a step, the student's j-th against the reference's j-th. */
static StudentRun *show(int k, const RunResult *r, const CheckState *st)
{
	LineCase l = line_case(k, st);
	CheckAlgo algo = st->algo == ALGO_AUTO ? ALGO_BRESENHAM : st->algo;
	Match m = match(r, algo, l, st->strict);
	Walk ref = m.ref;
	int64_t n = (int64_t)r->n > ref.n ? (int64_t)r->n : ref.n;
	StudentRun *run = ref.p && n > 0 ? studentrun_new(n, r->n, (size_t)ref.n) : NULL;
	if (run) {
		snprintf(run->lab, sizeof run->lab, "lines");
		snprintf(run->function, sizeof run->function, "draw_line");
		snprintf(run->reference, sizeof run->reference, "%s",
		         algo == ALGO_BRESENHAM ? "Bresenham" : algo == ALGO_DDA ? "DDA" : "DDA, summed");
		run->a = (Point){l.x0, l.y0};
		run->b = (Point){l.x1, l.y1};
		run->wrong = m.wrong < 0 ? 0 : m.wrong;
		for (size_t i = 0; i < r->n; i++)
			run->yours[i] = (Point){r->plots[i].x, r->plots[i].y};
		memcpy(run->ref, ref.p, (size_t)ref.n * sizeof *ref.p);
		for (int64_t j = 0; j <= n; j++) {
			run->yours_at[j] = j < (int64_t)r->n ? j : (int64_t)r->n;
			run->ref_at[j] = j < ref.n ? j : ref.n;
		}
	}
	free(ref.p);
	return run;
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_line_kind = {
	"line", "CHECK_LINE", "void draw_line(int x0, int y0, int x1, int y1)",
	"Bresenham, the exact DDA or the accumulating DDA in float or double (--algo, by default "
	"the one your pixels follow best): every octant both ways, axes, 45 degrees, ties (either "
	"pixel), long and off-canvas lines, compared in plotting order",
	NCASES, prepare, judge, 100000, true, show,
	classes, LC_COUNT, classes_of, choose, checked_as,
};
