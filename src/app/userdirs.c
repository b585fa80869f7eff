#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/userdirs.h"

/* The value of one line "KEY=\"...\"" into out; false if the line is not that. */
static bool parse_line(const char *line, const char *end, const char *key, const char *home,
                       char *out, size_t len)
{
	while (line < end && (*line == ' ' || *line == '\t'))
		line++;
	size_t k = strlen(key);
	if ((size_t)(end - line) < k + 2 || strncmp(line, key, k) || line[k] != '=' ||
	    line[k + 1] != '"')
		return false;
	const char *p = line + k + 2;
	size_t n = 0;
	static const char dollar_home[] = "$HOME";
	if (!strncmp(p, dollar_home, strlen(dollar_home))) {
		p += strlen(dollar_home);
		if (*p != '/' && *p != '"')
			return false; /* $HOMEWORK is no path under $HOME */
		n = (size_t)snprintf(out, len, "%s", home);
		if (n >= len)
			return false;
	} else if (*p != '/') {
		return false;
	}
	for (; p < end && *p != '"'; p++) {
		if (*p == '\\' && p + 1 < end)
			p++;
		if (n + 1 >= len)
			return false;
		out[n++] = *p;
	}
	if (p == end)
		return false; /* no closing quote */
	while (n > 1 && out[n - 1] == '/')
		n--; /* "$HOME/" is home itself */
	out[n] = '\0';
	return true;
}

bool userdirs_parse(const char *text, const char *key, const char *home, char *out, size_t len)
{
	bool found = false;
	char value[4096];
	while (*text) {
		const char *end = strchr(text, '\n');
		if (!end)
			end = text + strlen(text);
		if (parse_line(text, end, key, home, value, sizeof value) && strlen(value) < len) {
			strcpy(out, value);
			found = true;
		}
		text = *end ? end + 1 : end;
	}
	return found;
}

bool userdirs_lookup(const char *key, char *out, size_t len)
{
	const char *home = getenv("HOME"), *config = getenv("XDG_CONFIG_HOME");
	if (!home || home[0] != '/')
		return false;
	char path[4096];
	int n = config && config[0] == '/'
	            ? snprintf(path, sizeof path, "%s/user-dirs.dirs", config)
	            : snprintf(path, sizeof path, "%s/.config/user-dirs.dirs", home);
	if (n < 0 || (size_t)n >= sizeof path)
		return false;
	FILE *f = fopen(path, "r");
	if (!f)
		return false;
	char text[16384];
	size_t got = fread(text, 1, sizeof text - 1, f);
	fclose(f);
	text[got] = '\0';
	return userdirs_parse(text, key, home, out, len);
}
