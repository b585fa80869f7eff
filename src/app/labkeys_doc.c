#include "app/labkeys_doc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ui/keys.h"

/* The key's label as roff prints it: a minus is "\-", a backslash "\e". */
static void roff_key(const Choice *c, char *buf, size_t len)
{
	char key[32];
	key_label(c->key, c->mods, key, sizeof key);
	size_t used = 0;
	for (const char *k = key; *k && used + 3 < len; k++) {
		if (*k == '-' || *k == '\\')
			buf[used++] = '\\';
		buf[used++] = *k == '\\' ? 'e' : *k;
	}
	buf[used] = '\0';
}

size_t lab_keys_roff(const Lab *lab, char *buf, size_t len)
{
	char scratch[1];
	if (len == 0) { /* snprintf's count, nothing written */
		buf = scratch;
		len = sizeof scratch;
	}
	size_t used = (size_t)snprintf(buf, len, ".SS %d. %s (\\fB%s\\fR)\n%s\n", lab->number,
	                               lab->title, lab->name, lab->summary);
	for (size_t k = 0; k < lab->menu_len; k++) {
		if (!lab->menu[k].label)
			continue; /* a separator */
		char key[64];
		roff_key(&lab->menu[k], key, sizeof key);
		used += (size_t)snprintf(buf + (used < len ? used : len - 1), used < len ? len - used : 1,
		                         ".TP 14\n.B %s\n%s\n", key, lab->menu[k].label);
	}
	return used;
}

/* next_line is the start of the line after the one at p (its end when it is the last). */
static const char *next_line(const char *p)
{
	const char *nl = strchr(p, '\n');
	return nl ? nl + 1 : p + strlen(p);
}

/* lab_opening finds lab's opening in [from, to): its start, and in *end its end; NULL if none. */
static const char *lab_opening(const Lab *lab, const char *from, const char *to, int *count,
                               const char **end)
{
	char head[32];
	int n = snprintf(head, sizeof head, ".SS %d. ", lab->number);
	const char *found = NULL;
	*count = 0;
	for (const char *p = from; p < to; p = next_line(p))
		if (!strncmp(p, head, (size_t)n) && (*count)++ == 0)
			found = p;
	if (!found)
		return NULL;
	const char *e = next_line(next_line(found)); /* the heading and the summary */
	while (e < to && !strncmp(e, ".TP 14\n", 7))
		e = next_line(next_line(next_line(e))); /* .TP 14, the key, the label */
	*end = e < to ? e : to;
	return found;
}

char *man_lab_keys(const char *page, char *err, size_t errlen)
{
	static const char labs_head[] = "\n.SH LABS\n";
	const char *from = strstr(page, labs_head);
	if (!from) {
		snprintf(err, errlen, "the page has no LABS section");
		return NULL;
	}
	from += strlen(labs_head);
	const char *to = strstr(from - 1, "\n.SH ");
	to = to ? to + 1 : page + strlen(page);
	enum { MAX_LABS = 16 };
	struct {
		const Lab *lab;
		const char *start, *end;
	} open[MAX_LABS];
	size_t n = lab_count();
	if (n > MAX_LABS) {
		snprintf(err, errlen, "more than %d labs", MAX_LABS);
		return NULL;
	}
	size_t cap = strlen(page) + 1;
	for (size_t i = 0; i < n; i++) {
		int count;
		open[i].lab = lab_at(i);
		open[i].start = lab_opening(open[i].lab, from, to, &count, &open[i].end);
		if (count != 1) {
			snprintf(err, errlen, "LABS has %d sections of lab %d (%s), not 1", count,
			         open[i].lab->number, open[i].lab->name);
			return NULL;
		}
		cap += lab_keys_roff(open[i].lab, NULL, 0);
	}
	char *out = malloc(cap);
	if (!out) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	/* The openings in the page's order, each written anew, the text between them copied. */
	size_t used = 0;
	const char *copied = page;
	for (size_t done = 0; done < n; done++) {
		size_t next = n;
		for (size_t i = 0; i < n; i++)
			if (open[i].start >= copied && (next == n || open[i].start < open[next].start))
				next = i;
		if (next == n) { /* one opening within another: a heading for a summary */
			snprintf(err, errlen, "a lab's section in LABS opens inside another's");
			free(out);
			return NULL;
		}
		memcpy(out + used, copied, (size_t)(open[next].start - copied));
		used += (size_t)(open[next].start - copied);
		used += lab_keys_roff(open[next].lab, out + used, cap - used);
		copied = open[next].end;
	}
	strcpy(out + used, copied);
	return out;
}
