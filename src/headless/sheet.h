#ifndef CGLAB_HEADLESS_SHEET_H
#define CGLAB_HEADLESS_SHEET_H

/*
 * Printable exercise sheets (cglab/exercise.h's tasks on page.h's pages):
 *   cglab --exercise-sheet ALGO --seeds A-B [--answers] -o FILE.pdf
 * One page a seed from A to B (a class's roll numbers): the task's
 * statement, a line for the student's name, and its trace table blank but
 * for each row's first cell; with --answers the key instead, the task's
 * rules (the --trace notes) and its whole table, cell for cell the rows of
 * --exercise ALGO --seed N --key.  FILE is written by -o's rules
 * (outfile.h).  Exit status 0, 1 when the file cannot be written (said
 * on stderr), 2 for bad usage.
 */

int exercise_sheet_run(int argc, char **argv);

#endif
