#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

typedef struct {
	Canvas *c;
	uint32_t bits, color;
	int64_t phase;
	bool x_major;
} ThickWalk;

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
