/*
 * --check ellipse: the student's draw_ellipse(xc, yc, rx, ry) against the
 * midpoint ellipse (Hearn and Baker's two regions, 4-way symmetry).
 *
 * The walk of the first quadrant starts at (0, ry).  Region 1, while
 * ry^2 x < rx^2 y (the slope above -1), steps x and keeps y while
 * p1 = f(x + 1, y - 1/2) < 0, else takes y - 1; region 2 then steps y
 * down to 0 and keeps x while p2 = f(x + 1/2, y - 1) > 0, else takes
 * x + 1; f(x, y) = ry^2 x^2 + rx^2 y^2 - rx^2 ry^2.  Both are kept exactly
 * as 4f, integers.  Where 4f = 0 the midpoint is on the ellipse, though
 * with integer radii the walk meets none below 260 (searched); the ties it
 * does meet are below.
 *
 * The textbook's variants differ only in how the first p of a region is
 * made an integer (the updates are integers): its student's p is then the
 * exact one plus a constant, e = int(p_start) - p_start, so each variant's
 * walk is the exact walk deciding on p + e.  choose takes the variant the
 * student's pixels follow best.  They differ where p + e crosses 0 and p
 * does not: rx 6 ry 5 and rx 7 ry 1 of the battery tell them apart (and
 * ROUND's -2.5 -> -2 makes Hearn and Baker's code plot (1,0) for rx 0 ry 1).
 * A float p is exact until its magnitude reaches 2^22: rx 210 ry 116 is a
 * case where the manual's float program sees the other sign of an exact
 * p of 4 (of the radii 100 to 260, eight pairs do so).
 *
 * Ties, taken either way unless --strict:
 *   - the variant's p + e is 0: in the student's own arithmetic the
 *     midpoint is on the ellipse, so p < 0 and p <= 0 (p > 0 and p >= 0 in
 *     region 2) are both right;
 *   - in float (the variant EV_FLOAT, the exact walk otherwise) p is
 *     within the rounding error float arithmetic can have made by then
 *     (float_error), so the sign a float program sees may be either;
 *   - where ry^2 x = rx^2 y > 0 the slope is exactly -1: region 1 may take
 *     one more step (a region test of <= for <), or region 2 begin (the
 *     circle of radius 4 at (3,3)).
 *
 * Students plot the four images of each step in any order, and may draw
 * the regions in either order, so the comparison is of sets: each plotted
 * pixel folded into the first quadrant (|dx|, |dy|) must be a point of the
 * walk, every point of the walk must be plotted, and all four images of
 * each.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/kinds.h"

typedef struct {
	int xc, yc, rx, ry;
	const char *what;
} EllipseCase;

static const EllipseCase cases[] = {
	{100, 100, 0, 0, "a point (rx = ry = 0)"},
	{100, 100, 0, 5, "rx = 0 (a vertical line)"},
	{100, 100, 1, 1, "rx 1, ry 1"},     {100, 100, 2, 1, "rx 2, ry 1"},
	{100, 100, 1, 2, "rx 1, ry 2"},     {100, 100, 3, 2, "rx 3, ry 2"},
	{100, 100, 2, 3, "rx 2, ry 3"},     {100, 100, 4, 2, "rx 4, ry 2"},
	{100, 100, 6, 5, "rx 6, ry 5"},     {100, 100, 7, 1, "rx 7, ry 1"},
	{100, 100, 5, 5, "a circle, radius 5"},
	{100, 100, 4, 4, "a circle, radius 4: at (3,3) the slope is -1"},
	{200, 200, 20, 10, "wide"},         {200, 200, 10, 20, "tall"},
	{320, 240, 40, 16, "wide"},         {320, 240, 16, 40, "tall"},
	{320, 240, 60, 60, "a circle, radius 60"},
	{320, 240, 100, 40, "wide"},        {320, 240, 50, 120, "tall"},
	{320, 240, 200, 100, "wide"},       {320, 240, 150, 200, "tall"},
	{320, 240, 210, 116, "wide: float's p rounded where the exact one is near 0"},
	{0, 0, 50, 30, "centred on the corner"},
	{-20, 100, 60, 40, "centre off the canvas"},
	{630, 470, 40, 25, "partly off the canvas"},
	{-200, -200, 30, 20, "wholly off the canvas"},
};

enum { NCASES = sizeof cases / sizeof cases[0] };

/* How a variant makes a region's first p an integer. */
typedef enum {
	EV_EXACT, /* not at all: double (0.25, 0.5 exact), or 4p in integers */
	EV_FLOAT, /* not at all, but p is a float: rounded once its magnitude reaches 2^22 */
	EV_ROUND, /* Hearn and Baker's ROUND(a), (int)(a + 0.5) */
	EV_FLOOR, /* integer arithmetic: rx * rx / 4 rounds down */
	EV_TRUNC, /* (int) of the double: towards zero */
	EV_COUNT
} Variant;

static const char *const variant_names[EV_COUNT] = {
	[EV_EXACT] = "midpoint ellipse (p exact: float, double, or 4p in integers)",
	[EV_FLOAT] = ("midpoint ellipse, p in float (either pixel where float's rounding leaves "
	              "the sign of p in doubt)"),
	[EV_ROUND] = ("midpoint ellipse, each region's p0 rounded as Hearn and Baker's "
	              "ROUND, (int)(p0 + 0.5)"),
	[EV_FLOOR] = "midpoint ellipse, p0 in integer arithmetic (rx * rx / 4 rounds down)",
	[EV_TRUNC] = "midpoint ellipse, each region's p0 cast to int (towards zero)",
};

/*
 * Case k of this run: radii up to 8 kept (each is a class), larger ones
 * drawn within a quarter of theirs (a circle stays a circle, a wide one
 * wide); the centre moved by up to 100, or by 5 for the ellipses whose
 * class is where they lie on the 640x480 canvas.
 */
static EllipseCase instance(int k, const CheckState *st)
{
	EllipseCase c = cases[k];
	CheckRng g = check_rng(st, k);
	bool placed = k >= NCASES - 4;
	bool circle = c.rx == c.ry;
	if (c.rx > 8)
		c.rx = (int)check_vary(&g, c.rx, c.rx - c.rx / 4, c.rx + c.rx / 4);
	if (circle)
		c.ry = c.rx;
	else if (c.ry > 8)
		c.ry = (int)check_vary(&g, c.ry, c.ry - c.ry / 4, c.ry + c.ry / 4);
	bool wide = cases[k].rx > cases[k].ry;
	if (!circle && (c.rx == c.ry || (c.rx > c.ry) != wide))
		c.ry = c.rx + (wide ? -1 : 1);
	int reach = placed ? 5 : 100;
	c.xc += (int)check_vary(&g, 0, -reach, reach);
	c.yc += (int)check_vary(&g, 0, -reach, reach);
	return c;
}

/* kinds.h's prepare: it opens as every kind's (case k's instance, then its call). */
static bool prepare(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	EllipseCase e = instance(k, st);
	snprintf(c->desc, sizeof c->desc, "ellipse centre (%d,%d) rx %d ry %d", e.xc, e.yc, e.rx,
	         e.ry);
	case_call(c, "ellipse", (const int[]){e.xc, e.yc, e.rx, e.ry}, 4);
	return true;
}

/* 4 f at region 1's midpoint (x + 1, y - 1/2), or region 2's (x + 1/2, y - 1). */
static long long midpoint4(long long rx, long long ry, long long x, long long y, bool region2)
{
	long long a = rx * rx, b = ry * ry;
	if (region2)
		return b * (2 * x + 1) * (2 * x + 1) + 4 * a * (y - 1) * (y - 1) - 4 * a * b;
	return 4 * b * (x + 1) * (x + 1) + a * (2 * y - 1) * (2 * y - 1) - 4 * a * b;
}

/* C's division of integers: towards zero. */
static long long div_trunc(long long n, long long d)
{
	return n / d;
}

static long long div_floor(long long n, long long d)
{
	long long q = n / d;
	return q * d > n ? q - 1 : q;
}

/* 4 (int(p) - p) for the variant, with p4 = 4p: the constant its p differs by. */
static long long offset4(Variant v, long long p4)
{
	switch (v) {
	case EV_ROUND: return 4 * div_trunc(p4 + 2, 4) - p4;
	case EV_FLOOR: return 4 * div_floor(p4, 4) - p4;
	case EV_TRUNC: return 4 * div_trunc(p4, 4) - p4;
	default: return 0;
	}
}

typedef struct {
	int x, y;
} QPoint; /* a first-quadrant offset */

static int qcmp(const void *a, const void *b)
{
	const QPoint *p = a, *q = b;
	return p->x != q->x ? (p->x > q->x) - (p->x < q->x) : (p->y > q->y) - (p->y < q->y);
}

/* A plot folded into the first quadrant, (|dx|, |dy|) about the centre. */
static QPoint fold(Plot p, const EllipseCase *e)
{
	long long dx = llabs((long long)p.x - e->xc), dy = llabs((long long)p.y - e->yc);
	/* Farther than any walk's point: folded to one beyond the largest radius. */
	int cap = (e->rx > e->ry ? e->rx : e->ry) + 1;
	return (QPoint){dx > cap ? cap : (int)dx, dy > cap ? cap : (int)dy};
}

/* The student's plots folded into the first quadrant, sorted and distinct. */
typedef struct {
	QPoint *p;
	size_t n;
} Folded;

static bool fold_all(const RunResult *r, const EllipseCase *e, Folded *f)
{
	f->p = malloc((r->n + 1) * sizeof *f->p);
	f->n = 0;
	if (!f->p)
		return false;
	for (size_t i = 0; i < r->n; i++)
		f->p[f->n++] = fold(r->plots[i], e);
	qsort(f->p, f->n, sizeof *f->p, qcmp);
	size_t m = 0;
	for (size_t i = 0; i < f->n; i++)
		if (m == 0 || qcmp(&f->p[m - 1], &f->p[i]))
			f->p[m++] = f->p[i];
	f->n = m;
	return true;
}

static bool has(const Folded *f, QPoint q)
{
	return bsearch(&q, f->p, f->n, sizeof q, qcmp) != NULL;
}

/* A variant's walk as the student followed it (ties their way unless strict). */
typedef struct {
	QPoint *p;           /* the walk's points, from (0, ry) */
	long long *p4;       /* 4 times the variant's p that decided each step (index >= 1) */
	bool *region2;       /* step i is of region 2 */
	size_t n;
	int wrong;           /* the first step whose point was not plotted, or -1 */
	bool tie_at_wrong;   /* that step is a tie the student took the other way (strict) */
	QPoint tie_other;    /* then: the pixel they took */
	int ties;            /* ties taken the other way, accepted */
	int first_tie;
	QPoint first_tie_yours, first_tie_ref; /* its pixels: the student's, the variant's */
} Walk;

static void walk_free(Walk *w)
{
	free(w->p);
	free(w->p4);
	free(w->region2);
}

/*
 * The float variant's rounding.  A float holds a multiple of 1/4 (every p
 * is one) exactly below 2^22 in magnitude, an integer (dx = 2 ry^2 x, dy =
 * 2 rx^2 y) below 2^24; beyond, one rounding errs by at most 2^-24 of its
 * result.  Whatever order a program adds its terms in, each result is at
 * most the sum of the terms' magnitudes, which bounds the step's errors:
 * a region's first p, made of up to eight roundings of its terms (products
 * in float included), then each step's three additions, plus the errors
 * dx and dy have gathered if the program keeps them as float sums.
 */
static double rounding(double magnitude, double exact_below)
{
	return magnitude < exact_below ? 0 : magnitude * 0x1p-24;
}

typedef struct {
	double dx, dy; /* the errors float sums dx and dy may have gathered */
} FloatSums;

/* The error bound of a region's first p at (x, y), in units of p. */
static double float_start(double a, double b, int ry, int x, int y, bool region2)
{
	double terms = region2 ? b * (x + 0.5) * (x + 0.5) + a * (y - 1.0) * (y - 1) + a * b
	                       : b + a * ry + a / 4;
	return 8 * rounding(terms, 0x1p22);
}

/* The error the step from p (exact) to (x, y) adds, in units of p; s gathers dx's and dy's. */
static double float_step(double a, double b, long long p4, int x, int y, bool region2,
                         FloatSums *s)
{
	double dx = 2 * b * x, dy = 2 * a * y;
	double terms = llabs(p4) / 4.0 + dx + dy + (region2 ? a : b);
	double e = 3 * rounding(terms, 0x1p22) + s->dx + s->dy;
	s->dx += rounding(dx, 0x1p24);
	s->dy += rounding(dy, 0x1p24);
	return e;
}

/* A region's state along the walk: its constant e, and (float) the bound on p's error. */
typedef struct {
	bool started;
	long long e4;  /* 4 e */
	double err4;   /* 4 times the bound: |4p - 4p_float| <= err4 */
} Region;

/* One step's decision from (x, y). */
typedef struct {
	QPoint next, other; /* the variant's pixel and the other candidate */
	bool tie;           /* either is right */
	long long p4;       /* 4 times the variant's p */
} Decision;

static Decision decide(int rx, int ry, Variant v, Region *g, int x, int y, bool region2)
{
	long long exact = midpoint4(rx, ry, x, y, region2);
	if (!g->started) {
		g->e4 = offset4(v, exact);
		g->err4 = v == EV_FLOAT ? 4 * float_start((double)rx * rx, (double)ry * ry, ry, x, y,
		                                           region2) : 0;
		g->started = true;
	}
	Decision d = {.p4 = exact + g->e4};
	/* Region 1 keeps y while p < 0; region 2 keeps x while p > 0. */
	QPoint keep = region2 ? (QPoint){x, y - 1} : (QPoint){x + 1, y};
	QPoint both = {x + 1, y - 1};
	bool kept = region2 ? d.p4 > 0 : d.p4 < 0;
	d.next = kept ? keep : both;
	d.other = kept ? both : keep;
	d.tie = d.p4 == 0 || (double)llabs(exact) <= g->err4;
	return d;
}

/*
 * Walks variant v's ellipse (rx, ry), at each tie taking the pixel the
 * student plotted when it is the other one (and not strict).  Stops at the
 * first point the student did not plot (w->wrong), else at (x, 0).
 */
static bool walk(int rx, int ry, Variant v, bool strict, const Folded *f, Walk *w)
{
	size_t cap = (size_t)rx + (size_t)ry + 2;
	memset(w, 0, sizeof *w);
	w->p = malloc(cap * sizeof *w->p);
	w->p4 = calloc(cap, sizeof *w->p4);
	w->region2 = calloc(cap, sizeof *w->region2);
	w->wrong = w->first_tie = -1;
	if (!w->p || !w->p4 || !w->region2) {
		walk_free(w);
		return false;
	}
	long long a = (long long)rx * rx, b = (long long)ry * ry;
	int x = 0, y = ry;
	bool region2 = false;
	Region regions[2] = {{0}};
	FloatSums sums = {0};
	w->p[w->n++] = (QPoint){x, y};
	if (!has(f, w->p[0])) {
		w->wrong = 0;
		return true;
	}
	while (w->n < cap) {
		bool slope_tie = false; /* region 1 may take this step too */
		if (!region2 && !(b * x < a * y)) {
			slope_tie = b * x == a * y && a * y > 0;
			region2 = true;
		}
		if (region2 && y <= 0)
			break;
		Decision d = decide(rx, ry, v, &regions[region2], x, y, region2), one = {0};
		/* The other pixels that are right: the tie's, region 1's (and its tie's). */
		QPoint alt[3];
		bool alt_region2[3];
		int nalt = 0;
		if (d.tie) {
			alt[nalt] = d.other;
			alt_region2[nalt++] = region2;
		}
		if (slope_tie) {
			one = decide(rx, ry, v, &regions[0], x, y, false);
			alt[nalt] = one.next;
			alt_region2[nalt++] = false;
			if (one.tie) {
				alt[nalt] = one.other;
				alt_region2[nalt++] = false;
			}
		}
		/*
		 * The student's pixel: of the right ones plotted, the first a path can
		 * reach, since a walk's x never falls and its y never rises (a path
		 * through (x + 1, y) may go on to (x + 1, y - 1), never back).
		 */
		size_t i = w->n;
		QPoint next = d.next;
		int taken = -1;
		for (int j = 0; j < nalt; j++) {
			QPoint q = alt[j], best = taken < 0 ? next : alt[taken];
			bool best_plotted = taken >= 0 || has(f, next);
			if (has(f, q) && (!best_plotted || q.y > best.y || (q.y == best.y && q.x < best.x)))
				taken = j;
		}
		if (taken >= 0) {
			if (strict) {
				w->p[w->n++] = next;
				w->p4[i] = d.p4;
				w->region2[i] = region2;
				w->wrong = (int)i;
				w->tie_at_wrong = true;
				w->tie_other = alt[taken];
				return true;
			}
			if (w->ties++ == 0) {
				w->first_tie = (int)i;
				w->first_tie_yours = alt[taken];
				w->first_tie_ref = next;
			}
			next = alt[taken];
			if (!alt_region2[taken]) {
				/* One more step of region 1: region 2 starts after it. */
				region2 = false;
				regions[1] = (Region){0};
				d = one;
			}
		}
		w->p4[i] = d.p4;
		w->region2[i] = region2;
		w->p[w->n++] = next;
		if (!has(f, next)) {
			w->wrong = (int)i;
			return true;
		}
		if (v == EV_FLOAT)
			regions[region2].err4 += 4 * float_step((double)a, (double)b, d.p4 - regions[region2].e4,
			                                        next.x, next.y, region2, &sums);
		x = next.x;
		y = next.y;
	}
	return true;
}

static bool on_walk(const Walk *w, QPoint q)
{
	for (size_t i = 0; i < w->n; i++)
		if (w->p[i].x == q.x && w->p[i].y == q.y)
			return true;
	return false;
}

/* The first folded point of the student's that is on no step of the walk, or NULL. */
static const QPoint *extra(const Folded *f, const Walk *w)
{
	for (size_t i = 0; i < f->n; i++)
		if (!on_walk(w, f->p[i]))
			return &f->p[i];
	return NULL;
}

/* The four images of q about the centre, all plotted? *missing is the first that is not. */
static bool images_plotted(const RunResult *r, const EllipseCase *e, QPoint q, Plot *missing)
{
	for (int s = 0; s < 4; s++) {
		int x = e->xc + (s & 1 ? -q.x : q.x), y = e->yc + (s & 2 ? -q.y : q.y);
		bool found = false;
		for (size_t i = 0; i < r->n && !found; i++)
			found = r->plots[i].x == x && r->plots[i].y == y;
		if (!found) {
			*missing = (Plot){x, y, 0};
			return false;
		}
	}
	return true;
}

/* The whole verdict of a run against a variant: a full walk, no extra point, every image. */
static bool matches(const RunResult *r, const EllipseCase *e, Variant v, bool strict,
                    const Folded *f, size_t *steps, int *ties)
{
	Walk w;
	if (!walk(e->rx, e->ry, v, strict, f, &w))
		return false;
	bool ok = w.wrong < 0 && !extra(f, &w);
	*steps = w.wrong < 0 ? w.n : (size_t)w.wrong;
	*ties = w.ties;
	for (size_t i = 0; i < w.n && ok; i++) {
		Plot missing;
		ok = images_plotted(r, e, w.p[i], &missing);
	}
	walk_free(&w);
	return ok;
}

static void choose(const RunResult *const *runs, int n, CheckState *st)
{
	int best_passed = -1, best_ties = 0;
	size_t best_steps = 0;
	for (Variant v = EV_EXACT; v < EV_COUNT; v++) {
		int passed = 0, ties = 0;
		size_t steps = 0;
		for (int k = 0; k < n; k++) {
			EllipseCase e = instance(k, st);
			Folded f;
			if (!runs[k] || !fold_all(runs[k], &e, &f))
				continue;
			size_t s = 0;
			int t = 0;
			if (matches(runs[k], &e, v, st->strict, &f, &s, &t)) {
				passed++;
				ties += t;
			}
			steps += s;
			free(f.p);
		}
		/*
		 * Most cases, then the fewest ties taken the other way in them (a
		 * variant under which the student's p is never 0 is theirs), then
		 * most steps; the exact one first among equals.
		 */
		if (passed > best_passed || (passed == best_passed && ties < best_ties) ||
		    (passed == best_passed && ties == best_ties && steps > best_steps)) {
			best_passed = passed;
			best_ties = ties;
			best_steps = steps;
			st->variant = (int)v;
		}
	}
}

/* A first-quadrant offset as the pixel it names: right of and below the centre (y down). */
static Plot screen(const EllipseCase *e, QPoint q)
{
	return (Plot){e->xc + q.x, e->yc + q.y, 0};
}

/* The diagnosis of a failing case, when its pixels are a recognisable mistake. */
static const char *fault_of(const RunResult *r, const EllipseCase *e, const Folded *f,
                            const Walk *w)
{
	if (e->rx != e->ry) {
		EllipseCase t = *e;
		t.rx = e->ry;
		t.ry = e->rx;
		size_t s;
		int ties;
		if (matches(r, &t, EV_EXACT, false, f, &s, &ties))
			return "swaps rx and ry: rx is the half-width (along x), ry the half-height";
	}
	if (w->wrong > 0 && w->region2[w->wrong] && !w->region2[w->wrong - 1]) {
		bool beyond = false;
		for (size_t i = 0; i < f->n && !beyond; i++)
			beyond = !on_walk(w, f->p[i]);
		if (!beyond)
			return "stops after region 1: region 2, from where the slope passes -1 down to "
			       "y = 0, is never drawn";
	}
	return NULL;
}

static bool judge(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	EllipseCase e = instance(k, st);
	Variant v = (Variant)st->variant;
	Folded f;
	Walk w;
	if (!fold_all(r, &e, &f) || !walk(e.rx, e.ry, v, st->strict, &f, &w)) {
		free(f.p);
		snprintf(msg, len, "out of memory");
		return false;
	}
	if (w.ties > 0) {
		if (st->ties == 0) {
			Plot y = screen(&e, w.first_tie_yours), t = screen(&e, w.first_tie_ref);
			snprintf(st->tie_first, sizeof st->tie_first, "case %d, step %d: you plotted "
			         "(%d,%d), the midpoint ellipse plots (%d,%d)", k + 1, w.first_tie, y.x, y.y,
			         t.x, t.y);
		}
		st->ties += w.ties;
	}
	bool ok = true;
	const QPoint *x = extra(&f, &w);
	if (w.wrong >= 0) {
		Plot want = screen(&e, w.p[w.wrong]);
		char p[160] = "";
		if (w.wrong > 0)
			snprintf(p, sizeof p, " (p_%d = %g)", w.wrong - 1, (double)w.p4[w.wrong] / 4);
		if (w.tie_at_wrong) {
			Plot got = screen(&e, w.tie_other);
			snprintf(msg, len, "step %d: you plotted (%d,%d), the midpoint ellipse plots "
			         "(%d,%d)%s; a tie, where either pixel is right, but --strict asks for "
			         "this one", w.wrong, got.x, got.y, want.x, want.y, p);
		} else {
			snprintf(msg, len, "step %d (region %d): you did not plot (%d,%d), the midpoint "
			         "ellipse plots it%s", w.wrong, w.region2[w.wrong] ? 2 : 1, want.x,
			         want.y, p);
		}
		st->fault = fault_of(r, &e, &f, &w);
		ok = false;
	} else if (x) {
		Plot got = screen(&e, *x);
		snprintf(msg, len, "you plotted (%d,%d) (or an image of it), on no step of the "
		         "midpoint ellipse", got.x, got.y);
		st->fault = fault_of(r, &e, &f, &w);
		ok = false;
	}
	for (size_t i = 0; i < w.n && ok; i++) {
		Plot missing;
		if (!images_plotted(r, &e, w.p[i], &missing)) {
			Plot q = screen(&e, w.p[i]);
			snprintf(msg, len, "step %zu: you did not plot (%d,%d), one of the four symmetric "
			         "points of (%d,%d)", i, missing.x, missing.y, q.x, q.y);
			st->fault = "leaves out some of the four symmetric points of each step";
			ok = false;
		}
	}
	walk_free(&w);
	free(f.p);
	return ok;
}

/*
 * Case k for --show: step j is the walk's j-th point (the variant's, ties
 * taken the student's way) against its four images, with the student's
 * plots that fold onto it, in plotting order; then a step for each folded
 * point of the student's on no step of the walk.  The wrong step is the
 * first whose two sides differ.
 */
static StudentRun *show(int k, const RunResult *r, const CheckState *st)
{
	EllipseCase e = instance(k, st);
	Folded f;
	Walk w;
	if (!fold_all(r, &e, &f))
		return NULL;
	if (!walk(e.rx, e.ry, (Variant)st->variant, st->strict, &f, &w)) {
		free(f.p);
		return NULL;
	}
	StudentRun *run = NULL;
	QPoint *steps = malloc((w.n + f.n + 1) * sizeof *steps);
	int64_t *step_of = malloc((r->n + 1) * sizeof *step_of), *fill = NULL;
	if (!steps || !step_of)
		goto out;
	memcpy(steps, w.p, w.n * sizeof *steps);
	size_t n = w.n;
	for (size_t i = 0; i < f.n; i++)
		if (!on_walk(&w, f.p[i]))
			steps[n++] = f.p[i];
	for (size_t i = 0; i < r->n; i++) {
		QPoint q = fold(r->plots[i], &e);
		size_t j = 0;
		while (steps[j].x != q.x || steps[j].y != q.y)
			j++; /* every folded plot is a step */
		step_of[i] = (int64_t)j;
	}
	if (n == 0 || !(run = studentrun_new((int64_t)n, r->n, 4 * w.n)) ||
	    !(fill = calloc(n, sizeof *fill))) {
		studentrun_free(run);
		run = NULL;
		goto out;
	}
	snprintf(run->lab, sizeof run->lab, "circles");
	snprintf(run->function, sizeof run->function, "draw_ellipse");
	snprintf(run->reference, sizeof run->reference, "the midpoint ellipse");
	run->circle = true;
	run->a = (Point){e.xc, e.yc};
	run->r = e.rx;
	run->ry = e.ry;
	for (size_t i = 0; i < r->n; i++)
		run->yours_at[step_of[i] + 1]++;
	for (size_t j = 0; j < n; j++)
		run->yours_at[j + 1] += run->yours_at[j];
	for (size_t i = 0; i < r->n; i++) {
		int64_t j = step_of[i];
		run->yours[run->yours_at[j] + fill[j]++] = (Point){r->plots[i].x, r->plots[i].y};
	}
	/* The walk's four images a step (fewer on the axes, where they coincide). */
	size_t nref = 0;
	for (size_t j = 0; j < n; j++) {
		run->ref_at[j] = (int64_t)nref;
		for (int s = 0; s < 4 && j < w.n; s++) {
			QPoint q = w.p[j];
			if ((s & 1 && q.x == 0) || (s & 2 && q.y == 0))
				continue;
			run->ref[nref++] = (Point){e.xc + (s & 1 ? -q.x : q.x), e.yc + (s & 2 ? -q.y : q.y)};
		}
	}
	run->ref_at[n] = (int64_t)nref;
	run->wrong = 0;
	while (run->wrong + 1 < (int64_t)n && runview_step_same(run, run->wrong))
		run->wrong++;
out:
	free(fill);
	free(steps);
	free(step_of);
	walk_free(&w);
	free(f.p);
	return run;
}

enum { EC_POINT, EC_SMALL, EC_CIRCLE, EC_WIDE, EC_TALL, EC_OFF, EC_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass classes[EC_COUNT] = {
	[EC_POINT] = {"degenerate", "fails only rx = 0 (a point or a vertical line): the walk "
	              "still starts at (0, ry) and region 2 draws the line"},
	[EC_SMALL] = {"small radii", "fails only the small radii (up to 8)"},
	[EC_CIRCLE] = {"circles", "fails only rx = ry"},
	[EC_WIDE] = {"wide", "fails every wide ellipse (rx > ry)"},
	[EC_TALL] = {"tall", "fails every tall ellipse (rx < ry)"},
	[EC_OFF] = {"off-canvas", "fails only ellipses that leave the canvas: plot every pixel, "
	            "putpixel clips"},
};

static unsigned classes_of(int k, const CheckState *st)
{
	EllipseCase e = instance(k, st);
	bool inside = e.xc - e.rx >= 0 && e.yc - e.ry >= 0 && e.xc + e.rx < 640 &&
	              e.yc + e.ry < 480;
	unsigned m = 0;
	if (e.rx == 0)
		m |= 1u << EC_POINT;
	else if (e.rx <= 8 && e.ry <= 8)
		m |= 1u << EC_SMALL;
	if (e.rx == e.ry && e.rx > 0)
		m |= 1u << EC_CIRCLE;
	else if (e.rx > e.ry)
		m |= 1u << EC_WIDE;
	else if (e.rx > 0)
		m |= 1u << EC_TALL;
	if (!inside)
		m |= 1u << EC_OFF;
	return m;
}

static const char *checked_as(const CheckState *st)
{
	return variant_names[st->variant >= 0 && st->variant < EV_COUNT ? st->variant : 0];
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_ellipse_kind = {
	"ellipse", "CHECK_ELLIPSE", "void draw_ellipse(int xc, int yc, int rx, int ry)",
	"the midpoint ellipse (two regions, 4-way symmetry, the variant your pixels follow): "
	"points, small and large radii, circles, wide and tall, off-canvas",
	NCASES, prepare, judge, 100000, true, show,
	classes, EC_COUNT, classes_of, choose, checked_as,
};
