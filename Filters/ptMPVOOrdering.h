/**
 * @file   ptMPVOOrdering.h
 * @brief  MPVO visibility ordering of a tetrahedral mesh.
 *
 * Plain C++ (no pipeline), used by vtkPTMPVOSort and unit tested on its own.
 * All coordinates are those of the points array (the caller takes the eye
 * into them). The eye is homogeneous: (x, y, z, 1) an eye point
 * (perspective projection) or (x, y, z, 0) the direction towards the viewer
 * (parallel projection: the opposite of the direction of projection).
 *
 * MPVOOrdering (Williams 1992, "Visibility ordering meshed polyhedra"):
 * 1. Every face that gives a constraint (TetFaceAdjacency::Valid) is
 *    evaluated once, by its owner cell: the sign of its plane equation at
 *    the eye, n . (eye - p0) (perspective) or n . eye (parallel), relative
 *    to the owner's side. Across an interior face, the cell on the eye's side
 *    is in front: the other one must be drawn first. A face whose plane
 *    passes through the eye (|n . (eye - p0)| <= tolerance |n| |eye - p0|,
 *    tolerance 1e-12 by default, i.e. exactly edge-on up to rounding; for
 *    parallel projection |n . eye| <= tolerance |n| |eye|) gives no
 *    constraint: its two cells cannot overlap on the screen.
 * 2. Kahn's topological sort, linear in the number of cells: a cell is
 *    emitted once every neighbour behind it has been. Cells freed by an
 *    emission are emitted first-in first-out.
 * 3. The queue policy (QueuePolicy):
 *    - SourcesInIdOrder (plain MPVO): sources (cells with no neighbour
 *      behind them) in id order, freed cells first-in first-out; linear.
 *    - FarthestSources (MPVONC, after Williams): sources from a priority
 *      queue keyed by distance from the eye, farthest first: for a source
 *      with back-facing boundary faces (boundary faces whose plane has the
 *      eye on the cell's side: the view leaves the mesh through them) the
 *      largest distance of their centroids, otherwise its own centroid's
 *      (parallel projection: depth along the view direction). A source is
 *      taken only when no freed cell waits (first-in first-out). Linear but
 *      for the sources' heap.
 *    - FarthestReady: every cell whose neighbours behind it have all been
 *      emitted waits in one priority queue keyed by its centroid's distance
 *      (depth), farthest first: a bucket queue between the nearest and the
 *      farthest centroid, one bucket per 64 cells (64 to 65536 buckets;
 *      last in first out inside one, which keeps the sweep local), so
 *      still linear. The distance breaks the ties
 *      that MPVO leaves open, so parts of a non-convex mesh that hide each
 *      other without sharing faces (the arms of a U, separate bodies) come
 *      out far to near, where FarthestSources interleaves them in the
 *      breadth-first order of the sort.
 *    Every policy gives a topological order of the behind relation.
 * 4. Cycles: when both queues are empty with cells left, the remaining cells
 *    hold a cycle of the behind relation. Their strongly connected
 *    components are found (Tarjan, iterative), once per traversal; each
 *    component with two or more cells is one "cycle" (its cells are the
 *    cells in cycles; with the cells already emitted this is every cycle of
 *    the relation). A component enters the source queue (keyed by its
 *    farthest cell centroid) as soon as no cell outside it is still to be
 *    drawn before it, and is then emitted as a block: inside it, repeatedly
 *    the cell with the fewest neighbours behind it not yet emitted (ties:
 *    farthest centroid, then smallest id); the constraints that this
 *    breaks are counted. Every step emits at least one cell: the sort always
 *    terminates and returns every cell exactly once.
 *
 * What is exact: for a connected mesh whose union is convex and whose
 * behind relation is acyclic for the eye (e.g. any Delaunay tetrahedralization,
 * the checkerboard split of a structured grid), every topological order of
 * the relation is a visibility order (Williams 1992), whatever the queue
 * policy; up to floating-point rounding for faces within the tolerance of
 * edge-on. What is heuristic: non-convex meshes (cavities, concavities,
 * holes) and disconnected meshes, where two cells can overlap on the screen
 * without a chain of shared faces between them (MPVONC, step 3, gets many
 * such cases right, e.g. separate bodies one behind the other; FarthestReady
 * more, e.g. a U seen through both arms; neither in general),
 * and meshes with cycles (step 4: no order is right for all pixels).
 *
 * Per traversal, nothing proportional to the mesh is allocated once the
 * buffers have been sized (a first traversal with cycles sizes Tarjan's).
 */
#ifndef ptMPVOOrdering_h
#define ptMPVOOrdering_h

#include "ptFaceAdjacency.h"
#include "vtkPTFiltersModule.h" // For export macro
#include "vtkType.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pt
{

struct MPVOStatistics
{
  vtkIdType Sources = 0;           ///< cells with no neighbour behind them
  vtkIdType EdgeOnFaces = 0;       ///< valid faces edge-on to the eye (no constraint)
  vtkIdType Cycles = 0;            ///< strongly connected components of two or more cells
  vtkIdType CellsInCycles = 0;     ///< cells in those components
  vtkIdType BrokenConstraints = 0; ///< face constraints the order breaks (inside cycles)
};

/// Which cell the topological sort emits next (see the file comment, step 3).
enum class QueuePolicy
{
  SourcesInIdOrder,
  FarthestSources,
  FarthestReady
};

class VTKPTFILTERS_EXPORT MPVOOrdering
{
public:
  /// Computes the back-to-front order of all cells of the adjacency:
  /// Prepare, then Traverse.
  void Compute(const double* points, const vtkIdType* tets, const TetFaceAdjacency& adjacency,
    const double eye[4], QueuePolicy policy = QueuePolicy::FarthestSources,
    double edgeOnTolerance = 1e-12);

  /**
   * Compute in two halves, for a caller that draws the order while it is
   * made. Prepare evaluates the faces and counts each cell's neighbours
   * behind it (in parallel), finds the sources, and sizes every buffer, so
   * that GetOrder().data() stays where it is. Traverse is the serial Kahn
   * pass (with the queue policy and the cycles), which only appends to the
   * order: it calls placed(n) each time PlacedInterval more cells are
   * appended, and once at the end with every cell, n being the number of
   * final entries at the front of the order. Traverse touches nothing but
   * this object, and calls no VTK, so it may run on a thread of its own
   * while another reads those entries.
   */
  void Prepare(const double* points, const vtkIdType* tets, const TetFaceAdjacency& adjacency,
    const double eye[4], QueuePolicy policy = QueuePolicy::FarthestSources,
    double edgeOnTolerance = 1e-12);
  void Traverse(const std::function<void(vtkIdType)>& placed = nullptr);
  static constexpr vtkIdType PlacedInterval = 16384;

  /// The order of the last Compute (back to front unless Reverse was called).
  const std::vector<vtkIdType>& GetOrder() const { return this->Order; }
  /// Reverses the order in place (front to back and back again).
  void Reverse();
  const MPVOStatistics& GetStatistics() const { return this->Statistics; }
  /// Memory held by the buffers, in bytes.
  std::size_t GetMemorySize() const;

  /// The key of a cell: distance of its centroid from the eye (depth along
  /// the view direction for parallel projection); larger is farther.
  double GetCellKey(vtkIdType c) const { return this->CellKey(c); }

private:
  struct HeapEntry
  {
    double Key;   // larger: farther from the eye
    vtkIdType Id; // a cell (>= 0) or a component -(c + 1)
  };
  struct LocalEntry
  {
    int Behind;
    double Key;
    vtkIdType Id;
  };

  double CellKey(vtkIdType c) const;
  double SourceKey(vtkIdType c) const;
  void Relax(vtkIdType c);
  void PushReady(vtkIdType c);
  vtkIdType TopReady(std::size_t& bucket);
  void PopReady(std::size_t bucket);
  void FindCycles();
  void EmitComponent(vtkIdType component);
  // Calls visit(d) for every cell d of component `component`, not yet
  // placed, that lies in front of cell c.
  template <typename Visit>
  void ForEachFrontInComponent(vtkIdType c, vtkIdType component, Visit visit) const;
  void ForceOne();
  void PushHeap(double key, vtkIdType id);

  // Inputs of the current Compute.
  const double* Points = nullptr;
  const vtkIdType* Tets = nullptr;
  const TetFaceAdjacency* Adjacency = nullptr;
  double Eye[4] = { 0, 0, 0, 1 };
  QueuePolicy Policy = QueuePolicy::FarthestSources;

  std::vector<signed char> Relation; // per cell-face: +1 neighbour behind, -1 in front, 0 none
  std::vector<signed char> Behind;   // per cell: neighbours behind it not yet emitted
  std::vector<unsigned char> Front;  // per cell: bit k, neighbour k is in front
  std::vector<unsigned char> Placed; // per cell: emitted
  std::vector<vtkIdType> Order;
  std::vector<HeapEntry> Heap;
  vtkIdType Tail = 0;

  // FarthestReady: a bucket queue over the distance of the cell centroids
  // (one bucket per 64 cells, 64 to 65536, between the nearest and the
  // farthest key; last in first out inside a bucket), with a two-level
  // bitmap of the non-empty buckets.
  std::vector<double> Keys;           // per cell
  std::vector<vtkIdType> BucketNext;  // per cell
  std::vector<vtkIdType> BucketHead;  // per bucket
  std::vector<std::uint64_t> BucketBits;
  std::vector<std::uint64_t> BucketSummary;
  double KeyMin = 0, KeyScale = 0;
  vtkIdType ReadyCount = 0;
  std::size_t SummaryTop = 0; // no summary word above it is non-zero
  bool CyclesSearched = false;

  // Cycle handling (sized on first use).
  std::vector<vtkIdType> Component;     // per cell: component id, -1 if none
  std::vector<vtkIdType> TarjanIndex;   // per cell (reused as local index)
  std::vector<vtkIdType> TarjanLow;     // per cell
  std::vector<unsigned char> OnStack;   // per cell
  std::vector<vtkIdType> TarjanStack;
  std::vector<std::pair<vtkIdType, int>> CallStack;
  std::vector<vtkIdType> ComponentStart;
  std::vector<vtkIdType> ComponentCells;
  std::vector<vtkIdType> ExternalBehind; // per component
  std::vector<vtkIdType> LocalCells;
  std::vector<int> LocalBehind;
  std::vector<LocalEntry> LocalHeap;

  MPVOStatistics Statistics;
};

} // namespace pt

#endif
