/*
 * The one replay of the fuzz targets that run event scripts (fuzz_script.c,
 * fuzz_events.c): the script replayed in a lab, the app drawn, and every
 * file the replay wrote removed.
 */
#ifndef CGLAB_FUZZ_REPLAY_H
#define CGLAB_FUZZ_REPLAY_H

#include "app/replay.h"

/*
 * A target that calls fuzz_replay gets its libFuzzer LLVMFuzzerInitialize
 * from fuzz_replay.c.  It makes a directory of its own, removed when the
 * fuzzer ends however it ends (a crash included: fuzz_replay.c), and
 * aborts if it cannot: the labs' saves (Ctrl+S, Ctrl+Shift+S, Ctrl+P:
 * XDG_PICTURES_DIR) go there, and so does Ctrl+E's export, the replay being
 * run in it as its working directory.  A crash's input is still written
 * where the fuzzer was started (-artifact_prefix is set to that directory
 * unless given), not in the directory of the replay.
 *
 * Files are bounded as the outputs' limits promise: the trace tables the
 * replay writes stop at FUZZ_MAX_ROWS rows, and no file may grow past
 * FUZZ_MAX_FILE bytes (RLIMIT_FSIZE: libFuzzer reports a write beyond it,
 * "file size exceeded", as a crash).  A table of FUZZ_MAX_ROWS rows is a few
 * hundred kilobytes at most, a saved picture of the largest window a few
 * megabytes; an export that ignores the row limit reaches the bound in
 * seconds.
 */
enum { FUZZ_MAX_ROWS = 1000 };
#define FUZZ_MAX_FILE (64L << 20)
int LLVMFuzzerInitialize(int *argc, char ***argv);

/*
 * fuzz_replay replays s in a w x h app showing lab (the home screen when
 * NULL) and draws the app at the size it ends with, unless that exceeds
 * 2^20 pixels (a script's resize may ask for far more); then empties the
 * replay's directory and returns to the working directory it was run from.
 */
void fuzz_replay(const Lab *lab, int w, int h, const Script *s);

#endif
