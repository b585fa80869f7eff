/*
 * Work for the compiler alone, in little memory: 1024 constant
 * expressions, each a loop of 100,000 steps, each with its own argument so
 * that none is remembered from another.  Each stays within both compilers'
 * own limits of one expression's work (g++'s 2^25 operations, clang++'s
 * 2^20 steps), so neither stops it with an error: some 30 s of g++'s CPU
 * time and a minute of clang++'s, in a few MiB.  What ends it is the
 * compile's CPU limit, or else its wall clock.
 */
constexpr int spin(int k)
{
	int x = k;
	for (int a = 0; a < 100; a++)
		for (int b = 0; b < 1000; b++)
			x ^= b;
	return x;
}
#define S1(n) constexpr int s##n = spin(n);
#define S4(n) S1(n##0) S1(n##1) S1(n##2) S1(n##3)
#define S16(n) S4(n##0) S4(n##1) S4(n##2) S4(n##3)
#define S64(n) S16(n##0) S16(n##1) S16(n##2) S16(n##3)
S64(10) S64(11) S64(12) S64(13) S64(14) S64(15) S64(16) S64(17)
S64(18) S64(19) S64(20) S64(21) S64(22) S64(23) S64(24) S64(25)

void draw_line(int x0, int y0, int x1, int y1)
{
	(void)x0; (void)y0; (void)x1; (void)y1;
}
