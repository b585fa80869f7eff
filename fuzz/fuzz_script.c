/* libFuzzer target: the event script parser, and the replay of what it accepts. */

#include <stdlib.h>
#include <string.h>

#include "app/replay.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = 0;
	Script s;
	char err[256];
	if (script_parse(text, &s, err, sizeof err)) {
		/* Replay into a small window of the lab chosen by the first byte. */
		App *a = app_new(64, 48);
		if (a && size > 0)
			app_open(a, lab_at(data[0] % lab_count()));
		if (a && s.n < 200) {
			replay_script(a, &s, err, sizeof err);
			Canvas c;
			int w, h;
			app_size(a, &w, &h);
			if (w * (long)h <= 1 << 20 && canvas_new(&c, w, h)) {
				app_draw(a, &c);
				canvas_free(&c);
			}
		}
		app_free(a);
		script_free(&s);
	}
	free(text);
	return 0;
}
