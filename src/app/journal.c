#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "app/journal.h"
#include "app/page_trace.h"
#include "app/snapshot.h"
#include "app/tempfiles.h"
#include "app/trace_export.h"
#include "cglab/exercise.h"
#include "ui/keys.h"

/* One table of the run, its title the table's own, cut at max_rows saying so. */
static bool add_table(Page *p, Trace *t, int64_t max_rows, TraceCell *cells, bool first)
{
	const char *headers[TRACE_MAX_COLS];
	size_t ncols = trace_cols(t);
	for (size_t j = 0; j < ncols; j++)
		headers[j] = trace_header(t, j);
	PageTraceSource src = {.t = t, .cells = cells, .blank = false};
	int64_t rows = trace_rows(t);
	char note[240] = "", title[TRACE_TITLE_MAX + 16];
	if (rows > max_rows || t->more) {
		TraceCut cut = {rows, t->more};
		char msg[160];
		trace_cut_message(&cut, max_rows, msg, sizeof msg);
		snprintf(note, sizeof note, "The table was %s.", msg);
		if (rows > max_rows)
			rows = max_rows;
	}
	/* The first table's title is the run's, printed above its notes already. */
	snprintf(title, sizeof title, "%s", first ? "Trace table" : t->title);
	PageTable pt = {
		.title = title, .ncols = ncols, .headers = headers, .nrows = rows,
		.row = page_trace_row, .ctx = &src, .last_note = note[0] ? note : NULL,
	};
	if (!first && t->notes[0] && !page_preformatted(p, t->notes))
		return false;
	return page_table(p, &pt);
}

Page *journal_page(const JournalRun *r, char *err, size_t errlen)
{
	char title[256], footer[320];
	snprintf(title, sizeof title, "Experiment %d: %s", r->lab->number, r->lab->title);
	snprintf(footer, sizeof footer, "%s %s lab journal, %s", PACKAGE_NAME, PACKAGE_VERSION,
	         title);
	Page *p = page_new(title, NULL, footer);
	TraceCell *cells = calloc(TRACE_MAX_COLS, sizeof *cells);
	if (!p || !cells) {
		page_free(p);
		free(cells);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	char size[64];
	snprintf(size, sizeof size, "%d x %d pixels", r->picture->width, r->picture->height);
	PageField run[4];
	size_t n = 0;
	run[n++] = (PageField){"Lab", r->lab->name};
	if (r->choices && r->choices[0])
		run[n++] = (PageField){"Choices", r->choices};
	run[n++] = (PageField){"Picture", size};
	if (r->when)
		run[n++] = (PageField){"Date", r->when};
	bool ok = page_heading(p, 1, title) && page_heading(p, 2, "Aim") &&
	          page_paragraph(p, r->lab->summary) && page_heading(p, 2, "The run") &&
	          page_fields(p, run, n) && page_figure(p, r->picture, 0, r->caption);
	if (ok && r->trace) {
		ok = page_heading(p, 2, r->trace->title) &&
		     (!r->trace->notes[0] || page_preformatted(p, r->trace->notes));
		bool first = true;
		for (Trace *t = r->trace; t && ok; t = t->next, first = false)
			ok = add_table(p, t, r->max_rows, cells, first);
	} else if (ok) {
		ok = page_paragraph(p, "This run has no trace table: nothing of it can be stepped.");
	}
	if (ok && r->inputs && r->inputs[0])
		ok = page_heading(p, 2, "Inputs") && page_preformatted(p, r->inputs);
	free(cells);
	if (!ok) {
		snprintf(err, errlen, "%s", page_error(p));
		page_free(p);
		return NULL;
	}
	return p;
}

/* ---- The session's input as lines ---- */

typedef struct {
	char *out;
	size_t len, used;
	size_t left_out; /* inputs that did not fit */
} Lines;

static void add_line(Lines *l, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;

static void add_line(Lines *l, const char *fmt, ...)
{
	char line[200];
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(line, sizeof line, fmt, ap);
	va_end(ap);
	/* Room is kept for the last line that counts what was left out. */
	if (l->left_out || n < 0 || l->used + (size_t)n + 2 + 64 > l->len) {
		l->left_out++;
		return;
	}
	memcpy(l->out + l->used, line, (size_t)n);
	l->used += (size_t)n;
	l->out[l->used++] = '\n';
	l->out[l->used] = 0;
}

void journal_inputs(const History *h, const Lab *lab, char *out, size_t len)
{
	if (len == 0)
		return;
	out[0] = 0;
	if (len < 80)
		return;
	Lines l = {out, len, 0, 0};
	bool dragging = false;
	Point drag = {0, 0};
	for (size_t i = 0; i < h->n; i++) {
		const Input *in = &h->log[i];
		char times[40] = ""; /* an entry of repeats: how many */
		if (in->repeats)
			snprintf(times, sizeof times, " (%lu times)", (unsigned long)in->repeats + 1);
		if (in->kind == INPUT_CLEAR) {
			add_line(&l, "clear%s", times);
			continue;
		}
		if (in->kind == INPUT_POSE) {
			add_line(&l, "exercise %s, seed %d%s", exercise_name((ExerciseAlgo)in->choice),
			         in->ev.id, times);
			continue;
		}
		if (in->kind == INPUT_CHOICE) {
			add_line(&l, "choose %s%s", lab->menu[in->choice].label, times);
			continue;
		}
		const Event *ev = &in->ev;
		if (ev->type == EV_MOTION && ev->button == 1) {
			dragging = true;
			drag = (Point){ev->x, ev->y};
			continue;
		}
		if (dragging && ev->type != EV_MOTION && ev->type != EV_TICK) {
			add_line(&l, "drag to (%d, %d)", drag.x, drag.y);
			dragging = false;
		}
		const Input *next = i + 1 < h->n ? &h->log[i + 1] : NULL, *end = h->log + h->n;
		char key[40];
		switch (ev->type) {
		case EV_PRESS:
			if (!in->repeats && next && !next->repeats && next->kind == INPUT_EVENT &&
			    next->ev.type == EV_RELEASE && next->ev.x == ev->x && next->ev.y == ev->y) {
				add_line(&l, "click (%d, %d)", ev->x, ev->y);
				i++;
			} else {
				add_line(&l, "press (%d, %d)%s", ev->x, ev->y, times);
			}
			break;
		case EV_RELEASE: add_line(&l, "release (%d, %d)%s", ev->x, ev->y, times); break;
		case EV_KEY:
			key_label(ev->key, ev->mods, key, sizeof key);
			add_line(&l, "key %s%s", key, times);
			break;
		case EV_RESIZE:
			add_line(&l, "resize to %d x %d%s", ev->width, ev->height, times);
			break;
		case EV_TICK: { /* the ticks in a row as one line (an entry's ms is its ticks' total) */
			unsigned long long ms = ev->ms;
			for (; next && next < end && next->kind == INPUT_EVENT && next->ev.type == EV_TICK; next++, i++)
				ms += next->ev.ms;
			add_line(&l, "%llu ms of animation time", ms);
			break;
		}
		default: break;
		}
	}
	if (dragging)
		add_line(&l, "drag to (%d, %d)", drag.x, drag.y);
	if (h->lost) /* the log stopped there */
		add_line(&l, "the input after this is not kept (%s)", h->lost);
	if (l.left_out)
		snprintf(out + l.used, len - l.used, "... and %zu more inputs, left out here\n", l.left_out);
}

/*
 * The free name is sought as snapshot_save_beside seeks one (snapshot.c),
 * written apart on purpose: a page has no companion file and no temporary
 * to track, which are most of that loop.
 */
bool journal_save(Page *p, const char *dir, const char *lab, const struct tm *when, char *path,
                  size_t pathlen, char *err, size_t errlen)
{
	int fd = -1;
	for (int n = 0; fd < 0 && n < SNAPSHOT_MAX_TRIES; n++) {
		char png[4200];
		if (!snapshot_name(png, sizeof png, dir, lab, when, n) ||
		    snprintf(path, pathlen, "%.*s-journal.pdf", (int)(strlen(png) - 4), png) >=
		        (int)pathlen) {
			snprintf(err, errlen, "the page's name in %s is too long", dir);
			return false;
		}
		fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0666);
		if (fd < 0 && errno != EEXIST) {
			snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
			return false;
		}
	}
	if (fd < 0) {
		snprintf(err, errlen, "%d journal pages of this second exist already in %s",
		         SNAPSHOT_MAX_TRIES, dir);
		return false;
	}
	/* The name is ours now, and half-written until the page is. */
	int tracked = tempfiles_track(path);
	FILE *f = fdopen(fd, "wb");
	bool ok = f && page_write_pdf(p, f);
	const char *why = f ? page_error(p) : strerror(errno);
	if (!f)
		close(fd);
	else if (fclose(f) != 0 && ok) {
		why = strerror(errno);
		ok = false;
	}
	if (!ok) {
		snprintf(err, errlen, "cannot write %s: %s", path, why);
		unlink(path);
	}
	tempfiles_forget(tracked);
	return ok;
}
