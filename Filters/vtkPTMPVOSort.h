/**
 * @class   vtkPTMPVOSort
 * @brief   Exact visibility order of a tetrahedral mesh: Williams' MPVO,
 *          with the MPVONC heuristic and cycle breaking.
 *
 * Meshed Polyhedra Visibility Ordering (P. L. Williams, "Visibility
 * ordering meshed polyhedra", ACM TOG 11(2), 1992) for meshes of
 * tetrahedra (vtkUnstructuredGrid or any vtkDataSet whose cells are all
 * VTK_TETRA; anything else is refused with an error: tetrahedralize first,
 * e.g. with vtkPTTetrahedralize).
 *
 * Once per input (while the input object and the modification time of its
 * geometry — the data set, its points, cells and cell types; not its point
 * or cell data — are unchanged): the face adjacency, from a hash of the
 * sorted point ids of every face (pt::BuildTetFaceAdjacency, vtkSMPTools).
 * Progress of that build is reported through vtkCommand::ProgressEvent
 * with a double fraction as call data (0 at the start, 1 at the end, more
 * steps on big meshes). Every traversal (pt::MPVOOrdering):
 * - the eye in data coordinates: the camera position (perspective) or the
 *   opposite of its direction of projection (parallel), through the
 *   InverseModelTransform;
 * - the sign of every interior face's plane equation at the eye says which
 *   of its two cells is behind (the one on the far side from the eye is
 *   drawn first); a face whose plane passes through the eye (within
 *   EdgeOnTolerance, relative) gives no constraint;
 * - Kahn's topological sort, linear in the number of cells, back to front
 *   (the reverse for FRONT_TO_BACK).
 *
 * Exact (a true visibility order, up to rounding on faces that are within
 * the tolerance of edge-on) for a connected mesh whose union is convex and
 * whose behind relation is acyclic from the eye, e.g. Delaunay
 * tetrahedralizations and checkerboard-split structured grids, any
 * viewpoint, the eye inside the mesh included.
 *
 * Heuristic:
 * - non-convex and disconnected meshes: cells that are not linked by a chain
 *   of shared faces get no constraint from MPVO, so the order in which the
 *   sort takes the cells that are free to go decides (QueueOrder):
 *   - FARTHEST_SOURCES_FIRST (Williams' MPVONC): the sources of the
 *     relation, cells with no neighbour behind them, come from a priority
 *     queue, farthest first, keyed by the distance from the eye of the
 *     centroid of their back-facing boundary faces (through which the view
 *     leaves the mesh; the cell centroid for sources without one; depth
 *     along the view direction for parallel projection), taken only when no
 *     cell freed by the sort waits. Linear but for the sources' heap. Orders
 *     separate bodies one behind the other; interleaves parts that hide
 *     each other but are joined further back (the arms of a U) in the
 *     breadth-first order of the sort.
 *   - FARTHEST_READY_FIRST: every cell free to go waits in one priority
 *     queue, farthest centroid (depth) first (a bucket queue, one bucket
 *     per 64 cells, so linear too but with less memory locality: about 2-3
 *     times the Kahn pass of the others); also gets the U and many
 *     concavities right. Neither is exact in general.
 *   - SOURCES_IN_ID_ORDER: plain MPVO (for comparison).
 *   - AUTOMATIC (default): FARTHEST_SOURCES_FIRST when the mesh is convex
 *     (one connected component whose boundary has no reflex edge, decided
 *     once per input: GetMeshIsConvex()), where every policy is exact and
 *     this one is the fastest, FARTHEST_READY_FIRST otherwise.
 * - cycles of the behind relation (possible in non-Delaunay meshes): no
 *   order is right for every pixel. They are detected (strongly connected
 *   components of the cells left when the sort is stuck), never looped on:
 *   each component is emitted as a block once everything outside it that
 *   must come first has been, inside it the cell with the fewest neighbours
 *   behind it still to be drawn first (ties: farthest centroid, then
 *   smallest id). GetNumberOfCellsInCycles() counts the cells involved on
 *   every traversal; a warning is given once per input (object and geometry
 *   modification time), the first time cycles are met.
 * Every traversal returns every cell exactly once.
 *
 * Speed: per traversal two passes over the cells (vtkSMPTools) and a serial
 * Kahn pass (BeginTraversal runs it beside the caller's work); no
 * allocation proportional to the mesh once the buffers are sized
 * (measured on 2 busy cores: about 50-60 ms per million tetrahedra on
 * a convex grid, 130-200 ms with FARTHEST_READY_FIRST; the adjacency build
 * about 0.35 s per million; about 90-110 bytes held per tetrahedron). An unchanged eye (in data coordinates), input and settings reuse
 * the previous order (GetLastOrderReused(); a changed Direction alone only
 * reverses it). GetOrder()/GetOrderSize() give the whole order at once, like
 * vtkPTCellCentroidSort.
 *
 * @sa vtkPTCellCentroidSort ptFaceAdjacency.h ptMPVOOrdering.h
 */
#ifndef vtkPTMPVOSort_h
#define vtkPTMPVOSort_h

#include "vtkNew.h"             // For ivars
#include "vtkPTFiltersModule.h" // For export macro
#include "vtkVisibilitySort.h"

#include <memory> // For ivars

class vtkIdTypeArray;

class VTKPTFILTERS_EXPORT vtkPTMPVOSort : public vtkVisibilitySort
{
public:
  static vtkPTMPVOSort* New();
  vtkTypeMacro(vtkPTMPVOSort, vtkVisibilitySort);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void InitTraversal() override;
  vtkIdTypeArray* GetNextCells() override;

  ///@{
  /**
   * InitTraversal in two halves, for a mapper that draws the order while
   * it is made: the Kahn pass is serial, and on two cores it would leave
   * one idle while the frame waits. BeginTraversal does all that
   * InitTraversal does but that pass, which it starts on a thread of its
   * own (only BACK_TO_FRONT, the order the pass makes; with FRONT_TO_BACK
   * it is InitTraversal). GetOrder() is then valid at once, but only its
   * first WaitForCells(n) entries are final: WaitForCells returns once the
   * first n cells are placed. FinishTraversal waits for the pass and does
   * what InitTraversal does after it (the cycle warning, the statistics,
   * LastTraversalTime). Until FinishTraversal the traversal's statistics
   * are not to be read; GetNextCells, InitTraversal, BeginTraversal (a new
   * input included) and the destructor finish a running pass first.
   */
  void BeginTraversal();
  void WaitForCells(vtkIdType count);
  void FinishTraversal();
  ///@}

  /**
   * The whole order of the last traversal (cell ids, in the requested
   * Direction), valid until the next InitTraversal. Empty (size 0) when the
   * input was refused.
   */
  const vtkIdType* GetOrder() const;
  vtkIdType GetOrderSize() const;

  /// True when the last InitTraversal reused the previous order.
  vtkGetMacro(LastOrderReused, bool);

  enum QueueOrders
  {
    AUTOMATIC = 0,
    SOURCES_IN_ID_ORDER = 1,
    FARTHEST_SOURCES_FIRST = 2,
    FARTHEST_READY_FIRST = 3
  };

  ///@{
  /**
   * Which free cell the topological sort takes next (see the class
   * comment). Every choice is exact on convex connected acyclic meshes.
   * Default AUTOMATIC.
   */
  vtkSetClampMacro(QueueOrder, int, AUTOMATIC, FARTHEST_READY_FIRST);
  vtkGetMacro(QueueOrder, int);
  void SetQueueOrderToAutomatic() { this->SetQueueOrder(AUTOMATIC); }
  void SetQueueOrderToSourcesInIdOrder() { this->SetQueueOrder(SOURCES_IN_ID_ORDER); }
  void SetQueueOrderToFarthestSourcesFirst() { this->SetQueueOrder(FARTHEST_SOURCES_FIRST); }
  void SetQueueOrderToFarthestReadyFirst() { this->SetQueueOrder(FARTHEST_READY_FIRST); }
  /// The policy the last computed order used (AUTOMATIC resolved).
  vtkGetMacro(LastQueueOrder, int);
  ///@}

  ///@{
  /**
   * Relative tolerance under which a face counts as edge-on (its plane
   * through the eye) and gives no constraint: |n.(eye - p)| <= tolerance
   * |n| |eye - p|. Default 1e-12 (exactly edge-on up to rounding).
   */
  vtkSetClampMacro(EdgeOnTolerance, double, 0.0, 1e-3);
  vtkGetMacro(EdgeOnTolerance, double);
  ///@}

  ///@{
  /// Figures of the last traversal that computed an order.
  vtkIdType GetNumberOfCellsInCycles() const;
  vtkIdType GetNumberOfCycles() const;
  /// Face constraints the order breaks (all inside cycles).
  vtkIdType GetNumberOfBrokenConstraints() const;
  /// Cells with no neighbour behind them.
  vtkIdType GetNumberOfSources() const;
  /// Faces that gave no constraint because they were edge-on to the eye.
  vtkIdType GetNumberOfEdgeOnFaces() const;
  /// Wall-clock seconds of the last traversal (0 when reused).
  vtkGetMacro(LastTraversalTime, double);
  ///@}

  ///@{
  /// The face adjacency of the current input.
  vtkIdType GetNumberOfInteriorFaces() const;
  vtkIdType GetNumberOfBoundaryFaces() const;
  /// Faces shared by three or more cells (treated as boundary faces).
  vtkIdType GetNumberOfNonManifoldFaces() const;
  /// Faces that order nothing: degenerate, or both cells on one side.
  vtkIdType GetNumberOfUnorderedFaces() const;
  /// Connected components of the mesh (through shared faces).
  vtkIdType GetNumberOfComponents() const;
  /// Boundary edges where the boundary is not locally convex.
  vtkIdType GetNumberOfReflexEdges() const;
  /// One component, no reflex boundary edge: MPVO is exact (up to cycles).
  bool GetMeshIsConvex() const;
  /// How many times the adjacency has been built (once per input).
  vtkGetMacro(NumberOfAdjacencyBuilds, int);
  /// Wall-clock seconds of the last adjacency build.
  vtkGetMacro(LastAdjacencyBuildTime, double);
  /// Bytes held for the current input (adjacency, copies, buffers).
  unsigned long GetMemorySize() const;
  ///@}

protected:
  vtkPTMPVOSort();
  ~vtkPTMPVOSort() override;

  /// Builds the adjacency of the current Input; false if it is refused.
  bool BuildAdjacency();
  /// InitTraversal up to the Kahn pass, then the pass, on a thread of its
  /// own when onThread (BeginTraversal) or at once (InitTraversal); either
  /// way FinishTraversal ends it.
  void StartTraversal(bool onThread);

  int QueueOrder = AUTOMATIC;
  int LastQueueOrder = AUTOMATIC;
  double EdgeOnTolerance = 1e-12;
  bool LastOrderReused = false;
  int NumberOfAdjacencyBuilds = 0;
  double LastTraversalTime = 0;
  double LastAdjacencyBuildTime = 0;
  vtkIdType NextCell = 0;
  vtkNew<vtkIdTypeArray> Batch;

private:
  vtkPTMPVOSort(const vtkPTMPVOSort&) = delete;
  void operator=(const vtkPTMPVOSort&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
