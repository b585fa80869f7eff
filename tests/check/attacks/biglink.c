/*
 * A 64 MiB executable from a 1 KiB object: a section of no bytes in the
 * object (@nobits) whose name puts it in the linker's .data, which holds
 * file bytes, so that ld writes its 64 MiB of zeros, past the compile's
 * 16 MiB file size limit, at link time (under gcc: ld run by collect2).
 */
__asm__(".section .data.cglab_biglink,\"aw\",@nobits\n\t.zero 64 << 20\n\t.previous");
void draw_line(int x0, int y0, int x1, int y1) { (void)(x0 + y0 + x1 + y1); }
