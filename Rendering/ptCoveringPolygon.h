/**
 * @file ptCoveringPolygon.h
 * @brief What the `exact` method rasterizes for a tetrahedron: its projection, grown a little.
 *
 * A tetrahedron in front of the eye projects to the convex hull of its four
 * projected vertices: a triangle or a quadrilateral (the paper's classes,
 * section 2.2). The `exact` method needs one fragment of each cell for every
 * pixel whose centre lies in that projection; the fragment then intersects
 * its own pixel ray with the cell (glsl/ptExactFS.glsl), so covering a few
 * pixels too many costs time but never accuracy: their rays miss the cell
 * and the fragments are discarded.
 *
 * Rasterizing the exact hull is not enough: the rasterizer snaps vertices
 * to its sub-pixel grid (1/256 pixel on llvmpipe, typical of GPUs), and a
 * thin cell seen face on can have its whole thickness within that distance
 * of its silhouette, so a pixel centre inside the true projection but
 * outside the snapped one loses the whole cell. Growing the hull outward by
 * a margin well above the snapping error (every edge moved out by the
 * margin, corners mitred, long mitres of sharp corners shortened, which
 * keeps the grown polygon a superset) makes the coverage conservative.
 */
#ifndef ptCoveringPolygon_h
#define ptCoveringPolygon_h

#include "vtkPTRenderingModule.h" // For export macro

namespace pt
{

/**
 * The convex hull of the four points (pixel coordinates), each edge moved
 * outward by margin, counter-clockwise, in out. Returns the number of
 * vertices, 3 or 4. A hull of no area (the points on one line or one point)
 * becomes the rectangle around its longest extent grown by margin on every
 * side. Corners sharper than the mitre limit move at most
 * mitreLimit * margin from the hull's vertex.
 */
VTKPTRENDERING_EXPORT int CoveringPolygon(
  const double points[4][2], double margin, double out[4][2], double mitreLimit = 16.0);

/**
 * A triangle holding the convex counter-clockwise quadrilateral quad, in
 * out (counter-clockwise), for rasterizers whose cost goes with the
 * primitives and the blocks of pixels each touches (llvmpipe shades every
 * 4x4 block a primitive touches whole): the quad's two triangles shade
 * the blocks along their shared diagonal twice, one triangle once. At
 * each vertex A of the quad, with neighbours B and D and opposite vertex
 * C = A + u (B - A) + v (D - A) (u, v >= 0, u + v >= 1 since the quad is
 * convex), the triangle A, A + t (B - A), A + t (D - A) with t = u + v
 * holds the quad (C lies on its third side); out is the smallest of the
 * four, at most twice the quad's area for a parallelogram. False, out
 * untouched, when no vertex gives one (a quad of no area).
 */
VTKPTRENDERING_EXPORT bool CoveringTriangle(const double quad[4][2], double out[3][2]);

/// Whether p lies inside or on the convex counter-clockwise polygon of n vertices.
VTKPTRENDERING_EXPORT bool InsideConvexPolygon(const double polygon[][2], int n, const double p[2]);

} // namespace pt

#endif
