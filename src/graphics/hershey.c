/*
 * Reading the Hershey fonts (hershey.h says the format).  A font is read
 * whole on first use and parsed into one allocation per glyph; a file that
 * cannot be read or parsed is reported once and remembered as missing.
 */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "graphics/hershey.h"

enum { MAX_FONTS = 16, MAX_FILE = 1 << 20 };

typedef struct {
	char name[32];
	bool failed;
	HersheyFont font;
} Loaded;

static Loaded loaded[MAX_FONTS];
static int nloaded;

/* The directory of the .jhf files: $CGLAB_GRAPHICS_FONTS, else configure's. */
static const char *font_dir(void)
{
	const char *d = getenv("CGLAB_GRAPHICS_FONTS");
	return d && *d ? d : HERSHEY_FONTS_DIR;
}

typedef struct {
	const char *path;
	const char *s, *end; /* the file's text, the cursor at s */
	int line;            /* of s, from 1 */
} Reader;

static bool fail(const Reader *r, const char *expected)
{
	fprintf(stderr, "graphics: %s, line %d: expected %s\n", r->path, r->line, expected);
	return false;
}

/* The value of the next `width` characters as a number (spaces before it allowed). */
static bool field(Reader *r, int width, int *value, const char *what)
{
	int v = 0, digits = 0;
	for (int i = 0; i < width; i++, r->s++) {
		if (r->s >= r->end || *r->s == '\n')
			return fail(r, what);
		char c = *r->s;
		if (c == ' ' && digits == 0)
			continue;
		if (c < '0' || c > '9')
			return fail(r, what);
		v = v * 10 + (c - '0');
		digits++;
	}
	if (!digits)
		return fail(r, what);
	*value = v;
	return true;
}

/* The next coordinate character, a record going on over a line's end. */
static bool coordinate(Reader *r, int *c)
{
	while (r->s < r->end && (*r->s == '\n' || *r->s == '\r')) {
		if (*r->s == '\n')
			r->line++;
		r->s++;
	}
	if (r->s >= r->end || *r->s < ' ' || *r->s > '~')
		return fail(r, "a coordinate character (' ' to '~')");
	*c = *r->s++;
	return true;
}

static bool parse_glyph(Reader *r, HersheyGlyph *g, HersheyFont *f)
{
	int number, count;
	if (!field(r, 5, &number, "a glyph number in columns 1-5") ||
	    !field(r, 3, &count, "a count of coordinate pairs in columns 6-8"))
		return false;
	if (count < 1)
		return fail(r, "at least one coordinate pair (the glyph's edges)");
	int c[2];
	if (!coordinate(r, &c[0]) || !coordinate(r, &c[1]))
		return false;
	g->left = c[0] - 'R';
	g->right = c[1] - 'R';
	if (g->right < g->left)
		return fail(r, "a right edge not left of the left edge");
	g->n = count - 1;
	g->v = malloc((size_t)(g->n ? g->n : 1) * sizeof *g->v);
	if (!g->v)
		return fail(r, "memory for the glyph");
	for (int i = 0; i < g->n; i++) {
		if (!coordinate(r, &c[0]) || !coordinate(r, &c[1]))
			return false;
		bool up = c[0] == ' ' && c[1] == 'R';
		g->v[i][0] = (signed char)(up ? HERSHEY_PEN_UP : c[0] - 'R');
		g->v[i][1] = (signed char)(up ? 0 : c[1] - 'R');
		if (!up) {
			f->top = g->v[i][1] < f->top ? g->v[i][1] : f->top;
			f->bottom = g->v[i][1] > f->bottom ? g->v[i][1] : f->bottom;
		}
	}
	/* The rest of the line is the record's end. */
	while (r->s < r->end && *r->s != '\n') {
		if (*r->s != '\r' && *r->s != ' ')
			return fail(r, "the end of the glyph's line (more pairs than its count)");
		r->s++;
	}
	if (r->s < r->end) {
		r->s++;
		r->line++;
	}
	return true;
}

static void free_font(HersheyFont *f)
{
	for (int k = 0; k < HERSHEY_GLYPHS; k++) {
		free(f->glyph[k].v);
		f->glyph[k].v = NULL;
	}
}

static bool load(const char *name, HersheyFont *f)
{
	char path[4096];
	snprintf(path, sizeof path, "%s/%s.jhf", font_dir(), name);
	FILE *in = fopen(path, "rb");
	if (!in) {
		fprintf(stderr, "graphics: %s: %s (the stroked fonts are Debian's hershey-fonts-data)\n",
		        path, strerror(errno));
		return false;
	}
	char *text = malloc(MAX_FILE);
	size_t n = text ? fread(text, 1, MAX_FILE, in) : 0;
	bool too_big = text && n == MAX_FILE;
	fclose(in);
	Reader r = {path, text, text + n, 1};
	memset(f, 0, sizeof *f);
	f->top = 127;
	f->bottom = -128;
	bool ok = text && !too_big;
	if (!ok)
		fprintf(stderr, "graphics: %s: %s\n", path, text ? "larger than 1 MiB" : "out of memory");
	for (int k = 0; ok && k < HERSHEY_GLYPHS; k++) {
		if (r.s >= r.end) {
			fail(&r, "96 glyphs, ASCII 32 to 127 (the file ended)");
			ok = false;
		} else {
			ok = parse_glyph(&r, &f->glyph[k], f);
		}
	}
	free(text);
	if (ok && f->top > f->bottom)
		ok = fail(&r, "a glyph with points (every glyph was empty)");
	if (!ok)
		free_font(f);
	return ok;
}

const HersheyFont *hershey_font(const char *name)
{
	for (int i = 0; i < nloaded; i++)
		if (strcmp(loaded[i].name, name) == 0)
			return loaded[i].failed ? NULL : &loaded[i].font;
	if (nloaded == MAX_FONTS || strlen(name) >= sizeof loaded[0].name)
		return NULL;
	Loaded *l = &loaded[nloaded++];
	strcpy(l->name, name);
	l->failed = !load(name, &l->font);
	return l->failed ? NULL : &l->font;
}

const HersheyGlyph *hershey_glyph(const HersheyFont *f, unsigned char ch)
{
	if (ch < HERSHEY_FIRST || ch >= HERSHEY_FIRST + HERSHEY_GLYPHS)
		ch = '?';
	return &f->glyph[ch - HERSHEY_FIRST];
}
