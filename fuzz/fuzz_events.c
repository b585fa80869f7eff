/*
 * libFuzzer target: event scripts that parse, made from the input's bytes by
 * the script grammar, replayed in every lab.  Byte-level fuzzing of the
 * parser (fuzz_script.c) spends most runs on lines the parser refuses; here
 * every byte chooses within the grammar: a lab, then up to MAX_EVENTS
 * events, each a command, its button, its coordinates from the values
 * where arithmetic breaks (0, +-1, the window's edges, 2^15, 2^16, 2^29,
 * +-10^9, the most a script takes) or from the next two bytes, its key from
 * the shell's key table (every menu key) and the keysyms a lab reads, its
 * menu item from the shell's labels.  A generated script that does not
 * parse is this generator's bug and aborts the run.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/shellkeys.h"
#include "fuzz_replay.h"
#include "ui/keys.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

enum { MAX_EVENTS = 24, SCRIPT_CAP = 4096, WIN_W = 128, WIN_H = 96 };

/* The input as a stream of bytes; zero once used up. */
typedef struct {
	const unsigned char *p, *end;
} Bytes;

static unsigned next(Bytes *b)
{
	return b->p < b->end ? *b->p++ : 0;
}

static unsigned pick(Bytes *b, unsigned n)
{
	return next(b) % n;
}

static long coordinate(Bytes *b)
{
	static const long edges[] = {0, 1, -1, 2, WIN_W - 1, WIN_W, WIN_H - 1, WIN_H, 509,
	                             32767, 32768, -32768, 65536, 536870912, 999999999,
	                             1000000000, -1000000000, -999999999};
	unsigned k = pick(b, 2 + sizeof edges / sizeof edges[0]);
	if (k == 0) {
		unsigned low = next(b); /* anywhere near the window */
		return (long)(low | next(b) << 8) - 32768;
	}
	if (k == 1)
		return (long)next(b) % (WIN_W + 40) - 20;
	return edges[k - 2];
}

/* A key spec "mods+name": a shell key, or a keysym a lab may read. */
static void key_spec(Bytes *b, char *out, size_t len)
{
	static const char *const names[] = {
		"a", "b", "c", "d", "e", "f", "g", "h", "i", "l", "m", "n", "p", "r", "s", "t",
		"u", "x", "y", "z", "0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "plus",
		"minus", "space", "Return", "Escape", "Delete", "BackSpace", "Tab", "Left",
		"Right", "Up", "Down", "Home", "End", "Page_Up", "Page_Down", "F1", "F2", "F5",
		"question", "less", "greater", "bracketleft", "bracketright",
	};
	static const char *const mods[] = {"", "", "", "ctrl+", "shift+", "alt+", "ctrl+shift+"};
	char name[64];
	if (next(b) & 1) {
		const ShellKey *row = &shell_keys[pick(b, (unsigned)shell_keys_len)];
		if (key_name(row->key, name, sizeof name)) {
			snprintf(out, len, "%s%s%s%s", row->mods & MOD_CTRL ? "ctrl+" : "",
			         row->mods & MOD_ALT ? "alt+" : "", row->mods & MOD_SHIFT ? "shift+" : "",
			         name);
			return;
		}
	}
	const char *mod = mods[pick(b, sizeof mods / sizeof mods[0])];
	snprintf(out, len, "%s%s", mod, names[pick(b, sizeof names / sizeof names[0])]);
}

/* Appends one event line made from b to text (of len used bytes); false if full. */
static bool event_line(Bytes *b, char *text, size_t *len)
{
	static const long ticks[] = {0, 1, 16, 100, 1000, 3600000};
	static const long sides[] = {1, 2, 7, WIN_W, 640, 8192};
	char line[160], key[96];
	unsigned button = 1 + pick(b, 5);
	/*
	 * Bytes are taken in order, one statement at a time: the order in which
	 * a call's arguments are evaluated is the compiler's (gcc goes right to
	 * left, clang left to right), and a seed must mean one script.
	 */
	unsigned command = pick(b, 9);
	long x = 0, y = 0;
	if (command <= 4) {
		x = coordinate(b);
		y = coordinate(b);
	}
	switch (command) {
	case 0:
	case 1:
		snprintf(line, sizeof line, "click %u %ld %ld\n", button, x, y);
		break;
	case 2:
		snprintf(line, sizeof line, "press %u %ld %ld\n", button, x, y);
		break;
	case 3:
		snprintf(line, sizeof line, "release %u %ld %ld\n", button, x, y);
		break;
	case 4:
		snprintf(line, sizeof line, "motion %ld %ld\n", x, y);
		break;
	case 5:
	case 6:
		key_spec(b, key, sizeof key);
		snprintf(line, sizeof line, "key %s\n", key);
		break;
	case 7: {
		const ShellKey *row = &shell_keys[pick(b, (unsigned)shell_keys_len)];
		if (row->label)
			snprintf(line, sizeof line, "menu %s\n", row->label);
		else
			snprintf(line, sizeof line, "tick %ld\n", ticks[pick(b, 6)]);
		break;
	}
	default:
		if (next(b) & 1)
			snprintf(line, sizeof line, "tick %ld\n", ticks[pick(b, 6)]);
		else {
			long width = sides[pick(b, 6)];
			snprintf(line, sizeof line, "resize %ld %ld\n", width, sides[pick(b, 6)]);
		}
		break;
	}
	size_t n = strlen(line);
	if (*len + n >= SCRIPT_CAP)
		return false;
	memcpy(text + *len, line, n + 1);
	*len += n;
	return true;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	Bytes b = {data, data + size};
	unsigned lab = pick(&b, (unsigned)lab_count());
	static char text[SCRIPT_CAP];
	size_t len = 0;
	text[0] = '\0';
	for (int i = 0; i < MAX_EVENTS && b.p < b.end; i++)
		if (!event_line(&b, text, &len))
			break;
	Script s;
	char err[256];
	if (script_parse_buffer(text, len, &s, err, sizeof err) != SCRIPT_OK) {
		fprintf(stderr, "fuzz_events made a script that does not parse: %s\n%s", err, text);
		abort();
	}
	fuzz_replay(lab_at(lab), WIN_W, WIN_H, &s);
	script_free(&s);
	return 0;
}
