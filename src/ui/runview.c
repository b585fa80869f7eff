#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/line.h"
#include "labs/lab.h"
#include "ui/caption.h"
#include "ui/runview.h"
#include "ui/theme.h"
#include "ui/zoom.h"

/* The ideal geometry: grey, under the marks (sky blue is the reference's). */
enum { IDEAL = 0x8a9aa8 };

StudentRun *studentrun_new(int64_t steps, size_t nyours, size_t nref)
{
	StudentRun *run = calloc(1, sizeof *run);
	if (!run)
		return NULL;
	run->steps = steps;
	run->yours = calloc(nyours + 1, sizeof *run->yours);
	run->ref = calloc(nref + 1, sizeof *run->ref);
	run->yours_at = calloc((size_t)steps + 1, sizeof *run->yours_at);
	run->ref_at = calloc((size_t)steps + 1, sizeof *run->ref_at);
	if (!run->yours || !run->ref || !run->yours_at || !run->ref_at) {
		studentrun_free(run);
		return NULL;
	}
	return run;
}

StudentRun *studentrun_copy(const StudentRun *run)
{
	size_t ny = (size_t)run->yours_at[run->steps], nr = (size_t)run->ref_at[run->steps];
	StudentRun *c = studentrun_new(run->steps, ny, nr);
	if (!c)
		return NULL;
	Point *yours = c->yours, *ref = c->ref;
	int64_t *yat = c->yours_at, *rat = c->ref_at;
	*c = *run;
	c->yours = memcpy(yours, run->yours, ny * sizeof *yours);
	c->ref = memcpy(ref, run->ref, nr * sizeof *ref);
	c->yours_at = memcpy(yat, run->yours_at, ((size_t)run->steps + 1) * sizeof *yat);
	c->ref_at = memcpy(rat, run->ref_at, ((size_t)run->steps + 1) * sizeof *rat);
	return c;
}

/* Frees each array the state owns, then the state: every destructor's shape. */
void studentrun_free(StudentRun *run)
{
	if (!run)
		return;
	free(run->yours);
	free(run->ref);
	free(run->yours_at);
	free(run->ref_at);
	free(run);
}

/* The bounding box of the case's geometry, in the student's pixels (inclusive). */
static Rect bounds(const StudentRun *run)
{
	if (run->circle)
		return (Rect){run->a.x - run->r, run->a.y - run->ry, run->a.x + run->r, run->a.y + run->ry};
	Point a = run->a, b = run->b;
	return (Rect){a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.x > b.x ? a.x : b.x,
	              a.y > b.y ? a.y : b.y};
}

/* The step's first pixel, the student's or else the reference's. */
static Point step_pixel(const StudentRun *run, int64_t j)
{
	if (run->yours_at[j] < run->yours_at[j + 1])
		return run->yours[run->yours_at[j]];
	return run->ref[run->ref_at[j]];
}

void runview_place(StudentRun *run, int width, int height)
{
	const int margin = 24;
	Rect b = bounds(run);
	int64_t w = (int64_t)b.x1 - b.x0, h = (int64_t)b.y1 - b.y0;
	Point centre;
	if (w <= width - 2 * margin && h <= height - 2 * margin)
		centre = (Point){(int)(((int64_t)b.x0 + b.x1) / 2), (int)(((int64_t)b.y0 + b.y1) / 2)};
	else
		centre = step_pixel(run, run->wrong);
	run->offset = (Point){width / 2 - centre.x, height / 2 - centre.y};
}

bool runview_adopt(StudentRun **shown, const StudentRun *run, int width, int height)
{
	StudentRun *copy = studentrun_copy(run);
	if (!copy)
		return false;
	runview_place(copy, width, height);
	studentrun_free(*shown);
	*shown = copy;
	return true;
}

int64_t runview_count(const StudentRun *run)
{
	return run->steps;
}

static Point on_canvas(const StudentRun *run, Point p)
{
	return (Point){p.x + run->offset.x, p.y + run->offset.y};
}

void runview_draw(const StudentRun *run, Canvas *c, int64_t k, bool text)
{
	canvas_clear(c, THEME_BG);
	/* The student's window: its top-left quadrant of axes through (0, 0). */
	Point o = on_canvas(run, (Point){0, 0});
	canvas_fill_rect(c, (Rect){o.x, 0, o.x + 1, c->height}, THEME_AXIS);
	canvas_fill_rect(c, (Rect){0, o.y, c->width, o.y + 1}, THEME_AXIS);
	if (k > run->steps)
		k = run->steps;
	for (int64_t j = 0; j < k; j++) {
		for (int64_t i = run->ref_at[j]; i < run->ref_at[j + 1]; i++) {
			Point p = on_canvas(run, run->ref[i]);
			canvas_put(c, p.x, p.y, THEME_IDEAL);
		}
		for (int64_t i = run->yours_at[j]; i < run->yours_at[j + 1]; i++) {
			Point p = on_canvas(run, run->yours[i]);
			bool shared = canvas_get(c, p.x, p.y, 0) == THEME_IDEAL;
			canvas_put(c, p.x, p.y, shared ? THEME_TEXT : THEME_CHOSEN);
		}
	}
	if (!text)
		return;
	char title[sizeof run->function + sizeof run->reference + sizeof run->title + 32];
	snprintf(title, sizeof title, "--check: your %s against %s, %s", run->function,
	         run->reference, run->title);
	caption_draw(c, title,
	             "white: both plotted it; orange: only you; blue: only the reference\n"
	             "Right/Left step; the zoom marks yours filled, the reference's hollow",
	             run->verdict);
}

/* The table: k, your pixels, the reference's, and whether the step matches. */
static const char *const headers[] = {"k", "you plotted", "reference", "same"};

static void points_text(char *buf, size_t len, const Point *p, int64_t n)
{
	if (n <= 0) {
		snprintf(buf, len, "-");
		return;
	}
	int used = snprintf(buf, len, "(%d,%d)", p[0].x, p[0].y);
	if (n > 1 && used > 0 && (size_t)used < len)
		snprintf(buf + used, len - (size_t)used, " +%lld", (long long)(n - 1));
}

bool runview_step_same(const StudentRun *run, int64_t j)
{
	int64_t y0 = run->yours_at[j], y1 = run->yours_at[j + 1];
	int64_t r0 = run->ref_at[j], r1 = run->ref_at[j + 1];
	for (int pass = 0; pass < 2; pass++) {
		const Point *a = pass ? run->ref : run->yours, *b = pass ? run->yours : run->ref;
		int64_t a0 = pass ? r0 : y0, a1 = pass ? r1 : y1, b0 = pass ? y0 : r0, b1 = pass ? y1 : r1;
		for (int64_t i = a0; i < a1; i++) {
			bool found = false;
			for (int64_t m = b0; m < b1 && !found; m++)
				found = a[i].x == b[m].x && a[i].y == b[m].y;
			if (!found)
				return false;
		}
	}
	return true;
}

static bool run_row(Trace *t, int64_t k, TraceCell *cells)
{
	const StudentRun *run = t->state;
	snprintf(cells[0].text, sizeof cells[0].text, "%lld", (long long)k);
	cells[0].numeric = true;
	points_text(cells[1].text, sizeof cells[1].text, run->yours + run->yours_at[k],
	            run->yours_at[k + 1] - run->yours_at[k]);
	points_text(cells[2].text, sizeof cells[2].text, run->ref + run->ref_at[k],
	            run->ref_at[k + 1] - run->ref_at[k]);
	snprintf(cells[3].text, sizeof cells[3].text, "%s",
	         runview_step_same(run, k) ? "yes" : k == run->wrong ? "NO: first wrong step" : "no");
	cells[1].numeric = cells[2].numeric = cells[3].numeric = false;
	return true;
}

static void run_destroy(void *state)
{
	studentrun_free(state);
}

static const TraceOps run_ops = {4, headers, run_row, run_destroy};

Trace *runview_trace(const StudentRun *run)
{
	StudentRun *copy = studentrun_copy(run);
	if (!copy)
		return NULL;
	Trace *t = trace_new(&run_ops, copy, run->steps);
	if (!t)
		return NULL;
	snprintf(t->title, sizeof t->title, "your %s against %s: %s", run->function, run->reference,
	         run->title);
	trace_note(t, "%s", run->verdict);
	return t;
}

Point runview_focus(const StudentRun *run, int64_t k)
{
	int64_t j = k > 0 ? k - 1 : 0;
	if (j >= run->steps)
		j = run->steps - 1;
	return on_canvas(run, step_pixel(run, j));
}

static void mark_all(const ZoomView *v, Canvas *c, const StudentRun *run, const Point *p, int64_t i0,
                     int64_t i1, ZoomMark kind, uint32_t color)
{
	for (int64_t i = i0; i < i1; i++) {
		Point q = on_canvas(run, p[i]);
		zoom_mark(v, c, q.x, q.y, kind, color);
	}
}

void runview_overlay(const StudentRun *run, const ZoomView *v, Canvas *c, int64_t k)
{
	Point a = on_canvas(run, run->a);
	if (run->circle) {
		zoom_ideal_ellipse(v, c, (PointF){a.x, a.y}, run->r, run->ry, IDEAL);
	} else {
		Point b = on_canvas(run, run->b);
		zoom_ideal_segment(v, c, (PointF){a.x, a.y}, (PointF){b.x, b.y}, IDEAL);
	}
	int64_t done = k < 0 ? run->steps : k > run->steps ? run->steps : k;
	/* The steps done: yours a filled square in the cell, the reference's an outline round it. */
	for (int64_t j = 0; j < done; j++) {
		mark_all(v, c, run, run->yours, run->yours_at[j], run->yours_at[j + 1], ZOOM_CHOSEN,
		         THEME_CHOSEN);
		mark_all(v, c, run, run->ref, run->ref_at[j], run->ref_at[j + 1], ZOOM_CURRENT, THEME_IDEAL);
	}
	/* The current step, when it is not the wrong one: a yellow ring on yours. */
	if (k > 0 && k - 1 != run->wrong && k - 1 < run->steps)
		mark_all(v, c, run, run->yours, run->yours_at[k - 1], run->yours_at[k], ZOOM_REJECTED,
		         THEME_CURRENT);
	/* The first wrong step once reached: the reference's outline and a cross on yours, vermilion. */
	if (run->wrong < done) {
		int64_t j = run->wrong;
		mark_all(v, c, run, run->ref, run->ref_at[j], run->ref_at[j + 1], ZOOM_CURRENT, THEME_REJECTED);
		for (int64_t i = run->yours_at[j]; i < run->yours_at[j + 1]; i++) {
			Point q = on_canvas(run, run->yours[i]);
			zoom_midpoint(v, c, (PointF){q.x, q.y}, THEME_REJECTED);
		}
	}
}

void runview_status(const StudentRun *run, Point p, char *buf, size_t len)
{
	snprintf(buf, len, "your %s against %s | %s | (%d, %d) in your window's pixels",
	         run->function, run->reference, run->title, p.x - run->offset.x, p.y - run->offset.y);
}

/* runview_lab's callbacks: the run's LabSteps, self the StudentRun (the magnifier's picture without text). */
static int64_t steps_count(const void *self)
{
	return runview_count(self);
}

static void steps_draw(void *self, Canvas *c, int64_t k)
{
	runview_draw(self, c, k, !font_text_hidden(c));
}

static Trace *steps_trace(const void *self)
{
	return runview_trace(self);
}

static Point steps_focus(const void *self, int64_t k)
{
	return runview_focus(self, k);
}

static void steps_overlay(const void *self, const ZoomView *v, Canvas *c, int64_t k)
{
	runview_overlay(self, v, c, k);
}

static void draw(void *self, Canvas *c)
{
	steps_draw(self, c, runview_count(self));
}

const Lab runview_lab = {
	.name = "run",
	.title = "A student's run",
	.draw = draw,
	.steps = &(const LabSteps){LAB_STEPS("one step is one pixel of a line, one octant decision of a circle, "
	                                     "one quadrant point of an ellipse")},
};
