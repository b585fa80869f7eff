#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check/escape.h"

/*
 * The length of the well-formed UTF-8 sequence at s (1 to 4) and its code
 * point in *cp, or 0 when the bytes there are not one (a stray
 * continuation byte, an overlong form, a surrogate, past U+10FFFF, cut).
 */
static int utf8_decode(const unsigned char *s, uint32_t *cp)
{
	unsigned char b = s[0];
	int n = b < 0x80 ? 1 : b >= 0xc2 && b < 0xe0 ? 2 : b >= 0xe0 && b < 0xf0 ? 3
	        : b >= 0xf0 && b < 0xf5 ? 4 : 0;
	if (n == 0)
		return 0;
	uint32_t c = n == 1 ? b : b & (0x7f >> n);
	for (int i = 1; i < n; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return 0;
		c = c << 6 | (s[i] & 0x3f);
	}
	static const uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
	if (c < least[n] || c > 0x10ffff || (c >= 0xd800 && c < 0xe000))
		return 0;
	*cp = c;
	return n;
}

/* Characters that act on a terminal or reorder the text around them. */
static bool unsafe_char(uint32_t c)
{
	return c < 0x20 || (c >= 0x7f && c < 0xa0) || (c >= 0x202a && c <= 0x202e) ||
	       (c >= 0x2066 && c <= 0x2069);
}

static void hex_bytes(FILE *out, const unsigned char *s, int n)
{
	for (int i = 0; i < n; i++)
		fprintf(out, "\\x%02x", s[i]);
}

void escape_put(FILE *out, const char *str, EscapeMode mode)
{
	const unsigned char *s = (const unsigned char *)str;
	while (s && *s) {
		uint32_t c = 0;
		int n = utf8_decode(s, &c);
		if (mode == ESCAPE_JSON) {
			if (n == 0)
				fputs("\\ufffd", out);
			else if (c == '"' || c == '\\')
				fprintf(out, "\\%c", (int)c);
			else if (unsafe_char(c))
				fprintf(out, "\\u%04x", (unsigned)c);
			else
				fwrite(s, 1, (size_t)n, out);
		} else if (n == 1 && c == '\t') {
			fputc('\t', out);
		} else if (n == 1 && c == '\n' && mode == ESCAPE_LINES) {
			fputc('\n', out);
		} else if (n == 1 && (c == '\n' || c == '\r') && mode == ESCAPE_CSV) {
			fputc(' ', out);
		} else if (n == 1 && c == '"' && mode == ESCAPE_CSV) {
			fputs("\"\"", out);
		} else if (n == 0 || unsafe_char(c)) {
			hex_bytes(out, s, n ? n : 1);
		} else {
			fwrite(s, 1, (size_t)n, out);
		}
		s += n ? n : 1;
	}
}

void escape_str(const char *s, EscapeMode mode, char *buf, size_t len)
{
	char *all = NULL;
	size_t n = 0;
	FILE *f = len > 0 ? open_memstream(&all, &n) : NULL;
	if (len > 0)
		buf[0] = 0;
	if (!f)
		return;
	escape_put(f, s, mode);
	fclose(f);
	/* Cut before a character that does not fit whole, never inside it. */
	if (n >= len) {
		n = len - 1;
		while (n > 0 && ((unsigned char)all[n] & 0xc0) == 0x80)
			n--;
	}
	memcpy(buf, all, n);
	buf[n] = 0;
	free(all);
}
