#ifndef CGLAB_PIPEVIEW_H
#define CGLAB_PIPEVIEW_H

/*
 * The pipeline view of the Primitives lab: one primitive (imm.h's types)
 * taken through the OpenGL stages of pipeline.h one at a time, each stage
 * shown with its rule (the notes of trace_pipeline, the very text
 * `cglab --trace pipeline` prints) and its vertex table (the trace table
 * of that stage, from the same trace):
 *
 *   stage  shows                                        table
 *   0      object coordinates, as glVertex gave them    i, object, eye, clip
 *   1      eye coordinates, the glOrtho box in them     (the same)
 *   2      clip coordinates, the view volume            (the same)
 *   3      after clipping: new vertices marked          piece, vertex, from, clip, NDC, ...
 *   4      normalised device coordinates                (the same)
 *   5      window coordinates in the viewport           (the same)
 *   6      the fragments, each in its colour            k, piece, x, y, colour, coverage
 *   7      the framebuffer: fragments written, blended  (the same)
 *
 * Stages 0 to 4 are diagrams of their coordinate space fitted into the
 * stage area; stages 5 to 7 are the run's own pixels: its viewport is the
 * stage area, so the zoom magnifies the very fragments the table lists.
 */

#include <stdbool.h>

#include "cglab/canvas.h"
#include "cglab/pipeline.h"
#include "cglab/trace.h"
#include "labs/primitives/clipplanes.h"
#include "ui/label.h"
#include "ui/zoom.h"

typedef enum {
	STAGE_OBJECT,
	STAGE_EYE,
	STAGE_CLIP,
	STAGE_CLIPPED,
	STAGE_NDC,
	STAGE_WINDOW,
	STAGE_FRAGMENTS,
	STAGE_FRAMEBUFFER,
	PIPE_STAGES
} PipeStage;

/* One primitive and the state it goes through. */
typedef struct {
	PipeState state;
	ImmPrim prim;
	size_t n;
	const double (*xy)[2];
	const uint32_t *colors;
	const ClipPlanes *planes; /* the user planes as drawn (NDC), or NULL */
	/*
	 * GL's window on the canvas (raster.h's map, moved): its lower-left
	 * corner at canvas column left, its row y = 0 the canvas row height - 1.
	 * The whole canvas (left 0, height the canvas's) but for a posed task,
	 * whose window is the pipeline view's stage area; 0 <= left and height
	 * at most the canvas's.
	 */
	int left, height;
} PipeInput;

const char *pipeview_stage_name(PipeStage st);

/*
 * pipeview_layout splits a canvas of width x height: the stage area (the
 * diagrams, and the viewport of the run) under the caption and the rule,
 * and the table band along the bottom.
 */
void pipeview_layout(int width, int height, Rect *area, Rect *table);

/* pipeview_table is the table of trace_pipeline's chain t that stage st shows. */
Trace *pipeview_table(Trace *t, PipeStage st);

/*
 * pipeview_steps_table puts before trace_pipeline's chain (which it takes)
 * a table of the view's steps, row k the step to stage k + 1: its name,
 * which of the chain's tables it shows and how many rows that has; so the
 * shell's table panel highlights the stage just taken.  NULL (and the chain
 * freed) when memory runs out.
 */
Trace *pipeview_steps_table(Trace *chain);

/* pipeview_draw draws stage st of in on c (cleared by the caller); false when memory ran out. */
bool pipeview_draw(const PipeInput *in, PipeStage st, Canvas *c);

/* pipeview_framebuffer writes run's fragments into c, blending by coverage as raster.h states. */
void pipeview_framebuffer(const PipeRun *run, Canvas *c);

/*
 * pipeview_window makes w the view of c that is in's GL window, by
 * raster.h's map: w's lower-left pixel is fragment (0, 0); c's clip kept.
 */
void pipeview_window(const PipeInput *in, const Canvas *c, Canvas *w);

/* pipeview_canvas_pixel is the canvas pixel of fragment (x, y) of in's window. */
Point pipeview_canvas_pixel(const PipeInput *in, int x, int y);

/* pipeview_focus is the canvas pixel a stage is about: the first clipped vertex's, or the area's centre. */
Point pipeview_focus(const PipeInput *in, PipeStage st, Rect area);

/* pipeview_overlay draws over the magnifier the clipped primitives' exact edges in window coordinates. */
void pipeview_overlay(const PipeInput *in, PipeStage st, const ZoomView *v, Canvas *c);

/*
 * pipeview_vertex_label marks canvas pixel p and writes "v<i>" beside it:
 * above right, or, given spots, in the first free place around it (label.h).
 */
void pipeview_vertex_label(Canvas *c, Labels *spots, Point p, size_t i);

#endif
