/*
 * The one replay of the fuzz targets that run event scripts (fuzz_script.c,
 * fuzz_events.c): the script replayed in a lab, the app drawn, and what its
 * saves and exports wrote removed.
 */
#ifndef CGLAB_FUZZ_REPLAY_H
#define CGLAB_FUZZ_REPLAY_H

#include "app/replay.h"

/*
 * fuzz_replay_init points the labs' saves and exports (XDG_PICTURES_DIR)
 * at a directory of its own, removed at exit; a target calls it from
 * LLVMFuzzerInitialize.  Aborts if it cannot.
 */
void fuzz_replay_init(void);

/*
 * fuzz_replay replays s in a w x h app showing lab (the home screen when
 * NULL) and draws the app at the size it ends with, unless that exceeds
 * 2^20 pixels (a script's resize may ask for far more); then empties the
 * pictures directory.
 */
void fuzz_replay(const Lab *lab, int w, int h, const Script *s);

#endif
