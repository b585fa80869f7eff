/*
 * Turbo C's random(num) and randomize() (graphics.h explains the macro
 * that tells random(num) from glibc's random()).  Part of the graphics
 * library and, appended to src/check/recordcon.c, of the recording library
 * that `cglab --check` compiles in its sandbox: so it includes graphics.h
 * by a name both builds resolve (this folder, or the installed headers).
 */

#include <stdlib.h>
#include <time.h>

#include "graphics.h"

#undef random

long cglab_random(long num)
{
	if (num <= 0)
		return random();
	/* rand() % num, as Turbo C's macro; num above RAND_MAX takes two draws. */
	if (num <= (long)RAND_MAX)
		return rand() % num;
	unsigned long wide = (unsigned long)rand() * ((unsigned long)RAND_MAX + 1) + (unsigned long)rand();
	return (long)(wide % (unsigned long)num);
}

void randomize(void)
{
	srand((unsigned)time(NULL));
}
