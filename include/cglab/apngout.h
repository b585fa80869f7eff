#ifndef CGLAB_APNGOUT_H
#define CGLAB_APNGOUT_H

/*
 * Animated PNG (APNG 1.0) writing: the frames of an animation, each
 * compressed by libpng (pngout.h) as it is added, written at the end as one
 * PNG file whose still image -- what a viewer without APNG shows, and what
 * libpng reads -- is a picture of the caller's, not one of the frames.
 *
 * The file: the still image's PNG with an acTL chunk after its IHDR (the
 * frame count, played once), then for each frame an fcTL (the whole image,
 * at offset 0, disposed of by nothing and drawn over everything) and an
 * fdAT holding the frame's own compressed rows, sequence numbers counting
 * from 0 across both, then IEND.  A frame lasts until the next one was
 * added, the last until the end time given to apngout_write.  Delays are
 * in milliseconds (delay_den 1000) up to 65.535 s, in whole seconds above
 * that (at most 65535 s).
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "cglab/canvas.h"

typedef struct {
	unsigned char *data; /* the frame's IDAT contents, joined: its zlib stream */
	size_t len;
	uint64_t at_ms;      /* when it began */
} ApngFrame;

typedef struct {
	int width, height;   /* every frame's, from the first */
	ApngFrame *frames;
	size_t count, cap;
	size_t bytes;        /* compressed bytes held, the frames' data together */
} Apng;

/* apngout_init makes an empty animation (a zeroed Apng is one too). */
void apngout_init(Apng *a);

/*
 * apngout_add compresses c (its whole width x height) as the next frame,
 * shown from at_ms on (not before the frame before).  False with a message
 * in err on a size other than the first frame's, a time going back, or out
 * of memory; the animation is then as it was.
 */
bool apngout_add(Apng *a, const Canvas *c, uint64_t at_ms, char *err, size_t errlen);

/*
 * apngout_write writes the animation to an open stream, with still (the
 * frames' size) as its still image, the last frame lasting until end_ms.
 * At least one frame.  False with a message in err, the stream then holding
 * a partial file for the caller to discard.
 */
bool apngout_write(FILE *f, const Apng *a, const Canvas *still, uint64_t end_ms, char *err,
                   size_t errlen);

/* apngout_free releases the frames and leaves an empty animation. */
void apngout_free(Apng *a);

#endif
