/*
 * --check circle: the student's draw_circle(xc, yc, r) against the core's
 * midpoint circle (circle_octant, p_0 = 1 - r).
 *
 * Students plot the eight symmetric points of each step in any order, and
 * may walk any octant, so the order compared is that of the steps: each
 * plotted pixel is folded into the first octant (|dx|, |dy| sorted so that
 * x <= y) and the sequence of distinct folded points, in the order they
 * first appear, must be the midpoint walk.  Then the whole set must be the
 * eight images of those points, nothing missing and nothing extra.
 */

#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/circle.h"
#include "check/kinds.h"

typedef struct {
	int xc, yc, r;
	const char *what;
} CircleCase;

static const CircleCase cases[] = {
	{100, 100, 0, "radius 0"},   {100, 100, 1, "radius 1"},   {100, 100, 2, "radius 2"},
	{100, 100, 3, "radius 3"},   {100, 100, 4, "radius 4"},   {100, 100, 5, "radius 5"},
	{100, 100, 6, "radius 6"},   {100, 100, 7, "radius 7"},   {100, 100, 8, "radius 8"},
	{100, 100, 10, "radius 10"}, {100, 100, 13, "radius 13"}, {100, 100, 20, "radius 20"},
	{320, 240, 33, "radius 33"}, {320, 240, 50, "radius 50"}, {320, 240, 100, "radius 100"},
	{320, 240, 200, "radius 200"}, {320, 240, 239, "radius 239"},
	{0, 0, 30, "centred on the corner"}, {-20, 50, 40, "centre off the canvas"},
	{630, 470, 25, "partly off the canvas"}, {-100, -100, 20, "wholly off the canvas"},
	{50, 300, 17, "radius 17"}, {400, 100, 71, "radius 71"}, {200, 200, 150, "radius 150"},
};

enum { NCASES = sizeof cases / sizeof cases[0] };

/*
 * Case k of this run: radii up to 8 kept (each is a class of its own),
 * larger ones drawn within a quarter of theirs; the centre moved by up to
 * 150 in x and y, or by 5 for the circles whose class is where they lie
 * on the 640x480 canvas.
 */
static CircleCase instance(int k, const CheckState *st)
{
	CircleCase c = cases[k];
	CheckRng g = check_rng(st, k);
	bool placed = c.what[0] != 'r'; /* "centred on the corner", "...off the canvas" */
	if (c.r > 8)
		c.r = (int)check_vary(&g, c.r, c.r - c.r / 4, c.r + c.r / 4);
	int reach = placed ? 5 : 150;
	c.xc += (int)check_vary(&g, 0, -reach, reach);
	c.yc += (int)check_vary(&g, 0, -reach, reach);
	return c;
}

/* kinds.h's prepare: it opens as every kind's (case k's instance, then its call). */
static bool prepare(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	CircleCase inst = instance(k, st);
	const CircleCase *cc = &inst;
	snprintf(c->desc, sizeof c->desc, "circle centre (%d,%d) radius %d", cc->xc, cc->yc, cc->r);
	case_call(c, "circle", (const int[]){cc->xc, cc->yc, cc->r}, 3);
	return true;
}

/*
 * Folds an offset into the first octant; *sym records the mirror (swap, sign
 * of x, sign of y).  The offset is a plotted point less the centre, any two
 * ints a program wrote: taken in 64 bits, each coordinate capped at INT_MAX
 * (a point that far is on no circle of the battery, capped or not).
 */
static Point fold(int64_t dx, int64_t dy, int *sym)
{
	int64_t ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
	ax = ax > INT_MAX ? INT_MAX : ax;
	ay = ay > INT_MAX ? INT_MAX : ay;
	bool swap = ax > ay;
	*sym = (swap ? 1 : 0) | (dx < 0 ? 2 : 0) | (dy < 0 ? 4 : 0);
	return swap ? (Point){(int)ay, (int)ax} : (Point){(int)ax, (int)ay};
}

/* The inverse of fold for mirror sym. */
static Point unfold(Point p, int sym)
{
	Point q = sym & 1 ? (Point){p.y, p.x} : p;
	if (sym & 2)
		q.x = -q.x;
	if (sym & 4)
		q.y = -q.y;
	return q;
}

/* Alike in shape to core/circle_bresenham.c's walk, on purpose: this is the
 * lab manual's midpoint circle (p_0 = 1 - r), the reference for students, and
 * that is the Bresenham circle (d_0 = 3 - 2r) cglab draws; they differ in d. */
/* The midpoint decision parameter before step k (k >= 1): p_0 = 1 - r, then the walk's updates. */
static long decision(int r, int k)
{
	long x = 0, y = r, p = 1 - r;
	for (int j = 1; j < k; j++) {
		if (p < 0) {
			p += 2 * x + 3;
		} else {
			p += 2 * (x - y) + 5;
			y--;
		}
		x++;
	}
	return p;
}

static bool contains(const Point *oct, size_t n, Point p)
{
	for (size_t i = 0; i < n; i++)
		if (oct[i].x == p.x && oct[i].y == p.y)
			return true;
	return false;
}

static bool judge(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	CircleCase inst = instance(k, st);
	const CircleCase *cc = &inst;
	size_t cap = (size_t)cc->r + 2;
	Point *oct = malloc(cap * sizeof *oct);
	Point *seen = malloc((r->n + 1) * sizeof *seen);
	if (!oct || !seen) {
		free(oct);
		free(seen);
		snprintf(msg, len, "out of memory");
		return false;
	}
	size_t m = circle_octant(cc->r, oct, cap), nseen = 0;
	bool ok = true;
	for (size_t i = 0; i < r->n && ok; i++) {
		int sym;
		Point f = fold((int64_t)r->plots[i].x - cc->xc, (int64_t)r->plots[i].y - cc->yc, &sym);
		if (contains(seen, nseen, f))
			continue;
		if (nseen >= m || f.x != oct[nseen].x || f.y != oct[nseen].y) {
			char theirs[64] = "the midpoint circle has no more steps";
			char p[120] = "";
			if (nseen < m) {
				Point q = unfold(oct[nseen], sym);
				snprintf(theirs, sizeof theirs, "the midpoint circle plots (%d,%d)",
				         cc->xc + q.x, cc->yc + q.y);
				if (nseen >= 1)
					snprintf(p, sizeof p, " (p_%zu = %ld)", nseen - 1,
					         decision(cc->r, (int)nseen));
			}
			if (nseen >= 1 && nseen < m && decision(cc->r, (int)nseen) == 0) {
				snprintf(p + strlen(p), sizeof p - strlen(p), ": p = f(midpoint) - 1/4, so "
				         "p = 0 is outside the circle");
				st->fault = "takes p = 0 as inside the circle: with p0 = 1 - r the midpoint is "
				            "then outside it (keep y only while p < 0)";
			} else if (nseen == 0 && m > 1 && f.x == oct[1].x && f.y == oct[1].y) {
				st->fault = "never plots the first step, (xc, yc + r) and its images: plot "
				            "before the first update";
			}
			snprintf(msg, len, "step %zu: you plotted (%d,%d), %s%s", nseen, r->plots[i].x,
			         r->plots[i].y, theirs, p);
			ok = false;
		}
		seen[nseen++] = f;
	}
	if (ok && nseen < m) {
		Point q = oct[nseen];
		snprintf(msg, len, "step %zu: you plotted nothing, the midpoint circle plots (%d,%d)",
		         nseen, cc->xc + q.x, cc->yc + q.y);
		ok = false;
	}
	/* Every step's eight images, each plotted (the folded sequence already rules out extras). */
	for (size_t s = 0; s < m && ok; s++) {
		for (int sym = 0; sym < 8 && ok; sym++) {
			Point q = unfold(oct[s], sym);
			int x = cc->xc + q.x, y = cc->yc + q.y;
			bool found = false;
			for (size_t i = 0; i < r->n && !found; i++)
				found = r->plots[i].x == x && r->plots[i].y == y;
			if (!found) {
				snprintf(msg, len, "step %zu: you did not plot (%d,%d), one of the eight "
				         "symmetric points of (%d,%d)", s, x, y, cc->xc + oct[s].x,
				         cc->yc + oct[s].y);
				st->fault = "leaves out some of the eight symmetric points of each step";
				ok = false;
			}
		}
	}
	free(oct);
	free(seen);
	return ok;
}

/*
 * Case k for --show: step j is the student's plots that fold onto the j-th
 * new first-octant point (in the order they first appear) against the eight
 * images of the midpoint walk's j-th point.
 */
static StudentRun *show(int k, const RunResult *r, const CheckState *st)
{
	CircleCase inst = instance(k, st);
	const CircleCase *cc = &inst;
	size_t cap = (size_t)cc->r + 2;
	Point *oct = malloc(cap * sizeof *oct), *seen = malloc((r->n + 1) * sizeof *seen);
	int64_t *step_of = malloc((r->n + 1) * sizeof *step_of);
	StudentRun *run = NULL;
	if (!oct || !seen || !step_of)
		goto out;
	size_t m = circle_octant(cc->r, oct, cap), nseen = 0;
	for (size_t i = 0; i < r->n; i++) {
		int sym;
		Point f = fold((int64_t)r->plots[i].x - cc->xc, (int64_t)r->plots[i].y - cc->yc, &sym);
		size_t j = 0;
		while (j < nseen && (seen[j].x != f.x || seen[j].y != f.y))
			j++;
		if (j == nseen)
			seen[nseen++] = f;
		step_of[i] = (int64_t)j;
	}
	int64_t n = (int64_t)(nseen > m ? nseen : m);
	if (n == 0 || !(run = studentrun_new(n, r->n, 8 * m)))
		goto out;
	snprintf(run->lab, sizeof run->lab, "circles");
	snprintf(run->function, sizeof run->function, "draw_circle");
	snprintf(run->reference, sizeof run->reference, "the midpoint circle");
	run->circle = true;
	run->a = (Point){cc->xc, cc->yc};
	run->r = run->ry = cc->r;
	/* The student's plots grouped by step, in plotting order within a step. */
	for (size_t i = 0; i < r->n; i++)
		run->yours_at[step_of[i] + 1]++;
	for (int64_t j = 0; j < n; j++)
		run->yours_at[j + 1] += run->yours_at[j];
	int64_t *fill = calloc((size_t)n, sizeof *fill);
	if (!fill) {
		studentrun_free(run);
		run = NULL;
		goto out;
	}
	for (size_t i = 0; i < r->n; i++) {
		int64_t j = step_of[i];
		run->yours[run->yours_at[j] + fill[j]++] = (Point){r->plots[i].x, r->plots[i].y};
	}
	free(fill);
	/* The reference's eight images a step (fewer where they coincide). */
	size_t nref = 0;
	for (int64_t j = 0; j < n; j++) {
		run->ref_at[j] = (int64_t)nref;
		for (int sym = 0; sym < 8 && (size_t)j < m; sym++) {
			Point q = unfold(oct[j], sym);
			Point p = {cc->xc + q.x, cc->yc + q.y};
			bool dup = false;
			for (size_t i = (size_t)run->ref_at[j]; i < nref && !dup; i++)
				dup = run->ref[i].x == p.x && run->ref[i].y == p.y;
			if (!dup)
				run->ref[nref++] = p;
		}
	}
	run->ref_at[n] = (int64_t)nref;
	run->wrong = 0;
	while (run->wrong + 1 < n && runview_step_same(run, run->wrong))
		run->wrong++;
out:
	free(oct);
	free(seen);
	free(step_of);
	return run;
}

enum { CC_ZERO, CC_SMALL, CC_LARGE, CC_OFF, CC_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass classes[CC_COUNT] = {
	[CC_ZERO] = {"radius 0", "fails only radius 0: a circle of radius 0 is its centre pixel"},
	[CC_SMALL] = {"small radii", "fails only the small radii (1 to 9)"},
	[CC_LARGE] = {"large radii", "fails only the large radii (10 and more)"},
	[CC_OFF] = {"off-canvas", "fails only circles that leave the canvas: plot every pixel, "
	            "putpixel clips"},
};

static unsigned classes_of(int k, const CheckState *st)
{
	CircleCase inst = instance(k, st);
	const CircleCase *c = &inst;
	bool inside = c->xc - c->r >= 0 && c->yc - c->r >= 0 && c->xc + c->r < 640 &&
	              c->yc + c->r < 480;
	unsigned m = c->r == 0 ? 1u << CC_ZERO : c->r < 10 ? 1u << CC_SMALL : 1u << CC_LARGE;
	return m | (inside ? 0 : 1u << CC_OFF);
}

/*
 * The midpoint circle is the one reference: with integer centre and radius
 * the textbook's variants light the same pixels (p0 = 5/4 - r differs from
 * 1 - r by 1/4, and p is an integer; Bresenham's d = 2p + 1), and no
 * midpoint lies exactly on the circle ((x+1)^2 + (y-1/2)^2 - r^2 is never
 * an integer), so a circle has no ties.
 */
static const char *checked_as(const CheckState *st)
{
	(void)st;
	return "midpoint circle (p0 = 1 - r; 5/4 - r and Bresenham's d0 = 3 - 2r light the same "
	       "pixels)";
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_circle_kind = {
	"circle", "CHECK_CIRCLE", "void draw_circle(int xc, int yc, int r)",
	"the midpoint circle (p0 = 1 - r, 8-way symmetry): radii 0 up to 239, off-canvas "
	"centres, compared step by step",
	NCASES, prepare, judge, 100000, true, show,
	classes, CC_COUNT, classes_of, NULL, checked_as,
};
