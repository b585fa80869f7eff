#ifndef CGLAB_UTF8_H
#define CGLAB_UTF8_H

/*
 * UTF-8 text, and Latin-1 text taken for it: a string that is not valid
 * UTF-8 (a title typed in an ISO 8859-1 terminal, a file name from an old
 * lab disk) is read as Latin-1, whose 256 code points are Unicode's first.
 */

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/*
 * utf8_valid tells whether s is well-formed UTF-8: shortest forms only, no
 * surrogates, nothing past U+10FFFF.
 */
bool utf8_valid(const char *s);

/*
 * utf8_next decodes the code point at *s and advances *s past it; an
 * ill-formed byte decodes as itself (Latin-1) and advances one byte.
 * At the terminating NUL it returns 0 without advancing.
 */
uint32_t utf8_next(const char **s);

/*
 * utf8_count is the number of code points utf8_next reads in the first n
 * bytes of s (a sequence cut at n counts its bytes one each, as Latin-1).
 */
size_t utf8_count(const char *s, size_t n);

/*
 * utf8_prefix is the length in bytes of the first k code points of s's
 * first n bytes (n when they hold fewer): where text k glyphs wide may be
 * cut without splitting a sequence.
 */
size_t utf8_prefix(const char *s, size_t n, size_t k);

/*
 * utf8_or_latin1 returns a malloc'd UTF-8 copy of s: s itself when it is
 * valid UTF-8, else s read as Latin-1.  NULL when out of memory.
 */
char *utf8_or_latin1(const char *s);

#endif
