#ifndef CGLAB_RUNVIEW_H
#define CGLAB_RUNVIEW_H

/*
 * A student's run against the reference, for `cglab --check KIND FILE
 * --show`: the case that failed first, shown in the lab of its algorithm
 * (Lines, Circles) under the shared stepper, magnifier and table.
 *
 * A run is a sequence of steps in the checker's sense: for a line, one
 * pixel each (the student's j-th putpixel against the reference's j-th
 * pixel); for a circle, one first-octant decision each (the student's
 * pixels that fold onto the j-th new octant point against the reference's
 * eight symmetric images); for an ellipse, one first-quadrant point of the
 * walk each (the student's pixels that fold onto it against its four
 * images), then the student's points on no step of it.  Coordinates are the student's own window
 * pixels (graphics.h: origin top left, y down); the view adds an offset
 * that brings the case onto the canvas.
 *
 * In the picture a pixel both plotted is white, one only the student
 * plotted orange, one only the reference plotted sky blue.  In the
 * magnifier, marks with a shape and a colour each (theme.h's
 * colour-blind-safe set): the student's pixels a filled orange square in
 * the cell, the reference's a sky-blue outline round the cell, the ideal
 * line or circle grey, the current step a yellow ring on the student's
 * pixel, and the first wrong step a vermilion outline on the reference's
 * pixel and a vermilion cross on the student's.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cglab/canvas.h"
#include "cglab/geom.h"
#include "cglab/trace.h"

struct ZoomView;

typedef struct StudentRun {
	char lab[16];         /* the lab that shows it: "lines" or "circles" (ellipses too) */
	char function[16];    /* the student's function: "draw_line" */
	char reference[24];   /* the reference algorithm: "Bresenham", "the midpoint circle" */
	char title[200];      /* what was run: "case 7 of 48: line (0,0)-(5,-9)" */
	char verdict[400];    /* the checker's message for it */
	bool circle;          /* the ideal geometry: ellipse (a = centre, radii r along x and ry
	                         along y; ry = r for a circle), else segment a-b */
	Point a, b;
	int r, ry;
	int64_t steps;        /* steps 0 .. steps - 1 */
	int64_t wrong;        /* the first wrong step, 0 <= wrong < steps */
	/* Step j: yours[yours_at[j] .. yours_at[j + 1]), ref[ref_at[j] .. ref_at[j + 1]). */
	Point *yours, *ref;
	int64_t *yours_at, *ref_at;
	Point offset;         /* canvas pixel = student pixel + offset (runview_place) */
} StudentRun;

/*
 * studentrun_new allocates a run of steps steps with room for nyours and
 * nref points, offsets all zero (the caller fills them); NULL if out of
 * memory.  studentrun_copy copies one; studentrun_free frees (NULL is fine).
 */
StudentRun *studentrun_new(int64_t steps, size_t nyours, size_t nref);
StudentRun *studentrun_copy(const StudentRun *run);
void studentrun_free(StudentRun *run);

/* runview_step_same tells whether step j's pixels are the same set on both sides. */
bool runview_step_same(const StudentRun *run, int64_t j);

/*
 * runview_adopt replaces *shown (freeing it) with a copy of run placed for
 * a width x height canvas: a lab's show_run (lab.h).  False, *shown kept,
 * if out of memory.
 */
bool runview_adopt(StudentRun **shown, const StudentRun *run, int width, int height);

/*
 * runview_place sets the offset for a canvas of width x height: the whole
 * case centred when it fits, else the first wrong step at the centre.
 */
void runview_place(StudentRun *run, int width, int height);

/*
 * runview_lab is a run as a lab's picture and steps: its draw and its
 * steps, with the StudentRun as self, are what the shell uses in place of
 * a lab's while the lab shows a run (lab.h: shown).  The functions below
 * are its steps, with the same contracts as LabSteps's.
 */
extern const struct Lab runview_lab;

int64_t runview_count(const StudentRun *run);
void runview_draw(const StudentRun *run, Canvas *c, int64_t k, bool text);
Trace *runview_trace(const StudentRun *run);
Point runview_focus(const StudentRun *run, int64_t k);
void runview_overlay(const StudentRun *run, const struct ZoomView *v, Canvas *c, int64_t k);

/* runview_status writes the lab's status line with the pointer at canvas pixel p. */
void runview_status(const StudentRun *run, Point p, char *buf, size_t len);

#endif
