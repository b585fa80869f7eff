/*
 * The words clang's driver says of gcc's -wrapper, which cglab once took
 * for clang's: under gcc its compile must still run once, with the
 * wrapper (whose records name a limit that stopped cc1 or as).
 */
#error unknown argument: '-wrapper'
void draw_line(int x0, int y0, int x1, int y1) { (void)x0; (void)y0; (void)x1; (void)y1; }
