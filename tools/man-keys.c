/*
 * man-keys: the man page with its KEYS IN EVERY LAB written from the shell's
 * key table.  It copies the page it is given (cglab.1.sub, config.status's
 * cglab.1.in) to standard output, writing at the marker line the entries
 * of shell_key_docs (shellkeys_doc.h) as roff .TP entries, each tagged
 * with its keys: the tag it spells, or the rows of shell_keys with its
 * action that the page names (in_man), joined by ", ".
 *
 * Usage: man-keys PAGE > cglab.1.  Exits 1 (its output not to be used) if
 * the page has not exactly one marker line, or an entry has no keys.
 */

#include <stdio.h>
#include <string.h>

#include "app/shellkeys_doc.h"
#include "ui/keys.h"

static const char marker[] =
	".\\\" KEYS IN EVERY LAB: written here from src/app/shellkeys_doc.c by tools/man-keys.c\n";

/* spell_key writes row's key as the page names it: "Ctrl+Shift+s", "BackSpace", "e". */
static bool spell_key(const ShellKey *row, char *buf, size_t len)
{
	char name[32];
	if (!key_name(row->key, name, sizeof name))
		return false;
	int n = snprintf(buf, len, "%s%s%s%s", (row->mods & MOD_CTRL) ? "Ctrl+" : "",
	                 (row->mods & MOD_ALT) ? "Alt+" : "", (row->mods & MOD_SHIFT) ? "Shift+" : "",
	                 name);
	return n > 0 && (size_t)n < len;
}

/* write_tag writes doc's tag line: one key bold, several alternating with ", ". */
static bool write_tag(const ShellKeyDoc *doc, FILE *out)
{
	if (doc->tag) {
		fprintf(out, "%s\n", doc->tag);
		return true;
	}
	char keys[8][40];
	size_t n = 0;
	for (size_t i = 0; i < shell_keys_len; i++) {
		const ShellKey *row = &shell_keys[i];
		if (row->action != doc->action || !row->in_man)
			continue;
		if (n == sizeof keys / sizeof keys[0] || !spell_key(row, keys[n], sizeof keys[n]))
			return false;
		n++;
	}
	if (n == 0)
		return false;
	fputs(n == 1 ? ".B " : ".BR ", out);
	for (size_t k = 0; k < n; k++)
		fprintf(out, "%s%s", k ? " \", \" " : "", keys[k]);
	fputc('\n', out);
	return true;
}

/* documented tells whether an entry of shell_key_docs names row's key. */
static bool documented(const ShellKey *row)
{
	for (size_t i = 0; i < shell_key_docs_len; i++)
		if (!shell_key_docs[i].tag && shell_key_docs[i].action == row->action)
			return true;
	return false;
}

static bool write_entries(FILE *out)
{
	for (size_t i = 0; i < shell_keys_len; i++)
		if (shell_keys[i].in_man && !documented(&shell_keys[i])) {
			fprintf(stderr, "man-keys: shell_keys[%zu] (in_man) has no entry for its action\n", i);
			return false;
		}
	for (size_t i = 0; i < shell_key_docs_len; i++) {
		fputs(i == 0 ? ".TP 14\n" : ".TP\n", out); /* the first sets the tags' width */
		if (!write_tag(&shell_key_docs[i], out)) {
			fprintf(stderr, "man-keys: entry %zu has no key to name\n", i + 1);
			return false;
		}
		const char *part[] = {shell_key_docs[i].text, shell_key_docs[i].more};
		for (size_t k = 0; k < 2 && part[k]; k++) {
			if (strlen(part[k]) > SHELL_KEY_DOC_LITERAL_MAX) {
				fprintf(stderr, "man-keys: entry %zu's text is over %d characters: split it (.more)\n",
				        i + 1, SHELL_KEY_DOC_LITERAL_MAX);
				return false;
			}
			fputs(part[k], out);
		}
	}
	return true;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fputs("usage: man-keys PAGE > cglab.1\n", stderr);
		return 1;
	}
	FILE *in = fopen(argv[1], "r");
	if (!in) {
		perror(argv[1]);
		return 1;
	}
	char line[4096];
	int markers = 0;
	bool ok = true;
	while (ok && fgets(line, sizeof line, in)) {
		if (strcmp(line, marker) != 0) {
			fputs(line, stdout);
		} else if (++markers > 1) {
			fprintf(stderr, "man-keys: %s has more than one marker line\n", argv[1]);
			ok = false;
		} else {
			ok = write_entries(stdout);
		}
	}
	if (ok && ferror(in)) {
		perror(argv[1]);
		ok = false;
	}
	fclose(in);
	if (ok && markers == 0) {
		fprintf(stderr, "man-keys: %s has no marker line\n", argv[1]);
		ok = false;
	}
	return ok && fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
}
