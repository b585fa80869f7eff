#ifndef CGLAB_OPTIONS_H
#define CGLAB_OPTIONS_H

/*
 * Command-line options.  Parsing is pure: it fills an Options and reports
 * the first bad argument in a message, and main decides what to print.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "app/imgformat.h"

typedef enum {
	MODE_WINDOW, /* the default: open an X window */
	MODE_RENDER, /* --render LAB: replay a script headless, write a PPM */
	MODE_LIST,   /* --list: print the labs */
	MODE_TRACE,  /* --trace ALGO ARGS...: print a trace table (headless/trace.h) */
	MODE_HELP,
	MODE_VERSION,
} Mode;

/* An X geometry "[=]WxH+X+Y"; each part optional. */
typedef struct {
	bool has_size, has_pos;
	int width, height;
	int x, y;
	bool x_negative, y_negative; /* -X / -Y: from the right / bottom edge */
} Geometry;

typedef struct {
	Mode mode;
	const char *display;  /* -display NAME, or NULL for $DISPLAY */
	Geometry geometry;    /* -geometry */
	const char *lab;      /* --lab NAME (window) or the --render argument */
	bool no_shm;          /* --no-shm */
	int width, height;    /* --size WxH for --render (default 800x600) */
	const char *script;   /* --script FILE: replayed headless, or at start-up in the window */
	const char *output;   /* -o FILE, or NULL (--render --journal without a picture) */
	const char *journal;  /* --journal FILE: --render also writes the journal page */
	ImageFormat format;   /* --format png|ppm, or IMAGE_AUTO: by the name of -o */
	int fps;              /* --fps N: animation frames a second (default 60) */
	int frames;           /* --frames N for --render: a numbered sequence (0: one frame) */
	const char *frame_log;/* --frame-log FILE: the window logs each presented frame's time */
	const char *record;   /* --record FILE: the window writes its input as an event script */
	bool fps_given;       /* --fps was on the command line (it wins over the resource) */
	bool light;           /* --theme light: the print theme (else the dark default) */
	bool theme_given;     /* --theme was on the command line */
	int scale;            /* -scale N: the interface scale, 1..MAX_SCALE (uiscale.h) */
	bool scale_given;     /* -scale was on the command line, or cglab.scale set it */
	bool size_given;      /* --size was on the command line (else 800x600 times the scale) */
	/* X resources (resources.h): the Xt-style options, kept as given. */
	const char *name;       /* -name NAME: resource name, WM_CLASS instance and title */
	const char *title;      /* -title TITLE: the window's whole title, or NULL */
	bool iconic;            /* -iconic: the window starts as an icon */
	const char *foreground; /* -fg COLOR (*foreground) */
	const char *background; /* -bg COLOR (*background) */
	const char *xrm[16];    /* -xrm 'RESOURCE: VALUE', in order */
	int nxrm;
	const struct StudentRun *show; /* --check --show: the window opens on this run (runview.h) */
	int exercise;         /* cglab --exercise ALGO --seed N: the window poses that task */
	int exercise_seed;    /* (an ExerciseAlgo, app_pose_exercise), or exercise = -1 */
	int64_t max_rows;     /* --max-rows N: of the trace tables Ctrl+E and Ctrl+Shift+S write */
	int argc;             /* the whole command line, for WM_COMMAND (argv is the */
	char **argv;          /* caller's, not copied) */
	int trace_argc;       /* --trace: the arguments after it, for the trace frontend */
	char **trace_argv;
} Options;

/* The default window size, DEFAULT_WIDTH x DEFAULT_HEIGHT, is uiscale.h's. */
enum { MAX_SIDE = 8192, DEFAULT_FPS = 60, MAX_FPS = 240, MAX_FRAMES = 100000 };

/*
 * frame_pattern_valid tells whether pattern has exactly one integer
 * conversion (%d, %05d, ...) and no other % except %%, as --frames needs.
 */
bool frame_pattern_valid(const char *pattern);

/* options_parse returns false with a one-line message in err on bad usage. */
bool options_parse(int argc, char **argv, Options *o, char *err, size_t errlen);

/* parse_geometry parses "WxH", "+X+Y", "WxH-X+Y", ... */
bool parse_geometry(const char *s, Geometry *g);

/* parse_size parses "WxH" with both sides in 1..MAX_SIDE. */
bool parse_size(const char *s, int *w, int *h);

/* The --help text. */
extern const char options_usage[];

#endif
