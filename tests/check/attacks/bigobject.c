/* A 24 MiB initialised array: an object file over the compile's 16 MiB file size limit. */
char big[24 << 20] = {1};
void draw_line(int x0, int y0, int x1, int y1) { big[0] = (char)(x0 + y0 + x1 + y1); }
