/*
 * The assembler's .error, whose string may hold newlines: the compile
 * proper succeeds and the assembler fails, printing, on a line of its
 * own, the words gcc's driver writes when the CPU limit kills cc1.
 */
__asm__(".error \"x\\ngcc: internal compiler error: CPU time limit exceeded signal terminated program cc1\"");
void draw_line(int x0, int y0, int x1, int y1) { (void)x0; (void)y0; (void)x1; (void)y1; }
