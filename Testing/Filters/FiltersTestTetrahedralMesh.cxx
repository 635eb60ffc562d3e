// pt::CopyTetrahedra, CopyPoints, CopyScalars, WithoutNonFiniteCells,
// WithoutGhostCells and
// AverageCellScalarsToPoints (Filters/ptTetrahedralMesh.h), the one
// extraction every consumer of a tetrahedral mesh calls: what it copies, and
// what it refuses or drops with which problem, on meshes a reader or
// ParaView can hand over (a cell that is not a tetrahedron, a point id out
// of range, a scalar array too short, a component that does not exist, a
// NaN or an infinity). Plain executable, no OpenGL.
#include "ptTestSupport.h"
#include "ptTetrahedralMesh.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <string>
#include <vector>

using pttest::Check;
using Problems = pt::TetrahedraCheck::Problems;

namespace
{
/// Two tetrahedra sharing a face (5 points), and optionally a hexahedron
/// over 8 more points.
vtkNew<vtkUnstructuredGrid> TwoTetrahedra(bool withHexahedron)
{
  vtkNew<vtkUnstructuredGrid> ug;
  vtkNew<vtkPoints> points;
  const double p[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } };
  for (const auto& q : p)
  {
    points->InsertNextPoint(q);
  }
  const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 3, 4 };
  ug->InsertNextCell(VTK_TETRA, 4, a);
  if (withHexahedron)
  {
    vtkIdType hex[8];
    for (int k = 0; k < 8; ++k)
    {
      hex[k] = points->InsertNextPoint(2 + (k & 1), (k >> 1) & 1, k >> 2);
    }
    ug->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  }
  ug->InsertNextCell(VTK_TETRA, 4, b);
  ug->SetPoints(points);
  return ug;
}
}

int main()
{
  // Tetrahedra only: ids copied in cell order, points as doubles.
  {
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(false);
    Check(pt::IsAllTetrahedra(ug), "two tetrahedra: all tetrahedra");
    std::vector<vtkIdType> ids;
    const pt::TetrahedraCheck check = pt::CopyTetrahedra(ug, ids);
    Check(static_cast<bool>(check) && check.Describe().empty(), "two tetrahedra: accepted");
    Check(ids == std::vector<vtkIdType>({ 0, 1, 2, 3, 1, 2, 3, 4 }), "two tetrahedra: the ids");
    std::vector<double> xyz;
    pt::CopyPoints(ug, xyz);
    Check(xyz.size() == 15 && xyz[12] == 1 && xyz[13] == 1 && xyz[14] == 1, "the points");
  }

  // A hexahedron among them: refused, naming the first and the count.
  {
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(true);
    Check(!pt::IsAllTetrahedra(ug), "with a hexahedron: not all tetrahedra");
    std::vector<vtkIdType> ids(3, 7);
    const pt::TetrahedraCheck check = pt::CopyTetrahedra(ug, ids);
    Check(check.Problem == Problems::NotTetrahedra && check.Cell == 1 &&
        check.CellType == VTK_HEXAHEDRON && check.NumberOfBadCells == 1 && ids.empty(),
      "with a hexahedron: refused at cell 1");
    Check(check.Describe() ==
        "1 of the 3 cells are not tetrahedra (the first, cell 1, is a vtkHexahedron)",
      "with a hexahedron: described as '" + check.Describe() + "'");
  }

  // A point id out of range (as the XML reader and ParaView load such
  // files): refused, never read.
  for (vtkIdType bad : { vtkIdType(5), vtkIdType(-1), vtkIdType(1) << 40 })
  {
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(false);
    const vtkIdType c[4] = { 0, 1, bad, 3 };
    ug->ReplaceCell(1, 4, c);
    std::vector<vtkIdType> ids;
    const pt::TetrahedraCheck check = pt::CopyTetrahedra(ug, ids);
    Check(check.Problem == Problems::BadPointIds && check.Cell == 1 && ids.empty(),
      "point id " + std::to_string(bad) + ": refused at cell 1");
    Check(check.Describe() == "tetrahedron 1 does not have 4 point ids in [0, 5)",
      "point id out of range: described as '" + check.Describe() + "'");
  }

  // Not an unstructured grid: image data is voxels, refused the same way.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 3, 3);
    std::vector<vtkIdType> ids;
    const pt::TetrahedraCheck check = pt::CopyTetrahedra(image, ids);
    Check(!pt::IsAllTetrahedra(image) && check.Problem == Problems::NotTetrahedra &&
        check.NumberOfBadCells == 8 && check.Cell == 0 && check.CellType == VTK_VOXEL,
      "image data: 8 voxels refused");
  }

  // Scalars: a component, the magnitude, and what is refused.
  {
    vtkNew<vtkDoubleArray> v;
    v->SetName("v");
    v->SetNumberOfComponents(2);
    for (int i = 0; i < 5; ++i)
    {
      v->InsertNextTuple2(3.0 * i, 4.0 * i);
    }
    std::vector<double> s;
    Check(pt::CopyScalars(v, 1, false, 5, s).empty() && s.size() == 5 && s[2] == 8.0,
      "component 1");
    Check(pt::CopyScalars(v, 0, true, 5, s).empty() && std::abs(s[2] - 10.0) < 1e-12,
      "magnitude");
    Check(pt::CopyScalars(v, 2, false, 5, s) ==
        "component 2 is out of range: array 'v' has 2 component(s)",
      "component out of range");
    Check(pt::CopyScalars(v, 0, false, 6, s) == "array 'v' has 5 values for 6 points",
      "an array shorter than the points");
  }

  // Cell scalars to points: on a copy; the input keeps its arrays.
  {
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(false);
    vtkNew<vtkDoubleArray> c;
    c->SetName("c");
    c->InsertNextValue(0.0);
    c->InsertNextValue(2.0);
    ug->GetCellData()->AddArray(c);
    const vtkMTimeType before = ug->GetMTime();
    vtkSmartPointer<vtkDataSet> averaged = pt::AverageCellScalarsToPoints(ug, c);
    vtkDataArray* a = averaged ? averaged->GetPointData()->GetArray(0) : nullptr;
    Check(a && a->GetNumberOfTuples() == 5 && averaged->GetPointData()->GetNumberOfArrays() == 1 &&
        a->GetName() == std::string("c"),
      "cell scalars averaged to the 5 points, the only point array, named as the cell array");
    // Point 0 is in the first cell only, point 4 in the second, 1-3 in both.
    Check(a && a->GetTuple1(0) == 0.0 && a->GetTuple1(4) == 2.0 && a->GetTuple1(2) == 1.0,
      "the averages");
    Check(ug->GetMTime() == before && ug->GetPointData()->GetNumberOfArrays() == 0 &&
        ug->GetCellData()->GetArray("c") == c,
      "the input is not modified");
  }
  // Non-finite values: the cells touching them dropped, every point finite.
  {
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(false);
    std::vector<vtkIdType> ids;
    pt::CopyTetrahedra(ug, ids);
    std::vector<double> s = { 0.0, 1.0, 2.0, 3.0, 4.0 };
    vtkIdType removed = -1;
    Check(pt::WithoutNonFiniteCells(ug, s, ids, removed) == ug.GetPointer() && removed == 0,
      "finite: the same grid, nothing removed");
    // Point 0 (only in the first cell) NaN: the second cell is kept.
    s[0] = std::nan("");
    vtkSmartPointer<vtkUnstructuredGrid> kept = pt::WithoutNonFiniteCells(ug, s, ids, removed);
    Check(kept != ug.GetPointer() && removed == 1 && kept->GetNumberOfCells() == 1 &&
        kept->GetNumberOfPoints() == 5 && ids == std::vector<vtkIdType>({ 1, 2, 3, 4 }),
      "scalar 0 NaN: the first cell removed, the second kept");
    double p0[3];
    kept->GetPoint(0, p0);
    Check(s[0] == s[1] && p0[0] == 1.0 && p0[1] == 0.0 && p0[2] == 0.0,
      "the NaN point takes the first kept point's place");
    double input0[3];
    ug->GetPoint(0, input0);
    Check(ug->GetNumberOfCells() == 2 && input0[0] == 0.0 && input0[1] == 0.0 && input0[2] == 0.0,
      "the input is not modified");
    // An infinite coordinate on a point of both cells: nothing kept.
    pt::CopyTetrahedra(ug, ids);
    s = { 0.0, 1.0, 2.0, 3.0, 4.0 };
    ug->GetPoints()->SetPoint(2, 0.0, HUGE_VAL, 0.0);
    kept = pt::WithoutNonFiniteCells(ug, s, ids, removed);
    double p2[3];
    kept->GetPoint(2, p2);
    Check(removed == 2 && kept->GetNumberOfCells() == 0 && ids.empty() && std::isfinite(p2[1]),
      "an infinite coordinate in both cells: both removed, every point finite");
  }
  {
    // Ghost cells (vtkGhostType): a DUPLICATECELL copy and a HIDDENCELL are
    // left out, a cell with only another ghost bit is kept.
    vtkNew<vtkUnstructuredGrid> ug = TwoTetrahedra(false);
    std::vector<vtkIdType> ids;
    pt::CopyTetrahedra(ug, ids);
    vtkIdType removed = -1;
    Check(pt::WithoutGhostCells(ug, ids, removed) == ug.GetPointer() && removed == 0,
      "no ghost array: the same grid, nothing removed");
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfValues(2);
    ghosts->SetValue(0, vtkDataSetAttributes::REFINEDCELL);
    ghosts->SetValue(1, 0);
    ug->GetCellData()->AddArray(ghosts);
    Check(pt::WithoutGhostCells(ug, ids, removed) == ug.GetPointer() && removed == 0,
      "no duplicate or hidden cell: the same grid");
    ghosts->SetValue(1, vtkDataSetAttributes::DUPLICATECELL);
    vtkSmartPointer<vtkUnstructuredGrid> kept = pt::WithoutGhostCells(ug, ids, removed);
    Check(kept != ug.GetPointer() && removed == 1 && kept->GetNumberOfCells() == 1 &&
        kept->GetNumberOfPoints() == 5 && kept->GetPoints() == ug->GetPoints() &&
        ids == std::vector<vtkIdType>({ 0, 1, 2, 3 }),
      "a duplicate cell left out, the other kept on the same points");
    Check(ug->GetNumberOfCells() == 2, "the input is not modified");
    pt::CopyTetrahedra(ug, ids);
    ghosts->SetValue(0, vtkDataSetAttributes::HIDDENCELL);
    kept = pt::WithoutGhostCells(ug, ids, removed);
    Check(removed == 2 && kept->GetNumberOfCells() == 0 && ids.empty(),
      "a hidden cell and a duplicate: both left out");
  }
  return pttest::ExitCode();
}
