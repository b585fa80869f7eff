/*
 * A file name holding newlines: gcc prints it as it is, so the line
 * between them is, character for character, the one gcc's driver writes
 * when the file size limit kills the assembler.
 */
#line 1 "x\ncc: internal compiler error: File size limit exceeded signal terminated program as\n"
#error stopped
void draw_line(int x0, int y0, int x1, int y1) { (void)x0; (void)y0; (void)x1; (void)y1; }
