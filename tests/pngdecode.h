#ifndef CGLAB_TEST_PNGDECODE_H
#define CGLAB_TEST_PNGDECODE_H

/*
 * libpng's own reader, the oracle for the PNG files cglab writes (test_png,
 * test_xrecord's Ctrl+S).  png_decode reads f, an 8-bit RGB PNG, into a
 * new canvas and closes f, asserting (check) that it is one and that it
 * has no tIME chunk (a picture's bytes depend on its pixels and texts
 * alone); name is what the messages call it.  texts, when not NULL, gets
 * the text chunks (each uncompressed) as key=value lines, up to textlen
 * bytes.
 */

#include <stdio.h>

#include "cglab/canvas.h"

void png_decode(FILE *f, const char *name, Canvas *out, char *texts, size_t textlen);

#endif
