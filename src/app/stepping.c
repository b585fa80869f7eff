#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/stepping.h"
#include "cglab/font.h"
#include "ui/label.h"
#include "ui/theme.h"

/*
 * The stepper's and the magnifier's keys, for the help overlay, packed a few
 * to a line (z, T and Ctrl+E are menu entries: shellkeys.c).
 */
static const struct {
	const char *keys, *what;
} key_help[] = {
	{"T twice", "the table over the whole window (click a row: that step)"},
	{"Ctrl+Left/Right", "the table's columns sideways"},
	{"Right", "start stepping / next step"},
	{"Left", "previous"},
	{"Shift+Home/End", "first / last"},
	{"Space", "play / pause"},
	{"PgUp/PgDn", "faster / slower"},
	{"Escape", "stop stepping"},
	{"wheel, [ ]", "zoom factor ([ ] unless the lab uses them)"},
	{"Shift+arrows, middle drag", "pan; z twice follows again"},
	{"exercise: 1, 2, click in zoom", "answer; p types p_k first; Escape leaves"},
	{"exercise, the DDA", "v types the unrounded x or y first"},
	{"exercise, a typed answer", "type it, Return marks it; Escape clears, then leaves"},
};
enum { HELP_LINE = 76 }; /* characters a help line may take */

void stepping_init(Stepping *s)
{
	*s = (Stepping){.cached = -1};
	zoom_init(&s->zoom);
	stepper_init(&s->stepper);
}

static void drop_trace(Stepping *s)
{
	trace_free(s->trace);
	s->trace = NULL;
	s->cached = -1;
}

void stepping_free(Stepping *s)
{
	exmode_stop(&s->exercise);
	drop_trace(s);
	free(s->cells);
	free(s->scratch);
	canvas_free(&s->picture);
	s->cells = NULL;
	s->scratch = NULL;
}

void stepping_reset(Stepping *s)
{
	exmode_stop(&s->exercise);
	drop_trace(s);
	stepper_stop(&s->stepper);
	s->view = (TableView){0};
}

static int64_t run_steps(const Lab *lab, const void *state)
{
	return lab && lab->steps && state ? lab->steps->count(state) : 0;
}

static void exercise_follow(Stepping *s, const Lab *lab, void *state);

void stepping_changed(Stepping *s, const Lab *lab, void *state)
{
	s->stale = true;
	exercise_follow(s, lab, state);
	if (!s->stepper.active)
		return;
	int64_t n = run_steps(lab, state);
	if (n <= 0)
		stepper_stop(&s->stepper);
	else
		stepper_resize(&s->stepper, n);
}

void stepping_open_at(Stepping *s, const Lab *lab, void *state, int64_t k)
{
	int64_t n = run_steps(lab, state);
	if (n <= 0)
		return;
	stepper_start(&s->stepper, n);
	stepper_goto(&s->stepper, k);
	Point p = lab->steps->focus(state, s->stepper.k);
	if (!s->zoom.on)
		zoom_toggle(&s->zoom, p.x, p.y);
	s->table = true;
	table_follow(&s->view);
	s->stale = true;
}

void stepping_toggle_zoom(Stepping *s, int x, int y)
{
	zoom_toggle(&s->zoom, x, y);
}

void stepping_toggle_table(Stepping *s)
{
	/* Off, the panel beside the picture, the whole canvas, off again. */
	if (!s->table)
		s->table = true;
	else if (!s->full)
		s->full = true;
	else
		s->table = s->full = false;
	table_follow(&s->view);
}

/* Where the table is drawn on a lab canvas of width x height. */
static Rect table_area(const Stepping *s, int width, int height)
{
	return s->full ? table_full(width, height) : table_panel(width, height);
}

Trace *stepping_trace(Stepping *s, const Lab *lab, void *state)
{
	if (s->stale || run_steps(lab, state) <= 0)
		drop_trace(s);
	s->stale = false;
	if (!s->trace && run_steps(lab, state) > 0) {
		s->trace = lab->steps->trace(state);
		if (s->trace && s->exercise.on)
			s->trace = exmode_table(&s->exercise, s->trace);
		if (s->trace && !s->cells)
			s->cells = malloc(TRACE_MAX_COLS * sizeof *s->cells);
		if (s->trace && !s->cells)
			drop_trace(s);
	}
	return s->trace;
}

static TableSource table_source(Stepping *s, const Trace *t);

/*
 * The text of row's cells col .. col + count - 1 of the run's table
 * (0 the run's, 1 the one after it ...), ", " between, with part of it
 * kept; "?" when the table has no such cell or memory runs out.
 */
static void table_text(Stepping *s, const Lab *lab, void *state, const QuestionCell *c,
                       int64_t row, char *buf, size_t len)
{
	buf[0] = 0;
	Trace *t = stepping_trace(s, lab, state);
	for (int i = 0; t && i < c->table; i++)
		t = t->next;
	TraceCell *cells = t ? malloc(TRACE_MAX_COLS * sizeof *cells) : NULL;
	bool ok = cells && c->col + c->count <= (int)trace_cols(t) && trace_row(t, row, cells);
	size_t used = 0;
	for (int i = 0; ok && i < c->count && used < len; i++)
		used += (size_t)snprintf(buf + used, len - used, "%s%s", i ? ", " : "",
		                         cells[c->col + i].text);
	free(cells);
	if (!ok) {
		snprintf(buf, len, "?");
		return;
	}
	const char *from = buf;
	if (c->part == QUESTION_AFTER_EQUALS && strrchr(buf, '='))
		for (from = strrchr(buf, '=') + 1; *from == ' '; from++)
			;
	memmove(buf, from, strlen(from) + 1);
	if (c->part == QUESTION_FIRST_WORD)
		buf[strcspn(buf, " ")] = 0;
}

/*
 * The answer of the typed cell c, read from the run's tables into c->text
 * (a cell the lab words, col < 0, has its own), and for a level the key's
 * level before into c->before.
 */
static void cell_expected(Stepping *s, const Lab *lab, void *state, QuestionCell *c)
{
	if (c->col < 0)
		return;
	table_text(s, lab, state, c, c->row, c->text, sizeof c->text);
	if (c->level)
		table_text(s, lab, state, c, c->row - 1, c->before, sizeof c->before);
}

/* Names step j in q as the run's table does: its first column's header and cell, "k = 0". */
static void step_name(Stepping *s, const Lab *lab, void *state, int64_t j, StepQuestion *q)
{
	Trace *t = stepping_trace(s, lab, state);
	char cell[QUESTION_TEXT_MAX];
	table_text(s, lab, state, &(QuestionCell){.row = j, .col = 0, .count = 1}, j, cell,
	           sizeof cell);
	q->step[0] = 0;
	if (t && trace_cols(t) > 0 && strcmp(cell, "?") != 0)
		snprintf(q->step, sizeof q->step, "%.20s = %.20s", trace_header(t, 0), cell);
}

/*
 * The run's trace notes, where a hint's rule is found and a new task is
 * told from the old: its table's, or where that has none the first of the
 * tables after it that has (the pipeline view's table of steps comes before
 * the run's, which states the matrices and the viewport).
 */
static const char *run_notes(const Trace *t)
{
	for (const Trace *n = t; n; n = n->next)
		if (n->notes[0])
			return n->notes;
	return "";
}

/*
 * The exercise.  The step asked is step j = k of the stepper (k steps
 * shown, the next one asked), while j < n and the lab poses it: q, its
 * typed cells' answers and the DDA's value read from the tables, and the
 * exercise told (exmode_ask) so that a changed question is asked from its start.
 */
static bool asking(Stepping *s, const Lab *lab, void *state, StepQuestion *q)
{
	int64_t j = s->stepper.k;
	if (!s->exercise.on || !s->stepper.active || !lab->steps || !lab->steps->question ||
	    j >= s->stepper.n || !lab->steps->question(state, j, q))
		return false;
	for (int i = 0; i < q->ncells; i++)
		cell_expected(s, lab, state, &q->cell[i]);
	if (q->has_real) {
		QuestionCell value = {.row = j, .col = q->real_col, .count = 1};
		table_text(s, lab, state, &value, j, q->real_text, sizeof q->real_text);
	}
	step_name(s, lab, state, j, q);
	exmode_ask(&s->exercise, j, q);
	return true;
}

/* Shows the steps the task gives (they ask nothing) up to the next question. */
static void skip_given(Stepping *s, const Lab *lab, void *state)
{
	StepQuestion q;
	while (s->stepper.k < s->stepper.n && !asking(s, lab, state, &q)) {
		exmode_give(&s->exercise, s->stepper.k);
		stepper_goto(&s->stepper, s->stepper.k + 1);
	}
	table_follow(&s->view);
}

/* Starts the exercise on the current run at its first step; NULL, or why not. */
static const char *exercise_begin(Stepping *s, const Lab *lab, void *state)
{
	exmode_stop(&s->exercise);
	s->stale = true; /* the table gains or loses the answers column */
	if (!lab->steps || !lab->steps->question)
		return "This lab has no exercise yet: its steps ask no questions.";
	int64_t n = run_steps(lab, state);
	if (n <= 0)
		return lab->steps->no_run ? lab->steps->no_run
		                          : "Nothing to exercise on yet: draw first, then Alt+e.";
	Trace *t = stepping_trace(s, lab, state);
	if (!t || !exmode_start(&s->exercise, t->title, run_notes(t), n))
		return "No memory for the exercise.";
	s->stale = true;
	stepper_start(&s->stepper, n);
	Point p = lab->steps->focus(state, 0);
	if (!s->zoom.on)
		zoom_toggle(&s->zoom, p.x, p.y);
	s->zoom.follow = true;
	skip_given(s, lab, state);
	return NULL;
}

/*
 * A changed run ends the exercise on the old one and starts it on the new;
 * a run of the same title and length with other notes is another task on
 * the same steps (exmode_new_task).
 */
static void exercise_follow(Stepping *s, const Lab *lab, void *state)
{
	if (!s->exercise.on)
		return;
	Trace *t = run_steps(lab, state) > 0 ? stepping_trace(s, lab, state) : NULL;
	if (!t) {
		exmode_stop(&s->exercise);
		return;
	}
	if (trace_rows(t) != s->exercise.n || strcmp(t->title, s->exercise.run) != 0)
		exercise_begin(s, lab, state);
	else
		exmode_new_task(&s->exercise, run_notes(t));
}

const char *stepping_start_exercise(Stepping *s, const Lab *lab, void *state)
{
	return exercise_begin(s, lab, state);
}

void stepping_exercise_task(Stepping *s, const char *statement)
{
	if (s->exercise.on)
		snprintf(s->exercise.task, sizeof s->exercise.task, "%s", statement);
}

const char *stepping_toggle_exercise(Stepping *s, const Lab *lab, void *state)
{
	if (s->exercise.on) {
		exmode_stop(&s->exercise);
		s->stale = true;
		return NULL;
	}
	return exercise_begin(s, lab, state);
}

/* Marks pixel as the answer to the step asked (q) and shows the step once it is due. */
static void exercise_answer(Stepping *s, const Lab *lab, void *state, const StepQuestion *q,
                            Point pixel)
{
	Trace *t = stepping_trace(s, lab, state);
	if (exmode_answer(&s->exercise, s->stepper.k, q, pixel, run_notes(t))) {
		stepper_goto(&s->stepper, s->stepper.k + 1);
		skip_given(s, lab, state);
	}
}

/* Marks the text typed as the answer to the typed cell asked (of q); the step is shown after its last. */
static void exercise_answer_text(Stepping *s, const Lab *lab, void *state, const StepQuestion *q)
{
	Trace *t = stepping_trace(s, lab, state);
	if (exmode_answer_text(&s->exercise, s->stepper.k, q, run_notes(t))) {
		stepper_goto(&s->stepper, s->stepper.k + 1);
		skip_given(s, lab, state);
	}
}

/* The stepper's keys, which would show the step asked before it is answered. */
static bool moves_stepper(unsigned key, unsigned mods)
{
	return key == KEY_RIGHT || key == KEY_LEFT || key == ' ' || key == KEY_PAGE_UP ||
	       key == KEY_PAGE_DOWN || ((key == KEY_HOME || key == KEY_END) && (mods & MOD_SHIFT));
}

bool stepping_exercise_key(Stepping *s, const Lab *lab, void *state, unsigned key,
                           unsigned mods)
{
	if (!s->exercise.on)
		return false;
	StepQuestion q;
	bool ask = asking(s, lab, state, &q);
	if (ask && q.ncells > 0) { /* a typed cell: every plain key is its text's */
		ExKey k = exmode_text_key(&s->exercise, key, mods);
		if (k == EXKEY_SUBMIT)
			exercise_answer_text(s, lab, state, &q);
		if (k != EXKEY_NONE)
			return true;
	}
	if (key == KEY_ESCAPE && !s->exercise.typing) {
		exmode_stop(&s->exercise);
		s->stale = true;
		return true;
	}
	if (!ask)
		return false; /* done: the stepper's keys work again */
	if ((mods & (MOD_CTRL | MOD_ALT)) && !s->exercise.typing)
		return false;
	if (key == 'p' && !q.has_value && !s->exercise.typing)
		return true; /* no value to type; not the lab's p either while asked */
	if (exmode_key(&s->exercise, &q, key, mods))
		return true;
	if (key == '1' || key == '2') {
		exercise_answer(s, lab, state, &q, q.pixel[key - '1']);
		return true;
	}
	return moves_stepper(key, mods);
}

/* The canvas pixel under (x, y) in the magnifier, following the step as drawn. */
static bool zoom_pixel(Stepping *s, const Lab *lab, void *state, int x, int y, int width,
                       int height, Point *out)
{
	Rect zr = zoom_panel(width, height);
	if (!s->zoom.on || x < zr.x0 || x >= zr.x1 || y < zr.y0 || y >= zr.y1)
		return false;
	Point f = lab->steps->focus(state, s->stepper.k);
	zoom_follow(&s->zoom, f.x, f.y);
	ZoomView v = zoom_view(&s->zoom, zr);
	return zoom_pixel_at(&v, x, y, out);
}

/* The canvas pixel under (x, y): the magnifier's where it is, else the canvas's own. */
static bool canvas_pixel(Stepping *s, const Lab *lab, void *state, int x, int y, int width,
                         int height, Point *out)
{
	if (zoom_pixel(s, lab, state, x, y, width, height, out))
		return true;
	*out = (Point){x, y};
	return x >= 0 && x < width && y >= 0 && y < height;
}

/*
 * The task's statement wrapped at spaces to lines of at most chars
 * characters, '\n' after each, at most TASK_LINES of them (the last cut
 * with "..." when the statement goes on), into out; the number of lines.
 */
enum { TASK_LINES = 4 };
static int wrap_task(const char *text, int chars, char *out, size_t len)
{
	int lines = 0;
	size_t used = 0;
	out[0] = 0;
	while (*text && lines < TASK_LINES && chars > 3) {
		size_t n = strlen(text), take = n;
		if (n > (size_t)chars) { /* break at the last space that fits, else cut */
			take = (size_t)chars;
			while (take > 0 && text[take] != ' ')
				take--;
			if (take == 0)
				take = (size_t)chars;
		}
		bool more = take < n && lines == TASK_LINES - 1;
		if (more && take > (size_t)chars - 3)
			take = (size_t)chars - 3;
		int w = snprintf(out + used, len - used, "%.*s%s\n", (int)take, text, more ? "..." : "");
		if (w < 0 || (size_t)w >= len - used)
			break;
		used += (size_t)w;
		lines++;
		text += take;
		text += strspn(text, " ");
	}
	return lines;
}

/*
 * The exercise's panel along the bottom of the canvas: a posed task's
 * statement, then the question, the verdict, the hint.
 */
static void draw_exercise(Stepping *s, const Lab *lab, void *state, Canvas *c)
{
	StepQuestion q;
	bool ask = asking(s, lab, state, &q);
	const int pad = 4, line_h = FONT_CELL_H + 2;
	char task[EXERCISE_TASK_MAX + 4 * TASK_LINES];
	int task_lines = wrap_task(s->exercise.task, (c->width - 16 - 2 * pad) / FONT_CELL_W, task,
	                           sizeof task);
	char text[4 * EXERCISE_SAID_MAX];
	exmode_prompt(&s->exercise, s->stepper.k, ask ? &q : NULL, text, sizeof text);
	int lines = 1;
	for (const char *p = text; *p; p++)
		lines += *p == '\n';
	Rect box = {8, c->height - 8 - (task_lines + lines) * line_h - 2 * pad, c->width - 8,
	            c->height - 8};
	canvas_fill_rect(c, box, THEME_HELP_BG);
	int y = box.y0 + pad;
	for (const char *line = task; *line; y += line_h) {
		const char *end = strchr(line, '\n');
		char one[EXERCISE_TASK_MAX];
		snprintf(one, sizeof one, "%.*s", (int)(end - line), line);
		font_draw(c, box.x0 + pad, y, one, THEME_DIM, 1);
		line = end + 1;
	}
	for (const char *line = text; line; y += line_h) {
		const char *end = strchr(line, '\n');
		char one[EXERCISE_SAID_MAX * 2], fitted[EXERCISE_SAID_MAX * 2];
		snprintf(one, sizeof one, "%.*s", (int)(end ? (size_t)(end - line) : strlen(line)), line);
		label_fit(fitted, sizeof fitted, one, box.x1 - box.x0 - 2 * pad);
		bool bad = !strncmp(one, "Wrong", 5) || !strncmp(one, "Not ", 4);
		font_draw(c, box.x0 + pad, y, fitted,
		          line == text ? THEME_ACCENT : bad ? THEME_ERROR : THEME_TEXT, 1);
		line = end ? end + 1 : NULL;
	}
}

bool stepping_key(Stepping *s, const Lab *lab, void *state, unsigned key, unsigned mods)
{
	if (s->table && (key == KEY_LEFT || key == KEY_RIGHT) && (mods & MOD_CTRL)) {
		Trace *t = stepping_trace(s, lab, state);
		if (t) {
			TableSource src = table_source(s, t);
			table_scroll_cols(&s->view, &src, key == KEY_LEFT ? -1 : 1);
		}
		return true;
	}
	if (zoom_event(&s->zoom, &(Event){.type = EV_KEY, .key = key, .mods = mods}))
		return true;
	int64_t n = run_steps(lab, state);
	if (n <= 0)
		return false;
	if (!s->stepper.active) {
		if (key != KEY_RIGHT || (mods & MOD_SHIFT))
			return false;
		stepper_start(&s->stepper, n);
		stepper_goto(&s->stepper, 1);
		table_follow(&s->view);
		return true;
	}
	if (key == KEY_ESCAPE) {
		stepper_stop(&s->stepper);
		return true;
	}
	if (key == KEY_HOME && (mods & MOD_SHIFT)) {
		stepper_goto(&s->stepper, 0);
		table_follow(&s->view);
		return true;
	}
	if (stepper_key(&s->stepper, key, mods)) {
		table_follow(&s->view);
		return true;
	}
	return false;
}

/*
 * Whether the panel shows cell (row, col) of the table shown while an
 * exercise is asked (predict, then reveal): of the run's table the rows of
 * the steps shown (row < k) and the answers column, of the tables after
 * it nothing; and of either the cells of the question asked now that are
 * answered.  The export (Ctrl+E) reads the tables, not the panel: it has
 * them all.
 */
static bool revealed(const Stepping *s, int64_t row, size_t col)
{
	const ExerciseMode *e = &s->exercise;
	if (!e->on || !s->stepper.active || s->stepper.k >= e->n)
		return true; /* no exercise, or it is done */
	int table = 0;
	for (const Trace *t = s->trace; t && t != s->shown; t = t->next)
		table++;
	if (table == 0 && (row < s->stepper.k || col + 1 == trace_cols(s->shown)))
		return true;
	bool asked = e->has_question && e->question_step == s->stepper.k;
	for (int i = 0; asked && i < e->cell && i < e->question.ncells; i++) {
		const QuestionCell *c = &e->question.cell[i];
		if (c->table == table && c->row == row && c->col >= 0 && col >= (size_t)c->col &&
		    col < (size_t)c->col + (size_t)c->count)
			return true;
	}
	return false;
}

/* The table as the panel reads it: cells of the cached row of the table shown. */
static void table_cell(const void *ctx, int64_t row, size_t col, char *buf, size_t len)
{
	Stepping *s = (Stepping *)ctx; /* the cache is the only thing written */
	Trace *t = (Trace *)s->shown; /* trace_row may resume the run's stepper */
	if (row != s->cached || s->cached_in != t) {
		s->cached_in = t;
		s->cached = trace_row(t, row, s->cells) ? row : -1;
	}
	snprintf(buf, len, "%s", s->cached == row && col < trace_cols(t) ? s->cells[col].text : "?");
	if (!revealed(s, row, col))
		buf[0] = 0; /* blank until revealed */
}

/* The panel's source for table t (the run's trace or one after it), until the next call. */
static TableSource table_source(Stepping *s, const Trace *t)
{
	size_t ncols = trace_cols(t);
	if (ncols > TABLE_MAX_COLS)
		ncols = TABLE_MAX_COLS;
	for (size_t j = 0; j < ncols; j++)
		s->headers[j] = trace_header(t, j);
	snprintf(s->title, sizeof s->title, "%s", t->title);
	s->shown = t;
	/* The full-window table shows the run's notes above it (the panel has no room). */
	return (TableSource){s->title, ncols, s->headers, trace_rows(t), table_cell, s,
	                     s->full ? t->notes : NULL};
}

/*
 * Where table t goes in the space r: all of it when no table follows,
 * else as much as its rows need, up to two thirds of r, leaving the rest
 * below for the tables after it.
 */
static Rect table_rect(const Trace *t, const TableSource *src, Rect r)
{
	if (!t->next)
		return r;
	int need = table_source_height(src), most = (r.y1 - r.y0) * 2 / 3;
	r.y1 = r.y0 + (need < most ? need : most);
	return r;
}

bool stepping_pointer(Stepping *s, const Lab *lab, void *state, const Event *ev, int width,
                      int height)
{
	Rect panel = table_area(s, width, height);
	bool in_table = s->table && ev->x >= panel.x0 && ev->x < panel.x1 && ev->y >= panel.y0 &&
	                ev->y < panel.y1;
	if (ev->type == EV_PRESS)
		s->said[0] = 0;
	StepQuestion q;
	Point pixel;
	if (ev->type == EV_PRESS && ev->button == 1 && asking(s, lab, state, &q) && !q.ncells &&
	    zoom_pixel(s, lab, state, ev->x, ev->y, width, height, &pixel)) {
		exercise_answer(s, lab, state, &q, pixel);
		return true;
	}
	/* A typed cell that is a pixel: the click types "x, y" for it and marks it. */
	if (ev->type == EV_PRESS && ev->button == 1 && asking(s, lab, state, &q) && q.ncells &&
	    q.cell[s->exercise.cell].point &&
	    zoom_pixel(s, lab, state, ev->x, ev->y, width, height, &pixel)) {
		snprintf(s->exercise.typed, sizeof s->exercise.typed, "%d, %d", pixel.x, pixel.y);
		exercise_answer_text(s, lab, state, &q);
		return true;
	}
	/*
	 * A typed cell that is a list of points: the click adds the pixel under
	 * it, in the magnifier or else on the canvas, to the text typed.
	 */
	if (ev->type == EV_PRESS && ev->button == 1 && !in_table && asking(s, lab, state, &q) &&
	    q.ncells && q.cell[s->exercise.cell].points &&
	    canvas_pixel(s, lab, state, ev->x, ev->y, width, height, &pixel)) {
		char *typed = s->exercise.typed;
		size_t n = strlen(typed);
		snprintf(typed + n, sizeof s->exercise.typed - n, "%s(%d, %d)", n ? ", " : "", pixel.x,
		         pixel.y);
		return true;
	}
	/* A row's click would show its step before it is answered. */
	if (in_table && ev->type == EV_PRESS && ev->button == 1 && asking(s, lab, state, &q)) {
		snprintf(s->said, sizeof s->said, "answer the step in the magnifier first");
		return true;
	}
	if (in_table && (ev->type == EV_PRESS || ev->type == EV_RELEASE)) {
		Trace *t = ev->type == EV_PRESS ? stepping_trace(s, lab, state) : NULL;
		if (ev->type == EV_PRESS && ev->button == 1 && !t)
			snprintf(s->said, sizeof s->said, "%s: T hides the table",
			         lab->steps ? "no run to trace yet" : "this lab has no trace table yet");
		if (t) {
			TableSource src = table_source(s, t);
			Rect tr = table_rect(t, &src, panel); /* the steps' table, where rows are steps */
			if (ev->button == 4 || ev->button == 5) {
				table_scroll(&s->view, &src, tr, ev->button == 4 ? -3 : 3);
			} else if (ev->button == 6 || ev->button == 7) { /* the wheel sideways */
				table_scroll_cols(&s->view, &src, ev->button == 6 ? -1 : 1);
			} else if (ev->button == 1) {
				int64_t row = table_row_at(tr, &s->view, &src, ev->x, ev->y);
				if (row >= 0) {
					if (!s->stepper.active)
						stepper_start(&s->stepper, run_steps(lab, state));
					stepper_goto(&s->stepper, row + 1);
				} else {
					snprintf(s->said, sizeof s->said,
					         "no step here: click a row to show its step; T hides the table");
				}
			}
		}
		return true;
	}
	if (zoom_event(&s->zoom, ev))
		return true;
	Rect zr = zoom_panel(width, height);
	bool in_zoom = s->zoom.on && ev->x >= zr.x0 && ev->x < zr.x1 && ev->y >= zr.y0 && ev->y < zr.y1;
	if (in_zoom && ev->type == EV_PRESS && ev->button == 1) {
		ZoomView v = zoom_view(&s->zoom, zr);
		Point p;
		if (zoom_pixel_at(&v, ev->x, ev->y, &p)) {
			zoom_centre(&s->zoom, p.x, p.y);
			snprintf(s->said, sizeof s->said, "magnifier centred on pixel (%d, %d)", p.x, p.y);
		}
	}
	return in_zoom && (ev->type == EV_PRESS || ev->type == EV_RELEASE);
}

bool stepping_tick(Stepping *s, unsigned ms)
{
	return stepper_tick(&s->stepper, ms);
}

bool stepping_animating(const Stepping *s)
{
	return stepper_animating(&s->stepper);
}

/*
 * The picture the magnifier shows: the lab's picture at this step without
 * its text, drawn again only in the region the view shows, with the text
 * on its canvas hidden (font_hide_text) for that drawing.  A lab with no
 * run, or out of memory, shows the canvas as drawn.
 */
static const Canvas *magnified(Stepping *s, const Lab *lab, void *state, const Canvas *c,
                               const ZoomView *v, int64_t n)
{
	if (!lab->steps || n <= 0)
		return c;
	if (s->picture.width != c->width || s->picture.height != c->height) {
		canvas_free(&s->picture);
		if (!canvas_new(&s->picture, c->width, c->height))
			return c;
	}
	int cols, rows;
	zoom_cells(v, &cols, &rows);
	canvas_reset_clip(&s->picture);
	canvas_set_clip(&s->picture, (Rect){v->left, v->top, v->left + cols, v->top + rows});
	font_hide_text(&s->picture);
	if (s->stepper.active)
		lab->steps->draw(state, &s->picture, s->stepper.k);
	else
		lab->draw(state, &s->picture);
	font_show_text();
	return &s->picture;
}

/* A key's digit fits in a square of ZOOM_KEYS_FROM with a pixel clear above and below. */
typedef char zoom_keys_fit_their_squares[ZOOM_KEYS_FROM >= FONT_CELL_H + 2 ? 1 : -1];

/*
 * The candidates of the pixel question asked, in the magnifier, in the
 * accent colour: each its answer key (1, 2) from ZOOM_KEYS_FROM on where
 * its square is wholly in the panel (the digit is drawn unclipped: in the
 * partial last column or row it would land past the panel's edge), else a
 * hollow square, which zoom_mark clips.
 */
static void draw_candidates(const ZoomView *v, Canvas *c, const StepQuestion *q)
{
	int f = v->factor, cols, rows;
	zoom_whole_cells(v, &cols, &rows);
	for (int i = 0; i < 2; i++) {
		Point p = q->pixel[i];
		int64_t col = (int64_t)p.x - v->left, row = (int64_t)p.y - v->top;
		if (f < ZOOM_KEYS_FROM || col < 0 || col >= cols || row < 0 || row >= rows) {
			zoom_mark(v, c, p.x, p.y, ZOOM_REJECTED, THEME_ACCENT);
			continue;
		}
		int x = v->panel.x0 + (int)col * f + (f - FONT_CELL_W) / 2,
		    y = v->panel.y0 + (int)row * f + (f - FONT_CELL_H) / 2;
		font_draw(c, x, y, i == 0 ? "1" : "2", THEME_ACCENT, 1);
	}
}

static void draw_zoom(Stepping *s, const Lab *lab, void *state, Canvas *c, int64_t n)
{
	const LabSteps *st = lab->steps;
	if (st && n > 0 && s->stepper.active) {
		Point p = st->focus(state, s->stepper.k);
		zoom_follow(&s->zoom, p.x, p.y);
	}
	ZoomView v = zoom_view(&s->zoom, zoom_panel(c->width, c->height));
	int cols, rows;
	zoom_cells(&v, &cols, &rows);
	size_t need = (size_t)cols * (size_t)rows;
	if (need > s->scratch_len) {
		uint32_t *p = realloc(s->scratch, need * sizeof *p);
		if (!p)
			return; /* no magnifier this frame; the picture is whole */
		s->scratch = p;
		s->scratch_len = need;
	}
	zoom_draw_pixels(&v, magnified(s, lab, state, c, &v, n), s->scratch, c);
	if (st && n > 0)
		st->overlay(state, &v, c, s->stepper.active ? s->stepper.k : -1);
	StepQuestion q;
	if (st && n > 0 && asking(s, lab, state, &q) && !q.ncells)
		draw_candidates(&v, c, &q);
}

void stepping_draw(Stepping *s, const Lab *lab, void *state, Canvas *c)
{
	int64_t n = run_steps(lab, state);
	if (s->stepper.active && n > 0)
		lab->steps->draw(state, c, s->stepper.k);
	else
		lab->draw(state, c);
	if (s->zoom.on && !(s->table && s->full))
		draw_zoom(s, lab, state, c, n);
	if (s->table) {
		Rect r = table_area(s, c->width, c->height);
		Trace *t = stepping_trace(s, lab, state);
		if (t) {
			TableSource src = table_source(s, t);
			Rect here = table_rect(t, &src, r);
			table_draw(c, here, &src, s->stepper.active ? s->stepper.k - 1 : -1, &s->view);
			/* The tables after it, each from its first row, while there is room. */
			for (const Trace *more = t->next; more; more = more->next) {
				Rect rest = {r.x0, here.y1 + 4, r.x1, r.y1};
				if (rest.y1 - rest.y0 < table_height(1))
					break;
				TableView top = {0};
				src = table_source(s, more);
				here = table_rect(more, &src, rest);
				table_draw(c, here, &src, -1, &top);
			}
		} else {
			static const char *const none[] = {"-"};
			TableSource src = {lab->steps ? "No run to trace yet." : "This lab has no trace table yet.",
			                   1, none, 0, NULL, NULL, NULL};
			table_draw(c, r, &src, -1, &s->view);
		}
	}
	if (s->exercise.on)
		draw_exercise(s, lab, state, c);
}

void stepping_status(const Stepping *s, char *buf, size_t len)
{
	size_t used = strlen(buf);
	/* The score first: a narrow window cuts the status line's end. */
	if (s->exercise.on && used < len) {
		char score[96];
		exmode_score(&s->exercise, score, sizeof score);
		used += (size_t)snprintf(buf + used, len - used, " | exercise: %s", score);
	}
	if (s->stepper.active && used < len) {
		char step[64];
		stepper_label(&s->stepper, step, sizeof step);
		used += (size_t)snprintf(buf + used, len - used, " | %s", step);
	}
	if (s->zoom.on && used < len) {
		char z[64];
		zoom_label(&s->zoom, z, sizeof z);
		used += (size_t)snprintf(buf + used, len - used, " | %s", z);
	}
	if (s->said[0] && used < len)
		snprintf(buf + used, len - used, " | %s", s->said);
}

void stepping_keys(const Lab *lab, char *buf, size_t len)
{
	size_t used = (size_t)snprintf(buf, len, "Step through%s%s\n",
	                               lab && lab->steps ? ": " : " (this lab has no steps yet)",
	                               lab && lab->steps ? lab->steps->what : "");
	size_t col = 0;
	for (size_t i = 0; i < sizeof key_help / sizeof key_help[0] && used < len; i++) {
		char item[96];
		size_t n = (size_t)snprintf(item, sizeof item, "%s: %s", key_help[i].keys, key_help[i].what);
		if (col > 0 && col + 2 + n > HELP_LINE) {
			used += (size_t)snprintf(buf + used, len - used, "\n");
			col = 0;
		}
		if (used < len)
			used += (size_t)snprintf(buf + used, len - used, "%s%s", col ? "  " : "", item);
		col += (col ? 2 : 0) + n;
	}
}
