/*
 * Animated PNG writing (apngout.h).  Every image is compressed by
 * pngout_write into memory; this file only moves chunks: it takes a frame's
 * IDAT contents out of its PNG, and writes them back as fdAT chunks behind
 * the still image's own chunks (APNG 1.0, the Mozilla specification of
 * 2008, as the PNG 3rd edition took it over).
 */

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cglab/apngout.h"
#include "cglab/pngout.h"

enum { SIGNATURE_LEN = 8, FCTL_LEN = 26 };

static const unsigned char png_signature[SIGNATURE_LEN] = {137, 80, 78, 71, 13, 10, 26, 10};

/*
 * The PNG chunk CRC (ISO 3309 CRC-32, reflected polynomial 0xedb88320, over
 * the type and data), a bit at a time: the PNG specification's Annex D
 * without its table, which would be a global; the frames' data are small.
 */
static uint32_t crc_update(uint32_t crc, const unsigned char *p, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		crc ^= p[i];
		for (int k = 0; k < 8; k++)
			crc = crc & 1 ? 0xedb88320u ^ (crc >> 1) : crc >> 1;
	}
	return crc;
}

static void put32(unsigned char *p, uint32_t v)
{
	p[0] = (unsigned char)(v >> 24);
	p[1] = (unsigned char)(v >> 16);
	p[2] = (unsigned char)(v >> 8);
	p[3] = (unsigned char)v;
}

static uint32_t get32(const unsigned char *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Writes one chunk: its length, type, the head then the body as its data, and their CRC. */
static bool put_chunk(FILE *f, const char type[4], const unsigned char *head, size_t head_len,
                      const unsigned char *body, size_t body_len)
{
	unsigned char b[4];
	put32(b, (uint32_t)(head_len + body_len));
	uint32_t crc = crc_update(0xffffffffu, (const unsigned char *)type, 4);
	crc = crc_update(crc, head, head_len);
	crc = crc_update(crc, body, body_len);
	bool ok = fwrite(b, 1, 4, f) == 4 && fwrite(type, 1, 4, f) == 4 &&
	          (!head_len || fwrite(head, 1, head_len, f) == head_len) &&
	          (!body_len || fwrite(body, 1, body_len, f) == body_len);
	put32(b, crc ^ 0xffffffffu);
	return ok && fwrite(b, 1, 4, f) == 4;
}

/* c as a PNG in memory (*png, *len, for free), or false with a message. */
static bool encode(const Canvas *c, unsigned char **png, size_t *len, char *err, size_t errlen)
{
	char *buf = NULL;
	size_t n = 0;
	FILE *m = open_memstream(&buf, &n);
	if (!m) {
		snprintf(err, errlen, "%s", strerror(errno));
		return false;
	}
	bool ok = pngout_write(m, c, NULL, 0, err, errlen);
	if (fclose(m) != 0 && ok) {
		snprintf(err, errlen, "out of memory");
		ok = false;
	}
	if (!ok) {
		free(buf);
		return false;
	}
	*png = (unsigned char *)buf;
	*len = n;
	return true;
}

/*
 * The chunk of png at *at (past the signature): its type, data and data
 * length; *at moves past it.  False at the end (libpng's own output is
 * well formed, so a short chunk is the end too).
 */
static bool next_chunk(const unsigned char *png, size_t len, size_t *at, const unsigned char **type,
                       const unsigned char **data, size_t *data_len)
{
	if (len - *at < 12)
		return false;
	size_t n = get32(png + *at);
	if (n > len - *at - 12)
		return false;
	*type = png + *at + 4;
	*data = png + *at + 8;
	*data_len = n;
	*at += 12 + n;
	return true;
}

void apngout_init(Apng *a)
{
	memset(a, 0, sizeof *a);
}

bool apngout_add(Apng *a, const Canvas *c, uint64_t at_ms, char *err, size_t errlen)
{
	if (a->count && (c->width != a->width || c->height != a->height)) {
		snprintf(err, errlen, "a %dx%d frame in a %dx%d animation", c->width, c->height, a->width,
		         a->height);
		return false;
	}
	if (a->count && at_ms < a->frames[a->count - 1].at_ms) {
		snprintf(err, errlen, "a frame at %llu ms after one at %llu ms",
		         (unsigned long long)at_ms, (unsigned long long)a->frames[a->count - 1].at_ms);
		return false;
	}
	if (a->count == a->cap) {
		size_t cap = a->cap ? 2 * a->cap : 16;
		ApngFrame *frames = realloc(a->frames, cap * sizeof *frames);
		if (!frames) {
			snprintf(err, errlen, "out of memory");
			return false;
		}
		a->frames = frames;
		a->cap = cap;
	}
	unsigned char *png;
	size_t len;
	if (!encode(c, &png, &len, err, errlen))
		return false;
	/* The IDAT contents joined: the frame's data moves down over its own chunk headers. */
	size_t at = SIGNATURE_LEN, joined = 0;
	const unsigned char *type, *data;
	size_t n;
	while (next_chunk(png, len, &at, &type, &data, &n))
		if (memcmp(type, "IDAT", 4) == 0) {
			memmove(png + joined, data, n);
			joined += n;
		}
	a->frames[a->count++] = (ApngFrame){png, joined, at_ms};
	a->width = c->width;
	a->height = c->height;
	a->bytes += joined;
	return true;
}

/* A frame's delay as fcTL's numerator and denominator (apngout.h's rule). */
static void delay_fraction(uint64_t ms, unsigned char out[4])
{
	uint32_t num = (uint32_t)ms, den = 1000;
	if (ms > 65535) {
		uint64_t s = (ms + 500) / 1000;
		num = s > 65535 ? 65535 : (uint32_t)s;
		den = 1;
	}
	out[0] = (unsigned char)(num >> 8);
	out[1] = (unsigned char)num;
	out[2] = (unsigned char)(den >> 8);
	out[3] = (unsigned char)den;
}

/* The animation's own chunks: the frames' fcTL and fdAT pairs. */
static bool put_frames(FILE *f, const Apng *a, uint64_t end_ms)
{
	uint32_t seq = 0;
	for (size_t i = 0; i < a->count; i++) {
		const ApngFrame *fr = &a->frames[i];
		uint64_t until = i + 1 < a->count ? a->frames[i + 1].at_ms : end_ms;
		unsigned char fctl[FCTL_LEN] = {0};
		put32(fctl, seq++);
		put32(fctl + 4, (uint32_t)a->width);
		put32(fctl + 8, (uint32_t)a->height);
		/* Offsets 0 (bytes 12-19), then the delay; dispose_op and blend_op 0: none, source. */
		delay_fraction(until > fr->at_ms ? until - fr->at_ms : 0, fctl + 20);
		unsigned char head[4];
		put32(head, seq++);
		if (!put_chunk(f, "fcTL", fctl, sizeof fctl, NULL, 0) ||
		    !put_chunk(f, "fdAT", head, sizeof head, fr->data, fr->len))
			return false;
	}
	return true;
}

bool apngout_write(FILE *f, const Apng *a, const Canvas *still, uint64_t end_ms, char *err,
                   size_t errlen)
{
	if (!a->count || still->width != a->width || still->height != a->height) {
		snprintf(err, errlen, "an animation of %zu frames of %dx%d with a %dx%d still image",
		         a->count, a->width, a->height, still->width, still->height);
		return false;
	}
	unsigned char *png;
	size_t len;
	if (!encode(still, &png, &len, err, errlen))
		return false;
	/* The still image's chunks as libpng wrote them, acTL after IHDR, the frames before IEND. */
	bool ok = fwrite(png_signature, 1, SIGNATURE_LEN, f) == SIGNATURE_LEN;
	size_t at = SIGNATURE_LEN, start = at;
	const unsigned char *type, *data;
	size_t n;
	while (ok && next_chunk(png, len, &at, &type, &data, &n)) {
		if (memcmp(type, "IEND", 4) == 0) {
			ok = put_frames(f, a, end_ms) && put_chunk(f, "IEND", NULL, 0, NULL, 0);
			break;
		}
		ok = fwrite(png + start, 1, at - start, f) == at - start;
		start = at;
		if (ok && memcmp(type, "IHDR", 4) == 0) {
			unsigned char actl[8];
			put32(actl, (uint32_t)a->count);
			put32(actl + 4, 1); /* num_plays: once, ending on the last frame */
			ok = put_chunk(f, "acTL", actl, sizeof actl, NULL, 0);
		}
	}
	free(png);
	if (!ok || fflush(f) != 0 || ferror(f)) {
		snprintf(err, errlen, "%s", strerror(errno ? errno : EIO));
		return false;
	}
	return true;
}

void apngout_free(Apng *a)
{
	for (size_t i = 0; i < a->count; i++)
		free(a->frames[i].data);
	free(a->frames);
	apngout_init(a);
}
