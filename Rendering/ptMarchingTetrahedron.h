/**
 * @file ptMarchingTetrahedron.h
 * @brief Marching tetrahedra for one cell and one isovalue (the paper's
 *        section 4: "marching tetrahedra ... produce three- and four-sided
 *        polygons"), GL-free.
 *
 * The scalar is linear in a tetrahedron, so the set where it equals v is a
 * plane's section of the cell: empty, a triangle (one vertex on its own
 * side of v) or a quadrilateral (two and two). A vertex is "above" when
 * s >= v, the rule by which a ray's segment crosses v in ptIsosurfaces.h,
 * so the polygons are where the exact method and the reference composite
 * the surface: a cell whose scalars all lie above v or all below it (v at
 * its minimum included) has none. Each polygon point lies on an edge from
 * an above to a below vertex, at the linear interpolation
 * p = p_b + (v - s_b) / (s_a - s_b) (p_a - p_b) (the denominator is not
 * zero: s_a >= v > s_b); the points come in cyclic order (consecutive ones
 * share a face of the cell), so a quadrilateral splits into the triangles
 * (0, 1, 2) and (0, 2, 3).
 */
#ifndef ptMarchingTetrahedron_h
#define ptMarchingTetrahedron_h

#include "vtkPTRenderingModule.h" // For export macro

namespace pt
{

/**
 * The polygon where the linear scalar `s` of the tetrahedron `p` equals
 * `v`: its points in `out` (cyclic order), their count returned (0, 3 or
 * 4). `edges`, when given, receives for each point the two vertex indices
 * of its edge (above first).
 */
VTKPTRENDERING_EXPORT int MarchingTetrahedron(const double p[4][3], const double s[4], double v,
  double out[4][3], int edges[4][2] = nullptr);

} // namespace pt

#endif
