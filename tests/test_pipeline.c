/*
 * The rasterizer (raster.h) by hand, on small grids, and the pipeline's
 * clipping.  The fragments are GL's (origin lower-left, y up); a grid is
 * printed top row first, as a screen shows it.  The pixels of points,
 * lines and filled primitives on random cases are compared with Mesa's in
 * tests/test_gloracle.c; this suite works the rules' cases by hand, ties
 * included, and the features Mesa is not asked about (stipples, wide and
 * antialiased lines, polygon modes).
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/imm.h"
#include "cglab/pipeline.h"
#include "cglab/raster.h"
#include "testutil.h"

enum { W = 48, H = 40 };

/* A sink that records fragments in a GL-frame grid: colour, real colour, count. */
typedef struct {
	uint32_t color[H][W];
	double rgb[H][W][3];
	unsigned coverage[H][W];
	int hits[H][W];
} Grid;

static void grid_emit(void *ctx, int x, int y, const double rgb[3], unsigned coverage)
{
	Grid *g = ctx;
	g->color[y][x] = raster_color(rgb);
	memcpy(g->rgb[y][x], rgb, sizeof g->rgb[y][x]);
	g->coverage[y][x] = coverage;
	g->hits[y][x]++;
}

static RasterSink grid_sink(Grid *g)
{
	memset(g, 0, sizeof *g);
	return (RasterSink){{0, 0, W, H}, grid_emit, g};
}

/* Rows y1 down to y0 of columns x0..x1 as '#' (lit) and '.', one string, rows split by '|'. */
static void rows_of(const Grid *g, int x0, int x1, int y0, int y1, char *out)
{
	size_t n = 0;
	for (int y = y1; y >= y0; y--) {
		for (int x = x0; x <= x1; x++)
			out[n++] = g->hits[y][x] ? '#' : '.';
		out[n++] = y > y0 ? '|' : '\0';
	}
}

static RasterVertex at(double x, double y, uint32_t c) { return raster_vertex(x, y, c); }

/* The line a-b alone, drawn in color with s on g made fresh (its fragments added to *counter). */
static void fresh_line(const RasterState *s, Grid *g, int64_t *counter, RasterVertex a,
		       RasterVertex b, uint32_t color)
{
	RasterSink k = grid_sink(g);
	raster_line(s, &k, counter, &a, &b, color);
}

/* fresh_line's line a-b in white: rows_of(g, x0, x1, y0, y1) in out, which it returns. */
static const char *line_rows(const RasterState *s, Grid *g, int64_t *counter, RasterVertex a,
			     RasterVertex b, int x0, int x1, int y0, int y1, char *out)
{
	fresh_line(s, g, counter, a, b, 0xffffff);
	rows_of(g, x0, x1, y0, y1, out);
	return out;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * Points: a size-1 point is the fragment (floor x_w, floor y_w); a size s
 * point is every fragment whose centre lies in the s x s square centred on
 * (floor x_w + 1/2, floor y_w + 1/2) for odd s, on (floor(x_w + 1/2),
 * floor(y_w + 1/2)) for even s.
 */
START_TEST(points_floor_and_squares)
{
	RasterState s;
	raster_defaults(&s);
	Grid g;
	RasterSink k = grid_sink(&g);
	RasterVertex p = at(2.0, 3.99, 0xff00ff);
	raster_point(&s, &k, &p);
	ck_assert_int_eq(g.hits[3][2], 1);
	static const double where[][2] = {{20.3, 20.7}, {20.5, 20.5}, {19.99, 21.01}};
	for (size_t w = 0; w < sizeof where / sizeof where[0]; w++)
		for (int size = 1; size <= 16; size++) {
			s.point_size = size;
			k = grid_sink(&g);
			p = at(where[w][0], where[w][1], 0xff00ff);
			raster_point(&s, &k, &p);
			double cx = size % 2 ? floor(p.x) + 0.5 : floor(p.x + 0.5);
			double cy = size % 2 ? floor(p.y) + 0.5 : floor(p.y + 0.5);
			for (int y = 0; y < H; y++)
				for (int x = 0; x < W; x++) {
					bool in = fabs(x + 0.5 - cx) < size / 2.0 && fabs(y + 0.5 - cy) < size / 2.0;
					ck_assert_msg(g.hits[y][x] == in, "size %d at (%g, %g): fragment (%d, %d)", size,
					              p.x, p.y, x, y);
				}
		}
}
END_TEST

/*
 * A triangle with centres on all three edges, (0.5, 0.5), (6.5, 0.5),
 * (0.5, 6.5): the bottom and the left edge are in, the hypotenuse x + y = 7
 * out -- the grid Mesa draws for it.
 */
START_TEST(triangle_edges_left_and_bottom_in)
{
	RasterState s;
	raster_defaults(&s);
	Grid g;
	RasterSink k = grid_sink(&g);
	RasterVertex t[3] = {at(0.5, 0.5, 0), at(6.5, 0.5, 0), at(0.5, 6.5, 0)};
	raster_triangle(&s, &k, t, 0xffffff);
	char rows[128];
	rows_of(&g, 0, 7, 0, 7, rows);
	ck_assert_str_eq(rows, "........|........|#.......|##......|###.....|####....|#####...|######..");
	/* Clockwise, the same fragments. */
	RasterVertex r[3] = {t[0], t[2], t[1]};
	k = grid_sink(&g);
	raster_triangle(&s, &k, r, 0xffffff);
	char again[128];
	rows_of(&g, 0, 7, 0, 7, again);
	ck_assert_str_eq(again, rows);
}
END_TEST

/* Triangles sharing edges through centres light each fragment of their union once. */
START_TEST(shared_edges_light_once)
{
	RasterState s;
	raster_defaults(&s);
	Grid g;
	RasterSink k = grid_sink(&g);
	/* A fan round (20.5, 20.5) with spokes through centres, and a square split on its diagonal. */
	RasterVertex c = at(20.5, 20.5, 0);
	static const double ring[8][2] = {{30.5, 20.5}, {30.5, 30.5}, {20.5, 30.5}, {10.5, 30.5},
	                                  {10.5, 20.5}, {10.5, 10.5}, {20.5, 10.5}, {30.5, 10.5}};
	for (int i = 0; i < 8; i++) {
		RasterVertex t[3] = {c, at(ring[i][0], ring[i][1], 0), at(ring[(i + 1) % 8][0], ring[(i + 1) % 8][1], 0)};
		raster_triangle(&s, &k, t, 0xffffff);
	}
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			/* The square [10.5, 30.5)^2 by the left-and-bottom rule: fragments 10..29. */
			bool in = x >= 10 && x < 30 && y >= 10 && y < 30;
			ck_assert_msg(g.hits[y][x] == (in ? 1 : 0), "fragment (%d, %d) lit %d times", x, y,
			              g.hits[y][x]);
		}
}
END_TEST

/*
 * A smooth triangle's fragment carries the exact barycentric combination
 * at its centre: Cramer's rule p = a + s (b - a) + t (c - a), here in
 * long double, against the rasterizer's edge functions.
 */
START_TEST(smooth_triangle_is_barycentric)
{
	static const double tri[][3][2] = {
		{{2.3, 1.1}, {37.9, 9.4}, {11.2, 34.7}},
		{{40.6, 3.3}, {5.1, 20.8}, {30.4, 38.2}},
		{{0, 0}, {47.5, 39.5}, {0.25, 39.75}},
	};
	static const uint32_t col[3] = {0xff1020, 0x30ff40, 0x5060ff};
	RasterState s;
	raster_defaults(&s);
	s.shade = RASTER_SMOOTH;
	for (size_t i = 0; i < sizeof tri / sizeof tri[0]; i++) {
		RasterVertex t[3];
		for (int j = 0; j < 3; j++)
			t[j] = at(tri[i][j][0], tri[i][j][1], col[j]);
		Grid g;
		RasterSink k = grid_sink(&g);
		raster_triangle(&s, &k, t, 0);
		long double bx = t[1].x - t[0].x, by = t[1].y - t[0].y, cx = t[2].x - t[0].x,
		            cy = t[2].y - t[0].y, D = bx * cy - by * cx;
		long lit = 0;
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++) {
				long double px = x + 0.5L - t[0].x, py = y + 0.5L - t[0].y;
				long double u = (px * cy - py * cx) / D, v = (bx * py - by * px) / D;
				bool inside = u > 0 && v > 0 && u + v < 1;
				if (!inside) {
					ck_assert_msg(!g.hits[y][x] || fabsl(u * v * (1 - u - v)) < 1e-9,
					              "triangle %zu: (%d, %d) lit outside", i, x, y);
					continue;
				}
				lit++;
				ck_assert_msg(g.hits[y][x] == 1, "triangle %zu: (%d, %d) not lit", i, x, y);
				for (int c = 0; c < 3; c++) {
					long double want = (1 - u - v) * t[0].rgb[c] + u * t[1].rgb[c] + v * t[2].rgb[c];
					ck_assert_msg(fabsl(g.rgb[y][x][c] - want) < 1e-9, "triangle %zu (%d, %d): %g, want %Lg",
					              i, x, y, g.rgb[y][x][c], want);
				}
			}
		ck_assert_int_gt(lit, 100);
	}
}
END_TEST

/*
 * Lines between centres, by the diamond-exit rule: half-open (the end's
 * fragment is not drawn), and where the line passes midway between two
 * centres (x = 1, 3, 5, 7 here), the spec's perturbation -(e, e^2) takes
 * the upper fragment of a rising x-major line, whichever way it is drawn.
 */
START_TEST(line_diamond_exit)
{
	RasterState s;
	raster_defaults(&s);
	Grid g;
	int64_t counter = 0;
	RasterVertex a = at(0.5, 0.5, 0), b = at(8.5, 4.5, 0);
	char rows[128];
	ck_assert_str_eq(line_rows(&s, &g, &counter, a, b, 0, 8, 0, 4, rows),
			 ".......#.|.....##..|...##....|.##......|#........");
	ck_assert_int_eq(counter, 8);
	ck_assert_str_eq(line_rows(&s, &g, &counter, b, a, 0, 8, 0, 4, rows),
			 ".......##|.....##..|...##....|.##......|.........");
	/* A horizontal line along a row boundary takes the row below (slope 0); y-major ties go left. */
	ck_assert_str_eq(line_rows(&s, &g, &counter, at(1, 2, 0), at(9, 2, 0), 0, 9, 1, 2, rows),
			 "..........|.########.");
	ck_assert_str_eq(line_rows(&s, &g, &counter, at(3, 0.5, 0), at(3, 4.5, 0), 2, 3, 0, 4, rows),
			 "..|#.|#.|#.|#.");
	/* The end exactly on a diamond's boundary: perturbed into it, so that fragment is not drawn. */
	RasterVertex h0 = at(0, 3.5, 0), h1 = at(4, 3.5, 0);
	ck_assert_str_eq(line_rows(&s, &g, &counter, h0, h1, 0, 4, 3, 3, rows), "###..");
	ck_assert_str_eq(line_rows(&s, &g, &counter, h1, h0, 0, 4, 3, 3, rows), "####.");
	/* Off-centre: each column's fragment is the row the line crosses at the column's centre. */
	line_rows(&s, &g, &counter, at(0.2, 0.9, 0), at(7.9, 3.3, 0), 0, 7, 0, 3, rows);
	for (int x = 0; x < 8; x++) {
		double yc = 0.9 + (x + 0.5 - 0.2) * (3.3 - 0.9) / (7.9 - 0.2);
		ck_assert_msg(g.hits[(int)floor(yc)][x] == 1, "column %d", x);
	}
}
END_TEST

/* A strip lights each shared vertex once and its last vertex not at all. */
START_TEST(strip_is_half_open)
{
	RasterState s;
	raster_defaults(&s);
	Grid g;
	RasterSink k = grid_sink(&g);
	int64_t counter = 0;
	RasterVertex v[3] = {at(0.5, 0.5, 0), at(5.5, 0.5, 0), at(5.5, 5.5, 0)};
	raster_line(&s, &k, &counter, &v[0], &v[1], 0xffffff);
	raster_line(&s, &k, &counter, &v[1], &v[2], 0xffffff);
	char rows[128];
	rows_of(&g, 0, 6, 0, 5, rows);
	ck_assert_str_eq(rows, ".......|.....#.|.....#.|.....#.|.....#.|######.");
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			ck_assert_int_le(g.hits[y][x], 1);
	ck_assert_int_eq(counter, 10);
}
END_TEST

/* The default state with glLineStipple(factor, pattern) on. */
static void stipple_state(RasterState *s, int factor, uint16_t pattern)
{
	raster_defaults(s);
	s->line_stipple = true;
	s->stipple_pattern = pattern;
	s->stipple_factor = factor;
}

/* glLineStipple(2, 0x00FF): fragment s is drawn iff bit (s / 2) mod 16 is set. */
START_TEST(stipple_00ff_factor_2)
{
	RasterState s;
	stipple_state(&s, 2, 0x00ff);
	Grid g;
	int64_t counter = 0;
	/* s = 0..15 lit, 16..31 dark, 32..39 lit; the end (40) is not drawn. */
	char row[W + 1];
	ck_assert_str_eq(line_rows(&s, &g, &counter, at(0.5, 0.5, 0), at(40.5, 0.5, 0), 0, W - 1, 0, 0, row),
	                 "################................########........");
	ck_assert_int_eq(counter, 40);
}
END_TEST

/* The counter runs on along a strip. */
START_TEST(stipple_continues_along_strip)
{
	RasterState s;
	stipple_state(&s, 1, 0x0f0f);
	Grid g;
	RasterSink k = grid_sink(&g);
	int64_t counter = 0;
	RasterVertex a = at(0.5, 0.5, 0), b = at(9.5, 0.5, 0), d = at(9.5, 9.5, 0);
	raster_line(&s, &k, &counter, &a, &b, 0xffffff);
	raster_line(&s, &k, &counter, &b, &d, 0xffffff);
	/* Row 0: counters 0..8 (bits 0-3 and 8-11 of 0x0F0F set), then (9, 0) is 9: lit. */
	char row[W + 1];
	rows_of(&g, 0, 11, 0, 0, row);
	ck_assert_str_eq(row, "####....##..");
	/* Column 9, rows 1..8: counters 10..17: 10, 11 lit, 12..15 dark, 16, 17 lit. */
	static const char col[] = "##....##";
	for (int y = 1; y <= 8; y++)
		ck_assert_msg(g.hits[y][9] == (col[y - 1] == '#'), "row %d", y);
	ck_assert_int_eq(g.hits[9][9], 0);
	ck_assert_int_eq(counter, 18);
}
END_TEST

/*
 * glLineWidth(w): the segment moved down (left) by (w - 1)/2 is drawn, each
 * fragment a column (row) of w from it up (right).  A horizontal line at
 * centre row 20 is thus rows 20 - floor(w/2) .. that + w - 1 (for even w
 * the moved line runs along a row boundary, and the row below it is taken).
 */
START_TEST(wide_lines)
{
	for (int w = 1; w <= 16; w++) {
		RasterState s;
		raster_defaults(&s);
		s.line_width = w;
		Grid g;
		int64_t counter = 0;
		fresh_line(&s, &g, &counter, at(4.5, 20.5, 0), at(30.5, 20.5, 0), 0xffffff);
		int lo = 20 - w / 2;
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++) {
				bool want = x >= 4 && x < 30 && y >= lo && y < lo + w;
				ck_assert_msg(g.hits[y][x] == want, "width %d (%d,%d)", w, x, y);
			}
		/* y-major: each fragment of the thin line moved left becomes a row of w. */
		Grid thin;
		RasterState one;
		raster_defaults(&one);
		fresh_line(&one, &thin, &counter, at(20.5 - (w - 1) / 2.0, 2.5, 0),
			   at(25.5 - (w - 1) / 2.0, 35.5, 0), 0xffffff);
		fresh_line(&s, &g, &counter, at(20.5, 2.5, 0), at(25.5, 35.5, 0), 0xffffff);
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++) {
				bool want = false;
				for (int dx = 0; dx < w; dx++)
					want = want || (x - dx >= 0 && thin.hits[y][x - dx]);
				ck_assert_msg(g.hits[y][x] == want, "y-major width %d (%d,%d)", w, x, y);
			}
	}
}
END_TEST

/*
 * GL_LINE_SMOOTH: in each column of the line, the two fragments about the
 * line's y at the column centre get coverages 1 - d and d (d the distance
 * from the lower centre), in 255ths, summing to 255.
 */
START_TEST(wu_coverage)
{
	static const double lines[][4] = {{0.5, 0.5, 40.5, 13.5}, {3.2, 30.7, 45.1, 2.6}, {10.5, 1.5, 17.5, 38.5}};
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
		const double *L = lines[i];
		RasterState s;
		raster_defaults(&s);
		s.line_smooth = true;
		Grid g;
		int64_t counter = 0;
		fresh_line(&s, &g, &counter, at(L[0], L[1], 0xffffff), at(L[2], L[3], 0xffffff), 0xffffff);
		bool xmajor = fabs(L[2] - L[0]) >= fabs(L[3] - L[1]);
		int columns = 0;
		for (int u = 0; u < (xmajor ? W : H); u++) {
			double uc = u + 0.5, ua = xmajor ? L[0] : L[1], ub = xmajor ? L[2] : L[3];
			double va = xmajor ? L[1] : L[0], vb = xmajor ? L[3] : L[2];
			if (uc <= fmin(ua, ub) + 0.5 || uc >= fmax(ua, ub) - 0.5)
				continue; /* the ends: decided by the diamonds */
			columns++;
			double v = va + (uc - ua) * (vb - va) / (ub - ua);
			int sum = 0;
			for (int m = 0; m < (xmajor ? H : W); m++) {
				unsigned cov = xmajor ? g.coverage[m][u] : g.coverage[u][m];
				double near = 1 - fabs(m + 0.5 - v), want = near > 0 ? near * 255 : 0;
				ck_assert_msg(fabs(cov - want) <= 0.5 + 1e-9, "line %zu column %d fragment %d: %u, want %.2f",
				              i, u, m, cov, want);
				sum += (int)cov;
			}
			ck_assert_int_eq(sum, 255);
		}
		ck_assert_int_gt(columns, 5);
	}
}
END_TEST

/* glPolygonStipple: fragment (x, y) kept iff bit 31 - x mod 32 of row y mod 32 (row 0 the lowest). */
START_TEST(polygon_stipple_by_window_row)
{
	RasterState s;
	raster_defaults(&s);
	s.polygon_stipple = true;
	for (int i = 0; i < 32; i++)
		s.polygon_pattern[i] = i == 0 ? 0x80000001u : i % 2 ? 0x55555555u : 0xaaaaaaaau;
	Grid g;
	RasterSink k = grid_sink(&g);
	RasterVertex v[4] = {at(0, 0, 0), at(W, 0, 0), at(W, H, 0), at(0, H, 0)};
	raster_polygon(&s, &k, v, 4, 0xffffff);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			uint32_t row = s.polygon_pattern[y % 32];
			ck_assert_msg(g.hits[y][x] == (int)((row >> (31 - x % 32)) & 1), "(%d, %d)", x, y);
		}
	ck_assert_int_eq(g.hits[0][0], 1);
	ck_assert_int_eq(g.hits[0][31], 1);
	ck_assert_int_eq(g.hits[0][1], 0);
}
END_TEST

/* glPolygonMode LINE is the closed outline's lines; POINT the vertices' points. */
START_TEST(polygon_modes_line_and_point)
{
	RasterVertex v[3] = {at(3.5, 2.5, 0xff0000), at(40.5, 12.5, 0x00ff00), at(9.5, 37.5, 0x0000ff)};
	RasterState s;
	raster_defaults(&s);
	s.polygon_mode = RASTER_LINE;
	Grid got, want;
	RasterSink k = grid_sink(&got), w = grid_sink(&want);
	raster_polygon(&s, &k, v, 3, 0x00ffff);
	RasterState plain;
	raster_defaults(&plain);
	int64_t counter = 0;
	for (int i = 0; i < 3; i++)
		raster_line(&plain, &w, &counter, &v[i], &v[(i + 1) % 3], 0x00ffff);
	ck_assert(memcmp(got.hits, want.hits, sizeof got.hits) == 0);
	ck_assert(memcmp(got.color, want.color, sizeof got.color) == 0);
	s.polygon_mode = RASTER_POINT;
	s.point_size = 3;
	k = grid_sink(&got);
	raster_polygon(&s, &k, v, 3, 0x00ffff);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			bool in = false;
			for (int i = 0; i < 3; i++)
				in = in || (abs(x - (int)v[i].x) <= 1 && abs(y - (int)v[i].y) <= 1);
			ck_assert_msg(got.hits[y][x] == in && (!in || got.color[y][x] == 0x00ffff), "(%d, %d)", x, y);
		}
}
END_TEST

/* A smooth line's colour at each fragment centre: on this line t = x / 8 exactly (3.4.1). */
START_TEST(smooth_line_colours)
{
	RasterState s;
	raster_defaults(&s);
	s.shade = RASTER_SMOOTH;
	Grid g;
	int64_t counter = 0;
	RasterVertex a = at(0.5, 5.5, 0x000000), b = at(8.5, 5.5, 0xff0010);
	fresh_line(&s, &g, &counter, a, b, 0);
	/* 255 x / 8 and 16 x / 8, rounded halves up; the end x = 8 is the next segment's. */
	static const uint32_t want[8] = {0x000000, 0x200002, 0x400004, 0x600006,
	                                 0x800008, 0x9f000a, 0xbf000c, 0xdf000e};
	for (int x = 0; x < 8; x++)
		ck_assert_msg(g.color[5][x] == want[x], "x %d: %06x", x, g.color[5][x]);
	ck_assert_int_eq(g.hits[5][8], 0);
	/* With w: the perspective-correct mix ((1 - t) c_a / w_a + t c_b / w_b) / ((1 - t) / w_a + t / w_b). */
	a.w = 1;
	b.w = 3;
	fresh_line(&s, &g, &counter, a, b, 0);
	double t = 4 / 8.0, red = (t * 255 / 3) / ((1 - t) / 1 + t / 3);
	ck_assert(fabs(g.rgb[5][4][0] - red) < 1e-9);
}
END_TEST

/* The canvas sink: fragment (x, y) is canvas pixel (x, h - 1 - y), the window rows counted up. */
START_TEST(canvas_map)
{
	Canvas c;
	ck_assert(canvas_new(&c, 10, 8));
	canvas_clear(&c, 0);
	RasterSink k = raster_canvas_sink(&c);
	ck_assert(k.bounds.x0 == 0 && k.bounds.y0 == 0 && k.bounds.x1 == 10 && k.bounds.y1 == 8);
	RasterState s;
	raster_defaults(&s);
	RasterVertex p = at(2.5, 1.5, 0xabcdef);
	raster_point(&s, &k, &p);
	ck_assert_uint_eq(c.pixels[6 * c.stride + 2], 0xabcdef);
	PointF q = raster_canvas_point(8, 2.5, 1.5), w = raster_window_point(8, q.x, q.y);
	ck_assert(q.x == 2 && q.y == 6 && w.x == 2.5 && w.y == 1.5);
	Rect r = raster_window_rect(8, (Rect){1, 2, 4, 7});
	ck_assert(r.x0 == 1 && r.y0 == 1 && r.x1 == 4 && r.y1 == 6);
	canvas_set_clip(&c, (Rect){0, 0, 10, 3}); /* the top three rows: window rows 5..7 */
	k = raster_canvas_sink(&c);
	ck_assert(k.bounds.y0 == 5 && k.bounds.y1 == 8);
	canvas_free(&c);
}
END_TEST

static bool near(double a, double b) { return fabs(a - b) <= 1e-9; }

/*
 * The triangle A(-0.5,-0.5) B(0.5,-0.5) C(0,0.5), colours 200 red, green,
 * blue, clipped by x >= -0.25 and then x <= 0.25, worked by hand: plane 1
 * cuts C->A at t = 1/2, (-0.25, 0), colour (100,0,100), and A->B at
 * t = 1/4, (-0.25,-0.5), (150,50,0); plane 2 cuts that -> B at t = 2/3,
 * (0.25,-0.5), (50,150,0), and B->C at t = 1/2, (0.25, 0), (0,100,100).
 */
START_TEST(triangle_by_two_planes_is_a_pentagon)
{
	PipeState s;
	pipe_state_init(&s, 100, 100);
	s.nplanes = 2;
	double p0[4] = {1, 0, 0, 0.25}, p1[4] = {-1, 0, 0, 0.25};
	memcpy(s.plane[0], p0, sizeof p0);
	memcpy(s.plane[1], p1, sizeof p1);
	PipeVertex in[3] = {pipe_vertex(&s, -0.5, -0.5, rgb(200, 0, 0)),
	                    pipe_vertex(&s, 0.5, -0.5, rgb(0, 200, 0)),
	                    pipe_vertex(&s, 0, 0.5, rgb(0, 0, 200))};
	PipeVertex *out;
	size_t n = pipe_clip_polygon(&s, in, 3, &out);
	static const double want[5][5] = {
		{-0.25, 0, 100, 0, 100}, {-0.25, -0.5, 150, 50, 0}, {0.25, -0.5, 50, 150, 0},
		{0.25, 0, 0, 100, 100},  {0, 0.5, 0, 0, 200},
	};
	static const int plane[5] = {6, 6, 7, 7, PIPE_ORIGINAL};
	ck_assert_uint_eq(n, 5);
	for (size_t i = 0; i < 5; i++) {
		const PipeVertex *v = &out[i];
		ck_assert_msg(near(v->clip[0], want[i][0]) && near(v->clip[1], want[i][1]) &&
		                  near(v->color[0], want[i][2]) && near(v->color[1], want[i][3]) &&
		                  near(v->color[2], want[i][4]),
		              "vertex %zu: (%g, %g) colour (%g, %g, %g)", i, v->clip[0], v->clip[1],
		              v->color[0], v->color[1], v->color[2]);
		ck_assert_int_eq(v->plane, plane[i]);
	}
	free(out);
}
END_TEST

/* s as pipe_state_init makes it for a w x h canvas, its box [left, right] x [bottom, top]. */
static void box_state(PipeState *s, int w, int h, double left, double right, double bottom,
                      double top)
{
	pipe_state_init(s, w, h);
	s->left = left;
	s->right = right;
	s->bottom = bottom;
	s->top = top;
}

/*
 * glFrustum(l, r, b, t, n, f) with the plane at eye z = -d: clip = P eye
 * for pipe_projection's P, w_c = d, and NDC x = (2n x_e / d + (r + l)(-1)) / (r - l)
 * -- the perspective division scales by n / d (for l = -r: x_n = n x_e / (r d)).
 */
START_TEST(frustum_is_perspective)
{
	PipeState s;
	box_state(&s, 100, 100, -2, 2, -1, 1);
	s.frustum = true;
	s.znear = 1;
	s.zfar = 10;
	s.eye_z = -4;
	s.modelview = xf_translate(0.5, 0);
	for (int pass = 0; pass < 2; pass++) {
		PipeVertex v = pipe_vertex(&s, 1.5, 0.5, 0);
		double P[4][4];
		pipe_projection(&s, P);
		for (int i = 0; i < 4; i++) {
			double want = 0;
			for (int j = 0; j < 4; j++)
				want += P[i][j] * v.eye[j];
			ck_assert_msg(near(v.clip[i], want), "clip[%d] %g, P eye %g", i, v.clip[i], want);
		}
		double ndc[3], win[2];
		pipe_window(&s, &v, ndc, win);
		if (pass == 0) {
			ck_assert(near(v.eye[2], -4) && near(v.clip[3], 4));
			ck_assert(near(ndc[0], 1.0 * 2 / (2 * 4)) && near(ndc[1], 1.0 * 0.5 / (1 * 4)));
			/* z_c / w_c = ((f + n) d - 2 f n) / ((f - n) d) = (44 - 20) / 36. */
			ck_assert(near(ndc[2], 24.0 / 36));
		}
		s.frustum = false; /* and the same identity for glOrtho */
	}
	/* The plane at the eye (z_e = 0): w_c = 0, outside the near plane, clipped away. */
	s.frustum = true;
	s.eye_z = 0;
	PipeVertex e = pipe_vertex(&s, 0, 0, 0);
	ck_assert(!pipe_clip_point(&s, &e));
}
END_TEST

/* Every primitive type, half outside the view volume. */
START_TEST(view_volume_for_every_type)
{
	static const double xy[8][2] = {{-1.5, 0.2}, {0.5, 0.5},  {0.3, -1.7}, {-0.2, -0.4},
	                                {1.8, 1.1},  {0.1, 0.9},  {-0.9, 2.5}, {0.6, -0.6}};
	uint32_t colors[8];
	for (int i = 0; i < 8; i++)
		colors[i] = rgb(30 * i, 255 - 30 * i, 100);
	PipeState s;
	pipe_state_init(&s, 40, 40);
	for (int p = 0; p < IMM_PRIM_COUNT; p++) {
		PipeRun run;
		ck_assert(pipe_run(&s, (ImmPrim)p, xy, colors, 8, &run));
		size_t made = 0;
		for (size_t i = 0; i < run.nout; i++) {
			const PipeVertex *v = &run.out[i].v;
			for (int k = 0; k < 2; k++)
				ck_assert_msg(fabs(v->clip[k]) <= v->clip[3] + 1e-12, "%s vertex %zu outside",
				              imm_prim_name((ImmPrim)p), i);
			if (v->plane == PIPE_ORIGINAL) {
				/* kept as it was */
				const PipeVertex *o = &run.in[v->source];
				ck_assert(memcmp(o->clip, v->clip, sizeof o->clip) == 0);
			} else {
				/* on the boundary of the plane that made it */
				made++;
				ck_assert(near(pipe_plane_distance(&s, v->plane, v), 0));
			}
			ck_assert(run.out[i].px >= 0 && run.out[i].px <= 40);
		}
		if (p == IMM_POINTS) {
			ck_assert_uint_eq(run.nout, 4); /* (-1.5, 0.2), (0.3, -1.7), (1.8, 1.1), (-0.9, 2.5) are outside */
			ck_assert_uint_eq(made, 0);
		} else {
			ck_assert_uint_gt(made, 0);
		}
		for (size_t i = 0; i < run.nfrag; i++)
			ck_assert(run.frags[i].x >= 0 && run.frags[i].x < 40 && run.frags[i].y >= 0 &&
			          run.frags[i].y < 40);
		ck_assert_uint_gt(run.nfrag, 0);
		pipe_run_free(&run);
	}
}
END_TEST

/* A parametric line clip, by hand: (-2, 0) -> (2, 1) leaves x = -1 at t = 1/4, x = 1 at 3/4. */
START_TEST(line_clip_parametric)
{
	PipeState s;
	pipe_state_init(&s, 10, 10);
	PipeVertex a = pipe_vertex(&s, -2, 0, rgb(0, 0, 0)), b = pipe_vertex(&s, 2, 1, rgb(200, 0, 40));
	ck_assert(pipe_clip_line(&s, &a, &b));
	ck_assert(near(a.clip[0], -1) && near(a.clip[1], 0.25) && near(a.color[0], 50) &&
	          near(a.color[2], 10));
	ck_assert(near(b.clip[0], 1) && near(b.clip[1], 0.75) && near(b.color[0], 150) &&
	          near(b.color[2], 30));
	ck_assert_int_eq(a.plane, 0);
	ck_assert_int_eq(b.plane, 1);
	PipeVertex c = pipe_vertex(&s, -2, 0, 0), d = pipe_vertex(&s, -1.5, 0.5, 0);
	ck_assert(!pipe_clip_line(&s, &c, &d));
}
END_TEST

/* The stages, by hand: ortho [0,10]x[0,10], translate (1, 2), viewport (5, 5, 20, 40). */
START_TEST(stages_by_hand)
{
	PipeState s;
	box_state(&s, 100, 100, 0, 10, 0, 10);
	s.modelview = xf_translate(1, 2);
	s.vx = 5;
	s.vy = 5;
	s.vw = 20;
	s.vh = 40;
	const double xy[1][2] = {{4, 3}};
	const uint32_t col[1] = {0xabcdef};
	PipeRun run;
	ck_assert(pipe_run(&s, IMM_POINTS, xy, col, 1, &run));
	/* eye (5, 5); clip (0, 0); window (5 + 10, 5 + 20). */
	ck_assert(near(run.in[0].eye[0], 5) && near(run.in[0].eye[1], 5));
	ck_assert(near(run.in[0].clip[0], 0) && near(run.in[0].clip[1], 0));
	ck_assert_uint_eq(run.nout, 1);
	ck_assert(near(run.out[0].win[0], 15) && near(run.out[0].win[1], 25));
	ck_assert_uint_eq(run.nfrag, 1);
	ck_assert(run.frags[0].x == 15 && run.frags[0].y == 25 && run.frags[0].color == 0xabcdef);
	pipe_run_free(&run);
}
END_TEST

/* GL_LINES resets the stipple counter for each segment; a strip carries it on. */
START_TEST(stipple_reset_per_segment)
{
	PipeState s;
	box_state(&s, 21, 21, 0, 21, 0, 21);
	s.raster.line_stipple = true;
	s.raster.stipple_pattern = 0x0003; /* steps 0, 1 of every 16 */
	/* ortho [0,21]^2 on a 21 x 21 viewport: window = object, vertices at centres of row 10 */
	const double xy[4][2] = {{0.5, 10.5}, {4.5, 10.5}, {4.5, 10.5}, {8.5, 10.5}};
	const uint32_t col[4] = {0xffffff, 0xffffff, 0xffffff, 0xffffff};
	PipeRun run;
	ck_assert(pipe_run(&s, IMM_LINES, xy, col, 4, &run));
	/* two segments, each restarting: pixels 0, 1 and 4, 5 */
	ck_assert_uint_eq(run.nfrag, 4);
	ck_assert(run.frags[0].x == 0 && run.frags[1].x == 1 && run.frags[2].x == 4 &&
	          run.frags[3].x == 5);
	pipe_run_free(&run);
	const double strip[3][2] = {{0.5, 10.5}, {4.5, 10.5}, {8.5, 10.5}};
	ck_assert(pipe_run(&s, IMM_LINE_STRIP, strip, col, 3, &run));
	ck_assert_uint_eq(run.nfrag, 2); /* counter 0..7 along the strip: only 0 and 1 */
	pipe_run_free(&run);
}
END_TEST

/* The immediate-mode layer hands smooth and stippled primitives to the rasterizer, each vertex its pixel's centre. */
START_TEST(imm_uses_the_raster_state)
{
	Canvas got, want;
	ck_assert(canvas_new(&got, W, H));
	ck_assert(canvas_new(&want, W, H));
	canvas_clear(&got, 0);
	canvas_clear(&want, 0);
	Imm g;
	imm_init(&g, &got);
	RasterState s;
	raster_defaults(&s);
	s.shade = RASTER_SMOOTH;
	imm_raster(&g, &s);
	imm_begin(&g, IMM_TRIANGLES);
	static const int xy[3][2] = {{2, 1}, {37, 9}, {11, 34}};
	static const uint32_t col[3] = {0xff0000, 0x00ff00, 0x0000ff};
	RasterVertex t[3];
	for (int i = 0; i < 3; i++) {
		imm_color(&g, col[i]);
		imm_vertex(&g, xy[i][0], xy[i][1]);
		PointF w = raster_window_point(H, xy[i][0], xy[i][1]);
		t[i] = at(w.x, w.y, col[i]);
	}
	imm_end(&g);
	RasterSink k = raster_canvas_sink(&want);
	raster_triangle(&s, &k, t, 0);
	ck_assert(memcmp(got.pixels, want.pixels, sizeof got.pixels[0] * W * H) == 0);
	/* A stippled strip: the counter runs on from one segment into the next. */
	canvas_clear(&got, 0);
	raster_defaults(&s);
	s.line_stipple = true;
	s.stipple_pattern = 0x0f0f;
	imm_raster(&g, &s);
	imm_color(&g, 0xffffff);
	imm_begin(&g, IMM_LINE_STRIP);
	imm_vertex(&g, 0, 0);
	imm_vertex(&g, 9, 0);
	imm_vertex(&g, 9, 9);
	imm_end(&g);
	ck_assert_int_eq(imm_error(&g), IMM_OK);
	/* Canvas row 0: counters 0..8 and (9, 0) 9; column 9 down: 10..17; (9, 9) the strip's end. */
	static const char row[] = "####....##..";
	for (int x = 0; x < 12; x++)
		ck_assert_msg((got.pixels[x] != 0) == (row[x] == '#'), "x %d", x);
	static const char column[] = "##....##.";
	for (int y = 1; y <= 9; y++)
		ck_assert_msg((got.pixels[y * got.stride + 9] != 0) == (column[y - 1] == '#'), "row %d", y);
	imm_free(&g);
	canvas_free(&got);
	canvas_free(&want);
}
END_TEST

/* Far coordinates: a Wu line across the whole int range visits only the window's columns. */
START_TEST(far_coordinates)
{
	RasterState s;
	raster_defaults(&s);
	s.line_smooth = true;
	Grid g;
	RasterSink k = grid_sink(&g);
	int64_t counter = 0;
	RasterVertex a = at(-2100000000.5, -2000000000.5, 0xffffff), b = at(2100000000.5, 2000000000.5, 0xffffff);
	raster_line(&s, &k, &counter, &a, &b, 0xffffff);
	/* y = 20 x / 21 near the origin: in columns 1..40 both fragments are in the window. */
	for (int x = 1; x <= 40; x++) {
		int sum = 0;
		for (int y = 0; y < H; y++)
			sum += (int)g.coverage[y][x];
		ck_assert_msg(sum == 255, "column %d holds %d", x, sum);
	}
	ck_assert_int_eq(counter, 4200000001LL); /* centre to centre: the end's column is the next one's */
	/* A smooth triangle with a far vertex: every fragment of the window's part, exact colours. */
	s.line_smooth = false;
	s.shade = RASTER_SMOOTH;
	k = grid_sink(&g);
	RasterVertex t[3] = {at(-100000000, 20, 0xff0000), at(40, 2, 0x00ff00), at(40, 38, 0x0000ff)};
	raster_triangle(&s, &k, t, 0);
	long lit = 0;
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			lit += g.hits[y][x];
	ck_assert_int_gt(lit, 500);
	ck_assert(g.hits[20][39] && g.rgb[20][39][2] > 0 && g.rgb[20][39][0] > 0);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("pipeline");
	TCase *r = tcase_create("raster");
	tcase_add_test(r, points_floor_and_squares);
	tcase_add_test(r, triangle_edges_left_and_bottom_in);
	tcase_add_test(r, shared_edges_light_once);
	tcase_add_test(r, smooth_triangle_is_barycentric);
	tcase_add_test(r, line_diamond_exit);
	tcase_add_test(r, strip_is_half_open);
	tcase_add_test(r, stipple_00ff_factor_2);
	tcase_add_test(r, stipple_continues_along_strip);
	tcase_add_test(r, wide_lines);
	tcase_add_test(r, wu_coverage);
	tcase_add_test(r, polygon_stipple_by_window_row);
	tcase_add_test(r, polygon_modes_line_and_point);
	tcase_add_test(r, smooth_line_colours);
	tcase_add_test(r, canvas_map);
	tcase_add_test(r, imm_uses_the_raster_state);
	tcase_add_test(r, far_coordinates);
	suite_add_tcase(s, r);
	TCase *c = tcase_create("clip");
	tcase_add_test(c, triangle_by_two_planes_is_a_pentagon);
	tcase_add_test(c, frustum_is_perspective);
	tcase_add_test(c, view_volume_for_every_type);
	tcase_add_test(c, line_clip_parametric);
	tcase_add_test(c, stages_by_hand);
	tcase_add_test(c, stipple_reset_per_segment);
	suite_add_tcase(s, c);
	return s;
}
