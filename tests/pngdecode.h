#ifndef CGLAB_TEST_PNGDECODE_H
#define CGLAB_TEST_PNGDECODE_H

/*
 * libpng's own reader, the oracle for the PNG files cglab writes (test_png,
 * test_xrecord's Ctrl+S, test_bgi_anim's APNG and frames).  png_decode
 * reads f, an 8-bit RGB PNG, into a new canvas and closes f, asserting
 * (check) that it is one and that it has no tIME chunk (a picture's bytes
 * depend on its pixels and texts alone); crc says which chunks' CRCs must
 * be right; name is what the messages call it.  texts, when not NULL, gets
 * the text chunks (each uncompressed) as key=value lines, up to textlen
 * bytes.
 */

#include <stdio.h>

#include "cglab/canvas.h"

typedef enum {
	DECODE_CRC_DEFAULT, /* libpng's: a critical chunk's; one of an ancillary chunk drops it */
	DECODE_CRC_ALL,     /* every chunk's, ancillary ones too (acTL, fcTL, fdAT) */
	DECODE_CRC_NONE,    /* none (a file the test put together carries none) */
} DecodeCrc;

void png_decode(FILE *f, const char *name, DecodeCrc crc, Canvas *out, char *texts,
                size_t textlen);

#endif
