/*
 * Work for the compiler alone, in little memory: 256 constant expressions,
 * each a loop of a million steps (under g++'s limit of 2^25 operations
 * an expression), each with its own argument so that none is remembered
 * from another.  A minute or more of CPU time, in a few MiB: what ends
 * it is the compile's CPU limit, or else its wall clock.
 */
constexpr int spin(int k)
{
	int x = k;
	for (int a = 0; a < 1000; a++)
		for (int b = 0; b < 1000; b++)
			x ^= b;
	return x;
}
#define S1(n) constexpr int s##n = spin(n);
#define S4(n) S1(n##0) S1(n##1) S1(n##2) S1(n##3)
#define S16(n) S4(n##0) S4(n##1) S4(n##2) S4(n##3)
#define S64(n) S16(n##0) S16(n##1) S16(n##2) S16(n##3)
S64(1) S64(2) S64(3) S64(4)

void draw_line(int x0, int y0, int x1, int y1)
{
	(void)x0; (void)y0; (void)x1; (void)y1;
}
