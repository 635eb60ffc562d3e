/**
 * @file ptPointGradients.h
 * @brief The smoothed per-point gradient of shading (vtkPTVolumeMapper::
 * SetShadeGradient(SMOOTHED_GRADIENT), ptShading.h): at each point, the
 * volume-weighted mean of the constant scalar gradients of the tetrahedra
 * that share it,
 *   g_p = sum_c V_c g_c / sum_c V_c   (c over the cells holding p).
 * A linear field gives every point exactly its gradient; a point of a single
 * cell gets that cell's. Flat cells (zero volume, or a gradient that is not
 * finite: TetraScalarGradient) weigh nothing; a point of flat cells only
 * gets a zero gradient (no normal: unlit by diffuse and specular terms, as
 * a zero cell gradient is).
 *
 * Inside a cell the gradient is the barycentric interpolation of its four
 * points' g_p; a pixel's segment through the cell is lit with that gradient
 * at the segment's midpoint, constant along the segment, so the segment's
 * lit colour stays the affine map of ptShading.h and the exact integration
 * is unchanged.
 *
 * Plain C++, once per mesh and scalars, shared by the reference
 * (ptReferenceRenderer), the exact method (ptExactPass) and the classic one
 * (ptClassicPass).
 */
#ifndef ptPointGradients_h
#define ptPointGradients_h

#include "vtkPTRenderingModule.h" // For export macro

#include <cstdint>
#include <vector>

namespace pt
{

/**
 * Accumulates cells one at a time (any order), then gives the per-point
 * gradients: AddCell for every tetrahedron, then Finish.
 */
class VTKPTRENDERING_EXPORT PointGradientAccumulator
{
public:
  /// Start over for `numberOfPoints` points, every sum zero.
  void Reset(std::int64_t numberOfPoints);
  /// One tetrahedron: its 4 point ids, positions and scalars.
  void AddCell(const std::int64_t ids[4], const double p[4][3], const double s[4]);
  /// g_p, 3 per point (zero for a point of no cell of volume).
  void Finish(std::vector<double>& gradients) const;

private:
  std::vector<double> Sums;    // 3 per point: sum V_c g_c
  std::vector<double> Weights; // sum V_c
};

/**
 * Every point's g_p of a mesh of `numberOfCells` tetrahedra (`cells`: 4
 * point ids each) over `points` (3 coordinates each) with `scalars`, taken
 * as (s - scalarOrigin) * scalarScale (the exact method's GPU units; the
 * normals are the same for any positive scale).
 */
template <typename Id>
void ComputePointGradients(const double* points, std::int64_t numberOfPoints, const Id* cells,
  std::int64_t numberOfCells, const double* scalars, double scalarOrigin, double scalarScale,
  std::vector<double>& gradients)
{
  PointGradientAccumulator accumulator;
  accumulator.Reset(numberOfPoints);
  for (std::int64_t c = 0; c < numberOfCells; ++c)
  {
    std::int64_t ids[4];
    double p[4][3], s[4];
    for (int v = 0; v < 4; ++v)
    {
      ids[v] = static_cast<std::int64_t>(cells[4 * c + v]);
      for (int k = 0; k < 3; ++k)
      {
        p[v][k] = points[3 * ids[v] + k];
      }
      s[v] = (scalars[ids[v]] - scalarOrigin) * scalarScale;
    }
    accumulator.AddCell(ids, p, s);
  }
  accumulator.Finish(gradients);
}

/**
 * The barycentric coordinates of x in tetrahedron p (x = sum_k lambda_k
 * p_k, sum_k lambda_k = 1). False, and the centroid's (1/4 each), for a
 * flat tetrahedron.
 */
VTKPTRENDERING_EXPORT bool BarycentricCoordinates(
  const double p[4][3], const double x[3], double lambda[4]);

/**
 * The gradient at barycentric coordinates `lambda` of a cell whose points'
 * gradients are `g` (3 each): sum_k lambda_k g_k.
 */
VTKPTRENDERING_EXPORT void InterpolateGradient(
  const double lambda[4], const double* const g[4], double gradient[3]);

} // namespace pt

#endif
