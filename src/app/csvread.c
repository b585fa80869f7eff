#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "app/csvread.h"

char *csv_trim(char *cell)
{
	while (isspace((unsigned char)*cell))
		cell++;
	size_t len = strlen(cell);
	while (len && isspace((unsigned char)cell[len - 1]))
		cell[--len] = 0;
	return cell;
}

bool csv_split(char *line, char **cells, size_t max, size_t *n, char *why, size_t len)
{
	size_t end = strlen(line);
	if (end && line[end - 1] == '\r')
		line[--end] = 0;
	*n = 0;
	char *p = line;
	for (;;) {
		char *cell = p, *out = p;
		const char *q = p;
		while (*q == ' ' || *q == '\t')
			q++;
		if (*q == '"') {
			/* A quoted cell: copied down in place, "" read as ". */
			for (q++;; q++) {
				if (!*q) {
					snprintf(why, len, "cell %zu: a quote is not closed", *n + 1);
					return false;
				}
				if (*q == '"' && q[1] != '"')
					break;
				if (*q == '"')
					q++;
				*out++ = *q;
			}
			q++;
			while (*q == ' ' || *q == '\t')
				q++;
			if (*q && *q != ',') {
				snprintf(why, len, "cell %zu: '%c' after its closing quote", *n + 1, *q);
				return false;
			}
		} else {
			while (*q && *q != ',')
				*out++ = *q++;
		}
		bool more = *q == ',';
		*out = 0;
		if (*n < max)
			cells[*n] = cell;
		++*n;
		if (!more)
			return true;
		p = (char *)q + 1;
	}
}
