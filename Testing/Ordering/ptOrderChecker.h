/**
 * @file   ptOrderChecker.h
 * @brief  Brute-force check of a visibility order against rays (test code).
 *
 * Used by the ordering tests and OrderingBenchmark to measure what an order
 * gets wrong; not part of the library. Coordinates and the homogeneous eye
 * are as in ptMPVOOrdering.h: (x, y, z, 1) an eye point, (x, y, z, 0) the
 * direction towards the viewer under parallel projection.
 *
 * CountOrderViolations: brute-force check of an order against rays. For
 * every pair of cells whose projections may overlap (prefilter: bounding
 * spheres, by angle from the eye or by distance across the view direction),
 * the two projected tetrahedra are intersected on a plane perpendicular to
 * the pair's mean direction; when the overlap has an area, rays are cast
 * through the centroid of the overlap polygon, through the centroid of each
 * cell's projected vertices when it lies in the overlap, and through random
 * points of the overlap, with exact ray-tetrahedron intersection (clipping
 * the ray by the four face planes). Along a ray the cell with the nearer
 * interval is in front; a pair whose front cell comes first in the
 * back-to-front order is a violation. Pairs too close to the eye for a
 * planar projection (a vertex within ~90 degrees of the eye plane; only when
 * the eye is inside or next to the mesh) use rays through random points of
 * both cells instead. Random numbers derive from the seed and the pair, so
 * results do not depend on threads. Runs through vtkSMPTools.
 */
#ifndef ptOrderChecker_h
#define ptOrderChecker_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

namespace pt
{

/// True when order holds every id of [0, numCells) exactly once.
bool IsPermutation(const vtkIdType* order, vtkIdType size, vtkIdType numCells);

/**
 * Intersection of the ray origin + t dir, t in [tmin, tmax], with the closed
 * tetrahedron p[0..3]: true and the interval t[0] <= t[1] if it meets it.
 * Flat (zero-volume) tetrahedra are missed.
 */
bool IntersectRayTetrahedron(const double origin[3], const double dir[3],
  const double* const p[4], double tmin, double tmax, double t[2]);

struct OrderCheckOptions
{
  int RandomRays = 4;         ///< random rays per overlapping pair (plus 1-3 fixed)
  std::uint64_t Seed = 1;     ///< seed of the random rays
  /// When set, only pairs with at least one cell of this list are checked.
  const std::vector<vtkIdType>* Cells = nullptr;
};

struct OrderCheckResult
{
  bool IsPermutation = false;
  vtkIdType CandidatePairs = 0;    ///< pairs past the bounding prefilter
  vtkIdType OverlappingPairs = 0;  ///< pairs with a ray through both cells
  vtkIdType Violations = 0;        ///< of those, drawn in the wrong order
  vtkIdType IntersectingPairs = 0; ///< depth intervals overlapping (cells intersect), not counted
  vtkIdType Rays = 0;              ///< rays cast
};

/// The pairs of cells that overlap on the screen, which one in front.
struct Occlusions
{
  /// (in front, behind) cell ids, interleaved, sorted.
  std::vector<vtkIdType> FrontBack;
  vtkIdType CandidatePairs = 0;
  vtkIdType IntersectingPairs = 0;
  vtkIdType Rays = 0;
};

/**
 * The geometric part of the check (see the file comment), independent of
 * any order: every pair of cells with a ray through both, and which is in
 * front. Cast once, then count the violations of several orders.
 */
Occlusions FindOcclusions(const double* points, const vtkIdType* tets,
  vtkIdType numCells, const double eye[4], const OrderCheckOptions& options = OrderCheckOptions());

/// Violations of a back-to-front order among the occlusions.
OrderCheckResult CountOrderViolations(
  const Occlusions& occlusions, const vtkIdType* backToFront, vtkIdType orderSize, vtkIdType numCells);

/**
 * Checks a back-to-front order of numCells tetrahedra (4 point ids each) for
 * the homogeneous eye; see the file comment: FindOcclusions, then the count.
 * When the order is not a permutation nothing else is checked.
 */
OrderCheckResult CountOrderViolations(const double* points,
  const vtkIdType* tets, vtkIdType numCells, const vtkIdType* backToFront, vtkIdType orderSize,
  const double eye[4], const OrderCheckOptions& options = OrderCheckOptions());

} // namespace pt

#endif
