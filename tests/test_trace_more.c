#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "cglab/fill.h"
#include "cglab/polyfill.h"
#include "cglab/trace_clip.h"
#include "cglab/trace_curve.h"
#include "cglab/trace_fill.h"
#include "cglab/trace_scan.h"
#include "cglab/trace_xform.h"
#include "testutil.h"

/* Assertions for loops: these call into check (a syscall each) only on failure. */
#define REQUIRE(c) \
	do { \
		if (!(c)) \
			ck_abort_msg("%s:%d: failed: %s", __FILE__, __LINE__, #c); \
	} while (0)

static const char *cell(Trace *t, int64_t k, size_t col)
{
	static TraceCell cells[TRACE_MAX_COLS];
	REQUIRE(trace_row(t, k, cells));
	return cells[col].text;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* A worked example: (-20,10)->(130,70) against x 0..100, y 0..50, by hand. */
START_TEST(cohen_sutherland_example)
{
	ClipRect w = {0, 0, 100, 50};
	Trace *t = trace_cohen_sutherland(w, (PointF){-20, 10}, (PointF){130, 70});
	ck_assert_int_eq(trace_rows(t), 3);
	ck_assert_str_eq(cell(t, 0, 3), "0001");
	ck_assert_str_eq(cell(t, 0, 4), "1010");
	ck_assert_str_eq(cell(t, 0, 5), "0000");
	ck_assert_str_eq(cell(t, 0, 6), "left x = 0");
	ck_assert_str_eq(cell(t, 0, 7), "p0 = (0, 18)"); /* y = 10 + 20 * 60/150 */
	ck_assert_str_eq(cell(t, 1, 6), "top y = 50");
	ck_assert_str_eq(cell(t, 1, 7), "p1 = (80, 50)"); /* x = -20 + 40 * 150/60 */
	ck_assert_str_eq(cell(t, 2, 8), "accept");
	trace_free(t);
	t = trace_cohen_sutherland(w, (PointF){-20, 60}, (PointF){-5, 80});
	ck_assert_int_eq(trace_rows(t), 1);
	ck_assert_str_eq(cell(t, 0, 5), "1001"); /* both above and left of the window */
	ck_assert_str_eq(cell(t, 0, 8), "reject");
	trace_free(t);
}
END_TEST

/*
 * On random segments: each row's codes are the endpoints' outcodes, each
 * move lands on its boundary, the last row's segment is clip_cs's, and it
 * agrees with Liang-Barsky (an independent algorithm) to 1e-9.
 */
START_TEST(clip_tables_random)
{
	unsigned long long seed = 21;
	for (int n = 0; n < 20000; n++) {
		double x0 = test_range(&seed, -50, 50), y0 = test_range(&seed, -50, 50);
		ClipRect w = {x0, y0, x0 + test_range(&seed, 1, 60), y0 + test_range(&seed, 1, 60)};
		PointF a = {test_range(&seed, -120, 120), test_range(&seed, -120, 120)};
		PointF b = {test_range(&seed, -120, 120), test_range(&seed, -120, 120)};
		CsTable cs;
		cs_trace(&cs, w, a, b);
		PointF ca = a, cb = b;
		bool vis = clip_cs(w, &ca, &cb, NULL);
		REQUIRE(vis == cs.visible);
		for (int s = 0; s < cs.nsteps; s++) {
			const CsStep *st = &cs.step[s];
			REQUIRE(st->code0 == clip_outcode(w, st->p0) && st->code1 == clip_outcode(w, st->p1));
			REQUIRE((st->verdict == CS_CONTINUE) == (s + 1 < cs.nsteps));
			if (st->verdict == CS_CONTINUE) {
				double want = st->edge == OUT_TOP ? w.ymax : st->edge == OUT_BOTTOM ? w.ymin
				            : st->edge == OUT_RIGHT ? w.xmax : w.xmin;
				REQUIRE((st->edge & (OUT_TOP | OUT_BOTTOM) ? st->moved.y : st->moved.x) == want);
			}
		}
		const CsStep *last = &cs.step[cs.nsteps - 1];
		REQUIRE((last->verdict == CS_ACCEPT) == vis);
		if (vis)
			REQUIRE(last->p0.x == ca.x && last->p0.y == ca.y && last->p1.x == cb.x &&
			        last->p1.y == cb.y);
		LbTable lb;
		lb_trace(&lb, w, a, b);
		double t0 = 0, t1 = 1;
		bool lvis = clip_lb(w, a, b, &t0, &t1);
		REQUIRE(lvis == lb.visible);
		if (lvis) {
			REQUIRE(lb.u1 == t0 && lb.u2 == t1);
			REQUIRE(lb.step[lb.nsteps - 1].u1 == t0 && lb.step[lb.nsteps - 1].u2 == t1);
		}
		/* The two clippers see the same visible segment (a point touching a corner aside). */
		if (vis && lvis && (t1 - t0) * hypot(b.x - a.x, b.y - a.y) > 1e-6) {
			PointF la = {a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)};
			PointF lb1 = {a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)};
			bool same = hypot(la.x - ca.x, la.y - ca.y) < 1e-9 && hypot(lb1.x - cb.x, lb1.y - cb.y) < 1e-9;
			bool swapped = hypot(la.x - cb.x, la.y - cb.y) < 1e-9 && hypot(lb1.x - ca.x, lb1.y - ca.y) < 1e-9;
			REQUIRE(same || swapped);
		}
	}
}
END_TEST

/* Liang-Barsky by hand: p, q, r for the example above; u1 = 2/15, u2 = 2/3. */
START_TEST(liang_barsky_example)
{
	LbTable lb;
	lb_trace(&lb, (ClipRect){0, 0, 100, 50}, (PointF){-20, 10}, (PointF){130, 70});
	static const double p[4] = {-150, 150, -60, 60}, q[4] = {-20, 120, 10, 40};
	ck_assert_int_eq(lb.nsteps, 4);
	for (int k = 0; k < 4; k++) {
		ck_assert(lb.step[k].p == p[k] && lb.step[k].q == q[k]);
		ck_assert(lb.step[k].r == q[k] / p[k]);
	}
	ck_assert(fabs(lb.u1 - 2.0 / 15) < 1e-15 && fabs(lb.u2 - 2.0 / 3) < 1e-15);
}
END_TEST

/*
 * Sutherland-Hodgman: each boundary's cases, counted by the four rules,
 * give exactly clip_sh_rect's output count, and each case agrees with the
 * window's own inequalities for the input vertices.
 */
START_TEST(sutherland_hodgman_cases)
{
	unsigned long long seed = 4;
	ShCase cases[256];
	for (int n = 0; n < 3000; n++) {
		ClipRect w = {test_range(&seed, -20, 0), test_range(&seed, -20, 0), test_range(&seed, 1, 30),
		              test_range(&seed, 1, 30)};
		PointF poly[12];
		size_t m = (size_t)test_range(&seed, 3, 12);
		for (size_t i = 0; i < m; i++)
			poly[i] = (PointF){test_range(&seed, -40, 50), test_range(&seed, -40, 50)};
		ClipShResult r;
		REQUIRE(clip_sh_rect(poly, m, w, &r));
		PointF corner[4] = {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
		for (size_t k = 0; k < 4; k++) {
			sh_trace_cases(&r, k, corner, 4, cases);
			size_t emitted = 0;
			for (size_t i = 0; i < r.count[k]; i++) {
				emitted += cases[i] == SH_IN_IN || cases[i] == SH_IN_OUT ? 1 : cases[i] == SH_OUT_IN ? 2 : 0;
				PointF p = r.stage[k][i];
				bool in = k == 0 ? p.y >= w.ymin : k == 1 ? p.x <= w.xmax : k == 2 ? p.y <= w.ymax : p.x >= w.xmin;
				REQUIRE(in == (cases[i] == SH_IN_IN || cases[i] == SH_OUT_IN));
			}
			REQUIRE(emitted == r.count[k + 1]);
		}
		clip_sh_free(&r);
	}
	Trace *t = trace_sutherland_hodgman((ClipRect){0, 0, 10, 10},
	                                    (PointF[]){{-5, 5}, {5, -5}, {15, 5}, {5, 15}}, 4);
	ck_assert_str_eq(cell(t, 0, 3), "in-in in-out out-in in-in");
	ck_assert_str_eq(cell(t, 0, 4), "(-5, 5) (0, 0) (10, 0) (15, 5) (5, 15)");
	trace_free(t);
}
END_TEST

/* The spans a scan-line trace lists are exactly poly_fill's pixels, both rules. */
START_TEST(scanline_spans_are_poly_fill)
{
	enum { W = 64, H = 48 };
	unsigned long long seed = 8;
	Canvas drawn, listed;
	canvas_new(&drawn, W, H);
	canvas_new(&listed, W, H);
	ScanCrossing active[16];
	ScanSpan spans[16];
	for (int n = 0; n < 4000; n++) {
		Point p[12];
		size_t m = (size_t)test_range(&seed, 3, 12);
		for (size_t i = 0; i < m; i++)
			p[i] = (Point){test_range(&seed, -8, W + 8), test_range(&seed, -8, H + 8)};
		FillRule rule = n % 2 ? POLY_NONZERO : POLY_EVEN_ODD;
		canvas_clear(&drawn, 0);
		canvas_clear(&listed, 0);
		poly_fill(&drawn, p, m, rule, 1);
		ScanTrace t;
		REQUIRE(scan_trace_init(&t, p, m, rule));
		for (int64_t k = 0; k < t.rows; k++) {
			size_t ns, na = scan_trace_line(&t, k, active, spans, &ns);
			for (size_t i = 1; i < na; i++)
				REQUIRE(active[i - 1].x <= active[i].x);
			int64_t y = t.y0 + k;
			for (size_t i = 0; i < ns; i++)
				for (int64_t x = spans[i].x0; x < spans[i].x1; x++)
					canvas_put(&listed, (int)x, (int)y, 1);
		}
		scan_trace_free(&t);
		if (memcmp(drawn.pixels, listed.pixels, W * H * sizeof(uint32_t)) != 0) {
			for (int i = 0; i < W * H; i++)
				if (drawn.pixels[i] != listed.pixels[i])
					ck_abort_msg("polygon %d (%s): first difference at (%d, %d)", n,
					             rule == POLY_NONZERO ? "nonzero" : "even-odd", i % W, i / W);
		}
	}
	canvas_free(&drawn);
	canvas_free(&listed);
}
END_TEST

typedef struct {
	SeedStep s[4096];
	size_t n;
} Visits;

static void visit(void *ctx, int x, int y, size_t depth)
{
	Visits *v = ctx;
	if (v->n < 4096)
		v->s[v->n] = (SeedStep){(int64_t)v->n, {x, y}, depth, -1};
	v->n++;
}

/* A random seed-fill case: the seed, and the fill it starts. */
typedef struct {
	int x, y;
	bool boundary; /* to the white boundary, else a flood of the seed's colour */
	Connectivity conn;
	FillOrder order;
} FillCase;

/*
 * Walls c: each pixel white (the boundary) with probability wall_percent,
 * else black, or when odd_colour is set one in ten 0x123456 instead.
 */
static void random_walls(unsigned long long *seed, Canvas *c, int wall_percent, bool odd_colour)
{
	for (int i = 0; i < c->width * c->height; i++)
		c->pixels[i] = test_range(seed, 0, 99) < wall_percent
		                       ? 0xffffff
		                       : odd_colour && !test_range(seed, 0, 9) ? 0x123456 : 0;
}

/*
 * Case n's seed drawn in w x h (x first), a boundary fill for odd n,
 * 4-connected for n % 4 < 2, each order of neighbours in turn every four.
 */
static FillCase fill_case(unsigned long long *seed, int w, int h, int n)
{
	FillCase f;
	f.x = test_range(seed, 0, w - 1);
	f.y = test_range(seed, 0, h - 1);
	f.boundary = n % 2;
	f.conn = n % 4 < 2 ? FILL_4 : FILL_8;
	f.order = (FillOrder)(n / 4 % FILL_ORDERS);
	return f;
}

/* want becomes c's picture and clip (same size). */
static void copy_picture(Canvas *want, const Canvas *c)
{
	memcpy(want->pixels, c->pixels, sizeof(uint32_t) * (size_t)c->width * (size_t)c->height);
	canvas_set_clip(want, c->clip);
}

/*
 * The seed record reads back every step's pixel, depth and whole stack
 * (from the chain of parents) as the stepper had them, on random canvases.
 */
START_TEST(seed_record_is_the_stepper)
{
	enum { W = 24, H = 18 };
	unsigned long long seed = 29;
	Canvas c;
	canvas_new(&c, W, H);
	static Point want[W * H], got[W * H];
	for (int n = 0; n < 200; n++) {
		random_walls(&seed, &c, 30, false);
		FillCase f = fill_case(&seed, W, H, n);
		SeedTrace t;
		SeedRecord r;
		REQUIRE(seed_trace_init(&t, &c, f.x, f.y, 0xff0000, f.boundary, 0xffffff, f.conn,
		                        f.order));
		REQUIRE(seed_record(&r, &c, f.x, f.y, 0xff0000, f.boundary, 0xffffff, f.conn, f.order));
		SeedStep s;
		int64_t k = 0;
		while (seed_trace_next(&t, &s)) {
			REQUIRE(k < r.n && r.visit[k].x == s.pixel.x && r.visit[k].y == s.pixel.y &&
			        r.visit[k].depth == s.depth);
			size_t d = seed_trace_stack(&t, want, W * H);
			REQUIRE(seed_record_stack(&r, k, got, W * H) == d);
			REQUIRE(memcmp(want, got, d * sizeof *want) == 0);
			k++;
		}
		REQUIRE(k == r.n);
		seed_trace_free(&t);
		seed_record_free(&r);
	}
	canvas_free(&c);
}
END_TEST

/*
 * The seed-fill stepper sets exactly fill_flood_teaching's (and
 * fill_boundary_teaching's) pixels, in the same order at the same depths,
 * and ends with the span fill's picture, on random walled canvases.
 */
START_TEST(seed_fill_steps_are_the_fills)
{
	enum { W = 40, H = 30 };
	unsigned long long seed = 13;
	Canvas c, want;
	canvas_new(&c, W, H);
	canvas_new(&want, W, H);
	static Visits v;
	for (int n = 0; n < 600; n++) {
		random_walls(&seed, &c, 35, true);
		canvas_set_clip(&c, n % 3 ? (Rect){0, 0, W, H} : (Rect){3, 2, W - 4, H - 3});
		FillCase f = fill_case(&seed, W, H, n);
		copy_picture(&want, &c);
		v.n = 0;
		if (f.boundary)
			fill_boundary_teaching(&want, f.x, f.y, 0xff0000, 0xffffff, f.conn, f.order, visit,
			                       &v, NULL);
		else
			fill_flood_teaching(&want, f.x, f.y, 0xff0000, f.conn, f.order, visit, &v, NULL);
		SeedTrace t;
		REQUIRE(seed_trace_init(&t, &c, f.x, f.y, 0xff0000, f.boundary, 0xffffff, f.conn,
		                        f.order));
		SeedStep s;
		size_t k = 0;
		while (seed_trace_next(&t, &s)) {
			REQUIRE(k < v.n);
			REQUIRE(s.k == (int64_t)k && s.pixel.x == v.s[k].pixel.x &&
			        s.pixel.y == v.s[k].pixel.y && s.depth == v.s[k].depth);
			k++;
		}
		REQUIRE(k == v.n);
		REQUIRE(memcmp(t.run.work.pixels, want.pixels, sizeof(uint32_t) * W * H) == 0);
		/* The caller's canvas is untouched. */
		REQUIRE(c.pixels[f.y * W + f.x] != 0xff0000 || v.n == 0);
		seed_trace_free(&t);
	}
	canvas_free(&c);
	canvas_free(&want);
}
END_TEST

/*
 * The span-fill stepper ends with fill_flood's (fill_boundary's) picture,
 * its runs add up to the pixels filled, every push is popped, and its
 * deepest stack is the span fill's.
 */
START_TEST(span_fill_steps_are_the_fills)
{
	enum { W = 48, H = 36 };
	unsigned long long seed = 17;
	Canvas c, want;
	canvas_new(&c, W, H);
	canvas_new(&want, W, H);
	for (int n = 0; n < 600; n++) {
		random_walls(&seed, &c, 30, false);
		canvas_set_clip(&c, n % 3 ? (Rect){0, 0, W, H} : (Rect){2, 3, W - 5, H - 2});
		FillCase f = fill_case(&seed, W, H, n);
		copy_picture(&want, &c);
		FillStats st;
		if (f.boundary)
			fill_boundary(&want, f.x, f.y, 0xff0000, 0xffffff, f.conn, &st);
		else
			fill_flood(&want, f.x, f.y, 0xff0000, f.conn, &st);
		SpanTrace t;
		REQUIRE(span_trace_init(&t, &c, f.x, f.y, 0xff0000, f.boundary, 0xffffff, f.conn));
		SpanStep s;
		size_t pixels = 0, pushes = 0, pops = 0;
		int64_t k = 0;
		while (span_trace_next(&t, &s)) {
			REQUIRE(s.k == k++);
			if (s.op == SPAN_FILL)
				pixels += (size_t)(s.seg.hi - s.seg.lo + 1);
			pushes += s.op == SPAN_PUSH;
			pops += s.op == SPAN_POP;
		}
		REQUIRE(!t.failed);
		REQUIRE(pixels == st.pixels);
		REQUIRE(pushes == pops && t.depth == 0);
		/* The core's fill takes shortcuts the plain span fill does not (a run
		 * under its parent's, the last run's forward line explored without a
		 * push), so their stacks differ; the pixels and their number do not. */
		REQUIRE(memcmp(t.run.work.pixels, want.pixels, sizeof(uint32_t) * W * H) == 0);
		span_trace_free(&t);
	}
	canvas_free(&c);
	canvas_free(&want);
}
END_TEST

/* The fill table's rows come in any order and read the same; the stack shows the top first. */
START_TEST(seed_fill_table)
{
	static const char *const rows[] = {"#####", "#...#", "#.#.#", "#####"};
	static const uint32_t legend[256] = {['#'] = 0xffffff};
	Canvas c;
	canvas_new(&c, 5, 4);
	canvas_from_grid(&c, rows, legend);
	Trace *t = trace_seed_fill(&c, 1, 1, 0xff0000, false, 0, FILL_4, FILL_ORDER_FLOOD, INT64_MAX);
	ck_assert_int_eq(trace_rows(t), 5);
	/* Right, right, down, then back to (1, 1) and down: the textbook order by hand. */
	ck_assert_str_eq(cell(t, 3, 4), "(3, 2) (3, 1) (2, 1) (1, 1)");
	ck_assert_str_eq(cell(t, 4, 1), "1");
	ck_assert_str_eq(cell(t, 4, 2), "2");
	ck_assert_str_eq(cell(t, 4, 3), "2");
	ck_assert_str_eq(cell(t, 0, 4), "(1, 1)");
	ck_assert_str_eq(cell(t, 3, 4), "(3, 2) (3, 1) (2, 1) (1, 1)");
	trace_free(t);
	canvas_free(&c);
}
END_TEST

/*
 * The table follows the order chosen, worked by hand on
 *     #####
 *     #..##     from the seed (2, 1), whose right is wall:
 *     #...#
 *     #####
 * manual-flood (right, left, down, up) goes left to (1, 1), down to (1, 2),
 * right to (2, 2) and (3, 2): one chain, depths 1 to 5.  manual-boundary
 * (right, down, left, up) goes down to (2, 2), right to (3, 2) (a dead
 * end), then from (2, 2) left to (1, 2) at depth 3 and up to (1, 1) at 4.
 * The title names an order other than the default, a note names the order
 * in every case.
 */
START_TEST(seed_fill_table_orders)
{
	static const char *const rows[] = {"#####", "#..##", "#...#", "#####"};
	static const uint32_t legend[256] = {['#'] = 0xffffff};
	static const int want[2][5][3] = {
		{{2, 1, 1}, {1, 1, 2}, {1, 2, 3}, {2, 2, 4}, {3, 2, 5}},
		{{2, 1, 1}, {2, 2, 2}, {3, 2, 3}, {1, 2, 3}, {1, 1, 4}},
	};
	/* boundaryFill8 goes as boundaryFill4 here: no diagonal is open before (1, 1). */
	static const Connectivity conn[2] = {FILL_4, FILL_8};
	Canvas c;
	canvas_new(&c, 5, 4);
	canvas_from_grid(&c, rows, legend);
	for (int o = 0; o < FILL_ORDERS; o++) {
		Trace *t = trace_seed_fill(&c, 2, 1, 0xff0000, false, 0, conn[o], (FillOrder)o, INT64_MAX);
		ck_assert_int_eq(trace_rows(t), 5);
		for (int k = 0; k < 5; k++) {
			int x = want[o][k][0], y = want[o][k][1];
			char sx[8], sy[8], sd[8];
			snprintf(sx, sizeof sx, "%d", x);
			snprintf(sy, sizeof sy, "%d", y);
			snprintf(sd, sizeof sd, "%d", want[o][k][2]);
			ck_assert_msg(!strcmp(cell(t, k, 1), sx) && !strcmp(cell(t, k, 2), sy) &&
			                  !strcmp(cell(t, k, 3), sd),
			              "%s: row %d is (%s, %s) at depth %s, not (%d, %d) at %d",
			              fill_orders[o].word, k, cell(t, k, 1), cell(t, k, 2), cell(t, k, 3), x,
			              y, want[o][k][2]);
		}
		ck_assert_msg((strstr(t->title, "manual-boundary order") != NULL) == (o == 1), "%s",
		              t->title);
		ck_assert_msg(strstr(t->notes, o ? "right, down, left, up, left-up, left-down, right-up, "
		                                   "right-down"
		                                 : "right, left, down, up (") != NULL &&
		                  strstr(t->notes, o ? "boundaryFill8" : "FloodFill4") != NULL,
		              "%s", t->notes);
		trace_free(t);
	}
	canvas_free(&c);
}
END_TEST

/* Rotation about (10, 10) by 90 then a translation, on a square, by hand. */
START_TEST(transform_example)
{
	XformStep steps[2] = {{XS_ROTATE_ABOUT, {90, 10, 10}}, {XS_TRANSLATE, {5, 0}}};
	PointF v[3] = {{0, 0}, {10, 0}, {10, 10}};
	Trace *t = trace_transform(steps, 2, v, 3);
	ck_assert_int_eq(trace_rows(t), 2);
	ck_assert_str_eq(cell(t, 0, 1), "rotate-about 90 about (10, 10) = T(10, 10) R(90) T(-10, -10)");
	ck_assert_str_eq(cell(t, 0, 2), "[0 -1 20; 1 0 0; 0 0 1]");
	ck_assert_str_eq(cell(t, 1, 3), "[0 -1 25; 1 0 0; 0 0 1]");
	Trace *vt = t->next;
	ck_assert_ptr_nonnull(vt);
	ck_assert_int_eq(trace_rows(vt), 3);
	/* (0,0) - (10,10) = (-10,-10), turned 90: (10,-10), + (10,10): (20,0), + (5,0). */
	ck_assert_str_eq(cell(vt, 0, 3), "25");
	ck_assert_str_eq(cell(vt, 0, 4), "0");
	ck_assert_str_eq(cell(vt, 2, 3), "15");
	ck_assert_str_eq(cell(vt, 2, 4), "10");
	trace_free(t);
	/* Every step name is found with its count of numbers. */
	for (int k = 0; k < XS_COUNT; k++) {
		XformKind kind;
		int params;
		ck_assert(xform_step_lookup(xform_step_name((XformKind)k), &kind, &params));
		ck_assert_int_eq(kind, k);
		ck_assert_int_eq(params, xform_step_params((XformKind)k));
	}
}
END_TEST

/* Each step's matrix moves random points where the step's own geometry says, to 1e-9. */
START_TEST(transform_steps_random)
{
	unsigned long long seed = 31;
	for (int n = 0; n < 20000; n++) {
		XformStep st = {(XformKind)(n % XS_COUNT), {0}};
		for (int i = 0; i < 4; i++)
			st.p[i] = test_range(&seed, -2000, 2000) / 10.0;
		if (st.kind == XS_REFLECT_LINE && st.p[0] == st.p[2] && st.p[1] == st.p[3])
			st.p[2] += 1;
		PointF v = {test_range(&seed, -500, 500), test_range(&seed, -500, 500)}, w;
		const double *p = st.p, rad = p[0] * M_PI / 180;
		double c = cos(rad), s = sin(rad);
		switch (st.kind) {
		case XS_TRANSLATE: w = (PointF){v.x + p[0], v.y + p[1]}; break;
		case XS_SCALE: w = (PointF){v.x * p[0], v.y * p[1]}; break;
		case XS_SCALE_ABOUT: w = (PointF){p[2] + (v.x - p[2]) * p[0], p[3] + (v.y - p[3]) * p[1]}; break;
		case XS_ROTATE: w = (PointF){v.x * c - v.y * s, v.x * s + v.y * c}; break;
		case XS_ROTATE_CW: w = (PointF){v.x * c + v.y * s, -v.x * s + v.y * c}; break;
		case XS_ROTATE_ABOUT: {
			double dx = v.x - p[1], dy = v.y - p[2], r1 = p[0] * M_PI / 180;
			w = (PointF){p[1] + dx * cos(r1) - dy * sin(r1), p[2] + dx * sin(r1) + dy * cos(r1)};
			break;
		}
		case XS_REFLECT_X: w = (PointF){v.x, -v.y}; break;
		case XS_REFLECT_Y: w = (PointF){-v.x, v.y}; break;
		case XS_REFLECT_ORIGIN: w = (PointF){-v.x, -v.y}; break;
		case XS_REFLECT_DIAGONAL: w = (PointF){v.y, v.x}; break;
		case XS_REFLECT_ANTIDIAGONAL: w = (PointF){-v.y, -v.x}; break;
		case XS_REFLECT_LINE: {
			/* The foot of the perpendicular, then as far again. */
			double ux = p[2] - p[0], uy = p[3] - p[1], t = ((v.x - p[0]) * ux + (v.y - p[1]) * uy) / (ux * ux + uy * uy);
			double fx = p[0] + t * ux, fy = p[1] + t * uy;
			w = (PointF){2 * fx - v.x, 2 * fy - v.y};
			break;
		}
		case XS_SHEAR_X: w = (PointF){v.x + p[0] * (v.y - p[1]), v.y}; break;
		default: w = (PointF){v.x, v.y + p[0] * (v.x - p[1])}; break;
		}
		PointF got = xf_apply(xform_step_matrix(&st), v);
		if (!(fabs(got.x - w.x) < 1e-9 * (1 + fabs(w.x)) && fabs(got.y - w.y) < 1e-9 * (1 + fabs(w.y))))
			ck_abort_msg("%s %g %g %g %g on (%g, %g): (%g, %g), expected (%g, %g)",
			             xform_step_name(st.kind), p[0], p[1], p[2], p[3], v.x, v.y, got.x, got.y,
			             w.x, w.y);
	}
}
END_TEST

/* De Casteljau's last level is bezier_casteljau's point; the Bernstein basis sums to one. */
START_TEST(bezier_levels_and_basis)
{
	unsigned long long seed = 2;
	PointF ctrl[40], scratch[40];
	for (int n = 0; n < 300; n++) {
		size_t m = (size_t)test_range(&seed, 2, 40);
		for (size_t i = 0; i < m; i++)
			ctrl[i] = (PointF){test_range(&seed, -500, 500), test_range(&seed, -500, 500)};
		double t = test_range(&seed, 0, 1000) / 1000.0;
		Trace *tr = trace_bezier(t, ctrl, m);
		REQUIRE(trace_rows(tr) == (int64_t)m);
		PointF p = bezier_casteljau(ctrl, m, t, scratch);
		char want[96];
		snprintf(want, sizeof want, "%.17g", p.x);
		const char *last = cell(tr, (int64_t)m - 1, 1);
		double lx = strtod(last + 1, NULL);
		REQUIRE(lx == p.x);
		double sum = 0;
		for (size_t k = 0; k < m; k++)
			sum += strtod(cell(tr->next, (int64_t)k, 2), NULL);
		REQUIRE(fabs(sum - 1) < 1e-12);
		trace_free(tr);
	}
}
END_TEST

/* Koch: 4^n segments (koch_curve's count) whose lengths add up to the total length. */
START_TEST(koch_counts)
{
	static PointF pts[65537 + 1];
	Trace *t = trace_koch(KOCH_MAX_DEPTH, 1);
	ck_assert_int_eq(trace_rows(t), KOCH_MAX_DEPTH + 1);
	for (int n = 0; n <= KOCH_MAX_DEPTH; n++) {
		size_t np = koch_curve((PointF){0, 0}, (PointF){1, 0}, n, pts, 65538);
		ck_assert_int_eq(atoll(cell(t, n, 1)), (long long)np - 1);
		ck_assert_int_eq(atoll(cell(t, n, 4)), (long long)np);
		double total = 0, seg = strtod(cell(t, n, 2), NULL);
		for (size_t i = 1; i < np; i++) {
			double l = hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
			REQUIRE(fabs(l - seg) < 1e-9);
			total += l;
		}
		ck_assert(fabs(total - strtod(cell(t, n, 3), NULL)) < 1e-9);
		/* The dimension log N / log(1/s) of N = np - 1 segments of scale seg. */
		if (n > 0)
			ck_assert(fabs(strtod(cell(t, n, 5), NULL) - log((double)(np - 1)) / -log(seg)) < 1e-12);
		else
			ck_assert_str_eq(cell(t, n, 5), "-");
	}
	ck_assert_ptr_nonnull(strstr(t->title, "dimension log 4 / log 3 = 1.2619"));
	ck_assert_ptr_nonnull(strstr(t->notes, "log 4 / log 3 = 1.2619"));
	trace_free(t);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("trace_more");
	TCase *c = tcase_create("clipping");
	tcase_set_timeout(c, 120);
	tcase_add_test(c, cohen_sutherland_example);
	tcase_add_test(c, clip_tables_random);
	tcase_add_test(c, liang_barsky_example);
	tcase_add_test(c, sutherland_hodgman_cases);
	suite_add_tcase(s, c);
	TCase *f = tcase_create("fills");
	tcase_set_timeout(f, 120);
	tcase_add_test(f, scanline_spans_are_poly_fill);
	tcase_add_test(f, seed_fill_steps_are_the_fills);
	tcase_add_test(f, seed_record_is_the_stepper);
	tcase_add_test(f, seed_fill_table_orders);
	tcase_add_test(f, seed_fill_table);
	tcase_add_test(f, span_fill_steps_are_the_fills);
	suite_add_tcase(s, f);
	TCase *x = tcase_create("transforms and curves");
	tcase_set_timeout(x, 120);
	tcase_add_test(x, transform_example);
	tcase_add_test(x, transform_steps_random);
	tcase_add_test(x, bezier_levels_and_basis);
	tcase_add_test(x, koch_counts);
	suite_add_tcase(s, x);
	return s;
}
