/* The same with GNU's line marker, `# LINE "FILE"`, which cpp itself writes. */
# 1 "x"
#error File size limit exceeded
void draw_line(int x0, int y0, int x1, int y1) { (void)x0; (void)y0; (void)x1; (void)y1; }
