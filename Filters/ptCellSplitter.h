/**
 * @file   ptCellSplitter.h
 * @brief  One unstructured cell into tetrahedra, crack free: the min-id rule.
 *
 * Header-only (templates over the point reader), used by vtkPTTetrahedralize
 * in its two passes over an unstructured input: pass 1 counts, pass 2
 * writes. Cells sharing a face split it along the same diagonal because
 * every choice depends on global point ids only (Dompierre et al. 1999,
 * "How to subdivide pyramids, prisms and hexahedra into tetrahedra"):
 * hexahedra, voxels, wedges, pyramids, pentagonal and hexagonal prisms,
 * quadratic tetrahedra and polyhedra, with the orientation rules below.
 * The structured grids' 5-tetrahedra checkerboard (the paper's section
 * 2.1) is ptCheckerboard.h.
 */
#ifndef ptCellSplitter_h
#define ptCellSplitter_h

#include "ptCheckerboard.h"

#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace pt
{

// ---------------------------------------------------------------------------
// Small geometry helpers.

/// 6 x the signed volume of tetrahedron (a, b, c, d): positive when
/// (b - a) x (c - a) points towards d (VTK's tetrahedron orientation).
inline double SignedVolume6(const double a[3], const double b[3], const double c[3], const double d[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return (u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] +
    (u[0] * v[1] - u[1] * v[0]) * w[2];
}

/// Point coordinates through a tuple range: one template instance per
/// points array type (float, double, ... through vtkArrayDispatch), plus the
/// vtkDataArray fallback.
template <typename ArrayT>
class ArrayPointReader
{
public:
  explicit ArrayPointReader(ArrayT* array)
    : Range(vtk::DataArrayTupleRange<3>(array))
  {
  }
  void Get(vtkIdType id, double x[3]) const
  {
    const auto t = this->Range[id];
    x[0] = static_cast<double>(t[0]);
    x[1] = static_cast<double>(t[1]);
    x[2] = static_cast<double>(t[2]);
  }

private:
  decltype(vtk::DataArrayTupleRange<3>(std::declval<ArrayT*>())) Range;
};

/// Coordinates of a data set that is not a vtkPointSet (only used serially).
class DataSetPointReader
{
public:
  explicit DataSetPointReader(vtkDataSet* ds)
    : DataSet(ds)
  {
  }
  void Get(vtkIdType id, double x[3]) const { this->DataSet->GetPoint(id, x); }

private:
  vtkDataSet* DataSet;
};

/// Faces of the linear cells handled by a cone (local point ids), all wound
/// the same way (outward for the cell's reference shape), so that all cone
/// tetrahedra of a cell share one orientation and a cell is oriented as a
/// whole.
struct FaceTable
{
  int NumberOfCorners;
  int NumberOfFaces;
  int Size[8];
  int Points[8][6];
};

constexpr FaceTable WedgeFaces = { 6, 5, { 3, 3, 4, 4, 4 },
  { { 0, 2, 1 }, { 3, 4, 5 }, { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 2, 0, 3, 5 } } };
constexpr FaceTable PyramidFaces = { 5, 5, { 4, 3, 3, 3, 3 },
  { { 0, 3, 2, 1 }, { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 }, { 3, 0, 4 } } };
constexpr FaceTable PentagonalPrismFaces = { 10, 7, { 5, 5, 4, 4, 4, 4, 4 },
  { { 0, 4, 3, 2, 1 }, { 5, 6, 7, 8, 9 }, { 0, 1, 6, 5 }, { 1, 2, 7, 6 }, { 2, 3, 8, 7 },
    { 3, 4, 9, 8 }, { 4, 0, 5, 9 } } };
constexpr FaceTable HexagonalPrismFaces = { 12, 8, { 6, 6, 4, 4, 4, 4, 4, 4 },
  { { 0, 5, 4, 3, 2, 1 }, { 6, 7, 8, 9, 10, 11 }, { 0, 1, 7, 6 }, { 1, 2, 8, 7 }, { 2, 3, 9, 8 },
    { 3, 4, 10, 9 }, { 4, 5, 11, 10 }, { 5, 0, 6, 11 } } };

/// Splits one cell into tetrahedra (global point ids, 4 per tetrahedron, in
/// Tets). One instance per thread and chunk. Pass 1 only counts (Orient
/// off), pass 2 writes (Orient on): both make the same tetrahedra.
///
/// Orientation: the tetrahedra of a table-based cell (hexahedron, voxel,
/// wedge, pyramid, prisms, quadratic tetra) come out with one common
/// orientation; when the sum of their signed volumes is negative (a cell
/// numbered inside out) all of them are flipped. Tetrahedra inverted inside
/// a non-convex cell thus stay negative instead of overlapping their
/// neighbours. Polyhedra (face winding not reliable) and the fallback are
/// oriented tetrahedron by tetrahedron.
template <typename Reader>
class CellSplitter
{
public:
  enum Result
  {
    SPLIT,   // Tets holds the tetrahedra (possibly none: collapsed cell)
    DROPPED, // a 0-, 1- or 2-D cell
    SKIPPED, // nothing to do (VTK_EMPTY_CELL)
    INVALID  // out-of-range point ids or a size that does not fit the type
  };

  CellSplitter(vtkDataSet* input, vtkUnstructuredGrid* ug, bool subdivideQuadraticTetra,
    const Reader& reader, bool orient)
    : Input(input)
    , Grid(ug)
    , NumberOfPoints(input->GetNumberOfPoints())
    , SubdivideQuadraticTetra(subdivideQuadraticTetra)
    , Points(reader)
    , Orient(orient)
  {
  }

  std::vector<vtkIdType> Tets;

  Result Split(vtkIdType cellId, int type, vtkIdType npts, const vtkIdType* pts)
  {
    this->Mode = ORIENT_CELL;
    const Result result = this->SplitCell(cellId, type, npts, pts);
    if (result == SPLIT && this->Orient && this->Mode == ORIENT_CELL)
    {
      this->OrientCell();
    }
    return result;
  }

private:
  enum OrientationMode
  {
    ORIENT_NONE, // tetrahedra copied as they are
    ORIENT_CELL, // one decision for the whole cell
    ORIENT_TET   // each tetrahedron on its own
  };

  Result SplitCell(vtkIdType cellId, int type, vtkIdType npts, const vtkIdType* pts)
  {
    this->Tets.clear();
    if (type == VTK_EMPTY_CELL)
    {
      return SKIPPED;
    }
    if (!this->IdsValid(npts, pts))
    {
      return INVALID;
    }
    switch (type)
    {
      case VTK_TETRA: // copied as is, orientation included
        if (npts != 4)
        {
          return INVALID;
        }
        this->Mode = ORIENT_NONE;
        this->Tets.insert(this->Tets.end(), pts, pts + 4);
        return SPLIT;
      case VTK_VOXEL: // already in bit order
        if (npts != 8)
        {
          return INVALID;
        }
        this->SplitBitOrderHexahedron(pts);
        return SPLIT;
      case VTK_HEXAHEDRON:
      case VTK_QUADRATIC_HEXAHEDRON:
      case VTK_TRIQUADRATIC_HEXAHEDRON:
      case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      case VTK_LAGRANGE_HEXAHEDRON:
      case VTK_BEZIER_HEXAHEDRON:
      {
        if (!SizeFits(type, npts, 8, 20, 27, 24))
        {
          return INVALID;
        }
        vtkIdType g[8];
        for (int b = 0; b < 8; ++b)
        {
          g[b] = pts[ptCheckerboard::HexahedronToCorner[b]];
        }
        this->SplitBitOrderHexahedron(g);
        return SPLIT;
      }
      case VTK_WEDGE:
      case VTK_QUADRATIC_WEDGE:
      case VTK_QUADRATIC_LINEAR_WEDGE:
      case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      case VTK_LAGRANGE_WEDGE:
      case VTK_BEZIER_WEDGE:
        if (!SizeFits(type, npts, 6, 15, 12, 18))
        {
          return INVALID;
        }
        this->Cone(pts, WedgeFaces);
        return SPLIT;
      case VTK_PYRAMID:
      case VTK_QUADRATIC_PYRAMID:
      case VTK_TRIQUADRATIC_PYRAMID:
      case VTK_LAGRANGE_PYRAMID:
      case VTK_BEZIER_PYRAMID:
        if (!SizeFits(type, npts, 5, 13, 19, 19))
        {
          return INVALID;
        }
        this->Cone(pts, PyramidFaces);
        return SPLIT;
      case VTK_PENTAGONAL_PRISM:
        if (npts != 10)
        {
          return INVALID;
        }
        this->Cone(pts, PentagonalPrismFaces);
        return SPLIT;
      case VTK_HEXAGONAL_PRISM:
        if (npts != 12)
        {
          return INVALID;
        }
        this->Cone(pts, HexagonalPrismFaces);
        return SPLIT;
      case VTK_QUADRATIC_TETRA:
        if (npts != 10)
        {
          return INVALID;
        }
        if (this->SubdivideQuadraticTetra)
        {
          this->SplitQuadraticTetra(pts);
        }
        else
        {
          this->Emit(pts[0], pts[1], pts[2], pts[3]);
        }
        return SPLIT;
      case VTK_LAGRANGE_TETRAHEDRON:
      case VTK_BEZIER_TETRAHEDRON:
        if (npts < 4)
        {
          return INVALID;
        }
        this->Emit(pts[0], pts[1], pts[2], pts[3]);
        return SPLIT;
      case VTK_POLYHEDRON:
        this->Mode = ORIENT_TET;
        if (this->Grid)
        {
          return this->SplitPolyhedron(cellId);
        }
        return this->Fallback(cellId);
      default:
      {
        const int dim = vtkCellTypes::GetDimension(static_cast<unsigned char>(type));
        if (dim >= 0 && dim < 3)
        {
          return DROPPED;
        }
        this->Mode = ORIENT_TET;
        return this->Fallback(cellId);
      }
    }
  }

  /// Linear types need their exact size; Lagrange and Bezier cells at least
  /// their corners.
  static bool SizeFits(int type, vtkIdType npts, vtkIdType linear, vtkIdType quadratic,
    vtkIdType triquadratic, vtkIdType other)
  {
    switch (type)
    {
      case VTK_HEXAHEDRON:
      case VTK_WEDGE:
      case VTK_PYRAMID:
        return npts == linear;
      case VTK_QUADRATIC_HEXAHEDRON:
      case VTK_QUADRATIC_WEDGE:
      case VTK_QUADRATIC_PYRAMID:
        return npts == quadratic;
      case VTK_TRIQUADRATIC_HEXAHEDRON:
      case VTK_QUADRATIC_LINEAR_WEDGE:
      case VTK_TRIQUADRATIC_PYRAMID:
        return npts == triquadratic;
      case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
        return npts == other;
      default: // Lagrange, Bezier: any order
        return npts >= linear;
    }
  }

  bool IdsValid(vtkIdType npts, const vtkIdType* pts) const
  {
    if (npts < 0 || (npts > 0 && !pts))
    {
      return false;
    }
    for (vtkIdType i = 0; i < npts; ++i)
    {
      if (pts[i] < 0 || pts[i] >= this->NumberOfPoints)
      {
        return false;
      }
    }
    return true;
  }

  double Volume6(const vtkIdType* tet) const
  {
    double p[4][3];
    for (int v = 0; v < 4; ++v)
    {
      this->Points.Get(tet[v], p[v]);
    }
    return SignedVolume6(p[0], p[1], p[2], p[3]);
  }

  /// Adds a generated tetrahedron: dropped when a point id repeats (a
  /// collapsed cell); in ORIENT_TET mode turned positive in pass 2.
  void Emit(vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
  {
    if (a == b || a == c || a == d || b == c || b == d || c == d)
    {
      return;
    }
    vtkIdType tet[4] = { a, b, c, d };
    if (this->Orient && this->Mode == ORIENT_TET && this->Volume6(tet) < 0.0)
    {
      std::swap(tet[1], tet[2]);
    }
    this->Tets.insert(this->Tets.end(), tet, tet + 4);
  }

  /// ORIENT_CELL: flip all tetrahedra when their signed volumes sum up
  /// negative.
  void OrientCell()
  {
    double sum = 0.0;
    for (std::size_t t = 0; t < this->Tets.size(); t += 4)
    {
      sum += this->Volume6(&this->Tets[t]);
    }
    if (sum < 0.0)
    {
      for (std::size_t t = 0; t < this->Tets.size(); t += 4)
      {
        std::swap(this->Tets[t + 1], this->Tets[t + 2]);
      }
    }
  }

  /// Position of the smallest id (first one on ties).
  static int ArgMin(const vtkIdType* ids, int n)
  {
    int m = 0;
    for (int i = 1; i < n; ++i)
    {
      if (ids[i] < ids[m])
      {
        m = i;
      }
    }
    return m;
  }

  /// Cone from apex over polygon f (n ids) triangulated as a fan from its
  /// smallest id. Both cells on a face make the same fan.
  void FanCone(vtkIdType apex, const vtkIdType* f, int n)
  {
    const int m = ArgMin(f, n);
    for (int k = 1; k + 1 < n; ++k)
    {
      this->Emit(apex, f[m], f[(m + k) % n], f[(m + k + 1) % n]);
    }
  }

  /// Cone from the cell's smallest corner id over the faces that miss it.
  /// The faces through it are fans from it already (it is their smallest
  /// id), so the cone's boundary is exactly the min-id triangulation.
  void Cone(const vtkIdType* pts, const FaceTable& table)
  {
    const vtkIdType apex = pts[ArgMin(pts, table.NumberOfCorners)];
    for (int f = 0; f < table.NumberOfFaces; ++f)
    {
      vtkIdType face[6];
      bool touches = false;
      for (int k = 0; k < table.Size[f]; ++k)
      {
        face[k] = pts[table.Points[f][k]];
        touches |= face[k] == apex;
      }
      if (!touches)
      {
        this->FanCone(apex, face, table.Size[f]);
      }
    }
  }

  /// Hexahedron with corners g in bit order (ptCheckerboard.h). Let v be the
  /// smallest id and w = v ^ 7 its antipode. The faces at v are split
  /// through v. If none of the three faces at w is split through w, all six
  /// diagonals join corners of v's parity class: that is the paper's
  /// 5-tetrahedra split (Figure 1) with the central tetrahedron on that
  /// class. Otherwise 6 tetrahedra: the cone from v over the faces at w
  /// (wound outward, like the tables, for one common orientation).
  void SplitBitOrderHexahedron(const vtkIdType* g)
  {
    const int v = ArgMin(g, 8);
    const int w = v ^ 7;
    int faceCycle[3][4];
    bool throughW[3];
    for (int a = 0; a < 3; ++a)
    {
      // Face of the corners sharing w's bit a, in cyclic order.
      const int u = 1 << ((a + 1) % 3), x = 1 << ((a + 2) % 3);
      const int c0 = w & (1 << a);
      // Normal of this cycle: +axis a; outward on the side w has bit a set.
      int cycle[4] = { c0, c0 | u, c0 | u | x, c0 | x };
      if (!c0)
      {
        std::swap(cycle[1], cycle[3]);
      }
      const vtkIdType ids[4] = { g[cycle[0]], g[cycle[1]], g[cycle[2]], g[cycle[3]] };
      const int m = cycle[ArgMin(ids, 4)];
      const int wOpposite = w ^ u ^ x;
      throughW[a] = (m == w || m == wOpposite);
      std::copy(cycle, cycle + 4, faceCycle[a]);
    }
    if (!throughW[0] && !throughW[1] && !throughW[2])
    {
      const int state = ptCheckerboard::CornerParity(v);
      for (const auto& tet : ptCheckerboard::Tetrahedra[state])
      {
        this->Emit(g[tet[0]], g[tet[1]], g[tet[2]], g[tet[3]]);
      }
      return;
    }
    for (const auto& cycle : faceCycle)
    {
      const vtkIdType ids[4] = { g[cycle[0]], g[cycle[1]], g[cycle[2]], g[cycle[3]] };
      this->FanCone(g[v], ids, 4);
    }
  }

  /// VTK_QUADRATIC_TETRA: corners 0-3, mid-edge nodes 4 (0-1), 5 (1-2),
  /// 6 (2-0), 7 (0-3), 8 (1-3), 9 (2-3). 4 corner tetrahedra plus the inner
  /// octahedron cut along its shortest diagonal (inside the cell, so the
  /// choice never affects a neighbour).
  void SplitQuadraticTetra(const vtkIdType* p)
  {
    this->Emit(p[0], p[4], p[6], p[7]);
    this->Emit(p[4], p[1], p[5], p[8]);
    this->Emit(p[6], p[5], p[2], p[9]);
    this->Emit(p[7], p[8], p[9], p[3]);
    // Diagonals (pairs of opposite mid-edge nodes) and their equators.
    static constexpr int diagonals[3][2] = { { 4, 9 }, { 5, 7 }, { 6, 8 } };
    // Equator orders give the octahedron's tetrahedra the corner ones'
    // orientation.
    static constexpr int equators[3][4] = { { 5, 6, 7, 8 }, { 4, 8, 9, 6 }, { 4, 5, 9, 7 } };
    int best = 0;
    double bestLength = -1.0;
    for (int d = 0; d < 3; ++d)
    {
      double a[3], b[3];
      this->Points.Get(p[diagonals[d][0]], a);
      this->Points.Get(p[diagonals[d][1]], b);
      const double l = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]);
      if (bestLength < 0.0 || l < bestLength)
      {
        best = d;
        bestLength = l;
      }
    }
    const vtkIdType d0 = p[diagonals[best][0]], d1 = p[diagonals[best][1]];
    for (int e = 0; e < 4; ++e)
    {
      this->Emit(d0, d1, p[equators[best][e]], p[equators[best][(e + 1) % 4]]);
    }
  }

  /// VTK_POLYHEDRON from its face stream: cone from the smallest id over the
  /// faces that miss it, faces as fans from their smallest id. The stream is
  /// read from the grid's faces and face locations, each count checked
  /// against the faces array's end: vtkUnstructuredGrid::GetFaceStream
  /// trusts them (a polyhedron without faces, face location -1, reads before
  /// the array; a face count too large, past it).
  Result SplitPolyhedron(vtkIdType cellId)
  {
    vtkIdTypeArray* locations = this->Grid->GetFaceLocations();
    vtkIdTypeArray* faces = this->Grid->GetFaces();
    if (!locations || !faces || cellId >= locations->GetNumberOfValues())
    {
      return INVALID;
    }
    const vtkIdType at = locations->GetValue(cellId);
    const vtkIdType* end = faces->GetPointer(0) + faces->GetNumberOfValues();
    if (at < 0 || at >= faces->GetNumberOfValues())
    {
      return INVALID;
    }
    const vtkIdType* stream = faces->GetPointer(at) + 1;
    const vtkIdType nfaces = stream[-1];
    if (nfaces <= 0)
    {
      return INVALID;
    }
    vtkIdType apex = -1;
    const vtkIdType* f = stream;
    for (vtkIdType i = 0; i < nfaces; ++i)
    {
      if (f >= end)
      {
        return INVALID;
      }
      const vtkIdType n = *f++;
      if (n < 3 || n > end - f || !this->IdsValid(n, f))
      {
        return INVALID;
      }
      const vtkIdType m = *std::min_element(f, f + n);
      apex = apex < 0 ? m : std::min(apex, m);
      f += n;
    }
    f = stream;
    for (vtkIdType i = 0; i < nfaces; ++i)
    {
      const vtkIdType n = *f++;
      if (std::find(f, f + n, apex) == f + n)
      {
        this->FanPolygon(apex, f, n);
      }
      f += n;
    }
    return SPLIT;
  }

  void FanPolygon(vtkIdType apex, const vtkIdType* f, vtkIdType n)
  {
    vtkIdType m = 0;
    for (vtkIdType i = 1; i < n; ++i)
    {
      if (f[i] < f[m])
      {
        m = i;
      }
    }
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      this->Emit(apex, f[m], f[(m + k) % n], f[(m + k + 1) % n]);
    }
  }

  /// Any other 3-D cell: vtkCell::Triangulate (global ids in VTK 9.2).
  Result Fallback(vtkIdType cellId)
  {
    if (!this->Cell)
    {
      this->Cell = vtkSmartPointer<vtkGenericCell>::New();
    }
    this->Input->GetCell(cellId, this->Cell);
    if (this->Cell->GetCellDimension() < 3)
    {
      return DROPPED;
    }
    this->TriangleIds->Reset();
    this->TrianglePoints->Reset();
    if (!this->Cell->Triangulate(0, this->TriangleIds, this->TrianglePoints))
    {
      return INVALID;
    }
    const vtkIdType n = this->TriangleIds->GetNumberOfIds();
    const vtkIdType* ids = this->TriangleIds->GetPointer(0);
    if (n % 4 != 0 || !this->IdsValid(n, ids))
    {
      return INVALID;
    }
    for (vtkIdType t = 0; t < n; t += 4)
    {
      this->Emit(ids[t], ids[t + 1], ids[t + 2], ids[t + 3]);
    }
    return SPLIT;
  }

  vtkDataSet* Input;
  vtkUnstructuredGrid* Grid;
  vtkIdType NumberOfPoints;
  bool SubdivideQuadraticTetra;
  const Reader& Points;
  bool Orient;
  OrientationMode Mode = ORIENT_CELL;
  vtkSmartPointer<vtkGenericCell> Cell;
  vtkNew<vtkIdList> TriangleIds;
  vtkNew<vtkPoints> TrianglePoints;
};

} // namespace pt

#endif
