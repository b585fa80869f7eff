/* libFuzzer target: the PPM reader. */

#include "cglab/ppm.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	Canvas c;
	if (ppm_decode(data, size, &c) == PPM_OK) {
		/* A decoded image is fully addressable. */
		volatile uint32_t sum = 0;
		for (int i = 0; i < c.width * c.height; i++)
			sum += c.pixels[i];
		canvas_free(&c);
	}
	return 0;
}
