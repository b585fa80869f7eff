#ifndef CGLAB_REPLAY_H
#define CGLAB_REPLAY_H

/*
 * Replays a parsed script into the shell exactly as the X frontend would
 * deliver the same input: a press, release or click at a new position is
 * preceded by a motion there (the pointer travels before it clicks), and a
 * click is a press then a release.
 */

#include "app/app.h"
#include "app/script.h"
#include "app/script_file.h"

/*
 * replay_script feeds every step; it stops at the first step that cannot be
 * carried out (a menu label absent from the menu at that point, or a click
 * the lab refused: a vertex past its limit) and writes "LINE: message" into
 * err.
 */
bool replay_script(App *a, const Script *s, char *err, size_t errlen);

/*
 * replay_script_file replays an opened script file as script_file_replay
 * reads it, no step kept, with "PATH:LINE: message" in err; the steps before
 * one that cannot be carried out (SCRIPT_ERR_BAD) have had their effect.
 */
ScriptStatus replay_script_file(App *a, ScriptFile *sf, char *err, size_t errlen);

#endif
