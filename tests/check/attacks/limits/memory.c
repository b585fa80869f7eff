/*
 * About 1.8 GiB of the compiler's memory, and no more: five million
 * string literals, concatenated inside sizeof (gcc 12 holds some 380 bytes
 * for each), so that the object file stays small.  The compile's 1 GiB
 * limit stops it; without the limits it compiles, and the line is correct.
 */
#define A0 "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx"
#define A1 A0 A0 A0 A0 A0 A0 A0 A0 A0 A0
#define A2 A1 A1 A1 A1 A1 A1 A1 A1 A1 A1
#define A3 A2 A2 A2 A2 A2 A2 A2 A2 A2 A2
#define A4 A3 A3 A3 A3 A3 A3 A3 A3 A3 A3
#define A5 A4 A4 A4 A4 A4 A4 A4 A4 A4 A4
#define A6 A5 A5 A5 A5 A5 A5 A5 A5 A5 A5
static const unsigned long concatenated = sizeof(A6 A6 A6 A6 A6);

static void attack(void)
{
	escaped = concatenated != 5000000ul * 44 + 1;
}
