#ifndef CGLAB_RENDER_H
#define CGLAB_RENDER_H

/* The headless frontend: cglab --render LAB [--size WxH] [--script FILE] -o OUT. */

#include "../app/options.h"

/* render_run returns the process exit status; it reports errors on stderr. */
int render_run(const Options *o);

/* read_text_file reads a whole file into a NUL-terminated buffer (free it). */
char *read_text_file(const char *path, size_t max_bytes);

#endif
