/*
 * man-labs: writes the labs' key lists of the man page's LABS section from
 * the labs' choice tables (app/labkeys_doc.h) into the page given, in
 * place.  Run by `make update-man` on the source tree's cglab.1.in after a
 * choice table changed; test_fittings fails until it has been.  It links
 * the labs, so it is built for the host and never run during the build.
 *
 * Usage: man-labs PAGE.  Exits 1, the page unchanged, on an error.
 */

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/labkeys_doc.h"

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0;
	char *buf = malloc(cap);
	for (size_t got; buf && (got = fread(buf + n, 1, cap - 1 - n, f)) > 0;) {
		n += got;
		if (n + 1 == cap) {
			char *more = realloc(buf, cap *= 2);
			if (!more)
				free(buf);
			buf = more;
		}
	}
	bool ok = buf && !ferror(f);
	fclose(f);
	if (!ok) {
		free(buf);
		return NULL;
	}
	buf[n] = '\0';
	return buf;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fputs("usage: man-labs PAGE\n", stderr);
		return 1;
	}
	char *page = slurp(argv[1]);
	if (!page) {
		perror(argv[1]);
		return 1;
	}
	char err[256];
	char *out = man_lab_keys(page, err, sizeof err);
	if (!out) {
		fprintf(stderr, "man-labs: %s: %s\n", argv[1], err);
		free(page);
		return 1;
	}
	int status = 0;
	if (strcmp(out, page) == 0) {
		printf("%s: the labs' key lists are the choice tables already\n", argv[1]);
	} else {
		char tmp[4096];
		snprintf(tmp, sizeof tmp, "%s.tmp", argv[1]);
		FILE *f = fopen(tmp, "wb");
		bool written = f && fputs(out, f) != EOF;
		if (f && fclose(f) != 0)
			written = false;
		if (!written || rename(tmp, argv[1]) != 0) {
			perror(tmp);
			remove(tmp);
			status = 1;
		} else {
			printf("%s: the labs' key lists written from the choice tables\n", argv[1]);
		}
	}
	free(out);
	free(page);
	return status;
}
