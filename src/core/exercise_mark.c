/*
 * Marking a student's answer table (cglab/exercise.h): the rows in turn
 * against the key, a tie accepting either pixel, a de Casteljau level
 * worked from the student's own previous level.
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/curve.h"
#include "cglab/exercise.h"
#include "cglab/trace_circle.h"
#include "cglab/trace_fill.h"
#include "cglab/trace_line.h"
#include "core/trace_fmt.h"

/*
 * Bresenham's walk as the student took it: the normalised line (the
 * key's), the pixel (a, b) on the major and minor axes and p_k.  A tie
 * taken the other way goes on from the other candidate with the p < 0
 * update, so the rows after it are marked against that walk.
 */
typedef struct {
	BresenhamTrace line;
	int64_t a, b, p;
} Walk;

/*
 * The midpoint circle's walk as the student took it: the point (x, y)
 * reached and p_k.  p_k = 0 is no tie of the geometry (the integer p_0 =
 * 1 - r is 5/4 - r rounded, so the midpoint lies 1/4 outside), but it is
 * one of the rule: textbooks write "p < 0: E" and "p <= 0: E" both, so a
 * student taking E there goes on from E with the p < 0 update.  (The
 * Bresenham circle's d_k is odd, never 0: no tie.)
 */
typedef struct {
	int64_t x, y, p;
} CircleWalk;

/*
 * De Casteljau as the student worked it: the level before the next row as
 * the student wrote it (the key's where theirs could not be read as that
 * many points), and the key's levels (bezier_levels) to fall back on.
 * Each level is the interpolation of the one before, so rounding at every
 * level drifts from the key's exact points (about 0.025 by level 5 for
 * two decimals); worked from the student's own previous level, the
 * rounding of one level is all there is to forgive.
 */
typedef struct {
	PointF prev[EXERCISE_MAX_CTRL];
	size_t nprev;
	PointF levels[EXERCISE_MAX_CTRL * (EXERCISE_MAX_CTRL + 1) / 2];
} CasteljauWalk;

struct ExerciseMarker {
	ExerciseTask task;
	Trace *key;
	Trace *table; /* the key's table being marked: key, then the tables after it */
	int64_t k;    /* the next row of table to mark */
	Walk walk;
	CircleWalk circle;
	CasteljauWalk casteljau;
};

ExerciseMarker *exercise_marker_new(const ExerciseTask *t)
{
	ExerciseMarker *m = calloc(1, sizeof *m);
	if (!m)
		return NULL;
	m->task = *t;
	m->key = m->table = exercise_key(t);
	if (!m->key) {
		free(m);
		return NULL;
	}
	if (t->algo == EXERCISE_BRESENHAM) {
		Walk *w = &m->walk;
		bresenham_trace_init(&w->line, t->x0, t->y0, t->x1, t->y1);
		w->a = w->line.a0;
		w->b = w->line.b0;
		w->p = 2 * w->line.dy - w->line.dx;
	}
	if (t->algo == EXERCISE_CIRCLE)
		m->circle = (CircleWalk){0, t->r, 1 - (int64_t)t->r};
	if (t->algo == EXERCISE_BEZIER) {
		CasteljauWalk *c = &m->casteljau;
		PointF ctrl[EXERCISE_MAX_CTRL];
		for (int i = 0; i < t->nctrl; i++)
			ctrl[i] = (PointF){t->cx[i], t->cy[i]};
		bezier_levels(ctrl, (size_t)t->nctrl, t->t100 / 100.0, c->levels);
	}
	return m;
}

void exercise_marker_free(ExerciseMarker *m)
{
	if (!m)
		return;
	trace_free(m->key);
	free(m);
}

Trace *exercise_marker_key(ExerciseMarker *m)
{
	return m->key;
}

/*
 * A cell's next token: a number (sign, digits, a point, an exponent), a
 * range's ".." (a span's "100..298" is 100, .., 298, not 100. and .298,
 * which would match .299 within the tolerance) or one other character.
 */
typedef struct {
	bool number;
	double value;
	bool integer; /* a number without a point or an exponent */
	char c;       /* not a number: the character, lower case */
} Token;

static const char *next_token(const char *s, Token *t)
{
	while (isspace((unsigned char)*s))
		s++;
	if (!*s)
		return NULL;
	if (s[0] == '.' && s[1] == '.') {
		*t = (Token){.number = false, .c = '.'};
		return s + 2;
	}
	const char *p = s;
	if (*p == '+' || *p == '-')
		p++;
	size_t ndigits = 0;
	for (; isdigit((unsigned char)*p); p++)
		ndigits++;
	bool integer = true;
	if (*p == '.' && p[1] != '.') {
		integer = false;
		for (p++; isdigit((unsigned char)*p); p++)
			ndigits++;
	}
	if (!ndigits) { /* not a number: one character */
		*t = (Token){.number = false, .c = (char)tolower((unsigned char)*s)};
		return s + 1;
	}
	if (*p == 'e' || *p == 'E') {
		const char *e = p + 1;
		if (*e == '+' || *e == '-')
			e++;
		if (isdigit((unsigned char)*e)) {
			integer = false;
			while (isdigit((unsigned char)*e))
				e++;
			p = e;
		}
	}
	char num[64];
	size_t len = (size_t)(p - s) < sizeof num - 1 ? (size_t)(p - s) : sizeof num - 1;
	memcpy(num, s, len);
	num[len] = 0;
	*t = (Token){.number = true, .value = strtod(num, NULL), .integer = integer};
	return p;
}

bool exercise_cell_matches(const TraceCell *key, const char *answer)
{
	const char *k = key->text, *a = answer;
	for (;;) {
		Token tk, ta;
		k = next_token(k, &tk);
		a = next_token(a, &ta);
		if (!k || !a)
			return !k && !a;
		if (tk.number != ta.number)
			return false;
		if (!tk.number && tk.c != ta.c)
			return false;
		/* The slack covers the decimal reading of a tolerance's edge (2.51 for 2.5). */
		if (tk.number && (tk.integer ? ta.value != tk.value
		                             : !(fabs(ta.value - tk.value) <= EXERCISE_TOLERANCE + 1e-9)))
			return false;
	}
}

/* Bresenham's row k from the walk: p_k and the rule's pixel; at p_k = 0 the other one too. */
static void walk_rows(const Walk *w, int64_t k, Mark *out)
{
	int64_t a = w->a + 1, diag = w->b + w->line.sy;
	int64_t chosen = w->p >= 0 ? diag : w->b, other = w->p >= 0 ? w->b : diag;
	TraceCell *rows[2] = {out->expected, out->other};
	int64_t minor[2] = {chosen, other};
	for (int i = 0; i < 2; i++) {
		cell_int(&rows[i][0], k);
		cell_int(&rows[i][1], w->p);
		cell_int(&rows[i][2], w->line.xmajor ? a : minor[i]);
		cell_int(&rows[i][3], w->line.xmajor ? minor[i] : a);
	}
	out->tie = w->p == 0;
}

/* The step the student took (diagonal or not): the rule's, unless a tie went the other way. */
static void walk_advance(Walk *w, bool diagonal)
{
	w->a++;
	if (diagonal) {
		w->b += w->line.sy;
		w->p += 2 * w->line.dy - 2 * w->line.dx;
	} else {
		w->p += 2 * w->line.dy;
	}
}

/*
 * The DDA's row k is a tie when the exact minor value b0 + k db / n is
 * half way between two pixels: 2 k |db| = n (mod 2n).  floor(v + 1/2)
 * took the upper; the other row has the lower.
 */
static void dda_other(const ExerciseTask *t, int64_t k, Mark *out, size_t ncols)
{
	DdaTrace d;
	dda_trace_init(&d, t->x0, t->y0, t->x1, t->y1, LINE_DDA);
	int64_t adb = d.db < 0 ? -d.db : d.db;
	out->tie = d.n > 0 && (2 * k * adb) % (2 * d.n) == d.n;
	if (!out->tie)
		return;
	memcpy(out->other, out->expected, ncols * sizeof out->other[0]);
	TraceCell *minor = &out->other[d.xmajor ? 4 : 3];
	cell_int(minor, strtoll(minor->text, NULL, 10) - 1);
}

/*
 * The midpoint circle's row k from its walk: "k,p,x,y,2x,2y", the point
 * the rule takes; at p_k = 0 the other one too.  Once the walk has passed
 * the diagonal (x >= y) it has no row k: the key's stands (no task's
 * radius has a walk that ends on another row for a tie taken the other
 * way: only r = 6 does, of the radii 1..100).
 */
static bool circle_rows(const CircleWalk *w, Trace *key, int64_t k, Mark *out)
{
	if (w->x >= w->y)
		return trace_row(key, k, out->expected);
	TraceCell *rows[2] = {out->expected, out->other};
	int64_t y[2] = {w->p >= 0 ? w->y - 1 : w->y, w->p >= 0 ? w->y : w->y - 1};
	for (int i = 0; i < 2; i++) {
		cell_int(&rows[i][0], k);
		cell_int(&rows[i][1], w->p);
		cell_int(&rows[i][2], w->x + 1);
		cell_int(&rows[i][3], y[i]);
		cell_int(&rows[i][4], 2 * (w->x + 1));
		cell_int(&rows[i][5], 2 * y[i]);
	}
	out->tie = w->p == 0;
	return true;
}

/* The circle's step as the student took it: SE (y - 1) or E, p updated by the rule. */
static void circle_advance(CircleWalk *w, bool southeast)
{
	if (w->x >= w->y)
		return;
	w->x++;
	w->y -= southeast;
	w->p += 2 * w->x + 1 - (southeast ? 2 * w->y : 0);
}

int exercise_read_points(const char *text, bool bare, PointF *p, int max)
{
	const char *shape = bare ? "nn" : "(n,n)"; /* n: a number */
	int n = 0;
	Token t;
	for (;;) {
		double v[2];
		int nv = 0;
		for (int i = 0; shape[i]; i++) {
			text = next_token(text, &t);
			if (!text)
				return i == 0 ? n : -1;
			if (shape[i] == 'n' ? !t.number : t.number || t.c != shape[i])
				return -1;
			if (shape[i] == 'n')
				v[nv++] = t.value;
		}
		if (n == max)
			return -1;
		p[n++] = (PointF){v[0], v[1]};
	}
}

/* The first point of level r among the key's levels of n points. */
static size_t level_start(size_t n, size_t r)
{
	return r * n - r * (r - 1) / 2;
}

bool exercise_level_worked(const PointF *prev, size_t nprev, double t, const char *answer,
                           bool bare, PointF *worked)
{
	PointF p[EXERCISE_LEVEL_MAX];
	size_t count = nprev ? nprev - 1 : 0;
	bool near = answer && count > 0 && count <= EXERCISE_LEVEL_MAX &&
	            exercise_read_points(answer, bare, p, EXERCISE_LEVEL_MAX) == (int)count;
	for (size_t i = 0; i < count; i++) {
		/* P_i = prev_i + t (prev_(i+1) - prev_i), as bezier_levels works it. */
		PointF w = {prev[i].x + t * (prev[i + 1].x - prev[i].x),
		            prev[i].y + t * (prev[i + 1].y - prev[i].y)};
		if (worked)
			worked[i] = w;
		near = near && fabs(p[i].x - w.x) <= EXERCISE_TOLERANCE + 1e-9 &&
		       fabs(p[i].y - w.y) <= EXERCISE_TOLERANCE + 1e-9;
	}
	return near;
}

/*
 * Bezier row k: right when it is the key's (exercise_cell_matches) or,
 * after level 0, the level worked from the student's level k - 1; other
 * holds that worked level, and Mark.carried is set when the row's points
 * are wrong and the worked level is not the key's.  Then the walk's prev becomes the student's row k, or the key's
 * level k where the row is missing or not the level's number of points.
 */
static void casteljau_mark(ExerciseMarker *m, const char *const *cells, Mark *out)
{
	CasteljauWalk *c = &m->casteljau;
	size_t n = (size_t)m->task.nctrl, r = (size_t)m->k, count = n - r;
	PointF worked[EXERCISE_MAX_CTRL];
	const PointF *key_level = c->levels + level_start(n, r);
	bool from_yours = r > 0 && c->nprev == count + 1;
	bool worked_right = from_yours && exercise_level_worked(c->prev, c->nprev, m->task.t100 / 100.0,
	                                                        cells ? cells[1] : NULL, false, worked);
	if (from_yours) {
		cell_int(&out->other[0], (int64_t)r);
		cell_points(&out->other[1], worked, count);
	}
	if (cells && exercise_cell_matches(&out->expected[0], cells[0]) &&
	    (exercise_cell_matches(&out->expected[1], cells[1]) || worked_right))
		out->verdict = MARK_RIGHT;
	else if (cells)
		out->col = exercise_cell_matches(&out->expected[0], cells[0]) ? 1 : 0;
	/* Only the points have a second answer: a wrong level number has none to name. */
	out->carried = from_yours && cells && out->verdict == MARK_WRONG && out->col == 1 &&
	               strcmp(out->other[1].text, out->expected[1].text) != 0;
	PointF yours[EXERCISE_MAX_CTRL];
	if (cells && exercise_read_points(cells[1], false, yours, EXERCISE_MAX_CTRL) == (int)count)
		memcpy(c->prev, yours, count * sizeof *yours);
	else
		memcpy(c->prev, key_level, count * sizeof *key_level);
	c->nprev = count;
}

/*
 * Whether column col of algorithm a's table is a Cohen-Sutherland
 * outcode (code0, code1, and): four bits TBRL, compared as four bits, so
 * that 101 is not 0101 (a code of three bits is a slip: a bit left out,
 * or the leading 0 of "0101" lost to a spreadsheet; either way not the
 * code asked for).
 */
static bool is_outcode(ExerciseAlgo a, size_t col)
{
	return a == EXERCISE_COHEN_SUTHERLAND && col >= 3 && col <= 5;
}

/* The answer read as four bits: exactly four characters 0 or 1, blanks around them aside. */
static bool four_bits(const char *s, char bits[5])
{
	while (isspace((unsigned char)*s))
		s++;
	size_t n = 0;
	for (; (*s == '0' || *s == '1') && n < 4; s++)
		bits[n++] = *s;
	bits[n] = 0;
	while (isspace((unsigned char)*s))
		s++;
	return n == 4 && !*s;
}

bool exercise_outcode_matches(const TraceCell *key, const char *answer)
{
	char bits[5];
	return four_bits(answer, bits) && !strcmp(bits, key->text);
}

/*
 * text lower case, without its blanks, underscores, colons, commas and
 * brackets, at buf (len bytes); false when it does not fit.
 */
static bool squeeze(const char *text, char *buf, size_t len)
{
	size_t n = 0;
	for (; *text; text++) {
		if (isspace((unsigned char)*text) || strchr("_:,()", *text))
			continue;
		if (n + 1 >= len)
			return false;
		buf[n++] = (char)tolower((unsigned char)*text);
	}
	buf[n] = 0;
	return true;
}

/*
 * Liang-Barsky's boundary (column 1) as a student may name it: the key's
 * word (left, right, bottom, top), the boundary's line as textbooks write
 * it (x = xmin, x = xmax, y = ymin, y = ymax; Hearn and Baker's xwmin ...)
 * or with the window's value (x = 19), or the word and the line together
 * ("left x = xmin", as Sutherland-Hodgman's key names a boundary), case,
 * blanks, underscores, colons, commas and brackets aside.
 */
static bool boundary_matches(const ExerciseTask *t, const char *key, const char *answer)
{
	static const struct {
		const char *word, *axis, *end;
	} names[4] = {{"left", "x", "min"}, {"right", "x", "max"}, {"bottom", "y", "min"},
	              {"top", "y", "max"}};
	const int value[4] = {t->xmin, t->xmax, t->ymin, t->ymax};
	char a[64];
	if (!squeeze(answer, a, sizeof a))
		return false;
	for (int i = 0; i < 4; i++) {
		if (strcmp(key, names[i].word))
			continue;
		if (!strcmp(a, names[i].word))
			return true;
		/* The line, alone or after the word. */
		size_t w = strlen(names[i].word);
		const char *line = !strncmp(a, names[i].word, w) ? a + w : a;
		char forms[3][32];
		snprintf(forms[0], sizeof forms[0], "%s=%s%s", names[i].axis, names[i].axis, names[i].end);
		snprintf(forms[1], sizeof forms[1], "%s=%sw%s", names[i].axis, names[i].axis, names[i].end);
		snprintf(forms[2], sizeof forms[2], "%s=%d", names[i].axis, value[i]);
		for (int f = 0; f < 3; f++)
			if (!strcmp(line, forms[f]))
				return true;
	}
	return false;
}

/* Whether the text is blank: nothing but blanks. */
static bool blank(const char *s)
{
	while (isspace((unsigned char)*s))
		s++;
	return !*s;
}

/*
 * Whether answer is right for the key's cell in column col of the task's
 * table number table: an outcode as four bits, Liang-Barsky's boundary by any of
 * its names, a key's "-" (none: no boundary, no direction, no span) blank
 * too, and any other cell by exercise_cell_matches.
 */
static bool cell_right(const ExerciseTask *t, int table, size_t col, const TraceCell *key,
                       const char *answer)
{
	if (!strcmp(key->text, "-") && blank(answer))
		return true;
	if (is_outcode(t->algo, col))
		return exercise_outcode_matches(key, answer);
	if (t->algo == EXERCISE_LIANG_BARSKY && table == 0 && col == 1)
		return boundary_matches(t, key->text, answer);
	return exercise_cell_matches(key, answer);
}

/* Whether the student's row is the key's: every cell but the given ones (exercise_col_given). */
static bool row_matches(const ExerciseTask *t, int table, const TraceCell *key,
                        const char *const *cells, size_t ncols, size_t *first_wrong)
{
	for (size_t i = 0; i < ncols; i++)
		if (!exercise_col_given(t->algo, table, i) && !cell_right(t, table, i, &key[i], cells[i])) {
			if (first_wrong)
				*first_wrong = i;
			return false;
		}
	return true;
}

/*
 * A seed fill's stack cell (column 4) that the key cuts, "(6, 4) (5, 4)
 * (5, 3) (6, 3) +1 more": out->other[4] becomes the run's whole stack at
 * row m->k, top first, and out->cut is set.  When the student wrote that
 * whole stack, *whole holds the student's cells with the key's cut text
 * for it (the two are one answer) and the result is true; else false.
 */
static bool whole_stack(const ExerciseMarker *m, const char *const *cells, size_t ncols,
                        Mark *out, const char **whole)
{
	ExerciseAlgo a = m->task.algo;
	const char *cut = out->expected[4].text;
	size_t n = strlen(cut), more = sizeof " more" - 1;
	if ((a != EXERCISE_FLOOD_FILL && a != EXERCISE_BOUNDARY_FILL) || n < more ||
	    strcmp(cut + n - more, " more"))
		return false;
	/* A task's fill sets at most EXERCISE_MAX_ROWS + 1 pixels: no stack is deeper. */
	Point p[EXERCISE_MAX_ROWS + 1];
	size_t depth = trace_seed_stack(m->key, m->k, p, EXERCISE_MAX_ROWS + 1), len = 0;
	TraceCell *full = &out->other[4];
	full->text[0] = 0;
	for (size_t i = 0; i < depth && i < EXERCISE_MAX_ROWS + 1; i++)
		len += (size_t)snprintf(full->text + len, sizeof full->text - len, "%s(%d, %d)",
		                        i ? " " : "", p[i].x, p[i].y);
	out->cut = true;
	if (!cells || !exercise_cell_matches(full, cells[4]))
		return false;
	memcpy(whole, cells, ncols * sizeof *whole);
	whole[4] = cut;
	return true;
}

bool exercise_mark(ExerciseMarker *m, const char *const *cells, Mark *out)
{
	/* A table's last row marked: the next table's first (transform: the vertices). */
	if (m->k == trace_rows(m->table) && m->table->next) {
		m->table = m->table->next;
		m->k = 0;
	}
	size_t ncols = trace_cols(m->table);
	memset(out, 0, sizeof *out);
	if (m->task.algo == EXERCISE_BRESENHAM) {
		walk_rows(&m->walk, m->k, out);
	} else if (m->task.algo == EXERCISE_CIRCLE) {
		if (m->k >= trace_rows(m->key) || !circle_rows(&m->circle, m->key, m->k, out))
			return false;
	} else {
		if (!trace_row(m->table, m->k, out->expected))
			return false;
		if (m->task.algo == EXERCISE_DDA)
			dda_other(&m->task, m->k, out, ncols);
	}
	ExerciseAlgo a = m->task.algo;
	out->verdict = MARK_WRONG;
	if (a == EXERCISE_BEZIER) { /* the key's row is in expected */
		casteljau_mark(m, cells, out);
		m->k++;
		return true;
	}
	int table = m->table != m->key;
	const char *whole[TRACE_MAX_COLS];
	if (whole_stack(m, cells, ncols, out, whole))
		cells = whole;
	if (cells && row_matches(&m->task, table, out->expected, cells, ncols, &out->col))
		out->verdict = MARK_RIGHT;
	else if (cells && out->tie && row_matches(&m->task, table, out->other, cells, ncols, NULL))
		out->verdict = MARK_RIGHT_TIE;
	char bits[5];
	out->not_four_bits = out->verdict == MARK_WRONG && cells && is_outcode(a, out->col) &&
	                     !four_bits(cells[out->col], bits);
	if (a == EXERCISE_BRESENHAM)
		walk_advance(&m->walk, (m->walk.p >= 0) != (out->verdict == MARK_RIGHT_TIE));
	if (a == EXERCISE_CIRCLE)
		circle_advance(&m->circle, (m->circle.p >= 0) != (out->verdict == MARK_RIGHT_TIE));
	m->k++;
	return true;
}
