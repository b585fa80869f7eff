#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "cglab/exercise.h"
#include "cglab/font.h"
#include "cglab/textlog.h"
#include "ui/label.h"
#include "ui/theme.h"
#include "app/app.h"
#include "app/helpview.h"
#include "app/home.h"
#include "app/history.h"
#include "app/journal.h"
#include "app/outfile.h"
#include "app/shellkeys.h"
#include "app/stepping.h"
#include "app/trace_export.h"
#include "app/textboxes.h"
#include "app/uiscale.h"
#include "app/lighttheme.h"
#include "app/snapshot.h"
#include "ui/runview.h"

typedef struct {
	ActionKind kind;
	int arg;
} Action;

enum { MAX_LABS = 16 };

/*
 * Every lab opened keeps its state for the session: leaving a lab and
 * coming back shows exactly what was there (Clear is the one way to start
 * over).  A kept lab is told of a window size that changed meanwhile.
 */
typedef struct {
	void *state; /* NULL: not opened yet */
	int width, height;
	History history;
} Kept;

struct App {
	int width, height;
	const Lab *lab; /* NULL: the home screen */
	void *state;    /* the current lab's, one of kept[] */
	Kept kept[MAX_LABS];
	size_t history_max; /* entries each lab's history may hold (history_max) */
	bool help, quit, dirty;
	int help_page;     /* the help's page on show (helpview.h) */
	TextBoxes text;    /* where the last frame's home screen or help put its text */
	int pointer_x, pointer_y;
	bool pointer_in;
	AppClock clock;
	void *clock_ctx;
	AppReport report;
	void *report_ctx;
	int64_t max_rows;  /* of the trace tables written (trace_export.h) */
	Recolour recolour; /* -fg, -bg */
	bool light;        /* the print theme */
	int scale;         /* the interface scale the frontend shows the picture at (uiscale.h) */
	MenuEntry entries[MENU_MAX];
	Action actions[MENU_MAX];
	unsigned accel_key[MENU_MAX], accel_mods[MENU_MAX]; /* each entry's key */
	size_t nentries;
	char title[64];
	char notice[9000]; /* shown in the status line until the next input; "" none */
	char failure[128]; /* app_failure's message, or empty */
	char refusal[96];  /* why the lab refused the last press, shown until the next */
	bool refusal_new;  /* not yet taken by app_take_refusal */
	Stepping steps;    /* zoom, stepper and trace table (stepping.h) */
	/* Quitting with unsaved work asks once: the next quit, right after, quits. */
	bool quit_asked;   /* a quit asked, and no key, press or menu choice answered yet */
	bool quit_armed;   /* quit_asked before this input */
	size_t saved_at;   /* the labs' inputs (History.inputs, summed) when last saved or printed */
};

static size_t inputs_total(const App *a);

/* The status line takes the bottom rows unless the window is tiny. */
static int status_height(const App *a)
{
	return a->height >= 3 * THEME_STATUS_H ? THEME_STATUS_H : 0;
}

static int lab_height(const App *a)
{
	return a->height - status_height(a);
}

static void add_entry(App *a, const char *label, unsigned key, unsigned mods, bool checked,
                      ActionKind kind, int arg)
{
	if (a->nentries >= MENU_MAX)
		return;
	MenuEntry *e = &a->entries[a->nentries];
	e->label = label;
	e->checked = checked;
	e->accel[0] = 0;
	if (label && key)
		key_label(key, mods, e->accel, sizeof e->accel);
	a->actions[a->nentries] = (Action){kind, arg};
	a->accel_key[a->nentries] = key;
	a->accel_mods[a->nentries] = mods;
	a->nentries++;
}

/* Whether the menu marks the entry of action kind (a mode that is on, the page shown). */
static bool action_checked(const App *a, ActionKind kind)
{
	switch (kind) {
	case ACT_HOME:
		return a->lab == NULL;
	case ACT_ZOOM:
		return a->steps.zoom.on;
	case ACT_TABLE:
		return a->steps.table;
	case ACT_LIGHT:
		return a->light;
	case ACT_HELP:
		return a->help;
	default:
		return false;
	}
}

/*
 * Rebuilds the menu: lab items, separator, then the global entries of
 * shell_keys that apply, with the labs and a separator after the home
 * screen's.
 */
static void build_menu(App *a)
{
	a->nentries = 0;
	if (a->lab) {
		for (size_t i = 0; i < a->lab->menu_len; i++) {
			const Choice *it = &a->lab->menu[i];
			add_entry(a, it->label, it->key, it->mods, it->label && choice_checked(it, a->state),
			          ACT_LAB_ITEM, (int)i);
		}
		add_entry(a, NULL, 0, 0, false, ACT_LAB_ITEM, 0);
	}
	bool history = a->lab && a->lab->progress;
	for (size_t k = 0; k < shell_keys_len; k++) {
		const ShellKey *row = &shell_keys[k];
		if (!row->label || !shell_key_applies(row, a->lab != NULL, history))
			continue;
		add_entry(a, row->label, row->key, row->mods, action_checked(a, row->action), row->action, 0);
		if (row->action != ACT_HOME)
			continue;
		for (size_t i = 0; i < lab_count(); i++) {
			const Lab *l = lab_at(i);
			add_entry(a, l->title, KEY_F(l->number + 1), 0, l == a->lab, ACT_OPEN_LAB, (int)i);
		}
		add_entry(a, NULL, 0, 0, false, ACT_LAB_ITEM, 0);
	}
	snprintf(a->title, sizeof a->title, "cglab%s%s", a->lab ? ": " : "",
	         a->lab ? a->lab->title : "");
}

/*
 * The entries each lab's history may hold: HISTORY_MAX_ENTRIES, or fewer
 * when CGLAB_HISTORY_MAX says so (a test's way to fill it: cglab(1)).
 */
static size_t history_max(void)
{
	const char *env = getenv("CGLAB_HISTORY_MAX");
	char *end = NULL;
	errno = 0;
	unsigned long n = env && *env >= '0' && *env <= '9' ? strtoul(env, &end, 10) : 0;
	return n > 0 && errno == 0 && *end == 0 && n < HISTORY_MAX_ENTRIES ? (size_t)n
	                                                                   : HISTORY_MAX_ENTRIES;
}

App *app_new(int width, int height)
{
	App *a = calloc(1, sizeof *a);
	if (!a)
		return NULL;
	a->width = width;
	a->height = height;
	a->dirty = true;
	a->scale = 1;
	a->max_rows = TRACE_DEFAULT_MAX_ROWS;
	a->history_max = history_max();
	stepping_init(&a->steps);
	build_menu(a);
	return a;
}

void app_free(App *a)
{
	if (!a)
		return;
	for (size_t i = 0; i < lab_count() && i < MAX_LABS; i++)
		if (a->kept[i].state) {
			lab_at(i)->destroy(a->kept[i].state);
			history_free(&a->kept[i].history);
		}
	stepping_free(&a->steps);
	free(a);
}

/* The slot of lab in the registry, or NULL. */
static Kept *kept_of(App *a, const Lab *lab)
{
	for (size_t i = 0; i < lab_count() && i < MAX_LABS; i++)
		if (lab_at(i) == lab)
			return &a->kept[i];
	return NULL;
}

bool app_open(App *a, const Lab *lab)
{
	void *st = NULL;
	if (lab) {
		Kept *k = kept_of(a, lab);
		if (!k)
			return false;
		if (!k->state) {
			if (!(k->state = lab->create(a->width, lab_height(a))))
				return false;
			history_start(&k->history, a->width, lab_height(a), a->history_max);
		} else if (k->width != a->width || k->height != lab_height(a)) {
			history_feed(&k->history, lab, k->state,
			             (Input){.kind = INPUT_EVENT,
			                     .ev = {.type = EV_RESIZE, .width = a->width, .height = lab_height(a)}});
		}
		k->width = a->width;
		k->height = lab_height(a);
		st = k->state;
	}
	a->lab = lab;
	a->state = st;
	a->help = false;
	a->refusal[0] = 0;
	a->refusal_new = false;
	stepping_reset(&a->steps);
	a->dirty = true;
	build_menu(a);
	return true;
}

const Lab *app_lab(const App *a) { return a->lab; }

/*
 * What the picture and the stepping show: the open lab, or runview_lab
 * while the lab shows a student's run (lab.h: shown), with *self that run
 * (else the lab's state) and *pointer the pointer's pixel on it.  Input
 * still goes to the lab.
 */
static const Lab *viewed(const App *a, void **self, Point *pointer)
{
	Point p = {0, 0};
	const StudentRun *run = a->lab->shown ? a->lab->shown(a->state, &p) : NULL;
	if (pointer)
		*pointer = p;
	*self = run ? (void *)run : a->state;
	return run ? &runview_lab : a->lab;
}

/* stepping_changed, stepping_pointer and stepping_key on what the picture shows. */
static void view_changed(App *a)
{
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	stepping_changed(&a->steps, v, self);
}

static bool view_pointer(App *a, const Event *ev)
{
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	return stepping_pointer(&a->steps, v, self, ev, a->width, lab_height(a));
}

static bool view_exercise_key(App *a, const Event *ev)
{
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	return stepping_exercise_key(&a->steps, v, self, ev->key, ev->mods);
}

static bool view_key(App *a, const Event *ev)
{
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	return stepping_key(&a->steps, v, self, ev->key, ev->mods);
}

bool app_show_run(App *a, const StudentRun *run)
{
	const Lab *lab = lab_find(run->lab);
	if (!lab || !lab->show_run || !app_open(a, lab) || !lab->show_run(a->state, run))
		return false;
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	stepping_open_at(&a->steps, v, self, run->wrong + 1);
	a->dirty = true;
	build_menu(a);
	return true;
}

void app_set_recolour(App *a, const Recolour *r)
{
	a->recolour = *r;
	a->dirty = true;
}

void app_set_light(App *a, bool light)
{
	a->light = light;
	a->dirty = true;
	build_menu(a);
}

bool app_light(const App *a) { return a->light; }

void app_set_scale(App *a, int scale) { a->scale = scale; }

void app_set_max_rows(App *a, int64_t max_rows) { a->max_rows = max_rows; }

void app_set_report(App *a, AppReport report, void *ctx)
{
	a->report = report;
	a->report_ctx = ctx;
}

void app_report_stderr(void *ctx, const char *line)
{
	(void)ctx;
	fprintf(stderr, "cglab: %s\n", line);
}

void app_set_clock(App *a, AppClock now, void *ctx)
{
	a->clock = now;
	a->clock_ctx = ctx;
}

void app_size(const App *a, int *width, int *height)
{
	*width = a->width;
	*height = a->height;
}
bool app_quit_requested(const App *a) { return a->quit; }
bool app_quit_asked(const App *a) { return a->quit_asked; }
const char *app_title(const App *a) { return a->title; }
const char *app_failure(const App *a) { return a->failure[0] ? a->failure : NULL; }

size_t app_text_boxes(const App *a, const Rect **boxes)
{
	*boxes = a->text.box;
	return a->text.n < TEXTBOXES_MAX ? a->text.n : TEXTBOXES_MAX;
}

bool app_animating(const App *a)
{
	return a->lab && ((a->lab->animating && a->lab->animating(a->state)) ||
	                  stepping_animating(&a->steps));
}

const char *app_take_refusal(App *a)
{
	bool fresh = a->refusal_new;
	a->refusal_new = false;
	return fresh ? a->refusal : NULL;
}

bool app_take_dirty(App *a)
{
	bool d = a->dirty;
	a->dirty = false;
	return d;
}

const MenuEntry *app_menu(const App *a, size_t *n)
{
	*n = a->nentries;
	return a->entries;
}

int app_menu_find(const App *a, const char *label)
{
	for (size_t i = 0; i < a->nentries; i++)
		if (a->entries[i].label && strcmp(a->entries[i].label, label) == 0)
			return (int)i;
	return -1;
}

bool app_menu_key(const App *a, int index, unsigned *key, unsigned *mods)
{
	if (index < 0 || (size_t)index >= a->nentries || !a->entries[index].label)
		return false;
	*key = a->accel_key[index];
	*mods = a->accel_mods[index];
	return true;
}

/* Feeds the current lab one input through its history. */
static bool feed_input(App *a, Input in)
{
	Kept *k = kept_of(a, a->lab);
	return history_feed(&k->history, a->lab, a->state, in);
}

/*
 * Feeds the lab.  Presses, keys and menu choices may change its choices, so
 * the menu's marks follow; motion and time never do.
 */
static void feed_lab(App *a, const Event *ev)
{
	if (feed_input(a, (Input){.kind = INPUT_EVENT, .ev = *ev}))
		a->dirty = true;
	const char *failed = a->lab->failure ? a->lab->failure(a->state) : NULL;
	if (failed && !a->failure[0])
		snprintf(a->failure, sizeof a->failure, "%s: %s", a->lab->title, failed);
	if (ev->type == EV_PRESS)
		a->refusal[0] = 0;
	const char *why = NULL;
	if ((ev->type == EV_PRESS || ev->type == EV_RELEASE) && a->lab->refusal &&
	    (why = a->lab->refusal(a->state)) != NULL) {
		snprintf(a->refusal, sizeof a->refusal, "%s", why);
		a->refusal_new = true;
	}
	if (ev->type != EV_MOTION && ev->type != EV_TICK) {
		view_changed(a);
		build_menu(a);
	}
}

/* The trace table of the current run, or NULL (the home screen, nothing steppable). */
static Trace *current_trace(App *a)
{
	if (!a->lab)
		return NULL;
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	return stepping_trace(&a->steps, v, self);
}

/*
 * Writes t as CSV to path by -o's rules (outfile.h: a temporary file renamed
 * over path), at most a->max_rows rows a table; false with the reason in
 * err.  A table cut at the limit is written, with *cut_note saying so in
 * a sentence for the status line (else "").
 */
static bool write_table(App *a, Trace *t, const char *path, char *err, size_t errlen,
                        char *cut_note, size_t notelen)
{
	OutFile out;
	cut_note[0] = 0;
	if (!outfile_open(path, &out, err, errlen))
		return false;
	TraceLimits lim = {a->max_rows, NULL, NULL};
	TraceCut cut;
	TraceWriteStatus st = trace_write(out.f, t, TRACE_CSV, &lim, &cut);
	if (st == TRACE_WRITE_FAILED || st == TRACE_NO_MEMORY) {
		int e = errno;
		outfile_abort(&out);
		snprintf(err, errlen, "%s", st == TRACE_NO_MEMORY ? "out of memory" : strerror(e));
		return false;
	}
	if (!outfile_commit(&out, err, errlen))
		return false;
	if (st == TRACE_CUT) {
		char msg[160], line[512];
		trace_cut_message(&cut, a->max_rows, msg, sizeof msg);
		snprintf(cut_note, notelen, " (the table was %s)", msg);
		snprintf(line, sizeof line, "%s: the table was %s", path, msg);
		if (a->report)
			a->report(a->report_ctx, line);
	}
	return true;
}

/*
 * write_table for Ctrl+Shift+S: table is the empty file snapshot.h reserved
 * beside the picture, removed if the table cannot be written (a signal
 * removes it while snapshot_save_beside holds it tracked).
 */
static bool write_table_beside(App *a, Trace *t, const char *table, char *err, size_t errlen,
                               char *cut_note, size_t notelen)
{
	bool ok = write_table(a, t, table, err, errlen, cut_note, notelen);
	if (!ok)
		remove(table);
	return ok;
}

/*
 * Writes the current run's trace table as CSV to cglab-LAB-N.csv in the
 * current directory, N the first number whose file does not exist yet (an
 * existing file is never replaced), and says where in the status line.
 */
static void export_trace(App *a)
{
	Trace *t = current_trace(a);
	if (!t) {
		app_notice(a, "No trace table to export: draw something this lab can step.");
		return;
	}
	char path[96], err[128] = "";
	for (int n = 1; n < 1000; n++) {
		snprintf(path, sizeof path, "cglab-%s-%d.csv", a->lab->name, n);
		FILE *probe = fopen(path, "r");
		if (!probe)
			break;
		fclose(probe);
		path[0] = 0;
	}
	char msg[512], cut[200];
	if (!path[0])
		snprintf(msg, sizeof msg, "export: no free name cglab-%s-N.csv left", a->lab->name);
	else if (!write_table(a, t, path, err, sizeof err, cut, sizeof cut))
		snprintf(msg, sizeof msg, "export: %s: %s", path, err);
	else
		snprintf(msg, sizeof msg, "Wrote the trace table to %s%s", path, cut);
	app_notice(a, msg);
}

/*
 * What a file saved now is named by and where it goes, for Ctrl+S and
 * Ctrl+P: the time of day into now, the pictures directory into dir; false
 * with "Cannot VERB: ..." (the file called what) in the status line when
 * either is missing.
 */
static bool name_and_place(App *a, const char *verb, const char *what, struct tm *now, char *dir,
                           size_t dirlen)
{
	if (!a->clock || !a->clock(a->clock_ctx, now)) {
		snprintf(a->notice, sizeof a->notice, "Cannot %s: no clock to name the %s by", verb,
		         what);
		return false;
	}
	if (!snapshot_dir(dir, dirlen)) {
		snprintf(a->notice, sizeof a->notice, "Cannot %s: no directory for pictures", verb);
		return false;
	}
	return true;
}

/*
 * Ctrl+S: the picture as PNG in the pictures directory (as the window shows
 * it, at the interface scale), and its path in the status line.  With_table
 * (Ctrl+Shift+S), a trace table on show is saved beside it as CSV under the
 * same base name, and the status line names both.
 */
static void save_picture(App *a, bool with_table)
{
	struct tm now;
	char dir[4096], path[4200], table[4200] = "", err[512], cut[200] = "";
	Canvas pic, shown;
	if (!name_and_place(a, "save", "picture", &now, dir, sizeof dir))
		return;
	if (!canvas_new(&pic, a->width, a->height)) {
		snprintf(a->notice, sizeof a->notice, "Cannot save: out of memory");
		return;
	}
	app_draw_picture(a, &pic);
	shown = pic;
	if (a->scale > 1) {
		if (!canvas_new(&shown, a->width * a->scale, a->height * a->scale)) {
			canvas_free(&pic);
			snprintf(a->notice, sizeof a->notice, "Cannot save: out of memory");
			return;
		}
		uiscale_magnify(&pic, &shown, a->scale);
	}
	Trace *t = with_table && a->steps.table ? current_trace(a) : NULL;
	const char *lab = a->lab ? a->lab->name : "home";
	ImageText texts[] = {{"Software", PACKAGE_NAME " " PACKAGE_VERSION}, {"Lab", lab}};
	SnapshotHeld held;
	bool saved = snapshot_save_beside(dir, lab, &now, &shown, texts, 2, t ? ".csv" : NULL, path,
	                                  sizeof path, table, sizeof table, &held, err, sizeof err);
	/* Until the table is written, a signal removes both files (snapshot.h). */
	bool table_ok = saved && (!t || write_table_beside(a, t, table, err, sizeof err, cut, sizeof cut));
	if (saved)
		snapshot_release(&held);
	if (!saved)
		snprintf(a->notice, sizeof a->notice, "Cannot save: %s", err);
	else if (!table_ok) {
		snprintf(a->notice, sizeof a->notice, "Saved %s; cannot write %s: %s", path, table, err);
	} else if (t)
		snprintf(a->notice, sizeof a->notice, "Saved %s and %s%s", path, table, cut);
	else if (with_table)
		snprintf(a->notice, sizeof a->notice, "Saved %s (no trace table shown: T shows it)", path);
	else
		snprintf(a->notice, sizeof a->notice, "Saved %s", path);
	if (!strncmp(a->notice, "Saved ", 6))
		a->saved_at = inputs_total(a);
	if (shown.pixels != pic.pixels)
		canvas_free(&shown);
	canvas_free(&pic);
}

static void draw_frame(App *a, Canvas *c, bool help);

/* The inputs every lab has had (History.inputs), the stamp of a save. */
static size_t inputs_total(const App *a)
{
	size_t n = 0;
	for (size_t i = 0; i < lab_count() && i < MAX_LABS; i++)
		n += a->kept[i].history.inputs;
	return n;
}

/*
 * The labs whose work a quit would lose: an action completed since their
 * last Clear or posed task (a task posed is not the user's work), when
 * anything was input since the last save or print.
 */
static int unsaved_labs(const App *a)
{
	if (inputs_total(a) == a->saved_at)
		return 0;
	int labs = 0;
	for (size_t i = 0; i < lab_count() && i < MAX_LABS; i++) {
		const History *h = &a->kept[i].history;
		if (h->lost) { /* what was done since is not in the log */
			labs++;
			continue;
		}
		for (size_t k = h->n;
		     k-- > 0 && h->log[k].kind != INPUT_CLEAR && h->log[k].kind != INPUT_POSE;)
			if (h->log[k].progress == LAB_COMPLETED) {
				labs++;
				break;
			}
	}
	return labs;
}

/*
 * Quit: at once without unsaved work, else only when asked twice in a row.
 * The question says what each answer does (answers: "Ctrl+Q again quits,
 * ..."); any Quit confirms it, however it was asked.
 */
static void quit(App *a, const char *answers)
{
	int labs = unsaved_labs(a);
	if (labs == 0 || a->quit_armed) {
		a->quit = true;
		return;
	}
	a->quit_asked = true;
	snprintf(a->notice, sizeof a->notice, "Work in %d lab%s not saved: %s", labs,
	         labs == 1 ? "" : "s", answers);
}

Trace *app_trace(App *a)
{
	return current_trace(a);
}

Page *app_journal(App *a, const char *inputs, char *err, size_t errlen)
{
	if (!a->lab) {
		snprintf(err, errlen, "no lab is open: a journal page is an experiment's");
		return NULL;
	}
	Canvas frame, pic;
	if (!canvas_new(&frame, a->width, a->height)) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	/* The picture as printed: the print theme, nothing over it, the status line its caption. */
	char notice[sizeof a->notice];
	memcpy(notice, a->notice, sizeof notice);
	bool light = a->light, help = a->help, table = a->steps.table, zoom = a->steps.zoom.on;
	size_t recolours = a->recolour.n;
	a->light = true;
	a->help = a->steps.table = a->steps.zoom.on = false;
	a->notice[0] = 0;
	a->recolour.n = 0;
	draw_frame(a, &frame, false);
	char caption[256];
	app_status(a, caption, sizeof caption);
	memcpy(a->notice, notice, sizeof notice);
	a->light = light;
	a->help = help;
	a->steps.table = table;
	a->steps.zoom.on = zoom;
	a->recolour.n = recolours;
	canvas_sub(&frame, (Rect){0, 0, a->width, lab_height(a)}, &pic);

	char choices[1024] = "";
	size_t used = 0;
	for (size_t i = 0; i < a->lab->menu_len; i++) {
		const Choice *it = &a->lab->menu[i];
		if (it->label && it->kind != CHOICE_ACTION && choice_checked(it, a->state) &&
		    used < sizeof choices)
			used += (size_t)snprintf(choices + used, sizeof choices - used, "%s%s",
			                         used ? ", " : "", it->label);
	}
	char history[16384];
	if (!inputs) {
		journal_inputs(&kept_of(a, a->lab)->history, a->lab, history, sizeof history);
		inputs = history;
	}
	struct tm now;
	char when[64] = "";
	if (a->clock && a->clock(a->clock_ctx, &now))
		strftime(when, sizeof when, "%Y-%m-%d %H:%M", &now);
	int64_t rows = a->max_rows < JOURNAL_MAX_ROWS ? a->max_rows : JOURNAL_MAX_ROWS;
	JournalRun r = {a->lab, &pic, caption, choices, current_trace(a), rows, inputs,
	                when[0] ? when : NULL};
	Page *p = journal_page(&r, err, errlen);
	canvas_free(&frame);
	return p;
}

/*
 * Ctrl+P: the journal page as PDF in the pictures directory, under the
 * name a picture saved now would have, ending in -journal.pdf; its path in
 * the status line.
 */
static void save_journal(App *a)
{
	struct tm now;
	char dir[4096], path[4200], err[300];
	if (!name_and_place(a, "print", "page", &now, dir, sizeof dir))
		return;
	Page *p = app_journal(a, NULL, err, sizeof err);
	if (!p) {
		snprintf(a->notice, sizeof a->notice, "Cannot print: %s", err);
		return;
	}
	if (journal_save(p, dir, a->lab->name, &now, path, sizeof path, err, sizeof err)) {
		a->saved_at = inputs_total(a);
		snprintf(a->notice, sizeof a->notice, "Printed the journal (%d page%s) to %s",
		         page_count(p), page_count(p) == 1 ? "" : "s", path);
	} else
		snprintf(a->notice, sizeof a->notice, "Cannot print: %s", err);
	page_free(p);
}

/* Opens lab (NULL: home) on the user's behalf; running out of memory is a failure. */
static void switch_to(App *a, const Lab *lab)
{
	if (!app_open(a, lab) && !a->failure[0])
		snprintf(a->failure, sizeof a->failure, "out of memory opening %s", lab->title);
}

/* The lab size its history's last resize left, or the size it was created at. */
static void history_size(const History *h, int *w, int *h_out)
{
	*w = h->width;
	*h_out = h->height;
	for (size_t i = h->n; i-- > 0;)
		if (h->log[i].kind == INPUT_EVENT && h->log[i].ev.type == EV_RESIZE) {
			*w = h->log[i].ev.width;
			*h_out = h->log[i].ev.height;
			return;
		}
}

/* Undo (or redo) one action of the current lab; why not goes to the status line. */
static void step_history(App *a, bool undo)
{
	Kept *k = kept_of(a, a->lab);
	const char *why = undo ? history_undo(&k->history, a->lab, &k->state)
	                       : history_redo(&k->history, a->lab, &k->state);
	a->state = k->state;
	view_changed(a);
	snprintf(a->refusal, sizeof a->refusal, "%s", why ? why : "");
	int w, h;
	history_size(&k->history, &w, &h);
	if (w != a->width || h != lab_height(a))
		feed_input(a, (Input){.kind = INPUT_EVENT,
		                     .ev = {.type = EV_RESIZE, .width = a->width, .height = lab_height(a)}});
}

static void perform(App *a, Action act)
{
	switch (act.kind) {
	case ACT_LAB_ITEM:
		if (a->lab) {
			feed_input(a, (Input){.kind = INPUT_CHOICE, .choice = act.arg});
			view_changed(a);
		}
		break;
	case ACT_HOME:
		app_open(a, NULL);
		break;
	case ACT_OPEN_LAB:
		switch_to(a, lab_at((size_t)act.arg));
		break;
	case ACT_CLEAR:
		if (a->lab) {
			feed_input(a, (Input){.kind = INPUT_CLEAR});
			view_changed(a);
		}
		break;
	case ACT_UNDO:
	case ACT_REDO:
		if (a->lab && a->lab->progress)
			step_history(a, act.kind == ACT_UNDO);
		break;
	case ACT_SAVE:
	case ACT_SAVE_TABLE:
		save_picture(a, act.kind == ACT_SAVE_TABLE);
		break;
	case ACT_LIGHT:
		a->light = !a->light;
		break;
	case ACT_HELP:
		a->help = !a->help;
		a->help_page = 0;
		break;
	case ACT_QUIT:
		quit(a, "Ctrl+Q again quits, Ctrl+P prints, other keys go on");
		break;
	case ACT_ZOOM:
		stepping_toggle_zoom(&a->steps, a->pointer_x, a->pointer_y);
		break;
	case ACT_TABLE:
		stepping_toggle_table(&a->steps);
		break;
	case ACT_EXPORT:
		export_trace(a);
		break;
	case ACT_JOURNAL:
		save_journal(a);
		break;
	case ACT_EXERCISE:
		if (a->lab) {
			void *self;
			const Lab *v = viewed(a, &self, NULL);
			const char *why = stepping_toggle_exercise(&a->steps, v, self);
			if (why)
				app_notice(a, why);
		}
		break;
	}
	a->dirty = true;
	build_menu(a);
}

/* The home screen row under (x, y): an index into the registry, or -1. */
static int home_hit(const App *a, int x, int y)
{
	return home_row_at(a->width, lab_height(a), x, y);
}

static const Lab *lab_numbered(int number)
{
	for (size_t i = 0; i < lab_count(); i++)
		if (lab_at(i)->number == number)
			return lab_at(i);
	return NULL;
}

static int help_pages(const App *a);

/* Shell keys; returns true if the key was one. */
static bool shell_key(App *a, unsigned key, unsigned mods)
{
	int pages = a->help && (key == KEY_PAGE_DOWN || key == KEY_PAGE_UP) ? help_pages(a) : 0;
	if (pages > 1) {
		int page = a->help_page + (key == KEY_PAGE_DOWN ? 1 : -1);
		if (page >= 0 && page < pages)
			a->help_page = page;
		a->dirty = true;
		return true;
	}
	if (a->help) {
		/* Any other key closes the help overlay. */
		a->help = false;
		a->dirty = true;
		build_menu(a);
		return true;
	}
	const ShellKey *row = shell_key_find(KEYS_BEFORE_LAB, key, mods, a->lab != NULL,
	                                     a->lab && a->lab->progress);
	if (row) {
		perform(a, (Action){row->action, 0});
		return true;
	}
	if (key >= KEY_F(2) && key <= KEY_F(9)) {
		const Lab *l = lab_numbered((int)(key - KEY_F(2)) + 1);
		if (l)
			switch_to(a, l);
		return true;
	}
	if (!a->lab) { /* the home screen: 1 .. 8 open a lab, other keys do nothing */
		if (key >= '1' && key <= '9' && lab_numbered((int)(key - '0')))
			switch_to(a, lab_numbered((int)(key - '0')));
		return true;
	}
	return false;
}

bool app_pose_exercise(App *a, int algo, int seed, char *err, size_t errlen)
{
	const Lab *lab = lab_posing(algo);
	if (!lab) {
		snprintf(err, errlen, "no lab poses %s tasks", exercise_name((ExerciseAlgo)algo));
		return false;
	}
	if (a->lab != lab && !app_open(a, lab)) {
		snprintf(err, errlen, "out of memory");
		return false;
	}
	feed_input(a, (Input){.kind = INPUT_POSE, .choice = algo, .ev.id = seed});
	a->refusal[0] = 0;
	a->dirty = true;
	build_menu(a);
	view_changed(a);
	void *self;
	const Lab *v = viewed(a, &self, NULL);
	const char *why = stepping_start_exercise(&a->steps, v, self);
	if (why) { /* no memory for the lab's run or the exercise */
		snprintf(err, errlen, "%s", why);
		return false;
	}
	ExerciseTask t;
	exercise_generate((ExerciseAlgo)algo, (uint64_t)seed, &t);
	char statement[sizeof a->notice - 64];
	exercise_statement(&t, statement, sizeof statement);
	snprintf(a->notice, sizeof a->notice, "Seed %d: %s", seed, statement);
	stepping_exercise_task(&a->steps, a->notice); /* kept in the panel while it runs */
	return true;
}

void app_notice(App *a, const char *text)
{
	snprintf(a->notice, sizeof a->notice, "%s", text);
	a->dirty = true;
}

/* An input that answers the quit question: only the input right after it confirms. */
static void answer_quit_question(App *a)
{
	a->quit_armed = a->quit_asked;
	a->quit_asked = false;
}

/*
 * The close changes nothing but the status line, so that a recording,
 * which leaves it out, replays to what the window shows: over the help
 * overlay the question is asked below it and the help stays (the input
 * after it closes the help, as it would without the close).
 */
void app_close(App *a)
{
	answer_quit_question(a);
	a->notice[0] = 0;
	quit(a, a->help ? "closing again quits, other input closes the help"
	                : "closing again quits, Ctrl+P prints, other keys go on");
	a->dirty = true;
	build_menu(a);
}

void app_event(App *a, const Event *ev)
{
	/* A modifier alone (X's Shift_L .. Hyper_R, as Ctrl before the q) answers nothing. */
	bool modifier = ev->type == EV_KEY && ev->key >= 0xffe1 && ev->key <= 0xffee;
	if ((ev->type == EV_KEY || ev->type == EV_PRESS || ev->type == EV_MENU) && !modifier)
		answer_quit_question(a);
	if (a->notice[0] && ev->type != EV_MOTION && ev->type != EV_TICK) {
		a->notice[0] = 0; /* the user has read it, or the resize it was about took */
		a->dirty = true;
	}
	switch (ev->type) {
	case EV_RESIZE:
		a->width = ev->width;
		a->height = ev->height;
		a->dirty = true;
		if (a->lab) {
			feed_lab(a, &(Event){.type = EV_RESIZE, .width = a->width, .height = lab_height(a)});
			Kept *k = kept_of(a, a->lab);
			k->width = a->width;
			k->height = lab_height(a);
		}
		return;
	case EV_MOTION:
	case EV_PRESS:
	case EV_RELEASE:
		a->pointer_x = ev->x;
		a->pointer_y = ev->y;
		a->pointer_in = true;
		if (a->help && ev->type == EV_PRESS) {
			a->help = false;
			a->dirty = true;
			build_menu(a);
			return;
		}
		if (!a->lab) {
			if (ev->type == EV_PRESS && ev->button == 1 && home_hit(a, ev->x, ev->y) >= 0)
				switch_to(a, lab_at((size_t)home_hit(a, ev->x, ev->y)));
			else if (ev->type == EV_MOTION)
				a->dirty = true; /* the row under the pointer is highlighted */
			return;
		}
		a->dirty = true; /* the status line shows the pointer */
		if (!view_pointer(a, ev))
			feed_lab(a, ev);
		return;
	case EV_KEY:
		if (a->lab && a->lab->captures_keys && a->lab->captures_keys(a->state) && !a->help) {
			feed_lab(a, ev);
			return;
		}
		if (a->lab && !a->help && view_exercise_key(a, ev)) {
			a->dirty = true;
			return;
		}
		if (shell_key(a, ev->key, ev->mods))
			return;
		int item = choice_for_key(a->lab->menu, a->lab->menu_len, ev->key, ev->mods);
		const ShellKey *row = item >= 0 ? NULL
		                                : shell_key_find(KEYS_AFTER_LAB, ev->key, ev->mods, true,
		                                                 a->lab->progress);
		if (item >= 0) {
			perform(a, (Action){ACT_LAB_ITEM, item});
		} else if (row) {
			perform(a, (Action){row->action, 0});
		} else if (view_key(a, ev)) {
			a->dirty = true;
			build_menu(a);
		} else {
			feed_lab(a, ev);
		}
		return;
	case EV_MENU:
		if (ev->id >= 0 && (size_t)ev->id < a->nentries && a->entries[ev->id].label)
			perform(a, a->actions[ev->id]);
		return;
	case EV_TICK:
		if (a->lab && stepping_tick(&a->steps, ev->ms))
			a->dirty = true;
		if (a->lab)
			feed_lab(a, ev);
		return;
	}
}

static void draw_home(App *a, Canvas *c)
{
	int hover = a->pointer_in ? home_hit(a, a->pointer_x, a->pointer_y) : -1;
	home_draw(c, a->width, lab_height(a), hover, &a->text);
}

void app_status(const App *a, char *buf, size_t len)
{
	if (a->notice[0]) {
		snprintf(buf, len, "%s", a->notice);
	} else if (a->lab) {
		char lab[200] = "";
		void *self;
		Point p;
		if (viewed(a, &self, &p) == &runview_lab)
			runview_status(self, p, lab, sizeof lab);
		else
			a->lab->status(a->state, lab, sizeof lab);
		stepping_status(&a->steps, lab, sizeof lab);
		if (a->refusal[0])
			snprintf(buf, len, "%s | %s | %s", a->lab->title, a->refusal, lab);
		else
			snprintf(buf, len, "%s | %s", a->lab->title, lab);
	} else {
		snprintf(buf, len, "Home | choose a lab");
	}
}

static void draw_status(App *a, Canvas *c)
{
	int h = status_height(a);
	if (h == 0)
		return;
	int y0 = a->height - h;
	canvas_fill_rect(c, (Rect){0, y0, a->width, a->height}, THEME_STATUS_BG);
	textlog_panel(c, (Rect){0, y0, a->width, a->height});
	char full[256], text[256];
	app_status(a, full, sizeof full);
	/* Too long for the window: without the lab's name, then cut after a word. */
	const char *shown = full;
	size_t title_len = a->lab ? strlen(a->lab->title) : 0;
	if (font_text_width(full, 1) > a->width - 8 && a->lab && !a->notice[0] &&
	    !strncmp(full, a->lab->title, title_len) && !strncmp(full + title_len, " | ", 3))
		shown = full + title_len + 3;
	label_fit(text, sizeof text, shown, a->width - 8);
	font_draw(c, 4, y0 + 3, text, THEME_STATUS_FG, 1);
	const char *hint = "h: help  right button: menu";
	int hw = font_text_width(hint, 1);
	int tw = font_text_width(text, 1);
	if (a->width - hw - 6 > tw + 12) {
		canvas_fill_rect(c, (Rect){a->width - hw - 10, y0, a->width, a->height}, THEME_STATUS_BG);
		font_draw(c, a->width - hw - 6, y0 + 3, hint, THEME_DIM, 1);
	}
}

/* Appends the menu entries [from, to) to text as "key  label" lines. */
static size_t list_entries(const App *a, size_t from, size_t to, char *text, size_t len,
                           size_t cap)
{
	for (size_t i = from; i < to && len + 80 < cap; i++)
		len += a->entries[i].label
		               ? (size_t)snprintf(text + len, cap - len, "%-8s %s\n", a->entries[i].accel,
		                                  a->entries[i].label)
		               : (size_t)snprintf(text + len, cap - len, "\n");
	return len;
}

/*
 * The help overlay's text: every menu entry with its key (body), then the
 * lab's own notes and the stepping keys (notes).
 */
static void help_text(const App *a, char *body, size_t body_len, char *notes, size_t notes_len)
{
	notes[0] = 0;
	if (a->lab) {
		char keys[1024];
		stepping_keys(a->lab, keys, sizeof keys);
		snprintf(notes, notes_len, "%s%s%s", a->lab->help ? a->lab->help : "",
		         a->lab->help ? "\n\n" : "", keys);
	}
	size_t head = (size_t)snprintf(body, body_len, "%s: keys and menu\n\n",
	                               a->lab ? a->lab->title : "cglab");
	list_entries(a, 0, a->nentries, body, head, body_len);
}

enum { HELP_BODY = 4096, HELP_NOTES = 2048 };

static int help_pages(const App *a)
{
	char body[HELP_BODY], notes[HELP_NOTES];
	help_text(a, body, sizeof body, notes, sizeof notes);
	return helpview_pages(body, notes, a->width, lab_height(a));
}

/* The help overlay, in pages when it does not fit the window (helpview.h). */
static void draw_help(App *a, Canvas *c)
{
	char body[HELP_BODY], notes[HELP_NOTES];
	help_text(a, body, sizeof body, notes, sizeof notes);
	helpview_draw(c, a->width, lab_height(a), body, notes, a->help_page, &a->text);
}

/* The frame: the lab (or the home screen) and the status line, with help the help overlay. */
static void draw_frame(App *a, Canvas *c, bool help)
{
	Canvas view = *c;
	canvas_reset_clip(&view);
	textboxes_clear(&a->text);
	if (!a->lab) {
		draw_home(a, &view);
	} else {
		Canvas lab;
		canvas_sub(&view, (Rect){0, 0, a->width, lab_height(a)}, &lab);
		void *self;
		const Lab *v = viewed(a, &self, NULL);
		stepping_draw(&a->steps, v, self, &lab);
	}
	draw_status(a, &view);
	if (help) {
		textboxes_clear(&a->text); /* the overlay's text is what can be read now */
		draw_help(a, &view);
	}
	Recolour map = {0};
	if (a->light)
		light_theme_add(&map);
	for (size_t i = 0; i < a->recolour.n; i++)
		recolour_add(&map, a->recolour.from[i], a->recolour.to[i]);
	recolour_apply(&map, &view);
}

void app_draw_picture(App *a, Canvas *c)
{
	draw_frame(a, c, false);
}

void app_draw(App *a, Canvas *c)
{
	draw_frame(a, c, a->help);
}
