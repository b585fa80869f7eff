#include <string.h>

#include "cglab/fill_order.h"

/* The derivations, and the manual's repeated call, are in fill_order.h. */
const FillOrderInfo fill_orders[FILL_ORDERS] = {
	[FILL_ORDER_FLOOD] = {"manual-flood", "FloodFill4",
	                      "FloodFill4, then cglab's diagonals", "FloodFill4 order with the diagonals last",
	                      "right, left, down, up",
	                      "right-down, left-down, right-up, left-up",
	                      {1, -1, 0, 0, 1, -1, 1, -1}, {0, 0, 1, -1, 1, 1, -1, -1}},
	[FILL_ORDER_BOUNDARY] = {"manual-boundary", "boundaryFill4",
	                         "boundaryFill8, its repeated call left out", "boundaryFill8 order",
	                         "right, down, left, up", "left-up, left-down, right-up, right-down",
	                         {1, 0, -1, 0, -1, -1, 1, 1}, {0, 1, 0, -1, -1, 1, -1, 1}},
};

bool fill_order_lookup(const char *word, FillOrder *out)
{
	for (int o = 0; o < FILL_ORDERS; o++)
		if (!strcmp(word, fill_orders[o].word)) {
			*out = (FillOrder)o;
			return true;
		}
	return false;
}
