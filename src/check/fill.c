/*
 * --check flood-fill, boundary-fill and scanline-fill: the final image.
 *
 * The seed fills run on a prepared canvas (written to a file that
 * driver.c loads before the student's function runs), framed by the
 * boundary colour so that no fill can leave the canvas; the student's
 * putpixel calls are replayed on the same canvas and compared with the
 * core's fill_flood or fill_boundary (--conn 4 or 8).  The order of the
 * pixels is the student's own (recursion orders differ).  The last case is
 * the largest region there is, a whole 640x480 screen, run with an 8 MiB
 * stack (RUN_STACK_BYTES): the depth driver.c measured there is reported
 * (bytes, and calls of the commonest step down), and a recursion that
 * overflows it fails that case with its depth said (check.c).
 *
 * scanline-fill compares the set of plotted pixels with the core's
 * poly_fill (even-odd, the X11 rule: left and top edges in, right and
 * bottom edges out).
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/canvas.h"
#include "cglab/fill.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "check/kinds.h"
#include "check/scratch.h"

enum {
	FW = 160, FH = 120,         /* the prepared canvases: the shapes sit top-left */
	C_BOUNDARY = 15, C_FILL = 14, C_OTHER = 9,
	SCREEN_W = 640, SCREEN_H = 480,
	/* The plots a fill may make: room for each of the screen's pixels twice. */
	SCREEN_PLOTS = 2 * SCREEN_W * SCREEN_H,
};

typedef struct {
	const char *what;
	int sx, sy;        /* the seed */
	bool screen;       /* the canvas is a whole empty screen, not the shapes */
} SeedCase;

static const SeedCase seed_cases[] = {
	{"inside a rectangle", 8, 8, false},
	{"inside a U shape (concave)", 6, 20, false},
	{"in a ring around a hole", 30, 3, false},
	{"inside a diamond of diagonal lines", 12, 15, false},
	{"inside a region with other colours and a fill-coloured bar", 36, 16, false},
	{"outside every shape (a large region)", 2, 2, false},
	{"on a boundary pixel", 4, 4, false},
	{"inside a one-pixel-wide corridor", 45, 16, false},
	{"on a whole empty 640x480 screen", SCREEN_W / 2, SCREEN_H / 2, true},
};

enum { NSEED = sizeof seed_cases / sizeof seed_cases[0] };

static void polyline(Canvas *c, const int *xy, int n, uint32_t color)
{
	for (int i = 1; i < n; i++)
		line_draw(c, xy[2 * i - 2], xy[2 * i - 1], xy[2 * i], xy[2 * i + 1], color);
}

/*
 * Case k's instance: the shapes and the seed moved by the same offset,
 * 0..100 right and 0..80 down (they fit in 47x30 of the 160x120 frame);
 * on the screen, the seed by that offset less 50 and 40.
 */
typedef struct {
	SeedCase s;
	int ox, oy;
} SeedInstance;

static SeedInstance seed_instance(int k, const CheckState *st)
{
	SeedInstance in = {seed_cases[k], 0, 0};
	CheckRng g = check_rng(st, k);
	in.ox = (int)check_vary(&g, 0, 0, 100);
	in.oy = (int)check_vary(&g, 0, 0, 80);
	in.s.sx += in.ox - (in.s.screen ? 50 : 0);
	in.s.sy += in.oy - (in.s.screen ? 40 : 0);
	return in;
}

/* The instance's canvas: FW x FH for the shapes, the screen's size for the screen. */
static bool canvas_for(Canvas *c, const SeedInstance *in)
{
	return in->s.screen ? canvas_new(c, SCREEN_W, SCREEN_H) : canvas_new(c, FW, FH);
}

static void shapes(Canvas *c);

/* The prepared canvas a seed case starts from (colour numbers): the frame, and the shapes moved. */
static void prepared(Canvas *c, const SeedInstance *in)
{
	Canvas base;
	canvas_clear(c, 0);
	if (in->s.screen) {
		canvas_frame(c, (Rect){0, 0, c->width, c->height}, C_BOUNDARY);
		return;
	}
	if (canvas_new(&base, FW, FH)) {
		shapes(&base);
		for (int y = 1; y < FH - 1 - in->oy; y++)
			for (int x = 1; x < FW - 1 - in->ox; x++)
				canvas_put(c, x + in->ox, y + in->oy, canvas_get(&base, x, y, 0));
		canvas_free(&base);
	}
	canvas_frame(c, (Rect){0, 0, FW, FH}, C_BOUNDARY);
}

/* The shapes of every seed case, top-left (colour numbers). */
static void shapes(Canvas *c)
{
	canvas_clear(c, 0);
	canvas_frame(c, (Rect){4, 4, 14, 12}, C_BOUNDARY);                 /* rectangle */
	static const int u[] = {4, 18, 24, 18, 24, 29, 18, 29, 18, 22, 10, 22, 10, 29, 4, 29, 4, 18};
	polyline(c, u, 9, C_BOUNDARY);                                      /* U shape */
	canvas_frame(c, (Rect){18, 2, 42, 12}, C_BOUNDARY);                 /* ring */
	canvas_frame(c, (Rect){24, 5, 36, 9}, C_BOUNDARY);                  /* its hole */
	static const int d[] = {12, 13, 14, 15, 12, 17, 10, 15, 12, 13};
	polyline(c, d, 5, C_BOUNDARY);                                      /* diamond */
	canvas_frame(c, (Rect){28, 13, 44, 29}, C_BOUNDARY);               /* mixed region */
	canvas_fill_rect(c, (Rect){31, 15, 34, 18}, C_OTHER);
	canvas_fill_rect(c, (Rect){38, 14, 39, 28}, C_FILL);
	line_draw(c, 46, 2, 46, 29, C_BOUNDARY);                            /* corridor x = 45 */
	line_draw(c, 44, 2, 44, 29, C_BOUNDARY);
	line_draw(c, 44, 2, 46, 2, C_BOUNDARY);
	line_draw(c, 44, 29, 46, 29, C_BOUNDARY);
}

static bool write_canvas(const char *path, const Canvas *c)
{
	FILE *f = scratch_create(path);
	if (!f)
		return false;
	fprintf(f, "%d %d\n", c->width, c->height);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			fputc((int)canvas_get(c, x, y, 0), f);
	return fclose(f) == 0;
}

static bool prepare_seed(const char *kind, int k, const CheckState *st, const char *dir,
                         CheckCase *c)
{
	SeedInstance in = seed_instance(k, st);
	const SeedCase *s = &in.s;
	Canvas cv;
	if (!canvas_for(&cv, &in))
		return false;
	prepared(&cv, &in);
	char path[512];
	snprintf(path, sizeof path, "%s/canvas", dir);
	bool ok = write_canvas(path, &cv);
	bool flood = !strcmp(kind, "flood-fill");
	snprintf(c->desc, sizeof c->desc, "%s, %d-connected, seed (%d,%d) %s", kind, st->conn, s->sx,
	         s->sy, s->what);
	case_arg_str(c, kind);
	case_arg_str(c, "canvas"); /* the child runs in dir */
	case_arg(c, s->sx);
	case_arg(c, s->sy);
	case_arg(c, C_FILL);
	/* Flood fill gets the seed's own colour as the old colour. */
	case_arg(c, flood ? (long)canvas_get(&cv, s->sx, s->sy, 0) : C_BOUNDARY);
	canvas_free(&cv);
	return ok;
}

static bool prepare_flood(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	return prepare_seed("flood-fill", k, st, dir, c);
}

static bool prepare_boundary(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	return prepare_seed("boundary-fill", k, st, dir, c);
}

/* Compares two canvases in raster order; writes the first difference. */
static bool same_image(const Canvas *got, const Canvas *want, const char *rule, bool lit_only,
                       char *msg, size_t len)
{
	for (int y = 0; y < want->height; y++)
		for (int x = 0; x < want->width; x++) {
			uint32_t g = canvas_get(got, x, y, 0), w = canvas_get(want, x, y, 0);
			if (g == w)
				continue;
			if (lit_only)
				snprintf(msg, len, "pixel (%d,%d): you %s, %s %s", x, y,
				         g ? "filled it" : "left it empty", rule,
				         w ? "fills it" : "leaves it empty");
			else
				snprintf(msg, len, "pixel (%d,%d) is colour %u after your fill, %s makes "
				         "it %u", x, y, g, rule, w);
			return false;
		}
	return true;
}

/*
 * The stack the fill used on the screen, as measured (a fill that overflowed
 * it crashed, and check.c said so): said when it recursed, 64 KiB and more.
 */
static void depth_note(const RunResult *r, CheckState *st)
{
	if (r->depth < (64 << 10))
		return;
	int n = snprintf(st->note, sizeof st->note, "stack: on the %dx%d screen your fill went %.1f "
	                 "MiB deep", SCREEN_W, SCREEN_H, (double)r->depth / (1 << 20));
	if (r->frame > 0 && n > 0 && (size_t)n < sizeof st->note)
		n += snprintf(st->note + n, sizeof st->note - (size_t)n, ", %ld calls of %ld bytes",
		              r->depth / r->frame, r->frame);
	if (n > 0 && (size_t)n < sizeof st->note)
		snprintf(st->note + n, sizeof st->note - (size_t)n, ", within the %d MiB stack",
		         RUN_STACK_BYTES >> 20);
}

/* The fault of a wrong image: the other connectivity's fill, or no fill at all. */
static const char *seed_fault(bool flood, const SeedInstance *in, const Canvas *got,
                              const CheckState *st)
{
	Canvas other;
	if (!canvas_for(&other, in))
		return NULL;
	prepared(&other, in);
	char msg[8];
	const char *fault = NULL;
	if (same_image(got, &other, "", false, msg, sizeof msg))
		fault = "fills nothing: the first getpixel test returns at once (compare with the "
		        "colour given, and fill before recursing)";
	Connectivity conn = st->conn == 8 ? FILL_4 : FILL_8;
	if (flood)
		fill_flood(&other, in->s.sx, in->s.sy, C_FILL, conn, NULL);
	else
		fill_boundary(&other, in->s.sx, in->s.sy, C_FILL, C_BOUNDARY, conn, NULL);
	if (!fault && same_image(got, &other, "", false, msg, sizeof msg))
		fault = st->conn == 4 ? "fills 8-connected, through diagonal gaps: --conn 8 checks "
		                        "it so, or take the four neighbours only"
		                      : "fills 4-connected, never through a diagonal gap: --conn 4 "
		                        "checks it so, or take all eight neighbours";
	canvas_free(&other);
	return fault;
}

static bool judge_seed(bool flood, int k, const RunResult *r, CheckState *st, char *msg,
                       size_t len)
{
	SeedInstance in = seed_instance(k, st);
	const SeedCase *s = &in.s;
	Canvas want, got;
	if (!canvas_for(&want, &in) || !canvas_for(&got, &in)) {
		canvas_free(&want);
		snprintf(msg, len, "out of memory");
		return false;
	}
	prepared(&want, &in);
	prepared(&got, &in);
	Connectivity conn = st->conn == 8 ? FILL_8 : FILL_4;
	if (flood)
		fill_flood(&want, s->sx, s->sy, C_FILL, conn, NULL);
	else
		fill_boundary(&want, s->sx, s->sy, C_FILL, C_BOUNDARY, conn, NULL);
	for (size_t i = 0; i < r->n; i++)
		canvas_put(&got, r->plots[i].x, r->plots[i].y, (uint32_t)r->plots[i].color & 15u);
	char rule[48];
	snprintf(rule, sizeof rule, "the %d-connected %s fill", st->conn, flood ? "flood" : "boundary");
	bool ok = same_image(&got, &want, rule, false, msg, len);
	if (!ok)
		st->fault = seed_fault(flood, &in, &got, st);
	if (s->screen)
		depth_note(r, st);
	canvas_free(&want);
	canvas_free(&got);
	return ok;
}

static bool judge_flood(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	return judge_seed(true, k, r, st, msg, len);
}

static bool judge_boundary(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	return judge_seed(false, k, r, st, msg, len);
}

enum { SC_RECT, SC_CONCAVE, SC_HOLE, SC_DIAGONAL, SC_COLOURS, SC_LARGE, SC_BOUNDARY,
       SC_CORRIDOR, SC_SCREEN, SC_COUNT };

/* One class a case, in seed_cases' order: alike in every kind by design (kinds.h). */
static const CaseClass seed_classes[SC_COUNT] = {
	[SC_RECT] = {"rectangle", "fails only the rectangle, the simplest region"},
	[SC_CONCAVE] = {"concave", "fails only the concave U: a fill must turn corners back "
	                "(recurse to every neighbour, not only onwards)"},
	[SC_HOLE] = {"hole", "fails only the ring around a hole: a fill must go round the hole "
	             "both ways"},
	[SC_DIAGONAL] = {"diagonals", "fails only the diamond of diagonal lines: its walls "
	                 "have diagonal gaps, closed 4-connected and open 8-connected"},
	[SC_COLOURS] = {"colours", "fails only the region with other colours and a "
	                "fill-coloured bar: flood fill replaces only the old colour; boundary fill "
	                "stops at the boundary colour and at the fill colour"},
	[SC_LARGE] = {"large", "fails only the large region around the shapes"},
	[SC_BOUNDARY] = {"on boundary", "fails only the seed on a boundary pixel: return "
	                 "at once when the seed is not to be filled"},
	[SC_CORRIDOR] = {"corridor", "fails only the one-pixel corridor"},
	[SC_SCREEN] = {"screen", "fails only the whole 640x480 screen: a recursion that "
	               "deep needs more than an 8 MiB stack (keep a stack of pixels, or fill "
	               "spans of a row at a time)"},
};

static unsigned seed_classes_of(int k, const CheckState *st)
{
	(void)st;
	return 1u << k;
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_flood_kind = {
	"flood-fill", "CHECK_FLOOD", "void flood_fill(int x, int y, int fill_color, int old_color)",
	"flood fill (--conn 4 or 8) on prepared canvases and a whole screen: the final image, "
	"and the stack depth measured",
	NSEED, prepare_flood, judge_flood, SCREEN_PLOTS, true, NULL,
	seed_classes, SC_COUNT, seed_classes_of, NULL, NULL,
};

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_boundary_kind = {
	"boundary-fill", "CHECK_BOUNDARY",
	"void boundary_fill(int x, int y, int fill_color, int boundary_color)",
	"boundary fill (--conn 4 or 8) on prepared canvases and a whole screen: the final image, "
	"and the stack depth measured",
	NSEED, prepare_boundary, judge_boundary, SCREEN_PLOTS, true, NULL,
	seed_classes, SC_COUNT, seed_classes_of, NULL, NULL,
};

/* Scan-line polygons: convex, concave, self-intersecting, horizontal edges, peaks. */
typedef struct {
	const char *what;
	int n;
	int xy[20];
} PolyCase;

static const PolyCase poly_cases[] = {
	{"a triangle", 3, {100, 50, 300, 120, 150, 300}},
	{"a rectangle (horizontal edges)", 4, {50, 50, 250, 50, 250, 150, 50, 150}},
	{"a concave arrow", 7, {50, 200, 200, 200, 200, 150, 300, 250, 200, 350, 200, 300, 50, 300}},
	{"a self-intersecting star (even-odd)", 5, {320, 20, 420, 320, 160, 130, 480, 130, 220, 320}},
	{"a zigzag with peaks", 6, {400, 300, 450, 200, 500, 280, 550, 180, 600, 300, 500, 400}},
	{"a thin sliver", 3, {10, 400, 630, 410, 10, 403}},
	{"a diamond", 4, {320, 300, 380, 360, 320, 420, 260, 360}},
	{"a polygon partly off the canvas", 4, {-40, 420, 90, 380, 120, 520, 10, 500}},
};

enum { NPOLY = sizeof poly_cases / sizeof poly_cases[0] };

/*
 * Case k's instance: the polygon scaled by 80..120 percent about its first
 * vertex (horizontal edges stay horizontal) and moved by up to 40 pixels,
 * or 8 for the one whose class is to lie partly off the canvas.
 */
static PolyCase poly_instance(int k, const CheckState *st)
{
	PolyCase p = poly_cases[k];
	CheckRng g = check_rng(st, k);
	long pct = check_vary(&g, 100, 80, 120);
	int reach = k == NPOLY - 1 ? 8 : 40;
	int tx = (int)check_vary(&g, 0, -reach, reach), ty = (int)check_vary(&g, 0, -reach, reach);
	int x0 = p.xy[0], y0 = p.xy[1];
	for (int i = 0; i < p.n; i++) {
		p.xy[2 * i] = x0 + tx + (int)((p.xy[2 * i] - x0) * pct / 100);
		p.xy[2 * i + 1] = y0 + ty + (int)((p.xy[2 * i + 1] - y0) * pct / 100);
	}
	return p;
}

static bool prepare_poly(int k, const CheckState *st, const char *dir, CheckCase *c)
{
	(void)dir;
	PolyCase inst = poly_instance(k, st);
	const PolyCase *p = &inst;
	snprintf(c->desc, sizeof c->desc, "scan-line fill of %s", p->what);
	case_arg_str(c, "scanline-fill");
	case_arg(c, p->n);
	for (int i = 0; i < 2 * p->n; i++)
		case_arg(c, p->xy[i]);
	return true;
}

static bool judge_poly(int k, const RunResult *r, CheckState *st, char *msg, size_t len)
{
	PolyCase inst = poly_instance(k, st);
	const PolyCase *p = &inst;
	Canvas want, got;
	if (!canvas_new(&want, SCREEN_W, SCREEN_H) || !canvas_new(&got, SCREEN_W, SCREEN_H)) {
		canvas_free(&want);
		snprintf(msg, len, "out of memory");
		return false;
	}
	Point pts[10];
	for (int i = 0; i < p->n; i++)
		pts[i] = (Point){p->xy[2 * i], p->xy[2 * i + 1]};
	poly_fill(&want, pts, (size_t)p->n, POLY_EVEN_ODD, 1);
	for (size_t i = 0; i < r->n; i++)
		canvas_put(&got, r->plots[i].x, r->plots[i].y, 1);
	bool ok = same_image(&got, &want, "the scan-line rule", true, msg, len);
	canvas_free(&want);
	canvas_free(&got);
	return ok;
}

enum { PC_CONVEX, PC_HORIZONTAL, PC_CONCAVE, PC_CROSSING, PC_PEAKS, PC_THIN, PC_OFF,
       PC_COUNT };

/* The classes, one row a class: alike in every kind by design (kinds.h). */
static const CaseClass poly_classes[PC_COUNT] = {
	[PC_CONVEX] = {"convex", "fails only convex polygons"},
	[PC_HORIZONTAL] = {"horizontal", "fails only the rectangle's horizontal edges: leave "
	                   "them out of the edge table (the top one is in, the bottom one out)"},
	[PC_CONCAVE] = {"concave", "fails only concave polygons: a row can cross four edges or "
	                "more; fill between crossings 1-2, 3-4, ..."},
	[PC_CROSSING] = {"crossing", "fails only the star: even-odd, so its centre is "
	                 "outside; pair the sorted crossings 1-2, 3-4"},
	[PC_PEAKS] = {"vertices", "fails only the polygons with peaks and valleys: a vertex is "
	              "one crossing where the edges go on, two (or none) where both turn back"},
	[PC_THIN] = {"thin", "fails only the thin sliver: a span may be one pixel or none"},
	[PC_OFF] = {"off-canvas", "fails only the polygon partly off the canvas: plot every pixel, "
	            "putpixel clips"},
};

/* The classes of poly_cases, in its order. */
static const unsigned poly_class_of[] = {
	1u << PC_CONVEX, 1u << PC_CONVEX | 1u << PC_HORIZONTAL, 1u << PC_CONCAVE,
	1u << PC_CROSSING, 1u << PC_CONCAVE | 1u << PC_PEAKS, 1u << PC_THIN,
	1u << PC_CONVEX | 1u << PC_PEAKS, 1u << PC_OFF,
};

static unsigned poly_classes_of(int k, const CheckState *st)
{
	(void)st;
	return poly_class_of[k];
}

/* The kind's entry of the table: alike in every kind by design (kinds.h). */
const CheckKind check_scanline_kind = {
	"scanline-fill", "CHECK_SCANLINE", "void fill_polygon(int n, int *points)",
	"scan-line polygon fill, even-odd, left/top edges in and right/bottom out (points: x0, y0, "
	"x1, y1, ...)",
	NPOLY, prepare_poly, judge_poly, 1000000, true, NULL,
	poly_classes, PC_COUNT, poly_classes_of, NULL, NULL,
};
