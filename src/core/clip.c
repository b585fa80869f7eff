#include <stdlib.h>
#include <string.h>

#include "cglab/clip.h"

unsigned clip_outcode(ClipRect w, PointF p)
{
	unsigned c = 0;
	if (p.y > w.ymax)
		c |= OUT_TOP;
	else if (p.y < w.ymin)
		c |= OUT_BOTTOM;
	if (p.x > w.xmax)
		c |= OUT_RIGHT;
	else if (p.x < w.xmin)
		c |= OUT_LEFT;
	return c;
}

void clip_outcode_string(unsigned code, char out[5])
{
	for (int i = 0; i < 4; i++)
		out[i] = (code >> (3 - i)) & 1 ? '1' : '0';
	out[4] = 0;
}

/* Where segment a-b meets the edge of bit `edge` (the segment crosses it). */
static PointF edge_point(ClipRect w, PointF a, PointF b, unsigned edge)
{
	double dx = b.x - a.x, dy = b.y - a.y;
	switch (edge) {
	case OUT_TOP: return (PointF){a.x + dx * (w.ymax - a.y) / dy, w.ymax};
	case OUT_BOTTOM: return (PointF){a.x + dx * (w.ymin - a.y) / dy, w.ymin};
	case OUT_RIGHT: return (PointF){w.xmax, a.y + dy * (w.xmax - a.x) / dx};
	default: return (PointF){w.xmin, a.y + dy * (w.xmin - a.x) / dx};
	}
}

bool clip_cs(ClipRect w, PointF *a, PointF *b, ClipCsTrace *trace)
{
	ClipCsTrace local;
	if (!trace)
		trace = &local;
	memset(trace, 0, sizeof *trace);
	unsigned c0 = clip_outcode(w, *a), c1 = clip_outcode(w, *b);
	trace->code0 = c0;
	trace->code1 = c1;
	trace->trivial_accept = !(c0 | c1);
	trace->trivial_reject = (c0 & c1) != 0;
	while (trace->steps < CLIP_CS_MAX_STEPS) {
		if (!(c0 | c1))
			return true;
		if (c0 & c1)
			return false;
		/* Move the endpoint that is outside, across its highest set bit. */
		bool first = c0 != 0;
		unsigned code = first ? c0 : c1;
		unsigned edge = code & OUT_TOP ? OUT_TOP : code & OUT_BOTTOM ? OUT_BOTTOM
		              : code & OUT_RIGHT ? OUT_RIGHT : OUT_LEFT;
		PointF p = edge_point(w, *a, *b, edge);
		/* The intersection lies on the edge exactly; keep it there despite rounding. */
		if (edge & (OUT_TOP | OUT_BOTTOM))
			p.y = edge == OUT_TOP ? w.ymax : w.ymin;
		else
			p.x = edge == OUT_RIGHT ? w.xmax : w.xmin;
		trace->point[trace->steps] = p;
		trace->edge[trace->steps] = edge;
		trace->steps++;
		if (first) {
			*a = p;
			c0 = clip_outcode(w, p);
		} else {
			*b = p;
			c1 = clip_outcode(w, p);
		}
	}
	return !(c0 | c1);
}

bool clip_lb(ClipRect w, PointF a, PointF b, double *t0, double *t1)
{
	double dx = b.x - a.x, dy = b.y - a.y;
	double p[4] = {-dx, dx, -dy, dy};
	double q[4] = {a.x - w.xmin, w.xmax - a.x, a.y - w.ymin, w.ymax - a.y};
	double lo = 0, hi = 1;
	for (int k = 0; k < 4; k++) {
		if (p[k] == 0) {
			if (q[k] < 0)
				return false; /* parallel to this edge and outside it */
			continue;
		}
		double r = q[k] / p[k];
		if (p[k] < 0) {
			if (r > hi)
				return false;
			if (r > lo)
				lo = r;
		} else {
			if (r < lo)
				return false;
			if (r < hi)
				hi = r;
		}
	}
	*t0 = lo;
	*t1 = hi;
	return true;
}

/* Which side of a->b point p is on: positive to the left. */
static double side(PointF a, PointF b, PointF p)
{
	return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

static PointF cross_point(PointF p, PointF q, PointF a, PointF b)
{
	double sp = side(a, b, p), sq = side(a, b, q);
	double t = sp / (sp - sq);
	return (PointF){p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
}

size_t clip_sh_edge(const PointF *in, size_t n, PointF a, PointF b, bool inside_left, PointF *out)
{
	size_t k = 0;
	double sign = inside_left ? 1 : -1;
	for (size_t i = 0; i < n; i++) {
		PointF s = in[(i + n - 1) % n], p = in[i];
		bool s_in = sign * side(a, b, s) >= 0, p_in = sign * side(a, b, p) >= 0;
		/* The four cases of Sutherland and Hodgman for the edge s -> p. */
		if (p_in) {
			if (!s_in)
				out[k++] = cross_point(s, p, a, b);
			out[k++] = p;
		} else if (s_in) {
			out[k++] = cross_point(s, p, a, b);
		}
	}
	return k;
}

double clip_signed_area(const PointF *p, size_t n)
{
	double a = 0;
	for (size_t i = 0; i < n; i++) {
		PointF u = p[i], v = p[(i + 1) % n];
		a += u.x * v.y - v.x * u.y;
	}
	return a / 2;
}

void clip_sh_free(ClipShResult *r)
{
	for (size_t i = 0; i <= CLIP_SH_MAX_STAGES; i++)
		free(r->stage[i]);
	memset(r, 0, sizeof *r);
}

bool clip_sh_order(const PointF *poly, size_t n, const PointF *clipper, size_t m,
                   const size_t *order, ClipShResult *r)
{
	memset(r, 0, sizeof *r);
	double area = clip_signed_area(clipper, m);
	if (m < 3 || m > CLIP_SH_MAX_STAGES || area == 0)
		return false;
	bool seen[CLIP_SH_MAX_STAGES] = {false};
	for (size_t k = 0; k < m; k++) {
		size_t e = order ? order[k] : k;
		if (e >= m || seen[e])
			return false;
		seen[e] = true;
		r->edge[k] = e;
	}
	bool left = area > 0; /* anticlockwise: the inside is to the left of each edge */
	r->nstages = m;
	r->stage[0] = malloc((n + 1) * sizeof(PointF));
	if (!r->stage[0])
		return false;
	if (n)
		memcpy(r->stage[0], poly, n * sizeof *poly);
	r->count[0] = n;
	for (size_t k = 0; k < m; k++) {
		/* One clip edge can at most double the vertex count (2n bounds its output). */
		size_t in = r->count[k], e = r->edge[k];
		r->stage[k + 1] = malloc((2 * in + 1) * sizeof(PointF));
		if (!r->stage[k + 1]) {
			clip_sh_free(r);
			return false;
		}
		r->count[k + 1] = clip_sh_edge(r->stage[k], in, clipper[e], clipper[(e + 1) % m], left,
		                               r->stage[k + 1]);
	}
	return true;
}

bool clip_sh(const PointF *poly, size_t n, const PointF *clipper, size_t m, ClipShResult *r)
{
	return clip_sh_order(poly, n, clipper, m, NULL, r);
}

const ClipShOrderInfo clip_sh_orders[CLIP_SH_ORDERS] = {
	[CLIP_SH_BRTL] = {"brtl", "bottom, right, top, left", {0, 1, 2, 3}},
	[CLIP_SH_LRBT] = {"lrbt", "left, right, bottom, top", {3, 1, 0, 2}},
	[CLIP_SH_LTRB] = {"ltrb", "left, top, right, bottom", {3, 2, 1, 0}},
};

bool clip_sh_rect_order(const PointF *poly, size_t n, ClipRect w, ClipShOrder o, ClipShResult *r)
{
	/* Anticlockwise from the bottom-left: bottom, right, top, left edges. */
	PointF c[4] = {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
	return clip_sh_order(poly, n, c, 4, clip_sh_orders[o].edge, r);
}

bool clip_sh_rect(const PointF *poly, size_t n, ClipRect w, ClipShResult *r)
{
	return clip_sh_rect_order(poly, n, w, CLIP_SH_BRTL, r);
}

Mat3 clip_window_to_viewport(ClipRect w, ClipRect v)
{
	double ww = w.xmax - w.xmin, wh = w.ymax - w.ymin;
	if (ww == 0 || wh == 0)
		return xf_identity();
	double sx = (v.xmax - v.xmin) / ww, sy = (v.ymax - v.ymin) / wh;
	/* v = T(v.min) S(sx, sy) T(-w.min) */
	return xf_mul(xf_translate(v.xmin, v.ymin), xf_mul(xf_scale(sx, sy), xf_translate(-w.xmin, -w.ymin)));
}
