#include "cglab/pixfmt.h"

/* The lowest set bit and the width of a contiguous mask. */
static int mask_shift(uint32_t m)
{
	int s = 0;
	while (m && !(m & 1)) {
		m >>= 1;
		s++;
	}
	return s;
}

static int mask_bits(uint32_t m)
{
	m >>= mask_shift(m);
	int n = 0;
	while (m & 1) {
		m >>= 1;
		n++;
	}
	return n;
}

static bool contiguous(uint32_t m)
{
	if (!m)
		return false;
	uint32_t v = m >> mask_shift(m);
	return (v & (v + 1)) == 0;
}

static bool host_msb_first(void)
{
	const uint16_t probe = 0x0102;
	return *(const unsigned char *)&probe == 0x01;
}

bool pixfmt_valid(const PixelFormat *f)
{
	return (f->bits_per_pixel == 16 || f->bits_per_pixel == 24 || f->bits_per_pixel == 32) &&
	       contiguous(f->red_mask) && contiguous(f->green_mask) && contiguous(f->blue_mask) &&
	       mask_bits(f->red_mask) <= 8 && mask_bits(f->green_mask) <= 8 &&
	       mask_bits(f->blue_mask) <= 8;
}

bool pixfmt_is_canvas(const PixelFormat *f)
{
	return f->bits_per_pixel == 32 && f->red_mask == 0xff0000 && f->green_mask == 0xff00 &&
	       f->blue_mask == 0xff && f->msb_first == host_msb_first();
}

static uint32_t pack_channel(uint32_t v8, uint32_t mask)
{
	int bits = mask_bits(mask);
	return ((v8 >> (8 - bits)) << mask_shift(mask)) & mask;
}

static uint32_t unpack_channel(uint32_t px, uint32_t mask)
{
	int bits = mask_bits(mask);
	uint32_t v = (px & mask) >> mask_shift(mask);
	/* Widen by repeating the high bits: 5-bit 31 becomes 255. */
	uint32_t out = 0;
	for (int have = 0; have < 8; have += bits)
		out = (out << bits) | v;
	int total = ((8 + bits - 1) / bits) * bits;
	return out >> (total - 8);
}

uint32_t pixfmt_pack(const PixelFormat *f, uint32_t c)
{
	return pack_channel((c >> 16) & 0xff, f->red_mask) | pack_channel((c >> 8) & 0xff, f->green_mask) |
	       pack_channel(c & 0xff, f->blue_mask);
}

uint32_t pixfmt_unpack(const PixelFormat *f, uint32_t px)
{
	return rgb(unpack_channel(px, f->red_mask), unpack_channel(px, f->green_mask),
	           unpack_channel(px, f->blue_mask));
}

static void store(unsigned char *p, uint32_t v, int bytes, bool msb)
{
	for (int i = 0; i < bytes; i++)
		p[msb ? bytes - 1 - i : i] = (unsigned char)(v >> (8 * i));
}

/* A channel's placement, computed once per conversion. */
typedef struct {
	int drop;  /* low bits of the 8-bit value dropped */
	int shift; /* where the kept bits go */
} Channel;

static Channel channel(uint32_t mask)
{
	return (Channel){8 - mask_bits(mask), mask_shift(mask)};
}

void pixfmt_convert(const PixelFormat *f, const Canvas *c, int y0, int y1,
                    unsigned char *dst, int bytes_per_line)
{
	int bytes = f->bits_per_pixel / 8;
	Channel r = channel(f->red_mask), g = channel(f->green_mask), b = channel(f->blue_mask);
	for (int y = y0; y < y1; y++) {
		const uint32_t *src = c->pixels + (size_t)y * (size_t)c->stride;
		unsigned char *d = dst + (size_t)y * (size_t)bytes_per_line;
		for (int x = 0; x < c->width; x++, d += bytes) {
			uint32_t p = src[x];
			uint32_t v = ((((p >> 16) & 0xff) >> r.drop) << r.shift) |
			             ((((p >> 8) & 0xff) >> g.drop) << g.shift) |
			             (((p & 0xff) >> b.drop) << b.shift);
			store(d, v, bytes, f->msb_first);
		}
	}
}

uint32_t pixfmt_read(const PixelFormat *f, const unsigned char *img, int bytes_per_line,
                     int x, int y)
{
	int bytes = f->bits_per_pixel / 8;
	const unsigned char *p = img + (size_t)y * (size_t)bytes_per_line + (size_t)x * (size_t)bytes;
	uint32_t v = 0;
	for (int i = 0; i < bytes; i++)
		v |= (uint32_t)p[f->msb_first ? bytes - 1 - i : i] << (8 * i);
	return pixfmt_unpack(f, v);
}
