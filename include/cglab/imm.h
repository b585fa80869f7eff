#ifndef CGLAB_IMM_H
#define CGLAB_IMM_H

/*
 * A small immediate-mode layer after OpenGL 1.x: imm_begin(prim), vertices,
 * imm_end(), a model-view matrix stack and an orthographic world-to-device
 * mapping (gluOrtho2D).  The other labs' scenes are drawn through it.
 *
 * Vertices are transformed by the top of the stack, then by the projection,
 * then rounded to the nearest device pixel (halves up).  Primitives are then
 * drawn with the core's rasterizers:
 *   points            a point_size x point_size square centred on the pixel;
 *   line primitives   Bresenham lines (line.h), both endpoints lit;
 *   filled primitives the scan-line rule of polyfill.h (even-odd), so two
 *                     triangles sharing an edge light every pixel once, or,
 *                     in IMM_OUTLINE mode, their edges as lines.
 * Shading is flat: a primitive takes the colour of its provoking vertex
 * (imm_provoking), as OpenGL does.
 *
 * The rasterization state of raster.h (imm_raster) changes this: when any
 * of it differs from raster_defaults (smooth shading, line width, line or
 * polygon stipple, polygon mode LINE or POINT, antialiased lines), each
 * piece goes to raster.h's rasterizer (OpenGL's rules) instead, each vertex
 * at the centre of its device pixel (raster.h's canvas map), with the
 * provoking vertex's colour as the flat colour, the stipple counter reset
 * at each begin and
 * for each GL_LINES segment and running on along strips and loops.  Points
 * keep imm_point_size's size; IMM_OUTLINE is polygon mode LINE.  The
 * default state draws exactly as described above.
 *
 * Misuse (a vertex outside begin/end, nested begin, stack overflow or
 * underflow) draws nothing and sets an error that imm_error reports.
 */

#include <stddef.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "cglab/raster_state.h"
#include "cglab/xform.h"

typedef enum {
	IMM_POINTS,
	IMM_LINES,
	IMM_LINE_STRIP,
	IMM_LINE_LOOP,
	IMM_TRIANGLES,
	IMM_TRIANGLE_STRIP,
	IMM_TRIANGLE_FAN,
	IMM_QUADS,
	IMM_QUAD_STRIP,
	IMM_POLYGON,
	IMM_PRIM_COUNT
} ImmPrim;

typedef enum {
	IMM_FILL,
	IMM_OUTLINE,
} ImmPolygonMode;

typedef enum {
	IMM_OK = 0,
	IMM_ERR_NOT_IN_BEGIN,
	IMM_ERR_IN_BEGIN,
	IMM_ERR_STACK_OVERFLOW,
	IMM_ERR_STACK_UNDERFLOW,
	IMM_ERR_NOMEM,
	IMM_ERR_BAD_VALUE,
} ImmError;

enum { IMM_STACK_DEPTH = 32 };

/*
 * One assembled primitive: a point (1 index), a segment (2), a triangle (3),
 * a quad (4), or the whole vertex list as one polygon (count 0).
 */
typedef struct {
	unsigned count;
	size_t idx[4];
} ImmPiece;

typedef struct {
	Canvas *canvas;
	Mat3 projection;
	Mat3 stack[IMM_STACK_DEPTH];
	int depth; /* index of the top of the stack */
	ImmPrim prim;
	bool inside;
	ImmPolygonMode mode;
	int point_size;
	uint32_t color;
	Point *verts;       /* device positions of the current begin/end */
	uint32_t *colors;   /* their colours */
	size_t nverts, cap;
	ImmError error;
	RasterState raster; /* raster_defaults unless imm_raster set it */
} Imm;

/* imm_init binds a canvas; the projection maps world = device pixels. */
void imm_init(Imm *g, Canvas *c);
void imm_free(Imm *g);

/* imm_error returns the first error since the last call, and clears it. */
ImmError imm_error(Imm *g);

const char *imm_prim_name(ImmPrim p);

/*
 * imm_assemble groups n vertices of primitive p into pieces, as OpenGL does:
 * triangle strips keep a consistent winding (odd triangles use n+1, n, n+2),
 * fans share vertex 0, quad strips take (2k, 2k+1, 2k+3, 2k+2), leftover
 * vertices that make no whole primitive are ignored.  Writes at most cap
 * pieces and returns how many there are.
 */
size_t imm_assemble(ImmPrim p, size_t n, ImmPiece *out, size_t cap);

/*
 * imm_provoking is the vertex whose colour a flat-shaded piece takes, by
 * OpenGL's table of provoking vertices: the first of a polygon, the second
 * of a segment (so the closing segment (n-1, 0) of a line loop takes vertex
 * 0), the last of every triangle and quad (vertex i + 2 of strip and fan
 * triangle i, 2i + 3 of quad-strip quad i, whatever the winding order).
 */
size_t imm_provoking(const ImmPiece *pc);

/*
 * imm_ortho maps the world rectangle [left,right] x [bottom,top] (y up)
 * onto the whole canvas: left -> x 0, right -> x width, top -> y 0,
 * bottom -> y height, as gluOrtho2D does with the viewport.
 */
void imm_ortho(Imm *g, double left, double right, double bottom, double top);

void imm_load_identity(Imm *g);
void imm_push(Imm *g);
void imm_pop(Imm *g);
void imm_mult(Imm *g, Mat3 m);
void imm_translate(Imm *g, double tx, double ty);
void imm_rotate(Imm *g, double degrees);
void imm_scale(Imm *g, double sx, double sy);
Mat3 imm_top(const Imm *g);

void imm_color(Imm *g, uint32_t color);
void imm_point_size(Imm *g, int size);
void imm_polygon_mode(Imm *g, ImmPolygonMode mode);

/* imm_raster sets the rasterization state (copied, its numbers clamped to their ranges). */
void imm_raster(Imm *g, const RasterState *s);

/* imm_project maps a world point to its (rounded) device pixel. */
Point imm_project(const Imm *g, double x, double y);

void imm_begin(Imm *g, ImmPrim p);
void imm_vertex(Imm *g, double x, double y);
void imm_end(Imm *g);

#endif
