#ifndef CGLAB_RASTER_STATE_H
#define CGLAB_RASTER_STATE_H

/*
 * The rasterization state of OpenGL 1.x that raster.h's rasterizer obeys
 * (its rules are stated there), apart from the rasterizer: what imm.h and
 * pipeline.h keep and take, so that their users do not see the rasterizer.
 */

#include <stdbool.h>
#include <stdint.h>

typedef enum { RASTER_FLAT, RASTER_SMOOTH } RasterShade;
typedef enum { RASTER_FILL, RASTER_LINE, RASTER_POINT } RasterPolygonMode;

enum { RASTER_MAX_SIZE = 16, RASTER_MAX_FACTOR = 256 };

typedef struct {
	RasterShade shade;
	int point_size;          /* 1..RASTER_MAX_SIZE */
	int line_width;          /* 1..RASTER_MAX_SIZE */
	bool line_stipple;       /* GL_LINE_STIPPLE enabled */
	int stipple_factor;      /* 1..RASTER_MAX_FACTOR */
	uint16_t stipple_pattern;
	bool polygon_stipple;    /* GL_POLYGON_STIPPLE enabled */
	uint32_t polygon_pattern[32];
	RasterPolygonMode polygon_mode;
	bool line_smooth;        /* GL_LINE_SMOOTH enabled */
} RasterState;

/* raster_defaults is OpenGL's initial state: flat, size 1, width 1, nothing enabled, FILL. */
void raster_defaults(RasterState *s);

/* raster_state_clamp brings every number of s into its range. */
void raster_state_clamp(RasterState *s);

#endif
