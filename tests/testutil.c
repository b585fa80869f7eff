#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cglab/line.h"
#include "testutil.h"

char *test_read_stream(FILE *f, size_t *len)
{
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0;
	char *buf = malloc(cap);
	rewind(f);
	while (buf) {
		n += fread(buf + n, 1, cap - 1 - n, f);
		if (n < cap - 1)
			break;
		char *grown = realloc(buf, 2 * cap);
		if (!grown)
			free(buf);
		buf = grown;
		cap *= 2;
	}
	bool failed = ferror(f);
	fclose(f);
	if (!buf || failed) {
		free(buf);
		return NULL;
	}
	buf[n] = 0;
	if (len)
		*len = n;
	return buf;
}

char *test_read_file(const char *path, size_t *len)
{
	return test_read_stream(fopen(path, "rb"), len);
}

char *test_read_source(const char *name)
{
	const char *dir = getenv("top_srcdir");
	char path[1024];
	snprintf(path, sizeof path, "%s/%s", dir ? dir : ".", name);
	return test_read_file(path, NULL);
}

char *test_read_built(const char *name)
{
	const char *dir = getenv("top_builddir");
	char path[1024];
	snprintf(path, sizeof path, "%s/%s", dir ? dir : ".", name);
	char *text = test_read_file(path, NULL);
	return text ? text : test_read_source(name);
}

typedef struct {
	Canvas *c;
	uint32_t bits, color;
	int64_t phase;
	bool x_major;
} ThickWalk;

void test_make_tmpdir(char *dir, size_t n, const char *prefix)
{
	const char *tmp = getenv("TMPDIR");
	snprintf(dir, n, "%s/%s-XXXXXX", tmp && *tmp ? tmp : "/tmp", prefix);
	ck_assert_ptr_nonnull(mkdtemp(dir));
}

void test_enter_workdir(char *dir, size_t n, const char *prefix)
{
	test_make_tmpdir(dir, n, prefix);
	ck_assert_int_eq(chdir(dir), 0);
	unsetenv("XDG_PICTURES_DIR");
	setenv("XDG_CONFIG_HOME", dir, 1);
}

void test_remove_tree(const char *dir)
{
	chmod(dir, 0755);
	DIR *d = opendir(dir);
	if (!d)
		return;
	struct dirent *e;
	char path[4096];
	while ((e = readdir(d)) != NULL) {
		if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
			continue;
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		if (unlink(path) != 0)
			test_remove_tree(path);
	}
	closedir(d);
	rmdir(dir);
}

bool test_fixed_now(void *ctx, struct tm *now)
{
	(void)ctx;
	*now = (struct tm){.tm_year = 126, .tm_mon = 11, .tm_mday = 13, .tm_hour = 9, .tm_min = 45,
	                   .tm_sec = 1};
	return true;
}

long test_cpu_ticks(pid_t pid, char *state)
{
	char path[64], buf[1024];
	snprintf(path, sizeof path, "/proc/%d/stat", (int)pid);
	FILE *f = fopen(path, "r");
	if (!f)
		return -1;
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	fclose(f);
	buf[n] = 0;
	char *p = strrchr(buf, ')');
	long ut = 0, st = 0;
	/* Fields after the name: state ppid pgrp session tty tpgid flags minflt cminflt
	 * majflt cmajflt utime stime. */
	if (!p || sscanf(p + 2, "%c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %ld %ld", state, &ut,
	                 &st) != 3)
		return -1;
	return ut + st;
}

static void thick_step(void *ctx, int x, int y, int64_t i)
{
	ThickWalk *t = ctx;
	if (!((t->bits >> ((t->phase + i) % 16)) & 1u))
		return;
	for (int d = -1; d <= 1; d++)
		canvas_put(t->c, t->x_major ? x : x + d, t->x_major ? y + d : y, t->color);
}

void test_thick_line(Canvas *c, int x0, int y0, int x1, int y1, uint32_t bits, int64_t phase,
                     uint32_t color)
{
	ThickWalk t = {c, bits, color, phase, abs(x1 - x0) >= abs(y1 - y0)};
	line_walk((Rect){-(1 << 20), -(1 << 20), 1 << 20, 1 << 20}, x0, y0, x1, y1, thick_step, &t);
}
