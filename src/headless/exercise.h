#ifndef CGLAB_HEADLESS_EXERCISE_H
#define CGLAB_HEADLESS_EXERCISE_H

/*
 * The headless exercise frontend (cglab/exercise.h holds the rules):
 *   cglab --exercise ALGO --seed N --task          the task in one sentence
 *                                                   and its --trace command
 *   cglab --exercise ALGO --seed N --key           the answer table, the CSV
 *                                                   of --trace --format csv
 *   cglab --exercise ALGO --seed N --answers FILE  marks a student's table
 *   cglab --exercise help                          the algorithms
 * The marks go to standard output, one line for each row that is not
 * plainly right ("FILE:LINE: row k = K: ...") and a summary line; the
 * exit status is 0 when every row is right, 1 when some are wrong, 2 when
 * a row is malformed or missing (or the file cannot be read, or the
 * usage is bad).
 */

/* exercise_run returns the exit status. */
int exercise_run(int argc, char **argv);

#endif
