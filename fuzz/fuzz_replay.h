/*
 * The one replay of the fuzz targets that run event scripts (fuzz_script.c,
 * fuzz_events.c): the script replayed in a lab, the app drawn, and the
 * files its saves wrote removed.
 */
#ifndef CGLAB_FUZZ_REPLAY_H
#define CGLAB_FUZZ_REPLAY_H

#include "app/replay.h"

/*
 * A target that calls fuzz_replay gets its libFuzzer LLVMFuzzerInitialize
 * from fuzz_replay.c: it points the labs' saves (Ctrl+S, Ctrl+Shift+S,
 * Ctrl+P: XDG_PICTURES_DIR) at a directory of its own, removed at exit,
 * and aborts if it cannot.  Ctrl+E's export is written in the working
 * directory (fuzz-build/ under make fuzz), where libFuzzer leaves a crash's
 * input too, so that one is not moved.
 */
int LLVMFuzzerInitialize(int *argc, char ***argv);

/*
 * fuzz_replay replays s in a w x h app showing lab (the home screen when
 * NULL) and draws the app at the size it ends with, unless that exceeds
 * 2^20 pixels (a script's resize may ask for far more); then empties the
 * saves' directory.
 */
void fuzz_replay(const Lab *lab, int w, int h, const Script *s);

#endif
