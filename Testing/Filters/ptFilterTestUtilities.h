// Shared checks for the Filters tests: conformity (face sharing) of a
// tetrahedral mesh, volumes, event counting. Header only, test code.
#ifndef ptFilterTestUtilities_h
#define ptFilterTestUtilities_h

#include "ptTestSupport.h" // Check, ExitCode, EventCounter
#include "vtkPTTetrahedralize.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkExecutive.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pttest
{

/// One run of vtkPTTetrahedralize: its output and what it reported.
struct TetrahedralizeRun
{
  vtkSmartPointer<vtkUnstructuredGrid> Output;
  int Warnings = 0;
  int Errors = 0;
  vtkIdType Dropped = 0;
};

/// vtkPTTetrahedralize on input, its warnings and errors counted (and kept
/// from being printed, the executive's too).
inline TetrahedralizeRun Tetrahedralize(vtkDataSet* input, bool subdivideQuadraticTetra = true)
{
  vtkNew<vtkPTTetrahedralize> filter;
  filter->SetSubdivideQuadraticTetra(subdivideQuadraticTetra);
  EventCounter warnings(filter, vtkCommand::WarningEvent);
  EventCounter errors(filter, vtkCommand::ErrorEvent);
  EventCounter executiveErrors(filter->GetExecutive(), vtkCommand::ErrorEvent);
  filter->SetInputData(input);
  filter->Update();
  TetrahedralizeRun r;
  r.Output = filter->GetOutput();
  r.Warnings = warnings.Count;
  r.Errors = errors.Count;
  r.Dropped = filter->GetNumberOfDroppedCells();
  return r;
}

inline double SignedVolume(const double a[3], const double b[3], const double c[3], const double d[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return ((u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] +
           (u[0] * v[1] - u[1] * v[0]) * w[2]) /
    6.0;
}

/// Volumes of a tetrahedral mesh: all cells must be VTK_TETRA.
struct TetVolumes
{
  bool AllTetra = true;
  double AbsoluteSum = 0;
  double SignedSum = 0;
  double Min = 0;
  vtkIdType NonPositive = 0; // signed volume <= Epsilon
};

inline TetVolumes ComputeTetVolumes(vtkUnstructuredGrid* tets, double epsilon = 0.0)
{
  TetVolumes r;
  r.Min = tets->GetNumberOfCells() ? 1e300 : 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    if (tets->GetCellType(c) != VTK_TETRA)
    {
      r.AllTetra = false;
      continue;
    }
    tets->GetCellPoints(c, ids);
    double p[4][3];
    for (int v = 0; v < 4; ++v)
    {
      tets->GetPoint(ids->GetId(v), p[v]);
    }
    const double vol = SignedVolume(p[0], p[1], p[2], p[3]);
    r.SignedSum += vol;
    r.AbsoluteSum += std::fabs(vol);
    r.Min = std::min(r.Min, vol);
    if (vol <= epsilon)
    {
      ++r.NonPositive;
    }
  }
  return r;
}

using Triangle = std::array<vtkIdType, 3>;

/// Every triangular face of the tetrahedra, with how many tetrahedra use it.
struct FaceCount
{
  Triangle Face;
  int Count;
};

inline std::vector<FaceCount> CountTetFaces(vtkUnstructuredGrid* tets)
{
  std::vector<Triangle> all;
  all.reserve(static_cast<std::size_t>(4 * tets->GetNumberOfCells()));
  vtkNew<vtkIdList> ids;
  static const int faces[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
  for (vtkIdType c = 0; c < tets->GetNumberOfCells(); ++c)
  {
    tets->GetCellPoints(c, ids);
    for (const auto& f : faces)
    {
      Triangle t = { ids->GetId(f[0]), ids->GetId(f[1]), ids->GetId(f[2]) };
      std::sort(t.begin(), t.end());
      all.push_back(t);
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<FaceCount> result;
  for (std::size_t i = 0; i < all.size();)
  {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i])
    {
      ++j;
    }
    result.push_back({ all[i], static_cast<int>(j - i) });
    i = j;
  }
  return result;
}

/// Result of the crack-free test.
struct Conformity
{
  vtkIdType Interior = 0;        // faces used by two tetrahedra
  vtkIdType Boundary = 0;        // faces used by one tetrahedron
  vtkIdType Overused = 0;        // faces used by more than two: overlap
  vtkIdType MisplacedBoundary = 0; // used once but not on the boundary: crack
  vtkIdType MisplacedInterior = 0; // used twice but on the boundary
};

/// Face sharing against a boundary predicate: a triangle on the boundary of
/// the domain must be used by exactly one tetrahedron, any other by
/// exactly two. With only positively oriented tetrahedra this is the proof
/// that the tetrahedra tile the domain without cracks or overlaps.
inline Conformity CheckConformity(
  vtkUnstructuredGrid* tets, const std::function<bool(const Triangle&)>& onBoundary)
{
  Conformity r;
  for (const auto& f : CountTetFaces(tets))
  {
    const bool boundary = onBoundary(f.Face);
    if (f.Count > 2)
    {
      ++r.Overused;
    }
    else if (f.Count == 2)
    {
      ++r.Interior;
      r.MisplacedInterior += boundary ? 1 : 0;
    }
    else
    {
      ++r.Boundary;
      r.MisplacedBoundary += boundary ? 0 : 1;
    }
  }
  return r;
}

inline bool ConformityOK(const Conformity& c, const std::string& label)
{
  std::printf("%s: faces interior %lld, boundary %lld, overused %lld, cracks %lld, "
              "misplaced interior %lld\n",
    label.c_str(), static_cast<long long>(c.Interior), static_cast<long long>(c.Boundary),
    static_cast<long long>(c.Overused), static_cast<long long>(c.MisplacedBoundary),
    static_cast<long long>(c.MisplacedInterior));
  return Check(c.Overused == 0 && c.MisplacedBoundary == 0 && c.MisplacedInterior == 0,
    label + ": crack free");
}

/// Boundary faces of an arbitrary 3-D mesh: the faces (by corner ids) used
/// by one cell. Each is kept with all its point ids (mid-edge nodes too) and
/// the number of triangles a conforming split should make of it.
struct InputBoundary
{
  std::vector<std::set<vtkIdType>> Faces; // all point ids of each boundary face
  std::vector<std::vector<vtkIdType>> Corners; // corners of each, cyclic, outward
  std::map<vtkIdType, std::vector<std::size_t>> FacesOfPoint;
  vtkIdType ExpectedTriangles = 0;

  /// True when the triangle lies in one boundary face of the input.
  bool Contains(const Triangle& t) const
  {
    auto it = this->FacesOfPoint.find(t[0]);
    if (it == this->FacesOfPoint.end())
    {
      return false;
    }
    for (std::size_t f : it->second)
    {
      const auto& ids = this->Faces[f];
      if (ids.count(t[1]) && ids.count(t[2]))
      {
        return true;
      }
    }
    return false;
  }
};

/// Number of linear corners of a face (the linear vertices come first in
/// VTK's face orderings).
inline int FaceCorners(vtkCell* face)
{
  switch (face->GetCellType())
  {
    case VTK_QUADRATIC_TRIANGLE:
    case VTK_BIQUADRATIC_TRIANGLE:
    case VTK_LAGRANGE_TRIANGLE:
    case VTK_BEZIER_TRIANGLE:
      return 3;
    case VTK_QUADRATIC_QUAD:
    case VTK_BIQUADRATIC_QUAD:
    case VTK_QUADRATIC_LINEAR_QUAD:
    case VTK_LAGRANGE_QUADRILATERAL:
    case VTK_BEZIER_QUADRILATERAL:
      return 4;
    default:
      return static_cast<int>(face->GetNumberOfPoints());
  }
}

/// Sign of the volume a cell's faces (VTK's winding, corners fanned) enclose.
inline bool CellFacesEnclosePositiveVolume(vtkDataSet* input, vtkCell* cell)
{
  double centre[3] = { 0, 0, 0 };
  for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
  {
    double x[3];
    input->GetPoint(cell->GetPointId(k), x);
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += x[a] / cell->GetNumberOfPoints();
    }
  }
  double volume = 0;
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
  {
    vtkCell* face = cell->GetFace(f);
    const int corners = FaceCorners(face);
    double p0[3], p1[3], p2[3];
    input->GetPoint(face->GetPointId(0), p0);
    for (int k = 1; k + 1 < corners; ++k)
    {
      input->GetPoint(face->GetPointId(k), p1);
      input->GetPoint(face->GetPointId(k + 1), p2);
      volume += SignedVolume(centre, p0, p1, p2);
    }
  }
  return volume >= 0;
}

/// trianglesPerFace(cellType, facePointCount, cornerCount): how many output
/// triangles a conforming split makes of a face.
inline InputBoundary ComputeInputBoundary(vtkDataSet* input,
  const std::function<int(int cellType, int facePoints, int corners)>& trianglesPerFace)
{
  struct Entry
  {
    int Count = 0;
    std::vector<vtkIdType> Ids;
    std::vector<vtkIdType> Corners;
    int Triangles = 0;
  };
  std::map<std::vector<vtkIdType>, Entry> faces;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCell(c, cell);
    if (cell->GetCellDimension() != 3)
    {
      continue;
    }
    // Corners wound outward: VTK's face order, reversed when the cell is
    // numbered inside out (its faces enclose a negative volume).
    const bool outward = CellFacesEnclosePositiveVolume(input, cell);
    for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
    {
      vtkCell* face = cell->GetFace(f);
      const int n = static_cast<int>(face->GetNumberOfPoints());
      const int corners = FaceCorners(face);
      std::vector<vtkIdType> key;
      for (int k = 0; k < corners; ++k)
      {
        key.push_back(face->GetPointId(k));
      }
      std::sort(key.begin(), key.end());
      Entry& e = faces[key];
      ++e.Count;
      if (e.Ids.empty())
      {
        for (int k = 0; k < n; ++k)
        {
          e.Ids.push_back(face->GetPointId(k));
        }
        e.Triangles = trianglesPerFace(cell->GetCellType(), n, corners);
        for (int k = 0; k < corners; ++k)
        {
          e.Corners.push_back(face->GetPointId(outward ? k : corners - 1 - k));
        }
      }
    }
  }
  InputBoundary b;
  for (const auto& kv : faces)
  {
    if (kv.second.Count == 1)
    {
      b.Faces.emplace_back(kv.second.Ids.begin(), kv.second.Ids.end());
      b.Corners.push_back(kv.second.Corners);
      for (vtkIdType id : kv.second.Ids)
      {
        b.FacesOfPoint[id].push_back(b.Faces.size() - 1);
      }
      b.ExpectedTriangles += kv.second.Triangles;
    }
  }
  return b;
}

/// Volume enclosed by the input's boundary faces (divergence theorem), for
/// linear faces: MinId with each polygon fanned from its smallest id (the
/// triangulation vtkPTTetrahedralize makes, so a crack-free output must
/// match it to round-off), Bilinear with quadrilaterals as bilinear patches
/// (the exact volume of trilinear hexahedra: the mean of the two diagonal
/// splits), and NonPlanarity = sum over quadrilaterals of half the volume
/// between their two splits, which bounds |MinId - Bilinear|.
struct BoundaryVolume
{
  double MinId = 0;
  double Bilinear = 0;
  double NonPlanarity = 0;
};

inline BoundaryVolume ComputeBoundaryVolume(vtkDataSet* input, const InputBoundary& boundary)
{
  BoundaryVolume r;
  auto cone = [input](vtkIdType a, vtkIdType b, vtkIdType c) {
    double p[3][3];
    input->GetPoint(a, p[0]);
    input->GetPoint(b, p[1]);
    input->GetPoint(c, p[2]);
    const double origin[3] = { 0, 0, 0 };
    return SignedVolume(origin, p[0], p[1], p[2]);
  };
  for (const auto& f : boundary.Corners)
  {
    const int n = static_cast<int>(f.size());
    const int m = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
    double fan = 0;
    for (int k = 1; k + 1 < n; ++k)
    {
      fan += cone(f[m], f[(m + k) % n], f[(m + k + 1) % n]);
    }
    r.MinId += fan;
    if (n == 4)
    {
      const double one = cone(f[0], f[1], f[2]) + cone(f[0], f[2], f[3]);
      const double other = cone(f[0], f[1], f[3]) + cone(f[1], f[2], f[3]);
      r.Bilinear += 0.5 * (one + other);
      r.NonPlanarity += 0.5 * std::fabs(one - other);
    }
    else
    {
      r.Bilinear += fan;
    }
  }
  return r;
}

inline double Relative(double a, double b)
{
  const double scale = std::max(std::fabs(a), std::fabs(b));
  return scale > 0 ? std::fabs(a - b) / scale : 0.0;
}

} // namespace pttest

#endif
