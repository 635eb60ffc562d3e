/**
 * @class   vtkPTCellCentroidSort
 * @brief   Back-to-front (or front-to-back) cell order by centroid distance.
 *
 * The fast, approximate ordering (ORDERING_CENTROID). Each cell is
 * represented by the centroid of its points, computed once per input (and
 * kept while the input's MTime is unchanged). Each traversal:
 * - perspective projection: centroids sorted by their true Euclidean
 *   distance from the eye (not by depth along the view direction, which is
 *   what VTK's vtkCellCenterDepthSort does and which is wrong off axis);
 * - parallel projection: sorted by depth along the direction of projection.
 *
 * The eye and direction are taken into data coordinates through the inverse
 * model transform, so the centroids are never transformed. Keys and the sort
 * itself run multithreaded through vtkSMPTools. An unchanged camera, model
 * transform and input reuse the previous order.
 *
 * This is a vtkVisibilitySort, so the mapper takes it, VTK's own sorts and
 * vtkPTMPVOSort through one interface. The order is
 * exact only for meshes where centroid distance happens to agree with
 * visibility; it is a heuristic.
 */
#ifndef vtkPTCellCentroidSort_h
#define vtkPTCellCentroidSort_h

#include "vtkNew.h"             // For ivars
#include "vtkPTFiltersModule.h" // For export macro
#include "vtkTimeStamp.h"       // For ivars
#include "vtkVisibilitySort.h"

#include <vector> // For ivars

class vtkIdTypeArray;

class VTKPTFILTERS_EXPORT vtkPTCellCentroidSort : public vtkVisibilitySort
{
public:
  static vtkPTCellCentroidSort* New();
  vtkTypeMacro(vtkPTCellCentroidSort, vtkVisibilitySort);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void InitTraversal() override;
  vtkIdTypeArray* GetNextCells() override;

  /**
   * The whole order of the last traversal (cell ids, in the requested
   * Direction), valid until the next InitTraversal. Lets callers that want
   * every cell at once skip the batching of GetNextCells.
   */
  const vtkIdType* GetOrder() const { return this->Order.data(); }
  vtkIdType GetOrderSize() const { return static_cast<vtkIdType>(this->Order.size()); }

  /// True when the last InitTraversal reused the previous order.
  vtkGetMacro(LastOrderReused, bool);

protected:
  vtkPTCellCentroidSort();
  ~vtkPTCellCentroidSort() override;

  void ComputeCentroids();

  std::vector<float> Centroids; // 3 per cell, data coordinates
  std::vector<vtkIdType> Order;
  std::vector<float> Keys;
  vtkTimeStamp CentroidTime;
  vtkDataSet* CentroidInput = nullptr;
  double LastEye[4] = { 0, 0, 0, 0 }; // eye point (w=1) or direction (w=0)
  int LastDirection = -1;
  vtkIdType LastNumberOfCells = -1;
  bool LastOrderReused = false;
  vtkIdType NextCell = 0;
  vtkNew<vtkIdTypeArray> Batch;

private:
  vtkPTCellCentroidSort(const vtkPTCellCentroidSort&) = delete;
  void operator=(const vtkPTCellCentroidSort&) = delete;
};

#endif
