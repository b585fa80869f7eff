#include <ctype.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check/copies.h"

/* C's and C++'s keywords and the type names students use as such: kept as they are. */
static const char *const keywords[] = {
	"auto", "bool", "break", "case", "catch", "char", "class", "const", "continue", "default",
	"delete", "do", "double", "else", "enum", "extern", "false", "float", "for", "goto", "if",
	"inline", "int", "long", "namespace", "new", "nullptr", "private", "protected", "public",
	"register", "return", "short", "signed", "sizeof", "static", "struct", "switch", "template",
	"this", "throw", "true", "try", "typedef", "union", "unsigned", "using", "virtual", "void",
	"volatile", "while", "_Bool",
};

static bool is_keyword(const char *s, size_t n)
{
	for (size_t i = 0; i < sizeof keywords / sizeof *keywords; i++)
		if (strlen(keywords[i]) == n && !memcmp(keywords[i], s, n))
			return true;
	return false;
}

/* The names met so far and their numbers: an open-addressed table of (start, length). */
typedef struct {
	const char **at;
	size_t *len;
	size_t *number;
	size_t cap, used;
} Names;

static uint64_t hash(const char *s, size_t n)
{
	uint64_t h = 1469598103934665603u; /* FNV-1a */
	for (size_t i = 0; i < n; i++)
		h = (h ^ (unsigned char)s[i]) * 1099511628211u;
	return h;
}

static bool names_grow(Names *t)
{
	Names g = {calloc(t->cap * 2, sizeof *g.at), calloc(t->cap * 2, sizeof *g.len),
	           calloc(t->cap * 2, sizeof *g.number), t->cap * 2, t->used};
	if (!g.at || !g.len || !g.number) {
		free(g.at);
		free(g.len);
		free(g.number);
		return false;
	}
	for (size_t i = 0; i < t->cap; i++) {
		if (!t->at[i])
			continue;
		size_t j = hash(t->at[i], t->len[i]) & (g.cap - 1);
		while (g.at[j])
			j = (j + 1) & (g.cap - 1);
		g.at[j] = t->at[i];
		g.len[j] = t->len[i];
		g.number[j] = t->number[i];
	}
	free(t->at);
	free(t->len);
	free(t->number);
	*t = g;
	return true;
}

/* The number of the name s[0..n), numbering it next when it is new; 0 when out of memory. */
static size_t name_number(Names *t, const char *s, size_t n)
{
	if (2 * (t->used + 1) > t->cap && !names_grow(t))
		return 0;
	size_t j = hash(s, n) & (t->cap - 1);
	while (t->at[j] && (t->len[j] != n || memcmp(t->at[j], s, n)))
		j = (j + 1) & (t->cap - 1);
	if (!t->at[j]) {
		t->at[j] = s;
		t->len[j] = n;
		t->number[j] = ++t->used;
	}
	return t->number[j];
}

/*
 * A file's tokens: text, each token followed by a space, names numbered
 * ("$3"); shape, a hash of each token with every name the same.
 */
typedef struct {
	char *text;
	size_t len, cap;
	unsigned long *shape;
	size_t n, shape_cap;
	bool failed;
} Tokens;

static bool grow(void **p, size_t *cap, size_t need, size_t size)
{
	if (need <= *cap)
		return true;
	size_t cap2 = need * 2;
	void *p2 = realloc(*p, cap2 * size);
	if (!p2)
		return false;
	*p = p2;
	*cap = cap2;
	return true;
}

/* Appends a token: its text as written (s, n) and, for a name, its number. */
static void put(Tokens *t, const char *s, size_t n, size_t name)
{
	char number[24];
	if (name) {
		s = number;
		n = (size_t)snprintf(number, sizeof number, "$%zu", name);
	}
	if (t->failed || !grow((void **)&t->text, &t->cap, t->len + n + 2, 1) ||
	    !grow((void **)&t->shape, &t->shape_cap, t->n + 1, sizeof *t->shape)) {
		t->failed = true;
		return;
	}
	memcpy(t->text + t->len, s, n);
	t->len += n;
	t->text[t->len++] = ' ';
	t->text[t->len] = 0;
	t->shape[t->n++] = (unsigned long)(name ? hash("$", 1) : hash(s, n));
}

/* The end of the literal quoted by src[i] (a backslash escapes the next byte). */
static size_t literal_end(const char *src, size_t len, size_t i)
{
	char quote = src[i++];
	while (i < len && src[i] != quote && src[i] != '\n')
		i += src[i] == '\\' ? 2 : 1;
	return i < len ? i + 1 : len;
}

/* The end of the line starting at i, a backslash-newline continuing it (a directive's). */
static size_t line_end(const char *src, size_t len, size_t i)
{
	while (i < len && src[i] != '\n')
		i += src[i] == '\\' ? 2 : 1;
	return i < len ? i : len;
}

/* The end of the comment opening at i ("/" "*"), or len when it is never closed. */
static size_t comment_end(const char *src, size_t len, size_t i)
{
	for (i += 2; i + 1 < len; i++)
		if (src[i] == '*' && src[i + 1] == '/')
			return i + 2;
	return len;
}

static bool name_char(char c)
{
	return isalnum((unsigned char)c) || c == '_';
}

/* The end of the number starting at i, its exponent's sign included (1e-3). */
static size_t number_end(const char *src, size_t len, size_t i)
{
	size_t start = i;
	while (i < len && (name_char(src[i]) || src[i] == '.' ||
	                   (i > start && (src[i] == '+' || src[i] == '-') &&
	                    (src[i - 1] == 'e' || src[i - 1] == 'E'))))
		i++;
	return i;
}

/* Reads the tokens of src[0..len) into t (copies.h says which are left out). */
static void tokenize(const char *src, size_t len, Tokens *t)
{
	Names names = {calloc(64, sizeof *names.at), calloc(64, sizeof *names.len),
	               calloc(64, sizeof *names.number), 64, 0};
	t->failed |= !names.at || !names.len || !names.number;
	bool line_start = true; /* only blanks and comments since the last newline */
	size_t i = 0;
	while (i < len && !t->failed) {
		char c = src[i];
		size_t start = i;
		if (c == '\n') {
			line_start = true;
			i++;
			continue;
		}
		if (isspace((unsigned char)c)) {
			i++;
			continue;
		}
		if (c == '/' && i + 1 < len && src[i + 1] == '*') {
			i = comment_end(src, len, i);
			continue;
		}
		if ((c == '/' && i + 1 < len && src[i + 1] == '/') || (line_start && c == '#')) {
			i = line_end(src, len, i);
			continue;
		}
		line_start = false;
		if (c == '"') {
			i = literal_end(src, len, i);
			put(t, "\"\"", 2, 0);
		} else if (c == '\'') {
			i = literal_end(src, len, i);
			put(t, src + start, i - start, 0);
		} else if (isdigit((unsigned char)c) ||
		           (c == '.' && i + 1 < len && isdigit((unsigned char)src[i + 1]))) {
			i = number_end(src, len, i);
			put(t, src + start, i - start, 0);
		} else if (name_char(c)) {
			while (i < len && name_char(src[i]))
				i++;
			size_t k = 0;
			if (!is_keyword(src + start, i - start) &&
			    !(k = name_number(&names, src + start, i - start)))
				t->failed = true;
			put(t, src + start, i - start, k);
		} else {
			i++;
			put(t, src + start, 1, 0);
		}
	}
	free(names.at);
	free(names.len);
	free(names.number);
}

static void tokens_free(Tokens *t)
{
	free(t->text);
	free(t->shape);
	memset(t, 0, sizeof *t);
}

/*
 * The tokens of the file at path; false when it is not compared (see
 * copies.h).  Opened without blocking, so that a FIFO named as a
 * submission cannot hang the batch.
 */
static bool file_tokens(const char *path, Tokens *t)
{
	memset(t, 0, sizeof *t);
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
	struct stat st;
	if (fd < 0)
		return false;
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > COPIES_MAX_BYTES) {
		close(fd);
		return false;
	}
	size_t size = (size_t)st.st_size, n = 0;
	char *buf = malloc(size + 1);
	ssize_t k = 1;
	while (buf && n <= size && (k = read(fd, buf + n, size + 1 - n)) > 0)
		n += (size_t)k;
	close(fd);
	if (buf && k >= 0 && n <= size)
		tokenize(buf, n, t);
	free(buf);
	if (!buf || k < 0 || n > size || t->failed || t->n < COPIES_MIN_TOKENS) {
		tokens_free(t);
		return false;
	}
	return true;
}

int copies_distance(const unsigned long *a, int n, const unsigned long *b, int m, int max)
{
	if (abs(n - m) > max)
		return max + 1;
	/* v[off + k]: the furthest x reached on diagonal k = x - y with d edits. */
	int off = max + 1;
	int *v = calloc((size_t)(2 * max + 3), sizeof *v);
	if (!v)
		return -1;
	for (int d = 0; d <= max; d++)
		for (int k = -d; k <= d; k += 2) {
			int x = k == -d || (k != d && v[off + k - 1] < v[off + k + 1]) ? v[off + k + 1]
			                                                             : v[off + k - 1] + 1;
			int y = x - k;
			while (x < n && y < m && a[x] == b[y])
				x++, y++;
			v[off + k] = x;
			if (x >= n && y >= m) {
				free(v);
				return d;
			}
		}
	free(v);
	return max + 1;
}

/* Whether files a and b are the same program or nearly (*note's same and apart). */
static bool alike(const Tokens *a, const Tokens *b, CopyNote *note)
{
	note->same = a->len == b->len && !strcmp(a->text, b->text);
	note->apart = 0;
	if (note->same)
		return true;
	size_t longer = a->n > b->n ? a->n : b->n;
	if (longer > COPIES_NEAR_MAX_TOKENS)
		return false;
	int max = (int)(longer * COPIES_NEAR_PERCENT / 100);
	max = max < COPIES_NEAR_MIN ? COPIES_NEAR_MIN : max;
	note->apart = copies_distance(a->shape, (int)a->n, b->shape, (int)b->n, max);
	return note->apart >= 0 && note->apart <= max;
}

CopyNote **copies_find(const char *const *files, int n)
{
	Tokens *t = calloc((size_t)(n > 0 ? n : 1), sizeof *t);
	bool *compared = calloc((size_t)(n > 0 ? n : 1), sizeof *compared);
	CopyNote **notes = calloc((size_t)(n > 0 ? n : 1), sizeof *notes);
	bool ok = t && compared && notes;
	for (int i = 0; ok && i < n; i++) {
		compared[i] = file_tokens(files[i], &t[i]);
		ok = (notes[i] = calloc((size_t)n, sizeof *notes[i])) != NULL;
	}
	/* Every pair: quadratic in the files, but a class is a few hundred at most. */
	int *count = ok ? calloc((size_t)n, sizeof *count) : NULL;
	for (int i = 0; count && i < n; i++)
		for (int j = i + 1; j < n && compared[i]; j++) {
			CopyNote note;
			if (!compared[j] || !alike(&t[i], &t[j], &note))
				continue;
			notes[i][count[i]] = note;
			notes[i][count[i]++].file = files[j];
			notes[j][count[j]] = note;
			notes[j][count[j]++].file = files[i];
		}
	for (int i = 0; t && i < n; i++)
		tokens_free(&t[i]);
	free(t);
	free(compared);
	if (!count) {
		copies_free(notes, n);
		notes = NULL;
	}
	free(count);
	return notes;
}

void copies_free(CopyNote **notes, int n)
{
	for (int i = 0; notes && i < n; i++)
		free(notes[i]);
	free(notes);
}
