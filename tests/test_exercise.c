/*
 * Exercises (cglab/exercise.h, cglab/prng.h): the random numbers are
 * SplitMix64's, a seed always gives the same task, every task has 10-20
 * rows and the interesting cases, and a student's rows are marked right,
 * wrong, or right with a tie taken the other way.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/exercise.h"
#include "cglab/fill_order.h"
#include "cglab/prng.h"
#include "cglab/trace_line.h"
#include "testutil.h"

#define REQUIRE(c) \
	do { \
		if (!(c)) \
			ck_abort_msg("%s:%d: failed: %s", __FILE__, __LINE__, #c); \
	} while (0)

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The first outputs from seed 0, as Vigna's reference splitmix64.c prints them. */
START_TEST(prng_is_splitmix64)
{
	Prng g;
	prng_seed(&g, 0);
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0xe220a8397b1dcdaf));
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0x6e789e6aa1b965f4));
	ck_assert_uint_eq(prng_next(&g), UINT64_C(0x06c45d188009454f));
}
END_TEST

/* prng_range stays in [lo, hi] and reaches both ends; prng_below(1) is 0. */
START_TEST(prng_range_bounds)
{
	Prng g;
	prng_seed(&g, 42);
	bool lo = false, hi = false;
	for (int i = 0; i < 1000; i++) {
		int v = prng_range(&g, 10, 20);
		REQUIRE(v >= 10 && v <= 20);
		lo |= v == 10;
		hi |= v == 20;
		REQUIRE(prng_below(&g, 1) == 0);
	}
	ck_assert(lo && hi);
	/* The widest range: no overflow in hi - lo + 1. */
	int v = prng_range(&g, INT32_MIN, INT32_MAX);
	(void)v;
}
END_TEST

/*
 * A fixed table of seed -> task: the same on every machine, so a task
 * given by roll number never changes under a student (a change of the
 * generator shows here first, and must be deliberate).
 */
START_TEST(seed_table)
{
	static const struct {
		ExerciseAlgo algo;
		uint64_t seed;
		const char *args;
	} table[] = {
		{EXERCISE_BRESENHAM, 0, "24 4 13 3"},
		{EXERCISE_BRESENHAM, 1, "14 21 6 2"},
		{EXERCISE_BRESENHAM, 2, "35 11 19 23"},
		{EXERCISE_BRESENHAM, 60, "48 42 29 30"},
		{EXERCISE_BRESENHAM, 2147483647, "7 13 26 17"},
		{EXERCISE_DDA, 0, "11 20 2 8"},
		{EXERCISE_DDA, 1, "33 5 23 0"},
		{EXERCISE_DDA, 2, "23 0 9 6"},
		{EXERCISE_DDA, 60, "8 29 18 47"},
		{EXERCISE_DDA, 2147483647, "22 30 32 25"},
		{EXERCISE_CIRCLE, 0, "14"},
		{EXERCISE_CIRCLE, 1, "14"},
		{EXERCISE_CIRCLE, 2, "24"},
		{EXERCISE_CIRCLE, 60, "21"},
		{EXERCISE_CIRCLE, 2147483647, "15"},
		{EXERCISE_BRESENHAM_CIRCLE, 0, "17"},
		{EXERCISE_BRESENHAM_CIRCLE, 1, "25"},
		{EXERCISE_BRESENHAM_CIRCLE, 2, "18"},
		{EXERCISE_BRESENHAM_CIRCLE, 60, "23"},
		{EXERCISE_BRESENHAM_CIRCLE, 2147483647, "28"},
		{EXERCISE_COHEN_SUTHERLAND, 0, "17 16 46 40 53 53 7 36"},
		{EXERCISE_COHEN_SUTHERLAND, 1, "18 19 47 37 10 40 19 5"},
		{EXERCISE_COHEN_SUTHERLAND, 2, "19 18 44 35 59 11 44 43"},
		{EXERCISE_COHEN_SUTHERLAND, 60, "19 12 40 29 3 18 46 9"},
		{EXERCISE_COHEN_SUTHERLAND, 2147483647, "20 19 48 36 0 32 54 26"},
		{EXERCISE_LIANG_BARSKY, 0, "19 18 45 39 60 3 60 45"},
		{EXERCISE_LIANG_BARSKY, 1, "17 16 47 34 43 32 13 22"},
		{EXERCISE_LIANG_BARSKY, 2, "15 14 41 35 26 17 49 17"},
		{EXERCISE_LIANG_BARSKY, 60, "13 16 37 34 32 35 36 53"},
		{EXERCISE_LIANG_BARSKY, 2147483647, "20 19 48 42 28 16 32 2"},
		{EXERCISE_SUTHERLAND_HODGMAN, 0, "18 15 40 33 35 11 49 4 36 25"},
		{EXERCISE_SUTHERLAND_HODGMAN, 1, "15 15 39 33 41 25 34 17 29 13 49 13"},
		{EXERCISE_SUTHERLAND_HODGMAN, 2, "20 15 47 30 50 41 45 37 41 19 56 29"},
		{EXERCISE_SUTHERLAND_HODGMAN, 60, "16 14 42 33 41 40 36 26 48 45"},
		{EXERCISE_SUTHERLAND_HODGMAN, 2147483647, "17 20 37 37 46 40 27 40 40 25"},
		{EXERCISE_SCANLINE, 0, "26 9 24 21 16 23"},
		{EXERCISE_SCANLINE, 1, "12 35 6 17 15 24 21 27"},
		{EXERCISE_SCANLINE, 2, "23 21 29 16 27 28 24 33"},
		{EXERCISE_SCANLINE, 60, "9 22 24 24 20 32 8 30"},
		{EXERCISE_SCANLINE, 2147483647, "31 24 17 19 18 5 23 14"},
		{EXERCISE_KOCH, 0, "5 486"},
		{EXERCISE_KOCH, 1, "4 162"},
		{EXERCISE_KOCH, 2, "3 27"},
		{EXERCISE_KOCH, 60, "5 243"},
		{EXERCISE_KOCH, 2147483647, "4 81"},
		{EXERCISE_BEZIER, 0, "0.6 27 10 0 13 10 20 9 6 29 27 7 23"},
		{EXERCISE_BEZIER, 1, "0.6 22 5 14 11 3 21 28 3 31 17"},
		{EXERCISE_BEZIER, 2, "0.5 32 4 36 19 27 22 2 29 22 2 5 30"},
		{EXERCISE_BEZIER, 60, "0.75 29 24 32 0 27 3 36 23 12 1"},
		{EXERCISE_BEZIER, 2147483647, "0.5 33 19 24 6 40 30 8 3 26 20"},
		{EXERCISE_TRANSFORM, 0, "scale -1 3 translate -6 0 rotate-cw 270 rotate 90 9 7 9 9 3 9 6 7"},
		{EXERCISE_TRANSFORM, 1, "reflect-origin reflect-diagonal 12 13 3 11 3 8 13 6"},
		{EXERCISE_TRANSFORM, 2, "scale-about 0.5 -1 0 2 scale-about 0.5 3 6 4 rotate 270 reflect-line 11 0 11 1 6 12 4 9 13 6"},
		{EXERCISE_TRANSFORM, 60, "shear-x -1 -2 shear-y 1 1 4 4 13 3 14 10 8 7"},
		{EXERCISE_TRANSFORM, 2147483647, "rotate-cw 270 reflect-diagonal translate 2 7 6 5 10 7 12 11"},
		{EXERCISE_PIPELINE, 0, "GL_TRIANGLES translate 1 4 ortho 0 4 -6 14 viewport 9 3 193 270 -- "
		                       "0 5 FF0000 1 0 00FF00 0 6 0000FF"},
		{EXERCISE_PIPELINE, 1, "GL_LINES translate -3 -2 translate-z -4 frustum -2 2 -5 5 2 6 "
		                       "viewport 33 25 203 254 -- 3 2 FF0000 0 10 00FF00"},
		{EXERCISE_PIPELINE, 2, "GL_LINE_LOOP scale 2 2 ortho -6 4 -1 9 viewport 9 7 163 195 -- "
		                       "0 4 FF0000 0 2 00FF00"},
		{EXERCISE_PIPELINE, 60, "GL_POLYGON rotate 270 ortho -5 3 -6 -2 viewport 4 14 194 332 -- "
		                        "4 1 FF0000 3 2 00FF00 4 2 0000FF"},
		{EXERCISE_PIPELINE, 2147483647, "GL_POINTS rotate 270 translate-z -2 frustum -5 5 -1 1 1 5 "
		                                "viewport 36 14 49 342 -- 1 9 FF0000 1 1 00FF00 0 3 0000FF"},
	};
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
		ExerciseTask t;
		char args[256];
		exercise_generate(table[i].algo, table[i].seed, &t);
		exercise_args(&t, "p.ppm", args, sizeof args);
		ck_assert_msg(!strcmp(args, table[i].args), "%s seed %llu: '%s', expected '%s'",
		              exercise_name(table[i].algo), (unsigned long long)table[i].seed, args,
		              table[i].args);
	}
}
END_TEST

/* A fill task's picture as rows of '.' white, '#' black and 'b' blue, '/' between them. */
static void picture_rows(const ExerciseTask *t, char *buf)
{
	static const char mark[] = {[PIC_BACKGROUND] = '.', [PIC_OUTLINE] = '#', [PIC_ISLAND] = 'b'};
	for (int y = 0; y < EXERCISE_PIC_H; y++) {
		for (int x = 0; x < EXERCISE_PIC_W; x++)
			*buf++ = mark[t->pic[y][x]];
		*buf++ = y + 1 < EXERCISE_PIC_H ? '/' : 0;
	}
}

/* The fills' seed -> task table: the --trace arguments and the picture. */
START_TEST(fill_seed_table)
{
	static const struct {
		ExerciseAlgo algo;
		uint64_t seed;
		const char *args, *picture;
	} table[] = {
		{EXERCISE_FLOOD_FILL, 0, "p.ppm 5 5 4", "........../........../....#####./....#...#./....#...#./....#...#./....#...#./....#####."},
		{EXERCISE_FLOOD_FILL, 1, "p.ppm 7 3 8", "........../....######/....#....#/....#...b#/....#....#/....######/........../.........."},
		{EXERCISE_FLOOD_FILL, 2, "manual-boundary p.ppm 6 6 8", "........../........../.....####./..####..#./..#.....#./..#b....#./..#.....#./..#######."},
		{EXERCISE_FLOOD_FILL, 60, "p.ppm 7 4 4", "..########/..#......#/..#......#/..######.#/..#...b..#/..########/........../.........."},
		{EXERCISE_FLOOD_FILL, 2147483647, "manual-boundary p.ppm 3 4 8", "#####...../#...#...../#...#...../#...#...../#...#...../#...#...../#####...../.........."},
		{EXERCISE_BOUNDARY_FILL, 0, "manual-boundary p.ppm 5 4 000000 4", "........../..#####.../..#...#.../..#...#.../..#b..#.../..#...#.../..#####.../.........."},
		{EXERCISE_BOUNDARY_FILL, 1, "p.ppm 3 3 000000 4", "..#######./..#.....#./..#.....#./..#..####./..#..#..../..#..#..../..####..../.........."},
		{EXERCISE_BOUNDARY_FILL, 2, "p.ppm 4 2 000000 4", "........../...#####../...#...#../...#...#../...#...#../...#...#../...#####../.........."},
		{EXERCISE_BOUNDARY_FILL, 60, "manual-boundary p.ppm 4 3 000000 8", "........../...#######/...#.....#/...#..####/...#..####/...#.....#/...#######/.........."},
		{EXERCISE_BOUNDARY_FILL, 2147483647, "p.ppm 4 5 000000 4", "........../........../........../...#######/...#.....#/...#.....#/...#.....#/...#######"},
		{EXERCISE_SPAN_FLOOD_FILL, 0, "p.ppm 6 6 4", "........../........../..########/..#......#/..#......#/..#.....b#/..#......#/..########"},
		{EXERCISE_SPAN_FLOOD_FILL, 1, "p.ppm 5 3 4", "........../........../....#####./....#.#.#./....#..b#./....#...#./....#####./.........."},
		{EXERCISE_SPAN_FLOOD_FILL, 2, "p.ppm 7 5 4", "........../........../....######/....#b...#/....#....#/....#....#/....#....#/....######"},
		{EXERCISE_SPAN_FLOOD_FILL, 60, "p.ppm 3 3 4", "..#####.../..#...#.../..#...#.../..#...#.../..#b#.#.../..#####.../........../.........."},
		{EXERCISE_SPAN_FLOOD_FILL, 2147483647, "p.ppm 7 4 4", "........../........../....#####./....#..b#./....###.#./......#.#./......###./.........."},
	};
	for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
		ExerciseTask t;
		char args[256], picture[EXERCISE_PIC_H * (EXERCISE_PIC_W + 1)];
		exercise_generate(table[i].algo, table[i].seed, &t);
		exercise_args(&t, "p.ppm", args, sizeof args);
		picture_rows(&t, picture);
		ck_assert_msg(!strcmp(args, table[i].args) && !strcmp(picture, table[i].picture),
		              "%s seed %llu: '%s' '%s', expected '%s' '%s'", exercise_name(table[i].algo),
		              (unsigned long long)table[i].seed, args, picture, table[i].args,
		              table[i].picture);
	}
}
END_TEST

/*
 * The fills' tasks of a class (seeds 1..60) meet the cases an exam asks
 * about: 4- and 8-connected ones, rectangles and other shapes (an L, a
 * notch), an island (blue) that a flood fill goes round and a boundary
 * fill paints, the manual-boundary order; the seed is inside the outline
 * and the fill never reaches the picture's edge (the outline holds, for
 * either connectivity).  The picture is as exercise_picture draws it.
 */
START_TEST(fill_tasks_varied)
{
	for (int a = EXERCISE_FLOOD_FILL; a <= EXERCISE_SPAN_FLOOD_FILL; a++) {
		int eight = 0, four = 0, rect = 0, other = 0, islands = 0, island_filled = 0, manual = 0;
		for (uint64_t seed = 1; seed <= 60; seed++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, seed, &t);
			REQUIRE(exercise_has_picture((ExerciseAlgo)a));
			REQUIRE(t.x0 > 0 && t.x0 < EXERCISE_PIC_W - 1 && t.y0 > 0 && t.y0 < EXERCISE_PIC_H - 1);
			REQUIRE(t.pic[t.y0][t.x0] == PIC_BACKGROUND);
			eight += t.conn == 8;
			four += t.conn == 4;
			manual += t.order == FILL_ORDER_BOUNDARY;
			/* The region: the white pixels inside the outline's box, which are all its own. */
			int x0 = EXERCISE_PIC_W, y0 = EXERCISE_PIC_H, x1 = -1, y1 = -1, inside = 0, island = 0;
			for (int y = 0; y < EXERCISE_PIC_H; y++)
				for (int x = 0; x < EXERCISE_PIC_W; x++)
					if (t.pic[y][x] == PIC_OUTLINE) {
						x0 = x < x0 ? x : x0;
						y0 = y < y0 ? y : y0;
						x1 = x > x1 ? x : x1;
						y1 = y > y1 ? y : y1;
					}
			for (int y = y0 + 1; y < y1; y++)
				for (int x = x0 + 1; x < x1; x++)
					inside += t.pic[y][x] != PIC_OUTLINE;
			bool is_rect = inside == (x1 - x0 - 1) * (y1 - y0 - 1);
			rect += is_rect;
			other += !is_rect;
			Canvas c;
			REQUIRE(exercise_picture(&t, &c));
			for (int y = 0; y < EXERCISE_PIC_H; y++)
				for (int x = 0; x < EXERCISE_PIC_W; x++) {
					static const uint32_t colour[] = {EXERCISE_BACKGROUND, EXERCISE_OUTLINE,
					                                  EXERCISE_ISLAND};
					REQUIRE((canvas_get(&c, x, y, 1) & 0xffffff) == colour[t.pic[y][x]]);
					island += t.pic[y][x] == PIC_ISLAND;
				}
			canvas_free(&c);
			REQUIRE(island <= 1);
			islands += island;
			Trace *key = exercise_key(&t);
			REQUIRE(key);
			TraceCell cell[TRACE_MAX_COLS];
			for (int64_t k = 0; k < trace_rows(key); k++) {
				REQUIRE(trace_row(key, k, cell));
				if (a == EXERCISE_SPAN_FLOOD_FILL) { /* a run filled: y, x0, x1 */
					int y = atoi(cell[2].text), lo = atoi(cell[3].text), hi = atoi(cell[4].text);
					REQUIRE(strcmp(cell[1].text, "fill") ||
					        (y > 0 && y < EXERCISE_PIC_H - 1 && lo > 0 && hi < EXERCISE_PIC_W - 1));
					continue;
				}
				int x = atoi(cell[1].text), y = atoi(cell[2].text);
				REQUIRE(x > 0 && x < EXERCISE_PIC_W - 1 && y > 0 && y < EXERCISE_PIC_H - 1);
				REQUIRE(k || (x == t.x0 && y == t.y0));
				REQUIRE(t.pic[y][x] != PIC_OUTLINE);
				/* A flood fill of the white pixels never sets the blue one. */
				REQUIRE(a == EXERCISE_BOUNDARY_FILL || t.pic[y][x] == PIC_BACKGROUND);
				island_filled += t.pic[y][x] == PIC_ISLAND;
			}
			trace_free(key);
		}
		const char *name = exercise_name((ExerciseAlgo)a);
		/* The span fill is 4-connected: 8 takes more than 20 rows (cglab/exercise.h). */
		bool span = a == EXERCISE_SPAN_FLOOD_FILL;
		ck_assert_msg((span ? !eight : eight >= 15) && four >= 15 && rect >= 10 && other >= 20 && islands >= 15,
		              "%s: %d 8-connected, %d 4-connected, %d rectangles, %d other shapes, "
		              "%d islands", name, eight, four, rect, other, islands);
		if (a == EXERCISE_BOUNDARY_FILL)
			ck_assert_msg(island_filled >= 15 && manual >= 15,
			              "boundary-fill: %d islands painted, %d in the manual-boundary order",
			              island_filled, manual);
		if (a == EXERCISE_FLOOD_FILL)
			ck_assert_msg(manual >= 5, "flood-fill: %d in the manual-boundary order", manual);
	}
}
END_TEST

/* Whether row k of a line's key is a tie: Bresenham p = 0, the DDA's minor value at .5. */
static bool row_is_tie(ExerciseAlgo a, const TraceCell *c)
{
	if (a == EXERCISE_BRESENHAM)
		return !strcmp(c[1].text, "0");
	double x = strtod(c[1].text, NULL), y = strtod(c[2].text, NULL);
	return fabs(x - floor(x) - 0.5) < 1e-12 || fabs(y - floor(y) - 0.5) < 1e-12;
}

/*
 * The steps a student takes in a task's table, counted here from the
 * table's own cells: the questions of a row that the sheet asks (the
 * clippers' outcodes, boundary, new endpoint and verdict; p, q, r, u1, u2;
 * each edge's case and the output list; Koch's four counts after depth 0;
 * a transform step's matrix and product, a vertex's x' and y'), else one
 * a row.
 */
static int64_t steps_of(ExerciseAlgo a, Trace *key)
{
	int64_t steps = 0;
	TraceCell c[TRACE_MAX_COLS];
	for (int64_t k = 0; k < trace_rows(key); k++) {
		REQUIRE(trace_row(key, k, c));
		switch (a) {
		case EXERCISE_COHEN_SUTHERLAND:
			steps += 4; /* code0 and code1 as one, boundary, new endpoint, verdict */
			break;
		case EXERCISE_LIANG_BARSKY:
			steps += 5;
			break;
		case EXERCISE_SUTHERLAND_HODGMAN: {
			int cases = 0;
			for (const char *p = c[3].text; (p = strstr(p, "-")); p++)
				cases++; /* one '-' a case: in-in, in-out, out-in, out-out */
			steps += cases + 1;
			break;
		}
		case EXERCISE_KOCH:
			steps += k ? 4 : 0;
			break;
		case EXERCISE_BEZIER: /* each point of a level after the control polygon: one '(' */
			for (const char *p = c[1].text; k && (p = strchr(p, '(')); p++)
				steps++;
			break;
		case EXERCISE_TRANSFORM: /* the step's matrix and the product: two '[' */
			for (const char *p = c[2].text; (p = strchr(p, '[')); p++)
				steps++;
			steps += strchr(c[3].text, '[') != NULL;
			break;
		default:
			steps++;
		}
	}
	/* The pipeline: an input vertex's eye and clip, then each vertex after assembly's clip, NDC,
	 * window and fragment, counted from the cells (the first table's above counted one a row). */
	if (a == EXERCISE_PIPELINE) {
		steps = 0;
		for (int64_t k = 0; k < trace_rows(key); k++) {
			REQUIRE(trace_row(key, k, c));
			steps += (c[2].text[0] == '(') + (c[3].text[0] == '(');
		}
		for (int64_t k = 0; key->next && k < trace_rows(key->next); k++) {
			REQUIRE(trace_row(key->next, k, c));
			for (size_t col = 3; col <= 6; col++)
				steps += c[col].text[0] == '(';
		}
	}
	/* The vertices after the steps: x' and y' of each. */
	for (int64_t k = 0; a == EXERCISE_TRANSFORM && key->next && k < trace_rows(key->next); k++) {
		REQUIRE(trace_row(key->next, k, c));
		steps += (c[3].text[0] != 0) + (c[4].text[0] != 0);
	}
	return steps;
}

/* Whether a polygon turns both ways (concave); it fails the test if three vertices in turn are on a line. */
static bool concave(const ExerciseTask *t)
{
	int pos = 0, neg = 0;
	for (int i = 0; i < t->npoly; i++) {
		int j = (i + 1) % t->npoly, k = (i + 2) % t->npoly;
		long cross = (long)(t->px[j] - t->px[i]) * (t->py[k] - t->py[i]) -
		             (long)(t->py[j] - t->py[i]) * (t->px[k] - t->px[i]);
		ck_assert_msg(cross != 0, "a polygon with vertices %d, %d, %d on a line", i, j, k);
		pos += cross > 0;
		neg += cross < 0;
	}
	return pos && neg;
}

/*
 * Every task of seeds 0..1999 has 10 to 20 steps and lies at x, y >= 0,
 * no polygon with three vertices in turn on a line;
 * among the line tasks of seeds 1..60 (a class) some are steep, some given
 * against the walk's direction, some falling, and some have a tie.  Over
 * the 2000 seeds the ties are sought: without the seek 796 Bresenham and
 * 653 DDA tasks have one, with it 953 and 793 (a DDA line of odd length
 * has none).  The midpoint circle's p_k = 0 is sought too: without the
 * seek 38 of seeds 1..60 and 1242 of the 2000 meet it, with it 46 and 1628.
 */
START_TEST(tasks_sized_and_varied)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		int steep = 0, reversed = 0, falling = 0, ties = 0, all_ties = 0;
		for (uint64_t seed = 0; seed < 2000; seed++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, seed, &t);
			Trace *key = exercise_key(&t);
			REQUIRE(key);
			int64_t rows = trace_rows(key), steps = steps_of((ExerciseAlgo)a, key);
			REQUIRE(exercise_steps((ExerciseAlgo)a, key) == steps);
			ck_assert_msg(steps >= EXERCISE_MIN_ROWS && steps <= EXERCISE_MAX_ROWS,
			              "%s seed %llu: %lld steps", exercise_name((ExerciseAlgo)a),
			              (unsigned long long)seed, (long long)steps);
			bool line = a == EXERCISE_BRESENHAM || a == EXERCISE_DDA;
			if (line) {
				REQUIRE(t.x0 >= 0 && t.y0 >= 0 && t.x1 >= 0 && t.y1 >= 0);
			} else if (a == EXERCISE_CIRCLE || a == EXERCISE_BRESENHAM_CIRCLE) {
				REQUIRE(t.r > 0);
			} else if (t.npoly && a != EXERCISE_PIPELINE) { /* a primitive: 2 points may be one */
				(void)concave(&t);
			}
			if (line || a == EXERCISE_CIRCLE) {
				TraceCell c[TRACE_MAX_COLS];
				bool tie = false;
				for (int64_t k = 0; k < rows; k++) {
					REQUIRE(trace_row(key, k, c));
					tie |= line ? row_is_tie((ExerciseAlgo)a, c) : !strcmp(c[1].text, "0");
				}
				all_ties += tie;
				ties += tie && seed >= 1 && seed <= 60;
			}
			if (line && seed >= 1 && seed <= 60) {
				int dx = abs(t.x1 - t.x0), dy = abs(t.y1 - t.y0);
				bool is_steep = dy > dx;
				steep += is_steep;
				reversed += is_steep ? t.y1 < t.y0 : t.x1 < t.x0;
				falling += (t.x1 - t.x0 < 0) != (t.y1 - t.y0 < 0);
			}
			trace_free(key);
		}
		if (a == EXERCISE_BRESENHAM || a == EXERCISE_DDA)
			ck_assert_msg(steep >= 10 && reversed >= 10 && falling >= 10 && ties >= 10,
			              "%s, seeds 1-60: %d steep, %d reversed, %d falling, %d with a tie",
			              exercise_name((ExerciseAlgo)a), steep, reversed, falling, ties);
		if (a == EXERCISE_BRESENHAM || a == EXERCISE_DDA)
			ck_assert_msg(all_ties >= (a == EXERCISE_BRESENHAM ? 900 : 750),
			              "%s: %d of 2000 tasks with a tie", exercise_name((ExerciseAlgo)a),
			              all_ties);
		if (a == EXERCISE_CIRCLE)
			ck_assert_msg(ties >= 40 && all_ties >= 1500,
			              "circle: %d of seeds 1-60 and %d of 2000 with p = 0", ties, all_ties);
	}
}
END_TEST

/* Whether a cell has a number with more than max digits after its point. */
static bool decimals_exceed(const char *s, size_t max)
{
	for (const char *p = s; (p = strchr(p, '.')); p++) {
		size_t n = strspn(p + 1, "0123456789");
		if (n > max)
			return true;
	}
	return false;
}

static bool short_decimals_exceeded(const char *s)
{
	return decimals_exceed(s, 4);
}

/* The last row's cell col of key (the verdict, the note, ...), copied into out. */
static void last_cell(Trace *key, size_t col, char *out, size_t len)
{
	TraceCell c[TRACE_MAX_COLS];
	REQUIRE(trace_row(key, trace_rows(key) - 1, c));
	snprintf(out, len, "%s", c[col].text);
}

static bool outside(const ExerciseTask *t, int x, int y)
{
	return x < t->xmin || x > t->xmax || y < t->ymin || y > t->ymax;
}

/*
 * The clippers', the scan-line fill's and Koch's tasks of a class (seeds
 * 1..60) meet the cases an exam asks about, read from their keys:
 * Cohen-Sutherland segments with both endpoints outside, accepted and
 * rejected after a clip; Liang-Barsky ones visible and rejected;
 * Sutherland-Hodgman polygons that two boundaries or more cut (a case
 * other than in-in in two rows); scan-line polygons concave and convex,
 * triangles and quadrilaterals; Koch depths 3 to 5 whose segments have a
 * whole length.  Every coordinate is at least 0.
 */
START_TEST(other_tasks_varied)
{
	int cs_out = 0, cs_accept = 0, cs_reject = 0, lb_out = 0, lb_visible = 0, lb_reject = 0;
	int sh_cut_twice = 0, scan_concave = 0, scan_convex = 0, scan_tri = 0, scan_quad = 0;
	int koch_depth[6] = {0}, bezier_half = 0, bezier_other = 0;
	int xform_about = 0, xform_on_vertex = 0, xform_reflect = 0;
	int pipe_frustum = 0, pipe_ortho = 0, pipe_tri = 0, pipe_line = 0, pipe_rot = 0, pipe_frac = 0;
	char cell[TRACE_CELL_MAX];
	for (uint64_t seed = 1; seed <= 60; seed++) {
		ExerciseTask t;
		for (int a = EXERCISE_COHEN_SUTHERLAND; a <= EXERCISE_PIPELINE; a++) { /* fills apart */
			exercise_generate((ExerciseAlgo)a, seed, &t);
			Trace *key = exercise_key(&t);
			REQUIRE(key);
			for (int i = 0; i < t.npoly; i++)
				REQUIRE(t.px[i] >= 0 && t.py[i] >= 0);
			REQUIRE(t.x0 >= 0 && t.y0 >= 0 && t.x1 >= 0 && t.y1 >= 0);
			bool both_out = outside(&t, t.x0, t.y0) && outside(&t, t.x1, t.y1);
			switch (a) {
			case EXERCISE_COHEN_SUTHERLAND:
				last_cell(key, 8, cell, sizeof cell);
				cs_out += both_out;
				cs_accept += !strcmp(cell, "accept");
				cs_reject += !strcmp(cell, "reject");
				break;
			case EXERCISE_LIANG_BARSKY:
				last_cell(key, 7, cell, sizeof cell);
				lb_out += both_out;
				lb_reject += strstr(cell, "reject") != NULL;
				lb_visible += strstr(cell, "reject") == NULL;
				break;
			case EXERCISE_SUTHERLAND_HODGMAN: {
				(void)concave(&t);
				int cut = 0;
				TraceCell c[TRACE_MAX_COLS];
				for (int64_t k = 0; k < trace_rows(key); k++) {
					REQUIRE(trace_row(key, k, c));
					cut += strstr(c[3].text, "out") != NULL;
				}
				sh_cut_twice += cut >= 2;
				break;
			}
			case EXERCISE_SCANLINE:
				scan_concave += concave(&t);
				scan_convex += !concave(&t);
				scan_tri += t.npoly == 3;
				scan_quad += t.npoly == 4;
				break;
			case EXERCISE_BEZIER:
				/* One table, the levels: its last row the curve's one point. */
				REQUIRE(key->next == NULL && t.nctrl >= 5 && trace_rows(key) == t.nctrl);
				last_cell(key, 1, cell, sizeof cell);
				REQUIRE(cell[0] == '(' && strchr(cell, ')') == cell + strlen(cell) - 1);
				for (int i = 0; i < t.nctrl; i++)
					REQUIRE(t.cx[i] >= 0 && t.cx[i] <= 40 && t.cy[i] >= 0 && t.cy[i] <= 30);
				bezier_half += t.t100 == 50;
				bezier_other += t.t100 != 50;
				break;
			case EXERCISE_TRANSFORM: {
				/* Two tables, the steps' and the vertices'. */
				REQUIRE(key->next && trace_rows(key) == t.nxform && t.nxform >= 2 &&
				        t.nxform <= EXERCISE_MAX_XFORM && trace_rows(key->next) == t.npoly);
				(void)concave(&t);
				for (int i = 0; i < t.nxform; i++) {
					const XformStep *st = &t.xform[i];
					bool pivot = st->kind == XS_ROTATE_ABOUT || st->kind == XS_SCALE_ABOUT;
					size_t at = st->kind == XS_ROTATE_ABOUT ? 1 : 2;
					for (int v = 0; pivot && v < t.npoly; v++)
						xform_on_vertex += st->p[at] == t.px[v] && st->p[at + 1] == t.py[v];
					xform_about += pivot;
					xform_reflect += st->kind >= XS_REFLECT_X && st->kind <= XS_REFLECT_LINE;
				}
				/* Every product and vertex a short decimal: at most 4 digits after the point. */
				TraceCell c[TRACE_MAX_COLS];
				for (Trace *tb = key; tb; tb = tb->next)
					for (int64_t k = 0; k < trace_rows(tb); k++) {
						REQUIRE(trace_row(tb, k, c));
						for (size_t col = 1; col < trace_cols(tb); col++)
							ck_assert_msg(!short_decimals_exceeded(c[col].text), "transform seed %llu: %s",
							            (unsigned long long)seed, c[col].text);
					}
				break;
			}
			case EXERCISE_PIPELINE: {
				/* The vertices' two tables, nothing clipped: one row after assembly an input
				 * vertex takes there, each "input i"; every cell a short decimal. */
				REQUIRE(key->next && !key->next->next && trace_rows(key) == t.npoly);
				TraceCell c[TRACE_MAX_COLS];
				for (Trace *tb = key; tb; tb = tb->next)
					for (int64_t k = 0; k < trace_rows(tb); k++) {
						REQUIRE(trace_row(tb, k, c));
						if (tb != key) {
							REQUIRE(!strncmp(c[2].text, "input ", 6));
							/* The window's x or y not whole: the fragment is its floor, not itself. */
							pipe_frac += strcmp(c[5].text, c[6].text) != 0;
						}
						for (size_t col = 0; col < trace_cols(tb); col++)
							ck_assert_msg(!decimals_exceed(c[col].text, 3) &&
							              !strchr(c[col].text, 'e'), "pipeline seed %llu: %s",
							              (unsigned long long)seed, c[col].text);
					}
				for (int i = 0; i < t.npoly; i++)
					REQUIRE(t.px[i] <= 12 && t.py[i] <= 12);
				pipe_frustum += t.frustum;
				pipe_ortho += !t.frustum;
				pipe_tri += t.prim >= IMM_TRIANGLES;
				pipe_line += t.prim >= IMM_LINES && t.prim <= IMM_LINE_LOOP;
				REQUIRE(t.nmv >= 1 && t.nmv <= EXERCISE_MAX_MV);
				for (int i = 0; i < t.nmv; i++)
					pipe_rot += t.mv_kind[i] == MV_ROTATE;
				break;
			}
			default: { /* koch */
				REQUIRE(t.depth >= 3 && t.depth <= 5);
				int third = t.length;
				for (int i = 0; i < t.depth; i++) {
					REQUIRE(third % 3 == 0);
					third /= 3;
				}
				koch_depth[t.depth]++;
				break;
			}
			}
			trace_free(key);
		}
	}
	ck_assert_msg(cs_out >= 30 && cs_accept >= 10 && cs_reject >= 10,
	              "cohen-sutherland: %d both outside, %d accepted, %d rejected", cs_out, cs_accept,
	              cs_reject);
	ck_assert_msg(lb_out >= 30 && lb_visible >= 10 && lb_reject >= 10,
	              "liang-barsky: %d both outside, %d visible, %d rejected", lb_out, lb_visible,
	              lb_reject);
	ck_assert_msg(sh_cut_twice >= 50, "sutherland-hodgman: %d of 60 cut twice", sh_cut_twice);
	ck_assert_msg(scan_concave >= 5 && scan_convex >= 5 && scan_tri >= 10 && scan_quad >= 10,
	              "scanline: %d concave, %d convex, %d triangles, %d quadrilaterals",
	              scan_concave, scan_convex, scan_tri, scan_quad);
	ck_assert_msg(koch_depth[3] && koch_depth[4] && koch_depth[5], "koch: depths %d %d %d",
	              koch_depth[3], koch_depth[4], koch_depth[5]);
	ck_assert_msg(bezier_half >= 20 && bezier_other >= 20, "bezier: %d at t = 0.5, %d other",
	              bezier_half, bezier_other);
	ck_assert_msg(xform_about >= 20 && xform_on_vertex >= 8 && xform_reflect >= 30,
	              "transform: %d steps about a pivot, %d of them a vertex, %d reflections",
	              xform_about, xform_on_vertex, xform_reflect);
	ck_assert_msg(pipe_frustum >= 20 && pipe_ortho >= 15 && pipe_tri >= 20 && pipe_line >= 10 &&
	              pipe_rot >= 10 && pipe_frac >= 40,
	              "pipeline: %d frustum, %d ortho, %d triangles, %d lines, %d rotations, "
	              "%d vertices off the pixel grid",
	              pipe_frustum, pipe_ortho, pipe_tri, pipe_line, pipe_rot, pipe_frac);
}
END_TEST

/* Row k's pixel of a line or circle key: its cells xc and yc. */
static Point key_pixel(Trace *key, int64_t k, size_t xc, size_t yc)
{
	TraceCell c[TRACE_MAX_COLS];
	REQUIRE(trace_row(key, k, c));
	return (Point){atoi(c[xc].text), atoi(c[yc].text)};
}

/*
 * A line's or circle's statement says where the walk starts and what row 0
 * is, and the key walks so: Bresenham's from the end with the smaller major
 * coordinate (row 0 one step on, the last row the other end), the DDA's
 * from the first end given (row 0 that pixel, the last row the other end),
 * a circle's from (0, r) (row 0 at x = 1).  The statements of Bresenham
 * seed 2 (exchanged) and DDA seed 1 word for word.
 */
START_TEST(statement_says_walk_start)
{
	static const ExerciseAlgo algos[] = {EXERCISE_BRESENHAM, EXERCISE_DDA, EXERCISE_CIRCLE,
	                                     EXERCISE_BRESENHAM_CIRCLE};
	char st[640];
	for (size_t i = 0; i < sizeof algos / sizeof algos[0]; i++) {
		ExerciseAlgo a = algos[i];
		bool dda = a == EXERCISE_DDA, line = a == EXERCISE_BRESENHAM || dda;
		for (uint64_t seed = 1; seed <= 60; seed++) {
			ExerciseTask t;
			exercise_generate(a, seed, &t);
			exercise_statement(&t, st, sizeof st);
			/* "walks from (x, y)", "walks from the end ...: from (x, y)", "walks as given: from (x, y)". */
			const char *w = strstr(st, "walks ");
			w = w ? strstr(w, "from (") : NULL;
			Point p;
			ck_assert_msg(w && sscanf(w, "from (%d, %d)", &p.x, &p.y) == 2,
			              "%s seed %llu: no start in '%s'", exercise_name(a),
			              (unsigned long long)seed, st);
			ck_assert_msg(strstr(st, dda ? "; row 0 is that pixel itself." : "; row 0 is the first "),
			              "%s seed %llu: no row 0 in '%s'", exercise_name(a),
			              (unsigned long long)seed, st);
			Trace *key = exercise_key(&t);
			REQUIRE(key);
			Point r0 = key_pixel(key, 0, dda ? 3 : 2, dda ? 4 : 3);
			Point last = key_pixel(key, trace_rows(key) - 1, dda ? 3 : 2, dda ? 4 : 3);
			trace_free(key);
			bool ok;
			if (dda) {
				ok = p.x == t.x0 && p.y == t.y0 && r0.x == p.x && r0.y == p.y && last.x == t.x1 &&
				     last.y == t.y1;
			} else if (line) {
				bool from0 = p.x == t.x0 && p.y == t.y0, from1 = p.x == t.x1 && p.y == t.y1;
				Point end = from0 ? (Point){t.x1, t.y1} : (Point){t.x0, t.y0};
				bool xmajor = abs(t.x1 - t.x0) >= abs(t.y1 - t.y0);
				int da = xmajor ? r0.x - p.x : r0.y - p.y, db = xmajor ? r0.y - p.y : r0.x - p.x;
				ok = (from0 || from1) && da == 1 && abs(db) <= 1 && last.x == end.x &&
				     last.y == end.y;
			} else {
				ok = p.x == 0 && p.y == t.r && r0.x == 1 && (r0.y == t.r || r0.y == t.r - 1);
			}
			ck_assert_msg(ok, "%s seed %llu: '%s' but row 0 is (%d, %d), the last row (%d, %d)",
			              exercise_name(a), (unsigned long long)seed, st, r0.x, r0.y, last.x,
			              last.y);
		}
	}
	ExerciseTask t;
	exercise_generate(EXERCISE_BRESENHAM, 2, &t);
	exercise_statement(&t, st, sizeof st);
	ck_assert_str_eq(st, "Trace the Bresenham line from (35, 11) to (19, 23).  cglab's Bresenham "
	                     "walks from the end with the smaller x: from (19, 23); row 0 is the "
	                     "first pixel after it.");
	exercise_generate(EXERCISE_DDA, 1, &t);
	exercise_statement(&t, st, sizeof st);
	ck_assert_str_eq(st, "Trace the DDA line from (33, 5) to (23, 0).  cglab's DDA walks as "
	                     "given: from (33, 5); row 0 is that pixel itself.");
}
END_TEST

/* Every Koch length of seeds 1-60 is whole in the key's cells (its CSV): L/3^n by construction. */
START_TEST(koch_lengths_whole)
{
	for (uint64_t seed = 1; seed <= 60; seed++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_KOCH, seed, &t);
		Trace *key = exercise_key(&t);
		REQUIRE(key);
		for (int64_t k = 0; k < trace_rows(key); k++) {
			TraceCell c[TRACE_MAX_COLS];
			REQUIRE(trace_row(key, k, c));
			for (size_t col = 2; col <= 3; col++) {
				const char *s = c[col].text;
				ck_assert_msg(*s && strspn(s, "0123456789") == strlen(s),
				              "koch seed %llu row %lld: %s is '%s'", (unsigned long long)seed,
				              (long long)k, trace_header(key, col), s);
			}
		}
		trace_free(key);
	}
}
END_TEST

/* Cells: numbers by value (integers exactly, reals within the tolerance), words by letters. */
START_TEST(cells_match)
{
	TraceCell i = {"12", true}, r = {"37.416666666667", true}, p = {"(1.5, -2)", false},
	          w = {"accept", false};
	ck_assert(exercise_cell_matches(&i, "12"));
	ck_assert(exercise_cell_matches(&i, " 12 "));
	ck_assert(exercise_cell_matches(&i, "12.0"));
	ck_assert(!exercise_cell_matches(&i, "12.01"));
	ck_assert(!exercise_cell_matches(&i, "13"));
	ck_assert(!exercise_cell_matches(&i, ""));
	ck_assert(!exercise_cell_matches(&i, "12 13"));
	ck_assert(exercise_cell_matches(&r, "37.42"));
	ck_assert(exercise_cell_matches(&r, "37.41"));
	ck_assert(exercise_cell_matches(&r, "37.416666666667"));
	ck_assert(!exercise_cell_matches(&r, "37.4"));
	ck_assert(!exercise_cell_matches(&r, "37.43"));
	ck_assert(!exercise_cell_matches(&r, "37"));
	ck_assert(exercise_cell_matches(&p, "( 1.50 ,-2 )"));
	ck_assert(!exercise_cell_matches(&p, "(1.5, 2)"));
	ck_assert(!exercise_cell_matches(&p, "1.5, -2"));
	ck_assert(exercise_cell_matches(&w, "Accept"));
	ck_assert(!exercise_cell_matches(&w, "reject"));
}
END_TEST

/*
 * A span's ".." is one token and its ends whole numbers: "100..298" is
 * 100, .., 298, so an end one off is wrong (read as "100." and ".299" it
 * would be within 0.01 of ".298"), and a span written another way, or a
 * span list with a span more or less, is wrong.
 */
START_TEST(spans_match)
{
	TraceCell one = {"100..298", false}, two = {"7..9 12..15", false}, none = {"-", false};
	ck_assert(exercise_cell_matches(&one, "100..298"));
	ck_assert(!exercise_cell_matches(&one, "100..299"));
	ck_assert(exercise_cell_matches(&one, " 100 .. 298 "));
	ck_assert(!exercise_cell_matches(&one, "100..297"));
	ck_assert(!exercise_cell_matches(&one, "101..298"));
	ck_assert(!exercise_cell_matches(&one, "99..298"));
	ck_assert(!exercise_cell_matches(&one, "100.298"));
	ck_assert(!exercise_cell_matches(&one, "100...298"));
	ck_assert(!exercise_cell_matches(&one, "100-298"));
	ck_assert(!exercise_cell_matches(&one, "100 298"));
	ck_assert(!exercise_cell_matches(&one, "100.."));
	ck_assert(!exercise_cell_matches(&one, "..298"));
	ck_assert(!exercise_cell_matches(&one, "100..298.5"));
	ck_assert(exercise_cell_matches(&two, "7..9 12..15"));
	ck_assert(!exercise_cell_matches(&two, "7..9"));
	ck_assert(!exercise_cell_matches(&two, "7..9 12..16"));
	ck_assert(!exercise_cell_matches(&two, "7..9 12..15 18..20"));
	ck_assert(exercise_cell_matches(&none, "-"));
	ck_assert(!exercise_cell_matches(&none, "7..9"));
}
END_TEST

/* The texts of row k of t's key, for marking. */
typedef struct {
	TraceCell c[TRACE_MAX_COLS];
	const char *texts[TRACE_MAX_COLS];
} Row;

static void key_row(Trace *key, int64_t k, Row *row)
{
	REQUIRE(trace_row(key, k, row->c));
	for (size_t i = 0; i < TRACE_MAX_COLS; i++)
		row->texts[i] = row->c[i].text;
}

/* A marker for task t and, apart from it, t's key (*key); the test fails without them. */
static ExerciseMarker *marker_and_key(const ExerciseTask *t, Trace **key)
{
	ExerciseMarker *m = exercise_marker_new(t);
	*key = exercise_key(t);
	REQUIRE(m && *key);
	return m;
}

static void marker_and_key_free(ExerciseMarker *m, Trace *key)
{
	trace_free(key);
	exercise_marker_free(m);
}

/* The rising x-major line of the two Bresenham tie tests: p = 0 at rows 1 and 5 and more. */
static const ExerciseTask rising_bresenham = {
	.algo = EXERCISE_BRESENHAM, .x0 = 19, .y0 = 11, .x1 = 35, .y1 = 23};

/* The key's own rows are right, every one; a changed cell is wrong, and named. */
START_TEST(key_is_right_and_a_change_is_wrong)
{
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++) {
		ExerciseTask t;
		exercise_generate((ExerciseAlgo)a, 7, &t);
		Trace *key;
		ExerciseMarker *m = marker_and_key(&t, &key);
		for (int64_t k = 0; k < trace_rows(key); k++) {
			Row row;
			key_row(key, k, &row);
			char changed[64];
			if (k == 3) { /* the last column one off */
				size_t last = trace_cols(key) - 1;
				snprintf(changed, sizeof changed, "%lld", strtoll(row.c[last].text, NULL, 10) + 1);
				row.texts[last] = changed;
			}
			Mark mk;
			REQUIRE(exercise_mark(m, row.texts, &mk));
			if (k == 3) {
				ck_assert_int_eq(mk.verdict, MARK_WRONG);
				ck_assert_uint_eq(mk.col, trace_cols(key) - 1);
				ck_assert_str_eq(mk.expected[mk.col].text, row.c[mk.col].text);
			} else {
				ck_assert_msg(mk.verdict == MARK_RIGHT, "%s row %lld: %d",
				              exercise_name((ExerciseAlgo)a), (long long)k, mk.verdict);
			}
		}
		marker_and_key_free(m, key);
	}
}
END_TEST

/*
 * Bresenham with the other tie rule, p > 0 steps diagonally, written as a
 * student would for a rising x-major line: every row of it is right, the
 * tie rows as ties, though its rows after a tie differ from the key's.
 */
START_TEST(bresenham_tie_either_way)
{
	Trace *key;
	ExerciseMarker *m = marker_and_key(&rising_bresenham, &key);
	int dx = 16, dy = 12, p = 2 * dy - dx, x = 19, y = 11, ties = 0, differ = 0;
	for (int k = 0; k < dx; k++) {
		bool tie = p == 0;
		x++;
		if (p > 0)
			y++;
		char cells[4][24];
		const char *texts[4] = {cells[0], cells[1], cells[2], cells[3]};
		snprintf(cells[0], 24, "%d", k);
		snprintf(cells[1], 24, "%d", p);
		snprintf(cells[2], 24, "%d", x);
		snprintf(cells[3], 24, "%d", y);
		p += p > 0 ? 2 * dy - 2 * dx : 2 * dy;
		Row row;
		key_row(key, k, &row);
		differ += strcmp(row.c[1].text, cells[1]) || strcmp(row.c[3].text, cells[3]);
		Mark mk;
		REQUIRE(exercise_mark(m, texts, &mk));
		ck_assert_msg(mk.verdict == (tie ? MARK_RIGHT_TIE : MARK_RIGHT), "row %d: %d", k,
		              mk.verdict);
		ties += tie;
	}
	ck_assert_int_ge(ties, 2);
	ck_assert_int_ge(differ, 4);
	marker_and_key_free(m, key);
}
END_TEST

/* A missing or wrong row at a tie goes on as the key does: the next row is the key's. */
START_TEST(bresenham_missing_row_follows_key)
{
	Trace *key;
	ExerciseMarker *m = marker_and_key(&rising_bresenham, &key);
	Mark mk;
	Row row;
	key_row(key, 0, &row);
	REQUIRE(exercise_mark(m, row.texts, &mk));
	REQUIRE(exercise_mark(m, NULL, &mk)); /* row 1, p = 0: missing */
	ck_assert_int_eq(mk.verdict, MARK_WRONG);
	ck_assert(mk.tie);
	for (int64_t k = 2; k < trace_rows(key); k++) {
		key_row(key, k, &row);
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, MARK_RIGHT);
	}
	marker_and_key_free(m, key);
}
END_TEST

/* The DDA's .5 accepts either rounding and nothing else; no other row has a second answer. */
START_TEST(dda_tie_either_way)
{
	/* y = 0.5 k: every odd k is a tie. */
	ExerciseTask t = {.algo = EXERCISE_DDA, .x0 = 0, .y0 = 0, .x1 = 10, .y1 = 5};
	ExerciseMarker *m = exercise_marker_new(&t), *m2 = exercise_marker_new(&t);
	Trace *key = exercise_key(&t);
	REQUIRE(m && m2 && key);
	for (int64_t k = 0; k <= 10; k++) {
		Row row;
		key_row(key, k, &row);
		char down[24], up2[24];
		snprintf(down, sizeof down, "%lld", strtoll(row.c[4].text, NULL, 10) - 1);
		snprintf(up2, sizeof up2, "%lld", strtoll(row.c[4].text, NULL, 10) + 1);
		row.texts[4] = down;
		Mark mk;
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, k % 2 ? MARK_RIGHT_TIE : MARK_WRONG);
		ck_assert(mk.tie == (k % 2 == 1));
		row.texts[4] = up2;
		REQUIRE(exercise_mark(m2, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, MARK_WRONG);
	}
	trace_free(key);
	exercise_marker_free(m);
	exercise_marker_free(m2);
}
END_TEST

/*
 * The midpoint circle with the other rule at p = 0, "p <= 0: E", written
 * as a student would: every row right, the p = 0 rows as ties, for every
 * radius a task can have (10-20 rows) whose walk meets a p = 0; and that
 * walk has as many rows as the key (none missing, none extra).
 */
START_TEST(circle_tie_either_way)
{
	int radii_with_tie = 0;
	for (int r = 1; r <= 100; r++) {
		ExerciseTask t = {.algo = EXERCISE_CIRCLE, .r = r};
		Trace *key = exercise_key(&t);
		REQUIRE(key);
		int64_t n = trace_rows(key);
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		int x = 0, y = r, p = 1 - r, ties = 0, k = 0;
		for (; x < y && n >= EXERCISE_MIN_ROWS && n <= EXERCISE_MAX_ROWS; k++) {
			bool tie = p == 0, southeast = p > 0;
			int pk = p;
			x++;
			y -= southeast;
			p += 2 * x + 1 - (southeast ? 2 * y : 0);
			int v[6] = {k, pk, x, y, 2 * x, 2 * y};
			char cells[6][24];
			const char *texts[6];
			for (int i = 0; i < 6; i++) {
				snprintf(cells[i], sizeof cells[i], "%d", v[i]);
				texts[i] = cells[i];
			}
			Mark mk;
			REQUIRE(exercise_mark(m, texts, &mk));
			ck_assert_msg(mk.verdict == (tie ? MARK_RIGHT_TIE : MARK_RIGHT), "r %d row %d: %d", r,
			              k, mk.verdict);
			ties += tie;
		}
		if (ties) {
			ck_assert_msg(k == n, "r %d: the other walk has %d rows, the key %lld", r, k,
			              (long long)n);
			radii_with_tie++;
		}
		trace_free(key);
		exercise_marker_free(m);
	}
	ck_assert_int_ge(radii_with_tie, 5);
}
END_TEST

/* A p = 0 row taken neither way, or with a wrong pixel, is wrong. */
START_TEST(circle_tie_only_the_two)
{
	ExerciseTask t = {.algo = EXERCISE_CIRCLE, .r = 10};
	ExerciseMarker *m = exercise_marker_new(&t);
	REQUIRE(m);
	Mark mk;
	/* r = 10: p = -9, -6, -1, 6: no tie; row 0 with y 9 (SE at p < 0) is wrong. */
	const char *row0[6] = {"0", "-9", "1", "9", "2", "18"};
	REQUIRE(exercise_mark(m, row0, &mk));
	ck_assert_int_eq(mk.verdict, MARK_WRONG);
	ck_assert(!mk.tie);
	ck_assert_uint_eq(mk.col, 3);
	exercise_marker_free(m);
}
END_TEST

/* Outcodes are four bits: 0101 right, 101 and 00101 wrong, and said to be short or long. */
START_TEST(outcodes_four_bits)
{
	ExerciseTask t;
	exercise_generate(EXERCISE_COHEN_SUTHERLAND, 1, &t);
	Trace *key = exercise_key(&t);
	REQUIRE(key);
	static const struct {
		const char *code0;
		MarkVerdict verdict;
		bool not_four_bits;
	} cases[] = {
		{"1001", MARK_RIGHT, false},  {" 1001 ", MARK_RIGHT, false},
		{"1000", MARK_WRONG, false},  {"1001.0", MARK_WRONG, true},
		{"01001", MARK_WRONG, true},  {"9", MARK_WRONG, true},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		Row row;
		key_row(key, 0, &row); /* iter 1: code0 1001, code1 0100, and 0000 */
		row.texts[3] = cases[i].code0;
		Mark mk;
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_msg(mk.verdict == cases[i].verdict && mk.not_four_bits == cases[i].not_four_bits,
		              "code0 '%s': verdict %d, not four bits %d", cases[i].code0, mk.verdict,
		              mk.not_four_bits);
		exercise_marker_free(m);
	}
	/* The row of iteration 2: code0 0001, which the number 1 (or 001) is not. */
	const char *shorts[] = {"1", "001", "0001"};
	for (size_t i = 0; i < 3; i++) {
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		Row row;
		Mark mk;
		key_row(key, 0, &row);
		REQUIRE(exercise_mark(m, row.texts, &mk));
		key_row(key, 1, &row);
		ck_assert_str_eq(row.c[3].text, "0001");
		row.texts[3] = shorts[i];
		REQUIRE(exercise_mark(m, row.texts, &mk));
		ck_assert_int_eq(mk.verdict, i == 2 ? MARK_RIGHT : MARK_WRONG);
		ck_assert(mk.not_four_bits == (i < 2));
		exercise_marker_free(m);
	}
	trace_free(key);
}
END_TEST

/*
 * A de Casteljau table as a student works it, to two decimals at every
 * level, each level from the rounded one before: level r's points into
 * cells[r].  slip_level > 0 adds 1 to that level's first x (a slip the
 * levels after it are worked from).
 */
static void casteljau_by_hand(const ExerciseTask *t, int slip_level, char (*cells)[TRACE_CELL_MAX])
{
	double x[EXERCISE_MAX_CTRL], y[EXERCISE_MAX_CTRL], u = t->t100 / 100.0;
	for (int i = 0; i < t->nctrl; i++) {
		x[i] = t->cx[i];
		y[i] = t->cy[i];
	}
	for (int r = 0; r < t->nctrl; r++) {
		int n = t->nctrl - r;
		if (r > 0)
			for (int i = 0; i < n; i++) {
				x[i] = round((x[i] + u * (x[i + 1] - x[i])) * 100) / 100;
				y[i] = round((y[i] + u * (y[i + 1] - y[i])) * 100) / 100;
			}
		if (r == slip_level)
			x[0] += 1;
		size_t used = 0;
		for (int i = 0; i < n; i++)
			used += (size_t)snprintf(cells[r] + used, TRACE_CELL_MAX - used, "%s(%.2f, %.2f)",
			                         i ? " " : "", x[i], y[i]);
	}
}

/*
 * Rounding to two decimals at every level is right at every level, for
 * a class's tasks and more (seeds 0-499), though the key's exact points
 * are more than 0.01 from such a table at some levels of many of them:
 * each level is marked from the student's own level before.
 */
START_TEST(bezier_rounded_every_level_right)
{
	int drifted = 0;
	for (uint64_t seed = 0; seed < 500; seed++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_BEZIER, seed, &t);
		char cells[EXERCISE_MAX_CTRL][TRACE_CELL_MAX], level[16];
		casteljau_by_hand(&t, -1, cells);
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		Trace *key = exercise_marker_key(m);
		bool drift = false;
		for (int r = 0; r < t.nctrl; r++) {
			snprintf(level, sizeof level, "%d", r);
			const char *texts[2] = {level, cells[r]};
			TraceCell c[TRACE_MAX_COLS];
			REQUIRE(trace_row(key, r, c));
			drift |= !exercise_cell_matches(&c[1], cells[r]);
			Mark mk;
			REQUIRE(exercise_mark(m, texts, &mk));
			ck_assert_msg(mk.verdict == MARK_RIGHT, "seed %llu level %d: %s marked wrong (key %s)",
			              (unsigned long long)seed, r, cells[r], c[1].text);
		}
		drifted += drift;
		exercise_marker_free(m);
	}
	ck_assert_int_ge(drifted, 50);
}
END_TEST

/*
 * A marker for the Bezier task t that has marked levels 0 to 2 as cells
 * hold them (each "r" and its points), ready for level 3.
 */
static ExerciseMarker *marker_up_to_level_3(const ExerciseTask *t,
                                            char (*cells)[TRACE_CELL_MAX])
{
	ExerciseMarker *m = exercise_marker_new(t);
	REQUIRE(m);
	for (int r = 0; r < 3; r++) {
		char level[16];
		snprintf(level, sizeof level, "%d", r);
		const char *texts[2] = {level, cells[r]};
		Mark mk;
		REQUIRE(exercise_mark(m, texts, &mk));
	}
	return m;
}

/*
 * A slip at one level (its first x one off) is wrong there only: the
 * levels after it, worked from it, are right though they are not the
 * key's.  A level wrong from both the key and the student's level before
 * is wrong, and the mark carries the level worked from the student's.
 */
START_TEST(bezier_slip_wrong_there_only)
{
	for (uint64_t seed = 1; seed <= 60; seed++) {
		ExerciseTask t;
		exercise_generate(EXERCISE_BEZIER, seed, &t);
		char cells[EXERCISE_MAX_CTRL][TRACE_CELL_MAX], level[16];
		casteljau_by_hand(&t, 2, cells);
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		Trace *key = exercise_marker_key(m);
		for (int r = 0; r < t.nctrl; r++) {
			snprintf(level, sizeof level, "%d", r);
			const char *texts[2] = {level, cells[r]};
			TraceCell c[TRACE_MAX_COLS];
			REQUIRE(trace_row(key, r, c));
			Mark mk;
			REQUIRE(exercise_mark(m, texts, &mk));
			ck_assert_msg(mk.verdict == (r == 2 ? MARK_WRONG : MARK_RIGHT),
			              "seed %llu level %d: verdict %d", (unsigned long long)seed, r, mk.verdict);
			if (r == 2)
				ck_assert_uint_eq(mk.col, 1);
			if (r == 3) /* from the slip: not the key's level */
				ck_assert(!exercise_cell_matches(&c[1], cells[r]));
		}
		exercise_marker_free(m);
	}
	/* Seed 3, t = 0.75: level 3 wrong both ways; the mark has the level from the student's 2. */
	ExerciseTask t;
	exercise_generate(EXERCISE_BEZIER, 3, &t);
	char cells[EXERCISE_MAX_CTRL][TRACE_CELL_MAX];
	casteljau_by_hand(&t, 2, cells);
	ExerciseMarker *m = marker_up_to_level_3(&t, cells);
	Mark mk;
	ck_assert_str_eq(cells[2], "(18.50, 23.63) (10.44, 20.81) (21.00, 16.25) (12.88, 15.06)");
	const char *wrong[2] = {"3", "(12.3, 21.52) (18.36, 17.39) (14.91, 15.36)"};
	REQUIRE(exercise_mark(m, wrong, &mk));
	ck_assert_int_eq(mk.verdict, MARK_WRONG);
	ck_assert(mk.carried);
	/* 0.25 * 18.5 + 0.75 * 10.44 = 12.455; 0.25 * 23.63 + 0.75 * 20.81 = 21.515 */
	ck_assert_str_eq(mk.other[1].text, "(12.455, 21.515) (18.36, 17.39) (14.91, 15.3575)");
	exercise_marker_free(m);
}
END_TEST

/*
 * A level whose number cell is the wrong one names no level worked from
 * the student's (the number has no second answer): Mark.carried is set
 * only when the points are what is wrong.  Seed 3, t = 0.75, the slip at
 * level 2 as in bezier_slip_wrong_there_only; level 3 wrong both ways.
 */
START_TEST(bezier_wrong_level_number_not_carried)
{
	ExerciseTask t;
	exercise_generate(EXERCISE_BEZIER, 3, &t);
	char cells[EXERCISE_MAX_CTRL][TRACE_CELL_MAX];
	casteljau_by_hand(&t, 2, cells);
	static const struct {
		const char *level, *points;
		size_t col;
		bool carried;
	} cases[] = {
		{"4", "(12.3, 21.52) (18.36, 17.39) (14.91, 15.36)", 0, false},
		{"4", "(12.46, 21.52) (18.36, 17.39) (14.91, 15.36)", 0, false},
		{"3", "(12.3, 21.52) (18.36, 17.39) (14.91, 15.36)", 1, true},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		ExerciseMarker *m = marker_up_to_level_3(&t, cells);
		Mark mk;
		const char *row3[2] = {cases[i].level, cases[i].points};
		REQUIRE(exercise_mark(m, row3, &mk));
		ck_assert_int_eq(mk.verdict, MARK_WRONG);
		ck_assert_msg(mk.col == cases[i].col && mk.carried == cases[i].carried,
		              "level '%s' '%s': col %zu, carried %d", cases[i].level, cases[i].points,
		              mk.col, mk.carried);
		ck_assert_str_eq(mk.expected[0].text, "3");
		exercise_marker_free(m);
	}
}
END_TEST

/* A Bezier level's points that are not that level's points are wrong, not read as a level. */
START_TEST(bezier_points_shape)
{
	ExerciseTask t;
	exercise_generate(EXERCISE_BEZIER, 3, &t);
	static const struct {
		const char *level1;
		MarkVerdict verdict;
	} cases[] = {
		{"(19, 18) (17, 25.5) (8.25, 19.25) (25.25, 15.25) (8.75, 15)", MARK_RIGHT},
		{"(19;18) (17;25.5) (8.25;19.25) (25.25;15.25) (8.75;15)", MARK_WRONG},
		{"19 18 17 25.5 8.25 19.25 25.25 15.25 8.75 15", MARK_WRONG},
		{"(19, 18) (17, 25.5) (8.25, 19.25) (25.25, 15.25)", MARK_WRONG},
		{"(19, 18) (17, 25.5) (8.25, 19.25) (25.25, 15.25) (8.75, 15) (1, 1)", MARK_WRONG},
		{"(19, 18) (17, 25.5) (8.25, 19.25) (25.25, 15.25) (8.75)", MARK_WRONG},
		{"(19, 18) (17, 25.5) (8.25, 19.25) (25.25, 15.25) (8.75, 15) x", MARK_WRONG},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		ExerciseMarker *m = exercise_marker_new(&t);
		REQUIRE(m);
		Mark mk;
		const char *row0[2] = {"0", "(34, 27) (14, 15) (18, 29) (5, 16) (32, 15) (1, 15)"};
		const char *row1[2] = {"1", cases[i].level1};
		REQUIRE(exercise_mark(m, row0, &mk));
		ck_assert_int_eq(mk.verdict, MARK_RIGHT);
		REQUIRE(exercise_mark(m, row1, &mk));
		ck_assert_msg(mk.verdict == cases[i].verdict, "'%s': %d", cases[i].level1, mk.verdict);
		exercise_marker_free(m);
	}
}
END_TEST

/*
 * A pipeline task is marked over its two tables, the inputs' then the
 * vertices' after assembly: its given columns (the object point, the
 * colours, the piece, the vertex and where it came from) anything, a window
 * coordinate to two decimals right, an NDC one off wrong and named.
 * Seed 0: GL_TRIANGLES translate 1 4, ortho 0 4 -6 14, viewport (9, 3,
 * 193, 270): (0, 5) -> eye (1, 9) -> clip (-0.5, 0.5) -> window
 * (9 + 0.5 * 96.5, 3 + 1.5 * 135) = (57.25, 205.5), fragment (57, 205).
 */
START_TEST(pipeline_marked_over_both_tables)
{
	ExerciseTask t;
	exercise_generate(EXERCISE_PIPELINE, 0, &t);
	ExerciseMarker *m = exercise_marker_new(&t);
	REQUIRE(m);
	Trace *key = exercise_marker_key(m);
	REQUIRE(trace_rows(key) == 3 && key->next && trace_rows(key->next) == 3);
	REQUIRE(!strcmp(trace_header(key->next, 5), "window"));
	Mark mk;
	const char *in0[] = {"1", "", "(1, 9, 0, 1)", "(-0.5, 0.5, 0, 1)", "red"};
	REQUIRE(exercise_mark(m, in0, &mk));
	ck_assert_int_eq(mk.verdict, MARK_RIGHT);
	const char *in1[] = {"2", "(1, 0)", "(2, 4, 0, 1)", "(0, 0.5, 0, 1)", ""};
	REQUIRE(exercise_mark(m, in1, &mk));
	ck_assert_int_eq(mk.verdict, MARK_WRONG); /* eye (2, 4): x_c = 2 (2 - 0) / 4 - 1 = 0, y_c = 2 (4 + 6) / 20 - 1 = 0 */
	ck_assert_uint_eq(mk.col, 3);
	ck_assert_str_eq(mk.expected[3].text, "(0, 0, 0, 1)");
	REQUIRE(exercise_mark(m, NULL, &mk)); /* the third input missing */
	const char *out0[] = {"", "", "", "(-0.5, 0.5, 0, 1)", "(-0.5, 0.5, 0)", "(57.26, 205.5)",
	                      "(57, 205)", ""};
	REQUIRE(exercise_mark(m, out0, &mk));
	ck_assert_int_eq(mk.verdict, MARK_RIGHT);
	const char *out1[] = {"2", "", "", "(0, 0, 0, 1)", "(0, 0, 0)", "(105.5, 138)", "(105, 138)", ""};
	REQUIRE(exercise_mark(m, out1, &mk));
	ck_assert_msg(mk.verdict == MARK_RIGHT, "%s %s", mk.expected[5].text, mk.expected[6].text);
	const char *out2[] = {"1", "3", "input 3", "(-0.5, 0.6, 0, 1)", "(-0.5, 0.7, 0)",
	                      "(57.25, 232.5)", "(57, 232)", "(0, 0, 255)"};
	REQUIRE(exercise_mark(m, out2, &mk));
	ck_assert_int_eq(mk.verdict, MARK_WRONG); /* y_n = y_c / 1 = 0.6, not 0.7 */
	ck_assert_uint_eq(mk.col, 4);
	exercise_marker_free(m);
}
END_TEST

/*
 * A seed fill's stack the key cuts ("+N more") is right written whole,
 * and cut, for every row of a class's tasks (seeds 0-59 of both fills):
 * the whole stack worked here from the key's own pixels and depths (row
 * k's pixel over the stack of the last row before it one frame less
 * deep, its parent), of which the key's cut text is the top four frames
 * and "+N more".  The whole stack with its bottom frame wrong is wrong,
 * and the marking gives the whole stack beside the cut one.
 */
START_TEST(fill_stack_whole_or_cut)
{
	int cut_rows = 0;
	for (int a = EXERCISE_FLOOD_FILL; a <= EXERCISE_BOUNDARY_FILL; a++)
		for (int seed = 0; seed < 60; seed++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, (uint64_t)seed, &t);
			Trace *key;
			ExerciseMarker *m = marker_and_key(&t, &key), *bad = exercise_marker_new(&t);
			REQUIRE(bad);
			int64_t n = trace_rows(key);
			static char whole[EXERCISE_MAX_ROWS + 1][TRACE_CELL_MAX];
			int depth[EXERCISE_MAX_ROWS + 1];
			REQUIRE(n <= EXERCISE_MAX_ROWS + 1);
			for (int64_t k = 0; k < n; k++) {
				Row row;
				key_row(key, k, &row);
				depth[k] = atoi(row.c[3].text);
				int64_t parent = k - 1;
				while (parent >= 0 && depth[parent] != depth[k] - 1)
					parent--;
				int len = snprintf(whole[k], sizeof whole[k], "(%d, %d)%s%s", atoi(row.c[1].text),
				                   atoi(row.c[2].text), parent >= 0 ? " " : "",
				                   parent >= 0 ? whole[parent] : "");
				REQUIRE(len > 0 && (size_t)len < sizeof whole[k]);
				/* The key's cut text: the top four frames, "+N more". */
				char cut[TRACE_CELL_MAX] = "";
				const char *p = whole[k];
				for (int f = 0; f < 4 && *p; f++) {
					const char *end = strchr(p, ')') + 1;
					snprintf(cut + strlen(cut), sizeof cut - strlen(cut), "%s%.*s", f ? " " : "",
					         (int)(end - p), p);
					p = *end ? end + 1 : end;
				}
				if (depth[k] > 4)
					snprintf(cut + strlen(cut), sizeof cut - strlen(cut), " +%d more", depth[k] - 4);
				ck_assert_str_eq(row.c[4].text, cut);
				bool is_cut = depth[k] > 4;
				cut_rows += is_cut;
				Mark mk;
				/* A cut stack written cut at odd rows, whole at even ones. */
				row.texts[4] = is_cut && k % 2 ? row.c[4].text : whole[k];
				REQUIRE(exercise_mark(m, row.texts, &mk));
				ck_assert_msg(mk.verdict == MARK_RIGHT && mk.cut == is_cut, "%s %d row %lld: %s",
				              exercise_name((ExerciseAlgo)a), seed, (long long)k, whole[k]);
				/* The bottom frame, the seed, one off in x. */
				char wrong[TRACE_CELL_MAX];
				snprintf(wrong, sizeof wrong, "%s", whole[k]);
				char *last = strrchr(wrong, '(');
				snprintf(last, sizeof wrong - (size_t)(last - wrong), "(%d, %d)", t.x0 + 1, t.y0);
				row.texts[4] = wrong;
				REQUIRE(exercise_mark(bad, row.texts, &mk));
				ck_assert_int_eq(mk.verdict, MARK_WRONG);
				ck_assert_uint_eq(mk.col, 4);
				if (is_cut)
					ck_assert_str_eq(mk.other[4].text, whole[k]);
			}
			marker_and_key_free(m, key);
			exercise_marker_free(bad);
		}
	ck_assert_int_ge(cut_rows, 100);
}
END_TEST

/*
 * A key's "-" (none: a span fill's direction at a fill, a clip's
 * boundary at a verdict, Koch's dimension at depth 0, an edge entering
 * at no scan line) is right blank, for every algorithm's tasks of seeds
 * 0-19: each key row with its "-" cells empty, or blanks, is right.  A
 * blank where the key has a word is wrong.
 */
START_TEST(dash_right_blank)
{
	int dashes[EXERCISE_ALGO_COUNT] = {0};
	for (int a = 0; a < EXERCISE_ALGO_COUNT; a++)
		for (int seed = 0; seed < 20; seed++) {
			ExerciseTask t;
			exercise_generate((ExerciseAlgo)a, (uint64_t)seed, &t);
			ExerciseMarker *m = exercise_marker_new(&t);
			REQUIRE(m);
			for (Trace *key = exercise_marker_key(m); key; key = key->next)
				for (int64_t k = 0; k < trace_rows(key); k++) {
					Row row;
					key_row(key, k, &row);
					for (size_t i = 0; i < trace_cols(key); i++)
						if (!strcmp(row.c[i].text, "-")) {
							row.texts[i] = dashes[a] % 2 ? " " : "";
							dashes[a]++;
						}
					Mark mk;
					REQUIRE(exercise_mark(m, row.texts, &mk));
					ck_assert_msg(mk.verdict != MARK_WRONG, "%s %d row %lld: col %zu",
					              exercise_name((ExerciseAlgo)a), seed, (long long)k, mk.col);
				}
			exercise_marker_free(m);
		}
	ck_assert_int_gt(dashes[EXERCISE_SPAN_FLOOD_FILL], 0);
	ck_assert_int_gt(dashes[EXERCISE_COHEN_SUTHERLAND], 0);
	ck_assert_int_gt(dashes[EXERCISE_SCANLINE], 0);
	/* Span fill, seed 2: step 0 pushes line 5 down; its direction blank is wrong. */
	ExerciseTask t;
	exercise_generate(EXERCISE_SPAN_FLOOD_FILL, 2, &t);
	Trace *key;
	ExerciseMarker *m = marker_and_key(&t, &key);
	Row row;
	key_row(key, 0, &row);
	ck_assert_str_eq(row.c[5].text, "down");
	row.texts[5] = "";
	Mark mk;
	REQUIRE(exercise_mark(m, row.texts, &mk));
	ck_assert_int_eq(mk.verdict, MARK_WRONG);
	ck_assert_uint_eq(mk.col, 5);
	marker_and_key_free(m, key);
}
END_TEST

/*
 * Liang-Barsky's boundary by any of its names: the word, the line as
 * textbooks write it (x = xmin, Hearn and Baker's xwmin) or with the
 * window's value, or both, case, blanks and underscores aside; another
 * boundary's name, or a line of the wrong axis or end, is wrong.  Seed 3:
 * the window x 19..49, y 12..30, the boundaries left, right, bottom, top.
 */
START_TEST(liang_barsky_boundary_names)
{
	ExerciseTask t;
	exercise_generate(EXERCISE_LIANG_BARSKY, 3, &t);
	REQUIRE(t.xmin == 19 && t.xmax == 49 && t.ymin == 12 && t.ymax == 30);
	static const struct {
		int64_t k;
		const char *name;
		MarkVerdict verdict;
	} cases[] = {
		{0, "left", MARK_RIGHT},           {0, "LEFT ", MARK_RIGHT},
		{0, "x = xmin", MARK_RIGHT},       {0, "X=X_MIN", MARK_RIGHT},
		{0, "x = xwmin", MARK_RIGHT},      {0, "x = 19", MARK_RIGHT},
		{0, "left x = xmin", MARK_RIGHT},  {0, "Left: x = 19", MARK_RIGHT},
		{0, "left (x = xw_min)", MARK_RIGHT},
		{1, "right", MARK_RIGHT},          {1, "x = xmax", MARK_RIGHT},
		{1, "x = 49", MARK_RIGHT},         {2, "y = ymin", MARK_RIGHT},
		{2, "bottom y = 12", MARK_RIGHT},  {3, "Top", MARK_RIGHT},
		{3, "y = yw max", MARK_RIGHT},     {3, "y = 30", MARK_RIGHT},
		{0, "right", MARK_WRONG},          {0, "x = xmax", MARK_WRONG},
		{0, "x = 49", MARK_WRONG},         {0, "y = xmin", MARK_WRONG},
		{0, "xmin", MARK_WRONG},           {0, "left x = xmax", MARK_WRONG},
		{0, "right x = xmin", MARK_WRONG}, {0, "x = 19.5", MARK_WRONG},
		{0, "", MARK_WRONG},               {2, "y = ymax", MARK_WRONG},
		{3, "top y = 12", MARK_WRONG},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		Trace *key;
		ExerciseMarker *m = marker_and_key(&t, &key);
		Mark mk;
		Row row;
		for (int64_t k = 0; k <= cases[i].k; k++) {
			key_row(key, k, &row);
			if (k == cases[i].k)
				row.texts[1] = cases[i].name;
			REQUIRE(exercise_mark(m, row.texts, &mk));
		}
		ck_assert_msg(mk.verdict == cases[i].verdict && (mk.verdict == MARK_RIGHT || mk.col == 1),
		              "row %lld '%s': verdict %d, col %zu", (long long)cases[i].k, cases[i].name,
		              mk.verdict, mk.col);
		marker_and_key_free(m, key);
	}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("exercise");
	TCase *g = tcase_create("generate");
	tcase_add_test(g, prng_is_splitmix64);
	tcase_add_test(g, prng_range_bounds);
	tcase_add_test(g, seed_table);
	tcase_add_test(g, tasks_sized_and_varied);
	tcase_add_test(g, other_tasks_varied);
	tcase_add_test(g, fill_seed_table);
	tcase_add_test(g, fill_tasks_varied);
	tcase_add_test(g, statement_says_walk_start);
	tcase_add_test(g, koch_lengths_whole);
	suite_add_tcase(s, g);
	TCase *k = tcase_create("mark");
	tcase_add_test(k, cells_match);
	tcase_add_test(k, spans_match);
	tcase_add_test(k, key_is_right_and_a_change_is_wrong);
	tcase_add_test(k, bresenham_tie_either_way);
	tcase_add_test(k, bresenham_missing_row_follows_key);
	tcase_add_test(k, dda_tie_either_way);
	tcase_add_test(k, circle_tie_either_way);
	tcase_add_test(k, circle_tie_only_the_two);
	tcase_add_test(k, outcodes_four_bits);
	tcase_add_test(k, bezier_rounded_every_level_right);
	tcase_add_test(k, bezier_slip_wrong_there_only);
	tcase_add_test(k, bezier_points_shape);
	tcase_add_test(k, bezier_wrong_level_number_not_carried);
	tcase_add_test(k, pipeline_marked_over_both_tables);
	tcase_add_test(k, fill_stack_whole_or_cut);
	tcase_add_test(k, dash_right_blank);
	tcase_add_test(k, liang_barsky_boundary_names);
	suite_add_tcase(s, k);
	return s;
}
