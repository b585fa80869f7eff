#include "check/kinds.h"

/*
 * The one list of the kinds: cglab --check finds a kind here and its help
 * lists them in this order; fuzz/fuzz_check.c picks its kind from it, and
 * the fuzz seeds' first byte indexes it (tests/test_check_corpus.c).
 */
const CheckKind *const check_kinds[] = {
	&check_line_kind, &check_circle_kind, &check_ellipse_kind, &check_flood_kind,
	&check_boundary_kind, &check_scanline_kind, &check_clip_kind, &check_transform_kind,
	&check_bezier_kind,
};

const int check_nkinds = (int)(sizeof check_kinds / sizeof check_kinds[0]);
