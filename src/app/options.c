#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/number.h"
#include "app/options.h"
#include "app/trace_export.h"
#include "app/uiscale.h"

const char options_usage[] =
	"Usage: cglab [OPTION]...\n"
	"       cglab --render LAB [--size WxH] [--script FILE] -o OUT.ppm\n"
	"       cglab --trace ALGO ARGS... [--format text|csv|md] [--max-rows N] [-o FILE]\n"
	"       cglab --check KIND FILE... [--algo dda|bresenham] [--conn 4|8] [--format text|csv]\n"
	"       cglab --exercise ALGO --seed N --task|--key|--answers FILE\n"
	"       cglab --exercise-sheet ALGO --seeds A-B [--answers] -o FILE.pdf\n"
	"A computer graphics laboratory: the classic 2D algorithms, drawn pixel by pixel.\n"
	"\n"
	"Window options:\n"
	"  -display NAME      X display to use (default: $DISPLAY)\n"
	"  -geometry GEOM     window size and position, [=]WxH+X+Y (-X, -Y: from the\n"
	"                     right, bottom edge)\n"
	"  -title TITLE       the window's title (default: NAME and the lab's)\n"
	"  -iconic            start as an icon\n"
	"  -rv, +rv           reverse video: the light theme, or the dark one\n"
	"  --lab NAME         open lab NAME (or its number) instead of the home screen\n"
	"  --no-shm           present with XPutImage, not the MIT-SHM extension\n"
	"  --frame-log FILE   log the time of every presented frame (for benchmarks)\n"
	"  --record FILE      write everything done in the window as an event script\n"
	"                     that --render --script FILE replays to the same picture\n"
	"  -name NAME         resource name, WM_CLASS instance and title (default\n"
	"                     $RESOURCE_NAME, else cglab)\n"
	"  -xrm 'RES: VALUE'  a resource line, as in ~/.Xresources (see the man page)\n"
	"  -fg, -bg COLOR     the shell's ink and the canvas background (X colour names)\n"
	"  -scale N           the interface scale for HiDPI screens, 1..8 (default from\n"
	"                     Xft.dpi: 192 dpi gives 2); also for --render\n"
	"\n"
	"Headless options:\n"
	"  --render LAB       replay a script without a display and write the last frame\n"
	"  --size WxH         canvas size for --render (default 800x600 times the scale)\n"
	"  --script FILE      event script to replay (default: none, the demo scene);\n"
	"                     in the window it is replayed at start-up\n"
	"  -o, --output FILE  the picture to write (required with --render): PNG, or\n"
	"                     binary PPM for a name ending in .ppm; - for standard\n"
	"                     output; a regular file is replaced atomically, a device\n"
	"                     or FIFO written in place, a link followed\n"
	"  --format FMT       png or ppm, whatever the name of the output\n"
	"  --frames N         write N frames, 1/fps s apart, to OUT (a pattern like\n"
	"                     frame-%04d.ppm)\n"
	"  --fps N            animation frames a second, 1..240 (default 60)\n"
	"  --journal FILE     also write the run's journal page: the picture, the trace\n"
	"                     table whole and the inputs, as PDF (PNG for a .png name)\n"
	"  --theme NAME       dark (the default) or light, the print theme\n"
	"  --max-rows N       the rows a trace table written by Ctrl+E or Ctrl+Shift+S\n"
	"                     may have (default 1000000); a longer one is cut, saying so\n"
	"\n"
	"  --trace ALGO ...   print the trace table of one run of an algorithm\n"
	"                     (cglab --trace help lists them)\n"
	"Checking students' programs:\n"
	"  --check KIND FILE  compile FILE against graphics.h and compare its function\n"
	"                     with cglab's, case by case (cglab --check help: the kinds)\n"
	"  --exercise ALGO    the task of --seed N (a roll number): its statement\n"
	"                     (--task), its answer table as CSV (--key), or the marks of\n"
	"                     a student's table (--answers FILE; cglab --exercise help)\n"
	"  --exercise-sheet ALGO  a printable PDF of seeds A-B's tasks, one a page with\n"
	"                     a blank table (--seeds A-B -o FILE.pdf), or their key (--answers)\n"
	"\n"
	"  --list             list the labs and exit\n"
	"  --help             show this help and exit\n"
	"  --version          show the version and exit\n"
	"\n"
	"Each option may be given once; options that contradict each other are refused.\n"
	"The X options (one dash) may be abbreviated while unambiguous: -geom, -disp.\n"
	"Exit status: 0 success, 1 failure (display, files, memory), 2 bad usage or script.\n";

/* Reads a whole number in [lo, hi] from the start of *s, advancing it. */
static bool read_int(const char **s, long lo, long hi, int *out)
{
	long v;
	if (!parse_whole_prefix(s, lo, hi, &v))
		return false;
	*out = (int)v;
	return true;
}

bool parse_geometry(const char *s, Geometry *g)
{
	memset(g, 0, sizeof *g);
	if (*s == '=') /* the old form's marker, as XParseGeometry allows */
		s++;
	if (!*s)
		return false;
	if (*s != '+' && *s != '-') {
		if (!read_int(&s, 1, MAX_SIDE, &g->width) || (*s != 'x' && *s != 'X'))
			return false;
		s++;
		if (!read_int(&s, 1, MAX_SIDE, &g->height))
			return false;
		g->has_size = true;
	}
	if (*s) {
		if (*s != '+' && *s != '-')
			return false;
		g->x_negative = *s++ == '-';
		if (!read_int(&s, 0, 1000000, &g->x) || (*s != '+' && *s != '-'))
			return false;
		g->y_negative = *s++ == '-';
		if (!read_int(&s, 0, 1000000, &g->y) || *s)
			return false;
		g->has_pos = true;
	}
	return true;
}

bool frame_pattern_valid(const char *p)
{
	int conversions = 0;
	for (; *p; p++) {
		if (*p != '%')
			continue;
		if (p[1] == '%') {
			p++;
			continue;
		}
		p++;
		while (*p >= '0' && *p <= '9')
			p++;
		if (*p != 'd')
			return false;
		conversions++;
	}
	return conversions == 1;
}

/* Reads all of s as a whole number in [lo, hi] into an int. */
static bool whole_number(const char *s, long lo, long hi, int *out)
{
	long v;
	if (!parse_whole(s, lo, hi, &v))
		return false;
	*out = (int)v;
	return true;
}

/*
 * An option's value as a whole number from 1 to hi into *out; false with
 * "bad OPTION 'VALUE': expected ..." in err when it is not one.
 */
static bool whole_option(const char *option, const char *v, int hi, int *out, char *err,
                         size_t errlen)
{
	if (whole_number(v, 1, hi, out))
		return true;
	snprintf(err, errlen, "bad %s '%s': expected a whole number from 1 to %d", option, v, hi);
	return false;
}

bool parse_size(const char *s, int *w, int *h)
{
	Geometry g;
	if (!parse_geometry(s, &g) || !g.has_size || g.has_pos)
		return false;
	*w = g.width;
	*h = g.height;
	return true;
}

/* The options, whatever their spelling.  An enum, then a table of its words:
 * alike in shape to headless/trace.c's pipe_words only, a different job. */
typedef enum {
	OPT_HELP, OPT_VERSION, OPT_LIST, OPT_DISPLAY, OPT_GEOMETRY, OPT_LAB, OPT_NO_SHM, OPT_RENDER,
	OPT_SIZE, OPT_SCRIPT, OPT_OUTPUT, OPT_FPS, OPT_FRAMES, OPT_FRAME_LOG, OPT_FORMAT, OPT_RECORD,
	OPT_NAME, OPT_FG, OPT_BG, OPT_XRM, OPT_THEME, OPT_SCALE, OPT_MAX_ROWS, OPT_JOURNAL, OPT_TITLE,
	OPT_ICONIC, OPT_REVERSE, OPT_COUNT
} OptId;

static const struct {
	const char *name;
	OptId id;
	bool takes_value;
} spellings[] = {
	{"--help", OPT_HELP, false},        {"-h", OPT_HELP, false},
	{"-help", OPT_HELP, false},         {"--version", OPT_VERSION, false},
	{"-version", OPT_VERSION, false},   {"--list", OPT_LIST, false},
	{"-display", OPT_DISPLAY, true},    {"--display", OPT_DISPLAY, true},
	{"-d", OPT_DISPLAY, true},          {"-geometry", OPT_GEOMETRY, true},
	{"--geometry", OPT_GEOMETRY, true}, {"-g", OPT_GEOMETRY, true},
	{"--lab", OPT_LAB, true},           {"--no-shm", OPT_NO_SHM, false},
	{"--render", OPT_RENDER, true},     {"--size", OPT_SIZE, true},
	{"--script", OPT_SCRIPT, true},     {"-o", OPT_OUTPUT, true},
	{"--output", OPT_OUTPUT, true},     {"--fps", OPT_FPS, true},
	{"--frames", OPT_FRAMES, true},     {"--frame-log", OPT_FRAME_LOG, true},
	{"--format", OPT_FORMAT, true},     {"--record", OPT_RECORD, true},
	{"-name", OPT_NAME, true},          {"--name", OPT_NAME, true},
	{"-fg", OPT_FG, true},              {"-foreground", OPT_FG, true},
	{"-bg", OPT_BG, true},              {"-background", OPT_BG, true},
	{"-xrm", OPT_XRM, true},            {"--theme", OPT_THEME, true},
	{"-scale", OPT_SCALE, true},        {"--scale", OPT_SCALE, true},
	{"--max-rows", OPT_MAX_ROWS, true}, {"--journal", OPT_JOURNAL, true},
	{"-title", OPT_TITLE, true},        {"--title", OPT_TITLE, true},
	{"-iconic", OPT_ICONIC, false},     {"--iconic", OPT_ICONIC, false},
	{"-rv", OPT_REVERSE, false},        {"-reverse", OPT_REVERSE, false},
	{"+rv", OPT_REVERSE, false},
};

/*
 * The spelling of option a: its exact name, else (for the X options, spelt
 * with one dash) the one option whose one-dash names a begins, as Xt's
 * command line takes "-geom" for -geometry.  -1 when none or several match.
 */
static int spelling_of(const char *a)
{
	size_t n = sizeof spellings / sizeof spellings[0];
	for (size_t k = 0; k < n; k++)
		if (!strcmp(a, spellings[k].name))
			return (int)k;
	if (a[0] != '-' || a[1] == '-' || !a[1])
		return -1;
	int found = -1;
	for (size_t k = 0; k < n; k++) {
		const char *name = spellings[k].name;
		if (name[0] != '-' || name[1] == '-' || strncmp(name, a, strlen(a)))
			continue;
		if (found >= 0 && spellings[found].id != spellings[k].id)
			return -1; /* ambiguous */
		if (found < 0)
			found = (int)k;
	}
	return found;
}

/*
 * Options that contradict each other: with `with` given, `what` may not be
 * (if `when_given`) or must be (if not).  The first rule broken is reported.
 */
static const struct {
	OptId with, what;
	bool when_given;
	const char *why;
} rules[] = {
	{OPT_LIST, OPT_RENDER, true, "--list only lists the labs"},
	{OPT_LIST, OPT_LAB, true, "--list only lists the labs"},
	{OPT_LIST, OPT_DISPLAY, true, "--list only lists the labs"},
	{OPT_LIST, OPT_GEOMETRY, true, "--list only lists the labs"},
	{OPT_LIST, OPT_NO_SHM, true, "--list only lists the labs"},
	{OPT_LIST, OPT_SIZE, true, "--list only lists the labs"},
	{OPT_LIST, OPT_SCRIPT, true, "--list only lists the labs"},
	{OPT_LIST, OPT_OUTPUT, true, "--list only lists the labs"},
	{OPT_LIST, OPT_FPS, true, "--list only lists the labs"},
	{OPT_LIST, OPT_FRAMES, true, "--list only lists the labs"},
	{OPT_LIST, OPT_FRAME_LOG, true, "--list only lists the labs"},
	{OPT_RENDER, OPT_LAB, true, "--render LAB names the lab already"},
	{OPT_RENDER, OPT_DISPLAY, true, "--render uses no display"},
	{OPT_RENDER, OPT_GEOMETRY, true, "--render has no window (use --size)"},
	{OPT_RENDER, OPT_NO_SHM, true, "--render uses no display"},
	{OPT_RENDER, OPT_FRAME_LOG, true, "--render presents no frames to log"},
	{OPT_RENDER, OPT_RECORD, true, "--render has no window to record"},
	{OPT_RENDER, OPT_NAME, true, "--render uses no display"},
	{OPT_RENDER, OPT_FG, true, "--render uses no display"},
	{OPT_RENDER, OPT_BG, true, "--render uses no display"},
	{OPT_RENDER, OPT_XRM, true, "--render uses no display"},
	{OPT_RENDER, OPT_TITLE, true, "--render has no window"},
	{OPT_RENDER, OPT_ICONIC, true, "--render has no window"},
	{OPT_REVERSE, OPT_THEME, true, "both choose the theme"},
	{OPT_LIST, OPT_TITLE, true, "--list only lists the labs"},
	{OPT_LIST, OPT_ICONIC, true, "--list only lists the labs"},
	{OPT_LIST, OPT_RECORD, true, "--list only lists the labs"},
	{OPT_LIST, OPT_FORMAT, true, "--list only lists the labs"},
	{OPT_LIST, OPT_SCALE, true, "--list only lists the labs"},
	{OPT_LIST, OPT_MAX_ROWS, true, "--list only lists the labs"},
	{OPT_FORMAT, OPT_RENDER, false, "--format goes with --render"},
	{OPT_JOURNAL, OPT_RENDER, false, "--journal goes with --render (Ctrl+P prints in the window)"},
	{OPT_JOURNAL, OPT_FRAMES, true, "--journal prints one run, not a sequence of frames"},
	{OPT_SIZE, OPT_RENDER, false, "--size, --frames and -o go with --render (use -geometry "
	                              "for the window)"},
	{OPT_FRAMES, OPT_RENDER, false, "--size, --frames and -o go with --render (use -geometry "
	                                "for the window)"},
	{OPT_OUTPUT, OPT_RENDER, false, "--size, --frames and -o go with --render (use -geometry "
	                                "for the window)"},
};

/* The value of option argv[*i], or NULL (with a message) if missing. */
static const char *value(int argc, char **argv, int *i, char *err, size_t errlen)
{
	if (*i + 1 >= argc) {
		snprintf(err, errlen, "option '%s' needs a value", argv[*i]);
		return NULL;
	}
	return argv[++*i];
}

/* Checks the rules between the options given (their spellings, or NULL). */
static bool consistent(const char *const given[OPT_COUNT], char *err, size_t errlen)
{
	for (size_t r = 0; r < sizeof rules / sizeof rules[0]; r++) {
		const char *with = given[rules[r].with], *what = given[rules[r].what];
		if (!with || (what != NULL) != rules[r].when_given)
			continue;
		if (rules[r].when_given)
			snprintf(err, errlen, "'%s' and '%s' contradict each other: %s", with, what,
			         rules[r].why);
		else
			snprintf(err, errlen, "%s", rules[r].why);
		return false;
	}
	if (given[OPT_RENDER] && !given[OPT_OUTPUT] && !given[OPT_JOURNAL]) {
		snprintf(err, errlen, "--render needs an output file: -o OUT.ppm, or --journal OUT.pdf");
		return false;
	}
	/* Only the window and --frames use a frame rate. */
	if (given[OPT_FPS] && given[OPT_RENDER] && !given[OPT_FRAMES]) {
		snprintf(err, errlen, "--fps goes with --frames in --render (a single frame has no rate)");
		return false;
	}
	return true;
}

bool options_parse(int argc, char **argv, Options *o, char *err, size_t errlen)
{
	memset(o, 0, sizeof *o);
	o->mode = MODE_WINDOW;
	o->width = DEFAULT_WIDTH;
	o->height = DEFAULT_HEIGHT;
	o->fps = DEFAULT_FPS;
	o->scale = 1;
	o->max_rows = TRACE_DEFAULT_MAX_ROWS;
	o->exercise = -1;
	o->argc = argc;
	o->argv = argv;
	const char *given[OPT_COUNT] = {0};
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i], *v = NULL;
		if (!strcmp(a, "--trace")) {
			/* Everything after --trace is the trace's own (negative numbers included). */
			if (i != 1) {
				snprintf(err, errlen, "--trace comes first: cglab --trace ALGO ARGS...");
				return false;
			}
			o->mode = MODE_TRACE;
			o->trace_argc = argc - i - 1;
			o->trace_argv = argv + i + 1;
			return true;
		}
		int k = spelling_of(a);
		if (k < 0) {
			snprintf(err, errlen, "unknown option '%s' (try --help)", a);
			return false;
		}
		OptId id = spellings[k].id;
		/* --help and --version win over everything after them. */
		if (id == OPT_HELP || id == OPT_VERSION) {
			o->mode = id == OPT_HELP ? MODE_HELP : MODE_VERSION;
			return true;
		}
		if (given[id] && id != OPT_XRM) {
			snprintf(err, errlen, "'%s' is given twice", a);
			return false;
		}
		given[id] = a;
		if (spellings[k].takes_value && !(v = value(argc, argv, &i, err, errlen)))
			return false;
		if (v && !*v) {
			snprintf(err, errlen, "option '%s' needs a value, not an empty one", a);
			return false;
		}
		/* One case an option, alike in shape by design: read the value, refuse
		 * it in the option's own words, note that it was given. */
		switch (id) {
		case OPT_HELP:
		case OPT_VERSION:
		case OPT_COUNT: break;
		case OPT_LIST: o->mode = MODE_LIST; break;
		case OPT_DISPLAY: o->display = v; break;
		case OPT_GEOMETRY:
			if (!parse_geometry(v, &o->geometry)) {
				snprintf(err, errlen, "bad geometry '%s': expected [=]WxH+X+Y (sides 1..%d)", v,
				         MAX_SIDE);
				return false;
			}
			break;
		case OPT_LAB: o->lab = v; break;
		case OPT_NO_SHM: o->no_shm = true; break;
		case OPT_RENDER:
			o->lab = v;
			o->mode = MODE_RENDER;
			break;
		case OPT_SIZE:
			if (!parse_size(v, &o->width, &o->height)) {
				snprintf(err, errlen, "bad size '%s': expected WxH with sides 1..%d", v, MAX_SIDE);
				return false;
			}
			o->size_given = true;
			break;
		case OPT_SCALE:
			if (!whole_option("-scale", v, MAX_SCALE, &o->scale, err, errlen))
				return false;
			o->scale_given = true;
			break;
		case OPT_MAX_ROWS:
			if (!trace_max_rows_parse(v, &o->max_rows)) {
				snprintf(err, errlen, "bad --max-rows '%s': %s", v, trace_max_rows_expected);
				return false;
			}
			break;
		case OPT_SCRIPT: o->script = v; break;
		case OPT_OUTPUT: o->output = v; break;
		case OPT_JOURNAL: o->journal = v; break;
		case OPT_FPS:
			if (!whole_option("--fps", v, MAX_FPS, &o->fps, err, errlen))
				return false;
			o->fps_given = true;
			break;
		case OPT_FRAMES:
			if (!whole_option("--frames", v, MAX_FRAMES, &o->frames, err, errlen))
				return false;
			break;
		case OPT_FRAME_LOG: o->frame_log = v; break;
		case OPT_FORMAT:
			if (!image_format_parse(v, &o->format)) {
				snprintf(err, errlen, "bad --format '%s': expected png or ppm", v);
				return false;
			}
			break;
		case OPT_RECORD: o->record = v; break;
		case OPT_THEME:
			if (strcmp(v, "dark") && strcmp(v, "light")) {
				snprintf(err, errlen, "bad --theme '%s': expected dark or light", v);
				return false;
			}
			o->light = !strcmp(v, "light");
			o->theme_given = true;
			break;
		case OPT_NAME: o->name = v; break;
		case OPT_TITLE: o->title = v; break;
		case OPT_ICONIC: o->iconic = true; break;
		case OPT_REVERSE:
			o->light = a[0] == '-'; /* -rv reverses the dark default; +rv keeps it */
			o->theme_given = true;
			break;
		case OPT_FG: o->foreground = v; break;
		case OPT_BG: o->background = v; break;
		case OPT_XRM:
			if (o->nxrm == (int)(sizeof o->xrm / sizeof o->xrm[0])) {
				snprintf(err, errlen, "too many -xrm options (at most %d)", o->nxrm);
				return false;
			}
			o->xrm[o->nxrm++] = v;
			break;
		}
	}
	if (!consistent(given, err, errlen))
		return false;
	if (o->mode == MODE_RENDER && !o->size_given) {
		o->width = DEFAULT_WIDTH * o->scale;
		o->height = DEFAULT_HEIGHT * o->scale;
	}
	if (o->frames && o->output && strcmp(o->output, "-") && !frame_pattern_valid(o->output)) {
		snprintf(err, errlen, "--frames needs an output pattern with one %%d, like frame-%%04d.ppm");
		return false;
	}
	return true;
}
