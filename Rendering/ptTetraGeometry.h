/**
 * @file ptTetraGeometry.h
 * @brief Per-tetrahedron data of the `exact` method: face planes and scalar gradient.
 *
 * The exact method integrates every pixel's own ray through every cell it
 * crosses. For that each fragment needs its tetrahedron's four face planes
 * (to find where its ray enters the cell) and the linear scalar field inside
 * it (s(x) = g . x + s0, exact for the barycentric interpolation). They
 * depend only on the mesh, so they are computed once per mesh.
 */
#ifndef ptTetraGeometry_h
#define ptTetraGeometry_h

#include "ptTetraClassification.h" // For TetraFaceVertices
#include "vtkPTRenderingModule.h"   // For export macro

namespace pt
{

struct TetraGeometry
{
  /// Plane k: unit outward normal (x, y, z) and offset w, n . x + w = 0 on
  /// face k (opposite vertex k), negative inside.
  float Planes[4][4];
  /// Scalar field: s(x) = Gradient . x + Gradient[3].
  float Gradient[4];
};

/**
 * Compute the planes and gradient of tetrahedron p with vertex scalars s.
 * Coordinates should be relative to a nearby origin (the mapper uses the
 * mesh's centre) so that single precision keeps thin cells exact enough.
 * Returns false for a flat tetrahedron: zero volume, or a vertex within 8
 * float steps (8 FLT_EPSILON of the cell's size) of its opposite face, where
 * the planes rounded to float no longer bound the cell.
 */
VTKPTRENDERING_EXPORT bool ComputeTetraGeometry(
  const double p[4][3], const double s[4], TetraGeometry& out);

} // namespace pt

#endif
