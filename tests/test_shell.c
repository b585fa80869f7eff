/*
 * The shell around the labs, driven headless by scripts: the home screen,
 * the menu, help, Clear and Quit, resizes, and every lab at extreme sizes.
 */

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "labutil.h"
#include "cglab/imm.h"
#include "cglab/textlog.h"
#include "app/shellkeys.h"
#include "app/shellkeys_doc.h"
#include "ui/keys.h"
#include "ui/theme.h"
#include "testutil.h"

enum { W = LAB_W, H = LAB_H };

static App *run(const char *lab, const char *script, Canvas *c)
{
	return lab_run(lab, script, c);
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* The home screen lists the labs; a number key opens one. */
START_TEST(home_opens_lab)
{
	Canvas c;
	App *a = run(NULL, "key 1", &c);
	ck_assert_ptr_eq(app_lab(a), &lab_primitives);
	ck_assert_str_eq(app_title(a), "cglab: Primitives");
	app_free(a);
	canvas_free(&c);
	a = run(NULL, "click 1 100 100", &c);
	ck_assert_ptr_eq(app_lab(a), &lab_primitives); /* the first row */
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* The menu has the lab's items, then the labs, then Clear, Help and Quit. */
START_TEST(menu_contents)
{
	Canvas c;
	App *a = run("primitives", "", &c);
	ck_assert_int_ge(app_menu_find(a, "Triangle fan"), 0);
	ck_assert_int_ge(app_menu_find(a, "Home screen"), 0);
	ck_assert_int_ge(app_menu_find(a, "Clear"), 0);
	ck_assert_int_ge(app_menu_find(a, "Help"), 0);
	ck_assert_int_ge(app_menu_find(a, "Quit"), 0);
	ck_assert_int_eq(app_menu_find(a, "No such item"), -1);
	size_t n;
	const MenuEntry *e = app_menu(a, &n);
	int tri = app_menu_find(a, "Triangles");
	ck_assert(e[tri].checked); /* the default type */
	ck_assert_str_eq(e[tri].accel, "5");
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* A menu label that does not exist is an error naming the script line. */
START_TEST(unknown_menu_label)
{
	App *a = app_new(W, H);
	app_open(a, &lab_primitives);
	Script s;
	char err[256];
	ck_assert(script_parse("key 1\n\nmenu Flood fill", &s, err, sizeof err));
	ck_assert(!replay_script(a, &s, err, sizeof err));
	ck_assert_str_eq(err, "3: no menu item 'Flood fill' here (see the menu or --help)");
	script_free(&s);
	app_free(a);
}
END_TEST

/* Help shows on h and any key closes it; the picture returns exactly. */
START_TEST(help_overlay_toggles)
{
	Canvas plain, helped, closed;
	App *a = run("primitives", "", &plain);
	App *b = run("primitives", "key h", &helped);
	App *d = run("primitives", "key h\nkey x", &closed);
	ck_assert_int_ne(memcmp(plain.pixels, helped.pixels, W * H * 4), 0);
	ck_assert_int_eq(memcmp(plain.pixels, closed.pixels, W * H * 4), 0);
	app_free(a);
	app_free(b);
	app_free(d);
	canvas_free(&plain);
	canvas_free(&helped);
	canvas_free(&closed);
}
END_TEST

/* Clear returns to the demo scene; Quit asks the frontend to stop. */
START_TEST(clear_and_quit)
{
	Canvas demo, cleared;
	App *a = run("primitives", "motion 0 0", &demo);
	App *b = run("primitives", "key g\nclick 1 10 10\nclick 1 50 50\nkey Delete\nmotion 0 0",
	             &cleared);
	ck_assert_int_eq(memcmp(demo.pixels, cleared.pixels, W * H * 4), 0);
	ck_assert(!app_quit_requested(b));
	app_event(b, &(Event){.type = EV_KEY, .key = 'q', .mods = MOD_CTRL});
	ck_assert(app_quit_requested(b));
	app_free(a);
	app_free(b);
	canvas_free(&demo);
	canvas_free(&cleared);
}
END_TEST

/* Quitting with unsaved work asks once: Ctrl+Q twice in a row quits, anything between goes on. */
START_TEST(quit_asks_with_unsaved_work)
{
	Canvas c;
	App *a = run("lines", "click 1 10 10\nclick 1 50 50", &c);
	Event ctrl_q = {.type = EV_KEY, .key = 'q', .mods = MOD_CTRL};
	app_event(a, &ctrl_q);
	ck_assert(!app_quit_requested(a));
	char st[300];
	app_status(a, st, sizeof st);
	ck_assert_str_eq(st, "Work in 1 lab not saved: Ctrl+Q again quits, Ctrl+P prints, other keys go on");
	app_event(a, &(Event){.type = EV_KEY, .key = KEY_F(2)}); /* another key: the question lapses */
	app_event(a, &ctrl_q);
	ck_assert(!app_quit_requested(a));
	app_event(a, &(Event){.type = EV_MOTION, .x = 5, .y = 5}); /* motion is no answer */
	app_event(a, &ctrl_q);
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	/* The menu's Quit and q on the home screen ask the same. */
	a = run("lines", "click 1 10 10\nclick 1 50 50\nkey Home\nkey q", &c);
	ck_assert(!app_quit_requested(a));
	app_event(a, &(Event){.type = EV_MENU, .id = app_menu_find(a, "Quit")});
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	/* A line half drawn is no work to lose. */
	a = run("lines", "click 1 10 10\nkey ctrl+q", &c);
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/*
 * The window manager's close (app_close) is a Quit by the same rule: with
 * unsaved work it asks, saying how to confirm; a second close, or Ctrl+Q,
 * as the next input quits; a key between lets the question lapse; with no
 * work it quits at once; over the help overlay it asks in the status line.
 */
START_TEST(close_asks_with_unsaved_work)
{
	Canvas c;
	App *a = run("lines", "click 1 10 10\nclick 1 50 50", &c);
	app_close(a);
	ck_assert(!app_quit_requested(a));
	ck_assert(app_quit_asked(a));
	char st[300];
	app_status(a, st, sizeof st);
	ck_assert_str_eq(st, "Work in 1 lab not saved: closing again quits, Ctrl+P prints, other keys go on");
	app_event(a, &(Event){.type = EV_MOTION, .x = 5, .y = 5}); /* motion is no answer */
	app_close(a);
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	a = run("lines", "click 1 10 10\nclick 1 50 50", &c);
	app_close(a);
	app_event(a, &(Event){.type = EV_KEY, .key = 'd'}); /* another key: the question lapses */
	app_close(a);
	ck_assert(!app_quit_requested(a));
	app_event(a, &(Event){.type = EV_KEY, .key = 'q', .mods = MOD_CTRL}); /* Ctrl+Q confirms a close */
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	a = run("lines", "click 1 10 10\nclick 1 50 50\nkey ctrl+q", &c);
	app_close(a); /* and a close confirms Ctrl+Q */
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	/* Over the help: the help stays, drawn as before, the question below it. */
	a = run("lines", "click 1 10 10\nclick 1 50 50\nkey h", &c);
	app_close(a);
	ck_assert(!app_quit_requested(a));
	app_status(a, st, sizeof st);
	ck_assert_str_eq(st, "Work in 1 lab not saved: closing again quits, other input closes the help");
	Canvas asked;
	ck_assert(canvas_new(&asked, W, H));
	app_draw(a, &asked);
	size_t above = (size_t)W * (H - THEME_STATUS_H) * 4;
	ck_assert_msg(memcmp(asked.pixels, c.pixels, above) == 0,
	              "a close over the help overlay changes more than the status line");
	ck_assert_msg(memcmp(asked.pixels, c.pixels, (size_t)W * H * 4) != 0,
	              "a close over the help overlay does not ask in the status line");
	app_event(a, &(Event){.type = EV_KEY, .key = 'q', .mods = MOD_CTRL}); /* closes the help */
	ck_assert(!app_quit_requested(a));
	app_close(a);
	app_close(a);
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
	canvas_free(&asked);
	a = run("lines", "click 1 10 10\nclick 1 50 50\nkey Delete", &c);
	app_close(a); /* cleared: nothing to lose */
	ck_assert(app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/*
 * The status line at 640x480 as drawn (its text log) holds the whole text
 * of app_status, on one line inside the window, without "...".
 */
static void status_shows_whole(App *a, const char *what)
{
	enum { SW = 640, SH = 480 };
	Canvas c;
	ck_assert(canvas_new(&c, SW, SH));
	TextLog log = {0};
	textlog_start(&log, &c);
	app_draw(a, &c);
	char st[300];
	app_status(a, st, sizeof st);
	bool whole = false;
	for (size_t i = 0; i < log.n; i++) {
		const TextBox *b = &log.boxes[i];
		if (b->kind == TEXT_INK && b->box.y0 >= SH - THEME_STATUS_H && !strcmp(b->text, st))
			whole = !b->clipped && b->box.x0 >= 0 && b->box.x1 <= SW;
	}
	ck_assert_msg(whole, "%s: the status line at %dx%d does not show the whole \"%s\"", what, SW,
	              SH, st);
	textlog_free(&log);
	canvas_free(&c);
}

/*
 * The quit questions, the longest status texts, fit the narrowest window
 * of the layout tests: Ctrl+Q's and the close's with work in two labs (a
 * plural; one digit, as any count of labs up to the eight has), and the
 * close's over the help overlay.
 */
START_TEST(quit_questions_fit_640)
{
	static const char work[] = "click 1 10 10\nclick 1 50 50\nkey F4\nclick 1 300 200\nclick 1 340 200\n";
	char script[256];
	Canvas c;
	snprintf(script, sizeof script, "%skey ctrl+q", work);
	App *a = lab_run_size("lines", script, 640, 480, &c);
	ck_assert(app_quit_asked(a));
	status_shows_whole(a, "Ctrl+Q");
	app_free(a);
	canvas_free(&c);
	a = lab_run_size("lines", work, 640, 480, &c);
	app_close(a);
	ck_assert(app_quit_asked(a));
	status_shows_whole(a, "the close");
	app_free(a);
	canvas_free(&c);
	snprintf(script, sizeof script, "%skey h", work);
	a = lab_run_size("lines", script, 640, 480, &c);
	app_close(a);
	ck_assert(app_quit_asked(a));
	status_shows_whole(a, "the close over the help");
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* A lab just opened has no work: after a key it ignores, Quit quits at once in every lab. */
START_TEST(fresh_lab_quits_at_once)
{
	for (size_t i = 0; i < lab_count(); i++) {
		Canvas c;
		App *a = run(lab_at(i)->name, "key F12", &c);
		app_event(a, &(Event){.type = EV_KEY, .key = 'q', .mods = MOD_CTRL});
		ck_assert_msg(app_quit_requested(a), "%s asks before quitting with nothing done",
		              lab_at(i)->name);
		app_free(a);
		canvas_free(&c);
	}
}
END_TEST

/* Home then Escape never quits, with work or without. */
START_TEST(home_escape_never_quits)
{
	Canvas c;
	App *a = run("lines", "click 1 10 10\nclick 1 50 50\nkey Home\nkey Escape\nkey Escape", &c);
	ck_assert(!app_quit_requested(a));
	ck_assert_ptr_null(app_lab(a));
	app_free(a);
	canvas_free(&c);
	a = run(NULL, "key Escape", &c);
	ck_assert(!app_quit_requested(a));
	app_free(a);
	canvas_free(&c);
}
END_TEST

/* Tiny and huge windows, and clicks far outside, draw without harm. */
START_TEST(extreme_sizes_and_coordinates)
{
	static const int sizes[][2] = {{1, 1}, {2, 50}, {4096, 4096}, {3, 3000}};
	for (size_t i = 0; i < 4; i++) {
		App *a = app_new(sizes[i][0], sizes[i][1]);
		Canvas c;
		ck_assert(canvas_new(&c, sizes[i][0], sizes[i][1]));
		for (int k = 0; k < 2; k++) {
			app_open(a, k ? &lab_primitives : NULL);
			app_event(a, &(Event){.type = EV_KEY, .key = 'g'});
			app_event(a, &(Event){.type = EV_PRESS, .button = 1, .x = -1000000000, .y = 999999999});
			app_event(a, &(Event){.type = EV_PRESS, .button = 1, .x = 1000000000, .y = -5});
			app_event(a, &(Event){.type = EV_PRESS, .button = 1, .x = 3, .y = 1000000000});
			app_event(a, &(Event){.type = EV_KEY, .key = 'h'});
			app_draw(a, &c);
		}
		app_free(a);
		canvas_free(&c);
	}
}
END_TEST

/*
 * Every lab at degenerate and extreme window sizes, fed clicks far off the
 * canvas, its keys and a resize: nothing crashes or writes out of bounds
 * (the sanitizer build checks the latter).
 */
START_TEST(every_lab_extreme_sizes)
{
	static const int sizes[][2] = {{1, 1}, {2, 50}, {3, 3000}, {1500, 7}, {47, 49}};
	for (size_t i = 0; i < lab_count(); i++)
		for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
			int w = sizes[k][0], h = sizes[k][1];
			App *a = app_new(w, h);
			Canvas c;
			ck_assert(canvas_new(&c, w, h));
			ck_assert(app_open(a, lab_at(i)));
			const Lab *l = lab_at(i);
			static const Event clicks[] = {
				{.type = EV_PRESS, .button = 1, .x = -1000000000, .y = 999999999},
				{.type = EV_RELEASE, .button = 1, .x = -1000000000, .y = 999999999},
				{.type = EV_PRESS, .button = 1, .x = 1000000000, .y = -5},
				{.type = EV_MOTION, .x = 3, .y = 1000000000},
				{.type = EV_RELEASE, .button = 1, .x = 3, .y = 2},
				{.type = EV_PRESS, .button = 1, .x = 0, .y = 0},
				{.type = EV_RELEASE, .button = 1, .x = 0, .y = 0},
			};
			for (size_t e = 0; e < sizeof clicks / sizeof clicks[0]; e++)
				app_event(a, &clicks[e]);
			/* Every menu item of the lab, answering any prompt with Escape. */
			for (size_t m = 0; m < l->menu_len; m++) {
				if (!l->menu[m].label)
					continue;
				app_event(a, &(Event){.type = EV_KEY, .key = l->menu[m].key, .mods = l->menu[m].mods});
				app_event(a, &(Event){.type = EV_KEY, .key = '1'});
				app_event(a, &(Event){.type = EV_KEY, .key = KEY_RETURN});
				app_event(a, &(Event){.type = EV_PRESS, .button = 1, .x = w / 2, .y = h / 2});
				app_event(a, &(Event){.type = EV_RELEASE, .button = 1, .x = w / 2, .y = h / 2});
				app_event(a, &(Event){.type = EV_KEY, .key = KEY_ESCAPE});
				app_event(a, &(Event){.type = EV_TICK, .ms = 250, .wall = -1});
			}
			app_draw(a, &c);
			app_event(a, &(Event){.type = EV_RESIZE, .width = 1, .height = 1});
			Canvas tiny;
			canvas_new(&tiny, 1, 1);
			app_draw(a, &tiny);
			canvas_free(&tiny);
			app_free(a);
			canvas_free(&c);
		}
}
END_TEST

/* A resize in the script changes the frame and the lab follows it. */
START_TEST(resize_follows)
{
	Canvas c;
	App *a = run("primitives", "resize 300 200", &c);
	ck_assert_int_eq(c.width, 300);
	ck_assert_int_eq(c.height, 200);
	app_free(a);
	canvas_free(&c);
}
END_TEST

/*
 * Every lab and every menu item is documented in the man page, the
 * reference; the README's overview names every lab.
 */
START_TEST(documented)
{
	char *readme = test_read_source("README.md"), *man = test_read_source("cglab.1.in");
	ck_assert_msg(readme && man, "README.md or cglab.1.in not found (top_srcdir)");
	for (size_t i = 0; i < lab_count(); i++) {
		const Lab *l = lab_at(i);
		ck_assert_msg(strstr(readme, l->name) && strstr(man, l->name), "lab %s", l->name);
		for (size_t k = 0; k < l->menu_len; k++) {
			const char *label = l->menu[k].label;
			if (label)
				ck_assert_msg(strstr(man, label) != NULL, "the man page lacks '%s' (%s)", label,
				              l->name);
		}
	}
	free(readme);
	free(man);
}
END_TEST

/* The key line of the man page's .TP entry whose text starts with label, or NULL. */
static char *man_key_line(const char *man, const char *label, char *line, size_t len)
{
	size_t n = strlen(label);
	for (const char *p = strstr(man, "\n.TP\n"); p; p = strstr(p + 1, "\n.TP\n")) {
		const char *key = p + 5, *text = strchr(key, '\n');
		if (!text || strncmp(text + 1, label, n) || isalpha((unsigned char)text[1 + n]))
			continue;
		snprintf(line, len, "%.*s", (int)(text - key), key);
		return line;
	}
	return NULL;
}

static bool contains_folded(const char *hay, const char *needle)
{
	for (; *hay; hay++) {
		size_t i = 0;
		while (needle[i] && tolower((unsigned char)hay[i]) == tolower((unsigned char)needle[i]))
			i++;
		if (!needle[i])
			return true;
	}
	return false;
}

/*
 * The man page, as the build writes it from the key tables (tools/man-keys.c),
 * documents every entry of the shell's key table: a .TP entry whose text
 * starts with the menu label and whose tag names its key, as the menu shows
 * it (Ctrl+S) or by its keysym's name (BackSpace).
 */
START_TEST(shell_keys_documented)
{
	char *man = test_read_built("cglab.1");
	ck_assert_msg(man, "cglab.1 not found (top_builddir, top_srcdir)");
	for (size_t i = 0; i < shell_keys_len; i++) {
		const ShellKey *row = &shell_keys[i];
		if (!row->label)
			continue;
		char line[256], key[32], name[32] = "";
		ck_assert_msg(man_key_line(man, row->label, line, sizeof line),
		              "the man page has no entry starting with '%s'", row->label);
		key_label(row->key, row->mods, key, sizeof key); /* as the menu shows it, or */
		if (!row->mods)
			key_name(row->key, name, sizeof name); /* by its keysym's name */
		ck_assert_msg(contains_folded(line, key) || (name[0] && contains_folded(line, name)),
		              "the man page's '%s' is under '%s', not %s", row->label, line, key);
	}
	free(man);
}
END_TEST

/*
 * Whether the key the man page writes as name ("Ctrl+Shift+s", "BackSpace",
 * "T") is a row of the shell's table with action: its modifiers spelled out
 * before its keysym's name, matched as shell_key_find matches a key press.
 */
static bool is_shell_key(const char *name, ActionKind action)
{
	static const struct {
		const char *prefix;
		unsigned mod;
	} prefixes[] = {{"Ctrl+", MOD_CTRL}, {"Alt+", MOD_ALT}, {"Shift+", MOD_SHIFT}};
	unsigned mods = 0;
	for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
		if (!strncmp(name, prefixes[i].prefix, strlen(prefixes[i].prefix))) {
			mods |= prefixes[i].mod;
			name += strlen(prefixes[i].prefix);
			i = (size_t)-1; /* the prefixes in any order */
		}
	unsigned key = key_from_name(name);
	for (size_t i = 0; i < shell_keys_len; i++)
		if (key && shell_keys[i].action == action && shell_keys[i].key == key &&
		    (mods & shell_keys[i].care) == shell_keys[i].mods)
			return true;
	return false;
}

/*
 * tag_keys splits a .B or .BR tag line into its bold words (the keys; .BR
 * alternates them with the roman words between): at most max, each at most
 * 63 characters.  Returns how many, or -1 for a line that is neither.
 */
static int tag_keys(const char *line, char keys[][64], int max)
{
	bool alternate = !strncmp(line, ".BR ", 4);
	if (!alternate && strncmp(line, ".B ", 3))
		return -1;
	if (!alternate) { /* one key, perhaps of two words */
		snprintf(keys[0], 64, "%.63s", line + 3);
		return 1;
	}
	int n = 0;
	const char *w = line + 4;
	for (int k = 0; *w; k++) {
		size_t len;
		const char *word = w;
		if (*w == '"') {
			word = w + 1;
			len = strcspn(word, "\"");
			w = word + len + (word[len] == '"');
		} else {
			len = strcspn(w, " ");
			w += len;
		}
		w += strspn(w, " ");
		if (k % 2 == 0 && n < max)
			snprintf(keys[n++], 64, "%.*s", (int)len, word);
	}
	return n;
}

/*
 * The menu label of the shell's table that text starts with (the longest,
 * as a whole word: "Save picture and table", not "Save picture"), the row
 * in *row, or NULL.
 */
static const char *label_opening(const char *text, const ShellKey **row)
{
	const char *best = NULL;
	for (size_t i = 0; i < shell_keys_len; i++) {
		const char *label = shell_keys[i].label;
		size_t n = label ? strlen(label) : 0;
		if (label && !strncmp(text, label, n) && !isalnum((unsigned char)text[n]) &&
		    (!best || n > strlen(best))) {
			best = label;
			*row = &shell_keys[i];
		}
	}
	return best;
}

/*
 * What the program shows the user as its keys, besides the shell's table:
 * the accelerators of the home screen's menu (the labs' F2 .. F9) and the
 * text drawn on the home screen and on a lab's help overlay (the status
 * line's "right button: menu", the stepper's "Right: start stepping"),
 * one string a line.
 */
static char *shown_keys(void)
{
	size_t cap = 1 << 16, used = 0;
	char *out = malloc(cap);
	ck_assert_ptr_nonnull(out);
	out[0] = '\0';
	static const char *const screens[][2] = {{NULL, ""}, {"lines", "key h\n"}};
	for (size_t s = 0; s < sizeof screens / sizeof screens[0]; s++) {
		Canvas c;
		App *a = lab_run_size(screens[s][0], screens[s][1], 1920, 1080, &c);
		TextLog log = {0};
		textlog_start(&log, &c);
		app_draw(a, &c);
		for (size_t i = 0; i < log.n; i++)
			if (log.boxes[i].kind == TEXT_INK && used + strlen(log.boxes[i].text) + 2 < cap)
				used += (size_t)snprintf(out + used, cap - used, "%s\n", log.boxes[i].text);
		size_t n;
		const MenuEntry *e = app_menu(a, &n);
		for (size_t i = 0; i < n; i++)
			if (e[i].label && used + strlen(e[i].accel) + 2 < cap)
				used += (size_t)snprintf(out + used, cap - used, "%s\n", e[i].accel);
		textlog_free(&log);
		canvas_free(&c);
		app_free(a);
	}
	return out;
}

/* Whether shown (shown_keys) shows key: a menu accelerator, or "KEY:" opening a word. */
static bool shows_key(const char *shown, const char *key)
{
	size_t n = strlen(key);
	for (const char *p = strstr(shown, key); p; p = strstr(p + 1, key))
		if ((p == shown || strchr(" \n", p[-1])) && strchr(":\n", p[n]))
			return true;
	return false;
}

/*
 * The other direction, held to what the program runs and shows, not to
 * shellkeys_doc.c: every .TP entry of the man page's KEYS IN EVERY LAB, as
 * the build writes it, either opens with a menu label of the shell's table
 * and its tag names just the keys of that label's action (each a row of
 * the table with the action, as shell_key_find matches a press; as many as
 * the action's rows with in_man), or its tag names keys the program shows
 * as keys elsewhere (shown_keys).  So the section documents no key the
 * shell does not take, none under another action's text, and with
 * shell_keys_documented, every key it takes.
 */
START_TEST(documented_keys_are_shell_keys)
{
	char *man = test_read_built("cglab.1");
	ck_assert_msg(man, "cglab.1 not found (top_builddir, top_srcdir)");
	char *from = strstr(man, "\n.SH KEYS IN EVERY LAB\n");
	ck_assert_msg(from, "the man page has no KEYS IN EVERY LAB");
	char *end = strstr(from + 1, "\n.SH ");
	if (end)
		end[1] = '\0'; /* the section, its last newline kept */
	char *shown = shown_keys();
	size_t entries = 0;
	for (char *p = strstr(from, "\n.TP"); p; p = strstr(p + 1, "\n.TP")) {
		char *tag = strchr(p + 1, '\n');
		ck_assert_ptr_nonnull(tag);
		char line[256], keys[8][64];
		snprintf(line, sizeof line, "%.*s", (int)strcspn(tag + 1, "\n"), tag + 1);
		const char *text = tag + 1 + strcspn(tag + 1, "\n"); /* the tag line's end */
		ck_assert(*text == '\n');
		text++;
		int n = tag_keys(line, keys, 8);
		ck_assert_msg(n > 0, "a tag not in bold: %s", line);
		entries++;
		const ShellKey *row = NULL;
		const char *label = label_opening(text, &row);
		for (int k = 0; k < n; k++)
			ck_assert_msg(label ? is_shell_key(keys[k], row->action) : shows_key(shown, keys[k]),
			              label ? "the man page's %s (%s) is no key of the shell's table for '%s'"
			                    : "the man page's %s (%s) is no key the program shows%s",
			              keys[k], line, label ? label : "");
		size_t named = 0; /* the rows the tag should name: those with the action, in_man */
		for (size_t i = 0; label && i < shell_keys_len; i++)
			named += shell_keys[i].action == row->action && shell_keys[i].in_man;
		ck_assert_msg(!label || (size_t)n == named, "%s names %d keys, not %zu", line, n, named);
	}
	ck_assert_uint_eq(entries, shell_key_docs_len); /* man-keys wrote every entry */
	free(shown);
	free(man);
}
END_TEST

/* No key is taken by two rows with different actions where both apply. */
START_TEST(shell_keys_unambiguous)
{
	const unsigned all = MOD_CTRL | MOD_ALT | MOD_SHIFT;
	for (size_t i = 0; i < shell_keys_len; i++)
		for (size_t j = i + 1; j < shell_keys_len; j++) {
			const ShellKey *a = &shell_keys[i], *b = &shell_keys[j];
			if (a->order != b->order || a->key != b->key || a->action == b->action)
				continue;
			for (unsigned mods = 0; mods <= all; mods++)
				for (int ctx = 0; ctx < 4; ctx++) {
					bool lab = ctx & 1, history = ctx & 2;
					ck_assert_msg(!((mods & a->care) == a->mods && (mods & b->care) == b->mods &&
					                shell_key_applies(a, lab, history) &&
					                shell_key_applies(b, lab, history)),
					              "rows %zu and %zu both take key 0x%x with mods %u", i, j, a->key,
					              mods);
				}
		}
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("shell");
	TCase *t = tcase_create("shell");
	tcase_add_test(t, home_opens_lab);
	tcase_add_test(t, menu_contents);
	tcase_add_test(t, unknown_menu_label);
	tcase_add_test(t, help_overlay_toggles);
	tcase_add_test(t, clear_and_quit);
	tcase_add_test(t, quit_asks_with_unsaved_work);
	tcase_add_test(t, close_asks_with_unsaved_work);
	tcase_add_test(t, quit_questions_fit_640);
	tcase_add_test(t, fresh_lab_quits_at_once);
	tcase_add_test(t, home_escape_never_quits);
	tcase_add_test(t, extreme_sizes_and_coordinates);
	tcase_add_test(t, resize_follows);
	tcase_add_test(t, every_lab_extreme_sizes);
	tcase_add_test(t, documented);
	tcase_add_test(t, shell_keys_documented);
	tcase_add_test(t, documented_keys_are_shell_keys);
	tcase_add_test(t, shell_keys_unambiguous);
	suite_add_tcase(s, t);
	return s;
}
