// vtkPTTetrahedralize on unstructured input. Asserts:
// - a tetrahedra-only grid passes through without a copy (same vtkPoints,
//   vtkCellArray, cell types and point data objects);
// - a mixed mesh of hexahedra, voxels, wedges, pyramids, tetrahedra, a
//   polyhedron and quadratic hexahedra sharing faces (randomly numbered
//   points) is split conformingly: boundary triangles used once, all others
//   twice, all tetrahedra positive, volume preserved; cell data follows the
//   parent cell; and the same with jittered points (non-planar faces);
// - the min-id rule for every one of the 8! numberings of a hexahedron
//   (5 or 6 positive tetrahedra of volume 1) and for random numberings of a
//   jittered 2 x 2 x 2 block (crack free);
// - counts and volumes of single cells: wedge 3, pyramid 2, pentagonal prism
//   9, hexagonal prism 12, quadratic tetra 8 (or 1 with
//   SubdivideQuadraticTetra off; curved: same volume as vtkCellSizeFilter),
//   triquadratic hexahedron (corners), convex point set (fallback);
// - 0-, 1-, 2-D cells: exactly one warning per execution, counted in
//   NumberOfDroppedCells, point data carried over; only 2-D cells (poly
//   data): empty output and one warning;
// - invalid input (out-of-range ids, wrong cell size) -> an error, empty
//   output, no crash; empty input -> empty output, silence; hidden cells
//   skipped; the input is not modified.
#include "ptFilterTestUtilities.h"

#include "vtkPTTetrahedralize.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellSizeFilter.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>

using pttest::Check;

namespace
{
using Run = pttest::TetrahedralizeRun;
using pttest::Tetrahedralize;

void AddPointIds(vtkDataSet* ds)
{
  vtkNew<vtkIdTypeArray> pid;
  pid->SetName("pid");
  pid->SetNumberOfValues(ds->GetNumberOfPoints());
  std::iota(pid->GetPointer(0), pid->GetPointer(0) + ds->GetNumberOfPoints(), 0);
  ds->GetPointData()->SetScalars(pid);
}

void AddCellIds(vtkDataSet* ds)
{
  vtkNew<vtkIntArray> cid;
  cid->SetName("cid");
  cid->SetNumberOfValues(ds->GetNumberOfCells());
  std::iota(cid->GetPointer(0), cid->GetPointer(0) + ds->GetNumberOfCells(), 0);
  ds->GetCellData()->SetScalars(cid);
}

/// A positively oriented tetrahedron / pyramid from 4 / 5 ids (swaps two
/// base points when needed).
void Orient(vtkPoints* pts, vtkIdType* ids, int n)
{
  double p[4][3];
  for (int v = 0; v < 3; ++v)
  {
    pts->GetPoint(ids[v], p[v]);
  }
  pts->GetPoint(ids[n - 1], p[3]);
  if (n == 5)
  {
    pts->GetPoint(ids[3], p[2]); // base 0, 1, 3 and apex
  }
  if (pttest::SignedVolume(p[0], p[1], p[2], p[3]) < 0)
  {
    if (n == 5)
    {
      std::swap(ids[1], ids[3]);
    }
    else
    {
      std::swap(ids[1], ids[2]);
    }
  }
}

/// The mixed mesh: a 6 x 2 x 2 block of unit cubes, column cx made of
/// 0: hexahedra, 1: voxels, 2: two wedges each, 3: six pyramids around a
/// centre point (one pair of tetrahedra instead of a pyramid on the y = 0
/// boundary), 4: polyhedra, 5: hexahedra, quadratic hexahedra on top.
/// Lattice nodes are numbered by a random permutation.
struct MixedMesh
{
  vtkNew<vtkUnstructuredGrid> Grid;
  std::vector<std::array<int, 3>> Lattice; // lattice position of each point, -1: not a node
};

void BuildMixedMesh(MixedMesh& mesh, unsigned seed, double jitter)
{
  const int NX = 7, NY = 3, NZ = 3;
  const int numNodes = NX * NY * NZ;
  std::vector<vtkIdType> perm(numNodes);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 random(seed);
  std::shuffle(perm.begin(), perm.end(), random);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(numNodes);
  mesh.Lattice.assign(numNodes, { -1, -1, -1 });
  auto node = [&](int i, int j, int k) { return perm[i + NX * (j + NY * k)]; };
  for (int k = 0; k < NZ; ++k)
  {
    for (int j = 0; j < NY; ++j)
    {
      for (int i = 0; i < NX; ++i)
      {
        pts->SetPoint(node(i, j, k), i + noise(random), j + noise(random), k + noise(random));
        mesh.Lattice[node(i, j, k)] = { i, j, k };
      }
    }
  }
  vtkUnstructuredGrid* g = mesh.Grid;
  g->SetPoints(pts);
  auto extraPoint = [&](const double x[3]) {
    mesh.Lattice.push_back({ -1, -1, -1 });
    return pts->InsertNextPoint(x);
  };
  for (int cz = 0; cz < 2; ++cz)
  {
    for (int cy = 0; cy < 2; ++cy)
    {
      for (int cx = 0; cx < 6; ++cx)
      {
        // Corners in bit order and VTK hexahedron order.
        vtkIdType b[8];
        for (int c = 0; c < 8; ++c)
        {
          b[c] = node(cx + (c & 1), cy + ((c >> 1) & 1), cz + ((c >> 2) & 1));
        }
        const vtkIdType hex[8] = { b[0], b[1], b[3], b[2], b[4], b[5], b[7], b[6] };
        // Faces, outward order not needed: lists of 4 in cyclic order.
        const vtkIdType faces[6][4] = { { b[0], b[2], b[6], b[4] }, { b[1], b[3], b[7], b[5] },
          { b[0], b[1], b[5], b[4] }, { b[2], b[3], b[7], b[6] }, { b[0], b[1], b[3], b[2] },
          { b[4], b[5], b[7], b[6] } };
        switch (cx)
        {
          case 0:
            g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
            break;
          case 1:
            g->InsertNextCell(VTK_VOXEL, 8, b);
            break;
          case 2:
          {
            const vtkIdType w1[6] = { b[0], b[1], b[3], b[4], b[5], b[7] };
            const vtkIdType w2[6] = { b[0], b[3], b[2], b[4], b[7], b[6] };
            g->InsertNextCell(VTK_WEDGE, 6, w1);
            g->InsertNextCell(VTK_WEDGE, 6, w2);
            break;
          }
          case 3:
          {
            double centre[3] = { 0, 0, 0 };
            for (vtkIdType id : b)
            {
              double p[3];
              pts->GetPoint(id, p);
              for (int a = 0; a < 3; ++a)
              {
                centre[a] += p[a] / 8;
              }
            }
            const vtkIdType apex = extraPoint(centre);
            for (int f = 0; f < 6; ++f)
            {
              if (f == 2 && cy == 0) // boundary face y = 0: two tetrahedra
              {
                vtkIdType t1[4] = { faces[f][0], faces[f][1], faces[f][2], apex };
                vtkIdType t2[4] = { faces[f][0], faces[f][2], faces[f][3], apex };
                Orient(pts, t1, 4);
                Orient(pts, t2, 4);
                g->InsertNextCell(VTK_TETRA, 4, t1);
                g->InsertNextCell(VTK_TETRA, 4, t2);
                continue;
              }
              vtkIdType pyr[5] = { faces[f][0], faces[f][1], faces[f][2], faces[f][3], apex };
              Orient(pts, pyr, 5);
              g->InsertNextCell(VTK_PYRAMID, 5, pyr);
            }
            break;
          }
          case 4:
          {
            std::vector<vtkIdType> stream;
            for (const auto& f : faces)
            {
              stream.push_back(4);
              stream.insert(stream.end(), f, f + 4);
            }
            g->InsertNextCell(VTK_POLYHEDRON, 8, b, 6, stream.data());
            break;
          }
          default:
            if (cz == 0)
            {
              g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
            }
            else
            {
              // Quadratic hexahedron: 12 mid-edge nodes of its own.
              static const int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 },
                { 5, 6 }, { 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
              vtkIdType q[20];
              std::copy(hex, hex + 8, q);
              for (int e = 0; e < 12; ++e)
              {
                double a[3], c[3], m[3];
                pts->GetPoint(hex[edges[e][0]], a);
                pts->GetPoint(hex[edges[e][1]], c);
                for (int d = 0; d < 3; ++d)
                {
                  m[d] = 0.5 * (a[d] + c[d]);
                }
                q[8 + e] = extraPoint(m);
              }
              g->InsertNextCell(VTK_QUADRATIC_HEXAHEDRON, 20, q);
            }
        }
      }
    }
  }
  AddPointIds(g);
  AddCellIds(g);
}

/// Checks on the tetrahedralized mixed mesh.
void CheckMixed(unsigned seed, double jitter)
{
  MixedMesh mesh;
  BuildMixedMesh(mesh, seed, jitter);
  vtkUnstructuredGrid* input = mesh.Grid;
  const vtkMTimeType mtime = input->GetMTime();
  const vtkIdType numCells = input->GetNumberOfCells();
  const std::string label = "mixed mesh (seed " + std::to_string(seed) + ", jitter " +
    std::to_string(jitter) + ")";
  Run r = Tetrahedralize(input);
  vtkUnstructuredGrid* out = r.Output;
  std::printf("%s: %lld cells -> %lld tetrahedra\n", label.c_str(),
    static_cast<long long>(numCells), static_cast<long long>(out->GetNumberOfCells()));
  Check(r.Warnings == 0 && r.Errors == 0 && r.Dropped == 0, label + ": no message, nothing dropped");
  Check(input->GetMTime() == mtime && input->GetNumberOfCells() == numCells, label + ": input unchanged");
  Check(out->GetPoints() == input->GetPoints(), label + ": points shared");
  Check(out->GetPointData()->GetScalars() == input->GetPointData()->GetScalars(),
    label + ": point data shared");

  // Boundary of the block, by lattice position (centre points are inside).
  const auto& lattice = mesh.Lattice;
  auto onBoundary = [&lattice](const pttest::Triangle& t) {
    const int maxima[3] = { 6, 2, 2 };
    for (int a = 0; a < 3; ++a)
    {
      for (int side : { 0, maxima[a] })
      {
        if (std::all_of(t.begin(), t.end(), [&](vtkIdType id) { return lattice[id][a] == side; }))
        {
          return true;
        }
      }
    }
    return false;
  };
  const pttest::Conformity c = pttest::CheckConformity(out, onBoundary);
  pttest::ConformityOK(c, label);
  Check(c.Boundary == 2 * 2 * (6 * 2 + 6 * 2 + 2 * 2), label + ": 2 triangles per boundary quad");
  const pttest::TetVolumes v = pttest::ComputeTetVolumes(out);
  std::printf("%s: volume %.12f (signed %.12f), min %.3g, non-positive %lld\n", label.c_str(),
    v.AbsoluteSum, v.SignedSum, v.Min, static_cast<long long>(v.NonPositive));
  Check(v.AllTetra && v.NonPositive == 0, label + ": all tetrahedra positive");
  if (jitter == 0)
  {
    Check(std::fabs(v.AbsoluteSum - 24.0) < 1e-9, label + ": volume 24 preserved");
  }
  // Each tetrahedron's points belong to its parent cell (cell data "cid").
  vtkIntArray* cid = vtkIntArray::SafeDownCast(out->GetCellData()->GetScalars());
  bool parents = cid && cid->GetNumberOfValues() == out->GetNumberOfCells();
  vtkNew<vtkIdList> tet, cell;
  for (vtkIdType t = 0; parents && t < out->GetNumberOfCells(); ++t)
  {
    out->GetCellPoints(t, tet);
    input->GetCellPoints(cid->GetValue(t), cell);
    for (int k = 0; k < 4; ++k)
    {
      parents &= cell->IsId(tet->GetId(k)) >= 0;
    }
  }
  Check(parents, label + ": cell data names the parent cell of every tetrahedron");
  // Tetrahedra of the input copied as they are.
  vtkIdType copied = 0;
  for (vtkIdType t = 0; cid && t < out->GetNumberOfCells(); ++t)
  {
    if (input->GetCellType(cid->GetValue(t)) == VTK_TETRA)
    {
      out->GetCellPoints(t, tet);
      input->GetCellPoints(cid->GetValue(t), cell);
      bool same = true;
      for (int k = 0; k < 4; ++k)
      {
        same &= tet->GetId(k) == cell->GetId(k);
      }
      copied += same ? 1 : 0;
    }
  }
  Check(copied == 4, label + ": input tetrahedra copied as is");
}

/// Single cell helper: tetrahedralize, return count and volume.
struct Single
{
  vtkIdType Count;
  double Volume;
  vtkIdType NonPositive;
};

Single SplitOne(vtkPoints* pts, int type, const std::vector<vtkIdType>& ids, bool subdivide = true,
  vtkIdType nfaces = 0, const vtkIdType* faces = nullptr)
{
  vtkNew<vtkUnstructuredGrid> g;
  g->SetPoints(pts);
  if (type == VTK_POLYHEDRON)
  {
    g->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data(), nfaces, faces);
  }
  else
  {
    g->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
  }
  Run r = Tetrahedralize(g, subdivide);
  const pttest::TetVolumes v = pttest::ComputeTetVolumes(r.Output, 1e-14);
  return { r.Output->GetNumberOfCells(), v.AbsoluteSum, v.NonPositive };
}

void TestSingleCells()
{
  // Unit cube points in VTK hexahedron order.
  vtkNew<vtkPoints> cube;
  const double corners[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  for (const auto& p : corners)
  {
    cube->InsertNextPoint(p);
  }
  Single s = SplitOne(cube, VTK_WEDGE, { 0, 1, 2, 4, 5, 6 });
  std::printf("wedge: %lld tetrahedra, volume %.12f\n", static_cast<long long>(s.Count), s.Volume);
  Check(s.Count == 3 && std::fabs(s.Volume - 0.5) < 1e-12 && s.NonPositive == 0, "wedge: 3 tetrahedra");
  s = SplitOne(cube, VTK_PYRAMID, { 4, 5, 6, 7, 0 });
  Check(s.Count == 2 && std::fabs(s.Volume - 1.0 / 3.0) < 1e-12 && s.NonPositive == 0,
    "pyramid (apex smallest id): 2 tetrahedra");
  s = SplitOne(cube, VTK_PYRAMID, { 0, 1, 2, 3, 6 });
  Check(s.Count == 2 && std::fabs(s.Volume - 1.0 / 3.0) < 1e-12 && s.NonPositive == 0,
    "pyramid (base smallest id): 2 tetrahedra");
  s = SplitOne(cube, VTK_VOXEL, { 0, 1, 3, 2, 4, 5, 7, 6 });
  Check((s.Count == 5 || s.Count == 6) && std::fabs(s.Volume - 1) < 1e-12 && s.NonPositive == 0,
    "voxel: 5 or 6 tetrahedra");

  // Prisms on regular polygons.
  for (int n : { 5, 6 })
  {
    vtkNew<vtkPoints> prism;
    prism->SetDataTypeToDouble();
    for (int level = 0; level < 2; ++level)
    {
      for (int k = 0; k < n; ++k)
      {
        const double a = 2 * 3.14159265358979323846 * k / n;
        prism->InsertNextPoint(std::cos(a), std::sin(a), level);
      }
    }
    std::vector<vtkIdType> ids(2 * n);
    std::iota(ids.begin(), ids.end(), 0);
    std::rotate(ids.begin(), ids.begin() + 2, ids.begin() + n); // smallest id not first
    std::rotate(ids.begin() + n, ids.begin() + n + 2, ids.end());
    s = SplitOne(prism, n == 5 ? VTK_PENTAGONAL_PRISM : VTK_HEXAGONAL_PRISM, ids);
    const double area = 0.5 * n * std::sin(2 * 3.14159265358979323846 / n);
    std::printf("%d-gonal prism: %lld tetrahedra, volume %.12f (expected %.12f)\n", n,
      static_cast<long long>(s.Count), s.Volume, area);
    Check(s.Count == (n == 5 ? 9 : 12) && std::fabs(s.Volume - area) < 1e-12 && s.NonPositive == 0,
      "prism: cone from the smallest id");
  }

  // Quadratic tetra with a curved (displaced) mid-edge node.
  vtkNew<vtkPoints> qt;
  const double q[10][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.5, -0.1, 0 },
    { 0.5, 0.5, 0 }, { 0, 0.5, 0 }, { 0, 0, 0.5 }, { 0.55, 0, 0.55 }, { 0, 0.5, 0.5 } };
  for (const auto& p : q)
  {
    qt->InsertNextPoint(p);
  }
  std::vector<vtkIdType> qids(10);
  std::iota(qids.begin(), qids.end(), 0);
  s = SplitOne(qt, VTK_QUADRATIC_TETRA, qids);
  vtkNew<vtkUnstructuredGrid> qg;
  qg->SetPoints(qt);
  qg->InsertNextCell(VTK_QUADRATIC_TETRA, 10, qids.data());
  vtkNew<vtkCellSizeFilter> size;
  size->SetInputData(qg);
  size->Update();
  const double reference =
    vtkDataSet::SafeDownCast(size->GetOutput())->GetCellData()->GetArray("Volume")->GetTuple1(0);
  std::printf("quadratic tetra: %lld tetrahedra, volume %.12f, vtkCellSizeFilter %.12f\n",
    static_cast<long long>(s.Count), s.Volume, reference);
  Check(s.Count == 8 && s.NonPositive == 0 && std::fabs(s.Volume - reference) < 1e-12,
    "quadratic tetra: 8 tetrahedra, curved volume");
  s = SplitOne(qt, VTK_QUADRATIC_TETRA, qids, false);
  Check(s.Count == 1 && std::fabs(s.Volume - 1.0 / 6.0) < 1e-12,
    "quadratic tetra, SubdivideQuadraticTetra off: corners only");

  // Triquadratic hexahedron: corners only.
  vtkNew<vtkPoints> tq;
  for (const auto& p : corners)
  {
    tq->InsertNextPoint(p);
  }
  for (int extra = 8; extra < 27; ++extra)
  {
    tq->InsertNextPoint(0.5, 0.5, 0.5); // positions irrelevant here
  }
  std::vector<vtkIdType> tqIds(27);
  std::iota(tqIds.begin(), tqIds.end(), 0);
  s = SplitOne(tq, VTK_TRIQUADRATIC_HEXAHEDRON, tqIds);
  Check((s.Count == 5 || s.Count == 6) && std::fabs(s.Volume - 1) < 1e-12 && s.NonPositive == 0,
    "triquadratic hexahedron: its corners");

  // Convex point set: the vtkCell::Triangulate fallback.
  vtkNew<vtkPoints> cps;
  for (const auto& p : corners)
  {
    cps->InsertNextPoint(p);
  }
  cps->InsertNextPoint(0.5, 0.5, 0.5);
  std::vector<vtkIdType> cpsIds(9);
  std::iota(cpsIds.begin(), cpsIds.end(), 0);
  s = SplitOne(cps, VTK_CONVEX_POINT_SET, cpsIds);
  std::printf("convex point set: %lld tetrahedra, volume %.12f\n", static_cast<long long>(s.Count),
    s.Volume);
  Check(s.Count > 0 && std::fabs(s.Volume - 1) < 1e-9, "convex point set: fallback fills it");

  // Every numbering of a hexahedron: 5 or 6 positive tetrahedra, volume 1.
  std::vector<vtkIdType> perm(8);
  std::iota(perm.begin(), perm.end(), 0);
  int fives = 0, sixes = 0, bad = 0;
  vtkNew<vtkPoints> permuted;
  permuted->SetNumberOfPoints(8);
  do
  {
    // Point perm[v] sits at corner v.
    for (int v = 0; v < 8; ++v)
    {
      permuted->SetPoint(perm[v], corners[v]);
    }
    permuted->Modified();
    s = SplitOne(permuted, VTK_HEXAHEDRON, perm);
    fives += s.Count == 5;
    sixes += s.Count == 6;
    bad += (s.Count != 5 && s.Count != 6) || s.NonPositive || std::fabs(s.Volume - 1) > 1e-12;
  } while (std::next_permutation(perm.begin(), perm.end()));
  std::printf("all 40320 hexahedron numberings: %d x 5 tetrahedra, %d x 6, %d bad\n", fives, sixes, bad);
  Check(bad == 0 && fives + sixes == 40320 && fives > 0, "every hexahedron numbering");

  // Random numberings of a jittered 2 x 2 x 2 block of hexahedra.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  int cracked = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    std::vector<vtkIdType> ids(27);
    std::iota(ids.begin(), ids.end(), 0);
    std::shuffle(ids.begin(), ids.end(), random);
    vtkNew<vtkPoints> p;
    p->SetNumberOfPoints(27);
    std::vector<std::array<int, 3>> lattice(27);
    for (int l = 0; l < 27; ++l)
    {
      const int i = l % 3, j = (l / 3) % 3, k = l / 9;
      p->SetPoint(ids[l], i + noise(random), j + noise(random), k + noise(random));
      lattice[ids[l]] = { i, j, k };
    }
    vtkNew<vtkUnstructuredGrid> g;
    g->SetPoints(p);
    for (int c = 0; c < 8; ++c)
    {
      const int i = c & 1, j = (c >> 1) & 1, k = (c >> 2) & 1;
      auto n = [&](int di, int dj, int dk) { return ids[(i + di) + 3 * (j + dj) + 9 * (k + dk)]; };
      const vtkIdType hex[8] = { n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0), n(0, 0, 1),
        n(1, 0, 1), n(1, 1, 1), n(0, 1, 1) };
      g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
    }
    Run r = Tetrahedralize(g);
    const pttest::Conformity c = pttest::CheckConformity(r.Output, [&](const pttest::Triangle& t) {
      for (int a = 0; a < 3; ++a)
      {
        for (int side : { 0, 2 })
        {
          if (std::all_of(t.begin(), t.end(), [&](vtkIdType id) { return lattice[id][a] == side; }))
          {
            return true;
          }
        }
      }
      return false;
    });
    const pttest::TetVolumes v = pttest::ComputeTetVolumes(r.Output);
    cracked += c.Overused || c.MisplacedBoundary || c.MisplacedInterior || v.NonPositive ||
      c.Boundary != 48;
  }
  std::printf("200 random numberings of a jittered 2x2x2 hexahedra block: %d cracked\n", cracked);
  Check(cracked == 0, "min-id rule crack free for random numberings");
}

void TestPassThrough()
{
  // A tetrahedral mesh: the filter's own output for a small image.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 3, 3);
  vtkNew<vtkPTTetrahedralize> first;
  first->SetInputData(image);
  first->Update();
  vtkNew<vtkUnstructuredGrid> tets;
  tets->DeepCopy(first->GetOutput());
  AddPointIds(tets);
  AddCellIds(tets);
  const vtkMTimeType mtime = tets->GetMTime();
  Run r = Tetrahedralize(tets);
  vtkUnstructuredGrid* out = r.Output;
  Check(out->GetNumberOfCells() == tets->GetNumberOfCells(), "pass through: same cells");
  Check(out->GetPoints() == tets->GetPoints(), "pass through: same vtkPoints object");
  Check(out->GetPoints()->GetData() == tets->GetPoints()->GetData(), "pass through: same point array");
  Check(out->GetCells() == tets->GetCells(), "pass through: same vtkCellArray object");
  Check(out->GetCells()->GetConnectivityArray() == tets->GetCells()->GetConnectivityArray(),
    "pass through: same connectivity array");
  Check(out->GetCellTypesArray() == tets->GetCellTypesArray(), "pass through: same cell types array");
  Check(out->GetPointData()->GetScalars() == tets->GetPointData()->GetScalars() &&
      out->GetCellData()->GetScalars() == tets->GetCellData()->GetScalars(),
    "pass through: same point and cell data arrays");
  Check(r.Warnings == 0 && r.Errors == 0 && r.Dropped == 0, "pass through: no message");
  Check(tets->GetMTime() == mtime, "pass through: input unchanged");

  // Hidden tetrahedra are not passed through: skipped.
  vtkUnsignedCharArray* ghosts = tets->AllocateCellGhostArray();
  ghosts->SetValue(3, vtkDataSetAttributes::HIDDENCELL);
  r = Tetrahedralize(tets);
  Check(r.Output->GetNumberOfCells() == tets->GetNumberOfCells() - 1, "hidden tetrahedron skipped");
}

void TestLowerDimensional()
{
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 2; ++k)
  {
    for (int j = 0; j < 2; ++j)
    {
      for (int i = 0; i < 3; ++i)
      {
        pts->InsertNextPoint(i, j, k);
      }
    }
  }
  vtkNew<vtkUnstructuredGrid> g;
  g->SetPoints(pts);
  auto id = [](int i, int j, int k) -> vtkIdType { return i + 3 * (j + 2 * k); };
  for (int i = 0; i < 2; ++i)
  {
    const vtkIdType hex[8] = { id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0),
      id(i, 0, 1), id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1) };
    g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  }
  const vtkIdType quad[4] = { id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0) };
  const vtkIdType tri[3] = { id(0, 0, 1), id(1, 0, 1), id(1, 1, 1) };
  const vtkIdType line[2] = { id(0, 0, 0), id(2, 1, 1) };
  const vtkIdType vertex[1] = { id(2, 0, 0) };
  g->InsertNextCell(VTK_QUAD, 4, quad);
  g->InsertNextCell(VTK_TRIANGLE, 3, tri);
  g->InsertNextCell(VTK_LINE, 2, line);
  g->InsertNextCell(VTK_VERTEX, 1, vertex);
  AddPointIds(g);
  AddCellIds(g);

  vtkNew<vtkPTTetrahedralize> filter;
  pttest::EventCounter warnings(filter, vtkCommand::WarningEvent);
  filter->SetInputData(g);
  filter->Update();
  vtkUnstructuredGrid* out = filter->GetOutput();
  std::printf("lower-dimensional cells: %d warning(s) \"%s\", dropped %lld, %lld tetrahedra\n",
    warnings.Count, warnings.LastMessage.c_str(),
    static_cast<long long>(filter->GetNumberOfDroppedCells()),
    static_cast<long long>(out->GetNumberOfCells()));
  Check(warnings.Count == 1, "exactly one warning for 4 dropped cells");
  Check(filter->GetNumberOfDroppedCells() == 4, "NumberOfDroppedCells == 4");
  Check(out->GetNumberOfCells() >= 10 && out->GetNumberOfCells() <= 12, "the 2 hexahedra split");
  Check(out->GetPointData()->GetScalars() == g->GetPointData()->GetScalars() &&
      out->GetNumberOfPoints() == g->GetNumberOfPoints(),
    "point data carried over");
  vtkIntArray* cid = vtkIntArray::SafeDownCast(out->GetCellData()->GetScalars());
  bool parents = cid != nullptr;
  for (vtkIdType t = 0; parents && t < out->GetNumberOfCells(); ++t)
  {
    parents = cid->GetValue(t) == 0 || cid->GetValue(t) == 1;
  }
  Check(parents, "cell data from the hexahedra only");
  std::ostringstream printed;
  filter->Print(printed);
  Check(printed.str().find("NumberOfDroppedCells: 4") != std::string::npos &&
      printed.str().find("SubdivideQuadraticTetra: On") != std::string::npos,
    "PrintSelf shows the state");
  // One warning per execution.
  filter->Modified();
  filter->Update();
  Check(warnings.Count == 2, "one warning per execution");

  // Only 2-D cells, as poly data: empty output, one warning.
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(pts);
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(4, quad);
  polys->InsertNextCell(3, tri);
  surface->SetPolys(polys);
  Run r = Tetrahedralize(surface);
  Check(r.Output->GetNumberOfCells() == 0 && r.Warnings == 1 && r.Dropped == 2 && r.Errors == 0,
    "poly data: empty output, one warning");
}

void TestInvalidAndEmpty()
{
  vtkNew<vtkPoints> pts;
  for (int p = 0; p < 8; ++p)
  {
    pts->InsertNextPoint(p & 1, (p >> 1) & 1, (p >> 2) & 1);
  }
  // Out-of-range id in a hexahedron.
  vtkNew<vtkUnstructuredGrid> bad;
  bad->SetPoints(pts);
  const vtkIdType hex[8] = { 0, 1, 3, 2, 4, 5, 7, 99 };
  const vtkIdType good8[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
  bad->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  Run r = Tetrahedralize(bad);
  std::printf("invalid hexahedron: %d error(s), %lld output cells\n", r.Errors,
    static_cast<long long>(r.Output->GetNumberOfCells()));
  Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0, "out-of-range id: error, empty output");
  // Out-of-range id in a tetrahedra-only grid.
  vtkNew<vtkUnstructuredGrid> badTets;
  badTets->SetPoints(pts);
  const vtkIdType tet[4] = { 0, 1, 2, 8 };
  badTets->InsertNextCell(VTK_TETRA, 4, tet);
  r = Tetrahedralize(badTets);
  Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0, "tetrahedra-only, bad id: error");
  const vtkIdType negative[4] = { 0, 1, 2, -1 };
  badTets->InsertNextCell(VTK_TETRA, 4, negative);
  r = Tetrahedralize(badTets);
  Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0, "negative id: error");
  // Wrong size for the type.
  vtkNew<vtkUnstructuredGrid> wrongSize;
  wrongSize->SetPoints(pts);
  wrongSize->InsertNextCell(VTK_HEXAHEDRON, 7, hex);
  r = Tetrahedralize(wrongSize);
  Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0, "hexahedron with 7 points: error");
  vtkNew<vtkUnstructuredGrid> wrongTet;
  wrongTet->SetPoints(pts);
  wrongTet->InsertNextCell(VTK_TETRA, 5, hex);
  r = Tetrahedralize(wrongTet);
  Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0, "tetrahedron with 5 points: error");

  // Polyhedra whose face streams the grid cannot back: none at all (face
  // location -1, as a VTK XML file with faceoffsets -1 gives), and a face
  // count that runs past the faces array. vtkUnstructuredGrid::GetFaceStream
  // would read before or past the array; each is an invalid cell.
  const vtkIdType streams[2][4] = { { -1, 0, 0, 0 }, { 0, 6, 400, 0 } };
  for (const auto& stream : streams)
  {
    vtkNew<vtkCellArray> cells;
    cells->InsertNextCell(8, good8);
    vtkNew<vtkUnsignedCharArray> types;
    types->InsertNextValue(VTK_POLYHEDRON);
    vtkNew<vtkIdTypeArray> locations;
    locations->InsertNextValue(stream[0]);
    vtkNew<vtkIdTypeArray> faces;
    for (int i = 1; i < 4; ++i)
    {
      faces->InsertNextValue(stream[i]);
    }
    vtkNew<vtkUnstructuredGrid> polyhedron;
    polyhedron->SetPoints(pts);
    polyhedron->SetCells(types, cells, locations, faces);
    r = Tetrahedralize(polyhedron);
    Check(r.Errors == 1 && r.Output->GetNumberOfCells() == 0,
      stream[0] < 0 ? "polyhedron without faces: error" : "polyhedron's faces past the array: error");
  }

  // Empty inputs.
  vtkNew<vtkUnstructuredGrid> empty;
  r = Tetrahedralize(empty);
  Check(r.Output->GetNumberOfCells() == 0 && r.Errors == 0 && r.Warnings == 0, "empty grid");
  vtkNew<vtkUnstructuredGrid> pointsOnly;
  pointsOnly->SetPoints(pts);
  r = Tetrahedralize(pointsOnly);
  Check(r.Output->GetNumberOfCells() == 0 && r.Errors == 0 && r.Warnings == 0, "points, no cells");
  vtkNew<vtkPolyData> emptyPoly;
  r = Tetrahedralize(emptyPoly);
  Check(r.Output->GetNumberOfCells() == 0 && r.Errors == 0 && r.Warnings == 0, "empty poly data");

  // A hidden hexahedron is skipped.
  vtkNew<vtkUnstructuredGrid> hidden;
  hidden->SetPoints(pts);
  hidden->InsertNextCell(VTK_HEXAHEDRON, 8, good8);
  hidden->InsertNextCell(VTK_HEXAHEDRON, 8, good8);
  hidden->AllocateCellGhostArray()->SetValue(0, vtkDataSetAttributes::HIDDENCELL);
  r = Tetrahedralize(hidden);
  Check(r.Output->GetNumberOfCells() >= 5 && r.Output->GetNumberOfCells() <= 6 && r.Dropped == 0,
    "hidden hexahedron skipped");
}
} // namespace

int main()
{
  TestPassThrough();
  CheckMixed(1, 0.0);
  CheckMixed(2, 0.0);
  CheckMixed(3, 0.12);
  CheckMixed(4, 0.12);
  TestSingleCells();
  TestLowerDimensional();
  TestInvalidAndEmpty();
  return pttest::ExitCode();
}
