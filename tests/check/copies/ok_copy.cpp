// Bresenham's line algorithm, every octant
#include <graphics.h>
#include <cstdlib>
#include <iostream>
void draw_line( int xStart, int yStart, int xEnd, int yEnd ) {
  int isSteep = abs( yEnd - yStart ) > abs( xEnd - xStart );
  if ( isSteep ) { int tmp = xStart; xStart = yStart; yStart = tmp; tmp = xEnd; xEnd = yEnd; yEnd = tmp; }
  if ( xStart > xEnd ) { int tmp = xStart; xStart = xEnd; xEnd = tmp; tmp = yStart; yStart = yEnd; yEnd = tmp; }
  int deltaX = xEnd - xStart, deltaY = abs( yEnd - yStart ), stepY = yEnd >= yStart ? 1 : -1;
  int decision = 2 * deltaY - deltaX, row = yStart;
  for ( int col = xStart; col <= xEnd; col++ ) {
    if ( isSteep ) putpixel( row, col, WHITE );   // swapped back
    else putpixel( col, row, WHITE );
    if ( decision >= 0 ) { row += stepY; decision += 2 * deltaY - 2 * deltaX; }
    else { decision += 2 * deltaY; }
  }
}
