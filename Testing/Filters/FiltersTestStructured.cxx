// vtkPTTetrahedralize on structured input (Shirley & Tuchman 1990, section
// 2.1): the checkerboard of 5-tetrahedra splits is crack free.
//
// For vtkImageData (offset extent, anisotropic spacing; also a rotated,
// mirrored one), vtkRectilinearGrid (non-uniform, one axis decreasing) and a
// perturbed vtkStructuredGrid (non-planar faces) it asserts:
// - exactly 5 tetrahedra per cell, all VTK_TETRA, positively oriented;
// - every triangle on the grid boundary is used by one tetrahedron, every
//   other by exactly two (no crack, no overlap);
// - the tetrahedra's volumes sum to the exact box volume (image, rectilinear);
// - points are the grid's (computed, or the very same vtkPoints), point data
//   shared, cell data copied to the 5 children;
// - the input is not modified (MTime, cell count).
// Also: two pieces of one image tetrahedralized apart fit together crack
// free (the parity uses global indices); 2-D, 1-D and 0-D grids give an
// empty output with one warning; an empty image an empty output with no
// message; a blanked cell is skipped.
#include "ptFilterTestUtilities.h"

#include "vtkPTTetrahedralize.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

using pttest::Check;

namespace
{
using Run = pttest::TetrahedralizeRun;
using pttest::Tetrahedralize;

/// Adds "pid" point data and "cid" (1 component) and "vec" (3 components)
/// cell data, numbered by id.
void AddAttributes(vtkDataSet* ds)
{
  vtkNew<vtkIdTypeArray> pid;
  pid->SetName("pid");
  pid->SetNumberOfValues(ds->GetNumberOfPoints());
  for (vtkIdType p = 0; p < ds->GetNumberOfPoints(); ++p)
  {
    pid->SetValue(p, p);
  }
  ds->GetPointData()->SetScalars(pid);
  vtkNew<vtkIntArray> cid;
  cid->SetName("cid");
  vtkNew<vtkDoubleArray> vec;
  vec->SetName("vec");
  vec->SetNumberOfComponents(3);
  cid->SetNumberOfValues(ds->GetNumberOfCells());
  vec->SetNumberOfTuples(ds->GetNumberOfCells());
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    cid->SetValue(c, static_cast<int>(c));
    vec->SetTuple3(c, c, -c, 0.5 * c);
  }
  ds->GetCellData()->AddArray(cid);
  ds->GetCellData()->SetVectors(vec);
}

/// Boundary predicate of a grid of nx x ny x nz nodes numbered VTK style.
std::function<bool(const pttest::Triangle&)> GridBoundary(int nx, int ny, int nz)
{
  return [=](const pttest::Triangle& t) {
    int ijk[3][3];
    for (int v = 0; v < 3; ++v)
    {
      ijk[v][0] = static_cast<int>(t[v] % nx);
      ijk[v][1] = static_cast<int>((t[v] / nx) % ny);
      ijk[v][2] = static_cast<int>(t[v] / (static_cast<vtkIdType>(nx) * ny));
    }
    const int maxima[3] = { nx - 1, ny - 1, nz - 1 };
    for (int a = 0; a < 3; ++a)
    {
      for (int side : { 0, maxima[a] })
      {
        if (ijk[0][a] == side && ijk[1][a] == side && ijk[2][a] == side)
        {
          return true;
        }
      }
    }
    return false;
  };
}

/// The checks shared by every structured input. expectedVolume < 0: skip
/// the volume comparison.
void CheckStructured(vtkDataSet* input, const int dims[3], double expectedVolume,
  const std::string& label, bool expectSamePoints)
{
  const vtkMTimeType mtime = input->GetMTime();
  const vtkIdType numCells = input->GetNumberOfCells();
  Run r = Tetrahedralize(input);
  vtkUnstructuredGrid* out = r.Output;
  std::printf("%s: %lld cells -> %lld tetrahedra\n", label.c_str(),
    static_cast<long long>(numCells), static_cast<long long>(out->GetNumberOfCells()));
  Check(r.Warnings == 0 && r.Errors == 0, label + ": no warning or error");
  Check(out->GetNumberOfCells() == 5 * numCells, label + ": 5 tetrahedra per cell");
  Check(out->GetNumberOfPoints() == input->GetNumberOfPoints(), label + ": same points");
  Check(input->GetMTime() == mtime && input->GetNumberOfCells() == numCells,
    label + ": input unchanged");

  const pttest::TetVolumes v = pttest::ComputeTetVolumes(out);
  std::printf("%s: volume sum %.12g (expected %.12g), min tetrahedron %.3g, non-positive %lld\n",
    label.c_str(), v.AbsoluteSum, expectedVolume, v.Min, static_cast<long long>(v.NonPositive));
  Check(v.AllTetra, label + ": all VTK_TETRA");
  Check(v.NonPositive == 0, label + ": all tetrahedra positively oriented, non-degenerate");
  if (expectedVolume >= 0)
  {
    Check(pttest::Relative(v.AbsoluteSum, expectedVolume) < 1e-6, label + ": volume preserved");
    Check(pttest::Relative(v.SignedSum, expectedVolume) < 1e-6, label + ": signed volume too");
  }
  const pttest::Conformity c = pttest::CheckConformity(out, GridBoundary(dims[0], dims[1], dims[2]));
  pttest::ConformityOK(c, label);
  const vtkIdType cx = dims[0] - 1, cy = dims[1] - 1, cz = dims[2] - 1;
  Check(c.Boundary == 4 * (cx * cy + cy * cz + cx * cz), label + ": 2 triangles per boundary quad");

  // Points: coordinates of the grid, same order.
  bool samePoints = true;
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    input->GetPoint(p, a);
    out->GetPoint(p, b);
    samePoints &= std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]) <
      1e-6 * (1 + std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2]));
  }
  Check(samePoints, label + ": output points are the grid points in order");
  if (expectSamePoints)
  {
    Check(out->GetPoints() == vtkStructuredGrid::SafeDownCast(input)->GetPoints(),
      label + ": structured grid points shared, not copied");
  }
  // Point data shared, cell data copied per child.
  Check(out->GetPointData()->GetArray("pid") == input->GetPointData()->GetArray("pid"),
    label + ": point data passed without a copy");
  Check(out->GetPointData()->GetScalars() == input->GetPointData()->GetScalars(),
    label + ": active point scalars kept");
  vtkIntArray* cid = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("cid"));
  vtkDataArray* vec = out->GetCellData()->GetVectors();
  bool cellData = cid && vec && cid->GetNumberOfTuples() == out->GetNumberOfCells() &&
    vec->GetNumberOfComponents() == 3 && vec->GetName() == std::string("vec");
  for (vtkIdType t = 0; cellData && t < out->GetNumberOfCells(); ++t)
  {
    const vtkIdType parent = t / 5;
    cellData = cid->GetValue(t) == parent && vec->GetComponent(t, 0) == parent &&
      vec->GetComponent(t, 1) == -parent && vec->GetComponent(t, 2) == 0.5 * parent;
  }
  Check(cellData, label + ": cell data copied to the 5 children (active vectors kept)");
}

void TestImage()
{
  vtkNew<vtkImageData> image;
  image->SetExtent(3, 9, -2, 3, 1, 5); // odd start: parity uses global indices
  image->SetSpacing(0.5, 0.25, 2.0);
  image->SetOrigin(1, 2, 3);
  AddAttributes(image);
  const int dims[3] = { 7, 6, 5 };
  CheckStructured(image, dims, (6 * 0.5) * (5 * 0.25) * (4 * 2.0), "image", false);

  // Rotated and mirrored (left-handed) index space: still positive tetrahedra.
  vtkNew<vtkImageData> mirrored;
  mirrored->SetDimensions(5, 4, 6);
  mirrored->SetSpacing(0.3, 0.2, 0.1);
  const double c = std::cos(0.5), s = std::sin(0.5);
  mirrored->SetDirectionMatrix(c, -s, 0, s, c, 0, 0, 0, -1);
  AddAttributes(mirrored);
  const int mdims[3] = { 5, 4, 6 };
  CheckStructured(mirrored, mdims, (4 * 0.3) * (3 * 0.2) * (5 * 0.1), "mirrored image", false);
}

void TestRectilinear()
{
  const int dims[3] = { 6, 5, 4 };
  vtkNew<vtkDoubleArray> x, y;
  vtkNew<vtkFloatArray> z;
  const double xs[6] = { 0, 0.1, 0.4, 0.5, 1.2, 1.3 };
  const double ys[5] = { -1, -0.5, 0.25, 0.3, 2 };
  const double zs[4] = { 3, 2.5, 1, 0.75 }; // decreasing: left-handed cells
  for (double v : xs)
  {
    x->InsertNextValue(v);
  }
  for (double v : ys)
  {
    y->InsertNextValue(v);
  }
  for (double v : zs)
  {
    z->InsertNextValue(static_cast<float>(v));
  }
  vtkNew<vtkRectilinearGrid> rect;
  rect->SetDimensions(6, 5, 4);
  rect->SetXCoordinates(x);
  rect->SetYCoordinates(y);
  rect->SetZCoordinates(z);
  AddAttributes(rect);
  CheckStructured(rect, dims, 1.3 * 3.0 * 2.25, "rectilinear", false);
}

void TestCurvilinear()
{
  // A warped, jittered grid: faces are not planar, so a face split along
  // different diagonals from its two sides would leave cracks or overlaps.
  const int dims[3] = { 9, 8, 7 };
  const double h = 1.0;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> jitter(-0.15 * h, 0.15 * h);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double r = 6.0 + i * h; // a bent slab: part of an annulus
        const double theta = 0.08 * j;
        const double x = r * std::cos(theta) + jitter(random);
        const double y = r * std::sin(theta) * 1.2 + 0.3 * i + jitter(random);
        const double z = k * h + 0.2 * std::sin(0.7 * i + 0.3 * j) + jitter(random);
        points->InsertNextPoint(x, y, z);
      }
    }
  }
  vtkNew<vtkStructuredGrid> grid;
  grid->SetDimensions(dims[0], dims[1], dims[2]);
  grid->SetPoints(points);
  AddAttributes(grid);
  CheckStructured(grid, dims, -1, "curvilinear", true);
}

/// Two pieces of one image (split at an odd index) tetrahedralized apart:
/// their union is crack free in global node numbering.
void TestPieces()
{
  const int whole[3] = { 9, 4, 5 };
  std::vector<std::array<vtkIdType, 4>> tets;
  for (const auto& range : { std::array<int, 2>{ 0, 3 }, std::array<int, 2>{ 3, 8 } })
  {
    vtkNew<vtkImageData> piece;
    piece->SetExtent(range[0], range[1], 0, whole[1] - 1, 0, whole[2] - 1);
    Run r = Tetrahedralize(piece);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < r.Output->GetNumberOfCells(); ++c)
    {
      r.Output->GetCellPoints(c, ids);
      std::array<vtkIdType, 4> t;
      for (int v = 0; v < 4; ++v)
      {
        double p[3];
        r.Output->GetPoint(ids->GetId(v), p);
        const vtkIdType i = std::lround(p[0]), j = std::lround(p[1]), k = std::lround(p[2]);
        t[v] = i + whole[0] * (j + static_cast<vtkIdType>(whole[1]) * k);
      }
      tets.push_back(t);
    }
  }
  vtkNew<vtkUnstructuredGrid> merged;
  vtkNew<vtkPoints> points;
  for (int k = 0; k < whole[2]; ++k)
  {
    for (int j = 0; j < whole[1]; ++j)
    {
      for (int i = 0; i < whole[0]; ++i)
      {
        points->InsertNextPoint(i, j, k);
      }
    }
  }
  merged->SetPoints(points);
  for (const auto& t : tets)
  {
    merged->InsertNextCell(VTK_TETRA, 4, t.data());
  }
  const pttest::Conformity c =
    pttest::CheckConformity(merged, GridBoundary(whole[0], whole[1], whole[2]));
  pttest::ConformityOK(c, "two pieces");
  Check(merged->GetNumberOfCells() == 5 * 8 * 3 * 4, "two pieces: 5 tetrahedra per cell");
}

void TestDegenerate()
{
  struct Case
  {
    int Dims[3];
    vtkIdType Dropped;
    const char* Label;
  };
  for (const Case& t : { Case{ { 10, 10, 1 }, 81, "2-D image" }, Case{ { 1, 6, 4 }, 15, "2-D image (x)" },
         Case{ { 5, 1, 1 }, 4, "1-D image" }, Case{ { 1, 1, 1 }, 1, "0-D image" } })
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(t.Dims[0], t.Dims[1], t.Dims[2]);
    AddAttributes(image);
    Run r = Tetrahedralize(image);
    std::printf("%s: %lld cells, output %lld cells %lld points, %d warning(s), dropped %lld\n",
      t.Label, static_cast<long long>(image->GetNumberOfCells()),
      static_cast<long long>(r.Output->GetNumberOfCells()),
      static_cast<long long>(r.Output->GetNumberOfPoints()), r.Warnings,
      static_cast<long long>(r.Dropped));
    Check(r.Output->GetNumberOfCells() == 0, std::string(t.Label) + ": empty output");
    Check(r.Warnings == 1 && r.Errors == 0, std::string(t.Label) + ": exactly one warning");
    Check(r.Dropped == t.Dropped, std::string(t.Label) + ": NumberOfDroppedCells");
  }
  // A structured grid that is a surface: same.
  vtkNew<vtkStructuredGrid> surface;
  surface->SetDimensions(4, 3, 1);
  vtkNew<vtkPoints> points;
  for (int p = 0; p < 12; ++p)
  {
    points->InsertNextPoint(p % 4, p / 4, 0.1 * p);
  }
  surface->SetPoints(points);
  Run r = Tetrahedralize(surface);
  Check(r.Output->GetNumberOfCells() == 0 && r.Warnings == 1 && r.Dropped == 6,
    "2-D structured grid: empty output, one warning");

  // Empty inputs: empty output, silence.
  vtkNew<vtkImageData> empty;
  r = Tetrahedralize(empty);
  Check(r.Output->GetNumberOfCells() == 0 && r.Warnings == 0 && r.Errors == 0,
    "empty image: empty output, no message");
  vtkNew<vtkStructuredGrid> emptyGrid;
  r = Tetrahedralize(emptyGrid);
  Check(r.Output->GetNumberOfCells() == 0 && r.Warnings == 0 && r.Errors == 0,
    "empty structured grid: empty output, no message");
}

void TestBlanking()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  AddAttributes(image);
  vtkUnsignedCharArray* ghosts = image->AllocateCellGhostArray();
  ghosts->SetValue(13, vtkDataSetAttributes::HIDDENCELL); // the centre cell
  Run r = Tetrahedralize(image);
  std::printf("blanked: %lld tetrahedra\n", static_cast<long long>(r.Output->GetNumberOfCells()));
  Check(r.Output->GetNumberOfCells() == 5 * 26, "blanked cell skipped");
  vtkIntArray* cid = vtkIntArray::SafeDownCast(r.Output->GetCellData()->GetArray("cid"));
  bool ok = cid != nullptr;
  for (vtkIdType t = 0; ok && t < r.Output->GetNumberOfCells(); ++t)
  {
    const vtkIdType visible = t / 5;
    ok = cid->GetValue(t) == (visible < 13 ? visible : visible + 1);
  }
  Check(ok, "blanked: cell data follows the visible cells");
}
} // namespace

int main()
{
  TestImage();
  TestRectilinear();
  TestCurvilinear();
  TestPieces();
  TestDegenerate();
  TestBlanking();
  return pttest::ExitCode();
}
