#ifndef CGLAB_EXERCISE_H
#define CGLAB_EXERCISE_H

/*
 * Predict-then-reveal exercises: a task for an algorithm that steps,
 * generated from a seed (a student's roll number), and the marking of a
 * student's answer table against the task's trace table (cglab/trace.h).
 *
 * Generation.  A task is drawn with SplitMix64 (prng.h) from the seed
 * alone, so the same seed gives the same task on every machine.  Every
 * task's table has 10 to 20 rows, and the draws aim at the cases an exam
 * asks about:
 *   lines (bresenham, dda): 10-20 rows; a steep (y-major) line, endpoints
 *     given against the walk's direction (the walk exchanges them), a
 *     falling minor coordinate, each drawn with probability 1/2; and with
 *     probability 1/2 a line with a tie (Bresenham: p_k = 0 at some step;
 *     DDA: a minor value exactly half way, .5), where the line's lengths
 *     allow one;
 *   circles (circle, bresenham-circle): a radius whose first octant takes
 *     10-20 rows; for the midpoint circle, with probability 1/2 one whose
 *     walk meets p_k = 0 (a tie of the rule; the Bresenham circle's d_k is
 *     odd, never 0);
 *   scanline: a triangle or quadrilateral of 10-20 scan lines, its
 *     vertices in turn in different quadrants about a centre (a simple
 *     polygon), with probability 1/2 a concave quadrilateral.
 * A clipper's or a Koch curve's table is short by nature (a clip has at
 * most five iterations or four boundaries; Koch's segments grow as 4^n),
 * so there a step is one question a row asks (exercise_steps), and every
 * task has 10 to 20 of them:
 *   cohen-sutherland: 4 an iteration (the outcodes, the boundary, the new
 *     endpoint, the verdict): a window and a segment clipped in 3 to 5
 *     iterations, so that both endpoints are mostly outside, rejected
 *     after a clip with probability 1/3;
 *   liang-barsky: 5 a boundary (p, q, r, u1, u2): a window and a segment
 *     not rejected at the first boundary, both endpoints outside with
 *     probability 3/4;
 *   sutherland-hodgman: for each boundary the case of each input edge and
 *     the output list: a window and a triangle or quadrilateral across it;
 *   koch: 4 a depth after the first (segments, segment length, total
 *     length, points): depth 3 to 5 on a segment of length 3^depth
 *     times 1 or 2, so that every length is whole;
 *   bezier: one a point of de Casteljau's levels after the control
 *     polygon (n (n - 1) / 2 of n points): 5 or 6 control points in
 *     [0, 40] x [0, 30], t = 0.5 half the time (the exam's), else 0.25,
 *     0.75, 0.4 or 0.6.  The key is --trace bezier's first table, the
 *     levels; the Bernstein table after it is a check, not a question;
 *   transform: 2 a step (its matrix, the product so far) and 2 a vertex
 *     (x', y'), on two tables, the steps' then the vertices': 2 to 4
 *     steps, each of the 14 kinds of trace_xform.h with probability 1/14,
 *     on a triangle or quadrilateral in [1, 15] x [1, 15] (10 to 16
 *     steps in all; the polygon is drawn first, then the number of steps,
 *     then each step's kind and numbers).  The numbers keep every entry a short decimal:
 *     angles 90, 180 or 270 degrees, factors 2, 3, 0.5 or -1 (scales) and
 *     1, 2, 0.5 or -1 (shears), whole translations, pivots and mirror
 *     lines, a pivot half the time one of the polygon's vertices (the
 *     exam's "about the vertex A");
 *   pipeline: 2 an input vertex (eye, clip) and 4 a vertex after
 *     assembly (clip, NDC, window, fragment), on the first two tables of
 *     --trace pipeline (the fragments' table, hundreds of rows for a
 *     triangle, is no question): 2 or 3 vertices of GL_POINTS, GL_LINES,
 *     GL_LINE_STRIP, GL_LINE_LOOP or one of the triangles' primitives, in
 *     [0, 12] x [0, 12]; 1 or 2 modelview words (translations in
 *     [-4, 4], not both 0, scales 2, 0.5 or -1 an axis, rotations by 90,
 *     180 or 270); glOrtho
 *     with a width and height of 4, 5, 8, 10 or 20, or (half the tasks)
 *     a symmetric glFrustum with near 1 or 2 and the plane moved to a
 *     whole z between near and far; a viewport of whole numbers.  Every
 *     vertex lies inside the view volume (nothing is clipped: the stages
 *     are the question, not the clipping), and every cell of both tables
 *     is a decimal of at most 3 digits after the point.
 *   flood-fill, boundary-fill, span-flood-fill: one a row (a pixel set; a
 *     stack operation or a run filled), 10-20 rows: a region of 10-20
 *     pixels (the span fill's: of 10-20 steps) on a picture of
 *     EXERCISE_PIC_W x EXERCISE_PIC_H pixels, white, the region's outline
 *     black (every pixel 8-adjacent to the region and not in it, so that
 *     neither connectivity leaks).  The draws, in order: the shape, a
 *     rectangle, an L (a corner cut away) or a notched rectangle (a notch
 *     cut into one side), each with probability 1/3; its width 3-6 and
 *     height 3-5; the cut's width and height (at least one pixel of the
 *     rectangle left on each side of a notch) and the corner or side;
 *     the position, the region in [1, 8] x [1, 6]; for a seed fill
 *     8-connected with probability 1/2 (the span fill is 4-connected: an
 *     8-connected one pushes each run's widened line both ways, more than
 *     20 rows for a 3 x 3 square already), and the manual-boundary order
 *     (boundaryFill4/8) with probability 1/2 (boundary-fill) or 1/4
 *     (flood-fill); with probability 1/2 an island, one pixel of the
 *     region blue, EXERCISE_ISLAND (a flood fill goes round it, a
 *     boundary fill paints it, a span fill's line is split in two runs);
 *     the seed, one of the region's other pixels.  The fill colour is
 *     --trace's default, #ff0000.
 * A candidate that does not fit is drawn again, so the draws of a seed
 * are still fixed.
 * The drawing order of the draws is part of the contract (the test pins a
 * table of seed -> task): change it and every student's task changes.
 *
 * Marking.  A student's row k is compared cell by cell with the key's row
 * k: each cell is read as words and numbers; the words must match (case
 * and spaces aside), integers of the key exactly, the key's other numbers
 * within EXERCISE_TOLERANCE.  A key's "-" (none: a span fill's direction
 * at a fill, a clip's boundary at a verdict, no edge entering, Koch's
 * dimension at depth 0) is right written "-" or left blank.  A seed
 * fill's stack that the key cuts, "(6, 4) (5, 4) (5, 3) (6, 3) +1 more",
 * is right cut so or written whole, every frame of the run's stack (not
 * of the cut text), and Mark.cut gives the whole stack.  Liang-Barsky's
 * boundary is right by any of its names: the key's word (left, right,
 * bottom, top), its line as textbooks write it (x = xmin, x = xmax, y =
 * ymin, y = ymax; xwmin ... as Hearn and Baker do) or with the window's
 * value (x = 19), or the word and the line ("left x = xmin"), case,
 * blanks, underscores, colons, commas and brackets aside.  The given
 * columns (exercise_col_given) are not marked.  A tie accepts either
 * pixel: Bresenham's p_k = 0 either candidate (and the rows after follow the student's
 * choice: a walk that takes ties the other way, "p > 0 steps
 * diagonally", is right throughout), the DDA's .5 either rounding, the
 * midpoint circle's p_k = 0 E or SE (the rows after on the student's
 * walk: "p <= 0: E" is right throughout).  A Cohen-Sutherland outcode
 * (code0, code1, and) is four bits TBRL and is compared as four bits:
 * "101" is not "0101" (Mark.not_four_bits says so).  A de Casteljau level
 * after the control polygon is right when it is the key's or when it is
 * the level worked from the student's own level before (each point within
 * EXERCISE_TOLERANCE of (1 - t) P_i + t P_(i+1) of the student's points):
 * the student's algorithm is the reference, so rounding to two decimals
 * at every level is right throughout (the key's exact points drift from
 * such a table by up to about 0.025 by level 5), and a slip at one level
 * is wrong at that level only, the levels after it worked from it.
 * An answer file's cell that is no answer of its column's kind (empty
 * where the key has no "-", not a number in a column of numbers, not
 * points "(x, y) (x, y) ..." in a column of points, as Bezier's "abc") is
 * not marked at all: --answers names it malformed (cglab(1)).
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "cglab/pipeline.h"
#include "cglab/trace.h"
#include "cglab/trace_xform.h"

typedef enum {
	EXERCISE_BRESENHAM,
	EXERCISE_DDA,
	EXERCISE_CIRCLE,
	EXERCISE_BRESENHAM_CIRCLE,
	EXERCISE_COHEN_SUTHERLAND,
	EXERCISE_LIANG_BARSKY,
	EXERCISE_SUTHERLAND_HODGMAN,
	EXERCISE_SCANLINE,
	EXERCISE_KOCH,
	EXERCISE_BEZIER,
	EXERCISE_TRANSFORM,
	EXERCISE_PIPELINE,
	EXERCISE_FLOOD_FILL,
	EXERCISE_BOUNDARY_FILL,
	EXERCISE_SPAN_FLOOD_FILL,
	EXERCISE_ALGO_COUNT,
} ExerciseAlgo;

enum {
	EXERCISE_MIN_ROWS = 10,
	EXERCISE_MAX_ROWS = 20,
	EXERCISE_MAX_POLY = 4,
	EXERCISE_MAX_CTRL = 6,
	EXERCISE_MAX_XFORM = 4,
	EXERCISE_MAX_MV = 2,
	EXERCISE_PIC_W = 10,
	EXERCISE_PIC_H = 8,
	EXERCISE_SEED_MAX = 2147483647, /* seeds are 0 to this: a roll number, an int */
};

/* pipeline: a modelview word of --trace pipeline, as OpenGL's glTranslate, glScale, glRotate. */
typedef enum { MV_TRANSLATE, MV_SCALE, MV_ROTATE, MV_COUNT } ExerciseMvKind;

/* A fill task's picture: its pixels' kinds, and their colours (0xRRGGBB). */
typedef enum {
	PIC_BACKGROUND,
	PIC_OUTLINE,
	PIC_ISLAND,
} PicPixel;

#define EXERCISE_BACKGROUND 0xffffffu
#define EXERCISE_OUTLINE 0x000000u
#define EXERCISE_ISLAND 0x0000ffu
#define EXERCISE_FILL_COLOR 0xff0000u

/* Reals of the key are accepted this close (two decimals, rounded or cut). */
#define EXERCISE_TOLERANCE 0.01

typedef struct ExerciseTask {
	ExerciseAlgo algo;
	uint64_t seed;
	int x0, y0, x1, y1;         /* lines; the clipped segment */
	int r;                      /* circles */
	int xmin, ymin, xmax, ymax; /* clippers: the window */
	int npoly;                  /* sutherland-hodgman, scanline: the polygon */
	int px[EXERCISE_MAX_POLY], py[EXERCISE_MAX_POLY];
	int depth, length;          /* koch */
	int nctrl;                  /* bezier: the control points, and t in hundredths */
	int cx[EXERCISE_MAX_CTRL], cy[EXERCISE_MAX_CTRL];
	int t100;
	int nxform;                 /* transform: the steps, then the polygon's vertices */
	XformStep xform[EXERCISE_MAX_XFORM];
	int prim;                   /* pipeline: an ImmPrim on the vertices px, py (npoly) */
	int nmv;                    /* pipeline: the modelview's words, the last acting first */
	ExerciseMvKind mv_kind[EXERCISE_MAX_MV];
	double mv[EXERCISE_MAX_MV][2]; /* translate x y, scale x y, rotate degrees */
	int eye_z;                  /* pipeline: translate-z (frustum only) */
	bool frustum;               /* pipeline: glFrustum, not glOrtho */
	int proj[6];                /* left, right, bottom, top (and near, far: frustum) */
	int vp[4];                  /* the viewport x, y, width, height */
	/* fills: the seed is (x0, y0) */
	int conn;                   /* 4 or 8 */
	int order;                  /* the seed fills' FillOrder (fill_order.h) */
	unsigned char pic[EXERCISE_PIC_H][EXERCISE_PIC_W]; /* PicPixel */
} ExerciseTask;

/* exercise_name is the algorithm's --trace name ("bresenham", ...). */
const char *exercise_name(ExerciseAlgo a);
/* exercise_lookup finds an algorithm by its --trace name. */
bool exercise_lookup(const char *name, ExerciseAlgo *out);

/* exercise_generate draws the task of seed for algorithm a. */
void exercise_generate(ExerciseAlgo a, uint64_t seed, ExerciseTask *t);

/*
 * exercise_args writes the task as `cglab --trace ALGO`'s arguments ("20
 * 10 30 18"); a fill's name picture as the picture's file.
 */
void exercise_args(const ExerciseTask *t, const char *picture, char *buf, size_t len);

/* exercise_has_picture tells whether a's tasks are on a picture (the fills). */
bool exercise_has_picture(ExerciseAlgo a);

/*
 * exercise_picture makes out the task's picture (a new canvas, to be
 * freed with canvas_free); false when memory runs out.
 */
bool exercise_picture(const ExerciseTask *t, Canvas *out);

/* exercise_statement writes the task in one sentence, as a sheet asks it. */
void exercise_statement(const ExerciseTask *t, char *buf, size_t len);

/* exercise_pipe_state is a pipeline task's state, as --trace pipeline reads its words. */
void exercise_pipe_state(const ExerciseTask *t, PipeState *s);

/* exercise_pipe_color is a pipeline task's vertex i's colour (0xRRGGBB, given, not asked). */
uint32_t exercise_pipe_color(int i);

/* exercise_key is the task's trace table (NULL when memory runs out). */
Trace *exercise_key(const ExerciseTask *t);

/*
 * exercise_steps is the number of steps of key, the table of a task of
 * algorithm a: its rows, or for a clipper and Koch its cells after the
 * first column (see above).
 */
int64_t exercise_steps(ExerciseAlgo a, const Trace *key);

/*
 * exercise_col_given tells whether column col of table number table of a
 * task's key (0 the key itself, 1 the table after it) is given by the
 * statement and not asked: transform's step column (the step's kind and
 * numbers, spelled out as matrices) and its vertex table's x and y (the
 * polygon's own vertices); pipeline's object point and colour, and after
 * assembly its piece (the primitive a vertex is in: column 0, where other
 * tables have their k), its vertex (the rows' label) and the vertex's
 * source and colour; Liang-Barsky's note (the rule a boundary applies,
 * "entering: u1 = max(u1, r)").  A row's k is never given.  A given
 * column is printed on the blank sheet, and not marked: its cell may be
 * empty, abbreviated or anything.
 */
bool exercise_col_given(ExerciseAlgo a, int table, size_t col);

/*
 * exercise_row_given tells whether row row of table number table of a
 * task's key is given whole by the statement, and printed on the blank
 * sheet as the given columns are: Bezier's level 0 (the control points)
 * and Koch's n = 0 (the segment itself).  --answers takes a table without
 * it (not missing); written, it is marked as the other rows.
 */
bool exercise_row_given(ExerciseAlgo a, int table, int64_t row);

/*
 * exercise_step_words writes at buf a composite's step in the words of a
 * textbook, as the statement says it: "a translation with tx = 2, ty = -3",
 * "a rotation through 90 degrees anticlockwise about (3, 4)", "a reflection in the
 * line y = x", "a reflection in the line x = 7", "a shear in y
 * (y' = y + 2x)", "a shear in x (x' = x - (y - 1))".
 */
void exercise_step_words(const XformStep *s, char *buf, size_t len);

/*
 * exercise_given_text writes at buf what a sheet prints in the given cell
 * (row, col) of table number table of task t's key where it is not the
 * key's own text, and says whether it does: transform's step column, the
 * step in words (exercise_step_words), a step about a point with its
 * factors, "... about (0, 2) = T(0, 2) S(0.5, -1) T(0, -2)".  The key's
 * cell keeps --trace's words ("scale-about 0.5 -1 about (0, 2) = ...").
 */
bool exercise_given_text(const ExerciseTask *t, int table, int64_t row, size_t col, char *buf,
                         size_t len);

/*
 * exercise_sheet_title writes at buf what a blank sheet asks of table
 * number table (after the first) of key, a task's key of algorithm a,
 * where its own title would not say it (transform's vertices: "each vertex
 * after the 4 steps", the vertices before being given); false where the
 * table's title stands.
 */
bool exercise_sheet_title(ExerciseAlgo a, int table, const Trace *key, char *buf, size_t len);

/*
 * exercise_label_col is the column of table number table of a task's key
 * that names its rows (a row's k): 0, but pipeline's second table's
 * "vertex" (its first column, "piece", repeats in the rows of one
 * primitive, and is given).  The label column is not marked: rows are
 * found by it.
 */
size_t exercise_label_col(ExerciseAlgo a, int table);

/* The marking of one answer table, row by row. */
typedef enum {
	MARK_RIGHT,
	MARK_RIGHT_TIE, /* right, the tie taken the other way */
	MARK_WRONG,
} MarkVerdict;

typedef struct {
	MarkVerdict verdict;
	size_t col;                       /* MARK_WRONG: the first wrong cell */
	TraceCell expected[TRACE_MAX_COLS]; /* the row the rule gives here */
	bool tie;                         /* the step is a tie ... */
	TraceCell other[TRACE_MAX_COLS];  /* ... and this row is right too (bezier: carried) */
	bool not_four_bits;               /* MARK_WRONG at an outcode not written as four bits */
	bool carried;                     /* bezier: MARK_WRONG at the points (col 1), and other
	                                     is the level worked from the student's level before,
	                                     not the key's expected: both are answers to name */
	bool cut;                         /* a seed fill's stack (col 4) the key cuts, "+N more":
	                                     other[4] is the whole stack, right as well */
} Mark;

typedef struct ExerciseMarker ExerciseMarker;

/* exercise_marker_new marks answers to t's key (NULL when memory runs out). */
ExerciseMarker *exercise_marker_new(const ExerciseTask *t);
void exercise_marker_free(ExerciseMarker *m);
/* The key's table, owned by the marker: its columns, rows and notes. */
Trace *exercise_marker_key(ExerciseMarker *m);

/*
 * exercise_mark marks row k = 0, 1, ... in turn, of the key's first table
 * and then of each table after it (transform: the steps, then the
 * vertices): cells are the student's texts, as many as that table's
 * columns, or NULL for a missing row (the walk then goes on as the key
 * does).  false only when memory ran out.
 */
bool exercise_mark(ExerciseMarker *m, const char *const *cells, Mark *out);

/* exercise_cell_matches tells whether a student's text is right for the key's cell. */
bool exercise_cell_matches(const TraceCell *key, const char *answer);

/*
 * exercise_outcode_matches tells whether answer is the key's outcode
 * written as exactly four bits (blanks around them aside): how
 * exercise_mark marks Cohen-Sutherland's outcode columns.
 */
bool exercise_outcode_matches(const TraceCell *key, const char *answer);

/*
 * exercise_read_points reads a cell of points into p (at most max): "(x,
 * y) (x, y) ..." as the key writes them, blanks aside, or with bare "x y x
 * y ..." (a text typed in the window, its brackets and commas made
 * blanks).  The number of points, or -1 when the text is not that.
 */
int exercise_read_points(const char *text, bool bare, PointF *p, int max);

/* The most points of a level exercise_level_worked reads (a typed text holds fewer). */
enum { EXERCISE_LEVEL_MAX = 128 };

/*
 * exercise_level_worked is the de Casteljau rule (see Marking above) by
 * which --answers (exercise_mark) and the window's exercise alike take a
 * level after the control polygon that is not the key's: answer (points,
 * read as exercise_read_points reads them) is right when it is the level
 * worked at t from prev, the level before (nprev points: the student's
 * own, or the key's where the student's is not that many points), each
 * coordinate within EXERCISE_TOLERANCE of prev_i + t (prev_(i+1) -
 * prev_i).  answer may be NULL (false).  worked, if not NULL, receives
 * the level worked, nprev - 1 points.
 */
bool exercise_level_worked(const PointF *prev, size_t nprev, double t, const char *answer,
                           bool bare, PointF *worked);

#endif
