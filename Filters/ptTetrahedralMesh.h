/**
 * @file   ptTetrahedralMesh.h
 * @brief  The one place where a data set becomes what projected tetrahedra
 *         read: the tetrahedra's point ids, the points, one scalar per point.
 *
 * Every consumer of a tetrahedral mesh (vtkPTVolumeMapper, vtkPTMPVOSort,
 * vtkPTReferenceRenderer, ptrender's reference path) extracts it through
 * these functions, so that the checks are made once and the same way:
 *  - every cell is a tetrahedron with 4 point ids in [0, number of points)
 *    (files from readers and ParaView may hold ids out of range; they are
 *    refused, never read out of bounds);
 *  - the scalar array has a tuple for every point and the chosen component
 *    exists;
 *  - the scalar is a component of the array, or its magnitude (the
 *    Euclidean norm of the components), as VTK's colour transfer function's
 *    VectorMode has it;
 *  - cell scalars, where a caller accepts them, are averaged to the points
 *    with vtkCellDataToPointData on a shallow copy: the input is never
 *    modified.
 * Which array is chosen (ScalarMode and SelectScalarArray for the mapper, a
 * name for the reference renderer and ptrender) stays with each API; the
 * wording of errors too, built from Describe().
 */
#ifndef ptTetrahedralMesh_h
#define ptTetrahedralMesh_h

#include "vtkPTFiltersModule.h" // For export macro
#include "vtkSmartPointer.h"    // For vtkSmartPointer
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkUnstructuredGrid;

namespace pt
{

/// What CopyTetrahedra found wrong with the cells, if anything.
struct VTKPTFILTERS_EXPORT TetrahedraCheck
{
  enum class Problems
  {
    None,
    NotTetrahedra, ///< some cells are not tetrahedra
    BadPointIds    ///< a tetrahedron without 4 point ids in [0, number of points)
  };
  Problems Problem = Problems::None;
  vtkIdType Cell = -1;             ///< the first offending cell
  int CellType = 0;                ///< its VTK cell type
  vtkIdType NumberOfBadCells = 0;  ///< cells with the problem (NotTetrahedra)
  vtkIdType NumberOfCells = 0;
  vtkIdType NumberOfPoints = 0;

  explicit operator bool() const { return this->Problem == Problems::None; }
  /// The problem in words, e.g. "3 of the 10 cells are not tetrahedra (the
  /// first, cell 4, is a vtkHexahedron)"; empty when there is none.
  std::string Describe() const;
};

/// True when every cell of `input` is a tetrahedron (and when it has none).
VTKPTFILTERS_EXPORT bool IsAllTetrahedra(vtkDataSet* input);

/**
 * The 4 point ids of every cell, in cell order, into `tetPoints` (resized
 * to 4 per cell), checked as the file comment says. Multithreaded
 * (vtkSMPTools) for vtkUnstructuredGrid. On a problem `tetPoints` is
 * cleared.
 */
VTKPTFILTERS_EXPORT TetrahedraCheck CopyTetrahedra(
  vtkDataSet* input, std::vector<vtkIdType>& tetPoints);

/// The points as doubles, x y z per point, into `xyz`.
VTKPTFILTERS_EXPORT void CopyPoints(vtkDataSet* input, std::vector<double>& xyz);

/**
 * One scalar per tuple of `array` into `scalars`: its component
 * `component`, or, when `magnitude` is set and it has several components,
 * their Euclidean norm. Returns an empty string, or what is wrong (the
 * component does not exist, fewer tuples than `numberOfPoints`), in words.
 */
VTKPTFILTERS_EXPORT std::string CopyScalars(vtkDataArray* array, int component, bool magnitude,
  vtkIdType numberOfPoints, std::vector<double>& scalars);

/**
 * The tetrahedra that can be integrated: those whose 4 points have finite
 * coordinates and finite scalars (`scalars`, one per point). A NaN or an
 * infinity has no colour, no extinction and no place on screen, so a cell
 * touching one is dropped (every consumer drops it the same way; the
 * caller says how many, once). Returns `tets` itself, `removed` 0, when
 * every cell can be; else a new grid of the other cells on a copy of the
 * points, in which every point that had a non-finite coordinate or scalar
 * (no kept cell uses it) gets a kept point's coordinates and scalar (in
 * `scalars` too), so that bounds, ranges and sorts over all points see
 * finite values only; its point data is not kept. `tetPoints` must be
 * CopyTetrahedra's of `tets`, and becomes the result's. `tets` is never
 * modified.
 */
VTKPTFILTERS_EXPORT vtkSmartPointer<vtkUnstructuredGrid> WithoutNonFiniteCells(
  vtkUnstructuredGrid* tets, std::vector<double>& scalars, std::vector<vtkIdType>& tetPoints,
  vtkIdType& removed);

/**
 * The tetrahedra that are drawn: those that are not ghost copies of a
 * cell another piece owns (vtkGhostType vtkDataSetAttributes::
 * DUPLICATECELL: ghost levels from a reader, vtkGhostCellsGenerator, a
 * piece filter) nor blanked (HIDDENCELL). A volume composites every cell
 * it draws, so a duplicate drawn beside its owner adds its opacity twice.
 * Returns `tets` itself, `removed` 0, when it has no such cell (or no
 * ghost array); else a new grid of the other cells, in their order, on the
 * same points and point data (the point ids, and so the scalars, are
 * unchanged). `tetPoints` must be CopyTetrahedra's of `tets`, and becomes
 * the result's. `tets` is never modified.
 */
VTKPTFILTERS_EXPORT vtkSmartPointer<vtkUnstructuredGrid> WithoutGhostCells(
  vtkUnstructuredGrid* tets, std::vector<vtkIdType>& tetPoints, vtkIdType& removed);

/**
 * The cell array `cellScalars` of `input` averaged to its points
 * (vtkCellDataToPointData semantics) on a shallow copy of `input` holding
 * only that array. Returns the copy, whose point data holds the averaged
 * array (same name) as its only array, GetPointData()->GetArray(0); or
 * nullptr when averaging failed.
 */
VTKPTFILTERS_EXPORT vtkSmartPointer<vtkDataSet> AverageCellScalarsToPoints(
  vtkDataSet* input, vtkDataArray* cellScalars);

} // namespace pt

#endif
