#ifndef CGLAB_LABKEYS_DOC_H
#define CGLAB_LABKEYS_DOC_H

/*
 * The man page's key lists of the labs, written from the labs' choice
 * tables (choice.h).  In the page's LABS section each lab's section opens
 * with its heading, its summary and one ".TP 14" entry a menu item, the
 * key in bold and the item's label, as
 *
 *   .SS 2. Lines (\fBlines\fR)
 *   DDA and Bresenham lines: simple, dotted, dashed and solid, in every octant.
 *   .TP 14
 *   .B d
 *   DDA
 *
 * That text is kept in cglab.1.in itself: the tables live in the labs'
 * code, which runs on the host, not the build machine, so the build does
 * not write it.  `make update-man` (tools/man-labs.c) writes it into the
 * source tree's page, and test_fittings fails when the page differs from
 * what man_lab_keys makes of it.
 */

#include <stddef.h>

#include "labs/lab.h"

/*
 * lab_keys_roff writes lab's opening (heading, summary, one entry a menu
 * item) into buf as roff, and returns its length, as snprintf does (buf
 * holds it all when the result is less than len).
 */
size_t lab_keys_roff(const Lab *lab, char *buf, size_t len);

/*
 * man_lab_keys returns page (a man page's text) with the opening of each
 * lab's section in its LABS section, from the line ".SS N. " of the lab's
 * number through the summary's line and the ".TP 14" entries after it,
 * written by lab_keys_roff.  NULL, with a line saying why in err, when the
 * page has no LABS section, a lab has not exactly one section there, or
 * memory runs out.  The caller frees the result.
 */
char *man_lab_keys(const char *page, char *err, size_t errlen);

#endif
