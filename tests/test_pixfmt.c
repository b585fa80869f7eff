#include <string.h>

#include "cglab/pixfmt.h"
#include "testutil.h"

static const PixelFormat RGB565_LSB = {16, 0xf800, 0x07e0, 0x001f, false};
static const PixelFormat RGB565_MSB = {16, 0xf800, 0x07e0, 0x001f, true};
static const PixelFormat XRGB_MSB = {32, 0xff0000, 0xff00, 0xff, true};
static const PixelFormat BGR24_LSB = {24, 0xff, 0xff00, 0xff0000, false};

/* 5-6-5 packing keeps the high bits of each channel. */
START_TEST(pack_565)
{
	ck_assert_uint_eq(pixfmt_pack(&RGB565_LSB, 0xffffff), 0xffff);
	ck_assert_uint_eq(pixfmt_pack(&RGB565_LSB, 0xff0000), 0xf800);
	ck_assert_uint_eq(pixfmt_pack(&RGB565_LSB, 0x00ff00), 0x07e0);
	ck_assert_uint_eq(pixfmt_pack(&RGB565_LSB, 0x0000ff), 0x001f);
	ck_assert_uint_eq(pixfmt_pack(&RGB565_LSB, 0x080400), (1u << 11) | (1u << 5));
}
END_TEST

/* Unpacking widens by bit replication: full scale stays full scale. */
START_TEST(unpack_widens)
{
	ck_assert_uint_eq(pixfmt_unpack(&RGB565_LSB, 0xffff), 0xffffff);
	ck_assert_uint_eq(pixfmt_unpack(&RGB565_LSB, 0), 0);
	ck_assert_uint_eq(pixfmt_unpack(&RGB565_LSB, 0x0010), 0x000084);
}
END_TEST

/* The same picture in both byte orders: bytes reversed, values equal. */
START_TEST(byte_orders)
{
	Canvas c;
	canvas_new(&c, 3, 2);
	uint32_t px[] = {0x123456, 0xabcdef, 0x000000, 0xffffff, 0x808080, 0x0f1e2d};
	memcpy(c.pixels, px, sizeof px);
	unsigned char lsb[3 * 2 * 2], msb[3 * 2 * 2];
	pixfmt_convert(&RGB565_LSB, &c, 0, 2, lsb, 6);
	pixfmt_convert(&RGB565_MSB, &c, 0, 2, msb, 6);
	for (int i = 0; i < 6; i++) {
		ck_assert_uint_eq(lsb[2 * i], msb[2 * i + 1]);
		ck_assert_uint_eq(lsb[2 * i + 1], msb[2 * i]);
		uint32_t a = pixfmt_read(&RGB565_LSB, lsb, 6, i % 3, i / 3);
		uint32_t b = pixfmt_read(&RGB565_MSB, msb, 6, i % 3, i / 3);
		ck_assert_uint_eq(a, b);
		ck_assert_uint_eq(a, pixfmt_unpack(&RGB565_LSB, pixfmt_pack(&RGB565_LSB, px[i])));
	}
	unsigned char big[3 * 2 * 4];
	pixfmt_convert(&XRGB_MSB, &c, 0, 2, big, 12);
	ck_assert(big[0] == 0 && big[1] == 0x12 && big[2] == 0x34 && big[3] == 0x56);
	for (int i = 0; i < 6; i++)
		ck_assert_uint_eq(pixfmt_read(&XRGB_MSB, big, 12, i % 3, i / 3), px[i]);
	unsigned char bgr[3 * 2 * 3];
	pixfmt_convert(&BGR24_LSB, &c, 0, 2, bgr, 9);
	ck_assert(bgr[0] == 0x12 && bgr[1] == 0x34 && bgr[2] == 0x56); /* value 0x563412, LSB first */
	for (int i = 0; i < 6; i++)
		ck_assert_uint_eq(pixfmt_read(&BGR24_LSB, bgr, 9, i % 3, i / 3), px[i]);
	canvas_free(&c);
}
END_TEST

/* Only TrueColor layouts with contiguous masks and 16/24/32 bpp are valid. */
START_TEST(validity)
{
	ck_assert(pixfmt_valid(&RGB565_LSB));
	ck_assert(pixfmt_valid(&BGR24_LSB));
	PixelFormat bad = {8, 0xe0, 0x1c, 0x03, false};
	ck_assert(!pixfmt_valid(&bad));
	PixelFormat holes = {32, 0xf0f000, 0xff00, 0xff, false};
	ck_assert(!pixfmt_valid(&holes));
	PixelFormat wide = {32, 0x3ff00000, 0xffc00, 0x3ff, false};
	ck_assert(!pixfmt_valid(&wide));
}
END_TEST

/* The host's own xRGB layout needs no conversion; the other order does. */
START_TEST(canvas_layout)
{
	const uint16_t probe = 1;
	bool little = *(const unsigned char *)&probe == 1;
	PixelFormat host = {32, 0xff0000, 0xff00, 0xff, !little};
	PixelFormat other = {32, 0xff0000, 0xff00, 0xff, little};
	ck_assert(pixfmt_is_canvas(&host));
	ck_assert(!pixfmt_is_canvas(&other));
	ck_assert(!pixfmt_is_canvas(&RGB565_LSB));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("pixfmt");
	TCase *t = tcase_create("convert");
	tcase_add_test(t, pack_565);
	tcase_add_test(t, unpack_widens);
	tcase_add_test(t, byte_orders);
	tcase_add_test(t, validity);
	tcase_add_test(t, canvas_layout);
	suite_add_tcase(s, t);
	return s;
}
