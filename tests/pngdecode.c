#include <png.h>
#include <stdlib.h>

#include "pngdecode.h"
#include "testutil.h"

void png_decode(FILE *f, const char *name, DecodeCrc crc, Canvas *out, char *texts,
                size_t textlen)
{
	ck_assert_ptr_nonnull(f);
	png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	png_infop info = png_create_info_struct(png);
	ck_assert(png && info);
	ck_assert_msg(setjmp(png_jmpbuf(png)) == 0, "libpng could not read %s", name);
	if (crc == DECODE_CRC_ALL)
		png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
	else if (crc == DECODE_CRC_NONE)
		png_set_crc_action(png, PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
	png_init_io(png, f);
	png_read_info(png, info);
	ck_assert_int_eq(png_get_bit_depth(png, info), 8);
	ck_assert_int_eq(png_get_color_type(png, info), PNG_COLOR_TYPE_RGB);
	int w = (int)png_get_image_width(png, info), h = (int)png_get_image_height(png, info);
	ck_assert(canvas_new(out, w, h));
	unsigned char *row = malloc((size_t)w * 3);
	for (int y = 0; y < h; y++) {
		png_read_row(png, row, NULL);
		for (int x = 0; x < w; x++)
			out->pixels[y * w + x] = rgb(row[3 * x], row[3 * x + 1], row[3 * x + 2]);
	}
	png_read_end(png, info);
	png_timep when;
	ck_assert_msg(!png_get_tIME(png, info, &when), "%s has a tIME chunk", name);
	if (texts) {
		png_textp t;
		int n = 0;
		png_get_text(png, info, &t, &n);
		size_t len = 0;
		texts[0] = 0;
		for (int i = 0; i < n; i++) {
			ck_assert_int_eq(t[i].compression, PNG_TEXT_COMPRESSION_NONE);
			len += (size_t)snprintf(texts + len, textlen - len, "%s=%s\n", t[i].key, t[i].text);
		}
	}
	free(row);
	png_destroy_read_struct(&png, &info, NULL);
	fclose(f);
}
