#ifndef CGLAB_CHECK_ESCAPE_H
#define CGLAB_CHECK_ESCAPE_H

/*
 * Text from a submission (its file name, the compiler's messages quoting
 * its lines) written into --check's report, so that no byte of it acts on
 * the teacher's terminal or breaks the format.  Printable UTF-8 passes
 * unchanged; every other byte sequence is written visibly instead:
 *   ESCAPE_LINE   one line: a control character (C0, DEL, C1 such as
 *                 U+009B, a CSI to many terminals), a direction override
 *                 (U+202A-U+202E, U+2066-U+2069) and a byte that is not
 *                 valid UTF-8 as \xHH (the bytes of its UTF-8 form); tab
 *                 passes;
 *   ESCAPE_LINES  the same, but newlines pass (the compiler's messages);
 *   ESCAPE_CSV    a CSV field's inside, without its quotes: as
 *                 ESCAPE_LINE, with '"' doubled and CR and LF as spaces;
 *   ESCAPE_JSON   a JSON string's inside: '"' and '\' escaped, controls
 *                 and direction overrides as \u00HH or \u20HH, a byte
 *                 that is not valid UTF-8 as \ufffd, so the output is
 *                 always valid UTF-8.
 */

#include <stddef.h>
#include <stdio.h>

typedef enum { ESCAPE_LINE, ESCAPE_LINES, ESCAPE_CSV, ESCAPE_JSON } EscapeMode;

/* escape_put writes s (NULL: nothing) to out as mode says. */
void escape_put(FILE *out, const char *s, EscapeMode mode);

/* escape_str writes the same into buf, cut to len - 1 bytes and terminated. */
void escape_str(const char *s, EscapeMode mode, char *buf, size_t len);

#endif
