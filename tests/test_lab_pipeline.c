/*
 * The Primitives lab's rasterization state, clip planes, pipeline view and
 * typed matrix steps, driven headless: pixels against the core's stated
 * rules (raster.h), the stage tables against `cglab --trace pipeline`.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/trace_export.h"
#include "cglab/raster.h"
#include "labs/primitives/matstack.h"
#include "labs/primitives/pipeview.h"
#include "ui/theme.h"
#include "labutil.h"

enum { W = LAB_W, H = LAB_H - THEME_STATUS_H }; /* the lab's canvas */

static uint32_t at(const Canvas *c, int x, int y)
{
	return c->pixels[(size_t)y * (size_t)c->stride + (size_t)x];
}

/* The draw view's triangle (100, 100), (300, 100), (200, 300), then more of a script. */
static const char triangle[] = "key g\nclick 1 100 100\nclick 1 300 100\nclick 1 200 300\n";

static App *run(const char *before, const char *after, Canvas *c)
{
	char script[1024];
	snprintf(script, sizeof script, "%s%s", before, after);
	return lab_run("primitives", script, c);
}

/* Vertex i clicked at canvas pixel (x, y): its centre, in window coordinates (raster.h's map). */
static RasterVertex vtx(int x, int y, int i)
{
	PointF w = raster_window_point(H, x, y);
	return raster_vertex(w.x, w.y, theme_palette[i]);
}

/* Whether every component of a and b differs by at most tol. */
static bool near_color(uint32_t a, uint32_t b, int tol)
{
	for (int sh = 0; sh <= 16; sh += 8)
		if (abs((int)((a >> sh) & 255) - (int)((b >> sh) & 255)) > tol)
			return false;
	return true;
}

/* Compares c with want over r, each component within tol; names the first difference. */
static bool near_in(const Canvas *c, const Canvas *want, Rect r, int tol)
{
	for (int y = r.y0; y < r.y1; y++)
		for (int x = r.x0; x < r.x1; x++)
			if (!near_color(at(c, x, y), at(want, x, y), tol)) {
				fprintf(stderr, "pixel (%d, %d) is %06x, the rule gives %06x\n", x, y, at(c, x, y),
				        at(want, x, y));
				return false;
			}
	return true;
}

static bool same_in(const Canvas *c, const Canvas *want, Rect r) { return near_in(c, want, r, 0); }

/* An oracle canvas: the lab's background with one primitive by raster.h's rules. */
static void oracle(Canvas *o, const RasterState *rs, const RasterVertex *v, size_t n)
{
	ck_assert(canvas_new(o, W, H));
	canvas_clear(o, THEME_BG);
	RasterSink sink = raster_canvas_sink(o);
	int64_t counter = 0;
	if (n == 2)
		raster_line(rs, &sink, &counter, &v[0], &v[1], theme_palette[1]);
	else
		raster_polygon(rs, &sink, v, n, theme_palette[n - 1]);
}

/* The triangle's inside, away from its edges (drawn over in the text colour) and labels. */
static const Rect inside = {170, 130, 230, 200};

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/*
 * s (glShadeModel(GL_SMOOTH)): the triangle's pixels are raster.h's
 * barycentric colours, within one unit: the lab's window coordinates come
 * through glOrtho and the viewport in floating point, the oracle's straight
 * from the pixel centres, so a colour exactly midway between two units may
 * round either way.
 */
START_TEST(smooth_is_barycentric)
{
	Canvas c, o;
	App *a = run(triangle, "key s\n", &c);
	RasterState rs;
	raster_defaults(&rs);
	rs.shade = RASTER_SMOOTH;
	RasterVertex v[3] = {vtx(100, 100, 0), vtx(300, 100, 1), vtx(200, 300, 2)};
	oracle(&o, &rs, v, 3);
	ck_assert(near_in(&c, &o, inside, 1));
	ck_assert_uint_ne(at(&c, 200, 150), theme_palette[2]); /* not the flat colour */
	app_free(a);
	canvas_free(&c);
	canvas_free(&o);
}
END_TEST

/* s again is flat again: the provoking vertex's (v2's) colour everywhere inside. */
START_TEST(flat_is_the_provoking_colour)
{
	Canvas c;
	App *a = run(triangle, "key s\nkey s\n", &c);
	ck_assert_int_eq(count_color(&c, inside, theme_palette[2]),
	                 (inside.x1 - inside.x0) * (inside.y1 - inside.y0));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/*
 * p three times from the lab's 5: glPointSize(8).  The click is the centre
 * of pixel (200, 200), window (200.5, H - 200.5); an even size centres the
 * square on the corner (floor(x_w + 1/2), floor(y_w + 1/2)) = (201, H - 200),
 * the clicked pixel's upper right, and lights the 8 x 8 fragments whose
 * centres lie within 4 of it: canvas columns 197..204, rows 196..203.
 */
START_TEST(point_size_square)
{
	Canvas c;
	App *a = lab_run("primitives", "key g\nclick 1 200 200\nkey 1\nkey p\nkey p\nkey p\n", &c);
	Rect sq = {197, 196, 205, 204};
	/* The square's border in, the ring round it out (the vertex's marker covers its middle). */
	for (int y = sq.y0 - 1; y <= sq.y1; y++)
		for (int x = sq.x0 - 1; x <= sq.x1; x++) {
			bool border = x == sq.x0 || x == sq.x1 - 1 || y == sq.y0 || y == sq.y1 - 1;
			bool ring = x == sq.x0 - 1 || x == sq.x1 || y == sq.y0 - 1 || y == sq.y1;
			if (ring)
				ck_assert_msg(at(&c, x, y) == THEME_BG, "(%d, %d) outside", x, y);
			else if (border)
				ck_assert_msg(at(&c, x, y) == theme_palette[0], "(%d, %d) inside", x, y);
		}
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* The horizontal line (100, 200) - (300, 200) of a GL_LINES pair, then a script. */
static const char hline[] = "key g\nclick 1 100 200\nclick 1 300 200\nkey 2\n";

/* l twice: glLineWidth(3), each pixel a column from -1 to +1 (raster.h). */
START_TEST(line_width_columns)
{
	Canvas c;
	App *a = run(hline, "key l\nkey l\n", &c);
	for (int x = 140; x < 260; x++) {
		for (int dy = -1; dy <= 1; dy++)
			ck_assert_uint_eq(at(&c, x, 200 + dy), theme_palette[1]);
		ck_assert_uint_eq(at(&c, x, 198), THEME_BG);
		ck_assert_uint_eq(at(&c, x, 202), THEME_BG);
	}
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* k: glLineStipple(1, 0xAAAA), step s drawn iff bit s of the pattern is set: odd steps. */
START_TEST(line_stipple_dotted)
{
	Canvas c;
	App *a = run(hline, "key k\n", &c);
	for (int x = 140; x < 260; x++)
		ck_assert_uint_eq(at(&c, x, 200), (0xaaaa >> ((x - 100) % 16)) & 1 ? theme_palette[1] : THEME_BG);
	app_free(a);
	canvas_free(&c);
}
END_TEST

/*
 * b: glPolygonStipple with the lab's checkerboard of 4x4 squares (rows
 * 0xF0F0F0F0 and 0x0F0F0F0F in turn every 4 rows): fragment (x, y) is kept
 * iff bit 31 - x mod 32 of row y mod 32 is set, y the window row (canvas
 * row H - 1 - y).
 */
START_TEST(polygon_stipple_kept_by_pattern)
{
	Canvas c;
	App *a = run(triangle, "key b\n", &c);
	for (int y = inside.y0; y < inside.y1; y++)
		for (int x = inside.x0; x < inside.x1; x++) {
			int wy = H - 1 - y;
			uint32_t row = (wy % 32 / 4) % 2 ? 0x0f0f0f0fu : 0xf0f0f0f0u;
			bool kept = (row >> (31 - x % 32)) & 1;
			ck_assert_uint_eq(at(&c, x, y), kept ? theme_palette[2] : THEME_BG);
		}
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* w once and twice: glPolygonMode LINE draws the edges only, POINT the vertices only. */
START_TEST(polygon_modes)
{
	Canvas c;
	App *a = run(triangle, "key w\n", &c);
	ck_assert_uint_eq(at(&c, 200, 100), theme_palette[2]); /* the top edge, flat */
	ck_assert_int_eq(count_color(&c, inside, THEME_BG), (inside.x1 - inside.x0) * (inside.y1 - inside.y0));
	app_free(a);
	canvas_free(&c);
	a = run(triangle, "key w\nkey w\n", &c);
	ck_assert_uint_eq(at(&c, 200, 100), THEME_BG);
	ck_assert_uint_ne(at(&c, 98, 102), THEME_BG); /* v0's 5x5 point */
	ck_assert_int_eq(count_color(&c, inside, THEME_BG), (inside.x1 - inside.x0) * (inside.y1 - inside.y0));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* a: GL_LINE_SMOOTH, Wu's coverages blended over the background, as raster.h states. */
START_TEST(antialiased_line_is_wu)
{
	Canvas c, o;
	App *a = lab_run("primitives", "key g\nclick 1 100 100\nclick 1 300 150\nkey 2\nkey a\n", &c);
	RasterState rs;
	raster_defaults(&rs);
	rs.line_smooth = true;
	RasterVertex v[2] = {vtx(100, 100, 0), vtx(300, 150, 1)};
	oracle(&o, &rs, v, 2);
	Rect r = {140, 90, 260, 160};
	ck_assert(same_in(&c, &o, r));
	long blended = 0;
	for (int y = r.y0; y < r.y1; y++)
		for (int x = r.x0; x < r.x1; x++)
			blended += at(&c, x, y) != THEME_BG && at(&c, x, y) != theme_palette[1];
	ck_assert_int_gt(blended, 100);
	app_free(a);
	canvas_free(&c);
	canvas_free(&o);
}
END_TEST

/*
 * c: the first clip plane keeps x_ndc >= -0.6, x >= 0.2 w = 128 pixels in
 * the draw view; dragging both its handles to x = 200 moves the cut, and
 * Undo twice puts it back.
 */
START_TEST(clip_plane_cuts_and_drags)
{
	Canvas c;
	App *a = run(triangle, "key c\n", &c);
	ck_assert_uint_eq(at(&c, 124, 105), THEME_BG);
	ck_assert_uint_eq(at(&c, 140, 105), theme_palette[2]);
	app_free(a);
	canvas_free(&c);
	/* The handles: NDC (-0.6, 0.8) and (-0.6, -0.8), pixels (128, 46) and (128, 418). */
	static const char drag[] = "key c\npress 1 128 46\nmotion 200 46\nrelease 1 200 46\n"
	                           "press 1 128 418\nmotion 200 418\nrelease 1 200 418\n";
	a = run(triangle, drag, &c);
	ck_assert_uint_eq(at(&c, 160, 105), THEME_BG);
	ck_assert_uint_eq(at(&c, 210, 105), theme_palette[2]);
	app_free(a);
	canvas_free(&c);
	char undone[512];
	snprintf(undone, sizeof undone, "%skey BackSpace\nkey BackSpace\n", drag);
	a = run(triangle, undone, &c);
	ck_assert_uint_eq(at(&c, 124, 105), THEME_BG);
	ck_assert_uint_eq(at(&c, 160, 105), theme_palette[2]);
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* A seventh plane is refused, saying why, in the draw view's caption; six are kept. */
START_TEST(seventh_plane_refused)
{
	Canvas c;
	App *a = lab_run("primitives", "key g\nkey c\nkey c\nkey c\nkey c\nkey c\nkey c\nkey c\n", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "6 planes") != NULL, "%s", st);
	ck_assert(text_shown(&c, THEME_CAPTION_X, THEME_CAPTION_Y + FONT_CELL_H,
	                     "glClipPlane: there are six clip planes already", THEME_ERROR));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* The lab's menu row labelled label, applied to its state. */
static void choose(void *st, const char *label)
{
	for (size_t i = 0; i < lab_primitives.menu_len; i++)
		if (lab_primitives.menu[i].label && !strcmp(lab_primitives.menu[i].label, label)) {
			choice_apply(&lab_primitives.menu[i], st);
			return;
		}
	ck_abort_msg("no menu item '%s'", label);
}

/* The value of a note "NAME (a, b, c, d)" or "NAME: a x + b y + c z + d >= 0" as words. */
static void note_words(const char *notes, const char *name, char *out, size_t len)
{
	const char *p = strstr(notes, name);
	ck_assert_msg(p != NULL, "no note '%s' in\n%s", name, notes);
	p += strlen(name);
	size_t n = 0;
	for (; *p && *p != '\n' && *p != ')' && *p != '>' && n + 1 < len; p++) {
		if (*p == '(' || *p == ',' || *p == ':' || *p == '+')
			continue;
		if ((*p == 'x' || *p == 'y' || *p == 'z') && (p[1] == ' ' || p[1] == '\0'))
			continue;
		out[n++] = *p;
	}
	out[n] = 0;
}

/*
 * The pipeline view's tables are `cglab --trace pipeline`'s for the same
 * input: the user's smooth triangle cut by a clip plane, with the viewport
 * and the plane as the view's notes state them.
 */
START_TEST(stage_tables_are_the_trace)
{
	void *st = lab_primitives.create(W, H);
	ck_assert_ptr_nonnull(st);
	choose(st, "Gallery");
	ck_assert(lab_primitives.press(st, 100, 100));
	ck_assert(lab_primitives.press(st, 300, 100));
	ck_assert(lab_primitives.press(st, 200, 300));
	choose(st, "glShadeModel(GL_SMOOTH)");
	choose(st, "Add glClipPlane");
	choose(st, "Pipeline view");
	ck_assert_int_eq(lab_primitives.steps->count(st), PIPE_STAGES - 1);
	/* The run's first table is the steps, one row a stage; the trace's tables follow it. */
	Trace *steps = lab_primitives.steps->trace(st);
	ck_assert_ptr_nonnull(steps);
	ck_assert_int_eq(trace_rows(steps), PIPE_STAGES - 1);
	Trace *t = steps->next;
	ck_assert_ptr_nonnull(t);
	TraceCell cells[TRACE_MAX_COLS];
	ck_assert(trace_row(steps, STAGE_CLIPPED - 1, cells));
	ck_assert_str_eq(cells[1].text, pipeview_stage_name(STAGE_CLIPPED));
	ck_assert_str_eq(cells[2].text, "clipped vertices");
	ck_assert_int_eq(strtoll(cells[3].text, NULL, 10), trace_rows(t->next));
	ck_assert(trace_row(steps, STAGE_FRAGMENTS - 1, cells));
	ck_assert_int_eq(strtoll(cells[3].text, NULL, 10), trace_rows(t->next->next));
	ck_assert(trace_rows(t->next->next) > 100);
	char vp[128], plane[256];
	note_words(t->notes, "viewport", vp, sizeof vp);
	note_words(t->notes, "clip plane 1", plane, sizeof plane);
	const char *tmp = getenv("TMPDIR");
	ck_assert_msg(tmp != NULL, "TMPDIR (the harness's private directory) is not set");
	char lab[512], cli[512];
	snprintf(lab, sizeof lab, "%s/lab.txt", tmp);
	snprintf(cli, sizeof cli, "%s/trace.txt", tmp);
	FILE *f = fopen(lab, "w");
	ck_assert_ptr_nonnull(f);
	ck_assert(trace_write(f, t, TRACE_TEXT, &(TraceLimits){TRACE_DEFAULT_MAX_ROWS, NULL, NULL}, NULL) == TRACE_WRITTEN);
	ck_assert_int_eq(fclose(f), 0);
	char cmd[4096];
	snprintf(cmd, sizeof cmd,
	         "\"$CGLAB\" --trace pipeline GL_TRIANGLES smooth point-size 5 ortho 0 %d %d 0 viewport %s "
	         "plane %s -- 100.5 100.5 %06x 300.5 100.5 %06x 200.5 300.5 %06x -o '%s' && diff '%s' '%s' >&2", W, H,
	         vp, plane, theme_palette[0], theme_palette[1], theme_palette[2], cli, lab, cli);
	int status = system(cmd);
	remove(lab);
	remove(cli);
	ck_assert_msg(status == 0, "the lab's tables differ from those of: %s", cmd);
	/* Each stage shows its table of that trace: the clipped stage the second. */
	ck_assert_ptr_eq(pipeview_table(t, STAGE_CLIPPED), t->next);
	ck_assert_ptr_eq(pipeview_table(t, STAGE_FRAGMENTS), t->next->next);
	trace_free(steps);
	lab_primitives.destroy(st);
}
END_TEST

/* Right three times: the clipped stage, its table's title drawn in the table band. */
START_TEST(stage_shows_its_table)
{
	Canvas c;
	App *a = run(triangle, "key c\nkey v\nkey Right\nkey Right\nkey Right\n", &c);
	char st[256];
	app_status(a, st, sizeof st);
	ck_assert_msg(strstr(st, "step 3 of 7") != NULL, "%s", st);
	Rect area, band;
	pipeview_layout(W, H, &area, &band);
	ck_assert(text_shown(&c, band.x0 + 4, band.y0 + 4,
	                     "After assembly (1 primitive) and clipping: NDC, window, pixel", THEME_TEXT));
	ck_assert(text_shown(&c, THEME_CAPTION_X, THEME_CAPTION_Y,
	                     "Pipeline, step 3 of 7: after clipping (GL_TRIANGLES)", THEME_ACCENT));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* Typing keys: each character of text, then Return. */
static void typed(char *out, size_t len, const char *text)
{
	static const struct {
		char c;
		const char *name;
	} names[] = {{'(', "parenleft"}, {')', "parenright"}, {',', "comma"}, {' ', "space"},
	             {'.', "period"}, {'-', "minus"}, {'_', "underscore"}};
	size_t used = (size_t)snprintf(out, len, "key m\n");
	for (const char *p = text; *p && used < len; p++) {
		const char *name = NULL;
		for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
			if (names[i].c == *p)
				name = names[i].name;
		used += name ? (size_t)snprintf(out + used, len - used, "key %s\n", name)
		             : (size_t)snprintf(out + used, len - used, "key %c\n", *p);
	}
	if (used < len)
		snprintf(out + used, len - used, "key Return\n");
}

/* A typed step changes the gallery; Undo takes it back to exactly the picture before. */
START_TEST(typed_step_and_undo)
{
	char s1[2048], s2[4096];
	typed(s1, sizeof s1, "glRotatef(90)");
	snprintf(s2, sizeof s2, "%skey BackSpace\n", s1);
	Canvas plain, turned, undone;
	App *a = lab_run("primitives", "", &plain);
	App *b = lab_run("primitives", s1, &turned);
	App *d = lab_run("primitives", s2, &undone);
	Rect cells = {0, 0, W, H / 2}; /* the first row of cells, under no panel */
	long differ = 0;
	for (int y = cells.y0; y < cells.y1; y++)
		for (int x = cells.x0; x < cells.x1; x++)
			differ += at(&plain, x, y) != at(&turned, x, y);
	ck_assert_int_gt(differ, 100);
	ck_assert(same_in(&undone, &plain, (Rect){0, 0, W, H}));
	app_free(a);
	app_free(b);
	app_free(d);
	canvas_free(&plain);
	canvas_free(&turned);
	canvas_free(&undone);
}
END_TEST

/*
 * glFrustum(-1.2, 1.2, -1.2, 1.2, 1, 10) with the plane at eye z = -2:
 * w_c = 2, so the division by w halves every sample, exactly as the
 * default glOrtho(-1.2, 1.2, -1.2, 1.2) with glScalef(0.5, 0.5) does.
 */
START_TEST(frustum_divides_by_w)
{
	char a1[2048], a2[2048], a3[2048], a4[2048], b1[2048];
	typed(a1, sizeof a1, "glMatrixMode(GL_PROJECTION)");
	typed(a2, sizeof a2, "glFrustum(-1.2, 1.2, -1.2, 1.2, 1, 10)");
	typed(a3, sizeof a3, "glMatrixMode(GL_MODELVIEW)");
	typed(a4, sizeof a4, "glTranslatef(0, 0, -2)");
	typed(b1, sizeof b1, "glScalef(0.5, 0.5)");
	char *persp = malloc(4 * sizeof a1);
	ck_assert_ptr_nonnull(persp);
	snprintf(persp, 4 * sizeof a1, "%s%s%s%s", a1, a2, a3, a4);
	Canvas pc, sc, plain;
	App *a = lab_run("primitives", persp, &pc);
	App *b = lab_run("primitives", b1, &sc);
	App *d = lab_run("primitives", "", &plain);
	Rect cells = {0, 0, W, H / 2}; /* the first row of cells, under no panel */
	ck_assert(same_in(&pc, &sc, cells));
	long differ = 0;
	for (int y = cells.y0; y < cells.y1; y++)
		for (int x = cells.x0; x < cells.x1; x++)
			differ += at(&pc, x, y) != at(&plain, x, y);
	ck_assert_int_gt(differ, 100);
	free(persp);
	app_free(a);
	app_free(b);
	app_free(d);
	canvas_free(&pc);
	canvas_free(&sc);
	canvas_free(&plain);
}
END_TEST

/* A step that does not parse stays in the prompt with a clear message under it. */
START_TEST(bad_step_message)
{
	char s[2048];
	typed(s, sizeof s, "glTranslatef(1, x)");
	Canvas c;
	App *a = lab_run("primitives", s, &c);
	int y0 = H - (2 * FONT_CELL_H + 12);
	ck_assert(text_shown(&c, 8, y0 + 7 + FONT_CELL_H, "glTranslatef: 'x' is not a number", THEME_ERROR));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* The stacks by hand: OpenGL's right-multiplication, push and pop, modes, and the refusals. */
START_TEST(matrix_steps)
{
	MatStack m;
	matstack_init(&m);
	char err[128];
	ck_assert(matstack_apply(&m, "glTranslatef(2, 0)", err, sizeof err));
	ck_assert(matstack_apply(&m, "rotate 90", err, sizeof err));
	/* T(2, 0) R(90): (1, 0) -> (0, 1) -> (2, 1). */
	PipeState s;
	pipe_state_init(&s, 100, 100);
	matstack_to_state(&m, &s, (Rect){0, 0, 100, 100});
	PointF p = xf_apply(s.modelview, (PointF){1, 0});
	ck_assert(fabs(p.x - 2) < 1e-12 && fabs(p.y - 1) < 1e-12);
	ck_assert(matstack_apply(&m, "glPushMatrix();", err, sizeof err));
	ck_assert(matstack_apply(&m, "glScaled(3, 3)", err, sizeof err));
	ck_assert(matstack_apply(&m, "glPopMatrix()", err, sizeof err));
	matstack_to_state(&m, &s, (Rect){0, 0, 100, 100});
	p = xf_apply(s.modelview, (PointF){1, 0});
	ck_assert(fabs(p.x - 2) < 1e-12 && fabs(p.y - 1) < 1e-12);
	ck_assert(!matstack_apply(&m, "glPopMatrix()", err, sizeof err));
	ck_assert_str_eq(err, "glPopMatrix: stack underflow (GL_STACK_UNDERFLOW): nothing pushed");
	ck_assert(!matstack_apply(&m, "glOrtho(-2, 2, -2, 2)", err, sizeof err));
	ck_assert_str_eq(err, "glOrtho in GL_MODELVIEW mode: glMatrixMode(GL_PROJECTION) first");
	ck_assert(matstack_apply(&m, "glMatrixMode(GL_PROJECTION)", err, sizeof err));
	ck_assert(matstack_apply(&m, "gluOrtho2D(-2, 2, -1, 1)", err, sizeof err));
	ck_assert(!matstack_apply(&m, "glTranslatef(1, 0)", err, sizeof err));
	ck_assert(!matstack_apply(&m, "glFrustum(-1, 1, -1, 1, 0, 10)", err, sizeof err));
	ck_assert_str_eq(err, "glFrustum: needs 0 < near < far");
	ck_assert(!matstack_apply(&m, "glRotatef(30, 1, 0, 0)", err, sizeof err)); /* needs modelview */
	ck_assert(!matstack_apply(&m, "glWobble(1)", err, sizeof err));
	ck_assert_str_eq(err, "unknown step 'glwobble' (glMatrixMode, glPushMatrix, glTranslatef, ...)");
	ck_assert(!matstack_apply(&m, "glViewport(0, 0, 10)", err, sizeof err));
	ck_assert_str_eq(err, "glViewport takes 4 numbers, got 3");
	ck_assert(matstack_apply(&m, "glViewport(10, 20, 30, 40)", err, sizeof err));
	matstack_to_state(&m, &s, (Rect){5, 5, 105, 105});
	ck_assert(s.left == -2 && s.right == 2 && s.bottom == -1 && s.top == 1);
	/* From the area's lower-left corner (window coordinates, y up): 5 + 10, 5 + 20. */
	ck_assert(s.vx == 15 && s.vy == 25 && s.vw == 30 && s.vh == 40);
	ck_assert(matstack_apply(&m, "glMatrixMode(GL_MODELVIEW)", err, sizeof err));
	ck_assert(!matstack_apply(&m, "glRotatef(30, 1, 0, 0)", err, sizeof err));
	ck_assert_str_eq(err, "glRotatef: only about the z axis (0, 0, 1) (the primitives are flat)");
	ck_assert_int_eq(m.steps, 9);
	ck_assert_str_eq(m.last[0], "glMatrixMode(GL_MODELVIEW)");
	ck_assert_str_eq(m.last[1], "glViewport(10, 20, 30, 40)");
	/* z: T(0, 0, -1) S(1, 1, 2) T(0, 0, -0.5) puts the plane z = 0 at -1 + 2 (-0.5) = -2. */
	ck_assert(matstack_apply(&m, "glTranslatef(0, 0, -1)", err, sizeof err));
	ck_assert(matstack_apply(&m, "glScalef(1, 1, 2)", err, sizeof err));
	ck_assert(matstack_apply(&m, "glTranslatef(0, 0, -0.5)", err, sizeof err));
	matstack_to_state(&m, &s, (Rect){0, 0, 100, 100});
	ck_assert(s.eye_z == -2);
	ck_assert(matstack_apply(&m, "glMatrixMode(GL_PROJECTION)", err, sizeof err));
	ck_assert(matstack_apply(&m, "glFrustum(-1, 1, -1, 1, 1, 10)", err, sizeof err));
	matstack_to_state(&m, &s, (Rect){0, 0, 100, 100});
	ck_assert(s.frustum && s.znear == 1 && s.zfar == 10);
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("lab_pipeline");
	TCase *r = tcase_create("raster state");
	tcase_add_test(r, smooth_is_barycentric);
	tcase_add_test(r, flat_is_the_provoking_colour);
	tcase_add_test(r, point_size_square);
	tcase_add_test(r, line_width_columns);
	tcase_add_test(r, line_stipple_dotted);
	tcase_add_test(r, polygon_stipple_kept_by_pattern);
	tcase_add_test(r, polygon_modes);
	tcase_add_test(r, antialiased_line_is_wu);
	suite_add_tcase(s, r);
	TCase *p = tcase_create("clip planes");
	tcase_add_test(p, clip_plane_cuts_and_drags);
	tcase_add_test(p, seventh_plane_refused);
	suite_add_tcase(s, p);
	TCase *v = tcase_create("pipeline view");
	tcase_add_test(v, stage_tables_are_the_trace);
	tcase_add_test(v, stage_shows_its_table);
	suite_add_tcase(s, v);
	TCase *m = tcase_create("matrix steps");
	tcase_add_test(m, typed_step_and_undo);
	tcase_add_test(m, frustum_divides_by_w);
	tcase_add_test(m, bad_step_message);
	tcase_add_test(m, matrix_steps);
	suite_add_tcase(s, m);
	return s;
}
