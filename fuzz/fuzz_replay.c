/* The fuzz targets' replay of an event script (fuzz_replay.h). */

#include "fuzz_replay.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* Where the labs' saves go (XDG_PICTURES_DIR): emptied after each run. */
static char pictures[] = "/tmp/fuzz-replay-XXXXXX";

static void empty_pictures(void)
{
	DIR *d = opendir(pictures);
	struct dirent *e;
	char path[sizeof pictures + 300];
	while (d && (e = readdir(d)))
		if (e->d_name[0] != '.') {
			snprintf(path, sizeof path, "%s/%s", pictures, e->d_name);
			unlink(path);
		}
	if (d)
		closedir(d);
}

static void remove_pictures(void)
{
	empty_pictures();
	rmdir(pictures);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	if (!mkdtemp(pictures) || setenv("XDG_PICTURES_DIR", pictures, 1) != 0)
		abort();
	atexit(remove_pictures);
	return 0;
}

void fuzz_replay(const Lab *lab, int w, int h, const Script *s)
{
	App *a = app_new(w, h);
	if (a) {
		if (lab)
			app_open(a, lab);
		char err[256];
		replay_script(a, s, err, sizeof err);
		Canvas c;
		app_size(a, &w, &h);
		if (w * (long)h <= 1 << 20 && canvas_new(&c, w, h)) {
			app_draw(a, &c);
			canvas_free(&c);
		}
		app_free(a);
	}
	empty_pictures();
}
