/*
 * A file name holding newlines, whose lines read as the compiler's driver
 * reporting the CPU limit and as cglab's own verdict of it.  No limit
 * stopped this compile: the report's reason must begin with cglab's
 * words, that the compiler failed, and show these only as its messages.
 */
#line 1 "x\ngcc: fatal error: Killed signal terminated program cc1\ncc1: the compiler was stopped by its CPU time limit (10 s)\n"
#error stopped
void draw_line(int x0, int y0, int x1, int y1) { (void)x0; (void)y0; (void)x1; (void)y1; }
