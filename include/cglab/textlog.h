#ifndef CGLAB_TEXTLOG_H
#define CGLAB_TEXTLOG_H

/*
 * A record of where text went on a canvas, so that a picture's layout can be
 * checked: no text over other text, none hidden by a panel drawn later, none
 * cut off by the canvas edge, every glyph still readable in the final frame.
 *
 * What is read from the log to check a picture (ink drawn over, contrast)
 * is in textcheck.h.  Recording is off unless a TextLog is attached to a
 * canvas's pixels (textlog_start): the log belongs to whoever checks the
 * picture, not to the canvas, which stays plain pixels.  Then font_draw
 * appends a box for every line of text it draws on those pixels, and code
 * that draws an opaque backdrop for text of its own (a status line, a panel,
 * a prompt) declares it with textlog_panel.  Every view of the attached
 * canvas (canvas_sub, or canvas_wrap of the same memory) records in the
 * attached canvas's coordinates.  With no log attached each hook is one test
 * of a NULL pointer.  The same string (or panel) drawn again at the same
 * place is recorded once.  Attaching is not thread-safe: it is for tests
 * and tools that draw on one thread.
 */

#include <stddef.h>

#include "cglab/canvas.h"

typedef enum {
	TEXT_INK,   /* a line of a string drawn by font_draw (each line is a box) */
	TEXT_PANEL, /* an opaque backdrop for the text drawn inside it after it */
	TEXT_COVER, /* a modal overlay: what was drawn before beneath it is out of play */
} TextKind;

typedef struct {
	TextKind kind;
	Rect box;      /* the line's glyphs (its cells less the spacing after them), or
	                * the panel, in the log's coordinates */
	bool clipped;  /* part of box lies outside the clip rectangle it was drawn in */
	int x, y;      /* TEXT_INK: the first cell's top-left corner */
	int scale;     /* TEXT_INK: the font scale */
	uint32_t color;
	bool scenery;  /* TEXT_INK: part of the backdrop, which the picture may draw over */
	char *text;    /* TEXT_INK: a copy of the line; NULL for the others */
} TextBox;

typedef struct TextLog {
	TextBox *boxes;
	size_t n, cap;
	const uint32_t *base; /* the attached canvas's pixels: the origin of every box */
	int stride, rows;     /* the attached memory is rows rows of stride pixels */
	struct TextLog *next; /* the next attached log (textlog.c's list) */
	bool scenery;    /* the strings recorded now are scenery (textlog_scenery) */
	bool incomplete; /* a box could not be recorded for lack of memory */
} TextLog;

/*
 * textlog_start empties log (zeroed or freed before) and attaches it to c's pixels (and so to every
 * view of them); a log attached before to the same pixels is detached.
 */
void textlog_start(TextLog *log, const Canvas *c);
/* textlog_free detaches log, releases its boxes and leaves it empty. */
void textlog_free(TextLog *log);

/* textlog_recording tells whether a log is attached to c's pixels. */
bool textlog_recording(const Canvas *c);

/*
 * textlog_line records the n characters at s, one line of text drawn with
 * its first cell's top-left corner at (x, y) in color at scale on c, whose
 * glyphs cover box (font_draw calls it for each line it draws), if c has a log.
 */
void textlog_line(const Canvas *c, Rect box, int x, int y, const char *s, size_t n,
                  uint32_t color, int scale);
/* textlog_panel records r on c as an opaque backdrop for the text drawn in it next. */
void textlog_panel(const Canvas *c, Rect r);
/* textlog_cover records r on c as a modal overlay over everything drawn before. */
void textlog_cover(const Canvas *c, Rect r);

/*
 * textlog_scenery marks the strings drawn on c from now on (on) as scenery or
 * not (off): labels of the backdrop itself, such as a plane's scale numbers,
 * that the picture drawn on top may cross.  Scenery still must not overlap
 * other text or be cut off.
 */
void textlog_scenery(const Canvas *c, bool on);

/*
 * textlog_live tells whether box i is still in play: no cover recorded after
 * it meets it.
 */
bool textlog_live(const TextLog *log, size_t i);

/*
 * textlog_overlap finds the first pair i < j of live boxes that overlap and
 * stores them; false when there is none.  A string (or a panel) inside a
 * panel recorded before it is that panel's own and does not overlap it; every other
 * meeting does: text over text, a panel over earlier text, text spilling
 * out of a panel, two panels.
 */
bool textlog_overlap(const TextLog *log, size_t *i, size_t *j);

#endif
