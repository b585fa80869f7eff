/*
 * The pure half of X resources and colours: values validated, the command
 * line winning, one warning per bad value; the colour map on a frame; the
 * interface scale from -scale, cglab.scale and Xft.dpi.
 */

#include <string.h>

#include "app/app.h"
#include "app/recolour.h"
#include "app/resources.h"
#include "ui/theme.h"
#include "testutil.h"

typedef struct {
	const char *const *pairs; /* resource, value, ..., NULL */
	char warnings[1024];
	int nwarnings;
} Fake;

static const char *lookup(void *ctx, const char *resource, const char *class_)
{
	(void)class_;
	const Fake *f = ctx;
	for (int i = 0; f->pairs[i]; i += 2)
		if (!strcmp(f->pairs[i], resource))
			return f->pairs[i + 1];
	return NULL;
}

static void warn(void *ctx, const char *message)
{
	Fake *f = ctx;
	size_t n = strlen(f->warnings);
	snprintf(f->warnings + n, sizeof f->warnings - n, "%s\n", message);
	f->nwarnings++;
}

static Options parsed(int argc, const char **argv)
{
	Options o;
	char err[256];
	ck_assert_msg(options_parse(argc, (char **)argv, &o, err, sizeof err), "%s", err);
	return o;
}

/*
 * The cases below are written alike on purpose, here and in the other
 * suites: each holds its own input and expected values, and make_suite
 * is check's usual listing of them.
 */

/* Good values fill what the command line left unset, and warn about nothing. */
START_TEST(values_apply)
{
	static const char *const pairs[] = {"lab", "circles", "fps", "30", "theme", "light",
	                                    "foreground", "red", "background", "#fff", NULL};
	Fake f = {pairs, "", 0};
	const char *argv[] = {"cglab"};
	Options o = parsed(1, argv);
	resources_apply(&o, lookup, &f, warn, &f);
	ck_assert_str_eq(o.lab, "circles");
	ck_assert_int_eq(o.fps, 30);
	ck_assert_str_eq(o.foreground, "red");
	ck_assert_str_eq(o.background, "#fff");
	ck_assert(o.light);
	ck_assert_int_eq(f.nwarnings, 0);
}
END_TEST

/* The command line wins: --lab, --fps, -fg, -bg. */
START_TEST(command_line_wins)
{
	static const char *const pairs[] = {"lab", "circles", "fps", "30", "foreground", "red",
	                                    "background", "blue", "theme", "light", NULL};
	Fake f = {pairs, "", 0};
	const char *argv[] = {"cglab", "--lab",  "fill",  "--fps", "50",     "-fg",
	                      "green", "-bg",    "black", "--theme", "dark"};
	Options o = parsed(11, argv);
	resources_apply(&o, lookup, &f, warn, &f);
	ck_assert_str_eq(o.lab, "fill");
	ck_assert_int_eq(o.fps, 50);
	ck_assert_str_eq(o.foreground, "green");
	ck_assert_str_eq(o.background, "black");
	ck_assert(!o.light);
}
END_TEST

/* Each bad value: one warning naming NAME.resource, and the default kept. */
START_TEST(bad_values_warn_once)
{
	static const char *const pairs[] = {"lab", "nolab", "fps", "0", "theme", "neon", NULL};
	Fake f = {pairs, "", 0};
	const char *argv[] = {"cglab", "-name", "demo"};
	Options o = parsed(3, argv);
	resources_apply(&o, lookup, &f, warn, &f);
	ck_assert_ptr_null(o.lab);
	ck_assert_int_eq(o.fps, DEFAULT_FPS);
	ck_assert_int_eq(f.nwarnings, 3);
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource demo.lab: bad value 'nolab'"));
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource demo.fps: bad value '0'"));
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource demo.theme: bad value 'neon'"));
	ck_assert_str_eq(resource_name(&o), "demo");
}
END_TEST

/*
 * Xt's shell resources: title, iconic and reverseVideo (the light theme, as
 * -rv), Booleans in any of Xt's words and cases; the command line's -title,
 * -iconic, -rv, +rv and --theme win, and so does the theme resource over
 * reverseVideo.
 */
START_TEST(shell_resources)
{
	static const char *const on[] = {"title", "Lab one", "iconic", "On", "reverseVideo", "YES", NULL};
	static const char *const off[] = {"iconic", "0", "reverseVideo", "false", NULL};
	static const char *const both[] = {"theme", "dark", "reverseVideo", "true", NULL};
	const char *bare[] = {"cglab"};
	Fake f = {on, "", 0};
	Options o = parsed(1, bare);
	resources_apply(&o, lookup, &f, warn, &f);
	ck_assert_str_eq(o.title, "Lab one");
	ck_assert(o.iconic);
	ck_assert(o.light);
	ck_assert_int_eq(f.nwarnings, 0);

	Fake g = {off, "", 0};
	o = parsed(1, bare);
	resources_apply(&o, lookup, &g, warn, &g);
	ck_assert_ptr_null(o.title);
	ck_assert(!o.iconic && !o.light);
	ck_assert_int_eq(g.nwarnings, 0);

	Fake h = {both, "", 0};
	o = parsed(1, bare);
	resources_apply(&o, lookup, &h, warn, &h);
	ck_assert(!o.light);

	const char *given[] = {"cglab", "-title", "Mine", "+rv"};
	Fake k = {on, "", 0};
	o = parsed(4, given);
	resources_apply(&o, lookup, &k, warn, &k);
	ck_assert_str_eq(o.title, "Mine");
	ck_assert(!o.light);
	ck_assert(o.iconic);

	const char *iconic[] = {"cglab", "-iconic"};
	Fake m = {off, "", 0};
	o = parsed(2, iconic);
	resources_apply(&o, lookup, &m, warn, &m);
	ck_assert(o.iconic);
}
END_TEST

/* A Boolean that is not one of Xt's words: one warning each, false kept. */
START_TEST(bad_booleans_warn_once)
{
	static const char *const pairs[] = {"iconic", "sometimes", "reverseVideo", "2", NULL};
	Fake f = {pairs, "", 0};
	const char *argv[] = {"cglab"};
	Options o = parsed(1, argv);
	resources_apply(&o, lookup, &f, warn, &f);
	ck_assert(!o.iconic && !o.light);
	ck_assert_int_eq(f.nwarnings, 2);
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource cglab.iconic: bad value 'sometimes' "
	                                         "(expected true or false"));
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource cglab.reverseVideo: bad value '2'"));
}
END_TEST

/* -xrm lines are kept in order; the X options are refused with --render. */
START_TEST(xrm_options_parse)
{
	const char *argv[] = {"cglab", "-xrm", "cglab.lab: fill", "-xrm", "*fps: 5"};
	Options o = parsed(5, argv);
	ck_assert_int_eq(o.nxrm, 2);
	ck_assert_str_eq(o.xrm[0], "cglab.lab: fill");
	ck_assert_str_eq(o.xrm[1], "*fps: 5");
	char err[256];
	const char *render[] = {"cglab", "--render", "lines", "-o", "x.png", "-xrm", "a: b"};
	ck_assert(!options_parse(7, (char **)render, &o, err, sizeof err));
	ck_assert_ptr_nonnull(strstr(err, "contradict each other: --render uses no display"));
	const char *many[40] = {"cglab"};
	for (int i = 0; i < 17; i++) {
		many[1 + 2 * i] = "-xrm";
		many[2 + 2 * i] = "a: b";
	}
	ck_assert(!options_parse(35, (char **)many, &o, err, sizeof err));
	ck_assert_ptr_nonnull(strstr(err, "too many -xrm"));
}
END_TEST

/* The colour map changes exactly the listed colours, in every row of a strided view. */
START_TEST(recolour_maps_listed_colours)
{
	Canvas c, v;
	canvas_new(&c, 8, 4);
	for (int i = 0; i < 32; i++)
		c.pixels[i] = (uint32_t)(i % 3);
	canvas_sub(&c, (Rect){2, 1, 6, 3}, &v);
	Recolour r = {0};
	ck_assert(recolour_add(&r, 1, 0xabcdef));
	ck_assert(recolour_add(&r, 2, 1));
	recolour_apply(&r, &v);
	for (int y = 0; y < 4; y++)
		for (int x = 0; x < 8; x++) {
			uint32_t was = (uint32_t)((y * 8 + x) % 3), now = c.pixels[y * 8 + x];
			bool inside = x >= 2 && x < 6 && y >= 1 && y < 3;
			uint32_t want = !inside ? was : was == 1 ? 0xabcdef : was == 2 ? 1 : was;
			ck_assert_msg(now == want, "(%d,%d) is %x, expected %x", x, y, now, want);
		}
	canvas_free(&c);
}
END_TEST

/* Draws lab (light or dark) at 320x240 into c. */
static App *draw_lab(const Lab *lab, bool light, Canvas *c)
{
	App *a = app_new(320, 240);
	app_open(a, lab);
	app_set_light(a, light);
	canvas_new(c, 320, 240);
	app_draw(a, c);
	return a;
}

/* The print theme: every background pixel of the dark picture is white paper, none stays dark. */
START_TEST(light_theme_is_on_white)
{
	for (size_t l = 0; l < lab_count(); l++) {
		Canvas dark, light;
		App *a = draw_lab(lab_at(l), false, &dark), *b = draw_lab(lab_at(l), true, &light);
		long bg = 0, left = 0;
		for (int i = 0; i < 320 * 240; i++) {
			if (dark.pixels[i] == THEME_BG) {
				bg++;
				ck_assert_msg(light.pixels[i] == 0xffffff, "%s: pixel %d is %06x on paper",
				              lab_at(l)->name, i, light.pixels[i]);
			}
			left += light.pixels[i] == THEME_BG || light.pixels[i] == THEME_TEXT;
		}
		ck_assert_msg(bg > 0, "%s has no background", lab_at(l)->name);
		ck_assert_msg(left == 0, "%s: %ld dark-theme pixels left", lab_at(l)->name, left);
		canvas_free(&dark);
		canvas_free(&light);
		app_free(a);
		app_free(b);
	}
}
END_TEST

/* The menu's Light theme toggles the theme, shows its mark, and lasts across labs (Ctrl+T too). */
START_TEST(light_theme_menu_item)
{
	App *a = app_new(320, 240);
	app_open(a, &lab_lines);
	app_event(a, &(Event){.type = EV_MENU, .id = app_menu_find(a, "Light theme")});
	ck_assert(app_light(a));
	app_event(a, &(Event){.type = EV_KEY, .key = KEY_F(4)});
	ck_assert(app_light(a));
	size_t n;
	const MenuEntry *e = app_menu(a, &n);
	ck_assert(e[app_menu_find(a, "Light theme")].checked);
	app_event(a, &(Event){.type = EV_KEY, .key = 't', .mods = MOD_CTRL});
	ck_assert(!app_light(a));
	app_free(a);
}
END_TEST

/* -scale beats cglab.scale, which beats Xft.dpi; without any, 1. */
START_TEST(scale_precedence)
{
	static const char *const none[] = {NULL};
	static const char *const three[] = {"scale", "3", NULL};
	const char *plain[] = {"cglab"}, *two[] = {"cglab", "-scale", "2"};
	Fake f = {none, "", 0};
	Options o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, NULL, warn, &f);
	ck_assert_int_eq(o.scale, 1);
	o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, "192", warn, &f);
	ck_assert_int_eq(o.scale, 2);
	f.pairs = three;
	o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, "192", warn, &f);
	ck_assert_int_eq(o.scale, 3);
	o = parsed(3, two);
	resources_apply_scale(&o, lookup, &f, "384", warn, &f);
	ck_assert_int_eq(o.scale, 2);
	ck_assert_int_eq(f.nwarnings, 0);
}
END_TEST

/* A bad cglab.scale or Xft.dpi: one warning naming it, then the default. */
START_TEST(bad_scale_warns_once)
{
	static const char *const bad[] = {"scale", "big", NULL};
	static const char *const zero[] = {"scale", "0", NULL};
	static const char *const none[] = {NULL};
	const char *plain[] = {"cglab"};
	Fake f = {bad, "", 0};
	Options o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, NULL, warn, &f);
	ck_assert_int_eq(o.scale, 1);
	ck_assert_int_eq(f.nwarnings, 1);
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource cglab.scale: bad value 'big'"));
	f = (Fake){zero, "", 0};
	o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, "192", warn, &f);
	ck_assert_int_eq(o.scale, 2); /* the default: Xft.dpi's */
	ck_assert_int_eq(f.nwarnings, 1);
	f = (Fake){none, "", 0};
	o = parsed(1, plain);
	resources_apply_scale(&o, lookup, &f, "lots", warn, &f);
	ck_assert_int_eq(o.scale, 1);
	ck_assert_int_eq(f.nwarnings, 1);
	ck_assert_ptr_nonnull(strstr(f.warnings, "resource Xft.dpi: bad value 'lots'"));
}
END_TEST

Suite *make_suite(void)
{
	Suite *s = suite_create("resources");
	TCase *t = tcase_create("resources");
	tcase_add_test(t, values_apply);
	tcase_add_test(t, command_line_wins);
	tcase_add_test(t, bad_values_warn_once);
	tcase_add_test(t, shell_resources);
	tcase_add_test(t, bad_booleans_warn_once);
	tcase_add_test(t, xrm_options_parse);
	tcase_add_test(t, recolour_maps_listed_colours);
	tcase_add_test(t, light_theme_is_on_white);
	tcase_add_test(t, light_theme_menu_item);
	tcase_add_test(t, scale_precedence);
	tcase_add_test(t, bad_scale_warns_once);
	suite_add_tcase(s, t);
	return s;
}
