/*
 * The headless run: the virtual clock, the virtual user's keys, the frames
 * the program showed and the picture written at the end (vclock.h states
 * the rules).
 *
 * The last shown frame is kept as the program drew it, colour numbers and
 * the palette of the moment it was shown, and turned into RGB only when it
 * is written: a show is then a comparison and a copy of the canvas, not a
 * table look-up a pixel (a frame of an animation shown at every delay cost
 * twice the drawing when it was converted each time).  It is guarded by
 * its own lock so that the signal thread can write it while the program's
 * thread draws.
 *
 * A PNG output keeps every frame shown, compressed as it is shown
 * (apngout.h), and becomes an animated PNG when there were two or more:
 * its still image is the picture written (what a viewer without APNG and
 * libpng show), and its frames last as long as they did on the clock.
 */

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cglab/apngout.h"
#include "cglab/pngout.h"
#include "cglab/ppm.h"
#include "graphics/gfx.h"
#include "graphics/vclock.h"

enum { KEY_ESCAPE = 27, POLL_MS = 1, DEFAULT_SECONDS = 5 };

/* The compressed frames an animated PNG holds at most; later ones are left out, with a message. */
static const size_t ANIMATION_BYTES = (size_t)256 << 20;

typedef struct {
	atomic_uint_least64_t now_ms; /* the virtual clock (the signal thread reads it) */
	uint64_t press_ms;    /* when the virtual user presses Escape: S */
	uint64_t limit_ms;    /* when the program is stopped: 2 S */
	bool escape_taken;    /* a getch has returned that Escape */
	const char *keys;     /* CGLAB_GRAPHICS_KEYS not yet typed */
	const char *frames;   /* CGLAB_GRAPHICS_FRAMES, or NULL */
	unsigned frame_no;    /* frames written so far */
	struct timespec wall; /* the real time when the clock started */
	Canvas rgb;           /* scratch: a picture being written, in RGB */
	pthread_mutex_t lock; /* guards shown, shown_map, rgb, any_shown and anim */
	Canvas shown;         /* the last frame shown, colour numbers, the canvas's stride */
	uint32_t shown_map[GFX_COLORS]; /* and the RGB of its colour numbers */
	bool any_shown;
	bool animating;       /* the output is a PNG: the frames are kept in anim */
	Apng anim;
	bool signals_watched;
	sigset_t signals;
} VClock;

static VClock vc = {.lock = PTHREAD_MUTEX_INITIALIZER};

static bool ends_in_png(const char *path)
{
	size_t n = strlen(path);
	return n >= 4 && strcmp(path + n - 4, ".png") == 0;
}

/*
 * Writes rgb to path as a PNG: the animation of the frames shown (the last
 * lasting until now) with rgb its still image when animated, else rgb alone.
 */
static bool write_png(const char *path, const Canvas *rgb, bool animated)
{
	FILE *f = fopen(path, "wb");
	char err[256] = "";
	bool ok = f && (animated ? apngout_write(f, &vc.anim, rgb, vc.now_ms, err, sizeof err)
	                         : pngout_write(f, rgb, NULL, 0, err, sizeof err));
	if (f && fclose(f) != 0 && ok) {
		snprintf(err, sizeof err, "%s", strerror(errno));
		ok = false;
	}
	if (!ok)
		fprintf(stderr, "graphics: cannot write %s: %s\n", path, f ? err : strerror(errno));
	return ok;
}

/* Writes rgb to path: PNG when the name ends in .png, binary PPM otherwise. */
static bool write_picture(const char *path, const Canvas *rgb)
{
	if (ends_in_png(path))
		return write_png(path, rgb, false);
	PpmStatus s = ppm_save(path, rgb);
	if (s != PPM_OK)
		fprintf(stderr, "graphics: cannot write %s: %s\n", path, ppm_strerror(s));
	return s == PPM_OK;
}

/* The bytes of a canvas's rows, their padding included (shown has the canvas's stride). */
static size_t canvas_bytes(const Canvas *c)
{
	return (size_t)c->stride * (size_t)c->height * sizeof *c->pixels;
}

/* vc.rgb becomes the last frame shown, in the palette it was shown in (the lock held). */
static void shown_to_rgb(void)
{
	gfx_numbers_to_rgb(&vc.shown, vc.shown_map, &vc.rgb);
}

/*
 * Writes the last frame shown (in vc.rgb) to the output path: the
 * animation when two or more frames were kept, otherwise the picture (the
 * lock held).
 */
static bool write_output(const char *path)
{
	if (vc.animating && vc.anim.count >= 2)
		return write_png(path, &vc.rgb, true);
	return write_picture(path, &vc.rgb);
}

/* Keeps the frame just shown (in vc.rgb) for the animation (the lock held). */
static void keep_frame(void)
{
	char err[256];
	if (vc.anim.bytes > ANIMATION_BYTES) {
		snprintf(err, sizeof err, "its frames passed %zu MiB", ANIMATION_BYTES >> 20);
	} else if (apngout_add(&vc.anim, &vc.rgb, vc.now_ms, err, sizeof err)) {
		return;
	}
	fprintf(stderr, "graphics: the animation keeps its first %zu frames: %s\n", vc.anim.count, err);
	vc.animating = false;
}

/* Writes the frame just shown (in vc.rgb) to the frames directory (the lock held). */
static void write_frame(void)
{
	char path[4096];
	vc.frame_no++;
	if (snprintf(path, sizeof path, "%s/frame-%06u.png", vc.frames, vc.frame_no) >=
	        (int)sizeof path ||
	    !write_picture(path, &vc.rgb)) {
		fprintf(stderr, "graphics: no more frames are written to %s\n", vc.frames);
		vc.frames = NULL;
	}
}

/* Whether every pixel of the canvas (colour numbers) is colour 0. */
static bool blank(const Canvas *c)
{
	for (int y = 0; y < c->height; y++) {
		const uint32_t *row = c->pixels + (size_t)y * (size_t)c->stride;
		for (int x = 0; x < c->width; x++)
			if (row[x] & (GFX_COLORS - 1))
				return false;
	}
	return true;
}

/*
 * Shows the picture: it becomes the last frame shown if it changed since.
 * Two frames are the same when their colour numbers and the RGB of those
 * numbers are (a palette change alone is a new frame, as on the screen).
 * A blank picture (a cleardevice just before the poll, as in
 * `draw; delay; cleardevice; while (!kbhit())`) never replaces a frame,
 * and nothing is shown in text mode.
 */
static void show(void)
{
	/* restorecrtmode's text screen shows text: the picture is not a frame until setgraphmode. */
	if (gfx()->text_mode)
		return;
	/* Headless no other thread presents, so the flag is this file's to clear. */
	bool changed = atomic_exchange(&gfx()->dirty, false) || !vc.any_shown;
	if (!changed)
		return;
	const Canvas *c = gfx_visual_page();
	/* No picture to show into (new_pictures ran out of memory, the device is being lost): nothing is copied. */
	if (!vc.shown.pixels || !c->pixels)
		return;
	if (vc.any_shown && blank(c))
		return;
	uint32_t map[GFX_COLORS];
	gfx_palette_map(map);
	if (vc.any_shown && memcmp(map, vc.shown_map, sizeof map) == 0 &&
	    memcmp(c->pixels, vc.shown.pixels, canvas_bytes(c)) == 0)
		return;
	pthread_mutex_lock(&vc.lock);
	memcpy(vc.shown.pixels, c->pixels, canvas_bytes(c));
	memcpy(vc.shown_map, map, sizeof map);
	vc.any_shown = true;
	if (vc.frames || vc.animating)
		shown_to_rgb();
	if (vc.animating)
		keep_frame();
	if (vc.frames)
		write_frame();
	pthread_mutex_unlock(&vc.lock);
}

static _Noreturn void stop(void)
{
	fprintf(stderr, "graphics: stopped at %.3f s of the headless clock (twice CGLAB_GRAPHICS_SECONDS)\n",
	        (double)vc.now_ms / 1000.0);
	exit(0);
}

/* The signal thread: the last frame shown is written, then the signal takes its default course. */
static void *watch_signals(void *arg)
{
	(void)arg;
	int sig = 0;
	while (sigwait(&vc.signals, &sig) != 0)
		;
	Gfx *g = gfx();
	pthread_mutex_lock(&vc.lock);
	if (g->open && g->headless && g->output && *g->output) {
		if (vc.any_shown) {
			shown_to_rgb();
			write_output(g->output);
		} else {
			/* Read while the program may draw, as a periodic present reads (gfx.h). */
			gfx_to_rgb(&vc.rgb);
			write_picture(g->output, &vc.rgb);
		}
	}
	signal(sig, SIG_DFL);
	sigset_t one;
	sigemptyset(&one);
	sigaddset(&one, sig);
	pthread_sigmask(SIG_UNBLOCK, &one, NULL);
	raise(sig);
	_exit(128 + sig);
}

/* Watches the ending signals whose action is still the default, once per process. */
static void watch_ending_signals(void)
{
	if (vc.signals_watched)
		return;
	static const int ending[] = {SIGTERM, SIGINT, SIGHUP};
	sigemptyset(&vc.signals);
	bool any = false;
	for (size_t i = 0; i < sizeof ending / sizeof ending[0]; i++) {
		struct sigaction old;
		if (sigaction(ending[i], NULL, &old) == 0 && !(old.sa_flags & SA_SIGINFO) &&
		    old.sa_handler == SIG_DFL) {
			sigaddset(&vc.signals, ending[i]);
			any = true;
		}
	}
	if (!any)
		return;
	sigset_t old;
	pthread_sigmask(SIG_BLOCK, &vc.signals, &old);
	pthread_t t;
	if (pthread_create(&t, NULL, watch_signals, NULL) != 0) {
		pthread_sigmask(SIG_SETMASK, &old, NULL);
		return;
	}
	pthread_detach(t);
	vc.signals_watched = true;
}

/* CGLAB_GRAPHICS_SECONDS in milliseconds, or 0 (with a message) when it is not a positive number. */
static uint64_t bound_ms(void)
{
	const char *s = getenv("CGLAB_GRAPHICS_SECONDS");
	if (!s || !*s)
		return DEFAULT_SECONDS * 1000u;
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (errno || *end || !(v >= 0.001 && v <= 1e9)) {
		fprintf(stderr, "graphics: CGLAB_GRAPHICS_SECONDS is '%s', expected a number of seconds"
		        " from 0.001 to 1e9\n", s);
		return 0;
	}
	return (uint64_t)(v * 1000.0 + 0.5);
}

/*
 * The last frame shown and its RGB made the canvas's size, no frame shown
 * yet (the lock held); false, with a message, when out of memory, and then
 * neither is kept: show copies nothing and the end writes no picture.
 */
static bool new_pictures(void)
{
	const Canvas *c = &gfx()->canvas;
	canvas_free(&vc.shown);
	canvas_free(&vc.rgb);
	/* The canvas's own geometry (canvas_new_window), so that a show copies one run. */
	bool ok = canvas_new_window(&vc.shown, c->width, c->height) &&
	          vc.shown.stride == c->stride && canvas_new(&vc.rgb, c->width, c->height);
	vc.any_shown = false;
	if (!ok) {
		fprintf(stderr, "graphics: out of memory for a %dx%d picture\n", c->width, c->height);
		canvas_free(&vc.shown);
		canvas_free(&vc.rgb);
	}
	return ok;
}

bool vclock_resize(void)
{
	pthread_mutex_lock(&vc.lock);
	bool ok = new_pictures();
	/*
	 * An animated PNG has one size: two or more frames of the old one
	 * (an animation already) end it.  One frame alone would never have
	 * been an animation (write_output): it is dropped and the animation
	 * starts again at the new size.
	 */
	if (vc.animating && vc.anim.count >= 2) {
		fprintf(stderr, "graphics: no animation is written: setgraphmode changed the picture's size\n");
		vc.animating = false;
	}
	apngout_free(&vc.anim);
	pthread_mutex_unlock(&vc.lock);
	return ok;
}

bool vclock_start(void)
{
	uint64_t bound = bound_ms();
	if (!bound)
		return false;
	pthread_mutex_lock(&vc.lock);
	bool ok = new_pictures();
	pthread_mutex_unlock(&vc.lock);
	if (!ok)
		return false;
	vc.now_ms = 0;
	clock_gettime(CLOCK_REALTIME, &vc.wall);
	vc.press_ms = bound;
	vc.limit_ms = 2 * bound;
	vc.escape_taken = false;
	vc.keys = getenv("CGLAB_GRAPHICS_KEYS");
	vc.frames = getenv("CGLAB_GRAPHICS_FRAMES");
	if (vc.frames && !*vc.frames)
		vc.frames = NULL;
	vc.frame_no = 0;
	const char *output = gfx()->output;
	vc.animating = output && ends_in_png(output);
	apngout_free(&vc.anim);
	watch_ending_signals();
	return true;
}

void vclock_delay(unsigned milliseconds)
{
	show();
	vc.now_ms += milliseconds;
	if (vc.now_ms >= vc.limit_ms)
		stop();
}

void vclock_show(void)
{
	show();
}

/* A poll is a delay of POLL_MS: the picture shown, then that time passes. */
void vclock_poll(void)
{
	vclock_delay(POLL_MS);
}

bool vclock_kbhit(void)
{
	vclock_poll();
	if (vc.keys && *vc.keys)
		return true;
	return vc.now_ms >= vc.press_ms && !vc.escape_taken;
}

int vclock_getch(void)
{
	show();
	if (vc.keys && *vc.keys)
		return (unsigned char)*vc.keys++;
	if (vc.escape_taken) {
		vc.now_ms = vc.limit_ms;
		stop();
	}
	if (vc.now_ms < vc.press_ms)
		vc.now_ms = vc.press_ms;
	vc.escape_taken = true;
	return KEY_ESCAPE;
}

bool vclock_escape_down(void)
{
	return vc.now_ms >= vc.press_ms;
}

void vclock_realtime(struct timespec *ts)
{
	clock_gettime(CLOCK_REALTIME, ts);
	if (!gfx()->open || !gfx()->headless)
		return;
	*ts = vc.wall;
	ts->tv_sec += (time_t)(vc.now_ms / 1000);
	ts->tv_nsec += (long)(vc.now_ms % 1000) * 1000000L;
	if (ts->tv_nsec >= 1000000000L) {
		ts->tv_sec++;
		ts->tv_nsec -= 1000000000L;
	}
}


/*
 * The end shows the picture once more, as closegraph presents it in the
 * window (so a picture drawn after the last wait is the last frame), and
 * writes the last frame shown: the picture, or the frame before it when
 * it is blank.  After new_pictures ran out of memory there is no picture
 * and nothing is written.
 */
void vclock_finish(void)
{
	Gfx *g = gfx();
	atomic_store(&g->dirty, true);
	show();
	pthread_mutex_lock(&vc.lock);
	if (g->output && *g->output && vc.shown.pixels && vc.rgb.pixels) {
		shown_to_rgb();
		write_output(g->output);
	}
	vc.any_shown = false;
	vc.animating = false;
	apngout_free(&vc.anim);
	canvas_free(&vc.shown);
	canvas_free(&vc.rgb);
	pthread_mutex_unlock(&vc.lock);
}
