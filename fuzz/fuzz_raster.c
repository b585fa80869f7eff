/*
 * libFuzzer target: every core algorithm given arbitrary coordinates (up to
 * INT_MIN/INT_MAX) and arbitrary parameters: lines of every style, circles,
 * polygon and seed fills, clipping, transforms and curves, on a small canvas
 * with a random clip rectangle.  ASan and UBSan report any fault or overflow.
 */

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "cglab/circle.h"
#include "cglab/clip.h"
#include "cglab/curve.h"
#include "cglab/fill.h"
#include "cglab/imm.h"
#include "cglab/line.h"
#include "cglab/polyfill.h"
#include "cglab/xform.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

typedef struct {
	const unsigned char *p;
	size_t n;
} In;

static uint32_t u32(In *in)
{
	uint32_t v = 0;
	for (int i = 0; i < 4; i++) {
		v = (v << 8) | (in->n ? *in->p : 0);
		if (in->n) {
			in->p++;
			in->n--;
		}
	}
	return v;
}

/* Coordinates: mostly near the canvas, sometimes anywhere in int. */
static int coord(In *in)
{
	uint32_t v = u32(in);
	switch (v & 3) {
	case 0: return (int)(v >> 2) % 100 - 20;
	case 1: return (int)(int32_t)v;
	case 2: return (v & 4) ? INT_MAX - (int)((v >> 3) & 7) : INT_MIN + (int)((v >> 3) & 7);
	default: return (int)((int32_t)v >> 12);
	}
}

static double real(In *in)
{
	int32_t v = (int32_t)u32(in);
	return v / 1024.0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	In in = {data, size};
	Canvas c;
	if (!canvas_new(&c, 48, 40))
		return 0;
	canvas_set_clip(&c, (Rect){coord(&in) % 60, coord(&in) % 60, coord(&in), coord(&in)});
	while (in.n > 0) {
		unsigned op = (unsigned)u32(&in) % 12;
		switch (op) {
		case 0:
			line_draw(&c, coord(&in), coord(&in), coord(&in), coord(&in), 1);
			line_draw4(&c, coord(&in), coord(&in), coord(&in), coord(&in), 3);
			break;
		case 1:
			line_dda_draw(&c, coord(&in), coord(&in), coord(&in), coord(&in), 2);
			break;
		case 2: {
			LinePen pen = {{(LineAlgo)(u32(&in) & 1), u32(&in), 1 + (int)(u32(&in) % 32),
			                1 + (int)(u32(&in) % LINE_MAX_WIDTH)}, (int64_t)(int32_t)u32(&in)};
			line_styled(&c, &pen, coord(&in), coord(&in), coord(&in), coord(&in), 3);
			break;
		}
		case 3:
			circle_draw(&c, coord(&in), coord(&in), coord(&in), 4);
			break;
		case 4:
			circle_fill(&c, coord(&in), coord(&in), coord(&in), 5);
			break;
		case 5: {
			Point p[12];
			size_t n = u32(&in) % 12;
			for (size_t i = 0; i < n; i++)
				p[i] = (Point){coord(&in), coord(&in)};
			poly_fill(&c, p, n, (FillRule)(u32(&in) & 1), 6);
			break;
		}
		case 6: {
			PointF p[8];
			size_t n = u32(&in) % 8;
			for (size_t i = 0; i < n; i++)
				p[i] = (PointF){real(&in), real(&in)};
			poly_fill_f(&c, p, n, POLY_NONZERO, 7);
			ClipShResult r;
			ClipRect w = {real(&in), real(&in), real(&in), real(&in)};
			if (clip_sh_rect(p, n, w, &r))
				clip_sh_free(&r);
			break;
		}
		case 7: {
			int x = coord(&in), y = coord(&in);
			Connectivity k = u32(&in) & 1 ? FILL_8 : FILL_4;
			if (u32(&in) & 1)
				fill_flood(&c, x, y, u32(&in) & 7, k, NULL);
			else {
				uint32_t colour = u32(&in) & 7;
				FillOrder o = (FillOrder)(u32(&in) % FILL_ORDERS);
				fill_boundary_teaching(&c, x, y, colour, 1, k, o, NULL, NULL, NULL);
			}
			break;
		}
		case 8: {
			ClipRect w = {real(&in), real(&in), real(&in), real(&in)};
			PointF a = {real(&in), real(&in)}, b = {real(&in), real(&in)};
			double t0, t1;
			clip_cs(w, &a, &b, NULL);
			clip_lb(w, a, b, &t0, &t1);
			break;
		}
		case 9: {
			Mat3 m = xf_mul(xf_rotate_about(real(&in), real(&in), real(&in)),
			                xf_shear_x(real(&in), real(&in)));
			Mat3 inv;
			if (xf_inverse(m, &inv))
				xf_apply(xf_mul(m, inv), (PointF){real(&in), real(&in)});
			xf_reflect_line(real(&in), real(&in), real(&in), &m);
			break;
		}
		case 10: {
			PointF ctrl[6], out[300], scratch[6];
			size_t n = 1 + u32(&in) % 6;
			for (size_t i = 0; i < n; i++)
				ctrl[i] = (PointF){real(&in), real(&in)};
			bezier_flatten_tol(ctrl, n, fabs(real(&in)), out, 300);
			bezier_bernstein(ctrl, n, (u32(&in) % 1001) / 1000.0);
			bezier_casteljau(ctrl, n, (u32(&in) % 1001) / 1000.0, scratch);
			int d = (int)(u32(&in) % 12) - 2;
			static PointF k[3 * 1024];
			koch_snowflake((PointF){real(&in), real(&in)}, real(&in), d, (int)(u32(&in) & 1), k,
			               3 * 1024);
			break;
		}
		default: {
			Imm g;
			imm_init(&g, &c);
			imm_ortho(&g, real(&in), real(&in), real(&in), real(&in));
			imm_rotate(&g, real(&in));
			imm_begin(&g, (ImmPrim)(u32(&in) % (IMM_PRIM_COUNT + 1)));
			for (int i = 0, n = (int)(u32(&in) % 9); i < n; i++)
				imm_vertex(&g, real(&in), real(&in));
			imm_end(&g);
			imm_free(&g);
			break;
		}
		}
	}
	canvas_free(&c);
	return 0;
}
