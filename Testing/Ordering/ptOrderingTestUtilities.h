// Shared code of the visibility-ordering tests: meshes built in memory
// (checkerboard grids, masked grids, Delaunay, appended bodies), views
// (eye point or parallel direction, in data coordinates), running a
// vtkVisibilitySort the way vtkPTVolumeMapper does, and the brute-force check
// (pt::CountOrderViolations). Header only, test code.
#ifndef ptOrderingTestUtilities_h
#define ptOrderingTestUtilities_h

#include "ptTestSupport.h" // Check, ExitCode, EventCounter

#include "ptMPVOOrdering.h"
#include "ptOrderChecker.h"
#include "vtkPTTetrahedralize.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVisibilitySort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace ptorder
{

using pttest::Check;
using pttest::EventCounter;
using pttest::ExitCode;
using pttest::Failures;

/// Threads for vtkSMPTools (Debian's VTK defaults to Sequential).
inline void UseThreads()
{
  vtkSMPTools::SetBackend("STDThread");
}

/// A tetrahedral mesh with plain copies for the checker.
struct Mesh
{
  std::string Name;
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  std::vector<double> Points;
  std::vector<vtkIdType> Tets;
  double Center[3] = { 0, 0, 0 };
  double Radius = 0; // half the bounding-box diagonal
  vtkIdType NumberOfCells() const { return static_cast<vtkIdType>(this->Tets.size() / 4); }
};

inline Mesh FromGrid(vtkUnstructuredGrid* grid, const std::string& name)
{
  Mesh m;
  m.Name = name;
  m.Grid = grid;
  m.Points.resize(3 * static_cast<std::size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    grid->GetPoint(i, &m.Points[3 * i]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (vtkIdType v = 0; v < 4; ++v)
    {
      m.Tets.push_back(v < ids->GetNumberOfIds() ? ids->GetId(v) : 0);
    }
  }
  double b[6];
  grid->GetBounds(b);
  for (int a = 0; a < 3; ++a)
  {
    m.Center[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
  }
  m.Radius = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  return m;
}

inline vtkSmartPointer<vtkUnstructuredGrid> Tetrahedralize(vtkDataSet* input)
{
  vtkNew<vtkPTTetrahedralize> tetra;
  tetra->SetInputData(input);
  tetra->Update();
  vtkSmartPointer<vtkUnstructuredGrid> out = tetra->GetOutput();
  return out;
}

/// The paper's checkerboard split of an nx x ny x nz-cell image.
inline Mesh ImageCheckerboard(int nx, int ny, int nz, const double spacing[3], const std::string& name)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx + 1, ny + 1, nz + 1);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(0, 0, 0);
  return FromGrid(Tetrahedralize(image), name);
}

/// The checkerboard split of a rectilinear grid with these node coordinates.
inline Mesh RectilinearCheckerboard(const std::vector<double>& xs, const std::vector<double>& ys,
  const std::vector<double>& zs, const std::string& name)
{
  vtkNew<vtkRectilinearGrid> grid;
  grid->SetDimensions(static_cast<int>(xs.size()), static_cast<int>(ys.size()),
    static_cast<int>(zs.size()));
  auto array = [](const std::vector<double>& v) {
    vtkNew<vtkDoubleArray> a;
    for (double x : v)
    {
      a->InsertNextValue(x);
    }
    return vtkSmartPointer<vtkDoubleArray>(a);
  };
  grid->SetXCoordinates(array(xs));
  grid->SetYCoordinates(array(ys));
  grid->SetZCoordinates(array(zs));
  return FromGrid(Tetrahedralize(grid), name);
}

/// The checkerboard split of the cells (i, j, k) of a unit-spacing image for
/// which keep(i, j, k) holds (the others are blanked and skipped).
inline Mesh MaskedImage(int nx, int ny, int nz, const std::function<bool(int, int, int)>& keep,
  const std::string& name)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx + 1, ny + 1, nz + 1);
  vtkUnsignedCharArray* ghosts = image->AllocateCellGhostArray();
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        if (!keep(i, j, k))
        {
          ghosts->SetValue(i + nx * (j + ny * k), vtkDataSetAttributes::HIDDENCELL);
        }
      }
    }
  }
  return FromGrid(Tetrahedralize(image), name);
}

/// vtkDelaunay3D-free helper: a grid from points and 4 ids per cell.
inline vtkSmartPointer<vtkUnstructuredGrid> MakeGrid(
  const std::vector<double>& points, const std::vector<vtkIdType>& tets)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (std::size_t i = 0; i < points.size() / 3; ++i)
  {
    pts->InsertNextPoint(&points[3 * i]);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->Allocate(static_cast<vtkIdType>(tets.size() / 4));
  for (std::size_t c = 0; c < tets.size() / 4; ++c)
  {
    grid->InsertNextCell(VTK_TETRA, 4, &tets[4 * c]);
  }
  return grid;
}

/// Two meshes in one (the second's points renumbered after the first's).
inline Mesh Append(const Mesh& a, const Mesh& b, const std::string& name)
{
  std::vector<double> points = a.Points;
  points.insert(points.end(), b.Points.begin(), b.Points.end());
  std::vector<vtkIdType> tets = a.Tets;
  const vtkIdType offset = static_cast<vtkIdType>(a.Points.size() / 3);
  for (vtkIdType id : b.Tets)
  {
    tets.push_back(id + offset);
  }
  return FromGrid(MakeGrid(points, tets), name);
}

/// Translated copy of a mesh.
inline Mesh Translated(const Mesh& m, double dx, double dy, double dz, const std::string& name)
{
  std::vector<double> points = m.Points;
  for (std::size_t i = 0; i < points.size(); i += 3)
  {
    points[i] += dx;
    points[i + 1] += dy;
    points[i + 2] += dz;
  }
  return FromGrid(MakeGrid(points, m.Tets), name);
}

/// n directions uniform on the unit sphere (seeded, reproducible).
inline std::vector<std::array<double, 3>> RandomDirections(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::array<double, 3>> dirs;
  while (static_cast<int>(dirs.size()) < n)
  {
    std::array<double, 3> d = { normal(rng), normal(rng), normal(rng) };
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (l > 1e-6)
    {
      dirs.push_back({ d[0] / l, d[1] / l, d[2] / l });
    }
  }
  return dirs;
}

/// A viewpoint in data coordinates: Eye = (x, y, z, 1) the eye point, or
/// (dx, dy, dz, 0) the unit direction towards the viewer (parallel).
struct View
{
  double Eye[4] = { 0, 0, 0, 1 };
  double Focal[3] = { 0, 0, 0 };
  std::string Label;
};

inline View Perspective(const double eye[3], const double focal[3], const std::string& label)
{
  View v;
  std::copy(eye, eye + 3, v.Eye);
  v.Eye[3] = 1.0;
  std::copy(focal, focal + 3, v.Focal);
  v.Label = label;
  return v;
}

inline View Parallel(const double towardsViewer[3], const double focal[3], const std::string& label)
{
  View v;
  const double l = std::sqrt(towardsViewer[0] * towardsViewer[0] +
    towardsViewer[1] * towardsViewer[1] + towardsViewer[2] * towardsViewer[2]);
  for (int a = 0; a < 3; ++a)
  {
    v.Eye[a] = towardsViewer[a] / l;
  }
  v.Eye[3] = 0.0;
  std::copy(focal, focal + 3, v.Focal);
  v.Label = label;
  return v;
}

/// Sets a camera to a view (data coordinates = world coordinates).
inline void SetCamera(vtkCamera* camera, const View& view)
{
  double position[3], dir[3];
  if (view.Eye[3] == 0.0)
  {
    for (int a = 0; a < 3; ++a)
    {
      position[a] = view.Focal[a] + 10.0 * view.Eye[a];
    }
    camera->ParallelProjectionOn();
  }
  else
  {
    std::copy(view.Eye, view.Eye + 3, position);
    camera->ParallelProjectionOff();
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(view.Focal);
  for (int a = 0; a < 3; ++a)
  {
    dir[a] = view.Focal[a] - position[a];
  }
  // A view-up not parallel to the direction of projection.
  int least = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::fabs(dir[a]) < std::fabs(dir[least]))
    {
      least = a;
    }
  }
  double up[3] = { 0, 0, 0 };
  up[least] = 1.0;
  camera->SetViewUp(up);
}

/// Runs a sort the way the mapper does (back to front, batches
/// concatenated) and returns the order.
inline std::vector<vtkIdType> Traverse(vtkVisibilitySort* sort, vtkDataSet* input,
  vtkCamera* camera, int maxCellsReturned = VTK_INT_MAX)
{
  sort->SetInput(input);
  sort->SetCamera(camera);
  sort->SetDirectionToBackToFront();
  sort->SetMaxCellsReturned(maxCellsReturned);
  sort->InitTraversal();
  std::vector<vtkIdType> order;
  while (vtkIdTypeArray* batch = sort->GetNextCells())
  {
    const vtkIdType* ids = batch->GetPointer(0);
    order.insert(order.end(), ids, ids + batch->GetNumberOfTuples());
  }
  return order;
}

inline std::vector<vtkIdType> Traverse(vtkVisibilitySort* sort, const Mesh& mesh, const View& view)
{
  vtkNew<vtkCamera> camera;
  SetCamera(camera, view);
  return Traverse(sort, mesh.Grid, camera);
}

inline pt::OrderCheckResult CheckOrder(const Mesh& mesh, const std::vector<vtkIdType>& order,
  const View& view, const std::vector<vtkIdType>* cells = nullptr, int randomRays = 4)
{
  pt::OrderCheckOptions options;
  options.Cells = cells;
  options.RandomRays = randomRays;
  return pt::CountOrderViolations(mesh.Points.data(), mesh.Tets.data(), mesh.NumberOfCells(),
    order.data(), static_cast<vtkIdType>(order.size()), view.Eye, options);
}

/// The occlusions of a view (cast once, then count several orders).
inline pt::Occlusions FindOcclusions(const Mesh& mesh, const View& view,
  const std::vector<vtkIdType>* cells = nullptr, int randomRays = 4)
{
  pt::OrderCheckOptions options;
  options.Cells = cells;
  options.RandomRays = randomRays;
  return pt::FindOcclusions(
    mesh.Points.data(), mesh.Tets.data(), mesh.NumberOfCells(), view.Eye, options);
}

inline pt::OrderCheckResult CheckOrder(
  const Mesh& mesh, const pt::Occlusions& occlusions, const std::vector<vtkIdType>& order)
{
  return pt::CountOrderViolations(
    occlusions, order.data(), static_cast<vtkIdType>(order.size()), mesh.NumberOfCells());
}

inline bool IsPermutation(const Mesh& mesh, const std::vector<vtkIdType>& order)
{
  return pt::IsPermutation(order.data(), static_cast<vtkIdType>(order.size()), mesh.NumberOfCells());
}

} // namespace ptorder

#endif
