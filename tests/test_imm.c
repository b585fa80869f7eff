#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/imm.h"
#include "testutil.h"

/* Writes the pieces of n vertices of p as a string like "012 213". */
static void groups(ImmPrim p, size_t n, char *out)
{
	ImmPiece pc[32];
	size_t k = imm_assemble(p, n, pc, 32);
	out[0] = 0;
	for (size_t i = 0; i < k; i++) {
		if (i)
			strcat(out, " ");
		if (pc[i].count == 0)
			strcat(out, "all");
		for (unsigned j = 0; j < pc[i].count; j++) {
			char d[4] = {(char)('0' + pc[i].idx[j]), 0};
			strcat(out, d);
		}
	}
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Each type groups vertices as OpenGL's specification says. */
START_TEST(grouping_follows_opengl)
{
	static const struct {
		ImmPrim p;
		size_t n;
		const char *want;
	} cases[] = {
		{IMM_POINTS, 3, "0 1 2"},
		{IMM_LINES, 5, "01 23"},
		{IMM_LINE_STRIP, 4, "01 12 23"},
		{IMM_LINE_LOOP, 4, "01 12 23 30"},
		{IMM_LINE_LOOP, 2, "01 10"}, /* the closing segment even so (the spec's v_n to v_1; Mesa draws it) */
		{IMM_LINE_LOOP, 1, ""},
		{IMM_TRIANGLES, 7, "012 345"},
		{IMM_TRIANGLE_STRIP, 6, "012 213 234 435"},
		{IMM_TRIANGLE_FAN, 6, "012 023 034 045"},
		{IMM_QUADS, 9, "0123 4567"},
		{IMM_QUAD_STRIP, 7, "0132 2354"},
		{IMM_POLYGON, 5, "all"},
		{IMM_POLYGON, 2, ""},
		{IMM_TRIANGLES, 2, ""},
		{IMM_QUAD_STRIP, 3, ""},
	};
	char got[256];
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		groups(cases[i].p, cases[i].n, got);
		ck_assert_msg(strcmp(got, cases[i].want) == 0, "%s with %zu vertices: '%s', want '%s'",
		              imm_prim_name(cases[i].p), cases[i].n, got, cases[i].want);
	}
}
END_TEST

/* Triangle strips keep one winding: every triangle has the same orientation. */
START_TEST(strip_winding_consistent)
{
	PointF v[8];
	for (int i = 0; i < 8; i++)
		v[i] = (PointF){i, i % 2};
	ImmPiece pc[8];
	size_t k = imm_assemble(IMM_TRIANGLE_STRIP, 8, pc, 8);
	ck_assert_uint_eq(k, 6);
	double first = 0;
	for (size_t i = 0; i < k; i++) {
		PointF a = v[pc[i].idx[0]], b = v[pc[i].idx[1]], c = v[pc[i].idx[2]];
		double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
		if (i == 0)
			first = cross;
		ck_assert(cross != 0 && (cross > 0) == (first > 0));
	}
}
END_TEST

/*
 * A triangle strip's triangles, each drawn alone, light every pixel at most
 * once (shared edges), and together exactly what the strip lights.
 */
START_TEST(strip_pieces_share_edges)
{
	enum { W = 90, H = 40, N = 9 };
	Canvas c;
	canvas_new(&c, W, H);
	Imm g;
	imm_init(&g, &c);
	PointF v[N];
	for (int i = 0; i < N; i++)
		v[i] = (PointF){3 + i * 10.3, i % 2 ? 35.6 : 4.2 + i};
	int *count = calloc(W * H, sizeof *count);
	ImmPiece pc[N];
	size_t k = imm_assemble(IMM_TRIANGLE_STRIP, N, pc, N);
	for (size_t t = 0; t < k; t++) {
		canvas_clear(&c, 0);
		imm_begin(&g, IMM_TRIANGLES);
		for (int j = 0; j < 3; j++)
			imm_vertex(&g, v[pc[t].idx[j]].x, v[pc[t].idx[j]].y);
		imm_end(&g);
		for (int i = 0; i < W * H; i++)
			count[i] += c.pixels[i] != 0;
	}
	canvas_clear(&c, 0);
	imm_begin(&g, IMM_TRIANGLE_STRIP);
	for (int i = 0; i < N; i++)
		imm_vertex(&g, v[i].x, v[i].y);
	imm_end(&g);
	for (int i = 0; i < W * H; i++) {
		ck_assert_int_le(count[i], 1);
		ck_assert_int_eq(count[i], c.pixels[i] != 0);
	}
	free(count);
	imm_free(&g);
	canvas_free(&c);
}
END_TEST

/* push/pop restore the matrix; translate then the inverse is the identity. */
START_TEST(matrix_stack_identities)
{
	Canvas c;
	canvas_new(&c, 10, 10);
	Imm g;
	imm_init(&g, &c);
	imm_rotate(&g, 30);
	Mat3 before = imm_top(&g);
	imm_push(&g);
	imm_translate(&g, 5, 7);
	imm_scale(&g, 2, 3);
	imm_scale(&g, 0.5, 1.0 / 3);
	imm_translate(&g, -5, -7);
	ck_assert(xf_near(imm_top(&g), before, 1e-12));
	imm_rotate(&g, 45);
	imm_pop(&g);
	ck_assert(xf_near(imm_top(&g), before, 0));
	imm_load_identity(&g);
	ck_assert(xf_near(imm_top(&g), xf_identity(), 0));
	ck_assert_int_eq(imm_error(&g), IMM_OK);
	imm_free(&g);
	canvas_free(&c);
}
END_TEST

/* Overflow, underflow and vertices outside begin/end are reported, once. */
START_TEST(misuse_reported)
{
	Canvas c;
	canvas_new(&c, 10, 10);
	Imm g;
	imm_init(&g, &c);
	imm_pop(&g);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_STACK_UNDERFLOW);
	ck_assert_int_eq(imm_error(&g), IMM_OK);
	for (int i = 0; i < IMM_STACK_DEPTH + 3; i++)
		imm_push(&g);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_STACK_OVERFLOW);
	imm_vertex(&g, 1, 1);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_NOT_IN_BEGIN);
	imm_begin(&g, IMM_POINTS);
	imm_begin(&g, IMM_POINTS);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_IN_BEGIN);
	imm_end(&g);
	imm_end(&g);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_NOT_IN_BEGIN);
	imm_free(&g);
	canvas_free(&c);
}
END_TEST

/* gluOrtho2D-style mapping: corners of the world go to the canvas corners. */
START_TEST(ortho_maps_corners)
{
	Canvas c;
	canvas_new(&c, 200, 100);
	Imm g;
	imm_init(&g, &c);
	imm_ortho(&g, -10, 10, -5, 5);
	Point tl = imm_project(&g, -10, 5), br = imm_project(&g, 10, -5), o = imm_project(&g, 0, 0);
	ck_assert(tl.x == 0 && tl.y == 0);
	ck_assert(br.x == 200 && br.y == 100);
	ck_assert(o.x == 100 && o.y == 50);
	imm_ortho(&g, 0, 0, 0, 1);
	ck_assert_int_eq(imm_error(&g), IMM_ERR_BAD_VALUE);
	imm_free(&g);
	canvas_free(&c);
}
END_TEST

/*
 * Filled polygons through the matrix stack give the picture worked out by
 * hand.  A: translate(1, 1) scale(2, 1) of (0,0) (4,0) (2,5.6) is the
 * triangle (1,1) (9,1) (5,6.6), rounded to the nearest pixels (5,7) for
 * the apex; its left edge is x = 1 + (y - 1) 2/3, its
 * right edge x = 9 - (y - 1) 2/3, and scan line y fills ceil(xl) ..
 * ceil(xr) - 1: 1..8, 2..8, 3..7, 3..6, 4..6, 5..5 for y = 1..6, nothing
 * at y = 7 (the apex, a maximum).  B: translate(14, 2) rotate(90) maps
 * (x, y) to (14 - y, 2 + x): the rectangle (0,0) (3,0) (3,2) (0,2) becomes
 * [12, 14) x [2, 5).
 */
START_TEST(polygons_match_hand_picture)
{
	static const char *const want_rows[] = {
		"................",
		".AAAAAAAA.......",
		"..AAAAAAA...BB..",
		"...AAAAA....BB..",
		"...AAAA.....BB..",
		"....AAA.........",
		".....A..........",
		"................",
		"................",
	};
	uint32_t legend[256] = {0};
	legend['A'] = 0x11aa11;
	legend['B'] = 0x2222ee;
	Canvas c, want;
	canvas_new(&c, 16, 9);
	canvas_new(&want, 16, 9);
	canvas_clear(&c, 0);
	canvas_from_grid(&want, want_rows, legend);
	Imm g;
	imm_init(&g, &c);
	imm_translate(&g, 1, 1);
	imm_scale(&g, 2, 1);
	imm_color(&g, legend['A']);
	imm_begin(&g, IMM_POLYGON);
	imm_vertex(&g, 0, 0);
	imm_vertex(&g, 4, 0);
	imm_vertex(&g, 2, 5.6);
	imm_end(&g);
	imm_load_identity(&g);
	imm_translate(&g, 14, 2);
	imm_rotate(&g, 90);
	imm_color(&g, legend['B']);
	imm_begin(&g, IMM_POLYGON);
	imm_vertex(&g, 0, 0);
	imm_vertex(&g, 3, 0);
	imm_vertex(&g, 3, 2);
	imm_vertex(&g, 0, 2);
	imm_end(&g);
	ck_assert_int_eq(imm_error(&g), IMM_OK);
	for (int y = 0; y < 9; y++)
		if (memcmp(c.pixels + y * c.stride, want.pixels + y * want.stride, 16 * 4) != 0)
			for (int x = 0; x < 16; x++)
				ck_assert_msg(c.pixels[y * c.stride + x] == want.pixels[y * want.stride + x],
				              "first difference at (%d,%d): %06x, expected %06x", x, y,
				              c.pixels[y * c.stride + x], want.pixels[y * want.stride + x]);
	imm_free(&g);
	canvas_free(&c);
	canvas_free(&want);
}
END_TEST

/* Flat shading: each triangle takes its last vertex's colour. */
START_TEST(provoking_vertex_colour)
{
	Canvas c;
	canvas_new(&c, 40, 20);
	Imm g;
	imm_init(&g, &c);
	imm_begin(&g, IMM_TRIANGLES);
	uint32_t cols[] = {1, 2, 3, 4, 5, 6};
	PointF v[] = {{0, 0}, {19, 0}, {0, 19}, {20, 0}, {39, 0}, {20, 19}};
	for (int i = 0; i < 6; i++) {
		imm_color(&g, cols[i]);
		imm_vertex(&g, v[i].x, v[i].y);
	}
	imm_end(&g);
	ck_assert_uint_eq(c.pixels[2 * 40 + 2], 3);
	ck_assert_uint_eq(c.pixels[2 * 40 + 22], 6);
	imm_free(&g);
	canvas_free(&c);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("imm");
	TCase *t = tcase_create("assembly");
	tcase_add_test(t, grouping_follows_opengl);
	tcase_add_test(t, strip_winding_consistent);
	tcase_add_test(t, strip_pieces_share_edges);
	suite_add_tcase(s, t);
	t = tcase_create("matrices");
	tcase_add_test(t, matrix_stack_identities);
	tcase_add_test(t, misuse_reported);
	tcase_add_test(t, ortho_maps_corners);
	suite_add_tcase(s, t);
	t = tcase_create("raster");
	tcase_add_test(t, polygons_match_hand_picture);
	tcase_add_test(t, provoking_vertex_colour);
	suite_add_tcase(s, t);
	return s;
}
