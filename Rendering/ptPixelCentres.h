/**
 * @file ptPixelCentres.h
 * @brief Whether a projected cell can light a pixel at all: the cull of
 * cells that cover no pixel centre (issue 11, item 4).
 *
 * A rasterizer lights a pixel only when the pixel's centre lies inside the
 * primitive (single-sampled targets, which both methods draw into: see
 * ptRenderTarget), and every primitive either method draws for a cell lies
 * within the convex hull of the cell's projected vertices: the classic
 * method's triangles fan around the thick vertex, which projects inside the
 * hull; the exact method's fragments integrate their own pixel ray through
 * the cell, which misses the cell when the pixel centre lies outside its
 * projection. A cell whose projected bounding box contains no pixel centre
 * of the render target therefore cannot change the image, and is skipped
 * before it is classified and decomposed. Graded meshes (fTetWild's,
 * gmsh's) have many such sub-pixel cells.
 *
 * The box is grown by a margin before the test, so that what the GPU does
 * in single precision and on its sub-pixel grid (vertices snapped by at most
 * 1/32 pixel with the 4 sub-pixel bits OpenGL requires, 1/512 on llvmpipe)
 * never lights a centre the test missed. The test holds only for cells
 * wholly in front of the near plane: a cell reaching across it (or behind
 * the eye) has no bounded projection, and its caller must not cull it.
 */
#ifndef ptPixelCentres_h
#define ptPixelCentres_h

#include "vtkPTRenderingModule.h" // For export macro

namespace pt
{

/// The margin (pixels) both methods grow a cell's box by: twice the worst
/// snapping of a 4-bit sub-pixel grid.
constexpr double PixelCentreMargin = 1.0 / 16.0;

/**
 * Whether the bounding box of the n points, in the pixel coordinates of a
 * width x height render target (pixel (i, j) has its centre at
 * (i + 0.5, j + 0.5); the viewport's origin already subtracted), grown by
 * margin on every side, contains a pixel centre of the target. Points that
 * are not finite make it true (nothing is culled that is not understood).
 */
VTKPTRENDERING_EXPORT bool BoxCoversPixelCentre(
  const double points[][2], int n, int width, int height, double margin = PixelCentreMargin);

} // namespace pt

#endif
