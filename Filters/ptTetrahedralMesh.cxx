#include "ptTetrahedralMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

namespace pt
{
namespace
{
/// Lowers `target` to `value` if smaller (first offending cell, whatever the threads).
void AtomicMin(std::atomic<vtkIdType>& target, vtkIdType value)
{
  vtkIdType current = target.load();
  while (value < current && !target.compare_exchange_weak(current, value))
  {
  }
}

/// Tetrahedra of 4 point ids each, in order (`ids`: 4 per cell), as a cell array.
vtkSmartPointer<vtkCellArray> TetrahedraCells(const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(ids.size() / 4) + 1);
  for (vtkIdType c = 0; c < offsets->GetNumberOfTuples(); ++c)
  {
    offsets->SetValue(c, 4 * c);
  }
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

bool ValidTetrahedron(vtkIdType npts, const vtkIdType* pts, vtkIdType numPoints)
{
  if (npts != 4)
  {
    return false;
  }
  for (int v = 0; v < 4; ++v)
  {
    if (pts[v] < 0 || pts[v] >= numPoints)
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
std::string TetrahedraCheck::Describe() const
{
  std::ostringstream os;
  switch (this->Problem)
  {
    case Problems::None:
      return std::string();
    case Problems::NotTetrahedra:
      os << this->NumberOfBadCells << " of the " << this->NumberOfCells
         << " cells are not tetrahedra (the first, cell " << this->Cell << ", is a "
         << vtkCellTypes::GetClassNameFromTypeId(this->CellType) << ")";
      break;
    case Problems::BadPointIds:
      os << "tetrahedron " << this->Cell << " does not have 4 point ids in [0, "
         << this->NumberOfPoints << ")";
      break;
  }
  return os.str();
}

//------------------------------------------------------------------------------
bool IsAllTetrahedra(vtkDataSet* input)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    return input != nullptr;
  }
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(input))
  {
    vtkUnsignedCharArray* types = ug->GetDistinctCellTypesArray();
    return types && types->GetNumberOfTuples() == 1 && types->GetValue(0) == VTK_TETRA;
  }
  vtkNew<vtkCellTypes> types;
  input->GetCellTypes(types);
  return types->GetNumberOfTypes() == 1 && types->IsType(VTK_TETRA);
}

//------------------------------------------------------------------------------
TetrahedraCheck CopyTetrahedra(vtkDataSet* input, std::vector<vtkIdType>& tetPoints)
{
  TetrahedraCheck check;
  check.NumberOfCells = input->GetNumberOfCells();
  check.NumberOfPoints = input->GetNumberOfPoints();
  const vtkIdType numCells = check.NumberOfCells;
  const vtkIdType numPoints = check.NumberOfPoints;
  tetPoints.resize(4 * static_cast<std::size_t>(numCells));

  std::atomic<vtkIdType> firstNotTetra(numCells), firstBadIds(numCells), notTetra(0);
  auto* ug = vtkUnstructuredGrid::SafeDownCast(input);
  if (ug && numCells > 0)
  {
    vtkUnsignedCharArray* types = ug->GetCellTypesArray();
    vtkCellArray* cells = ug->GetCells();
    vtkSMPTools::For(0, numCells, [&](vtkIdType begin, vtkIdType end) {
      vtkNew<vtkIdList> scratch;
      vtkIdType localNotTetra = 0;
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (types->GetValue(c) != VTK_TETRA)
        {
          AtomicMin(firstNotTetra, c);
          ++localNotTetra;
          continue;
        }
        vtkIdType npts;
        const vtkIdType* pts;
        cells->GetCellAtId(c, npts, pts, scratch);
        if (!ValidTetrahedron(npts, pts, numPoints))
        {
          AtomicMin(firstBadIds, c);
          continue;
        }
        std::copy(pts, pts + 4, tetPoints.begin() + 4 * c);
      }
      notTetra += localNotTetra;
    });
  }
  else
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (input->GetCellType(c) != VTK_TETRA)
      {
        firstNotTetra = std::min(firstNotTetra.load(), c);
        ++notTetra;
        continue;
      }
      input->GetCellPoints(c, ids);
      if (!ValidTetrahedron(ids->GetNumberOfIds(), ids->GetPointer(0), numPoints))
      {
        firstBadIds = std::min(firstBadIds.load(), c);
        continue;
      }
      std::copy(ids->GetPointer(0), ids->GetPointer(0) + 4, tetPoints.begin() + 4 * c);
    }
  }

  if (notTetra > 0)
  {
    check.Problem = TetrahedraCheck::Problems::NotTetrahedra;
    check.Cell = firstNotTetra;
    check.NumberOfBadCells = notTetra;
  }
  else if (firstBadIds < numCells)
  {
    check.Problem = TetrahedraCheck::Problems::BadPointIds;
    check.Cell = firstBadIds;
    check.NumberOfBadCells = 1;
  }
  if (!check)
  {
    check.CellType = input->GetCellType(check.Cell);
    tetPoints.clear();
  }
  return check;
}

//------------------------------------------------------------------------------
void CopyPoints(vtkDataSet* input, std::vector<double>& xyz)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  xyz.resize(3 * static_cast<std::size_t>(numPoints));
  vtkPointSet* ps = vtkPointSet::SafeDownCast(input);
  if (ps && ps->GetPoints())
  {
    vtkPoints* points = ps->GetPoints();
    vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, &xyz[3 * i]);
      }
    });
    return;
  }
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    input->GetPoint(i, &xyz[3 * i]);
  }
}

//------------------------------------------------------------------------------
std::string CopyScalars(vtkDataArray* array, int component, bool magnitude,
  vtkIdType numberOfPoints, std::vector<double>& scalars)
{
  const char* name = array->GetName() ? array->GetName() : "";
  const int numComponents = array->GetNumberOfComponents();
  const bool norm = magnitude && numComponents > 1;
  std::ostringstream error;
  if (!norm && (component < 0 || component >= numComponents))
  {
    error << "component " << component << " is out of range: array '" << name << "' has "
          << numComponents << " component(s)";
    return error.str();
  }
  if (array->GetNumberOfTuples() < numberOfPoints)
  {
    error << "array '" << name << "' has " << array->GetNumberOfTuples() << " values for "
          << numberOfPoints << " points";
    return error.str();
  }
  scalars.resize(static_cast<std::size_t>(numberOfPoints));
  vtkSMPTools::For(0, numberOfPoints, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (norm)
      {
        double sum = 0;
        for (int k = 0; k < numComponents; ++k)
        {
          const double v = array->GetComponent(i, k);
          sum += v * v;
        }
        scalars[i] = std::sqrt(sum);
      }
      else
      {
        scalars[i] = array->GetComponent(i, component);
      }
    }
  });
  return std::string();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataSet> AverageCellScalarsToPoints(vtkDataSet* input, vtkDataArray* cellScalars)
{
  vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
  copy->ShallowCopy(input);
  copy->GetPointData()->Initialize();
  copy->GetCellData()->Initialize();
  copy->GetCellData()->AddArray(cellScalars);
  vtkNew<vtkCellDataToPointData> toPoints;
  toPoints->SetInputData(copy);
  toPoints->Update();
  vtkDataSet* averaged = toPoints->GetOutput();
  if (!averaged || averaged->GetPointData()->GetNumberOfArrays() != 1)
  {
    return nullptr;
  }
  return averaged;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> WithoutNonFiniteCells(vtkUnstructuredGrid* tets,
  std::vector<double>& scalars, std::vector<vtkIdType>& tetPoints, vtkIdType& removed)
{
  removed = 0;
  const vtkIdType numPoints = tets->GetNumberOfPoints();
  const vtkIdType numCells = static_cast<vtkIdType>(tetPoints.size() / 4);
  std::vector<double> xyz;
  CopyPoints(tets, xyz);
  std::vector<unsigned char> bad(static_cast<std::size_t>(numPoints), 0);
  std::atomic<vtkIdType> badPoints(0);
  vtkSMPTools::For(0, numPoints, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType found = 0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double* p = &xyz[3 * i];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) ||
        !std::isfinite(scalars[i]))
      {
        bad[i] = 1;
        ++found;
      }
    }
    badPoints += found;
  });
  if (badPoints == 0)
  {
    return tets;
  }
  // The cells kept, in their order.
  std::vector<vtkIdType> kept;
  kept.reserve(tetPoints.size());
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const vtkIdType* ids = &tetPoints[4 * c];
    if (bad[ids[0]] || bad[ids[1]] || bad[ids[2]] || bad[ids[3]])
    {
      ++removed;
      continue;
    }
    kept.insert(kept.end(), ids, ids + 4);
  }
  // Every bad point takes a kept point's place (the first kept cell's first
  // vertex, or, with no cell kept, the origin and scalar 0).
  const vtkIdType stand = kept.empty() ? -1 : kept[0];
  const double standIn[4] = { stand < 0 ? 0.0 : xyz[3 * stand], stand < 0 ? 0.0 : xyz[3 * stand + 1],
    stand < 0 ? 0.0 : xyz[3 * stand + 2], stand < 0 ? 0.0 : scalars[stand] };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    if (bad[i])
    {
      std::copy(standIn, standIn + 3, &xyz[3 * i]);
      scalars[i] = standIn[3];
    }
    points->SetPoint(i, &xyz[3 * i]);
  }
  vtkSmartPointer<vtkCellArray> cells = TetrahedraCells(kept);
  auto result = vtkSmartPointer<vtkUnstructuredGrid>::New();
  result->SetPoints(points);
  result->SetCells(VTK_TETRA, cells);
  tetPoints.swap(kept);
  return result;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnstructuredGrid> WithoutGhostCells(
  vtkUnstructuredGrid* tets, std::vector<vtkIdType>& tetPoints, vtkIdType& removed)
{
  removed = 0;
  vtkUnsignedCharArray* ghosts = tets->GetCellGhostArray();
  const vtkIdType numCells = static_cast<vtkIdType>(tetPoints.size() / 4);
  if (!ghosts || ghosts->GetNumberOfValues() < numCells)
  {
    return tets;
  }
  const unsigned char skip = vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  const unsigned char* g = ghosts->GetPointer(0);
  removed = static_cast<vtkIdType>(
    std::count_if(g, g + numCells, [skip](unsigned char v) { return (v & skip) != 0; }));
  if (removed == 0)
  {
    return tets;
  }
  std::vector<vtkIdType> kept;
  kept.reserve(4 * static_cast<std::size_t>(numCells - removed));
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if ((g[c] & skip) == 0)
    {
      kept.insert(kept.end(), &tetPoints[4 * c], &tetPoints[4 * c] + 4);
    }
  }
  vtkSmartPointer<vtkCellArray> cells = TetrahedraCells(kept);
  auto result = vtkSmartPointer<vtkUnstructuredGrid>::New();
  result->SetPoints(tets->GetPoints());
  result->GetPointData()->ShallowCopy(tets->GetPointData());
  result->SetCells(VTK_TETRA, cells);
  tetPoints.swap(kept);
  return result;
}

} // namespace pt
