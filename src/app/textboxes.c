#include <stdio.h>
#include <string.h>

#include "cglab/font.h"
#include "cglab/utf8.h"
#include "app/textboxes.h"

void textboxes_clear(TextBoxes *t)
{
	t->n = 0;
}

void textboxes_draw(TextBoxes *t, Canvas *c, int x, int y, const char *text, uint32_t colour,
                    int scale)
{
	font_draw(c, x, y, text, colour, scale);
	if (!t)
		return;
	if (t->n < TEXTBOXES_MAX && *text)
		t->box[t->n] = (Rect){x, y, x + font_text_width(text, scale),
		                      y + font_text_height(text, scale)};
	t->n += *text != 0;
}

void textboxes_elide(const char *text, int max_w, char *buf, size_t len)
{
	size_t n = strcspn(text, "\n");
	int fit = max_w / FONT_CELL_W;
	if (fit < 0 || utf8_count(text, n) <= (size_t)fit) {
		snprintf(buf, len, "%.*s", (int)n, text);
		return;
	}
	size_t keep = utf8_prefix(text, n, fit > 3 ? (size_t)fit - 3 : 0); /* whole characters */
	snprintf(buf, len, "%.*s%s", (int)keep, text, fit >= 3 ? "..." : "");
}
