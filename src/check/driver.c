/*
 * The driver of `cglab --check`: the main linked with a student's file.
 * cglab writes this source into the child's temporary directory and
 * compiles it there, so it uses only graphics.h and the C library.
 *
 * It is compiled with one of CHECK_LINE, CHECK_CIRCLE, CHECK_ELLIPSE, CHECK_FLOOD,
 * CHECK_BOUNDARY, CHECK_SCANLINE, CHECK_CLIP, CHECK_TRANSFORM or
 * CHECK_BEZIER defined, so that it calls (and needs) only the function of
 * the kind being checked.
 *
 * Usage: driver KIND ARGS...  (one case a run)
 *   line X0 Y0 X1 Y1          calls draw_line
 *   circle XC YC R            calls draw_circle
 *   ellipse XC YC RX RY       calls draw_ellipse
 *   flood-fill CANVAS X Y FILL OLD       calls flood_fill after loading CANVAS
 *   boundary-fill CANVAS X Y FILL BORDER calls boundary_fill likewise
 *   scanline-fill N X0 Y0 X1 Y1 ...      calls fill_polygon
 *   cohen-sutherland XMIN YMIN XMAX YMAX X0 Y0 X1 Y1   calls clip_line
 *   transform M00 M01 M02 M10 M11 M12 M20 M21 M22 X Y  calls transform_point
 *   bezier T N X0 Y0 X1 Y1 ...           calls bezier_point
 * CANVAS is a file "W H\n" followed by W*H bytes of colour numbers.
 *
 * Every putpixel call the student makes is recorded as "P x y color\n";
 * the kinds that compute numbers record them as "R v1 v2 ...\n";
 * a normal return adds "E depth frame\n", with depth the deepest stack
 * (bytes below the driver's frame) seen at a putpixel and frame the
 * commonest step down between two putpixels (one call of a recursion).
 * Records go to fd 3 in blocks; a crash signal flushes the pending block
 * (and "X depth frame\n")
 * before the signal kills the process, so cglab knows the last step.
 */

#include <graphics.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(CHECK_LINE)
void draw_line(int x0, int y0, int x1, int y1);
#elif defined(CHECK_CIRCLE)
void draw_circle(int xc, int yc, int r);
#elif defined(CHECK_ELLIPSE)
void draw_ellipse(int xc, int yc, int rx, int ry);
#elif defined(CHECK_FLOOD)
void flood_fill(int x, int y, int fill_color, int old_color);
#elif defined(CHECK_BOUNDARY)
void boundary_fill(int x, int y, int fill_color, int boundary_color);
#elif defined(CHECK_SCANLINE)
void fill_polygon(int n, int *points);
#elif defined(CHECK_CLIP)
int clip_line(double xmin, double ymin, double xmax, double ymax, double *x0, double *y0,
              double *x1, double *y1);
#elif defined(CHECK_TRANSFORM)
void transform_point(double m[3][3], double x, double y, double *xp, double *yp);
#elif defined(CHECK_BEZIER)
void bezier_point(double t, int n, const double *points, double *x, double *y);
#endif

static char block[1 << 16];
static size_t used;
static char *stack_base;
static long max_depth;
/*
 * The stack's steps down between two putpixel calls, counted by size: a
 * recursive fill plots, then calls itself, so its commonest step is the
 * bytes of one of its calls.
 */
enum { MAX_FRAME = 4096 };
static long last_depth = -1;
static unsigned frame_steps[MAX_FRAME];

static void flush_block(void)
{
	size_t off = 0;
	while (off < used) {
		ssize_t n = write(3, block + off, used - off);
		if (n <= 0)
			break;
		off += (size_t)n;
	}
	used = 0;
}

static void append(const char *s, size_t n)
{
	if (used + n > sizeof block)
		flush_block();
	memcpy(block + used, s, n);
	used += n;
}

/* Formats a long without stdio (also used in the signal handler). */
static size_t put_long(char *out, long v)
{
	char tmp[24];
	size_t n = 0, k = 0;
	unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
	do
		tmp[n++] = (char)('0' + u % 10);
	while (u /= 10);
	if (v < 0)
		out[k++] = '-';
	while (n)
		out[k++] = tmp[--n];
	return k;
}

static void record(void *ctx, int x, int y, int color)
{
	char here;
	(void)ctx;
	long depth = (long)(stack_base - &here);
	if (depth > max_depth)
		max_depth = depth;
	if (last_depth >= 0 && depth > last_depth && depth - last_depth < MAX_FRAME)
		frame_steps[depth - last_depth]++;
	last_depth = depth;
	char line[80];
	size_t k = 0;
	line[k++] = 'P';
	line[k++] = ' ';
	k += put_long(line + k, x);
	line[k++] = ' ';
	k += put_long(line + k, y);
	line[k++] = ' ';
	k += put_long(line + k, color);
	line[k++] = '\n';
	append(line, k);
}

/* The commonest step down (0: none seen), for the end record; safe in a signal handler. */
static long frame_size(void)
{
	long best = 0;
	for (long i = 1; i < MAX_FRAME; i++)
		if (frame_steps[i] > frame_steps[best])
			best = i;
	return best;
}

static void end_record(char tag)
{
	char line[64];
	size_t k = 0;
	line[k++] = tag;
	line[k++] = ' ';
	k += put_long(line + k, max_depth);
	line[k++] = ' ';
	k += put_long(line + k, frame_size());
	line[k++] = '\n';
	append(line, k);
	flush_block();
}

/* The numbers a computing kind returns, at full precision. */
static void values(int n, const double *v)
{
	char line[512];
	size_t k = 0;
	line[k++] = 'R';
	for (int i = 0; i < n && k + 32 < sizeof line; i++)
		k += (size_t)snprintf(line + k, sizeof line - k, " %.17g", v[i]);
	line[k++] = '\n';
	append(line, k);
}

static void on_crash(int sig)
{
	end_record('X');
	signal(sig, SIG_DFL);
	raise(sig);
}

static void catch_crashes(void)
{
	static char alt[1 << 16];
	stack_t ss;
	ss.ss_sp = alt;
	ss.ss_size = sizeof alt;
	ss.ss_flags = 0;
	sigaltstack(&ss, NULL);
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_crash;
	sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
	sigemptyset(&sa.sa_mask);
	int sigs[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
	for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		sigaction(sigs[i], &sa, NULL);
}

/* Loads a prepared canvas (before the hook is set: these pixels are not the student's). */
static int load_canvas(const char *path)
{
	FILE *f = fopen(path, "rb");
	int w, h;
	if (!f || fscanf(f, "%d %d", &w, &h) != 2 || fgetc(f) != '\n' || w < 1 || h < 1)
		return 0;
	initwindow(w, h, "check", 0, 0);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			int c = fgetc(f);
			if (c < 0)
				return 0;
			if (c)
				putpixel(x, y, c);
		}
	fclose(f);
	return 1;
}

int main(int argc, char **argv)
{
	char base;
	stack_base = &base;
	if (argc < 2)
		return 64;
	const char *kind = argv[1];
	int a[64] = {0};
	double d[64] = {0};
	for (int i = 2; i < argc && i - 2 < 64; i++) {
		a[i - 2] = atoi(argv[i]);
		d[i - 2] = strtod(argv[i], NULL);
	}
	(void)d;
	catch_crashes();
	if (!strcmp(kind, "flood-fill") || !strcmp(kind, "boundary-fill")) {
		if (argc != 7 || !load_canvas(argv[2]))
			return 64;
		for (int i = 3; i < 7; i++)
			a[i - 3] = atoi(argv[i]);
	} else {
		initwindow(640, 480, "check", 0, 0);
	}
	cglab_putpixel_hook(record, NULL);
#if defined(CHECK_LINE)
	if (strcmp(kind, "line") || argc != 6)
		return 64;
	draw_line(a[0], a[1], a[2], a[3]);
#elif defined(CHECK_CIRCLE)
	if (strcmp(kind, "circle") || argc != 5)
		return 64;
	draw_circle(a[0], a[1], a[2]);
#elif defined(CHECK_ELLIPSE)
	if (strcmp(kind, "ellipse") || argc != 6)
		return 64;
	draw_ellipse(a[0], a[1], a[2], a[3]);
#elif defined(CHECK_FLOOD)
	if (strcmp(kind, "flood-fill"))
		return 64;
	flood_fill(a[0], a[1], a[2], a[3]);
#elif defined(CHECK_BOUNDARY)
	if (strcmp(kind, "boundary-fill"))
		return 64;
	boundary_fill(a[0], a[1], a[2], a[3]);
#elif defined(CHECK_SCANLINE)
	if (strcmp(kind, "scanline-fill") || argc < 3 || argc != 3 + 2 * a[0] || a[0] > 31)
		return 64;
	fill_polygon(a[0], a + 1);
#elif defined(CHECK_CLIP)
	if (strcmp(kind, "cohen-sutherland") || argc != 10)
		return 64;
	double r[5] = {0, d[4], d[5], d[6], d[7]};
	r[0] = clip_line(d[0], d[1], d[2], d[3], &r[1], &r[2], &r[3], &r[4]) ? 1 : 0;
	values(5, r);
#elif defined(CHECK_TRANSFORM)
	if (strcmp(kind, "transform") || argc != 13)
		return 64;
	double m[3][3] = {{d[0], d[1], d[2]}, {d[3], d[4], d[5]}, {d[6], d[7], d[8]}};
	double r[2] = {0, 0};
	transform_point(m, d[9], d[10], &r[0], &r[1]);
	values(2, r);
#elif defined(CHECK_BEZIER)
	if (strcmp(kind, "bezier") || argc < 4 || a[1] < 1 || a[1] > 30 || argc != 4 + 2 * a[1])
		return 64;
	double r[2] = {0, 0};
	bezier_point(d[0], a[1], d + 2, &r[0], &r[1]);
	values(2, r);
#endif
	cglab_putpixel_hook(NULL, NULL);
	end_record('E');
	return 0;
}
