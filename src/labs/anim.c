/*
 * Lab 8, Animation.
 *
 * Six scenes, each a function of scene time alone, so the picture does not
 * depend on the frame rate and a headless render at a given time is
 * reproducible: a pendulum clock (showing the local time in the window, and
 * 10:10:00 plus scene time headless), the Indian national flag hoisted and
 * fluttering, the manual's boat sailing under a rotating sun, a water drop
 * falling into water with spreading ripples, and a kaleidoscope with three
 * patterns.  Space pauses, + and - change the speed, . steps one frame.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cglab/circle.h"
#include "cglab/font.h"
#include "cglab/imm.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "ui/caption.h"
#include "labs/lab.h"
#include "ui/theme.h"

/* Notes for the help overlay, below the table of keys. */
static const char help[] =
	"Every scene is a function of scene time: the same time gives the same picture.\n"
	"Space pauses (no wake-ups while paused), + and - double or halve the speed,\n"
	". steps one frame.  The clock shows the local time in the window.";

enum {
	FRAME_MS_NUM = 1000, FRAME_MS_DEN = 60, /* '.' steps one 60 Hz frame */
	/*
	 * Scene time is counted in units of 1/480 ms: a tick of ms at a speed
	 * of 2^k (k = -3..3) is ms * 2^k * 480 of them and a frame 1000 * 2^k * 8,
	 * whole numbers both, so that ticks of a and b ms leave what one of
	 * a + b does, to the bit (lab.h).
	 */
	UNITS_PER_MS = 8 * FRAME_MS_DEN,
};

typedef enum { SCENE_CLOCK, SCENE_FLAG, SCENE_BOAT, SCENE_DROP, SCENE_KALEIDO, SCENE_COUNT } Scene;

typedef struct {
	LabView view; /* first: the canvas size and the pointer (lab.h) */
	int scene;       /* Scene */
	int pattern;     /* kaleidoscope pattern 0..2 */
	bool paused;
	double speed;    /* scene seconds per real second */
	uint64_t units;  /* scene time, in 1/UNITS_PER_MS ms */
	double t;        /* the same in seconds, for the drawing: set by advance */
	double wall;     /* the last known local time of day, or -1 */
} Anim;

static const char *const scene_names[SCENE_COUNT] = {"pendulum clock", "flag hoisting",
                                                     "boat and sun", "water drop", "kaleidoscope"};

/* The Lab callbacks from here open as every lab's do, by design (lab.h). */
static void *create(int width, int height)
{
	Anim *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	s->view.width = width;
	s->view.height = height;
	s->speed = 1;
	s->wall = -1;
	return s;
}

static void destroy(void *self)
{
	free(self);
}

/*
 * Scene time goes on by eighths units at x1/8: times the speed in eighths
 * (1 .. 64), a whole number of units.
 */
static void advance(Anim *s, uint64_t eighths)
{
	s->units += eighths * (uint64_t)(s->speed * 8);
	s->t = (double)s->units / UNITS_PER_MS / 1000;
}

/* A scene chosen starts from its beginning. */
static void restart(void *self, int unused)
{
	(void)unused;
	Anim *s = self;
	s->units = 0;
	s->t = 0;
}

static void next_pattern(void *self, int unused)
{
	Anim *s = self;
	(void)unused;
	s->pattern = (s->pattern + 1) % 3;
	s->scene = SCENE_KALEIDO;
}

static void faster(void *self, int unused)
{
	Anim *s = self;
	(void)unused;
	s->speed = fmin(8, s->speed * 2);
}

static void slower(void *self, int unused)
{
	Anim *s = self;
	(void)unused;
	s->speed = fmax(0.125, s->speed / 2);
}

static void step(void *self, int unused)
{
	Anim *s = self;
	(void)unused;
	s->paused = true;
	advance(s, (uint64_t)FRAME_MS_NUM * UNITS_PER_MS / FRAME_MS_DEN / 8);
}

/* The lab's menu and keys, one row an item; rows alike by design (choice.h). */
static const Choice menu[] = {
	{"Pendulum clock", '1', 0, RADIO_THEN(Anim, scene, SCENE_CLOCK, restart)},
	{"Flag hoisting", '2', 0, RADIO_THEN(Anim, scene, SCENE_FLAG, restart)},
	{"Boat and sun", '3', 0, RADIO_THEN(Anim, scene, SCENE_BOAT, restart)},
	{"Water drop", '4', 0, RADIO_THEN(Anim, scene, SCENE_DROP, restart)},
	{"Kaleidoscope", '5', 0, RADIO_THEN(Anim, scene, SCENE_KALEIDO, restart)},
	{"Next pattern", 'p', 0, ACTION(next_pattern, 0)},
	SEPARATOR,
	{"Pause", ' ', 0, TOGGLE(Anim, paused)},
	{"Faster", '+', 0, ACTION(faster, 0)},
	{"Slower", '-', 0, ACTION(slower, 0)},
	{"Step one frame", '.', 0, ACTION(step, 0)},
};

static bool tick(void *self, unsigned ms, double wall)
{
	Anim *s = self;
	if (s->paused)
		return false;
	advance(s, (uint64_t)ms * UNITS_PER_MS / 8);
	s->wall = wall;
	return true;
}

static bool clear(void *self)
{
	Anim *s = self;
	restart(s, 0);
	s->speed = 1;
	s->paused = false;
	return true;
}

static bool animating(const void *self)
{
	return !((const Anim *)self)->paused;
}

/* A colour of hue h (0..1, wrapping), full saturation, value v. */
static uint32_t hue(double h, double v)
{
	h -= floor(h);
	double r = fabs(h * 6 - 3) - 1, g = 2 - fabs(h * 6 - 2), b = 2 - fabs(h * 6 - 4);
	r = fmin(1, fmax(0, r)) * v;
	g = fmin(1, fmax(0, g)) * v;
	b = fmin(1, fmax(0, b)) * v;
	return rgb((unsigned)(r * 255), (unsigned)(g * 255), (unsigned)(b * 255));
}

static uint32_t mix(uint32_t a, uint32_t b, double t)
{
	t = fmin(1, fmax(0, t));
	unsigned ra = a >> 16 & 255, ga = a >> 8 & 255, ba = a & 255;
	unsigned rb = b >> 16 & 255, gb = b >> 8 & 255, bb = b & 255;
	return rgb((unsigned)(ra + (rb - (double)ra) * t), (unsigned)(ga + (gb - (double)ga) * t),
	           (unsigned)(ba + (bb - (double)ba) * t));
}

/* A filled regular polygon (a disc approximation) through the immediate-mode layer. */
static void imm_disc(Imm *g, double cx, double cy, double r, int sides)
{
	imm_begin(g, IMM_POLYGON);
	for (int i = 0; i < sides; i++)
		imm_vertex(g, cx + r * cos(2 * M_PI * i / sides), cy + r * sin(2 * M_PI * i / sides));
	imm_end(g);
}

static void imm_rect(Imm *g, double x0, double y0, double x1, double y1)
{
	imm_begin(g, IMM_QUADS);
	imm_vertex(g, x0, y0);
	imm_vertex(g, x1, y0);
	imm_vertex(g, x1, y1);
	imm_vertex(g, x0, y1);
	imm_end(g);
}

/* Sets g's projection to a world of about 200 x 150 units, y up, centred, keeping the aspect. */
static void world(Imm *g, const Canvas *c)
{
	double aspect = (double)c->width / (c->height > 0 ? c->height : 1);
	double h = 150, w = h * aspect;
	if (w < 200) {
		w = 200;
		h = w / aspect;
	}
	imm_ortho(g, -w / 2, w / 2, -h / 2, h / 2);
}

/* Draws the clock and writes the time it shows into time. */
static void draw_clock(const Anim *s, Imm *g, char *time, size_t len)
{
	/* The case, the dial at the top and the pendulum's window below it. */
	imm_color(g, THEME_CLOCK_CASE);
	imm_rect(g, -32, -70, 32, 55);
	imm_color(g, THEME_CLOCK_WINDOW);
	imm_rect(g, -20, -62, 20, 0);
	imm_color(g, THEME_CLOCK_DIAL);
	imm_disc(g, 0, 27, 26, 72);
	imm_color(g, THEME_CLOCK_TICKS);
	for (int i = 0; i < 60; i++) {
		imm_push(g);
		imm_translate(g, 0, 27);
		imm_rotate(g, -6.0 * i);
		double tick = i % 5 ? 2 : 5;
		imm_rect(g, -0.4, 24 - tick, 0.4, 24);
		imm_pop(g);
	}
	/* The time: the real local time in the window, 10:10:00 + t headless. */
	double secs = s->wall >= 0 ? s->wall : 10 * 3600 + 10 * 60 + s->t;
	double sec = fmod(secs, 60), min = fmod(secs / 60, 60), hour = fmod(secs / 3600, 12);
	struct { double angle, len, width; uint32_t color; } hands[3] = {
		{hour * 30, 13, 1.6, THEME_CLOCK_HANDS}, {min * 6, 20, 1.1, THEME_CLOCK_HANDS}, {floor(sec) * 6, 22, 0.4, THEME_CLOCK_SECONDS}};
	for (int i = 0; i < 3; i++) {
		imm_push(g);
		imm_translate(g, 0, 27);
		imm_rotate(g, -hands[i].angle); /* clockwise from twelve */
		imm_color(g, hands[i].color);
		imm_rect(g, -hands[i].width, -3, hands[i].width, hands[i].len);
		imm_pop(g);
	}
	imm_color(g, THEME_CLOCK_HANDS);
	imm_disc(g, 0, 27, 1.5, 16);
	/* A seconds pendulum: period 2 s, theta = theta0 cos(pi t), about the pivot. */
	double theta = 14 * cos(M_PI * s->t);
	imm_push(g);
	imm_translate(g, 0, -2);
	imm_rotate(g, theta);
	imm_color(g, THEME_CLOCK_PENDULUM);
	imm_rect(g, -0.6, -48, 0.6, 0);
	imm_disc(g, 0, -50, 6, 32);
	imm_pop(g);
	snprintf(time, len, "%02d:%02d:%02d", (int)(hour == 0 ? 12 : hour), (int)min, (int)sec);
}

static void draw_flag(const Anim *s, Canvas *c, Imm *g)
{
	imm_color(g, THEME_FLAG_GROUND);
	imm_rect(g, -200, -75, 200, -60); /* the ground */
	imm_color(g, THEME_FLAG_POLE);
	imm_rect(g, -61, -60, -59, 62); /* the pole */
	imm_color(g, THEME_FLAG_FINIAL);
	imm_disc(g, -60, 63, 2.2, 16);
	/* Hoisting for 6 s, eased, then fluttering in the wind. */
	double up = fmin(1, s->t / 6), ease = up * up * (3 - 2 * up);
	double top = -40 + ease * 100, fw = 60, fh = 40;
	double wave = s->t < 6 ? 0.3 : 1;
	static const uint32_t bands[3] = {THEME_FLAG_SAFFRON, THEME_FLAG_WHITE, THEME_FLAG_GREEN};
	/* Vertical strips, each displaced by a travelling wave that grows along the fly. */
	int strips = 40;
	for (int k = 0; k < strips; k++) {
		double x0 = -59 + fw * k / strips, x1 = -59 + fw * (k + 1) / strips;
		double d0 = wave * 3 * (k / (double)strips) * sin(k * 0.35 - s->t * 4);
		double d1 = wave * 3 * ((k + 1) / (double)strips) * sin((k + 1) * 0.35 - s->t * 4);
		for (int b = 0; b < 3; b++) {
			double y0 = top - fh * (b + 1) / 3, y1 = top - fh * b / 3;
			imm_color(g, mix(bands[b], THEME_FLAG_SHADE, 0.15 * (0.5 - 0.5 * sin(k * 0.35 - s->t * 4))));
			imm_begin(g, IMM_QUADS);
			imm_vertex(g, x0, y0 + d0);
			imm_vertex(g, x1, y0 + d1);
			imm_vertex(g, x1, y1 + d1);
			imm_vertex(g, x0, y1 + d0);
			imm_end(g);
		}
	}
	/* The Ashoka Chakra: a navy wheel of 24 spokes in the white band's centre. */
	double cx = -59 + fw / 2, r = fh / 6 * 0.9;
	double cy = top - fh / 2 + wave * 3 * 0.5 * sin(strips / 2 * 0.35 - s->t * 4);
	Point pc = imm_project(g, cx, cy), pr = imm_project(g, cx + r, cy);
	int rp = pr.x - pc.x;
	circle_draw(c, pc.x, pc.y, rp, THEME_FLAG_CHAKRA);
	circle_draw(c, pc.x, pc.y, rp - 1, THEME_FLAG_CHAKRA);
	circle_fill(c, pc.x, pc.y, rp / 5 + 1, THEME_FLAG_CHAKRA);
	for (int i = 0; i < 24; i++) {
		double a = 2 * M_PI * i / 24;
		line_draw(c, pc.x, pc.y, pc.x + (int)lround(rp * cos(a)), pc.y + (int)lround(rp * sin(a)),
		          THEME_FLAG_CHAKRA);
	}
}

static void draw_boat(const Anim *s, Canvas *c, Imm *g)
{
	canvas_clear(c, THEME_BOAT_SKY);
	/* The sun, turning: rays rotate about its centre. */
	imm_push(g);
	imm_translate(g, 60, 45);
	imm_rotate(g, s->t * 30);
	imm_color(g, THEME_BOAT_SUN);
	for (int i = 0; i < 12; i++) {
		imm_push(g);
		imm_rotate(g, i * 30);
		imm_begin(g, IMM_TRIANGLES);
		imm_vertex(g, 14, -2.5);
		imm_vertex(g, 24, 0);
		imm_vertex(g, 14, 2.5);
		imm_end(g);
		imm_pop(g);
	}
	imm_disc(g, 0, 0, 12, 40);
	imm_pop(g);
	/* The sea, with waves moving left. */
	imm_color(g, THEME_BOAT_SEA);
	imm_rect(g, -200, -80, 200, -20);
	imm_color(g, THEME_BOAT_WAVES);
	for (int i = -12; i < 12; i++) {
		double x = i * 18 - fmod(s->t * 10, 18);
		imm_begin(g, IMM_LINE_STRIP);
		for (int k = 0; k <= 8; k++)
			imm_vertex(g, x + k, -30 + 1.5 * sin(k * M_PI / 8));
		imm_end(g);
	}
	/* The boat sails right and wraps around, rocking on the swell. */
	double span = 260, x = fmod(s->t * 20, span) - span / 2;
	imm_push(g);
	imm_translate(g, x, -22 + 1.5 * sin(s->t * 2));
	imm_rotate(g, 3 * sin(s->t * 2));
	imm_color(g, THEME_BOAT_HULL);
	imm_begin(g, IMM_POLYGON);
	imm_vertex(g, -22, 0);
	imm_vertex(g, 22, 0);
	imm_vertex(g, 15, -8);
	imm_vertex(g, -15, -8);
	imm_end(g);
	imm_color(g, THEME_BOAT_MAST);
	imm_rect(g, -0.8, 0, 0.8, 30);
	imm_color(g, THEME_BOAT_SAILS);
	imm_begin(g, IMM_TRIANGLES);
	imm_vertex(g, 1.5, 4);
	imm_vertex(g, 18, 4);
	imm_vertex(g, 1.5, 28);
	imm_vertex(g, -1.5, 6);
	imm_vertex(g, -1.5, 24);
	imm_vertex(g, -13, 6);
	imm_end(g);
	imm_pop(g);
}

/* The drop: falls 100 units under g = 200 units/s^2, then ripples for 3 s; repeats every 5 s. */
static void draw_drop(const Anim *s, Canvas *c, Imm *g)
{
	canvas_clear(c, THEME_DROP_NIGHT);
	double water = -30, h0 = 100, grav = 200, period = 5;
	double t = fmod(s->t, period), t_hit = sqrt(2 * h0 / grav);
	imm_color(g, THEME_DROP_WATER);
	imm_rect(g, -200, -80, 200, water);
	if (t < t_hit) {
		double y = water + h0 - grav * t * t / 2;
		imm_color(g, THEME_DROP_DROP);
		imm_disc(g, 0, y + 2.5, 2.5, 20);
		imm_begin(g, IMM_TRIANGLES);
		imm_vertex(g, -2.4, y + 3.2);
		imm_vertex(g, 2.4, y + 3.2);
		imm_vertex(g, 0, y + 8);
		imm_end(g);
	} else {
		double dt = t - t_hit;
		/* The splash: droplets thrown up and out, falling back under gravity. */
		for (int k = 0; k < 8; k++) {
			double vx = (k - 3.5) * 9, vy = 45 - fabs(k - 3.5) * 6;
			double x = vx * dt, y = water + vy * dt - grav * dt * dt / 2;
			if (y > water) {
				imm_color(g, THEME_DROP_DROP);
				imm_disc(g, x, y, 1.2, 10);
			}
		}
		/* Ripples: rings spreading at 30 units/s, one every 0.3 s, fading as they go. */
		for (int k = 0; k < 5; k++) {
			double age = dt - k * 0.3;
			if (age <= 0)
				continue;
			double r = 30 * age, fade = fmax(0, 1 - age / 3);
			imm_color(g, mix(THEME_DROP_WATER, THEME_DROP_RIPPLE, fade));
			imm_begin(g, IMM_LINE_LOOP);
			for (int i = 0; i < 96; i++)
				imm_vertex(g, r * cos(2 * M_PI * i / 96), water - 8 + 0.25 * r * sin(2 * M_PI * i / 96));
			imm_end(g);
		}
	}
}

/* One wedge of the kaleidoscope, mirrored into `folds` pairs of copies. */
static void draw_kaleido(const Anim *s, Canvas *c, Imm *g)
{
	canvas_clear(c, THEME_KALEIDO_BG);
	static const int folds[3] = {6, 8, 12};
	int n = folds[s->pattern];
	double wedge = 360.0 / n;
	for (int k = 0; k < n; k++)
		for (int mirror = 0; mirror < 2; mirror++) {
			imm_push(g);
			imm_rotate(g, k * wedge);
			if (mirror) {
				/* Reflect across the wedge's bisector: rotate, flip y, rotate back. */
				imm_rotate(g, wedge / 2);
				imm_scale(g, 1, -1);
				imm_rotate(g, -wedge / 2);
			}
			for (int i = 0; i < 7; i++) {
				double phase = s->t * 0.25 + i * 0.13;
				double rr = 12 + 9 * i + 6 * sin(s->t * 0.9 + i);
				double a = (wedge / 2) * (0.5 + 0.45 * sin(s->t * 0.7 + i * 1.7)) * M_PI / 180;
				double x = rr * cos(a), y = rr * sin(a);
				imm_color(g, hue(phase, 1));
				switch (s->pattern) {
				case 0: /* triangles */
					imm_begin(g, IMM_TRIANGLES);
					imm_vertex(g, x, y);
					imm_vertex(g, x + 7, y + 2);
					imm_vertex(g, x + 2, y + 6);
					imm_end(g);
					break;
				case 1: /* discs */
					imm_disc(g, x, y, 2 + i % 3, 16);
					break;
				default: /* lines */
					imm_begin(g, IMM_LINES);
					imm_vertex(g, x, y);
					imm_vertex(g, x + 10 * cos(s->t + i), y + 10 * sin(s->t + i));
					imm_end(g);
					break;
				}
			}
			imm_pop(g);
		}
}

static void draw(void *self, Canvas *c)
{
	Anim *s = self;
	canvas_clear(c, THEME_BG);
	/* Every scene draws through one immediate-mode layer in the world() frame. */
	Imm g;
	imm_init(&g, c);
	world(&g, c);
	char hint[32] = "";
	switch (s->scene) {
	case SCENE_CLOCK: draw_clock(s, &g, hint, sizeof hint); break;
	case SCENE_FLAG: draw_flag(s, c, &g); break;
	case SCENE_BOAT: draw_boat(s, c, &g); break;
	case SCENE_DROP: draw_drop(s, c, &g); break;
	default: draw_kaleido(s, c, &g); break;
	}
	imm_free(&g);
	char title[96];
	snprintf(title, sizeof title, "%s%s, t = %.2f s, speed x%g", scene_names[s->scene],
	         s->paused ? " (paused)" : "", s->t, s->speed);
	/* Last, on a backdrop: readable over every scene. */
	caption_draw_backdrop(c, title, hint[0] ? hint : NULL);
}

static void status(const void *self, char *buf, size_t len)
{
	const Anim *s = self;
	snprintf(buf, len, "%s | %s | t %.2f s x%g | 1-5 scenes, space pause, +/- speed",
	         scene_names[s->scene], s->paused ? "paused" : "running", s->t, s->speed);
}

const Lab lab_anim = {
	.number = 8, .name = "anim", .title = "Animation",
	.summary = "Pendulum clock, flag hoisting, boat, water drop and kaleidoscope.",
	LAB_CALLBACKS(menu, help), .animating = animating, .tick = tick,
	.resize = lab_view_resize,
};
