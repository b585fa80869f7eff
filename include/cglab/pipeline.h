#ifndef CGLAB_PIPELINE_H
#define CGLAB_PIPELINE_H

/*
 * The OpenGL 1.x geometry pipeline as data, for one begin/end of a
 * primitive type (imm.h's ten): every vertex through the stages
 *     object (x, y, 0, 1)
 *     -> eye     = modelview (the 2D matrix of the imm stack, as a 4x4, with
 *                  the z translation eye_z) * object: (x_e, y_e, eye_z w_e, w_e)
 *     -> clip    = glOrtho(left, right, bottom, top, -1, 1) * eye, or
 *                  glFrustum(left, right, bottom, top, znear, zfar) * eye:
 *                  x_c = (2 n x_e + (r + l) z_e) / (r - l),
 *                  y_c = (2 n y_e + (t + b) z_e) / (t - b),
 *                  z_c = -((f + n) z_e + 2 f n w_e) / (f - n),  w_c = -z_e,
 *                  so that the division by w makes the perspective (a flat
 *                  primitive at eye_z = -d is scaled by n / d)
 *     -> primitive assembly (imm_assemble) and clipping
 *     -> NDC     = clip / w
 *     -> window  x_w = vx + (x_ndc + 1) vw / 2,  y_w = vy + (y_ndc + 1) vh / 2
 *                (GL's window frame: origin lower-left, y up; (vx, vy) the
 *                viewport's lower-left corner, as glViewport takes it), kept
 *                real: the vertex lies in fragment (floor x_w, floor y_w)
 *     -> fragments, by the rasterization state and the rules of raster.h
 *                (the specification's), kept within the viewport (as if
 *                glScissor were set to it).
 *
 * Clipping keeps the part of each primitive inside every active half-space:
 * the view volume -w <= x, y, z <= w in clip coordinates (the planes named
 * -x, +x, -y, +y, -z, +z, tested in that order), then the user planes
 * (glClipPlane) a x + b y + c z + d >= 0 in eye coordinates, as OpenGL
 * holds them (a plane given in object coordinates is transformed by the
 * inverse modelview when it is set; here it is given in eye coordinates).
 * Points are kept or dropped; lines are clipped parametrically, each plane
 * raising t0 or lowering t1 to d0 / (d0 - d1) (d the signed distance);
 * triangles, quads and polygons by Sutherland-Hodgman, one plane at a time,
 * a new vertex at t = dS / (dS - dP) on edge S -> P.  A new vertex's eye
 * and clip coordinates and its colour (components 0..255 as reals) are
 * interpolated linearly in t, and reach the rasterizer so, unrounded; a
 * primitive's flat colour is its provoking vertex's (imm_provoking, GL's
 * rule), clipping notwithstanding.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/imm.h"
#include "cglab/raster_state.h"
#include "cglab/xform.h"

enum {
	PIPE_MAX_PLANES = 6,
	PIPE_VIEW_PLANES = 6,
	PIPE_ORIGINAL = -1, /* PipeVertex.plane of a vertex that was not made by clipping */
};

typedef struct {
	Mat3 modelview;
	double eye_z;                    /* the eye z of the plane z = 0: the modelview's z translation */
	bool frustum;                    /* glFrustum, not glOrtho */
	double left, right, bottom, top; /* glOrtho's (near -1 and far 1) or glFrustum's */
	double znear, zfar;              /* glFrustum's, 0 < znear < zfar */
	int vx, vy, vw, vh;              /* glViewport's: lower-left corner and size, window coordinates */
	int nplanes;                     /* 0..PIPE_MAX_PLANES user planes */
	double plane[PIPE_MAX_PLANES][4];
	RasterState raster;
} PipeState;

typedef struct {
	double eye[4], clip[4];
	double color[3];
	int plane;     /* PIPE_ORIGINAL, or the plane that made it: 0..5 view volume, 6.. user */
	size_t source; /* the input vertex it is, or the one before it on the cut edge */
	double t;      /* where on that edge (0 for an original vertex) */
} PipeVertex;

typedef struct {
	size_t piece;            /* the assembled primitive it belongs to */
	PipeVertex v;
	double ndc[3];
	double win[2];           /* window coordinates, GL's frame */
	int px, py;              /* the fragment the vertex lies in: floor(win) */
} PipeOut;

typedef struct {
	size_t piece;
	int x, y;                /* window coordinates, GL's frame */
	double rgb[3];           /* the colour as interpolated, 0..255 a component */
	uint32_t color;          /* the colour written: raster_color(rgb) */
	unsigned coverage;
} PipeFrag;

typedef struct {
	ImmPrim prim;
	size_t nin;
	double (*object)[2];   /* input object coordinates */
	PipeVertex *in;        /* input vertices, through eye and clip */
	size_t npieces;        /* assembled primitives */
	size_t nout;
	PipeOut *out;          /* the vertices after clipping, piece by piece */
	size_t nfrag;
	PipeFrag *frags;       /* in the order the rasterizer made them */
	size_t cap_out, cap_frag;
} PipeRun;

/* pipe_state_init: identity modelview, eye_z 0, ortho [-1,1]^2, viewport (0, 0, w, h), default raster state. */
void pipe_state_init(PipeState *s, int width, int height);

const char *pipe_plane_name(int plane); /* "-x" ... "+z", "user 1" ... "user 6" */

/* The signed distance of v to plane p (0..5 view volume, 6.. user): >= 0 kept. */
double pipe_plane_distance(const PipeState *s, int plane, const PipeVertex *v);

/* pipe_projection is the projection as the 4x4 matrix P, clip = P eye (row-major). */
void pipe_projection(const PipeState *s, double p[4][4]);

/* pipe_vertex takes an object point and colour (0xRRGGBB) to eye and clip coordinates. */
PipeVertex pipe_vertex(const PipeState *s, double x, double y, uint32_t color);

/* pipe_window takes v's clip coordinates to NDC and to window coordinates (GL's frame, not rounded). */
void pipe_window(const PipeState *s, const PipeVertex *v, double ndc[3], double win[2]);

/*
 * pipe_clip_polygon clips the closed polygon in[0..n-1] against every
 * active plane; *out receives a malloc'ed array (free it) and the count is
 * returned.  Returns SIZE_MAX when memory ran out.
 */
size_t pipe_clip_polygon(const PipeState *s, const PipeVertex *in, size_t n, PipeVertex **out);

/* pipe_clip_line clips a-b in place; false when nothing is left. */
bool pipe_clip_line(const PipeState *s, PipeVertex *a, PipeVertex *b);

/* pipe_clip_point: true when v is inside every active plane. */
bool pipe_clip_point(const PipeState *s, const PipeVertex *v);

/*
 * pipe_run takes n vertices (x, y, 0xRRGGBB each) of primitive prim through
 * every stage into run (free it with pipe_run_free, even on failure).
 * False only when memory ran out.
 */
bool pipe_run(const PipeState *s, ImmPrim prim, const double (*xy)[2], const uint32_t *colors,
              size_t n, PipeRun *run);
void pipe_run_free(PipeRun *run);

#endif
