#ifndef CGLAB_HEADLESS_EXERCISE_H
#define CGLAB_HEADLESS_EXERCISE_H

#include <stdbool.h>

/*
 * The headless exercise frontend (cglab/exercise.h holds the rules):
 *   cglab --exercise ALGO --seed N --task          the task in one sentence
 *                                                   and its --trace command
 *   cglab --exercise ALGO --seed N --key           the answer table, the CSV
 *                                                   of --trace --format csv
 *   cglab --exercise ALGO --seed N --answers FILE  marks a student's table
 *   cglab --exercise help                          the algorithms
 *   cglab --exercise ALGO --seed N [WINDOW-OPTION...]  the window, its lab
 *                                                   posing the task
 * The marks go to standard output, one line for each row that is not
 * plainly right ("FILE:LINE: row k = K: ...") and a summary line; the
 * exit status is 0 when every row is right, 1 when some are wrong, 2 when
 * a row is malformed or missing (or the file cannot be read, or the
 * usage is bad).
 */

/*
 * Without --task, --key, --answers or --picture, cglab --exercise ALGO
 * --seed N opens the window on that task: exercise_run then sets
 * window->open, algo and seed and returns 0, and the caller opens the
 * window with the arguments exercise_run did not take (window options,
 * -geometry 640x480, --record FILE): it copies them, in order, to
 * window->argv[1] on and sets window->argc to their number plus one, a
 * command line for options_parse (the caller gives window->argv, room
 * for argc + 1 pointers, and its [0]).
 */
typedef struct {
	bool open;
	int algo; /* an ExerciseAlgo */
	int seed;
	int argc;
	char **argv;
} ExerciseWindow;

/* exercise_run returns the exit status (0 with window->open: see above). */
int exercise_run(int argc, char **argv, ExerciseWindow *window);

#endif
