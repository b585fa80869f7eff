/* The corpus's runner (bgirun.h). */

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cglab/ppm.h"
#include "bgirun.h"
#include "testutil.h"

/* The EGA/VGA default palette, BGI colour numbers 0..15 (the IBM EGA's 64-colour rule). */
const uint32_t ega[16] = {
	0x000000, 0x0000aa, 0x00aa00, 0x00aaaa, 0xaa0000, 0xaa00aa, 0xaa5500, 0xaaaaaa,
	0x555555, 0x5555ff, 0x55ff55, 0x55ffff, 0xff5555, 0xff55ff, 0xffff55, 0xffffff,
};

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	ck_assert_ptr_nonnull(f);
	fputs(text ? text : "", f);
	ck_assert_int_eq(fclose(f), 0);
}

bool frame_written(const char *dir, int n)
{
	char path[512];
	snprintf(path, sizeof path, "%s/frames/frame-%06d.png", dir, n);
	return access(path, F_OK) == 0;
}

/* What a pseudo-terminal's master holds once its slave is closed, up to cap bytes. */
static size_t read_terminal(int master, char *buf, size_t cap)
{
	ck_assert_int_eq(fcntl(master, F_SETFL, O_NONBLOCK), 0);
	size_t n = 0;
	while (n < cap) {
		ssize_t k = read(master, buf + n, cap - n);
		if (k > 0)
			n += (size_t)k;
		else if (k < 0 && errno == EINTR)
			continue;
		else
			break; /* EOF, EIO (the slave closed) or EAGAIN (nothing more) */
	}
	return n;
}

void run(const char *name, const RunOpts *opts, Run *r)
{
	memset(r, 0, sizeof *r);
	const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
	snprintf(r->dir, sizeof r->dir, "%s/bgi-XXXXXX", tmp);
	ck_assert_ptr_nonnull(mkdtemp(r->dir));
	char in[300], out[300], err[300], pic[300], frames[300], prog[1024];
	snprintf(in, sizeof in, "%s/in", r->dir);
	snprintf(out, sizeof out, "%s/out", r->dir);
	snprintf(err, sizeof err, "%s/err", r->dir);
	snprintf(pic, sizeof pic, "%s/pic.%s", r->dir, opts->png ? "png" : "ppm");
	snprintf(frames, sizeof frames, "%s/frames", r->dir);
	snprintf(prog, sizeof prog, "%s/%s", BGI_CORPUS_DIR, name);
	write_file(in, opts->input);
	if (opts->frames || opts->kill_after)
		ck_assert_int_eq(mkdir(frames, 0700), 0);
	int tty = -1;
	if (opts->tty_stderr) {
		tty = posix_openpt(O_RDWR | O_NOCTTY);
		ck_assert_int_ge(tty, 0);
		ck_assert_int_eq(grantpt(tty), 0);
		ck_assert_int_eq(unlockpt(tty), 0);
		snprintf(err, sizeof err, "%s", ptsname(tty));
	}
	pid_t pid = fork();
	ck_assert_int_ge(pid, 0);
	if (pid == 0) {
		if (!freopen(in, "r", stdin) || !freopen(out, "w", stdout) || !freopen(err, "w", stderr))
			_exit(126);
		if (tty >= 0)
			close(tty);
		setenv("CGLAB_GRAPHICS_OUTPUT", pic, 1);
		unsetenv("DISPLAY");
		unsetenv("CGLAB_GRAPHICS_KEYS");
		unsetenv("CGLAB_GRAPHICS_SECONDS");
		unsetenv("CGLAB_GRAPHICS_FRAMES");
		unsetenv("CGLAB_GRAPHICS_FONTS");
		if (opts->fonts)
			setenv("CGLAB_GRAPHICS_FONTS", opts->fonts, 1);
		if (opts->seconds)
			setenv("CGLAB_GRAPHICS_SECONDS", opts->seconds, 1);
		if (opts->keys)
			setenv("CGLAB_GRAPHICS_KEYS", opts->keys, 1);
		if (opts->frames || opts->kill_after)
			setenv("CGLAB_GRAPHICS_FRAMES", frames, 1);
		execl(prog, prog, (char *)NULL);
		_exit(127);
	}
	if (opts->kill_after > 0) {
		/* Waits for the frames, not for a time: the test never depends on speed. */
		while (!frame_written(r->dir, opts->kill_after))
			nanosleep(&(struct timespec){0, 10 * 1000 * 1000}, NULL);
		ck_assert_int_eq(kill(pid, SIGTERM), 0);
	}
	int status;
	ck_assert_int_eq(waitpid(pid, &status, 0), pid);
	r->status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
	FILE *f = fopen(out, "r");
	ck_assert_ptr_nonnull(f);
	size_t n = fread(r->out, 1, sizeof r->out - 1, f);
	r->out[n] = '\0';
	fclose(f);
	if (tty >= 0) {
		n = read_terminal(tty, r->err, sizeof r->err - 1);
		close(tty);
	} else {
		f = fopen(err, "r");
		ck_assert_ptr_nonnull(f);
		n = fread(r->err, 1, sizeof r->err - 1, f);
		fclose(f);
	}
	r->err[n] = '\0';
	r->have_pic = !opts->png && ppm_load(pic, &r->pic) == PPM_OK;
}

void run_done(Run *r)
{
	char cmd[600];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", r->dir);
	ck_assert_int_eq(system(cmd), 0);
	if (r->have_pic)
		canvas_free(&r->pic);
}

bool same(const Canvas *got, const Canvas *want, bool report)
{
	ck_assert_int_eq(got->width, want->width);
	ck_assert_int_eq(got->height, want->height);
	for (int y = 0; y < want->height; y++)
		for (int x = 0; x < want->width; x++) {
			uint32_t g = got->pixels[(size_t)y * (size_t)got->stride + (size_t)x];
			uint32_t w = want->pixels[(size_t)y * (size_t)want->stride + (size_t)x];
			if (g != w) {
				if (report)
					fprintf(stderr, "pixel (%d,%d) is %06x, expected %06x\n", x, y, g, w);
				return false;
			}
		}
	return true;
}


bool direction_on_arc(int dx, int dy, int st, int end)
{
	double a = atan2(-(double)dy, (double)dx) * 180.0 / M_PI;
	if (a < 0)
		a += 360.0;
	double d = a - st;
	if (d < 0)
		d += 360.0;
	return d <= end - st + 1e-9;
}
