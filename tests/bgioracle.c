/* What Borland's shapes must draw (bgioracle.h). */

#include <math.h>

#include "cglab/circle.h"
#include "cglab/line.h"
#include "bgioracle.h"
#include "bgirun.h"
#include "testutil.h"

/*
 * The first quadrant, each step decided by the curve's function at the
 * midpoint, evaluated whole (not by increments), times 4: in region 1
 * (while b^2 x < a^2 y) x steps and y drops when
 * 4 f(x + 1, y - 1/2) = 4b^2 (x + 1)^2 + a^2 (2y - 1)^2 - 4a^2 b^2 >= 0; in
 * region 2 y steps and x grows when 4 f(x + 1/2, y - 1) <= 0.  Each point
 * is put with its three mirror images.
 */
void oracle_ellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t colour)
{
	int64_t a2 = (int64_t)a * a, b2 = (int64_t)b * b, x = 0, y = b;
	for (;;) {
		canvas_put(c, cx + (int)x, cy + (int)y, colour);
		canvas_put(c, cx - (int)x, cy + (int)y, colour);
		canvas_put(c, cx + (int)x, cy - (int)y, colour);
		canvas_put(c, cx - (int)x, cy - (int)y, colour);
		if (b2 * x < a2 * y) {
			int64_t f = 4 * b2 * (x + 1) * (x + 1) + a2 * (2 * y - 1) * (2 * y - 1) - 4 * a2 * b2;
			x++;
			if (f >= 0)
				y--;
		} else {
			if (y == 0)
				break;
			int64_t f = b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
			y--;
			if (f <= 0)
				x++;
		}
	}
}

void oracle_fillellipse(Canvas *c, int cx, int cy, int a, int b, uint32_t fill, uint32_t line)
{
	for (int dy = -b; dy <= b; dy++)
		for (int dx = -a; dx <= a; dx++)
			if ((int64_t)dx * dx * b * b + (int64_t)dy * dy * a * a <= (int64_t)a * a * b * b)
				canvas_put(c, cx + dx, cy + dy, fill);
	oracle_ellipse(c, cx, cy, a, b, line);
}

void oracle_arc(Canvas *c, int cx, int cy, int st, int end, int r, uint32_t colour)
{
	Canvas ring;
	ck_assert(canvas_new(&ring, c->width, c->height));
	circle_draw(&ring, cx, cy, r, 1);
	for (int y = 0; y < c->height; y++)
		for (int x = 0; x < c->width; x++)
			if (canvas_get(&ring, x, y, 0) && direction_on_arc(x - cx, y - cy, st, end))
				canvas_put(c, x, y, colour);
	canvas_free(&ring);
}

void oracle_rectangle(Canvas *c, int left, int top, int right, int bottom, uint32_t colour)
{
	line_draw(c, left, top, right, top, colour);
	line_draw(c, right, top, right, bottom, colour);
	line_draw(c, right, bottom, left, bottom, colour);
	line_draw(c, left, bottom, left, top, colour);
}

/* Turbo C's BGI masks (Free Pascal's Graph has the same table). */
const unsigned char bgi_masks[12][8] = {
	{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff},
	{0xff, 0xff, 0x00, 0x00, 0xff, 0xff, 0x00, 0x00}, {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80},
	{0x07, 0x0e, 0x1c, 0x38, 0x70, 0xe0, 0xc1, 0x83}, {0x07, 0x83, 0xc1, 0xe0, 0x70, 0x38, 0x1c, 0x0e},
	{0x5a, 0x2d, 0x96, 0x4b, 0xa5, 0xd2, 0x69, 0xb4}, {0xff, 0x88, 0x88, 0x88, 0xff, 0x88, 0x88, 0x88},
	{0x18, 0x24, 0x42, 0x81, 0x81, 0x42, 0x24, 0x18}, {0xcc, 0x33, 0xcc, 0x33, 0xcc, 0x33, 0xcc, 0x33},
	{0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00}, {0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00},
};

void oracle_pieslice(Canvas *c, int cx, int cy, int st, int end, int r, const unsigned char mask[8],
                     uint32_t fill, uint32_t line)
{
	for (int dy = -r; dy <= r; dy++)
		for (int dx = -r; dx <= r; dx++) {
			bool inside = (int64_t)dx * dx + (int64_t)dy * dy <= (int64_t)r * r;
			if (!inside || !((dx == 0 && dy == 0) || direction_on_arc(dx, dy, st, end)))
				continue;
			int x = cx + dx, y = cy + dy;
			canvas_put(c, x, y, (mask[y & 7] >> (7 - (x & 7))) & 1 ? fill : ega[0]);
		}
	oracle_arc(c, cx, cy, st, end, r, line);
	for (int i = 0; i < 2; i++) {
		double t = (i ? end : st) * M_PI / 180.0;
		line_draw(c, cx, cy, cx + (int)lround(r * cos(t)), cy - (int)lround(r * sin(t)), line);
	}
}
