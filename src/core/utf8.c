#include <stdlib.h>
#include <string.h>

#include "cglab/utf8.h"

/*
 * The sequence at s: its length (1..4) and code point when well-formed,
 * else 0.  The limits are RFC 3629's: a lead byte C2..F4, each
 * continuation 80..BF, and the code point at least the smallest needing
 * that many bytes, not D800..DFFF and at most 10FFFF.
 */
static int decode(const unsigned char *s, uint32_t *cp)
{
	static const uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
	int n = s[0] < 0x80 ? 1 : s[0] >= 0xc2 && s[0] <= 0xdf ? 2 : s[0] >= 0xe0 && s[0] <= 0xef ? 3
	        : s[0] >= 0xf0 && s[0] <= 0xf4 ? 4 : 0;
	if (n == 0)
		return 0;
	uint32_t v = n == 1 ? s[0] : s[0] & (0x7f >> n);
	for (int i = 1; i < n; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return 0; /* a NUL ends here too */
		v = v << 6 | (s[i] & 0x3f);
	}
	if (v < least[n] || (v >= 0xd800 && v <= 0xdfff) || v > 0x10ffff)
		return 0;
	*cp = v;
	return n;
}

bool utf8_valid(const char *s)
{
	const unsigned char *u = (const unsigned char *)s;
	uint32_t cp;
	for (int n; *u; u += n)
		if ((n = decode(u, &cp)) == 0)
			return false;
	return true;
}

uint32_t utf8_next(const char **s)
{
	const unsigned char *u = (const unsigned char *)*s;
	if (!*u)
		return 0;
	uint32_t cp;
	int n = decode(u, &cp);
	if (n == 0) {
		cp = *u;
		n = 1;
	}
	*s += n;
	return cp;
}

/* The bytes of the code point at s, of n > 0 left, as utf8_next reads it. */
static size_t step(const char *s, size_t n)
{
	uint32_t cp;
	const unsigned char *u = (const unsigned char *)s;
	/* decode reads at most up to a NUL or a byte that is not a continuation. */
	int len = *u ? decode(u, &cp) : 1;
	return len == 0 || (size_t)len > n ? 1 : (size_t)len;
}

size_t utf8_count(const char *s, size_t n)
{
	size_t count = 0;
	for (size_t i = 0; i < n; i += step(s + i, n - i))
		count++;
	return count;
}

size_t utf8_prefix(const char *s, size_t n, size_t k)
{
	size_t i = 0;
	for (; i < n && k > 0; k--)
		i += step(s + i, n - i);
	return i;
}

char *utf8_or_latin1(const char *s)
{
	if (utf8_valid(s))
		return strdup(s);
	size_t n = strlen(s);
	char *out = malloc(2 * n + 1), *o = out;
	if (!out)
		return NULL;
	for (const unsigned char *u = (const unsigned char *)s; *u; u++) {
		if (*u < 0x80) {
			*o++ = (char)*u;
		} else {
			*o++ = (char)(0xc0 | *u >> 6);
			*o++ = (char)(0x80 | (*u & 0x3f));
		}
	}
	*o = '\0';
	return out;
}
