/* Turbo C's random(n) and glibc's random() in one program, and random(n) after randomize(). */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
	int i;
	srand(5);
	for (i = 0; i < 5; i++)
		printf("%ld ", (long)random(100));
	srandom(9);
	for (i = 0; i < 3; i++)
		printf("%ld ", random());
	randomize();
	for (i = 0; i < 3; i++)
		printf("%ld ", (long)random(32768));
	printf("%d\n", random(1) == 0);
	return 0;
}
