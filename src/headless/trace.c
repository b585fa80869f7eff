#include <ctype.h>
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cglab/curve.h"
#include "cglab/trace_circle.h"
#include "cglab/trace_clip.h"
#include "cglab/ppm.h"
#include "cglab/trace_fill.h"
#include "cglab/trace_line.h"
#include "cglab/trace_curve.h"
#include "cglab/trace_scan.h"
#include "cglab/trace_pipeline.h"
#include "cglab/trace_xform.h"
#include "app/number.h"
#include "app/outfile.h"
#include "app/trace_export.h"
#include "ui/prompt.h"
#include "headless/trace.h"

enum { ERR_MAX = 256 };

/* What an algorithm's builder reports besides its table. */
typedef struct {
	char err[ERR_MAX]; /* the one-line message when the arguments are bad */
	bool nomem;
	bool runtime;      /* err is a runtime failure (a file), not bad usage */
	int64_t max_rows;  /* --max-rows: a builder that records its run stops there */
} Build;

typedef struct {
	const char *name;
	const char *args;    /* the argument synopsis */
	const char *summary;
	Trace *(*build)(int argc, char **argv, Build *b);
} Algo;

/* Reads argv[i] as an int in [lo, hi]; on failure says what was expected. */
static bool arg_int(char **argv, int i, long lo, long hi, const char *what, int *out, Build *b)
{
	long v;
	if (!parse_whole(argv[i], lo, hi, &v)) {
		snprintf(b->err, sizeof b->err, "%s '%s' is not a whole number from %ld to %ld", what,
		         argv[i], lo, hi);
		return false;
	}
	*out = (int)v;
	return true;
}

/* Reads argv[i] as a plain decimal number, by the Transformations lab's prompt rules. */
static bool arg_real(char **argv, int i, const char *what, double *out, Build *b)
{
	char why[96];
	int n;
	if (!prompt_parse(argv[i], 1, out, 1, &n, why, sizeof why)) {
		snprintf(b->err, sizeof b->err, "%s: %s", what, why);
		return false;
	}
	return true;
}

static bool arg_count(int argc, int want, const char *synopsis, Build *b)
{
	if (argc == want)
		return true;
	snprintf(b->err, sizeof b->err, "expected %s (%d argument%s), got %d", synopsis, want,
	         want == 1 ? "" : "s", argc);
	return false;
}

static bool four_ints(int argc, char **argv, int v[4], Build *b)
{
	static const char *const names[4] = {"X0", "Y0", "X1", "Y1"};
	if (!arg_count(argc, 4, "X0 Y0 X1 Y1", b))
		return false;
	for (int i = 0; i < 4; i++)
		if (!arg_int(argv, i, INT_MIN, INT_MAX, names[i], &v[i], b))
			return false;
	return true;
}

static Trace *nomem(Trace *t, Build *b)
{
	if (!t)
		b->nomem = true;
	return t;
}

static Trace *build_bresenham(int argc, char **argv, Build *b)
{
	int v[4];
	return four_ints(argc, argv, v, b) ? nomem(trace_bresenham(v[0], v[1], v[2], v[3]), b) : NULL;
}

static Trace *build_dda(int argc, char **argv, Build *b)
{
	int v[4];
	return four_ints(argc, argv, v, b) ? nomem(trace_dda(v[0], v[1], v[2], v[3]), b) : NULL;
}

static Trace *build_dda_textbook(int argc, char **argv, Build *b)
{
	int v[4];
	return four_ints(argc, argv, v, b)
	           ? nomem(trace_dda_accumulating(v[0], v[1], v[2], v[3], true), b)
	           : NULL;
}

static Trace *build_dda_textbook_double(int argc, char **argv, Build *b)
{
	int v[4];
	return four_ints(argc, argv, v, b)
	           ? nomem(trace_dda_accumulating(v[0], v[1], v[2], v[3], false), b)
	           : NULL;
}

static Trace *build_circle_common(int argc, char **argv, Build *b, bool bresenham)
{
	int r;
	if (!arg_count(argc, 1, "R", b) || !arg_int(argv, 0, 0, INT_MAX / 2, "R", &r, b))
		return NULL;
	return nomem(bresenham ? trace_circle_bresenham(r) : trace_circle(r), b);
}

static Trace *build_circle(int argc, char **argv, Build *b)
{
	return build_circle_common(argc, argv, b, false);
}

static Trace *build_circle_bresenham(int argc, char **argv, Build *b)
{
	return build_circle_common(argc, argv, b, true);
}

/* Reads n reals from argv[first..]; errors name them by names[i], or (NULL) by position. */
static bool reals(char **argv, int first, int n, const char *const *names, double *out, Build *b)
{
	for (int i = 0; i < n; i++) {
		char what[32];
		if (names)
			snprintf(what, sizeof what, "%s", names[i]);
		else
			snprintf(what, sizeof what, "argument %d", first + i + 1);
		if (!arg_real(argv, first + i, what, &out[i], b))
			return false;
	}
	return true;
}

static const char *const window_names[4] = {"XMIN", "YMIN", "XMAX", "YMAX"};
static const char *const segment_names[4] = {"X0", "Y0", "X1", "Y1"};

/* The window XMIN YMIN XMAX YMAX at argv[0..3]: a rectangle of positive area. */
static bool window_args(char **argv, ClipRect *w, Build *b)
{
	double v[4];
	if (!reals(argv, 0, 4, window_names, v, b))
		return false;
	if (!(v[0] < v[2] && v[1] < v[3])) {
		snprintf(b->err, sizeof b->err, "the window needs XMIN < XMAX and YMIN < YMAX");
		return false;
	}
	*w = (ClipRect){v[0], v[1], v[2], v[3]};
	return true;
}

static Trace *build_segment_clip(int argc, char **argv, Build *b, bool liang)
{
	ClipRect w;
	double v[4];
	if (!arg_count(argc, 8, "XMIN YMIN XMAX YMAX X0 Y0 X1 Y1", b) || !window_args(argv, &w, b) ||
	    !reals(argv, 4, 4, segment_names, v, b))
		return NULL;
	PointF p0 = {v[0], v[1]}, p1 = {v[2], v[3]};
	return nomem(liang ? trace_liang_barsky(w, p0, p1) : trace_cohen_sutherland(w, p0, p1), b);
}

static Trace *build_cohen_sutherland(int argc, char **argv, Build *b)
{
	return build_segment_clip(argc, argv, b, false);
}

static Trace *build_liang_barsky(int argc, char **argv, Build *b)
{
	return build_segment_clip(argc, argv, b, true);
}

/* Vertices X1 Y1 X2 Y2 ... from argv[first..argc-1]: at least 3, at most MAX_POLY. */
enum { MAX_POLY = 1024 };

static PointF *vertices(int argc, char **argv, int first, size_t *n, Build *b)
{
	int count = argc - first;
	if (count < 6 || count % 2 || count / 2 > MAX_POLY) {
		snprintf(b->err, sizeof b->err,
		         "expected the vertices as X Y pairs, 3 to %d of them, got %d number%s", MAX_POLY,
		         count, count == 1 ? "" : "s");
		return NULL;
	}
	PointF *p = malloc((size_t)(count / 2) * sizeof *p);
	if (!p) {
		b->nomem = true;
		return NULL;
	}
	double v[2];
	for (int i = 0; i < count / 2; i++) {
		if (!reals(argv, first + 2 * i, 2, NULL, v, b)) {
			free(p);
			return NULL;
		}
		p[i] = (PointF){v[0], v[1]};
	}
	*n = (size_t)(count / 2);
	return p;
}

static Trace *build_sutherland_hodgman(int argc, char **argv, Build *b)
{
	ClipRect w;
	size_t n;
	/* An optional first word: the order of the window's edges (clip.h), by their initials. */
	ClipShOrder order = CLIP_SH_BRTL;
	for (int o = 0; argc > 0 && o < CLIP_SH_ORDERS; o++)
		if (!strcmp(argv[0], clip_sh_orders[o].word)) {
			order = (ClipShOrder)o;
			argc--;
			argv++;
			break;
		}
	if (argc < 4) {
		snprintf(b->err, sizeof b->err, "expected XMIN YMIN XMAX YMAX then the polygon's vertices");
		return NULL;
	}
	if (!window_args(argv, &w, b))
		return NULL;
	PointF *p = vertices(argc, argv, 4, &n, b);
	if (!p)
		return NULL;
	Trace *t = nomem(trace_sutherland_hodgman_order(w, order, p, n), b);
	free(p);
	return t;
}

/* A convex clipper's vertices from argv[first..]: clip_convex_check's verdict in words. */
static bool convex_clipper(const PointF *c, size_t m, Build *b)
{
	static const char *const why[] = {
		[CLIP_CONVEX_FEW] = "fewer than 3 vertices", [CLIP_CONVEX_MANY] = "too many vertices",
		[CLIP_CONVEX_FLAT] = "zero area", [CLIP_CONVEX_CONCAVE] = "not convex",
		[CLIP_CONVEX_CROSSING] = "its edges cross"};
	size_t at;
	ClipConvexCheck k = clip_convex_check(c, m, &at);
	if (k == CLIP_CONVEX_OK)
		return true;
	if (k == CLIP_CONVEX_CONCAVE)
		snprintf(b->err, sizeof b->err, "the clipper is not convex at vertex %zu", at + 1);
	else
		snprintf(b->err, sizeof b->err, "the clipper is no convex window: %s", why[k]);
	return false;
}

static Trace *build_cyrus_beck(int argc, char **argv, Build *b)
{
	double v[4];
	size_t m;
	if (argc < 4) {
		snprintf(b->err, sizeof b->err, "expected X0 Y0 X1 Y1 then the convex clipper's vertices");
		return NULL;
	}
	if (!reals(argv, 0, 4, segment_names, v, b))
		return NULL;
	PointF *c = vertices(argc, argv, 4, &m, b);
	if (!c)
		return NULL;
	Trace *t = convex_clipper(c, m, b)
	               ? nomem(trace_cyrus_beck(c, m, (PointF){v[0], v[1]}, (PointF){v[2], v[3]}), b)
	               : NULL;
	free(c);
	return t;
}

static Trace *build_scanline(int argc, char **argv, Build *b)
{
	FillRule rule = POLY_EVEN_ODD;
	int first = 0;
	if (argc > 0 && (!strcmp(argv[0], "even-odd") || !strcmp(argv[0], "nonzero"))) {
		rule = !strcmp(argv[0], "nonzero") ? POLY_NONZERO : POLY_EVEN_ODD;
		first = 1;
	}
	int count = argc - first;
	if (count < 6 || count % 2 || count / 2 > MAX_POLY) {
		snprintf(b->err, sizeof b->err,
		         "expected [even-odd|nonzero] then X Y pairs, 3 to %d vertices, got %d number%s",
		         MAX_POLY, count, count == 1 ? "" : "s");
		return NULL;
	}
	Point *p = malloc((size_t)(count / 2) * sizeof *p);
	if (!p) {
		b->nomem = true;
		return NULL;
	}
	for (int i = 0; i < count; i++) {
		int v;
		if (!arg_int(argv, first + i, -1000000, 1000000, i % 2 ? "Y" : "X", &v, b)) {
			free(p);
			return NULL;
		}
		if (i % 2)
			p[i / 2].y = v;
		else
			p[i / 2].x = v;
	}
	Trace *t = nomem(trace_scanline(p, (size_t)(count / 2), rule), b);
	free(p);
	return t;
}

/* A colour RRGGBB (six hex digits, '#' optional). */
static bool arg_color(char **argv, int i, const char *what, uint32_t *out, Build *b)
{
	const char *s = argv[i] + (argv[i][0] == '#');
	char *end;
	unsigned long v = strlen(s) == 6 && s[0] != '-' && s[0] != '+' ? strtoul(s, &end, 16) : 0;
	if (strlen(s) != 6 || s[0] == '-' || s[0] == '+' || *end) {
		snprintf(b->err, sizeof b->err, "%s '%s' is not a colour RRGGBB", what, argv[i]);
		return false;
	}
	*out = (uint32_t)v;
	return true;
}

/*
 * [ORDER] PPM X Y [BOUNDARY] [4|8] [FILL]: a teaching seed fill on a
 * picture, its neighbours tried in the order named by an optional first
 * word (fill_order.h; the span fills, whose order is their own, take none).
 */
static Trace *build_seed(int argc, char **argv, Build *b, bool boundary_mode, bool span)
{
	FillOrder order = FILL_ORDER_FLOOD;
	if (!span && argc > 0 && fill_order_lookup(argv[0], &order)) {
		argc--;
		argv++;
	}
	int fixed = boundary_mode ? 4 : 3;
	if (argc < fixed || argc > fixed + 2) {
		snprintf(b->err, sizeof b->err, "expected %sPPM X Y%s [4|8] [FILL]",
		         span ? "" : "[manual-flood|manual-boundary] ", boundary_mode ? " BOUNDARY" : "");
		return NULL;
	}
	int x, y, conn = 4;
	uint32_t boundary = 0, fill = 0xff0000;
	if (!arg_int(argv, 1, 0, 32767, "X", &x, b) || !arg_int(argv, 2, 0, 32767, "Y", &y, b))
		return NULL;
	if (boundary_mode && !arg_color(argv, 3, "BOUNDARY", &boundary, b))
		return NULL;
	if (argc > fixed && (!arg_int(argv, fixed, 4, 8, "connectivity", &conn, b) ||
	                     (conn != 4 && conn != 8))) {
		snprintf(b->err, sizeof b->err, "connectivity '%s': expected 4 or 8", argv[fixed]);
		return NULL;
	}
	if (argc > fixed + 1 && !arg_color(argv, fixed + 1, "FILL", &fill, b))
		return NULL;
	Canvas c;
	PpmStatus st = ppm_load(argv[0], &c);
	if (st != PPM_OK) {
		snprintf(b->err, sizeof b->err, "%s: %s", argv[0],
		         st == PPM_ERR_IO ? strerror(errno) : ppm_strerror(st));
		b->runtime = true;
		return NULL;
	}
	if (x >= c.width || y >= c.height) {
		snprintf(b->err, sizeof b->err, "seed (%d, %d) is outside the %dx%d picture", x, y,
		         c.width, c.height);
		canvas_free(&c);
		return NULL;
	}
	Connectivity cn = conn == 8 ? FILL_8 : FILL_4;
	Trace *t = nomem(span ? trace_span_fill(&c, x, y, fill, boundary_mode, boundary, cn)
	                      : trace_seed_fill(&c, x, y, fill, boundary_mode, boundary, cn, order,
	                                        b->max_rows), b);
	canvas_free(&c);
	return t;
}

static Trace *build_flood(int argc, char **argv, Build *b)
{
	return build_seed(argc, argv, b, false, false);
}

static Trace *build_boundary(int argc, char **argv, Build *b)
{
	return build_seed(argc, argv, b, true, false);
}

static Trace *build_span_flood(int argc, char **argv, Build *b)
{
	return build_seed(argc, argv, b, false, true);
}

static Trace *build_span_boundary(int argc, char **argv, Build *b)
{
	return build_seed(argc, argv, b, true, true);
}

/* All the numbers in word (the prompt's syntax: one, or several joined by commas). */
static int numbers(const char *word, double *out, int max, Build *b)
{
	char why[96];
	int n;
	if (!prompt_parse(word, -1, out, max, &n, why, sizeof why)) {
		snprintf(b->err, sizeof b->err, "%s", why);
		return -1;
	}
	if (n == 0)
		snprintf(b->err, sizeof b->err, "'%s' holds no number", word);
	return n == 0 ? -1 : n;
}

enum { MAX_STEPS = 64 };

/*
 * STEP NUMBERS... ... then the vertices X1 Y1 X2 Y2 X3 Y3 ...: each step
 * takes the numbers its prompt asks for (trace_xform.h), as separate words
 * or joined by commas; the first number beyond a complete step begins the
 * vertices, which follow the lab's "Type vertices" rule.
 */
static Trace *build_transform(int argc, char **argv, Build *b)
{
	XformStep steps[MAX_STEPS];
	size_t nsteps = 0;
	int have = 0, want = 0;
	double vals[PROMPT_MAX_VALUES];
	int nvals = 0;
	bool in_vertices = false;
	for (int i = 0; i < argc; i++) {
		XformKind kind;
		int params;
		if (xform_step_lookup(argv[i], &kind, &params)) {
			if (in_vertices || have < want) {
				snprintf(b->err, sizeof b->err,
				         in_vertices ? "step '%s' after the vertices: the steps come first"
				                     : "step '%s' before the previous step's numbers",
				         argv[i]);
				return NULL;
			}
			if (nsteps == MAX_STEPS) {
				snprintf(b->err, sizeof b->err, "at most %d steps", MAX_STEPS);
				return NULL;
			}
			steps[nsteps++] = (XformStep){kind, {0}};
			have = 0;
			want = params;
			continue;
		}
		double v[PROMPT_MAX_VALUES];
		int n = numbers(argv[i], v, PROMPT_MAX_VALUES, b);
		if (n < 0) {
			if (nsteps == 0 || (argv[i][0] >= 'a' && argv[i][0] <= 'z'))
				snprintf(b->err, sizeof b->err, "unknown step '%s' (cglab --trace help lists them)",
				         argv[i]);
			return NULL;
		}
		if (nsteps == 0) {
			snprintf(b->err, sizeof b->err, "expected a step first, got '%s'", argv[i]);
			return NULL;
		}
		for (int k = 0; k < n; k++) {
			if (!in_vertices && have < want) {
				steps[nsteps - 1].p[have++] = v[k];
				continue;
			}
			in_vertices = true;
			if (nvals == PROMPT_MAX_VALUES) {
				snprintf(b->err, sizeof b->err, "too many numbers (at most %d)", PROMPT_MAX_VALUES);
				return NULL;
			}
			vals[nvals++] = v[k];
		}
	}
	if (nsteps == 0) {
		snprintf(b->err, sizeof b->err,
		         "expected STEP NUMBERS... then the vertices X1 Y1 X2 Y2 X3 Y3 ...");
		return NULL;
	}
	if (have < want) {
		snprintf(b->err, sizeof b->err, "step '%s' needs %d number%s, got %d",
		         xform_step_name(steps[nsteps - 1].kind), want, want == 1 ? "" : "s", have);
		return NULL;
	}
	if (nvals < 6 || nvals % 2) {
		snprintf(b->err, sizeof b->err,
		         "expected x y pairs for at least 3 vertices, got %d number%s", nvals,
		         nvals == 1 ? "" : "s");
		return NULL;
	}
	PointF v[PROMPT_MAX_VALUES / 2];
	for (int i = 0; i < nvals / 2; i++)
		v[i] = (PointF){vals[2 * i], vals[2 * i + 1]};
	return nomem(trace_transform(steps, nsteps, v, (size_t)nvals / 2), b);
}

enum { MAX_CONTROL = 256 };

static Trace *build_bezier(int argc, char **argv, Build *b)
{
	double t;
	int count = argc - 1;
	if (argc < 1 || count < 4 || count % 2 || count / 2 > MAX_CONTROL) {
		snprintf(b->err, sizeof b->err,
		         "expected T then X Y pairs for 2 to %d control points", MAX_CONTROL);
		return NULL;
	}
	if (!arg_real(argv, 0, "T", &t, b))
		return NULL;
	if (!(t >= 0 && t <= 1)) {
		snprintf(b->err, sizeof b->err, "T '%s' is not in [0, 1]", argv[0]);
		return NULL;
	}
	PointF p[MAX_CONTROL];
	double v[2];
	for (int i = 0; i < count / 2; i++) {
		if (!reals(argv, 1 + 2 * i, 2, NULL, v, b))
			return NULL;
		p[i] = (PointF){v[0], v[1]};
	}
	return nomem(trace_bezier(t, p, (size_t)count / 2), b);
}

static Trace *build_koch(int argc, char **argv, Build *b)
{
	int depth;
	double length = 1;
	if (argc < 1 || argc > 2) {
		snprintf(b->err, sizeof b->err, "expected DEPTH [LENGTH]");
		return NULL;
	}
	if (!arg_int(argv, 0, 0, KOCH_MAX_DEPTH, "DEPTH", &depth, b))
		return NULL;
	if (argc == 2) {
		if (!arg_real(argv, 1, "LENGTH", &length, b))
			return NULL;
		if (!(length > 0)) {
			snprintf(b->err, sizeof b->err, "LENGTH '%s' is not positive", argv[1]);
			return NULL;
		}
	}
	return nomem(trace_koch(depth, length), b);
}


/* A primitive by its OpenGL name, with or without GL_, any case, '-' for '_'. */
static bool prim_lookup(const char *word, ImmPrim *out)
{
	const char *w0 = word;
	if (toupper((unsigned char)w0[0]) == 'G' && toupper((unsigned char)w0[1]) == 'L' && w0[2] == '_')
		w0 += 3;
	for (int p = 0; p < IMM_PRIM_COUNT; p++) {
		const char *n = imm_prim_name((ImmPrim)p) + 3, *w = w0;
		while (*w && *n && (toupper((unsigned char)*w) == *n || (*w == '-' && *n == '_'))) {
			w++;
			n++;
		}
		if (!*w && !*n) {
			*out = (ImmPrim)p;
			return true;
		}
	}
	return false;
}

/* A 16- or 32-bit pattern: hexadecimal, 0x optional. */
static bool arg_pattern(char **argv, int i, unsigned long max, const char *what, unsigned long *out,
                        Build *b)
{
	const char *s = argv[i];
	if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X'))
		s += 2;
	char *end;
	errno = 0;
	unsigned long v = *s && *s != '-' && *s != '+' ? strtoul(s, &end, 16) : 0;
	if (!*s || *s == '-' || *s == '+' || *end || errno || v > max) {
		snprintf(b->err, sizeof b->err, "%s '%s' is not a hexadecimal pattern up to 0x%lX", what,
		         argv[i], max);
		return false;
	}
	*out = v;
	return true;
}

enum { MAX_PIPE_VERTS = 256, MAX_VIEWPORT = 4096 };

/*
 * The state words of --trace pipeline: each with the number of values after
 * it, and whether those are real numbers (read before the word applies them).
 * Alike in shape only to app/options.c's spellings (an enum and its words).
 */
typedef enum {
	W_ORTHO, W_FRUSTUM, W_TRANSLATE, W_TRANSLATE_Z, W_ROTATE, W_SCALE, W_VIEWPORT, W_PLANE,
	W_SMOOTH, W_FLAT, W_POINT_SIZE, W_LINE_WIDTH, W_STIPPLE, W_POLYGON_STIPPLE, W_POLYGON_MODE,
	W_LINE_SMOOTH
} PipeWord;

static const struct {
	const char *name;
	int n;
	bool reals;
} pipe_words[] = {
	[W_ORTHO] = {"ortho", 4, true},
	[W_FRUSTUM] = {"frustum", 6, true},
	[W_TRANSLATE] = {"translate", 2, true},
	[W_TRANSLATE_Z] = {"translate-z", 1, true},
	[W_ROTATE] = {"rotate", 1, true},
	[W_SCALE] = {"scale", 2, true},
	[W_VIEWPORT] = {"viewport", 4, false},
	[W_PLANE] = {"plane", 4, true},
	[W_SMOOTH] = {"smooth", 0, false},
	[W_FLAT] = {"flat", 0, false},
	[W_POINT_SIZE] = {"point-size", 1, false},
	[W_LINE_WIDTH] = {"line-width", 1, false},
	[W_STIPPLE] = {"stipple", 2, false},
	[W_POLYGON_STIPPLE] = {"polygon-stipple", 2, false},
	[W_POLYGON_MODE] = {"polygon-mode", 1, false},
	[W_LINE_SMOOTH] = {"line-smooth", 0, false},
};

/*
 * Applies state word w, whose values are argv[i...], to s; false with b->err
 * set on a bad value.
 */
static bool pipe_word(PipeState *s, PipeWord w, char **argv, int i, Build *b)
{
	const char *name = pipe_words[w].name;
	double v[6];
	int iv[4];
	unsigned long pat[2];
	RasterState *r = &s->raster;
	if (pipe_words[w].reals && !reals(argv, i, pipe_words[w].n, NULL, v, b))
		return false;
	switch (w) {
	case W_VIEWPORT: {
		static const char *const vn[4] = {"viewport X", "viewport Y", "viewport W", "viewport H"};
		for (int k = 0; k < 4; k++)
			if (!arg_int(argv, i + k, k < 2 ? 0 : 1, MAX_VIEWPORT, vn[k], &iv[k], b))
				return false;
		s->vx = iv[0];
		s->vy = iv[1];
		s->vw = iv[2];
		s->vh = iv[3];
		return true;
	}
	case W_POINT_SIZE:
	case W_LINE_WIDTH:
		if (!arg_int(argv, i, 1, RASTER_MAX_SIZE, name, &iv[0], b))
			return false;
		*(w == W_POINT_SIZE ? &r->point_size : &r->line_width) = iv[0];
		return true;
	case W_STIPPLE:
		if (!arg_int(argv, i, 1, RASTER_MAX_FACTOR, "stipple FACTOR", &iv[0], b) ||
		    !arg_pattern(argv, i + 1, 0xffff, "stipple PATTERN", &pat[0], b))
			return false;
		r->line_stipple = true;
		r->stipple_factor = iv[0];
		r->stipple_pattern = (uint16_t)pat[0];
		return true;
	case W_POLYGON_STIPPLE:
		if (!arg_pattern(argv, i, 0xffffffffUL, "polygon-stipple EVEN", &pat[0], b) ||
		    !arg_pattern(argv, i + 1, 0xffffffffUL, "polygon-stipple ODD", &pat[1], b))
			return false;
		r->polygon_stipple = true;
		for (int k = 0; k < 32; k++)
			r->polygon_pattern[k] = (uint32_t)pat[k % 2];
		return true;
	case W_POLYGON_MODE: {
		static const char *const modes[3] = {"fill", "line", "point"};
		for (int k = 0; k < 3; k++)
			if (!strcmp(argv[i], modes[k])) {
				r->polygon_mode = (RasterPolygonMode)k;
				return true;
			}
		snprintf(b->err, sizeof b->err, "polygon-mode '%s': expected fill, line or point", argv[i]);
		return false;
	}
	case W_SMOOTH:
	case W_FLAT:
		r->shade = w == W_SMOOTH ? RASTER_SMOOTH : RASTER_FLAT;
		return true;
	case W_LINE_SMOOTH:
		r->line_smooth = true;
		return true;
	case W_ORTHO:
	case W_FRUSTUM:
		if (v[0] == v[1] || v[2] == v[3] || (w == W_FRUSTUM && !(v[4] > 0 && v[4] < v[5]))) {
			snprintf(b->err, sizeof b->err, w == W_ORTHO ? "ortho: left = right or bottom = top"
			         : "frustum: left = right, bottom = top, or not 0 < near < far");
			return false;
		}
		s->left = v[0];
		s->right = v[1];
		s->bottom = v[2];
		s->top = v[3];
		s->frustum = w == W_FRUSTUM;
		if (s->frustum) {
			s->znear = v[4];
			s->zfar = v[5];
		}
		return true;
	case W_TRANSLATE_Z:
		s->eye_z += v[0];
		return true;
	case W_PLANE:
		if (s->nplanes == PIPE_MAX_PLANES) {
			snprintf(b->err, sizeof b->err, "at most %d clip planes", PIPE_MAX_PLANES);
			return false;
		}
		memcpy(s->plane[s->nplanes++], v, sizeof s->plane[0]);
		return true;
	case W_TRANSLATE:
		s->modelview = xf_mul(s->modelview, xf_translate(v[0], v[1]));
		return true;
	case W_ROTATE:
		s->modelview = xf_mul(s->modelview, xf_rotate(v[0]));
		return true;
	case W_SCALE:
		s->modelview = xf_mul(s->modelview, xf_scale(v[0], v[1]));
		return true;
	}
	return false;
}

/*
 * PRIM [STATE...] -- X Y RRGGBB ...: the state words (pipe_words) in any
 * order; translate, rotate and scale right-multiply the modelview as
 * OpenGL's do, so the last listed acts first on the vertices.
 */
static Trace *build_pipeline(int argc, char **argv, Build *b)
{
	ImmPrim prim;
	if (argc < 1 || !prim_lookup(argv[0], &prim)) {
		snprintf(b->err, sizeof b->err, argc < 1 ? "expected a primitive, e.g. GL_TRIANGLES"
		                                         : "unknown primitive '%s' (GL_POINTS ... GL_POLYGON)",
		         argc < 1 ? "" : argv[0]);
		return NULL;
	}
	PipeState s;
	pipe_state_init(&s, 64, 64);
	int i = 1;
	for (; i < argc && strcmp(argv[i], "--") != 0; i++) {
		int w = -1;
		for (int k = 0; k < (int)(sizeof pipe_words / sizeof pipe_words[0]); k++)
			if (!strcmp(argv[i], pipe_words[k].name))
				w = k;
		if (w < 0) {
			snprintf(b->err, sizeof b->err,
			         "unknown state '%s' (cglab --trace help lists them; '--' begins the vertices)",
			         argv[i]);
			return NULL;
		}
		int n = pipe_words[w].n;
		if (i + n >= argc) {
			snprintf(b->err, sizeof b->err, "'%s' needs %d value%s", argv[i], n, n == 1 ? "" : "s");
			return NULL;
		}
		if (!pipe_word(&s, (PipeWord)w, argv, i + 1, b))
			return NULL;
		i += n;
	}
	if (i >= argc) {
		snprintf(b->err, sizeof b->err, "expected '--' and then the vertices X Y RRGGBB ...");
		return NULL;
	}
	int nv = argc - i - 1;
	if (nv < 3 || nv % 3 || nv / 3 > MAX_PIPE_VERTS) {
		snprintf(b->err, sizeof b->err,
		         "expected 1 to %d vertices X Y RRGGBB after '--', got %d value%s", MAX_PIPE_VERTS,
		         nv, nv == 1 ? "" : "s");
		return NULL;
	}
	double xy[MAX_PIPE_VERTS][2];
	uint32_t colors[MAX_PIPE_VERTS];
	for (int k = 0; k < nv / 3; k++) {
		int at = i + 1 + 3 * k;
		if (!reals(argv, at, 2, NULL, xy[k], b) || !arg_color(argv, at + 2, "colour", &colors[k], b))
			return NULL;
	}
	return nomem(trace_pipeline(&s, prim, (const double(*)[2])xy, colors, (size_t)nv / 3), b);
}

static const Algo algos[] = {
	{"bresenham", "X0 Y0 X1 Y1", "Bresenham line: k, p_k, the pixel chosen", build_bresenham},
	{"dda", "X0 Y0 X1 Y1", "DDA line (y0 + k dy/n exactly, no drift): k, x, y, pixel", build_dda},
	{"dda-textbook", "X0 Y0 X1 Y1", "the manual's accumulating DDA (float), with its drift",
	 build_dda_textbook},
	{"dda-double", "X0 Y0 X1 Y1", "the manual's accumulating DDA in double, with its drift",
	 build_dda_textbook_double},
	{"circle", "R", "midpoint circle, first octant: k, p_k, x, y, 2x, 2y", build_circle},
	{"bresenham-circle", "R", "Bresenham circle (d0 = 3 - 2r), first octant",
	 build_circle_bresenham},
	{"cohen-sutherland", "XMIN YMIN XMAX YMAX X0 Y0 X1 Y1",
	 "Cohen-Sutherland: outcodes, AND, boundary, new endpoint, verdict", build_cohen_sutherland},
	{"liang-barsky", "XMIN YMIN XMAX YMAX X0 Y0 X1 Y1",
	 "Liang-Barsky: p_k, q_k, r_k, u1, u2 per boundary", build_liang_barsky},
	{"sutherland-hodgman", "[brtl|lrbt|ltrb] XMIN YMIN XMAX YMAX X1 Y1 X2 Y2 X3 Y3 ...",
	 "Sutherland-Hodgman: input, edge cases, output per boundary, the boundaries\n"
	 "                       in the order of their initials (brtl, the default; lrbt Hearn & Baker's)",
	 build_sutherland_hodgman},
	{"cyrus-beck", "X0 Y0 X1 Y1 CX1 CY1 CX2 CY2 CX3 CY3 ...",
	 "Cyrus-Beck against a convex clipper: p, q, r, t0, t1 per edge", build_cyrus_beck},
	{"scanline", "[even-odd|nonzero] X1 Y1 X2 Y2 X3 Y3 ...",
	 "scan-line fill (device y down): entering edges, AEL, crossings, spans", build_scanline},
	{"flood-fill", "[manual-flood|manual-boundary] PPM X Y [4|8] [FILL]",
	 "teaching flood fill of a P6 picture from seed (X, Y): order, pixel, stack;\n"
	 "                       neighbours right, left, down, up (manual-flood, the default:\n"
	 "                       the manual's FloodFill4) or right, down, left, up\n"
	 "                       (manual-boundary: its boundaryFill4 and boundaryFill8)", build_flood},
	{"boundary-fill", "[manual-flood|manual-boundary] PPM X Y BOUNDARY [4|8] [FILL]",
	 "teaching boundary fill up to colour BOUNDARY (RRGGBB)", build_boundary},
	{"span-flood-fill", "PPM X Y [4|8] [FILL]",
	 "the fast span flood fill: each segment pushed and popped, each run filled",
	 build_span_flood},
	{"span-boundary-fill", "PPM X Y BOUNDARY [4|8] [FILL]", "the fast span boundary fill",
	 build_span_boundary},
	{"transform", "STEP NUMBERS... ... X1 Y1 X2 Y2 X3 Y3 ...",
	 "each matrix, the running product, the vertices; steps: translate TX TY,\n"
	 "                       scale SX SY, scale-about SX SY PX PY, rotate DEG, rotate-cw DEG,\n"
	 "                       rotate-about DEG PX PY, reflect-x, reflect-y, reflect-origin,\n"
	 "                       reflect-diagonal, reflect-antidiagonal, reflect-line X1 Y1 X2 Y2,\n"
	 "                       shear-x SHX YREF, shear-y SHY XREF", build_transform},
	{"bezier", "T X0 Y0 X1 Y1 ...", "de Casteljau levels at t, then the Bernstein basis",
	 build_bezier},
	{"koch", "DEPTH [LENGTH]", "Koch curve: segments, lengths, the fractal dimension", build_koch},
	{"pipeline", "PRIM [STATE...] -- X Y RRGGBB ...",
	 "OpenGL pipeline: object, eye, clip, clipped, NDC, window, fragments; PRIM\n"
	 "                       GL_POINTS ... GL_POLYGON; STATE: ortho L R B T (default -1 1 -1 1),\n"
	 "                       frustum L R B T NEAR FAR, translate TX TY, rotate DEG, scale SX SY\n"
	 "                       (each right-multiplies the modelview), translate-z TZ (the eye z\n"
	 "                       of the plane z = 0, added), viewport X Y W H (default 0 0 64 64, y down),\n"
	 "                       plane A B C D (up to 6, ax+by+cz+d >= 0 kept), smooth, flat,\n"
	 "                       point-size N, line-width N (1..16), stipple FACTOR PATTERN,\n"
	 "                       polygon-stipple EVEN ODD (32-bit rows), polygon-mode\n"
	 "                       fill|line|point, line-smooth", build_pipeline},
};

static void list_algos(FILE *f)
{
	fputs("Usage: cglab --trace ALGO ARGS... [--format text|csv|md] [--max-rows N] [-o FILE]\n"
	      "Prints the trace table of one run, without a display.  ALGO is one of:\n\n", f);
	for (size_t i = 0; i < sizeof algos / sizeof algos[0]; i++)
		fprintf(f, "  %-18s %s\n  %-18s   %s\n", algos[i].name, algos[i].args, "",
		        algos[i].summary);
}

/*
 * The progress of a long table on a terminal: a line on stderr rewritten
 * in place, only when stderr is a terminal that the table does not go to.
 */
typedef struct {
	bool shown;
} Progress;

static void show_progress(void *ctx, int64_t done, int64_t total)
{
	Progress *p = ctx;
	if (done < total) {
		fprintf(stderr, "\rcglab: --trace: %" PRId64 " of %" PRId64 " rows (%d%%)", done, total,
		        (int)(100 * done / total));
		p->shown = true;
	} else if (p->shown) {
		fprintf(stderr, "\r%*s\r", 60, "");
		p->shown = false;
	}
}

/*
 * Writes the table to path (by -o's rules, app/outfile.h) or, for NULL, to
 * standard output; the exit status, with a message on stderr for 1.
 */
static int write_table(const char *path, Trace *t, TraceFormat format, int64_t max_rows,
                       const char *algo)
{
	OutFile out = {stdout, NULL, NULL, true, 0};
	char err[256];
	if (path && !outfile_open(path, &out, err, sizeof err)) {
		fprintf(stderr, "cglab: %s: %s\n", path, err);
		return 1;
	}
	Progress progress = {false};
	TraceLimits lim = {max_rows, NULL, &progress};
	if (isatty(STDERR_FILENO) && !isatty(fileno(out.f)))
		lim.progress = show_progress;
	TraceCut cut;
	TraceWriteStatus st = trace_write(out.f, t, format, &lim, &cut);
	int saved = errno;
	const char *name = path ? path : "standard output";
	if (st == TRACE_WRITE_FAILED || st == TRACE_NO_MEMORY) {
		if (path)
			outfile_abort(&out);
		fprintf(stderr, "cglab: --trace %s: %s: %s\n", algo, name,
		        st == TRACE_NO_MEMORY ? "out of memory" : strerror(saved));
		return 1;
	}
	bool committed = path ? outfile_commit(&out, err, sizeof err)
	                      : fflush(stdout) == 0 || (snprintf(err, sizeof err, "%s",
	                                                         strerror(errno)), false);
	if (!committed) {
		fprintf(stderr, "cglab: --trace %s: %s: %s\n", algo, name, err);
		return 1;
	}
	if (st == TRACE_CUT) {
		char msg[160];
		trace_cut_message(&cut, max_rows, msg, sizeof msg);
		fprintf(stderr, "cglab: --trace %s: the table was %s\n", algo, msg);
		return 1;
	}
	return 0;
}

int trace_run(int argc, char **argv)
{
	if (argc < 1) {
		fprintf(stderr, "cglab: --trace needs an algorithm (cglab --trace help lists them)\n");
		return 2;
	}
	if (!strcmp(argv[0], "help") || !strcmp(argv[0], "--help")) {
		list_algos(stdout);
		return 0;
	}
	const Algo *algo = NULL;
	for (size_t i = 0; i < sizeof algos / sizeof algos[0]; i++)
		if (!strcmp(argv[0], algos[i].name))
			algo = &algos[i];
	if (!algo) {
		fprintf(stderr, "cglab: --trace: unknown algorithm '%s' (cglab --trace help lists them)\n",
		        argv[0]);
		return 2;
	}
	/* --format, --max-rows and -o may come anywhere after the algorithm; the rest are its arguments. */
	TraceFormat format = TRACE_TEXT;
	const char *output = NULL;
	int64_t max_rows = TRACE_DEFAULT_MAX_ROWS;
	char **args = malloc((size_t)argc * sizeof *args);
	if (!args) {
		fprintf(stderr, "cglab: out of memory\n");
		return 1;
	}
	int nargs = 0;
	for (int i = 1; i < argc; i++) {
		bool is_format = !strcmp(argv[i], "--format"), is_max = !strcmp(argv[i], "--max-rows"),
		     is_out = !strcmp(argv[i], "-o") || !strcmp(argv[i], "--output");
		if ((is_format || is_out || is_max) && i + 1 >= argc) {
			fprintf(stderr, "cglab: --trace: option '%s' needs a value\n", argv[i]);
			free(args);
			return 2;
		}
		if (is_format) {
			if (!trace_format_parse(argv[++i], &format)) {
				fprintf(stderr, "cglab: --trace: bad --format '%s': expected text, csv or md\n",
				        argv[i]);
				free(args);
				return 2;
			}
		} else if (is_max) {
			if (!trace_max_rows_parse(argv[++i], &max_rows)) {
				fprintf(stderr, "cglab: --trace: bad --max-rows '%s': %s\n", argv[i],
				        trace_max_rows_expected);
				free(args);
				return 2;
			}
		} else if (is_out) {
			output = argv[++i];
		} else {
			args[nargs++] = argv[i];
		}
	}
	Build b = {{0}, false, false, max_rows};
	Trace *t = algo->build(nargs, args, &b);
	free(args);
	if (!t) {
		if (b.nomem) {
			fprintf(stderr, "cglab: --trace %s: out of memory\n", algo->name);
			return 1;
		}
		fprintf(stderr, "cglab: --trace %s: %s\n", algo->name, b.err);
		return b.runtime ? 1 : 2;
	}
	int status = write_table(output, t, format, max_rows, algo->name);
	trace_free(t);
	return status;
}
