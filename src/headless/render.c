#include <stdio.h>
#include <strings.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "config.h"
#include "app/imgformat.h"
#include "app/page.h"
#include "app/outfile.h"
#include "app/replay.h"
#include "app/uiscale.h"
#include "headless/render.h"

enum { MAX_SCRIPT_TEXT = 1 << 20 };

/* The clock that names the pictures a script's Ctrl+S saves: the local time. */
static bool local_now(void *ctx, struct tm *now)
{
	(void)ctx;
	time_t t = time(NULL);
	return localtime_r(&t, now) != NULL;
}

/*
 * What a PNG says about itself: cglab, the lab, and the script replayed,
 * as it was read (the script is read once: it may be a FIFO).  A script
 * over MAX_SCRIPT_TEXT bytes keeps its first whole lines up to that size and
 * then a comment line saying how much was cut.
 */
typedef struct {
	ImageText texts[3];
	size_t n;
	char *script;          /* the text kept, NUL-terminated, or NULL */
	size_t len, cap;
	unsigned long long read; /* the script's bytes, newlines included */
	bool cut;
} Provenance;

static void provenance_init(Provenance *p, const Lab *lab)
{
	memset(p, 0, sizeof *p);
	p->texts[p->n++] = (ImageText){"Software", PACKAGE_NAME " " PACKAGE_VERSION};
	p->texts[p->n++] = (ImageText){"Lab", lab->name};
}

/* script_file_open's sink: keeps each line while the text fits. */
static void provenance_line(void *ctx, const char *line, size_t len)
{
	Provenance *p = ctx;
	p->read += len + 1;
	if (p->cut || p->len + len + 1 > MAX_SCRIPT_TEXT) {
		p->cut = true;
		return;
	}
	if (p->len + len + 2 > p->cap) {
		size_t cap = p->cap ? p->cap : 4096;
		while (cap < p->len + len + 2)
			cap *= 2;
		char *t = realloc(p->script, cap);
		if (!t) {
			p->cut = true; /* the chunk is only provenance: say so rather than fail */
			return;
		}
		p->script = t;
		p->cap = cap;
	}
	memcpy(p->script + p->len, line, len);
	p->len += len;
	p->script[p->len++] = '\n';
	p->script[p->len] = 0;
}

/* After the script is read: the Script chunk, with the cut said in a last comment line. */
static void provenance_finish(Provenance *p)
{
	if (p->cut) {
		char note[160];
		int n = snprintf(note, sizeof note,
		                 "# cut: these are the first %zu of the script's %llu bytes\n", p->len,
		                 p->read);
		char *t = realloc(p->script, p->len + (size_t)n + 1);
		if (!t)
			return;
		p->script = t;
		memcpy(p->script + p->len, note, (size_t)n + 1);
		p->len += (size_t)n;
	}
	if (p->script)
		p->texts[p->n++] = (ImageText){"Script", p->script};
}

/*
 * Writes the picture to path by -o's rules (app/outfile.h), in the format
 * its name or --format chooses; what names the frame in messages.  False
 * with a message on stderr.
 */
static bool save(const char *path, ImageFormat format, const Canvas *canvas,
                 const Provenance *p, const char *what)
{
	OutFile out;
	char err[256];
	bool ok = outfile_open(path, &out, err, sizeof err);
	if (ok) {
		if (image_write(out.f, image_format_for(path, format), canvas, p->texts, p->n, err,
		                sizeof err)) {
			ok = outfile_commit(&out, err, sizeof err);
		} else {
			outfile_abort(&out);
			ok = false;
		}
	}
	if (!ok)
		fprintf(stderr, "cglab: cannot write %s%s: %s\n", path, what, err);
	return ok;
}

/*
 * The pages of a PNG journal, one below the other in one picture, at
 * JOURNAL_PNG_DPI, or at fewer dots an inch when so many pages would make
 * it taller than PNG readers take (page_raster's limit).
 */
enum { JOURNAL_PNG_DPI = 150, JOURNAL_PNG_MIN_DPI = 24, RASTER_MAX_HEIGHT = 32767 };

static bool write_page_png(Page *pg, FILE *f, const Provenance *p, char *err, size_t errlen)
{
	double per_page = (PAGE_HEIGHT_PT + 12) / 72.0 * page_count(pg);
	double dpi = JOURNAL_PNG_DPI;
	if (per_page * dpi > RASTER_MAX_HEIGHT - 1)
		dpi = (double)(int)((RASTER_MAX_HEIGHT - 1) / per_page);
	if (dpi < JOURNAL_PNG_MIN_DPI) {
		snprintf(err, errlen, "%d pages are too many for one PNG (write the journal as PDF)",
		         page_count(pg));
		return false;
	}
	Canvas c;
	if (!page_raster(pg, 0, 0, dpi, &c)) {
		snprintf(err, errlen, "%s", page_error(pg));
		return false;
	}
	bool ok = image_write(f, IMAGE_PNG, &c, p->texts, p->n, err, errlen);
	canvas_free(&c);
	return ok;
}

/*
 * --journal: the run's journal page (journal.h) to path by -o's rules, as
 * PNG for a name ending in .png (any case), else as PDF.  False with a
 * message on stderr.
 */
static bool save_journal(App *app, const char *path, const Provenance *p)
{
	char err[512];
	Page *pg = app_journal(app, p->script ? p->script : "", err, sizeof err);
	if (!pg) {
		fprintf(stderr, "cglab: cannot make the journal page %s: %s\n", path, err);
		return false;
	}
	size_t n = strlen(path);
	bool png = n >= 4 && !strcasecmp(path + n - 4, ".png");
	OutFile out;
	bool ok = outfile_open(path, &out, err, sizeof err);
	if (ok) {
		bool written = png ? write_page_png(pg, out.f, p, err, sizeof err) : page_write_pdf(pg, out.f);
		if (!written && !png)
			snprintf(err, sizeof err, "%s", page_error(pg));
		if (written) {
			ok = outfile_commit(&out, err, sizeof err);
		} else {
			outfile_abort(&out);
			ok = false;
		}
	}
	if (!ok)
		fprintf(stderr, "cglab: cannot write %s: %s\n", path, err);
	page_free(pg);
	return ok;
}

/*
 * The picture the window shows: the shell's, drawn into logical and, at a
 * scale above 1, shown s times larger in canvas (uiscale.h).
 */
typedef struct {
	Canvas logical, canvas; /* logical is canvas itself at scale 1 */
	int scale;
} Picture;

/* Makes the pictures for a w x h output; false if out of memory. */
static bool picture_new(Picture *p, int w, int h, int scale)
{
	p->scale = scale;
	if (!canvas_new(&p->canvas, w, h))
		return false;
	if (scale == 1) {
		p->logical = p->canvas;
		return true;
	}
	return canvas_new(&p->logical, uiscale_logical(w, scale), uiscale_logical(h, scale));
}

static void picture_free(Picture *p)
{
	if (p->scale > 1)
		canvas_free(&p->logical);
	canvas_free(&p->canvas);
}

static void picture_draw(App *app, Picture *p)
{
	app_draw(app, &p->logical);
	if (p->scale > 1)
		uiscale_magnify(&p->logical, &p->canvas, p->scale);
}

/*
 * Writes o->frames frames, 1/fps s of animation time apart: frame k shows
 * the scene at k/fps s after the script.  Tick lengths are whole
 * milliseconds, rounded so that their sum never drifts from k * 1000 / fps.
 */
static bool write_frames(App *app, Picture *pic, const Options *o, const Provenance *p)
{
	const Canvas *canvas = &pic->canvas;
	char path[4096];
	/* -o - streams the frames one after another, as image2pipe readers take them. */
	bool to_stdout = !strcmp(o->output, "-");
	for (int k = 0; k < o->frames; k++) {
		if (k > 0) {
			long before = (long)((k - 1) * 1000L / o->fps), now = (long)(k * 1000L / o->fps);
			app_event(app, &(Event){.type = EV_TICK, .ms = (unsigned)(now - before), .wall = -1});
		}
		picture_draw(app, pic);
		/* The pattern was checked to hold exactly one integer conversion. */
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
#endif
		int len = to_stdout ? snprintf(path, sizeof path, "-")
		                    : snprintf(path, sizeof path, o->output, k);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
		if (len < 0 || (size_t)len >= sizeof path) {
			fprintf(stderr, "cglab: the frame name for frame %d is too long\n", k);
			return false;
		}
		char what[64];
		snprintf(what, sizeof what, " (frame %d of %d)", k, o->frames);
		if (!save(path, o->format, canvas, p, what))
			return false;
	}
	return true;
}

int render_run(const Options *o)
{
	const Lab *lab = lab_find(o->lab);
	if (!lab) {
		fprintf(stderr, "cglab: unknown lab '%s' (cglab --list shows them)\n", o->lab);
		return 2;
	}
	/* The whole script is read and checked before any of it is replayed. */
	ScriptFile script = {0};
	char err[512];
	Provenance prov;
	provenance_init(&prov, lab);
	if (o->script) {
		ScriptStatus ss = script_file_open(&script, o->script, provenance_line, &prov, err,
		                                   sizeof err);
		if (ss != SCRIPT_OK) {
			fprintf(stderr, "cglab: %s\n", err);
			free(prov.script);
			return (int)ss;
		}
		provenance_finish(&prov);
	}

	int status = 1;
	Picture pic = {.scale = o->scale};
	int s = o->scale;
	App *app = app_new(uiscale_logical(o->width, s), uiscale_logical(o->height, s));
	if (!app || !app_open(app, lab) || !picture_new(&pic, o->width, o->height, s)) {
		fprintf(stderr, "cglab: out of memory for a %dx%d canvas\n", o->width, o->height);
		goto out;
	}
	app_set_clock(app, local_now, NULL);
	app_set_light(app, o->light);
	app_set_max_rows(app, o->max_rows);
	app_set_report(app, app_report_stderr, NULL);
	app_set_scale(app, s);
	if (o->script) {
		ScriptStatus ss = replay_script_file(app, &script, err, sizeof err);
		if (ss != SCRIPT_OK) {
			fprintf(stderr, "cglab: %s\n", err);
			status = (int)ss;
			goto out;
		}
	}
	/* Work that stopped part way would make a picture other than the one asked for. */
	if (app_failure(app)) {
		fprintf(stderr, "cglab: %s: %s\n", o->script ? o->script : lab->name, app_failure(app));
		goto out;
	}
	/* A script may resize the window (in the lab's pixels): the frame has the final size. */
	int w, h;
	app_size(app, &w, &h);
	if (w != pic.logical.width || h != pic.logical.height) {
		picture_free(&pic);
		if (!picture_new(&pic, w * s, h * s, s)) {
			fprintf(stderr, "cglab: out of memory for a %dx%d canvas\n", w * s, h * s);
			goto out;
		}
	}
	if (o->journal && !save_journal(app, o->journal, &prov))
		goto out;
	if (!o->output) {
		/* --journal alone: no picture asked for */
	} else if (o->frames == 0) {
		picture_draw(app, &pic);
		if (!save(o->output, o->format, &pic.canvas, &prov, ""))
			goto out;
	} else if (!write_frames(app, &pic, o, &prov)) {
		goto out;
	}
	status = 0;
out:
	picture_free(&pic);
	app_free(app);
	script_file_close(&script);
	free(prov.script);
	return status;
}
